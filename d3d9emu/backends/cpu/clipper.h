// Clipper: cuts primitives in homogeneous clip space against the near (z >= 0) and far
// (z <= w) planes and a guard band in x and y that keeps screen coordinates far inside
// the rasteriser's fixed-point range. Pixels outside the viewport are left to the
// rasteriser's clip rectangle, so the guard band never changes which pixels are drawn.
#pragma once

#include "backends/cpu/vertex_processor.h"

namespace d3d9emu::backend::cpu {

constexpr float kGuardBandPixels = 8192.0f;
constexpr unsigned kMaxClippedVertices = 3 + 6;

class Clipper {
public:
    // The guard band in clip-space units for a viewport of this size.
    void setViewport(float width, float height);

    // Bit k set: the vertex is outside plane k.
    unsigned outcode(const ClipVertex &v) const;

    // Clips the triangle; returns the vertex count (0 when nothing is left) of a convex
    // polygon with the triangle's winding.
    unsigned clipTriangle(const ClipVertex &a, const ClipVertex &b, const ClipVertex &c,
                          ClipVertex out[kMaxClippedVertices]) const;
    // Clips a segment in place; false when nothing is left.
    bool clipLine(ClipVertex &a, ClipVertex &b) const;

private:
    // Signed distance to plane k (near, far, left, right, bottom, top); >= 0 inside.
    // Inline: outcode() runs it for every vertex of every draw.
    float distance(unsigned plane, const ClipVertex &v) const
    {
        switch (plane) {
        case 0: return v.z;
        case 1: return v.w - v.z;
        case 2: return v.x + kx_ * v.w;
        case 3: return kx_ * v.w - v.x;
        case 4: return v.y + ky_ * v.w;
        default: return ky_ * v.w - v.y;
        }
    }

    float kx_ = 1.0f, ky_ = 1.0f;
};

ClipVertex lerp(const ClipVertex &a, const ClipVertex &b, float t);

} // namespace d3d9emu::backend::cpu
