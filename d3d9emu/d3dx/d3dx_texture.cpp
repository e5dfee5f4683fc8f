// D3DX textures from image files and back: images are read through OpenImageIO, scaled
// and converted here, and written into a texture through the public D3D9 API (a
// D3DPOOL_DEFAULT texture is filled through a system-memory one and UpdateTexture).
#include "d3dx/dds_file.h"
#include "d3dx/image_pixels.h"
#include "d3dx/wide_path.h"
#include "formats/texture_formats.h"
#include "present/image_file.h"
#include "util/log.h"

#include <d3dx9.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using d3d9emu::DecodedImage;

// Writes a level chain from its top level: `lock` gives level l's memory (or fails).
template <class Lock, class Unlock>
HRESULT fillLevels(DWORD levels, Lock lock, Unlock unlock, std::vector<uint32_t> argb, UINT width, UINT height,
                   D3DFORMAT format, DWORD mipFilter)
{
    for (DWORD l = 0; l < levels; ++l) {
        D3DLOCKED_RECT locked;
        if (FAILED(lock(l, locked))) return D3DERR_INVALIDCALL;
        d3d9emu::encodeFromArgb(format, argb.data(), width, height, static_cast<uint8_t *>(locked.pBits),
                                uint32_t(locked.Pitch));
        unlock(l);
        if (l + 1 < levels) {
            argb = d3d9emu::nextMipLevel(argb, width, height, mipFilter);
            width = std::max(1u, width / 2);
            height = std::max(1u, height / 2);
        }
    }
    return D3D_OK;
}

HRESULT fillLevels(IDirect3DTexture9 *texture, std::vector<uint32_t> argb, UINT width, UINT height, D3DFORMAT format,
                   DWORD mipFilter)
{
    return fillLevels(
        texture->GetLevelCount(), [&](DWORD l, D3DLOCKED_RECT &r) { return texture->LockRect(l, &r, nullptr, 0); },
        [&](DWORD l) { texture->UnlockRect(l); }, std::move(argb), width, height, format, mipFilter);
}

// A loader's sizes, levels, format and filters with D3DX's defaults resolved for `image`,
// and what the file holds told in `info`. False for a format no texture takes.
struct Load {
    UINT width, height, mipLevels;
    D3DFORMAT format;
    DWORD filter, mipFilter;
    D3DCOLOR colorKey;
};

bool resolve(const DecodedImage &image, Load &load, D3DXIMAGE_INFO *info)
{
    const D3DXIMAGE_INFO file = d3d9emu::imageInfoOf(image);
    if (info) *info = file;
    load.width = d3d9emu::resolveSize(load.width, image.width);
    load.height = d3d9emu::resolveSize(load.height, file.Height);
    if (load.mipLevels == D3DX_DEFAULT) load.mipLevels = 0;
    else if (load.mipLevels == D3DX_FROM_FILE) load.mipLevels = 1;
    if (load.format == D3DFMT_UNKNOWN || load.format == D3DFMT_FROM_FILE) load.format = file.Format;
    if (load.filter == D3DX_DEFAULT) load.filter = D3DX_FILTER_TRIANGLE | D3DX_FILTER_DITHER;
    if (load.mipFilter == D3DX_DEFAULT) load.mipFilter = D3DX_FILTER_BOX;
    return d3d9emu::textureFormatInfo(load.format).supported;
}

// `image` with its colour key's pixels made transparent black, at the load's size, as D3DX
// does.
std::vector<uint32_t> keyed(const DecodedImage &image, const Load &load)
{
    std::vector<uint32_t> argb = image.argb;
    d3d9emu::applyColorKey(argb, load.colorKey);
    return d3d9emu::scaledArgb(std::move(argb), image.width, image.height, load.width, load.height, load.filter);
}

// The six faces of a cube image, each through the load's filter, key and levels.
HRESULT fillFaces(IDirect3DCubeTexture9 *cube, const DecodedImage &image, const Load &load)
{
    for (UINT f = 0; f < 6; ++f) {
        DecodedImage face = image;
        face.height = image.width;
        face.argb.assign(image.argb.begin() + size_t(f) * image.width * image.width,
                         image.argb.begin() + size_t(f + 1) * image.width * image.width);
        const auto faceType = D3DCUBEMAP_FACES(f);
        const HRESULT hr = fillLevels(
            cube->GetLevelCount(),
            [&](DWORD l, D3DLOCKED_RECT &r) { return cube->LockRect(faceType, l, &r, nullptr, 0); },
            [&](DWORD l) { cube->UnlockRect(faceType, l); }, keyed(face, load), load.width, load.width, load.format,
            load.mipFilter);
        if (FAILED(hr)) return hr;
    }
    return D3D_OK;
}

