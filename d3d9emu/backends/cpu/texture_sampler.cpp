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
    default: // WRAP; a power of two (nearly every texture) by a mask, not two divisions
        return (n & (n - 1)) == 0 ? int32_t(i & (n - 1)) : int32_t(((i % n) + n) % n);
    }
}

// floor() of a texel coordinate as an integer, with NaN and huge values kept in range.
// (By truncation: without SSE4.1, the default build's floorf is a call.)
inline int64_t floorIndex(float x)
{
    if (!(x > -1e9f)) return x != x ? 0 : -1000000000;
    if (x > 1e9f) return 1000000000;
    const int64_t i = int64_t(x); // a float's integer part is a float: float(i) is exact
    return float(i) > x ? i - 1 : i;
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

// One level of one image, as the filter reads it.
struct Level {
    const SamplerState &sampler;
    const uint32_t *pixels;
    int32_t w, h, d;
    bool volume, depth;

    Level(const CpuTexture &t, const SamplerState &s, unsigned face, unsigned level)
        : sampler(s), pixels(t.pixels(face, level)), w(int32_t(t.width(level))),
          h(int32_t(t.height(level))), d(int32_t(t.depth(level))), volume(t.desc().kind == TextureKind::Volume),
          depth(t.desc().kind == TextureKind::Depth)
    {
    }

    // A 2D level's texel as stored, at addressed indices (either -1: the border).
    uint32_t stored(int32_t ax, int32_t ay) const
    {
        return ax < 0 || ay < 0 ? sampler.border : pixels[size_t(ay) * size_t(w) + size_t(ax)];
    }

    // The texel at addressed indices (any of them -1: the border); `ref`: a Depth
    // texture's reference depth, already clamped.
    Rgba4 texel(int32_t ax, int32_t ay, int32_t az, float ref) const
    {
        if (ax < 0 || ay < 0 || az < 0) return depth ? compared(ref, unpack(sampler.border).c[0]) : unpack(sampler.border);
        const uint32_t p = pixels[(size_t(az) * size_t(h) + size_t(ay)) * size_t(w) + size_t(ax)];
        if (!depth) return unpack(p);
        float z01;
        std::memcpy(&z01, &p, 4);
        return compared(ref, z01);
    }
};

// The texel a point filter reads along one axis at texel coordinate x, addressed.
inline int32_t nearestTap(D3DTEXTUREADDRESS mode, float x, int32_t n) { return address(mode, floorIndex(x), n); }

// The two texels a linear filter reads along one axis at texel coordinate x, addressed,
// and the weight of the second.
struct AxisTaps {
    int32_t first, second;
    float weight;
};

inline AxisTaps linearTaps(D3DTEXTUREADDRESS mode, float x, int32_t n)
{
    const float f = x - 0.5f;
    const int64_t i0 = floorIndex(f);
    // f - floor(f); 0 where f is not finite, and beyond 1e9, where f is a whole number.
    const float a = f > -1e9f && f <= 1e9f ? f - float(i0) : 0.0f;
    return {address(mode, i0, n), address(mode, i0 + 1, n), a};
}

Rgba4 filtered(const Level &l, D3DTEXTUREFILTERTYPE filter, float u, float v, float w)
{
    const SamplerState &s = l.sampler;
    const float x = u * float(l.w), y = v * float(l.h);
    const float z = l.volume ? w * float(l.d) : 0.0f;
    const float ref = w >= 0.0f ? std::min(w, 1.0f) : 0.0f; // (a Depth texture's)
    if (filter != D3DTEXF_LINEAR)
        return l.texel(nearestTap(s.addressU, x, l.w), nearestTap(s.addressV, y, l.h),
                       l.volume ? nearestTap(s.addressW, z, l.d) : 0, ref);
    const AxisTaps tx = linearTaps(s.addressU, x, l.w), ty = linearTaps(s.addressV, y, l.h);
    const AxisTaps tz = l.volume ? linearTaps(s.addressW, z, l.d) : AxisTaps{0, 0, 0.0f};
    const float ax = tx.weight, ay = ty.weight, az = tz.weight;
    Rgba4 r{};
    for (int dz = 0; dz < (l.volume ? 2 : 1); ++dz) {
        const int32_t za = dz ? tz.second : tz.first;
        const Rgba4 a = l.texel(tx.first, ty.first, za, ref), b = l.texel(tx.second, ty.first, za, ref);
        const Rgba4 c = l.texel(tx.first, ty.second, za, ref), d = l.texel(tx.second, ty.second, za, ref);
        const float wz = l.volume ? (dz ? az : 1.0f - az) : 1.0f;
        for (int ch = 0; ch < 4; ++ch) {
            const float top = a.c[ch] + (b.c[ch] - a.c[ch]) * ax;
            const float bottom = c.c[ch] + (d.c[ch] - c.c[ch]) * ax;
            r.c[ch] += (top + (bottom - top) * ay) * wz;
        }
    }
    return r;
}

// A batch's footprints on one level each: the four texels of a bilinear filter and the
// weights of the right and lower ones, or a point's texel four times with weights 0
// (which the lerps of filterFootprints return exactly: the same bits as one texel).
struct Footprints {
    uint32_t texel[4][kPixelBatch]; // top-left, top-right, bottom-left, bottom-right
    float ax[kPixelBatch], ay[kPixelBatch];

    void setPoint(unsigned i, uint32_t p)
    {
        for (auto &t : texel) t[i] = p;
        ax[i] = ay[i] = 0.0f;
    }
};

// Pixel i's footprint at (u, v) on a 2D level (a plain texture's or a cube face's).
void footprint(const Level &l, D3DTEXTUREFILTERTYPE filter, float u, float v, Footprints &f, unsigned i)
{
    const SamplerState &s = l.sampler;
    const float x = u * float(l.w), y = v * float(l.h);
    if (filter != D3DTEXF_LINEAR) {
        f.setPoint(i, l.stored(nearestTap(s.addressU, x, l.w), nearestTap(s.addressV, y, l.h)));
        return;
    }
    const AxisTaps tx = linearTaps(s.addressU, x, l.w), ty = linearTaps(s.addressV, y, l.h);
    f.ax[i] = tx.weight, f.ay[i] = ty.weight;
    f.texel[0][i] = l.stored(tx.first, ty.first), f.texel[1][i] = l.stored(tx.second, ty.first);
    f.texel[2][i] = l.stored(tx.first, ty.second), f.texel[3][i] = l.stored(tx.second, ty.second);
}

// The footprints filtered, channel by channel over the batch: loops the compiler puts on
// vectors, with the arithmetic of filtered() in its order (so the same bits).
void filterFootprints(const Footprints &f, unsigned n, float out[4][kPixelBatch])
{
    constexpr float k = 1.0f / 255.0f;
    for (int ch = 0; ch < 4; ++ch) {
        const unsigned shift = ch == 3 ? 24 : unsigned(16 - 8 * ch);
        for (unsigned i = 0; i < n; ++i) {
            const float a = float((f.texel[0][i] >> shift) & 0xFF) * k, b = float((f.texel[1][i] >> shift) & 0xFF) * k;
            const float c = float((f.texel[2][i] >> shift) & 0xFF) * k, d = float((f.texel[3][i] >> shift) & 0xFF) * k;
            const float top = a + (b - a) * f.ax[i];
            const float bottom = c + (d - c) * f.ax[i];
            out[ch][i] = top + (bottom - top) * f.ay[i];
        }
    }
}

} // namespace

