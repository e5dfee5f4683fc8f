#include "backends/backend.h"
#include "backends/cpu/cpu_backend.h"
#include "util/log.h"

namespace d3d9emu::backend {

unsigned bytesPerPixel(D3DFORMAT format)
{
    switch (format) {
    case D3DFMT_A8R8G8B8: case D3DFMT_X8R8G8B8: case D3DFMT_A8B8G8R8: case D3DFMT_X8B8G8R8:
        return 4;
    case D3DFMT_R5G6B5: case D3DFMT_X1R5G5B5: case D3DFMT_A1R5G5B5: case D3DFMT_A4R4G4B4:
    case D3DFMT_X4R4G4B4: case D3DFMT_A8L8:
        return 2;
    case D3DFMT_L8: case D3DFMT_A8:
        return 1;
    default:
        return 0;
    }
}

uint64_t surfaceBytes(const SurfaceDesc &desc)
{
    const unsigned bpp = desc.depthStencil ? 4 : bytesPerPixel(desc.format);
    return uint64_t(desc.width) * desc.height * bpp;
}

bool isDepthFormat(D3DFORMAT format)
{
    return format == D3DFMT_D16 || format == D3DFMT_D24X8 || format == D3DFMT_D24S8;
}

bool isRenderTargetFormat(D3DFORMAT format)
{
    return format == D3DFMT_A8R8G8B8 || format == D3DFMT_X8R8G8B8;
}

std::unique_ptr<Backend> createBackend(const std::string &name, unsigned threads, bool perPixelLighting)
{
    if (name == "cpu") return std::make_unique<cpu::CpuBackend>(threads, perPixelLighting);
    logError("D3D9EMU_BACKEND=%s is not a backend this build has (choose: cpu)", name.c_str());
    return nullptr;
}

} // namespace d3d9emu::backend
