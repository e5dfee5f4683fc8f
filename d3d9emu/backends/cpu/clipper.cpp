#include "backends/cpu/clipper.h"

#include <algorithm>

namespace d3d9emu::backend::cpu {

void Clipper::setViewport(float width, float height)
{
    kx_ = 1.0f + 2.0f * kGuardBandPixels / std::max(width, 1.0f);
    ky_ = 1.0f + 2.0f * kGuardBandPixels / std::max(height, 1.0f);
}

void Clipper::setUserPlanes(unsigned mask, const float planes[kMaxClipPlanes][4])
{
    planes_ = 0x3F | (mask & ((1u << kMaxClipPlanes) - 1)) << 6;
    std::copy(&planes[0][0], &planes[0][0] + 4 * kMaxClipPlanes, &user_[0][0]);
}

unsigned Clipper::outcode(const ClipVertex &v) const
{
    unsigned code = 0;
    for (unsigned m = planes_; m; m &= m - 1) { // the enabled planes only: six without user planes
        const unsigned p = unsigned(__builtin_ctz(m));
        if (!(distance(p, v) >= 0.0f)) code |= 1u << p;
    }
    return code;
}

ClipVertex lerp(const ClipVertex &a, const ClipVertex &b, float t)
{
    ClipVertex r;
    r.x = a.x + (b.x - a.x) * t;
    r.y = a.y + (b.y - a.y) * t;
    r.z = a.z + (b.z - a.z) * t;
    r.w = a.w + (b.w - a.w) * t;
    for (int i = 0; i < 8; ++i) r.color[i] = a.color[i] + (b.color[i] - a.color[i]) * t;
    // The texture coordinates' floats hold the surface too, when that is what the draw has.
    for (unsigned s = 0; s < kMaxTextureStages; ++s)
        for (int i = 0; i < 4; ++i) r.tex[s][i] = a.tex[s][i] + (b.tex[s][i] - a.tex[s][i]) * t;
    return r;
}

unsigned Clipper::clipTriangle(const ClipVertex &a, const ClipVertex &b, const ClipVertex &c,
                               ClipVertex out[kMaxClippedVertices], unsigned kinds) const
{
    ClipVertex bufferA[kMaxClippedVertices], bufferB[kMaxClippedVertices];
    ClipVertex *in = bufferA, *next = bufferB;
    in[0] = a;
    in[1] = b;
    in[2] = c;
    unsigned count = 3;
    const unsigned codes = (outcode(a) | outcode(b) | outcode(c)) & kinds;
    for (unsigned p = 0; p < kClipPlanes && count > 0; ++p) {
        if (!(codes & (1u << p))) continue;
        unsigned n = 0;
        for (unsigned i = 0; i < count; ++i) {
            const ClipVertex &cur = in[i], &nxt = in[(i + 1) % count];
            const float dc = distance(p, cur), dn = distance(p, nxt);
            const bool curIn = dc >= 0.0f, nxtIn = dn >= 0.0f;
            // A plane adds at most one vertex to a convex polygon; rounding at extreme
            // coordinates can make one that is not quite convex, so both writes are bounded.
            if (curIn && n < kMaxClippedVertices) next[n++] = cur;
            if (curIn != nxtIn && n < kMaxClippedVertices) next[n++] = lerp(cur, nxt, dc / (dc - dn));
        }
        count = n;
        std::swap(in, next);
    }
    std::copy(in, in + count, out);
    return count;
}

bool Clipper::clipLine(ClipVertex &a, ClipVertex &b, unsigned kinds) const
{
    float t0 = 0.0f, t1 = 1.0f;
    for (unsigned p = 0; p < kClipPlanes; ++p) {
        if (!((planes_ & kinds) >> p & 1)) continue;
        const float da = distance(p, a), db = distance(p, b);
        if (da >= 0.0f && db >= 0.0f) continue;
        if (!(da >= 0.0f) && !(db >= 0.0f)) return false;
        const float t = da / (da - db);
        if (da < 0.0f) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
    }
    if (!(t0 <= t1)) return false;
    const ClipVertex a0 = a;
    if (t0 > 0.0f) a = lerp(a0, b, t0);
    if (t1 < 1.0f) b = lerp(a0, b, t1);
    return true;
}

} // namespace d3d9emu::backend::cpu
