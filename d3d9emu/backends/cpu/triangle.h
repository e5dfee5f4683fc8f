// A triangle as the rasteriser sets it up: fixed-point edge functions, its bounds, and
// what its pixels interpolate.
#pragma once

#include <algorithm>
#include <cstdint>

namespace d3d9emu::backend::cpu {

struct Triangle {
    Triangle() {} // members are set by Rasterizer::addTriangle(), not zeroed first
    int32_t minX, minY, maxX, maxY; // inclusive pixel bounds, inside the clip rectangle
    int64_t a[3], b[3], c[3];       // edge k: E = a*X + b*Y + c at pixel (X, Y)
    int64_t bias[3];                // 0 for top and left edges, -1 otherwise
    double invArea;
    double z[3];
    double rhw[3];
    double attr[3][8]; // colours times rhw, for perspective correction (flat: v0's colours)
    bool flat;
    bool ccw;             // counter-clockwise on screen: two-sided stencil's other face
    int32_t surface = -1; // per-pixel lighting: index into its part's surfaces
    int32_t coords = -1;  // texture stages: index into its part's coords
};

// Narrows [x0, x1] to the pixels of row y inside the triangle: where every edge value
// plus its bias (0 on top and left edges) is >= 0. Exact integer arithmetic, so the run
// is the pixels a per-pixel test would pick; false if none.
inline bool coveredRun(const Triangle &t, int y, int &x0, int &x1)
{
    const int64_t from = x0;
    for (int k = 0; k < 3; ++k) {
        // E(from + d) = e + a * d
        const int64_t e = t.a[k] * from + t.b[k] * y + t.c[k] + t.bias[k], a = t.a[k];
        if (a == 0) {
            if (e < 0) return false;
        } else if (a > 0) {
            if (e < 0) x0 = int(std::max<int64_t>(x0, from + (-e + a - 1) / a)); // d >= ceil(-e / a)
        } else {
            if (e < 0) return false; // decreasing from a negative value
            x1 = int(std::min<int64_t>(x1, from + e / -a)); // d <= floor(e / -a)
        }
    }
    return x0 <= x1;
}

} // namespace d3d9emu::backend::cpu
