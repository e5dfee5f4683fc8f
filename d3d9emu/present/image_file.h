// Writing images to files through OpenImageIO: frame captures and D3DXSaveSurfaceToFile.
#pragma once

#include <d3d9.h>

#include <cstdint>
#include <string>

namespace d3d9emu {

// Writes width x height pixels of a D3DFMT_A8R8G8B8 / X8R8G8B8 image (BGRA bytes in
// memory, `pitch` bytes per row) to `path`; the file type follows the extension.
// X8 images are written without alpha. The file type is OpenImageIO's format name
// `fileType` ("png", "bmp", ...) or, when null, follows the path's extension.
// Returns false, with the reason on stderr, on failure.
bool writeImageFile(const std::string &path, const uint8_t *pixels, uint32_t width, uint32_t height, int pitch,
                    D3DFORMAT format, const char *fileType = nullptr);

} // namespace d3d9emu
