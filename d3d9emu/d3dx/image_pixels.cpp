// D3DX's pixels as A8R8G8B8: filters, surfaces read and written through the public API.
#include "d3dx/image_pixels.h"

#include "formats/texture_formats.h"
#include "util/log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

// The rectangle of whole 4x4 blocks around `rect` in a compressed format (the image's right
// and bottom edges may end a block early); `rect` itself in any other.
RECT blockAligned(const D3DSURFACE_DESC &desc, const RECT &rect)
{
    if (!d3d9emu::textureFormatInfo(desc.Format).compressed) return rect;
    auto down = [](LONG v) { return v & ~LONG(3); };
    auto up = [](LONG v, UINT limit) { return std::min(LONG(limit), (v + 3) & ~LONG(3)); };
    return RECT{down(rect.left), down(rect.top), up(rect.right, desc.Width), up(rect.bottom, desc.Height)};
}

bool sameRect(const RECT &a, const RECT &b)
{
    return a.left == b.left && a.top == b.top && a.right == b.right && a.bottom == b.bottom;
}

UINT widthOf(const RECT &r) { return UINT(r.right - r.left); }
UINT heightOf(const RECT &r) { return UINT(r.bottom - r.top); }

} // namespace

bool d3d9emu::resolveFilter(DWORD &filter, DWORD defaultFilter)
{
    if (filter == D3DX_DEFAULT) filter = defaultFilter;
    constexpr DWORD kFlags = D3DX_FILTER_MIRROR | D3DX_FILTER_DITHER | D3DX_FILTER_DITHER_DIFFUSION | D3DX_FILTER_SRGB;
    const DWORD kind = filter & 0x7;
    return (filter & ~(kFlags | 0x7)) == 0 && kind >= D3DX_FILTER_NONE && kind <= D3DX_FILTER_BOX;
}

std::vector<uint32_t> d3d9emu::scaledArgb(std::vector<uint32_t> src, UINT width, UINT height, UINT toWidth,
                                          UINT toHeight, DWORD filter)
{
    if (toWidth == width && toHeight == height) return src;
    std::vector<uint32_t> out(size_t(toWidth) * toHeight, 0);
    const DWORD kind = filter & 0x7;
    auto at = [&](UINT px, UINT py) { return src[size_t(py) * width + px]; };
    for (UINT y = 0; y < toHeight; ++y)
        for (UINT x = 0; x < toWidth; ++x) {
            uint32_t &o = out[size_t(y) * toWidth + x];
            if (kind == D3DX_FILTER_NONE) {
                if (x < width && y < height) o = at(x, y);
                continue;
            }
            const double sx = (x + 0.5) * width / toWidth - 0.5, sy = (y + 0.5) * height / toHeight - 0.5;
            if (kind == D3DX_FILTER_POINT) {
                const UINT px = std::min(width - 1, UINT(std::max(0.0, std::floor(sx + 0.5))));
                const UINT py = std::min(height - 1, UINT(std::max(0.0, std::floor(sy + 0.5))));
                o = at(px, py);
                continue;
            }
            const double fx = std::clamp(sx, 0.0, double(width - 1)), fy = std::clamp(sy, 0.0, double(height - 1));
            const UINT x0 = UINT(fx), y0 = UINT(fy);
            const UINT x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
            const double ax = fx - x0, ay = fy - y0;
            uint32_t v = 0;
            for (int s = 0; s < 32; s += 8) {
                auto c = [&](uint32_t p) { return double((p >> s) & 0xFF); };
                const double top = c(at(x0, y0)) * (1 - ax) + c(at(x1, y0)) * ax;
                const double bottom = c(at(x0, y1)) * (1 - ax) + c(at(x1, y1)) * ax;
                v |= uint32_t(std::lround(top * (1 - ay) + bottom * ay)) << s;
            }
            o = v;
        }
    return out;
}