HRESULT createFromImage(IDirect3DDevice9 *device, const DecodedImage &image, Load load, DWORD usage, D3DPOOL pool,
                        D3DXIMAGE_INFO *info, IDirect3DTexture9 **out)
{
    if (!resolve(image, load, info)) return D3DERR_INVALIDCALL;
    const std::vector<uint32_t> argb = keyed(image, load);
    return d3d9emu::createFilled(
        device, load.mipLevels, usage, pool,
        [&](UINT levels, DWORD u, D3DPOOL p, IDirect3DTexture9 **t) {
            return device->CreateTexture(load.width, load.height, levels, u, load.format, p, t, nullptr);
        },
        [&](IDirect3DTexture9 *t) { return fillLevels(t, argb, load.width, load.height, load.format, load.mipFilter); },
        out);
}

HRESULT createCubeFromImage(IDirect3DDevice9 *device, const DecodedImage &image, Load load, DWORD usage,
                            D3DPOOL pool, D3DXIMAGE_INFO *info, IDirect3DCubeTexture9 **out)
{
    if (!image.cube) return D3DXERR_INVALIDDATA; // a cube texture is made from a cube map file
    if (!resolve(image, load, info)) return D3DERR_INVALIDCALL;
    return d3d9emu::createFilled(
        device, load.mipLevels, usage, pool,
        [&](UINT levels, DWORD u, D3DPOOL p, IDirect3DCubeTexture9 **t) {
            return device->CreateCubeTexture(load.width, levels, u, load.format, p, t, nullptr);
        },
        [&](IDirect3DCubeTexture9 *t) { return fillFaces(t, image, load); }, out);
}

} // namespace

extern "C" HRESULT WINAPI D3DXCreateTextureFromFileExA(IDirect3DDevice9 *device, LPCSTR path, UINT width, UINT height,
                                                       UINT mipLevels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                       DWORD filter, DWORD mipFilter, D3DCOLOR colorKey,
                                                       D3DXIMAGE_INFO *info, PALETTEENTRY *, IDirect3DTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !path || !out) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
    return createFromImage(device, image, Load{width, height, mipLevels, format, filter, mipFilter, colorKey}, usage,
                           pool, info, out);
}

extern "C" HRESULT WINAPI D3DXCreateTextureFromFileExW(IDirect3DDevice9 *device, LPCWSTR path, UINT width, UINT height,
                                                       UINT mipLevels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                       DWORD filter, DWORD mipFilter, D3DCOLOR colorKey,
                                                       D3DXIMAGE_INFO *info, PALETTEENTRY *palette,
                                                       IDirect3DTexture9 **out)
{
    if (out) *out = nullptr;
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXCreateTextureFromFileExA(device, narrow.c_str(), width, height, mipLevels, usage, format, pool, filter,
                                        mipFilter, colorKey, info, palette, out);
}

extern "C" HRESULT WINAPI D3DXCreateTextureFromFileA(IDirect3DDevice9 *device, LPCSTR path, IDirect3DTexture9 **out)
{
    return D3DXCreateTextureFromFileExA(device, path, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0, D3DFMT_UNKNOWN,
                                        D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, out);
}

extern "C" HRESULT WINAPI D3DXCreateTextureFromFileW(IDirect3DDevice9 *device, LPCWSTR path, IDirect3DTexture9 **out)
{
    return D3DXCreateTextureFromFileExW(device, path, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0, D3DFMT_UNKNOWN,
                                        D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, out);
}

extern "C" HRESULT WINAPI D3DXCreateTextureFromFileInMemoryEx(IDirect3DDevice9 *device, const void *data, UINT size,
                                                              UINT width, UINT height, UINT mipLevels, DWORD usage,
                                                              D3DFORMAT format, D3DPOOL pool, DWORD filter,
                                                              DWORD mipFilter, D3DCOLOR colorKey, D3DXIMAGE_INFO *info,
                                                              PALETTEENTRY *, IDirect3DTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !data || size == 0 || !out) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readImageMemory(data, size, image)) return D3DXERR_INVALIDDATA;
    return createFromImage(device, image, Load{width, height, mipLevels, format, filter, mipFilter, colorKey}, usage,
                           pool, info, out);
}

