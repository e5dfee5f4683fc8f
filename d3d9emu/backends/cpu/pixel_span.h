// The pixel work of one run of covered pixels of one triangle's row for the common case
// (Gouraud or flat colours, depth test without stencil, any blend and write mask), on
// SIMD lanes chosen at run time through Highway. Depth is the scalar path's arithmetic,
// operation for operation in double precision, so a pixel's depth is the same bits
// whichever path draws it (multi-pass rendering with D3DCMP_EQUAL relies on that).
// Colours and blending are single precision on twice the lanes: the result is within a
// step of a byte of the double-precision merge, and the same bits on every instruction
// set (no fused multiply-adds, this file's compile options).
#pragma once

#include <d3d9.h>

#include "backends/cpu/triangle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace d3d9emu::backend::cpu {

// What the output merger does with a shaded pixel's colour: specular added, D3D9's
// blend with the pixel already there, the colour write mask.
struct OutputMerge {
    bool alpha = false;    // A8R8G8B8 (else the alpha byte is 0xFF)
    bool specular = false; // add the specular colour
    bool blend = false;
    D3DBLEND srcBlend = D3DBLEND_ONE;
    D3DBLEND destBlend = D3DBLEND_ZERO;
    D3DBLENDOP blendOp = D3DBLENDOP_ADD;
    // The alpha channel's (D3DRS_SEPARATEALPHABLENDENABLE, else the colour's own).
    D3DBLEND srcBlendAlpha = D3DBLEND_ONE;
    D3DBLEND destBlendAlpha = D3DBLEND_ZERO;
    D3DBLENDOP blendOpAlpha = D3DBLENDOP_ADD;
    double constant[4] = {1, 1, 1, 1}; // D3DRS_BLENDFACTOR, RGBA in [0, 1]
    uint32_t keep = 0;     // the bits of the old pixel the write mask keeps

    // Plain writes: shadeSpan's fastest lanes.
    bool plain() const { return !blend && keep == 0; }
    // The usual transparency blend, SRCALPHA and INVSRCALPHA added, alpha as colour.
    bool alphaOver() const
    {
        return blend && srcBlend == D3DBLEND_SRCALPHA && destBlend == D3DBLEND_INVSRCALPHA &&
               blendOp == D3DBLENDOP_ADD && srcBlendAlpha == srcBlend && destBlendAlpha == destBlend &&
               blendOpAlpha == blendOp;
    }
};

struct SpanJob {
    uint32_t *color;      // the target row, at the run's first pixel
    uint32_t *depth;      // the depth row at the first pixel, or null: no depth test
    int count;            // covered pixels in the run
    double e[2];          // edge values 0 and 1 at the first pixel (exact integers)
    double step[2];       // their change per pixel
    double invArea;
    double z[3];          // the vertices' depths: interpolateDepth()
    // Colours (RGBA, specular RGBA) along the run: numerator + i * step at the run's i-th
    // pixel, divided by w + i * wStep when `perspective`.
    float colorBase[8], colorStep[8];
    float w, wStep;
    bool perspective;
    uint32_t depthMax;    // 0xFFFF or 0xFFFFFF
    D3DCMPFUNC depthFunc;
    bool depthWrite;
    OutputMerge merge;
};

// Shades the run; returns the number of pixels that passed the depth test.
uint64_t shadeSpan(const SpanJob &job);

// Where a triangle's rows lie: its rows y0..y1 within the columns x0..x1 of a tile.
struct TriangleRows {
    int x0, y0, x1, y1;
    uint8_t *color;     // the target's first row
    size_t colorPitch;  // in bytes
    uint32_t *depth;    // the depth buffer's first row, or null: no depth test
    size_t depthPitch;  // in pixels
    int channels;       // the colour channels set up (4, or 7 with specular)
    double unit;        // what colours are multiplied by: 1/rhw where every vertex shares it, else 1
};

// Shades the covered run of each row (coveredRun()), as shadeSpan() would, with `job`'s
// fields that hold for the whole triangle (steps, depths, depth test, merge) already set
// and the rest set per row. One call per triangle and tile: most runs are a few pixels,
// and a call per run cost as much as its pixels. Returns the pixels that passed.
uint64_t shadeTriangle(SpanJob job, const Triangle &t, const TriangleRows &rows);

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

struct Rgba {
    double r, g, b, a;
};