std::vector<uint32_t> d3d9emu::nextMipLevel(const std::vector<uint32_t> &src, UINT width, UINT height, DWORD mipFilter)
{
    const UINT w = std::max(1u, width / 2), h = std::max(1u, height / 2);
    const DWORD kind = mipFilter & 0x7;
    if (kind == D3DX_FILTER_NONE) return std::vector<uint32_t>(size_t(w) * h, 0);
    if (kind == D3DX_FILTER_POINT) {
        std::vector<uint32_t> out(size_t(w) * h);
        for (UINT y = 0; y < h; ++y)
            for (UINT x = 0; x < w; ++x)
                out[size_t(y) * w + x] = src[size_t(std::min(2 * y, height - 1)) * width + std::min(2 * x, width - 1)];
        return out;
    }
    return halveArgb(src, width, height);
}

std::vector<uint32_t> d3d9emu::croppedArgb(const uint32_t *src, UINT width, const RECT &rect)
{
    const UINT w = widthOf(rect), h = heightOf(rect);
    std::vector<uint32_t> out(size_t(w) * h);
    for (UINT y = 0; y < h; ++y)
        std::memcpy(&out[size_t(y) * w], &src[size_t(y + rect.top) * width + rect.left], size_t(w) * 4);
    return out;
}

void d3d9emu::applyColorKey(std::vector<uint32_t> &argb, D3DCOLOR key)
{
    if (!key) return;
    for (uint32_t &p : argb)
        if (p == key) p = 0;
}

HRESULT d3d9emu::readSurfaceArgb(IDirect3DSurface9 *surface, const RECT &rect, std::vector<uint32_t> &argb)
{
    D3DSURFACE_DESC desc;
    if (FAILED(surface->GetDesc(&desc)) || !textureFormatInfo(desc.Format).supported) return D3DERR_INVALIDCALL;
    const RECT area = blockAligned(desc, rect);
    IDirect3DSurface9 *readable = surface;
    D3DLOCKED_RECT locked;
    if (FAILED(surface->LockRect(&locked, &area, D3DLOCK_READONLY))) {
        // What cannot be locked and is drawn into is read back, as D3DX does for a screenshot.
        IDirect3DDevice9 *device = nullptr;
        if (!(desc.Usage & D3DUSAGE_RENDERTARGET) || FAILED(surface->GetDevice(&device))) {
            logError("D3DX: a surface in D3DPOOL_DEFAULT that is no render target cannot be read");
            return D3DERR_INVALIDCALL;
        }
        readable = nullptr;
        HRESULT hr = device->CreateOffscreenPlainSurface(desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM,
                                                         &readable, nullptr);
        if (SUCCEEDED(hr)) hr = device->GetRenderTargetData(surface, readable);
        if (SUCCEEDED(hr)) hr = readable->LockRect(&locked, &area, D3DLOCK_READONLY);
        device->Release();
        if (FAILED(hr)) {
            if (readable) readable->Release();
            return D3DERR_INVALIDCALL;
        }
    }
    const UINT aw = widthOf(area), ah = heightOf(area);
    std::vector<uint32_t> all(size_t(aw) * ah);
    decodeToArgb(desc.Format, static_cast<const uint8_t *>(locked.pBits), uint32_t(locked.Pitch), aw, ah, all.data());
    readable->UnlockRect();
    if (readable != surface) readable->Release();
    const RECT inArea = {rect.left - area.left, rect.top - area.top, rect.right - area.left, rect.bottom - area.top};
    argb = sameRect(area, rect) ? std::move(all) : croppedArgb(all.data(), aw, inArea);
    return D3D_OK;
}

HRESULT d3d9emu::readSurfaceBytes(IDirect3DSurface9 *surface, const RECT &rect, std::vector<uint8_t> &bytes)
{
    D3DSURFACE_DESC desc;
    if (FAILED(surface->GetDesc(&desc)) || !textureFormatInfo(desc.Format).supported) return D3DERR_INVALIDCALL;
    if (!validImageRect(desc.Format, desc.Width, desc.Height, &rect)) return D3DERR_INVALIDCALL;
    const UINT w = widthOf(rect), h = heightOf(rect);
    const uint32_t pitch = levelPitch(desc.Format, w);
    bytes.assign(size_t(levelBytes(desc.Format, w, h)), 0);
    D3DLOCKED_RECT locked;
    if (SUCCEEDED(surface->LockRect(&locked, &rect, D3DLOCK_READONLY))) {
        copyImageRect(desc.Format, RECT{0, 0, LONG(w), LONG(h)}, static_cast<const uint8_t *>(locked.pBits),
                      size_t(locked.Pitch), bytes.data(), pitch);
        surface->UnlockRect();
        return D3D_OK;
    }
    std::vector<uint32_t> argb; // a render target: its formats are A8R8G8B8 and X8R8G8B8, so no loss
    if (FAILED(readSurfaceArgb(surface, rect, argb))) return D3DERR_INVALIDCALL;
    encodeFromArgb(desc.Format, argb.data(), w, h, bytes.data(), pitch);
    return D3D_OK;
}