extern "C" HRESULT WINAPI D3DXCreateTextureFromFileInMemory(IDirect3DDevice9 *device, const void *data, UINT size,
                                                            IDirect3DTexture9 **out)
{
    return D3DXCreateTextureFromFileInMemoryEx(device, data, size, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                               D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr,
                                               nullptr, out);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTextureFromFileExA(IDirect3DDevice9 *device, LPCSTR path, UINT size,
                                                           UINT mipLevels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                           DWORD filter, DWORD mipFilter, D3DCOLOR colorKey,
                                                           D3DXIMAGE_INFO *info, PALETTEENTRY *,
                                                           IDirect3DCubeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !path || !out) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
    return createCubeFromImage(device, image, Load{size, size, mipLevels, format, filter, mipFilter, colorKey}, usage,
                               pool, info, out);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTextureFromFileExW(IDirect3DDevice9 *device, LPCWSTR path, UINT size,
                                                           UINT mipLevels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                           DWORD filter, DWORD mipFilter, D3DCOLOR colorKey,
                                                           D3DXIMAGE_INFO *info, PALETTEENTRY *palette,
                                                           IDirect3DCubeTexture9 **out)
{
    if (out) *out = nullptr;
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXCreateCubeTextureFromFileExA(device, narrow.c_str(), size, mipLevels, usage, format, pool, filter,
                                            mipFilter, colorKey, info, palette, out);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTextureFromFileA(IDirect3DDevice9 *device, LPCSTR path,
                                                         IDirect3DCubeTexture9 **out)
{
    return D3DXCreateCubeTextureFromFileExA(device, path, D3DX_DEFAULT, D3DX_DEFAULT, 0, D3DFMT_UNKNOWN,
                                            D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, out);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTextureFromFileW(IDirect3DDevice9 *device, LPCWSTR path,
                                                         IDirect3DCubeTexture9 **out)
{
    return D3DXCreateCubeTextureFromFileExW(device, path, D3DX_DEFAULT, D3DX_DEFAULT, 0, D3DFMT_UNKNOWN,
                                            D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, out);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTextureFromFileInMemoryEx(IDirect3DDevice9 *device, const void *data,
                                                                  UINT size, UINT edge, UINT mipLevels, DWORD usage,
                                                                  D3DFORMAT format, D3DPOOL pool, DWORD filter,
                                                                  DWORD mipFilter, D3DCOLOR colorKey,
                                                                  D3DXIMAGE_INFO *info, PALETTEENTRY *,
                                                                  IDirect3DCubeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !data || size == 0 || !out) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readImageMemory(data, size, image)) return D3DXERR_INVALIDDATA;
    return createCubeFromImage(device, image, Load{edge, edge, mipLevels, format, filter, mipFilter, colorKey}, usage,
                               pool, info, out);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTextureFromFileInMemory(IDirect3DDevice9 *device, const void *data, UINT size,
                                                                IDirect3DCubeTexture9 **out)
{
    return D3DXCreateCubeTextureFromFileInMemoryEx(device, data, size, D3DX_DEFAULT, D3DX_DEFAULT, 0, D3DFMT_UNKNOWN,
                                                   D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr,
                                                   out);
}

namespace {

// A colour from a fill function, [0, 1] a channel, as A8R8G8B8 (NaN: 0).
uint32_t argbOf(const D3DXVECTOR4 &c)
{
    auto byte = [](float v) { return uint32_t(v > 0 ? (v < 1 ? std::lround(v * 255.0f) : 255) : 0); };
    return byte(c.w) << 24 | byte(c.x) << 16 | byte(c.y) << 8 | byte(c.z);
}

// Writes every level of a texture by `texel(level, x, y, z, width, height, depth)`, through
// `lock(level) -> (bits, row pitch, slice pitch)`.
template <class Lock, class Unlock, class Texel>
HRESULT fillEach(DWORD levels, D3DFORMAT format, UINT width, UINT height, UINT depth, Lock lock, Unlock unlock,
                 Texel texel)
{
    if (!d3d9emu::textureFormatInfo(format).supported) return D3DERR_INVALIDCALL;
    for (DWORD l = 0; l < levels; ++l) {
        const UINT w = std::max(1u, width >> l), h = std::max(1u, height >> l), d = std::max(1u, depth >> l);
        D3DLOCKED_BOX box;
        if (FAILED(lock(l, box))) return D3DERR_INVALIDCALL;
        std::vector<uint32_t> argb(size_t(w) * h);
        for (UINT z = 0; z < d; ++z) {
            for (UINT y = 0; y < h; ++y)
                for (UINT x = 0; x < w; ++x) argb[size_t(y) * w + x] = texel(l, x, y, z, w, h, d);
            d3d9emu::encodeFromArgb(format, argb.data(), w, h, static_cast<uint8_t *>(box.pBits) + size_t(z) * box.SlicePitch,
                                    uint32_t(box.RowPitch));
        }
        unlock(l);
    }
    return D3D_OK;
}

} // namespace

extern "C" HRESULT WINAPI D3DXFillTexture(IDirect3DTexture9 *texture, LPD3DXFILL2D function, LPVOID data)
{
    if (!texture || !function) return D3DERR_INVALIDCALL;
    D3DSURFACE_DESC desc;
    texture->GetLevelDesc(0, &desc);
    return fillEach(
        texture->GetLevelCount(), desc.Format, desc.Width, desc.Height, 1,
        [&](DWORD l, D3DLOCKED_BOX &box) {
            D3DLOCKED_RECT r;
            const HRESULT hr = texture->LockRect(l, &r, nullptr, 0);
            box = {r.Pitch, 0, r.pBits};
            return hr;
        },
        [&](DWORD l) { texture->UnlockRect(l); },
        [&](DWORD, UINT x, UINT y, UINT, UINT w, UINT h, UINT) {
            const D3DXVECTOR2 at((x + 0.5f) / w, (y + 0.5f) / h), size(1.0f / w, 1.0f / h);
            D3DXVECTOR4 out(0, 0, 0, 0);
            function(&out, &at, &size, data);
            return argbOf(out);
        });
}

extern "C" HRESULT WINAPI D3DXFillCubeTexture(IDirect3DCubeTexture9 *cube, LPD3DXFILL3D function, LPVOID data)
{
    if (!cube || !function) return D3DERR_INVALIDCALL;
    D3DSURFACE_DESC desc;
    cube->GetLevelDesc(0, &desc);
    for (UINT f = 0; f < 6; ++f) {
        const auto face = D3DCUBEMAP_FACES(f);
        const HRESULT hr = fillEach(
            cube->GetLevelCount(), desc.Format, desc.Width, desc.Height, 1,
            [&](DWORD l, D3DLOCKED_BOX &box) {
                D3DLOCKED_RECT r;
                const HRESULT locked = cube->LockRect(face, l, &r, nullptr, 0);
                box = {r.Pitch, 0, r.pBits};
                return locked;
            },
            [&](DWORD l) { cube->UnlockRect(face, l); },
            [&](DWORD, UINT x, UINT y, UINT, UINT w, UINT h, UINT) {
                // The texel centre on the face of the unit cube, by D3D9's face table.
                const float s = 2.0f * (x + 0.5f) / w - 1.0f, t = 2.0f * (y + 0.5f) / h - 1.0f;
                const D3DXVECTOR3 dirs[6] = {{1, -t, -s}, {-1, -t, s}, {s, 1, t}, {s, -1, -t}, {s, -t, 1}, {-s, -t, -1}};
                const D3DXVECTOR3 size(2.0f / w, 2.0f / h, 0.0f);
                D3DXVECTOR4 out(0, 0, 0, 0);
                function(&out, &dirs[f], &size, data);
                return argbOf(out);
            });
        if (FAILED(hr)) return hr;
    }
    return D3D_OK;
}

extern "C" HRESULT WINAPI D3DXFillVolumeTexture(IDirect3DVolumeTexture9 *volume, LPD3DXFILL3D function, LPVOID data)
{
    if (!volume || !function) return D3DERR_INVALIDCALL;
    D3DVOLUME_DESC desc;
    volume->GetLevelDesc(0, &desc);
    return fillEach(
        volume->GetLevelCount(), desc.Format, desc.Width, desc.Height, desc.Depth,
        [&](DWORD l, D3DLOCKED_BOX &box) { return volume->LockBox(l, &box, nullptr, 0); },
        [&](DWORD l) { volume->UnlockBox(l); },
        [&](DWORD, UINT x, UINT y, UINT z, UINT w, UINT h, UINT d) {
            const D3DXVECTOR3 at((x + 0.5f) / w, (y + 0.5f) / h, (z + 0.5f) / d), size(1.0f / w, 1.0f / h, 1.0f / d);
            D3DXVECTOR4 out(0, 0, 0, 0);
            function(&out, &at, &size, data);
            return argbOf(out);
        });
}

namespace {

// The channels' bits of a format no texture may have, for the nearest one that may.
struct Channels {
    int a, r, g, b, l;
};

bool channelsOf(D3DFORMAT format, Channels &c)
{
    switch (format) {
    case D3DFMT_R8G8B8: case D3DFMT_X8B8G8R8: c = {0, 8, 8, 8, 0}; return true;
    case D3DFMT_R3G3B2: c = {0, 3, 3, 2, 0}; return true;
    case D3DFMT_A8R3G3B2: c = {8, 3, 3, 2, 0}; return true;
    case D3DFMT_X4R4G4B4: c = {0, 4, 4, 4, 0}; return true;
    case D3DFMT_A8B8G8R8: c = {8, 8, 8, 8, 0}; return true;
    case D3DFMT_A4L4: c = {4, 0, 0, 0, 4}; return true;
    default: return false;
    }
}

// The format D3DX creates for `format`: A8R8G8B8 for none, the format itself where the
// device takes it, else the smallest it takes with every channel at least as wide (R8G8B8
// becomes X8R8G8B8, R3G3B2 X1R5G5B5, as Windows answers), else A8R8G8B8 or X8R8G8B8.
D3DFORMAT textureFormatFor(IDirect3DDevice9 *device, D3DFORMAT format, DWORD usage, D3DRESOURCETYPE type)
{
    if (format == D3DFMT_UNKNOWN || format == D3DFORMAT(D3DX_DEFAULT)) return D3DFMT_A8R8G8B8;
    IDirect3D9 *d3d = nullptr;
    if (FAILED(device->GetDirect3D(&d3d))) return format;
    D3DDEVICE_CREATION_PARAMETERS params;
    D3DDISPLAYMODE mode;
    device->GetCreationParameters(&params);
    device->GetDisplayMode(0, &mode);
    auto takes = [&](D3DFORMAT f) {
        return SUCCEEDED(d3d->CheckDeviceFormat(params.AdapterOrdinal, params.DeviceType, mode.Format, usage, type, f));
    };
    D3DFORMAT chosen = format;
    if (!takes(format)) {
        struct Candidate {
            D3DFORMAT format;
            Channels bits;
        };
        static const Candidate candidates[] = { // smallest first
            {D3DFMT_L8, {0, 0, 0, 0, 8}},          {D3DFMT_A8L8, {8, 0, 0, 0, 8}},
            {D3DFMT_X1R5G5B5, {0, 5, 5, 5, 0}},    {D3DFMT_R5G6B5, {0, 5, 6, 5, 0}},
            {D3DFMT_A4R4G4B4, {4, 4, 4, 4, 0}},    {D3DFMT_A1R5G5B5, {1, 5, 5, 5, 0}},
            {D3DFMT_X8R8G8B8, {0, 8, 8, 8, 0}},    {D3DFMT_A8R8G8B8, {8, 8, 8, 8, 0}},
        };
        Channels want{};
        const bool known = channelsOf(format, want);
        chosen = known && want.a == 0 ? D3DFMT_X8R8G8B8 : D3DFMT_A8R8G8B8;
        for (const Candidate &c : candidates) {
            const Channels &h = c.bits;
            const bool colour = want.l ? h.l >= want.l : h.r >= want.r && h.g >= want.g && h.b >= want.b && !h.l;
            if (known && colour && h.a >= want.a && takes(c.format)) {
                chosen = c.format;
                break;
            }
        }
    }
    d3d->Release();
    return chosen;
}

// D3DXCheck*Requirements: the sizes (D3DX_DEFAULT: 256, or the other side's; 0: 1; at most
// the caps' largest), levels (0, D3DX_DEFAULT or more than the chain: the whole chain; AUTOGENMIPMAP:
// 0 but for 1) and format a texture of `type` will have. depth is null but for volumes.
HRESULT checkRequirements(IDirect3DDevice9 *device, UINT *width, UINT *height, UINT *depth, UINT *levels, DWORD usage,
                          D3DFORMAT *format, D3DRESOURCETYPE type)
{
    if (!device) return D3DERR_INVALIDCALL;
    if (usage == D3DX_DEFAULT) usage = 0;
    if (usage & (D3DUSAGE_WRITEONLY | D3DUSAGE_DONOTCLIP | D3DUSAGE_POINTS | D3DUSAGE_RTPATCHES | D3DUSAGE_NPATCHES))
        return D3DERR_INVALIDCALL;
    D3DCAPS9 caps;
    device->GetDeviceCaps(&caps);
    UINT w = width ? *width : D3DX_DEFAULT, h = height ? *height : D3DX_DEFAULT;
    if (w == D3DX_DEFAULT && h == D3DX_DEFAULT) w = h = 256;
    else if (w == D3DX_DEFAULT) w = h;
    else if (h == D3DX_DEFAULT) h = w;
    UINT d = depth && *depth != D3DX_DEFAULT ? *depth : 1;
    const bool volume = type == D3DRTYPE_VOLUMETEXTURE;
    w = std::clamp(w, 1u, volume ? caps.MaxVolumeExtent : caps.MaxTextureWidth);
    h = std::clamp(h, 1u, volume ? caps.MaxVolumeExtent : caps.MaxTextureHeight);
    d = std::clamp(d, 1u, caps.MaxVolumeExtent);
    if (width) *width = w;
    if (height) *height = h;
    if (depth) *depth = d;
    if (levels) {
        const UINT chain = d3d9emu::fullMipCount(std::max(w, d), h);
        if (usage & D3DUSAGE_AUTOGENMIPMAP) *levels = *levels == 1 ? 1 : 0;
        else if (*levels == 0 || *levels == D3DX_DEFAULT || *levels > chain) *levels = chain;
    }
    if (format) *format = textureFormatFor(device, *format, usage, type);
    return D3D_OK;
}

} // namespace

extern "C" HRESULT WINAPI D3DXCheckTextureRequirements(IDirect3DDevice9 *device, UINT *width, UINT *height,
                                                       UINT *levels, DWORD usage, D3DFORMAT *format, D3DPOOL)
{
    return checkRequirements(device, width, height, nullptr, levels, usage, format, D3DRTYPE_TEXTURE);
}

extern "C" HRESULT WINAPI D3DXCheckCubeTextureRequirements(IDirect3DDevice9 *device, UINT *size, UINT *levels,
                                                           DWORD usage, D3DFORMAT *format, D3DPOOL)
{
    return checkRequirements(device, size, size, nullptr, levels, usage, format, D3DRTYPE_CUBETEXTURE);
}

extern "C" HRESULT WINAPI D3DXCheckVolumeTextureRequirements(IDirect3DDevice9 *device, UINT *width, UINT *height,
                                                             UINT *depth, UINT *levels, DWORD usage, D3DFORMAT *format,
                                                             D3DPOOL)
{
    return checkRequirements(device, width, height, depth, levels, usage, format, D3DRTYPE_VOLUMETEXTURE);
}

extern "C" HRESULT WINAPI D3DXCreateTexture(IDirect3DDevice9 *device, UINT width, UINT height, UINT mipLevels,
                                            DWORD usage, D3DFORMAT format, D3DPOOL pool, IDirect3DTexture9 **out)
{
    if (out) *out = nullptr;
    if (!out) return D3DERR_INVALIDCALL;
    const HRESULT hr = D3DXCheckTextureRequirements(device, &width, &height, &mipLevels, usage, &format, pool);
    if (FAILED(hr)) return hr;
    return device->CreateTexture(width, height, mipLevels, usage, format, pool, out, nullptr);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTexture(IDirect3DDevice9 *device, UINT width, UINT height, UINT depth,
                                                  UINT mipLevels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                  IDirect3DVolumeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!out) return D3DERR_INVALIDCALL;
    const HRESULT hr =
        D3DXCheckVolumeTextureRequirements(device, &width, &height, &depth, &mipLevels, usage, &format, pool);
    if (FAILED(hr)) return hr;
    return device->CreateVolumeTexture(width, height, depth, mipLevels, usage, format, pool, out, nullptr);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTexture(IDirect3DDevice9 *device, UINT size, UINT mipLevels, DWORD usage,
                                                D3DFORMAT format, D3DPOOL pool, IDirect3DCubeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!out) return D3DERR_INVALIDCALL;
    const HRESULT hr = D3DXCheckCubeTextureRequirements(device, &size, &mipLevels, usage, &format, pool);
    if (FAILED(hr)) return hr;
    return device->CreateCubeTexture(size, mipLevels, usage, format, pool, out, nullptr);
}

namespace {

// A whole texture as a DDS file holds it: every level of every face (or of the volume).
HRESULT ddsOfTexture(IDirect3DBaseTexture9 *base, d3d9emu::DdsImage &image)
{
    IDirect3DTexture9 *texture = nullptr;
    IDirect3DCubeTexture9 *cube = nullptr;
    IDirect3DVolumeTexture9 *volume = nullptr;
    image.levels = base->GetLevelCount();
    HRESULT hr = D3DERR_INVALIDCALL;
    auto surfaces = [&](UINT faces, auto level) {
        hr = D3D_OK;
        for (UINT f = 0; f < faces && SUCCEEDED(hr); ++f)
            for (UINT l = 0; l < image.levels && SUCCEEDED(hr); ++l) {
                IDirect3DSurface9 *s = nullptr;
                D3DSURFACE_DESC desc{};
                hr = level(f, l, &s);
                if (SUCCEEDED(hr)) hr = s->GetDesc(&desc);
                if (SUCCEEDED(hr) && f == 0 && l == 0) {
                    image.format = desc.Format;
                    image.width = desc.Width;
                    image.height = desc.Height;
                }
                image.data.emplace_back();
                const RECT whole = {0, 0, LONG(desc.Width), LONG(desc.Height)};
                if (SUCCEEDED(hr)) hr = d3d9emu::readSurfaceBytes(s, whole, image.data.back());
                if (s) s->Release();
            }
    };
    if (SUCCEEDED(base->QueryInterface(IID_IDirect3DTexture9, reinterpret_cast<void **>(&texture)))) {
        surfaces(1, [&](UINT, UINT l, IDirect3DSurface9 **s) { return texture->GetSurfaceLevel(l, s); });
        texture->Release();
    } else if (SUCCEEDED(base->QueryInterface(IID_IDirect3DCubeTexture9, reinterpret_cast<void **>(&cube)))) {
        image.kind = d3d9emu::DdsImage::Kind::Cube;
        surfaces(6, [&](UINT f, UINT l, IDirect3DSurface9 **s) {
            return cube->GetCubeMapSurface(D3DCUBEMAP_FACES(f), l, s);
        });
        cube->Release();
    } else if (SUCCEEDED(base->QueryInterface(IID_IDirect3DVolumeTexture9, reinterpret_cast<void **>(&volume)))) {
        image.kind = d3d9emu::DdsImage::Kind::Volume;
        D3DVOLUME_DESC desc;
        hr = volume->GetLevelDesc(0, &desc);
        image.format = desc.Format;
        image.width = desc.Width;
        image.height = desc.Height;
        image.depth = desc.Depth;
        for (UINT l = 0; l < image.levels && SUCCEEDED(hr); ++l) {
            IDirect3DVolume9 *level = nullptr;
            D3DVOLUME_DESC d;
            image.data.emplace_back();
            hr = volume->GetVolumeLevel(l, &level);
            if (SUCCEEDED(hr)) hr = level->GetDesc(&d);
            if (SUCCEEDED(hr))
                hr = d3d9emu::readVolumeBytes(level, D3DBOX{0, 0, d.Width, d.Height, 0, d.Depth}, image.data.back());
            if (level) level->Release();
        }
        volume->Release();
    }
    return hr;
}

} // namespace

extern "C" HRESULT WINAPI D3DXSaveTextureToFileA(LPCSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DBaseTexture9 *base,
                                                 const PALETTEENTRY *palette)
{
    if (!path || !base) return D3DERR_INVALIDCALL;
    if (format == D3DXIFF_DDS) { // the whole texture, in its format
        d3d9emu::DdsImage image;
        std::vector<uint8_t> file;
        if (FAILED(ddsOfTexture(base, image)) || !d3d9emu::encodeDds(image, file)) return D3DERR_INVALIDCALL;
        return d3d9emu::writeFileBytes(path, file) ? D3D_OK : D3DERR_INVALIDCALL;
    }
    // Other files hold the top level, or a cube texture's positive x face's, as D3DX writes it.
    IDirect3DSurface9 *top = nullptr;
    IDirect3DTexture9 *texture = nullptr;
    IDirect3DCubeTexture9 *cube = nullptr;
    if (SUCCEEDED(base->QueryInterface(IID_IDirect3DTexture9, reinterpret_cast<void **>(&texture)))) {
        texture->GetSurfaceLevel(0, &top);
        texture->Release();
    } else if (SUCCEEDED(base->QueryInterface(IID_IDirect3DCubeTexture9, reinterpret_cast<void **>(&cube)))) {
        cube->GetCubeMapSurface(D3DCUBEMAP_FACE_POSITIVE_X, 0, &top);
        cube->Release();
    }
    if (!top) return D3DERR_INVALIDCALL;
    const HRESULT hr = D3DXSaveSurfaceToFileA(path, format, top, palette, nullptr);
    top->Release();
    return hr;
}

extern "C" HRESULT WINAPI D3DXSaveTextureToFileW(LPCWSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DBaseTexture9 *base,
                                                 const PALETTEENTRY *palette)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXSaveTextureToFileA(narrow.c_str(), format, base, palette);
}

namespace {

// Level l of a surface chain written from level l - 1, for each level after `srcLevel`:
// NONE copies the top-left pixels (no scaling, as D3DXLoadSurfaceFromSurface does), the
// others build the level as the loaders do.
template <class Level>
HRESULT filterChain(UINT levels, UINT srcLevel, DWORD filter, Level level)
{
    for (UINT l = srcLevel + 1; l < levels; ++l) {
        IDirect3DSurface9 *from = nullptr, *to = nullptr;
        HRESULT hr = level(l - 1, &from);
        if (SUCCEEDED(hr)) hr = level(l, &to);
        D3DSURFACE_DESC a{}, b{};
        std::vector<uint32_t> argb;
        if (SUCCEEDED(hr)) hr = from->GetDesc(&a);
        if (SUCCEEDED(hr)) hr = to->GetDesc(&b);
        if (SUCCEEDED(hr)) hr = d3d9emu::readSurfaceArgb(from, RECT{0, 0, LONG(a.Width), LONG(a.Height)}, argb);
        if (SUCCEEDED(hr)) {
            const bool halved = b.Width == std::max(1u, a.Width / 2) && b.Height == std::max(1u, a.Height / 2);
            const std::vector<uint32_t> next =
                (filter & 0x7) == D3DX_FILTER_NONE || !halved
                    ? d3d9emu::scaledArgb(std::move(argb), a.Width, a.Height, b.Width, b.Height, filter)
                    : d3d9emu::nextMipLevel(argb, a.Width, a.Height, filter);
            hr = d3d9emu::writeSurfaceArgb(to, RECT{0, 0, LONG(b.Width), LONG(b.Height)}, next);
        }
        if (from) from->Release();
        if (to) to->Release();
        if (FAILED(hr)) return hr;
    }
    return D3D_OK;
}

// A volume's level from the one above it: each texel from its 2x2x2 block (edges clamped),
// averaged, or its first texel (POINT), or the texel at the same place (NONE).
std::vector<uint32_t> halvedVolume(const std::vector<uint32_t> &src, UINT w, UINT h, UINT d, DWORD filter)
{
    const UINT nw = std::max(1u, w / 2), nh = std::max(1u, h / 2), nd = std::max(1u, d / 2);
    const DWORD kind = filter & 0x7;
    std::vector<uint32_t> out(size_t(nw) * nh * nd);
    auto at = [&](UINT x, UINT y, UINT z) {
        return src[(size_t(std::min(z, d - 1)) * h + std::min(y, h - 1)) * w + std::min(x, w - 1)];
    };
    for (UINT z = 0; z < nd; ++z)
        for (UINT y = 0; y < nh; ++y)
            for (UINT x = 0; x < nw; ++x) {
                uint32_t &o = out[(size_t(z) * nh + y) * nw + x];
                if (kind == D3DX_FILTER_NONE) o = at(x, y, z);
                else if (kind == D3DX_FILTER_POINT) o = at(2 * x, 2 * y, 2 * z);
                else {
                    o = 0;
                    for (int s = 0; s < 32; s += 8) {
                        uint32_t sum = 4; // rounds to nearest
                        for (UINT k = 0; k < 8; ++k) sum += (at(2 * x + (k & 1), 2 * y + (k >> 1 & 1), 2 * z + (k >> 2)) >> s) & 0xFF;
                        o |= (sum / 8) << s;
                    }
                }
            }
    return out;
}

HRESULT filterVolume(IDirect3DVolumeTexture9 *volume, UINT srcLevel, DWORD filter)
{
    for (UINT l = srcLevel + 1; l < volume->GetLevelCount(); ++l) {
        IDirect3DVolume9 *from = nullptr, *to = nullptr;
        D3DVOLUME_DESC a{}, b{};
        std::vector<uint32_t> argb;
        HRESULT hr = volume->GetVolumeLevel(l - 1, &from);
        if (SUCCEEDED(hr)) hr = volume->GetVolumeLevel(l, &to);
        if (SUCCEEDED(hr)) hr = from->GetDesc(&a);
        if (SUCCEEDED(hr)) hr = to->GetDesc(&b);
        if (SUCCEEDED(hr)) hr = d3d9emu::readVolumeArgb(from, D3DBOX{0, 0, a.Width, a.Height, 0, a.Depth}, argb);
        if (SUCCEEDED(hr))
            hr = d3d9emu::writeVolumeArgb(to, D3DBOX{0, 0, b.Width, b.Height, 0, b.Depth},
                                          halvedVolume(argb, a.Width, a.Height, a.Depth, filter));
        if (from) from->Release();
        if (to) to->Release();
        if (FAILED(hr)) return D3DERR_INVALIDCALL;
    }
    return D3D_OK;
}

} // namespace

extern "C" HRESULT WINAPI D3DXFilterTexture(IDirect3DBaseTexture9 *base, const PALETTEENTRY *, UINT srcLevel,
                                            DWORD filter)
{
    if (!base) return D3DERR_INVALIDCALL;
    if (srcLevel == D3DX_DEFAULT) srcLevel = 0;
    // D3DX_DEFAULT: a box (dithered where the sizes are no powers of two; no dithering here).
    if (srcLevel >= base->GetLevelCount() || !d3d9emu::resolveFilter(filter, D3DX_FILTER_BOX))
        return D3DERR_INVALIDCALL;
    IDirect3DTexture9 *texture = nullptr;
    IDirect3DCubeTexture9 *cube = nullptr;
    IDirect3DVolumeTexture9 *volume = nullptr;
    HRESULT hr = D3DERR_INVALIDCALL;
    if (SUCCEEDED(base->QueryInterface(IID_IDirect3DTexture9, reinterpret_cast<void **>(&texture)))) {
        hr = filterChain(texture->GetLevelCount(), srcLevel, filter,
                         [&](UINT l, IDirect3DSurface9 **s) { return texture->GetSurfaceLevel(l, s); });
        texture->Release();
    } else if (SUCCEEDED(base->QueryInterface(IID_IDirect3DCubeTexture9, reinterpret_cast<void **>(&cube)))) {
        hr = D3D_OK;
        for (UINT f = 0; f < 6 && SUCCEEDED(hr); ++f)
            hr = filterChain(cube->GetLevelCount(), srcLevel, filter, [&](UINT l, IDirect3DSurface9 **s) {
                return cube->GetCubeMapSurface(D3DCUBEMAP_FACES(f), l, s);
            });
        cube->Release();
    } else if (SUCCEEDED(base->QueryInterface(IID_IDirect3DVolumeTexture9, reinterpret_cast<void **>(&volume)))) {
        hr = filterVolume(volume, srcLevel, filter);
        volume->Release();
    }
    return hr;
}