// The colour factor of one blend operand; BOTH* factors are resolved by the caller.
inline Rgba blendFactor(D3DBLEND f, const Rgba &src, const Rgba &dst, const Rgba &constant)
{
    switch (f) {
    case D3DBLEND_ZERO: return {0, 0, 0, 0};
    case D3DBLEND_ONE: return {1, 1, 1, 1};
    case D3DBLEND_SRCCOLOR: return src;
    case D3DBLEND_INVSRCCOLOR: return {1 - src.r, 1 - src.g, 1 - src.b, 1 - src.a};
    case D3DBLEND_SRCALPHA: return {src.a, src.a, src.a, src.a};
    case D3DBLEND_INVSRCALPHA: return {1 - src.a, 1 - src.a, 1 - src.a, 1 - src.a};
    case D3DBLEND_DESTALPHA: return {dst.a, dst.a, dst.a, dst.a};
    case D3DBLEND_INVDESTALPHA: return {1 - dst.a, 1 - dst.a, 1 - dst.a, 1 - dst.a};
    case D3DBLEND_DESTCOLOR: return dst;
    case D3DBLEND_INVDESTCOLOR: return {1 - dst.r, 1 - dst.g, 1 - dst.b, 1 - dst.a};
    case D3DBLEND_SRCALPHASAT: {
        const double f2 = std::min(src.a, 1 - dst.a);
        return {f2, f2, f2, 1};
    }
    case D3DBLEND_BLENDFACTOR: return constant;
    case D3DBLEND_INVBLENDFACTOR: return {1 - constant.r, 1 - constant.g, 1 - constant.b, 1 - constant.a};
    default: return {0, 0, 0, 0}; // dual-source factors: not available in fixed function
    }
}

inline double blendOp(D3DBLENDOP op, double s, double fs, double d, double fd)
{
    switch (op) {
    case D3DBLENDOP_SUBTRACT: return s * fs - d * fd;
    case D3DBLENDOP_REVSUBTRACT: return d * fd - s * fs;
    case D3DBLENDOP_MIN: return std::min(s, d);
    case D3DBLENDOP_MAX: return std::max(s, d);
    default: return s * fs + d * fd;
    }
}

inline Rgba unpack(uint32_t c, bool hasAlpha)
{
    return {((c >> 16) & 0xff) / 255.0, ((c >> 8) & 0xff) / 255.0, (c & 0xff) / 255.0,
            hasAlpha ? (c >> 24) / 255.0 : 1.0};
}

// The pixel the output merger writes over `old` for a shaded colour (RGBA, specular RGB).
inline uint32_t mergePixel(uint32_t old, const double color[8], const OutputMerge &m)
{
    Rgba src = {color[0], color[1], color[2], color[3]};
    if (m.specular) {
        src.r += color[4];
        src.g += color[5];
        src.b += color[6];
    }
    src = {saturate(src.r), saturate(src.g), saturate(src.b), saturate(src.a)};
    if (m.blend) {
        const Rgba dst = unpack(old, m.alpha);
        const Rgba constant = {m.constant[0], m.constant[1], m.constant[2], m.constant[3]};
        auto factors = [&](D3DBLEND sf, D3DBLEND df, Rgba &fs, Rgba &fd) {
            if (sf == D3DBLEND_BOTHSRCALPHA || sf == D3DBLEND_BOTHINVSRCALPHA) {
                const double a = sf == D3DBLEND_BOTHSRCALPHA ? src.a : 1 - src.a;
                fs = {a, a, a, a};
                fd = {1 - a, 1 - a, 1 - a, 1 - a};
            } else {
                fs = blendFactor(sf, src, dst, constant);
                fd = blendFactor(df, src, dst, constant);
            }
        };
        Rgba fs, fd, fsA, fdA;
        factors(m.srcBlend, m.destBlend, fs, fd);
        factors(m.srcBlendAlpha, m.destBlendAlpha, fsA, fdA);
        src = {blendOp(m.blendOp, src.r, fs.r, dst.r, fd.r), blendOp(m.blendOp, src.g, fs.g, dst.g, fd.g),
               blendOp(m.blendOp, src.b, fs.b, dst.b, fd.b), blendOp(m.blendOpAlpha, src.a, fsA.a, dst.a, fdA.a)};
    }
    // X8R8G8B8 has no alpha to keep: its byte is written as 0xFF.
    const uint32_t value = ((m.alpha ? toByte(src.a) : 0xFFu) << 24) | (toByte(src.r) << 16) |
                           (toByte(src.g) << 8) | toByte(src.b);
    return (old & m.keep) | (value & ~m.keep);
}

} // namespace d3d9emu::backend::cpu
