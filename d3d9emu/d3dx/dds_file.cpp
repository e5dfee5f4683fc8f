// The DDS header (Microsoft's "DDS" file format: DDS_HEADER and DDS_PIXELFORMAT) for the
// formats textures take here; the pixels follow in D3D9's layout.
#include "d3dx/dds_file.h"

#include <cstring>

namespace d3d9emu {

namespace {

// DDS_PIXELFORMAT's flags.
constexpr uint32_t kAlphaPixels = 0x1, kAlpha = 0x2, kFourCc = 0x4, kRgb = 0x40, kLuminance = 0x20000,
                   kBumpDuDv = 0x80000, kBumpLuminance = 0x40000;

struct PixelFormat {
    uint32_t flags = 0, fourCc = 0, bits = 0, r = 0, g = 0, b = 0, a = 0;
};

bool pixelFormatOf(D3DFORMAT format, PixelFormat &p)
{
    switch (format) {
    case D3DFMT_A8R8G8B8: p = {kRgb | kAlphaPixels, 0, 32, 0xff0000, 0xff00, 0xff, 0xff000000}; return true;
    case D3DFMT_X8R8G8B8: p = {kRgb, 0, 32, 0xff0000, 0xff00, 0xff, 0}; return true;
    case D3DFMT_R5G6B5: p = {kRgb, 0, 16, 0xf800, 0x7e0, 0x1f, 0}; return true;
    case D3DFMT_X1R5G5B5: p = {kRgb, 0, 16, 0x7c00, 0x3e0, 0x1f, 0}; return true;
    case D3DFMT_A1R5G5B5: p = {kRgb | kAlphaPixels, 0, 16, 0x7c00, 0x3e0, 0x1f, 0x8000}; return true;
    case D3DFMT_A4R4G4B4: p = {kRgb | kAlphaPixels, 0, 16, 0xf00, 0xf0, 0xf, 0xf000}; return true;
    case D3DFMT_L8: p = {kLuminance, 0, 8, 0xff, 0, 0, 0}; return true;
    case D3DFMT_A8: p = {kAlpha, 0, 8, 0, 0, 0, 0xff}; return true;
    case D3DFMT_A8L8: p = {kLuminance | kAlphaPixels, 0, 16, 0xff, 0, 0, 0xff00}; return true;
    case D3DFMT_V8U8: p = {kBumpDuDv, 0, 16, 0xff, 0xff00, 0, 0}; return true;
    case D3DFMT_L6V5U5: p = {kBumpLuminance, 0, 16, 0x1f, 0x3e0, 0xfc00, 0}; return true;
    case D3DFMT_X8L8V8U8: p = {kBumpLuminance, 0, 32, 0xff, 0xff00, 0xff0000, 0}; return true;
    case D3DFMT_DXT1: case D3DFMT_DXT2: case D3DFMT_DXT3: case D3DFMT_DXT4: case D3DFMT_DXT5:
        p = {kFourCc, uint32_t(format), 0, 0, 0, 0, 0};
        return true;
    default: return false;
    }
}

void put(std::vector<uint8_t> &out, uint32_t v)
{
    const uint8_t bytes[4] = {uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
    out.insert(out.end(), bytes, bytes + 4);
}

} // namespace

bool encodeDds(const DdsImage &image, std::vector<uint8_t> &file)
{
    PixelFormat p;
    if (!pixelFormatOf(image.format, p)) return false;
    const bool compressed = (p.flags & kFourCc) != 0;
    const bool volume = image.kind == DdsImage::Kind::Volume, cube = image.kind == DdsImage::Kind::Cube;
    // DDSD_CAPS | HEIGHT | WIDTH | PIXELFORMAT, then PITCH or LINEARSIZE, MIPMAPCOUNT, DEPTH.
    uint32_t flags = 0x1 | 0x2 | 0x4 | 0x1000 | (compressed ? 0x80000 : 0x8);
    if (image.levels > 1) flags |= 0x20000;
    if (volume) flags |= 0x800000;
    const uint32_t pitchOrSize = compressed ? uint32_t(image.data.empty() ? 0 : image.data[0].size() / image.depth)
                                            : (image.width * p.bits + 7) / 8;
    // DDSCAPS_TEXTURE, COMPLEX for more than one image, MIPMAP; DDSCAPS2 CUBEMAP and its six
    // faces, or VOLUME.
    uint32_t caps = 0x1000;
    if (image.levels > 1 || cube || volume) caps |= 0x8;
    if (image.levels > 1) caps |= 0x400000;
    const uint32_t caps2 = cube ? 0x200 | 0xfc00 : volume ? 0x200000 : 0;

    file.clear();
    file.insert(file.end(), {'D', 'D', 'S', ' '});
    for (uint32_t v : {124u, flags, image.height, image.width, pitchOrSize, volume ? image.depth : 0u, image.levels})
        put(file, v);
    for (int i = 0; i < 11; ++i) put(file, 0);
    for (uint32_t v : {32u, p.flags, p.fourCc, p.bits, p.r, p.g, p.b, p.a}) put(file, v);
    for (uint32_t v : {caps, caps2, 0u, 0u, 0u}) put(file, v);
    for (const std::vector<uint8_t> &level : image.data) file.insert(file.end(), level.begin(), level.end());
    return true;
}

} // namespace d3d9emu