HRESULT d3d9emu::readVolumeArgb(IDirect3DVolume9 *volume, const D3DBOX &box, std::vector<uint32_t> &argb)
{
    D3DVOLUME_DESC desc;
    D3DLOCKED_BOX locked;
    if (FAILED(volume->GetDesc(&desc)) || FAILED(volume->LockBox(&locked, &box, D3DLOCK_READONLY)))
        return D3DERR_INVALIDCALL;
    const UINT w = box.Right - box.Left, h = box.Bottom - box.Top, d = box.Back - box.Front;
    argb.resize(size_t(w) * h * d);
    for (UINT z = 0; z < d; ++z)
        decodeToArgb(desc.Format, static_cast<const uint8_t *>(locked.pBits) + size_t(z) * locked.SlicePitch,
                     uint32_t(locked.RowPitch), w, h, &argb[size_t(z) * w * h]);
    volume->UnlockBox();
    return D3D_OK;
}

HRESULT d3d9emu::writeVolumeArgb(IDirect3DVolume9 *volume, const D3DBOX &box, const std::vector<uint32_t> &argb)
{
    D3DVOLUME_DESC desc;
    D3DLOCKED_BOX locked;
    if (FAILED(volume->GetDesc(&desc)) || FAILED(volume->LockBox(&locked, &box, 0))) return D3DERR_INVALIDCALL;
    const UINT w = box.Right - box.Left, h = box.Bottom - box.Top, d = box.Back - box.Front;
    for (UINT z = 0; z < d; ++z)
        encodeFromArgb(desc.Format, &argb[size_t(z) * w * h], w, h,
                       static_cast<uint8_t *>(locked.pBits) + size_t(z) * locked.SlicePitch, uint32_t(locked.RowPitch));
    volume->UnlockBox();
    return D3D_OK;
}

HRESULT d3d9emu::readVolumeBytes(IDirect3DVolume9 *volume, const D3DBOX &box, std::vector<uint8_t> &bytes)
{
    D3DVOLUME_DESC desc;
    D3DLOCKED_BOX locked;
    if (FAILED(volume->GetDesc(&desc)) || FAILED(volume->LockBox(&locked, &box, D3DLOCK_READONLY)))
        return D3DERR_INVALIDCALL;
    const UINT w = box.Right - box.Left, h = box.Bottom - box.Top, d = box.Back - box.Front;
    const uint32_t pitch = levelPitch(desc.Format, w);
    const size_t slice = size_t(levelBytes(desc.Format, w, h));
    bytes.assign(slice * d, 0);
    for (UINT z = 0; z < d; ++z)
        copyImageRect(desc.Format, RECT{0, 0, LONG(w), LONG(h)},
                      static_cast<const uint8_t *>(locked.pBits) + size_t(z) * locked.SlicePitch,
                      size_t(locked.RowPitch), bytes.data() + z * slice, pitch);
    volume->UnlockBox();
    return D3D_OK;
}

bool d3d9emu::writeFileBytes(LPCSTR path, const std::vector<uint8_t> &bytes)
{
    std::FILE *f = std::fopen(path, "wb");
    bool written = f && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if (f && std::fclose(f) != 0) written = false;
    if (!written) logError("D3DX: cannot write %s", path);
    return written;
}

