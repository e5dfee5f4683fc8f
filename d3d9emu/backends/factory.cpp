#include "backends/backend.h"
#include "backends/cpu/cpu_backend.h"
#include "backends/vulkan/vulkan_backend.h"
#include "formats/texture_formats.h"
#include "util/log.h"

#include <algorithm>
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

namespace {

// A destination pixel's source position, in 1/256 pixel, along one axis of `length` pixels
// mapped onto `span`: its centre's, less half a pixel, kept inside the source.
int32_t sourcePosition(LONG i, LONG length, LONG span)
{
    const int64_t p = ((2 * int64_t(i) + 1) * span * 256) / (2 * length) - 128;
    return int32_t(std::clamp<int64_t>(p, 0, int64_t(span - 1) * 256));
}

// srcRect's pixels into dstRect through A8R8G8B8: bilinear (or point, as copyPixels picks
// them) and from one format into another.
void copyThroughArgb(const uint8_t *src, uint32_t srcPitch, D3DFORMAT srcFormat, const RECT &sr, uint8_t *dst,
                     uint32_t dstPitch, D3DFORMAT dstFormat, const RECT &dr, CopyFilter filter)
{
    const unsigned srcBpp = bytesPerPixel(srcFormat), dstBpp = bytesPerPixel(dstFormat);
    const LONG sw = sr.right - sr.left, sh = sr.bottom - sr.top;
    const LONG dw = dr.right - dr.left, dh = dr.bottom - dr.top;
    std::vector<uint32_t> in(size_t(sw) * sh), out(static_cast<size_t>(dw));
    decodeToArgb(srcFormat, src + size_t(sr.top) * srcPitch + size_t(sr.left) * srcBpp, srcPitch, uint32_t(sw),
                 uint32_t(sh), in.data());
    for (LONG y = 0; y < dh; ++y) {
        uint8_t *row = dst + size_t(dr.top + y) * dstPitch + size_t(dr.left) * dstBpp;
        if (filter == CopyFilter::Point) {
            const uint32_t *from = &in[size_t((int64_t(y) * sh) / dh) * sw];
            for (LONG x = 0; x < dw; ++x) out[size_t(x)] = from[(int64_t(x) * sw) / dw];
            encodeFromArgb(dstFormat, out.data(), uint32_t(dw), 1, row, dstPitch);
            continue;
        }
        const int32_t v = sourcePosition(y, dh, sh);
        const LONG y0 = v >> 8, y1 = std::min<LONG>(y0 + 1, sh - 1);
        const uint32_t wy = uint32_t(v & 255);
        for (LONG x = 0; x < dw; ++x) {
            const int32_t u = sourcePosition(x, dw, sw);
            const LONG x0 = u >> 8, x1 = std::min<LONG>(x0 + 1, sw - 1);
            const uint32_t wx = uint32_t(u & 255);
            const uint32_t c00 = in[size_t(y0) * sw + x0], c01 = in[size_t(y0) * sw + x1];
            const uint32_t c10 = in[size_t(y1) * sw + x0], c11 = in[size_t(y1) * sw + x1];
            uint32_t pixel = 0;
            for (int shift = 0; shift < 32; shift += 8) {
                auto ch = [shift](uint32_t c) { return (c >> shift) & 255u; };
                const uint32_t top = ch(c00) * (256 - wx) + ch(c01) * wx;
                const uint32_t bottom = ch(c10) * (256 - wx) + ch(c11) * wx;
                pixel |= ((top * (256 - wy) + bottom * wy + 32768) >> 16) << shift;
            }
            out[size_t(x)] = pixel;
        }
        encodeFromArgb(dstFormat, out.data(), uint32_t(dw), 1, row, dstPitch);
    }
}

} // namespace

void copyPixels(const uint8_t *src, uint32_t srcPitch, const SurfaceDesc &srcDesc, const RECT *srcRect, uint8_t *dst,
                uint32_t dstPitch, const SurfaceDesc &dstDesc, const RECT *dstRect, CopyFilter filter)
{
    const RECT sr = srcRect ? *srcRect : RECT{0, 0, LONG(srcDesc.width), LONG(srcDesc.height)};
    const RECT dr = dstRect ? *dstRect : RECT{0, 0, LONG(dstDesc.width), LONG(dstDesc.height)};
    const unsigned bpp = bytesPerPixel(srcDesc.format);
    const LONG sw = sr.right - sr.left, sh = sr.bottom - sr.top;
    const LONG dw = dr.right - dr.left, dh = dr.bottom - dr.top;
    if (sw <= 0 || sh <= 0 || dw <= 0 || dh <= 0 || bpp == 0 || bytesPerPixel(dstDesc.format) == 0) return;
    const bool stretched = sw != dw || sh != dh;
    if (srcDesc.format != dstDesc.format || (filter == CopyFilter::Linear && stretched))
        return copyThroughArgb(src, srcPitch, srcDesc.format, sr, dst, dstPitch, dstDesc.format, dr, filter);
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
