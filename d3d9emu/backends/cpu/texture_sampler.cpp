#include "backends/cpu/texture_sampler.h"
#include "formats/texture_formats.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace d3d9emu::backend::cpu {

CpuTexture::CpuTexture(const TextureDesc &desc) : Texture(desc), images_(imagesOf(desc.kind) * desc.levels)
{
    for (unsigned i = 0; i < images_.size(); ++i) {
        const unsigned l = i % desc.levels;
        // Opaque black, or depth 0 (the float 0.0's bits): what a new surface holds.
        images_[i].assign(size_t(width(l)) * height(l) * depth(l), desc.kind == TextureKind::Depth ? 0u : 0xFF000000u);
    }
}

void CpuTexture::update(unsigned image, unsigned level, const uint32_t *argb)
{
    if (image >= imagesOf(desc_.kind) || level >= desc_.levels) return;
    std::vector<uint32_t> &dst = images_[image * desc_.levels + level];
    std::copy(argb, argb + dst.size(), dst.begin());
}

void CpuTexture::generateSublevels(unsigned image)
{
    if (image >= imagesOf(desc_.kind) || desc_.kind == TextureKind::Volume || desc_.kind == TextureKind::Depth) return;
    for (unsigned l = 1; l < desc_.levels; ++l)
        images_[image * desc_.levels + l] = halveArgb(images_[image * desc_.levels + l - 1], width(l - 1), height(l - 1));
}

CubeCoords cubeCoords(const double dir[3], const double *dx, const double *dy)
{
    const double ax = std::fabs(dir[0]), ay = std::fabs(dir[1]), az = std::fabs(dir[2]);
    // The major axis, and the face's (s, t) axes as D3D9's (and Vulkan's) table has them.
    int major, sAxis, tAxis;
    double sSign, tSign;
    unsigned face;
    if (ax >= ay && ax >= az) {
        major = 0, sAxis = 2, tAxis = 1, tSign = -1.0;
        face = dir[0] >= 0.0 ? 0 : 1;
        sSign = dir[0] >= 0.0 ? -1.0 : 1.0;
    } else if (ay >= az) {
        major = 1, sAxis = 0, tAxis = 2, sSign = 1.0;
        face = dir[1] >= 0.0 ? 2 : 3;
        tSign = dir[1] >= 0.0 ? 1.0 : -1.0;
    } else {
        major = 2, sAxis = 0, tAxis = 1, tSign = -1.0;
        face = dir[2] >= 0.0 ? 4 : 5;
        sSign = dir[2] >= 0.0 ? 1.0 : -1.0;
    }
    const double msign = dir[major] >= 0.0 ? 1.0 : -1.0;
    const double m = std::fabs(dir[major]);
    const double sc = sSign * dir[sAxis], tc = tSign * dir[tAxis];
    CubeCoords r{face, 0.5, 0.5, 0, 0, 0, 0};
    if (!(m > 0.0) || !std::isfinite(m)) return r; // the zero vector (or NaN): the face's centre
    r.u = 0.5 * (sc / m + 1.0);
    r.v = 0.5 * (tc / m + 1.0);
    auto derive = [&](const double *d, double &du, double &dv) {
        if (!d) return;
        const double dm = msign * d[major];
        du = 0.5 * (sSign * d[sAxis] * m - sc * dm) / (m * m);
        dv = 0.5 * (tSign * d[tAxis] * m - tc * dm) / (m * m);
    };
    derive(dx, r.dudx, r.dvdx);
    derive(dy, r.dudy, r.dvdy);
    return r;
}

