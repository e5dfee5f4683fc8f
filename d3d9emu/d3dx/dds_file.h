// DDS files written by D3DX's save functions: a texture's levels in D3D9's layout of their
// format, behind the header that names it. OpenImageIO reads DDS files (the loaders use it)
// but writes none, so the few lines of the header are written here.
#pragma once

#include <d3d9.h>

#include <cstdint>
#include <vector>

namespace d3d9emu {

struct DdsImage {
    D3DFORMAT format = D3DFMT_UNKNOWN;
    uint32_t width = 0, height = 0;
    uint32_t depth = 1; // a volume's slices (its top level's)
    uint32_t levels = 1;
    enum class Kind { Texture, Cube, Volume } kind = Kind::Texture;
    // Face-major (a cube's six faces in D3DCUBEMAP_FACES order), then level: each level's
    // rows of pixels (or 4x4 blocks) in D3D9's layout at levelPitch, a volume's slices one
    // after another.
    std::vector<std::vector<uint8_t>> data;
};

// The file's bytes; false (and nothing written) for a format no DDS pixel format names.
bool encodeDds(const DdsImage &image, std::vector<uint8_t> &file);

} // namespace d3d9emu
