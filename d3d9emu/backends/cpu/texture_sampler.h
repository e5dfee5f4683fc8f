// Textures of the CPU backend and D3D9's sampling of them: texel centres at half-texel
// offsets (texel i covers [i, i+1) / size), the five address modes, point and linear
// filters, and mip selection from the level of detail the rasteriser works out.
#pragma once

#include "backends/backend.h"

#include <cstdint>
#include <vector>

namespace d3d9emu::backend::cpu {

class CpuTexture final : public Texture {
public:
    explicit CpuTexture(const TextureDesc &desc);
    void update(unsigned level, const uint32_t *argb) override;

    uint32_t width(unsigned level) const { return std::max(1u, desc_.width >> level); }
    uint32_t height(unsigned level) const { return std::max(1u, desc_.height >> level); }
    const uint32_t *pixels(unsigned level) const { return levels_[level].data(); }

private:
    std::vector<std::vector<uint32_t>> levels_;
};

constexpr unsigned kPixelBatch = 64;

// Samples n pixels' coordinates (u, v) at level of detail `lod` (log2 of texels per
// pixel, before the sampler's bias); writes RGBA in [0, 1] by channel.
void sampleTexture(const CpuTexture &texture, const SamplerState &sampler, const float *u, const float *v,
                   const float *lod, unsigned n, float out[4][kPixelBatch]);

} // namespace d3d9emu::backend::cpu