HRESULT d3d9emu::writeSurfaceArgb(IDirect3DSurface9 *surface, const RECT &rect, const std::vector<uint32_t> &argb)
{
    D3DSURFACE_DESC desc;
    if (FAILED(surface->GetDesc(&desc)) || !textureFormatInfo(desc.Format).supported) return D3DERR_INVALIDCALL;
    const RECT area = blockAligned(desc, rect);
    const UINT aw = widthOf(area), ah = heightOf(area);
    std::vector<uint32_t> pixels;
    if (sameRect(area, rect)) {
        pixels = argb;
    } else { // the edge blocks' other pixels as they are (transparent black where unreadable)
        if (FAILED(readSurfaceArgb(surface, area, pixels))) pixels.assign(size_t(aw) * ah, 0);
        const UINT w = widthOf(rect);
        for (UINT y = 0; y < heightOf(rect); ++y)
            std::memcpy(&pixels[size_t(y + rect.top - area.top) * aw + (rect.left - area.left)], &argb[size_t(y) * w],
                        size_t(w) * 4);
    }
    D3DLOCKED_RECT locked;
    if (SUCCEEDED(surface->LockRect(&locked, &area, 0))) {
        encodeFromArgb(desc.Format, pixels.data(), aw, ah, static_cast<uint8_t *>(locked.pBits), uint32_t(locked.Pitch));
        surface->UnlockRect();
        return D3D_OK;
    }
    IDirect3DDevice9 *device = nullptr;
    if (desc.Pool != D3DPOOL_DEFAULT || FAILED(surface->GetDevice(&device))) return D3DERR_INVALIDCALL;
    IDirect3DSurface9 *staging = nullptr;
    HRESULT hr = device->CreateOffscreenPlainSurface(aw, ah, desc.Format, D3DPOOL_SYSTEMMEM, &staging, nullptr);
    if (SUCCEEDED(hr)) hr = staging->LockRect(&locked, nullptr, 0);
    if (SUCCEEDED(hr)) {
        encodeFromArgb(desc.Format, pixels.data(), aw, ah, static_cast<uint8_t *>(locked.pBits), uint32_t(locked.Pitch));
        staging->UnlockRect();
        const POINT at = {area.left, area.top};
        hr = device->UpdateSurface(staging, nullptr, surface, &at);
    }
    if (staging) staging->Release();
    device->Release();
    return FAILED(hr) ? D3DERR_INVALIDCALL : D3D_OK;
}

bool d3d9emu::readNamedImage(LPCSTR path, DecodedImage &image)
{
    std::string file(path);
    std::replace(file.begin(), file.end(), '\\', '/');
    return readImageFile(file, image);
}

UINT d3d9emu::resolveSize(UINT requested, UINT file)
{
    if (requested == D3DX_DEFAULT_NONPOW2 || requested == D3DX_FROM_FILE) return file;
    if (requested != 0 && requested != D3DX_DEFAULT) return requested;
    UINT p = 1;
    while (p < file) p <<= 1;
    return p;
}

D3DXIMAGE_INFO d3d9emu::imageInfoOf(const DecodedImage &image)
{
    D3DXIMAGE_INFO info{};
    info.Width = image.width;
    info.Height = image.cube ? image.width : image.height;
    info.Depth = image.depth;
    info.MipLevels = 1;
    if (image.gray) info.Format = image.alpha ? D3DFMT_A8L8 : D3DFMT_L8;
    else info.Format = image.alpha ? D3DFMT_A8R8G8B8 : D3DFMT_X8R8G8B8;
    info.ResourceType = image.cube ? D3DRTYPE_CUBETEXTURE : image.depth > 1 ? D3DRTYPE_VOLUMETEXTURE : D3DRTYPE_TEXTURE;
    const std::string &name = image.format;
    info.ImageFileFormat = name == "png"     ? D3DXIFF_PNG
                           : name == "jpeg"  ? D3DXIFF_JPG
                           : name == "targa" ? D3DXIFF_TGA
                           : name == "dds"   ? D3DXIFF_DDS
                           : name == "pnm"   ? D3DXIFF_PPM
                           : name == "hdr"   ? D3DXIFF_HDR
                                             : D3DXIFF_BMP;
    return info;
}