bool readsLevelOfDetail(const CpuTexture &t, const SamplerState &s)
{
    const auto linear = [](D3DTEXTUREFILTERTYPE f) { return f == D3DTEXF_LINEAR; }; // anything else is point
    return (s.mipFilter != D3DTEXF_NONE && t.desc().levels > 1) || linear(s.magFilter) != linear(s.minFilter);
}

void sampleTexture(const CpuTexture &t, const SamplerState &s, const TexelCoords &at, unsigned n,
                   float out[4][kPixelBatch])
{
    const unsigned last = t.desc().levels - 1;
    const float base = float(std::min(s.maxMipLevel, last));
    const bool mips = s.mipFilter != D3DTEXF_NONE && last > 0;
    const bool planar = t.desc().kind == TextureKind::Flat || t.desc().kind == TextureKind::Cube;
    const Level baseLevel(t, s, 0, unsigned(base)); // every pixel's without mips (but on a cube)
    // 2D levels: each pixel's footprints first (one level, or the two a linear mip filter
    // blends by `mix`), then the filtering of the whole batch.
    // Not zeroed (a batch is often a few pixels of a row): the loop sets pixels [0, n) of
    // both, which GCC cannot tell.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    Footprints near, far;
    float mix[kPixelBatch];
    bool blends = false;
    for (unsigned i = 0; i < n; ++i) {
        // The level of detail after bias, clamped as a Vulkan sampler clamps it (without
        // mip filtering: to the base level, a quarter level above deciding magnification).
        float l = at.lod[i] + s.lodBias;
        if (!(l == l)) l = 0.0f;
        l = std::clamp(l, base, mips ? float(last) : base + 0.25f);
        const D3DTEXTUREFILTERTYPE filter = l <= 0.0f ? s.magFilter : s.minFilter;
        const unsigned face = at.face ? at.face[i] : 0;
        const float u = at.u[i], v = at.v[i], w = at.w ? at.w[i] : 0.0f;
        unsigned level = unsigned(base);
        float f = 0.0f; // the next level's weight
        if (mips && s.mipFilter == D3DTEXF_POINT) {
            level = std::min(last, unsigned(std::max(0.0f, std::ceil(l + 0.5f) - 1.0f)));
        } else if (mips) {
            level = std::min(last, unsigned(l)); // floor: l is finite and at least 0 here
            f = level < last && l - float(level) > 0.0f ? l - float(level) : 0.0f;
        }
        if (planar) {
            footprint(face || level != unsigned(base) ? Level(t, s, face, level) : baseLevel, filter, u, v, near, i);
            mix[i] = f;
            if (f > 0.0f) footprint(Level(t, s, face, level + 1), filter, u, v, far, i), blends = true;
            else far.setPoint(i, 0);
            continue;
        }
        Rgba4 r = filtered(Level(t, s, face, level), filter, u, v, w); // a volume's or a Depth texture's
        if (f > 0.0f) {
            const Rgba4 r2 = filtered(Level(t, s, face, level + 1), filter, u, v, w);
            for (int ch = 0; ch < 4; ++ch) r.c[ch] += (r2.c[ch] - r.c[ch]) * f;
        }
        for (int ch = 0; ch < 4; ++ch) out[ch][i] = r.c[ch];
    }
    if (!planar) return;
    filterFootprints(near, n, out);
#pragma GCC diagnostic pop
    if (!blends) return;
    float next[4][kPixelBatch];
    filterFootprints(far, n, next);
    for (int ch = 0; ch < 4; ++ch)
        for (unsigned i = 0; i < n; ++i) out[ch][i] += (next[ch][i] - out[ch][i]) * mix[i];
}

} // namespace d3d9emu::backend::cpu
