#include "present/image_file.h"
#include "util/log.h"

#include <OpenImageIO/imageio.h>

#include <vector>

namespace d3d9emu {

bool writeImageFile(const std::string &path, const uint8_t *pixels, uint32_t width, uint32_t height, int pitch,
                    D3DFORMAT format, const char *fileType)
{
    const bool alpha = format == D3DFMT_A8R8G8B8;
    const int channels = alpha ? 4 : 3;
    std::vector<uint8_t> rgba(size_t(width) * height * channels);
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t *in = pixels + size_t(y) * pitch;
        uint8_t *out = rgba.data() + size_t(y) * width * channels;
        for (uint32_t x = 0; x < width; ++x, in += 4, out += channels) {
            out[0] = in[2];
            out[1] = in[1];
            out[2] = in[0];
            if (alpha) out[3] = in[3];
        }
    }
    auto file = OIIO::ImageOutput::create(fileType ? std::string(fileType) : path);
    if (!file) {
        logError("cannot write %s: %s", path.c_str(), OIIO::geterror().c_str());
        return false;
    }
    OIIO::ImageSpec spec(int(width), int(height), channels, OIIO::TypeDesc::UINT8);
    if (!file->open(path, spec) || !file->write_image(OIIO::TypeDesc::UINT8, rgba.data()) || !file->close()) {
        logError("cannot write %s: %s", path.c_str(), file->geterror().c_str());
        return false;
    }
    return true;
}

} // namespace d3d9emu
