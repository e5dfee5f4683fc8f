#include "backends/cpu/texture_sampler.h"

#include <algorithm>
#include <cmath>

namespace d3d9emu::backend::cpu {

CpuTexture::CpuTexture(const TextureDesc &desc) : Texture(desc), levels_(desc.levels)
{
    for (unsigned l = 0; l < desc.levels; ++l) levels_[l].assign(size_t(width(l)) * height(l), 0xFF000000u);
}

void CpuTexture::update(unsigned level, const uint32_t *argb)
{
    if (level < levels_.size()) std::copy(argb, argb + levels_[level].size(), levels_[level].begin());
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

inline Rgba4 texel(const CpuTexture &t, unsigned level, const SamplerState &s, int64_t x, int64_t y)
{
    const int32_t w = int32_t(t.width(level)), h = int32_t(t.height(level));
    const int32_t ax = address(s.addressU, x, w), ay = address(s.addressV, y, h);
    const uint32_t p = ax < 0 || ay < 0 ? s.border : t.pixels(level)[size_t(ay) * w + ax];
    constexpr float k = 1.0f / 255.0f;
    return {{float((p >> 16) & 0xFF) * k, float((p >> 8) & 0xFF) * k, float(p & 0xFF) * k, float(p >> 24) * k}};
}

Rgba4 filtered(const CpuTexture &t, unsigned level, const SamplerState &s, D3DTEXTUREFILTERTYPE filter, float u,
               float v)
{
    const float x = u * float(t.width(level)), y = v * float(t.height(level));
    if (filter != D3DTEXF_LINEAR) return texel(t, level, s, floorIndex(x), floorIndex(y));
    const float fx = x - 0.5f, fy = y - 0.5f;
    const int64_t x0 = floorIndex(fx), y0 = floorIndex(fy);
    const float ax = std::isfinite(fx) ? fx - std::floor(fx) : 0.0f, ay = std::isfinite(fy) ? fy - std::floor(fy) : 0.0f;
    const Rgba4 a = texel(t, level, s, x0, y0), b = texel(t, level, s, x0 + 1, y0);
    const Rgba4 c = texel(t, level, s, x0, y0 + 1), d = texel(t, level, s, x0 + 1, y0 + 1);
    Rgba4 r;
    for (int ch = 0; ch < 4; ++ch) {
        const float top = a.c[ch] + (b.c[ch] - a.c[ch]) * ax;
        const float bottom = c.c[ch] + (d.c[ch] - c.c[ch]) * ax;
        r.c[ch] = top + (bottom - top) * ay;
    }
    return r;
}

} // namespace

void sampleTexture(const CpuTexture &t, const SamplerState &s, const float *u, const float *v, const float *lod,
                   unsigned n, float out[4][kPixelBatch])
{
    const unsigned last = t.desc().levels - 1;
    const float base = float(std::min(s.maxMipLevel, last));
    const bool mips = s.mipFilter != D3DTEXF_NONE && last > 0;
    for (unsigned i = 0; i < n; ++i) {
        // The level of detail after bias, clamped as a Vulkan sampler clamps it (without
        // mip filtering: to the base level, a quarter level above deciding magnification).
        float l = lod[i] + s.lodBias;
        if (!(l == l)) l = 0.0f;
        l = std::clamp(l, base, mips ? float(last) : base + 0.25f);
        const D3DTEXTUREFILTERTYPE filter = l <= 0.0f ? s.magFilter : s.minFilter;
        Rgba4 r;
        if (!mips) {
            r = filtered(t, unsigned(base), s, filter, u[i], v[i]);
        } else if (s.mipFilter == D3DTEXF_POINT) {
            const unsigned level = std::min(last, unsigned(std::max(0.0f, std::ceil(l + 0.5f) - 1.0f)));
            r = filtered(t, level, s, filter, u[i], v[i]);
        } else {
            const unsigned d = std::min(last, unsigned(std::floor(l)));
            const float f = l - float(d);
            r = filtered(t, d, s, filter, u[i], v[i]);
            if (d < last && f > 0.0f) {
                const Rgba4 r2 = filtered(t, d + 1, s, filter, u[i], v[i]);
                for (int ch = 0; ch < 4; ++ch) r.c[ch] += (r2.c[ch] - r.c[ch]) * f;
            }
        }
        for (int ch = 0; ch < 4; ++ch) out[ch][i] = r.c[ch];
    }
}

} // namespace d3d9emu::backend::cpu
