// The pixel work of one row of one triangle for the common case (no blending, all
// colour channels written, Gouraud shading), with SIMD lanes chosen at run time through
// Highway. The arithmetic is the scalar path's, operation for operation in double
// precision without fused multiply-adds, so every instruction set gives the same bits.
#pragma once

#include <d3d9.h>

#include <cmath>
#include <cstdint>

namespace d3d9emu::backend::cpu {

struct SpanJob {
    uint32_t *color;      // the target row, at the span's first pixel
    uint32_t *depth;      // the depth row at the first pixel, or null: no depth test
    int count;            // pixels in the span
    double e[3];          // edge values at the first pixel (exact integers)
    double step[3];       // their change per pixel
    double bias[3];       // 0 for top-left edges, -1 otherwise
    double invArea;
    double z[3], rhw[3];
    double attr[3][8];    // colours times rhw
    uint32_t depthMax;    // 0xFFFF or 0xFFFFFF
    D3DCMPFUNC depthFunc;
    bool depthWrite;
    bool alpha;           // A8R8G8B8 (else the alpha byte is 0xFF)
    bool specular;        // add the specular colour
};

// Shades the span; returns the number of pixels that passed the depth test.
uint64_t shadeSpan(const SpanJob &job);

// --- The per-pixel arithmetic both paths share -------------------------------------------

inline double saturate(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; } // NaN -> 0

inline uint32_t toByte(double v) { return uint32_t(std::floor(saturate(v) * 255.0 + 0.5)); }

// Depth in [0, 1] (clamped; NaN is 0) to the buffer's integer format, rounded to nearest.
inline uint32_t quantizeDepth(double z, uint32_t max) { return uint32_t(std::floor(saturate(z) * max + 0.5)); }

inline bool depthPasses(D3DCMPFUNC func, uint32_t incoming, uint32_t stored)
{
    switch (func) {
    case D3DCMP_NEVER: return false;
    case D3DCMP_LESS: return incoming < stored;
    case D3DCMP_EQUAL: return incoming == stored;
    case D3DCMP_LESSEQUAL: return incoming <= stored;
    case D3DCMP_GREATER: return incoming > stored;
    case D3DCMP_NOTEQUAL: return incoming != stored;
    case D3DCMP_GREATEREQUAL: return incoming >= stored;
    default: return true; // D3DCMP_ALWAYS
    }
}

// Depth at a pixel from its edge values: linear in screen space.
inline double interpolateDepth(const double e[3], double invArea, const double zs[3])
{
    const double l0 = e[0] * invArea;
    const double l1 = e[1] * invArea;
    return (zs[0] * l0 + zs[1] * l1) + zs[2] * ((1.0 - l0) - l1);
}

// Barycentric weights from the edge values, depth, and perspective-correct colours.
inline void interpolate(const double e[3], double invArea, const double zs[3], const double rhw[3],
                        const double attr[3][8], double &z, double color[8])
{
    const double l0 = e[0] * invArea;
    const double l1 = e[1] * invArea;
    const double l2 = (1.0 - l0) - l1;
    z = interpolateDepth(e, invArea, zs);
    const double r = (rhw[0] * l0 + rhw[1] * l1) + rhw[2] * l2;
    const double inv = r != 0.0 ? 1.0 / r : 0.0;
    for (int ch = 0; ch < 8; ++ch) color[ch] = ((attr[0][ch] * l0 + attr[1][ch] * l1) + attr[2][ch] * l2) * inv;
}

// A D3DCOLOR from RGBA (plus specular RGB when asked), without blending.
inline uint32_t packColor(const double c[8], bool specular, bool alpha)
{
    const double r = specular ? c[0] + c[4] : c[0];
    const double g = specular ? c[1] + c[5] : c[1];
    const double b = specular ? c[2] + c[6] : c[2];
    return ((alpha ? toByte(c[3]) : 0xFFu) << 24) | (toByte(r) << 16) | (toByte(g) << 8) | toByte(b);
}

} // namespace d3d9emu::backend::cpu
