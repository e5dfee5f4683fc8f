// Clipper: cuts primitives in homogeneous clip space against the near (z >= 0) and far
// (z <= w) planes, a guard band in x and y that keeps screen coordinates far inside
// the rasteriser's fixed-point range, and the draw's user clip planes. Pixels outside the
// viewport are left to the rasteriser's clip rectangle, so the guard band never changes
// which pixels are drawn.
#pragma once

#include "backends/cpu/vertex_processor.h"

namespace d3d9emu::backend::cpu {

constexpr float kGuardBandPixels = 8192.0f;
constexpr unsigned kClipPlanes = 6 + kMaxClipPlanes; // the frustum's six, then the user's
constexpr unsigned kMaxClippedVertices = 3 + kClipPlanes;
constexpr unsigned kFrustumPlanes = 0x3F, kUserPlanes = 0xFC0; // bits of the two kinds

class Clipper {
public:
    // The guard band in clip-space units for a viewport of this size.
    void setViewport(float width, float height);
    // The user planes of a draw: bit i of `mask` enables planes[i] (clip space).
    void setUserPlanes(unsigned mask, const float planes[kMaxClipPlanes][4]);

    // Bit k set: the vertex is outside plane k.
    unsigned outcode(const ClipVertex &v) const;

    // Clips the triangle; returns the vertex count (0 when nothing is left) of a convex
    // polygon with the triangle's winding. `kinds`: the planes clipped against.
    unsigned clipTriangle(const ClipVertex &a, const ClipVertex &b, const ClipVertex &c,
                          ClipVertex out[kMaxClippedVertices], unsigned kinds = kFrustumPlanes | kUserPlanes) const;
    // Clips a segment in place; false when nothing is left.
    bool clipLine(ClipVertex &a, ClipVertex &b, unsigned kinds = kFrustumPlanes | kUserPlanes) const;

private:
    // Signed distance to plane k (near, far, left, right, bottom, top, then the user's);
    // >= 0 inside. Inline: outcode() runs it for every vertex of every draw.
    float distance(unsigned plane, const ClipVertex &v) const
    {
        switch (plane) {
        case 0: return v.z;
        case 1: return v.w - v.z;
        case 2: return v.x + kx_ * v.w;
        case 3: return kx_ * v.w - v.x;
        case 4: return v.y + ky_ * v.w;
        case 5: return ky_ * v.w - v.y;
        default: {
            const float *q = user_[plane - 6];
            return q[0] * v.x + q[1] * v.y + q[2] * v.z + q[3] * v.w;
        }
        }
    }

    float kx_ = 1.0f, ky_ = 1.0f;
    unsigned planes_ = 0x3F; // bit k: plane k is clipped against
    float user_[kMaxClipPlanes][4] = {};
};

ClipVertex lerp(const ClipVertex &a, const ClipVertex &b, float t);

} // namespace d3d9emu::backend::cpu
