// Textures of the CPU backend and D3D9's sampling of them: texel centres at half-texel
// offsets (texel i covers [i, i+1) / size), the five address modes, point and linear
// filters, and mip selection from the level of detail the rasteriser works out. A cube's
// faces are sampled each as a 2D texture, by the address modes: D3D9's filter stays on the
// face the direction picks (it is not seamless). A Depth texture's texels are compared
// with the reference depth w before filtering, as backend.h's TextureKind says.
#pragma once

#include "backends/backend.h"

#include <cstdint>
#include <vector>

namespace d3d9emu::backend::cpu {

class CpuTexture final : public Texture {
public:
    explicit CpuTexture(const TextureDesc &desc);
    void update(unsigned image, unsigned level, const uint32_t *argb) override;
    void generateSublevels(unsigned image) override;

    uint32_t width(unsigned level) const { return std::max(1u, desc_.width >> level); }
    uint32_t height(unsigned level) const { return std::max(1u, desc_.height >> level); }
    uint32_t depth(unsigned level) const { return std::max(1u, desc_.depth >> level); }
    const uint32_t *pixels(unsigned image, unsigned level) const { return images_[image * desc_.levels + level].data(); }

private:
    std::vector<std::vector<uint32_t>> images_; // by image, then level
};

constexpr unsigned kPixelBatch = 64;

// The coordinates of a batch of pixels for one texture: (u, v) on a cube's face `face`, or
// (u, v, w) in a volume; `lod` is log2 of texels per pixel, before the sampler's bias.
struct TexelCoords {
    const float *u, *v, *w;
    const uint8_t *face;
    const float *lod;
};

// Whether sampling reads the level of detail: to pick a mip level, or to choose between
// the magnification and minification filters. Where not, the rasteriser skips working it out.
bool readsLevelOfDetail(const CpuTexture &texture, const SamplerState &sampler);

// Samples n pixels; writes RGBA in [0, 1] by channel.
void sampleTexture(const CpuTexture &texture, const SamplerState &sampler, const TexelCoords &at, unsigned n,
                   float out[4][kPixelBatch]);

// A direction's cube face (D3DCUBEMAP_FACES) and its coordinates in [0, 1] on it, with the
// face coordinates' derivatives from the direction's (dx, dy: screen steps, or null).
struct CubeCoords {
    unsigned face;
    double u, v;
    double dudx, dvdx, dudy, dvdy;
};
CubeCoords cubeCoords(const double dir[3], const double *dx, const double *dy);

} // namespace d3d9emu::backend::cpu
