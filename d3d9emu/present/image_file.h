// Images in files through OpenImageIO (in a module of its own, opened on first use:
// image_codec.h): frame captures and D3DXSaveSurfaceToFile write them, the D3DX texture
// loaders read them.
#pragma once

#include <d3d9.h>

#include <cstdint>
#include <string>
#include <vector>

namespace d3d9emu {

// Writes width x height pixels of a D3DFMT_A8R8G8B8 / X8R8G8B8 image (BGRA bytes in
// memory, `pitch` bytes per row) to `path`; the file type follows the extension.
// X8 images are written without alpha. The file type is OpenImageIO's format name
// `fileType` ("png", "bmp", ...) or, when null, follows the path's extension.
// Returns false, with the reason on stderr, on failure.
bool writeImageFile(const std::string &path, const uint8_t *pixels, uint32_t width, uint32_t height, int pitch,
                    D3DFORMAT format, const char *fileType = nullptr);

struct DecodedImage {
    uint32_t width = 0, height = 0;
    bool alpha = false;   // the file has an alpha channel
    bool gray = false;    // one channel (and no colour)
    std::vector<uint32_t> argb; // A8R8G8B8, rows top to bottom
    std::string format;   // OpenImageIO's name for the file format ("png", "jpeg", ...)
    // A cube map (a DDS file's): its six faces stacked top to bottom in D3DCUBEMAP_FACES
    // order, each width x width.
    bool cube = false;
    // A volume's slices (a DDS volume texture's), each width x height, one after another in
    // `argb`; 1 for any other image.
    uint32_t depth = 1;
};

// Reads the first image of a file, or of `size` bytes in memory when `data` is set (the
// format is recognised from its first bytes). Returns false, with the reason and the
// path on stderr, when it cannot be read.
bool readImageFile(const std::string &path, DecodedImage &out);
bool readImageMemory(const void *data, size_t size, DecodedImage &out);

} // namespace d3d9emu
