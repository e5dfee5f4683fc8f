#include "present/capture.h"
#include "present/image_file.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace d3d9emu {

FrameCapture::FrameCapture(std::string directory) : directory_(std::move(directory))
{
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
}

void FrameCapture::write(backend::Surface &backBuffer, uint64_t frame)
{
    if (failed_) return; // one error line, not one per frame
    char name[64];
    std::snprintf(name, sizeof name, "/frame_%05llu.png", static_cast<unsigned long long>(frame));
    INT pitch = 0;
    const uint8_t *pixels = backBuffer.lock(nullptr, D3DLOCK_READONLY, &pitch);
    const backend::SurfaceDesc &d = backBuffer.desc();
    if (!pixels || !writeImageFile(directory_ + name, pixels, d.width, d.height, pitch, D3DFMT_X8R8G8B8))
        failed_ = true;
    if (pixels) backBuffer.unlock();
}

} // namespace d3d9emu