namespace {

// A texel index through an address mode; -1 means the border colour.
inline int32_t address(D3DTEXTUREADDRESS mode, int64_t i, int32_t n)
{
    switch (mode) {
    case D3DTADDRESS_MIRROR: {
        const int64_t m = ((i % (2 * n)) + 2 * n) % (2 * n);
        return int32_t(m < n ? m : 2 * n - 1 - m);
    }
    case D3DTADDRESS_CLAMP: return int32_t(std::clamp<int64_t>(i, 0, n - 1));
    case D3DTADDRESS_BORDER: return i < 0 || i >= n ? -1 : int32_t(i);
    case D3DTADDRESS_MIRRORONCE: return int32_t(std::clamp<int64_t>(i < 0 ? -i - 1 : i, 0, n - 1));
    default: return int32_t(((i % n) + n) % n); // WRAP
    }
}

// floor() of a texel coordinate as an integer, with NaN and huge values kept in range.
inline int64_t floorIndex(float x)
{
    if (!(x > -1e9f)) return x != x ? 0 : -1000000000;
    if (x > 1e9f) return 1000000000;
    return int64_t(std::floor(x));
}

struct Rgba4 {
    float c[4];
};

inline Rgba4 unpack(uint32_t p)
{
    constexpr float k = 1.0f / 255.0f;
    return {{float((p >> 16) & 0xFF) * k, float((p >> 8) & 0xFF) * k, float(p & 0xFF) * k, float(p >> 24) * k}};
}

// A Depth texture's texel against the reference depth: 1 where the reference is at most
// the texel's depth (the border's: its red).
inline Rgba4 compared(float ref, float depth)
{
    const float r = ref <= depth ? 1.0f : 0.0f;
    return {{r, r, r, r}};
}

// `ref`: a Depth texture's reference depth, already clamped.
inline Rgba4 texel(const CpuTexture &t, unsigned level, const SamplerState &s, unsigned face, int64_t x, int64_t y,
                   int64_t z, float ref)
{
    const int32_t w = int32_t(t.width(level)), h = int32_t(t.height(level)), d = int32_t(t.depth(level));
    const int32_t ax = address(s.addressU, x, w), ay = address(s.addressV, y, h);
    const int32_t az = t.desc().kind == TextureKind::Volume ? address(s.addressW, z, d) : 0;
    const bool depth = t.desc().kind == TextureKind::Depth;
    if (ax < 0 || ay < 0 || az < 0) return depth ? compared(ref, unpack(s.border).c[0]) : unpack(s.border);
    const uint32_t p = t.pixels(face, level)[(size_t(az) * h + size_t(ay)) * w + size_t(ax)];
    if (!depth) return unpack(p);
    float z01;
    std::memcpy(&z01, &p, 4);
    return compared(ref, z01);
}

// A coordinate's texel below the sample point and the weight of the one above it.
inline void linearTaps(float x, int64_t &i0, float &a)
{
    const float f = x - 0.5f;
    i0 = floorIndex(f);
    a = std::isfinite(f) ? f - std::floor(f) : 0.0f;
}

Rgba4 filtered(const CpuTexture &t, unsigned level, const SamplerState &s, D3DTEXTUREFILTERTYPE filter, unsigned face,
               float u, float v, float w)
{
    const bool volume = t.desc().kind == TextureKind::Volume;
    const float x = u * float(t.width(level)), y = v * float(t.height(level));
    const float z = volume ? w * float(t.depth(level)) : 0.0f;
    const float ref = w >= 0.0f ? std::min(w, 1.0f) : 0.0f; // (a Depth texture's)
    if (filter != D3DTEXF_LINEAR) return texel(t, level, s, face, floorIndex(x), floorIndex(y), floorIndex(z), ref);
    int64_t x0, y0, z0 = 0;
    float ax, ay, az = 0.0f;
    linearTaps(x, x0, ax);
    linearTaps(y, y0, ay);
    if (volume) linearTaps(z, z0, az);
    Rgba4 r{};
    for (int dz = 0; dz < (volume ? 2 : 1); ++dz) {
        const Rgba4 a = texel(t, level, s, face, x0, y0, z0 + dz, ref);
        const Rgba4 b = texel(t, level, s, face, x0 + 1, y0, z0 + dz, ref);
        const Rgba4 c = texel(t, level, s, face, x0, y0 + 1, z0 + dz, ref);
        const Rgba4 d = texel(t, level, s, face, x0 + 1, y0 + 1, z0 + dz, ref);
        const float wz = volume ? (dz ? az : 1.0f - az) : 1.0f;
        for (int ch = 0; ch < 4; ++ch) {
            const float top = a.c[ch] + (b.c[ch] - a.c[ch]) * ax;
            const float bottom = c.c[ch] + (d.c[ch] - c.c[ch]) * ax;
            r.c[ch] += (top + (bottom - top) * ay) * wz;
        }
    }
    return r;
}

} // namespace

void sampleTexture(const CpuTexture &t, const SamplerState &s, const TexelCoords &at, unsigned n,
                   float out[4][kPixelBatch])
{
    const unsigned last = t.desc().levels - 1;
    const float base = float(std::min(s.maxMipLevel, last));
    const bool mips = s.mipFilter != D3DTEXF_NONE && last > 0;
    for (unsigned i = 0; i < n; ++i) {
        // The level of detail after bias, clamped as a Vulkan sampler clamps it (without
        // mip filtering: to the base level, a quarter level above deciding magnification).
        float l = at.lod[i] + s.lodBias;
        if (!(l == l)) l = 0.0f;
        l = std::clamp(l, base, mips ? float(last) : base + 0.25f);
        const D3DTEXTUREFILTERTYPE filter = l <= 0.0f ? s.magFilter : s.minFilter;
        const unsigned face = at.face ? at.face[i] : 0;
        const float u = at.u[i], v = at.v[i], w = at.w ? at.w[i] : 0.0f;
        Rgba4 r;
        if (!mips) {
            r = filtered(t, unsigned(base), s, filter, face, u, v, w);
        } else if (s.mipFilter == D3DTEXF_POINT) {
            const unsigned level = std::min(last, unsigned(std::max(0.0f, std::ceil(l + 0.5f) - 1.0f)));
            r = filtered(t, level, s, filter, face, u, v, w);
        } else {
            const unsigned d = std::min(last, unsigned(std::floor(l)));
            const float f = l - float(d);
            r = filtered(t, d, s, filter, face, u, v, w);
            if (d < last && f > 0.0f) {
                const Rgba4 r2 = filtered(t, d + 1, s, filter, face, u, v, w);
                for (int ch = 0; ch < 4; ++ch) r.c[ch] += (r2.c[ch] - r.c[ch]) * f;
            }
        }
        for (int ch = 0; ch < 4; ++ch) out[ch][i] = r.c[ch];
    }
}

} // namespace d3d9emu::backend::cpu
