// The texture stage cascade of D3D9's fixed function, run over a batch of pixels: each
// stage of the key samples its texture (if it reads one), picks its arguments and runs
// its colour and alpha operations over the whole batch, so the per-pixel loops hold only
// the arithmetic of the operation in use. Every stage result is clamped to [0, 1].
#pragma once

#include "backends/cpu/texture_sampler.h"
#include "ffp/ffp_key.h"

namespace d3d9emu::backend::cpu {

struct PixelBatch {
    unsigned count = 0;
    bool ccw = false; // the pixels' triangle is counter-clockwise (two-sided stencil)
    float diffuse[4][kPixelBatch];  // interpolated vertex colours, RGBA
    float specular[4][kPixelBatch];
    float u[kMaxTextureStages][kPixelBatch]; // each sampled stage's coordinates (a cube's:
    float v[kMaxTextureStages][kPixelBatch]; // on `face`; a volume's: with w) and level
    float w[kMaxTextureStages][kPixelBatch]; // of detail
    uint8_t face[kMaxTextureStages][kPixelBatch];
    float lod[kMaxTextureStages][kPixelBatch];
    float fogDepth[kPixelBatch]; // table fog: the depth, or the eye distance w
    float out[4][kPixelBatch]; // the cascade's result
};

void runStages(const FfpKey &key, const FfpConstants &constants, const TextureBinding *textures, PixelBatch &batch);

} // namespace d3d9emu::backend::cpu
