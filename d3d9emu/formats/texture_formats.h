// Texture formats: how D3D9 lays each one out in memory, and its decoding to A8R8G8B8,
// the one layout both backends sample. DXT1-5 are 4x4 blocks; the rest are pixels.
#pragma once

#include <d3d9.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace d3d9emu {

struct TextureFormatInfo {
    bool supported = false;
    bool compressed = false; // DXTn: 4x4 blocks
    unsigned bytes = 0;      // per pixel, or per block when compressed
    bool alpha = false;      // whether sampling can see anything but opaque
};

TextureFormatInfo textureFormatInfo(D3DFORMAT format);

// Bytes from one row (block row when compressed) to the next, and a whole level.
uint32_t levelPitch(D3DFORMAT format, uint32_t width);
uint32_t levelRows(D3DFORMAT format, uint32_t height); // rows of pixels or of blocks
uint64_t levelBytes(D3DFORMAT format, uint32_t width, uint32_t height);

// Whether `rect` (null: all) may be locked or written in a width x height image of the
// format: inside it, and for the compressed formats whole 4x4 blocks (the image's right and
// bottom edges may end a block early).
bool validImageRect(D3DFORMAT format, uint32_t width, uint32_t height, const RECT *rect);
// The byte offset of `rect`'s top-left pixel (or block) in an image of this pitch.
size_t imageRectOffset(D3DFORMAT format, uint32_t pitch, const RECT &rect);
// Copies `rect`'s rows (of blocks, compressed) from src, rows srcPitch apart from its first,
// into an image of the format at dst.
void copyImageRect(D3DFORMAT format, const RECT &rect, const uint8_t *src, size_t srcPitch, uint8_t *dst,
                   uint32_t dstPitch);

// Number of levels in a full chain for these sizes (down to 1x1).
unsigned fullMipCount(uint32_t width, uint32_t height);

// Decodes a width x height level in `format` to A8R8G8B8 pixels (out: width*height).
// As D3D9 samples them: X formats read opaque, L8 as (L, L, L, 1), A8 as (0, 0, 0, A),
// A8L8 as (L, L, L, A). The signed bump-map formats (V8U8, L6V5U5, X8L8V8U8) are held
// biased: red du and green dv as 128 + 127 x (-1..1) (see signedFromBiased), blue the
// luminance, alpha opaque.
void decodeToArgb(D3DFORMAT format, const uint8_t *src, uint32_t pitch, uint32_t width, uint32_t height,
                  uint32_t *out);

// Halves an A8R8G8B8 image (each axis down to 1) by averaging 2x2 blocks, rounding to
// nearest: mip generation for AUTOGENMIPMAP and the D3DX loaders.
std::vector<uint32_t> halveArgb(const std::vector<uint32_t> &src, uint32_t width, uint32_t height);

// Encodes A8R8G8B8 pixels into `format`, rounding each channel to nearest; DXT1-5 by a
// block's colour bounding box (what D3DX loaders need, not an optimising compressor).
void encodeFromArgb(D3DFORMAT format, const uint32_t *argb, uint32_t width, uint32_t height, uint8_t *dst,
                    uint32_t pitch);

// A bump map's du or dv from its biased channel in [0, 1] (the byte / 255).
inline float signedFromBiased(float channel)
{
    const float v = (channel * 255.0f - 128.0f) / 127.0f;
    return v > -1.0f ? v : -1.0f;
}

} // namespace d3d9emu
