// The image module, libd3d9emu-images.so: image files through OpenImageIO, the only
// part of d3d9emu that links it (see image_codec.h).
#include "present/image_codec.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <vector>

using namespace d3d9emu;

namespace {

std::string cannot(const char *what, const std::string &name, const std::string &why)
{
    return std::string("cannot ") + what + " " + name + ": " + why;
}

} // namespace

bool d3d9emu_write_image(const std::string &path, const uint8_t *pixels, uint32_t width, uint32_t height, int pitch,
                         D3DFORMAT format, const char *fileType, std::string &error)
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
        error = cannot("write", path, OIIO::geterror());
        return false;
    }
    OIIO::ImageSpec spec(int(width), int(height), channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1); // D3D9's alpha is straight: written as it is
    if (!file->open(path, spec) || !file->write_image(OIIO::TypeDesc::UINT8, rgba.data()) || !file->close()) {
        error = cannot("write", path, file->geterror());
        return false;
    }
    return true;
}

namespace {

// Reads an opened image; says why in `error` when it cannot be read.
bool readFrom(std::unique_ptr<OIIO::ImageInput> in, const std::string &name, DecodedImage &out, std::string &error)
{
    if (!in) {
        error = cannot("read", name, OIIO::geterror());
        return false;
    }
    const OIIO::ImageSpec &spec = in->spec();
    const int channels = spec.nchannels;
    const bool cube = spec.get_string_attribute("textureformat") == "CubeFace Environment";
    const int depth = spec.get_string_attribute("textureformat") == "Volume Texture" ? spec.depth : 1;
    if (spec.width <= 0 || spec.height <= 0 || spec.width > 16384 || spec.height > (cube ? 6 : 1) * 16384 ||
        channels < 1 || (cube && spec.height != 6 * spec.width) || depth < 1 || depth > 2048 ||
        (depth > 1 && std::max(spec.width, spec.height) > 2048)) {
        error = cannot("read", name,
                       "an image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                           std::to_string(spec.depth) + " with " + std::to_string(channels) + " channels");
        return false;
    }
    std::vector<uint8_t> pixels(size_t(spec.width) * spec.height * size_t(depth) * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
        error = cannot("read", name, in->geterror());
        return false;
    }
    out.width = uint32_t(spec.width);
    out.height = uint32_t(spec.height);
    out.format = in->format_name();
    out.cube = cube;
    out.depth = uint32_t(depth);
    out.gray = channels <= 2;
    out.alpha = channels == 2 || channels >= 4;
    out.argb.resize(size_t(out.width) * out.height * out.depth);
    for (size_t i = 0; i < out.argb.size(); ++i) {
        const uint8_t *p = pixels.data() + i * channels;
        const uint32_t r = p[0], g = out.gray ? p[0] : p[1], b = out.gray ? p[0] : p[2];
        const uint32_t a = out.alpha ? p[channels - 1] : 0xFF;
        out.argb[i] = a << 24 | r << 16 | g << 8 | b;
    }
    in->close();
    return true;
}

// A file name whose extension picks the reader for an image in memory, from its first bytes.
const char *memoryName(const uint8_t *d, size_t size)
{
    if (size >= 8 && std::memcmp(d, "\x89PNG", 4) == 0) return "memory.png";
    if (size >= 3 && d[0] == 0xFF && d[1] == 0xD8) return "memory.jpg";
    if (size >= 2 && d[0] == 'B' && d[1] == 'M') return "memory.bmp";
    if (size >= 4 && std::memcmp(d, "DDS ", 4) == 0) return "memory.dds";
    if (size >= 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6') return "memory.ppm";
    return "memory.tga"; // TGA has no signature at its start
}

// D3D9's alpha is straight (not premultiplied): files are read without conversion.
OIIO::ImageSpec straightAlpha()
{
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

} // namespace

bool d3d9emu_read_image_file(const std::string &path, DecodedImage &out, std::string &error)
{
    const OIIO::ImageSpec config = straightAlpha();
    return readFrom(OIIO::ImageInput::open(path, &config), path, out, error);
}

bool d3d9emu_read_image_memory(const void *data, size_t size, DecodedImage &out, std::string &error)
{
    const auto *bytes = static_cast<const uint8_t *>(data);
    const std::string name = memoryName(bytes, size);
    OIIO::ImageSpec config = straightAlpha();
    {
        OIIO::Filesystem::IOMemReader reader(bytes, size);
        void *proxy = &reader; // the reader's input is this memory, not the file of that name
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        auto in = OIIO::ImageInput::create(name, false, &config);
        OIIO::ImageSpec spec;
        DecodedImage image;
        std::string unused; // a reader that fails here is tried again on a file
        if (in && in->supports("ioproxy") && in->open(name, spec, config) && readFrom(std::move(in), "", image, unused)) {
            out = std::move(image);
            return true;
        }
    }
    // Readers that cannot read from memory (OpenImageIO 2.4's DDS reader) read a copy in a file.
    char path[] = "/tmp/d3d9emu_image_XXXXXX";
    const int fd = mkstemp(path);
    if (fd < 0) {
        error = "cannot read an image in memory: no temporary file";
        return false;
    }
    const bool written = write(fd, data, size) == ssize_t(size);
    close(fd);
    const std::string file = std::string(path) + name.substr(name.rfind('.'));
    bool ok = written && std::rename(path, file.c_str()) == 0;
    const OIIO::ImageSpec plain = straightAlpha();
    ok = ok && readFrom(OIIO::ImageInput::open(file, &plain), "an image in memory", out, error);
    if (!ok && error.empty()) error = "cannot read an image in memory: its temporary file could not be written";
    std::remove(path);
    std::remove(file.c_str());
    return ok;
}
