// Image files through the image module (image_codec.h), opened on first use from the
// directory this library was loaded from; PNG files, what frame captures and most saves
// write, through libpng (FreeType loads it anyway), without the module.
#include "present/image_codec.h"
#include "util/log.h"

#include <dlfcn.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace d3d9emu {

namespace {

struct ImageModule {
    decltype(&d3d9emu_write_image) write = nullptr;
    decltype(&d3d9emu_read_image_file) readFile = nullptr;
    decltype(&d3d9emu_read_image_memory) readMemory = nullptr;
    std::string error; // why it could not be opened
};

// The module, opened once and kept open for the life of the process.
const ImageModule &imageModule()
{
    static const ImageModule module = [] {
        ImageModule m;
        Dl_info self{};
        if (!dladdr(reinterpret_cast<void *>(&imageModule), &self) || !self.dli_fname) {
            m.error = "cannot find where libd3d9emu was loaded from";
            return m;
        }
        std::string path = self.dli_fname;
        path = path.substr(0, path.rfind('/') + 1) + "libd3d9emu-images.so";
        void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            m.error = std::string("cannot open the image module: ") + dlerror();
            return m;
        }
        m.write = reinterpret_cast<decltype(m.write)>(dlsym(handle, "d3d9emu_write_image"));
        m.readFile = reinterpret_cast<decltype(m.readFile)>(dlsym(handle, "d3d9emu_read_image_file"));
        m.readMemory = reinterpret_cast<decltype(m.readMemory)>(dlsym(handle, "d3d9emu_read_image_memory"));
        if (!m.write || !m.readFile || !m.readMemory) m.error = "the image module " + path + " lacks its functions";
        return m;
    }();
    return module;
}

// The module's answer, its reason on stderr when it failed (or the module's own failure).
template <typename Call> bool call(Call &&run)
{
    const ImageModule &m = imageModule();
    std::string error;
    const bool ok = m.error.empty() ? run(m, error) : (error = m.error, false);
    if (!ok) logError("%s", error.empty() ? "an image module call failed" : error.c_str());
    return ok;
}

// Whether the file written is a PNG file: its type says so or, without one, its extension.
bool isPng(const std::string &path, const char *fileType)
{
    if (fileType) return std::strcmp(fileType, "png") == 0;
    if (path.size() < 4) return false;
    std::string extension = path.substr(path.size() - 4);
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return extension == ".png";
}

// BGRA rows as a PNG file: with alpha (straight, as D3D9's) for A8R8G8B8, without for X8R8G8B8.
bool writePng(const std::string &path, const uint8_t *pixels, uint32_t width, uint32_t height, int pitch,
              D3DFORMAT format)
{
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = width;
    image.height = height;
    const bool alpha = format == D3DFMT_A8R8G8B8;
    image.format = alpha ? PNG_FORMAT_BGRA : PNG_FORMAT_BGR;
    std::vector<uint8_t> bgr; // X8: the filler byte left out
    if (!alpha) {
        bgr.resize(size_t(width) * height * 3);
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x)
                std::memcpy(&bgr[(size_t(y) * width + x) * 3], pixels + size_t(y) * pitch + size_t(x) * 4, 3);
    }
    const bool ok = alpha ? png_image_write_to_file(&image, path.c_str(), 0, pixels, pitch, nullptr)
                          : png_image_write_to_file(&image, path.c_str(), 0, bgr.data(), int(width * 3), nullptr);
    if (!ok) logError("cannot write %s: %s", path.c_str(), image.message);
    png_image_free(&image);
    return ok;
}

} // namespace

bool writeImageFile(const std::string &path, const uint8_t *pixels, uint32_t width, uint32_t height, int pitch,
                    D3DFORMAT format, const char *fileType)
{
    if (isPng(path, fileType)) return writePng(path, pixels, width, height, pitch, format);
    return call([&](const ImageModule &m, std::string &error) {
        return m.write(path, pixels, width, height, pitch, format, fileType, error);
    });
}

bool readImageFile(const std::string &path, DecodedImage &out)
{
    return call([&](const ImageModule &m, std::string &error) { return m.readFile(path, out, error); });
}

bool readImageMemory(const void *data, size_t size, DecodedImage &out)
{
    return call([&](const ImageModule &m, std::string &error) { return m.readMemory(data, size, out, error); });
}

} // namespace d3d9emu
