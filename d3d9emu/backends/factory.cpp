#include "backends/backend.h"
#include "backends/cpu/cpu_backend.h"
#include "backends/vulkan/vulkan_backend.h"
#include "formats/texture_formats.h"
#include "util/log.h"

#include <cstring>
#include <vector>

namespace d3d9emu::backend {

void Backend::copyToTexture(Surface &src, Texture &dst, unsigned image, unsigned level)
{
    const SurfaceDesc &d = src.desc();
    INT pitch = 0;
    const uint8_t *p = src.lock(nullptr, D3DLOCK_READONLY, &pitch);
    if (!p) return;
    std::vector<uint32_t> argb(size_t(d.width) * d.height);
    const uint32_t alpha = d.format == D3DFMT_X8R8G8B8 ? 0xFF000000u : 0u;
    for (UINT y = 0; y < d.height; ++y) {
        std::memcpy(&argb[size_t(y) * d.width], p + size_t(y) * pitch, size_t(d.width) * 4);
        for (UINT x = 0; x < d.width; ++x) argb[size_t(y) * d.width + x] |= alpha;
    }
    src.unlock();
    dst.update(image, level, argb.data());
}

uint64_t verticesFor(D3DPRIMITIVETYPE type, uint64_t count)
{
    switch (type) {
    case D3DPT_POINTLIST: return count;
    case D3DPT_LINELIST: return count * 2;
    case D3DPT_LINESTRIP: return count + 1;
    case D3DPT_TRIANGLELIST: return count * 3;
    case D3DPT_TRIANGLESTRIP: case D3DPT_TRIANGLEFAN: return count + 2;
    default: return 0;
    }
}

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
    if (bpp == 0) return levelBytes(desc.format, desc.width, desc.height); // held by the API layer in its format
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

void copyPixels(const uint8_t *src, uint32_t srcPitch, const SurfaceDesc &srcDesc, const RECT *srcRect, uint8_t *dst,
                uint32_t dstPitch, const SurfaceDesc &dstDesc, const RECT *dstRect)
{
    const RECT sr = srcRect ? *srcRect : RECT{0, 0, LONG(srcDesc.width), LONG(srcDesc.height)};
    const RECT dr = dstRect ? *dstRect : RECT{0, 0, LONG(dstDesc.width), LONG(dstDesc.height)};
    const unsigned bpp = bytesPerPixel(srcDesc.format);
    const LONG sw = sr.right - sr.left, sh = sr.bottom - sr.top;
    const LONG dw = dr.right - dr.left, dh = dr.bottom - dr.top;
    if (sw <= 0 || sh <= 0 || dw <= 0 || dh <= 0 || bpp == 0) return;
    for (LONG y = 0; y < dh; ++y) {
        const LONG sy = sr.top + LONG((int64_t(y) * sh) / dh);
        uint8_t *out = dst + size_t(dr.top + y) * dstPitch + size_t(dr.left) * bpp;
        const uint8_t *in = src + size_t(sy) * srcPitch + size_t(sr.left) * bpp;
        if (sw == dw) {
            std::memcpy(out, in, size_t(dw) * bpp);
            continue;
        }
        for (LONG x = 0; x < dw; ++x)
            std::memcpy(out + size_t(x) * bpp, in + size_t((int64_t(x) * sw) / dw) * bpp, bpp);
    }
}

std::unique_ptr<Backend> createBackend(const Config &config)
{
    if (config.backend == "cpu") return std::make_unique<cpu::CpuBackend>(config.threads, config.lighting == "per-pixel");
    if (config.backend == "vulkan") return vk::VulkanBackend::create(config);
    logError("D3D9EMU_BACKEND=%s is not a backend (choose: cpu, vulkan)", config.backend.c_str());
    return nullptr;
}

} // namespace d3d9emu::backend
