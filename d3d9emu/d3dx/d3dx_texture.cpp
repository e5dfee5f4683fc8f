// D3DX textures from image files and back: images are read through OpenImageIO, scaled
// and converted here, and written into a texture through the public D3D9 API (a
// D3DPOOL_DEFAULT texture is filled through a system-memory one and UpdateTexture).
#include "d3dx/image_save.h"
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

UINT roundUpToPowerOfTwo(UINT v)
{
    UINT p = 1;
    while (p < v) p <<= 1;
    return p;
}

D3DXIMAGE_FILEFORMAT fileFormatOf(const std::string &name)
{
    if (name == "png") return D3DXIFF_PNG;
    if (name == "jpeg") return D3DXIFF_JPG;
    if (name == "targa") return D3DXIFF_TGA;
    if (name == "dds") return D3DXIFF_DDS;
    if (name == "pnm") return D3DXIFF_PPM;
    if (name == "hdr") return D3DXIFF_HDR;
    return D3DXIFF_BMP;
}

D3DFORMAT formatOf(const DecodedImage &image)
{
    if (image.gray) return image.alpha ? D3DFMT_A8L8 : D3DFMT_L8;
    return image.alpha ? D3DFMT_A8R8G8B8 : D3DFMT_X8R8G8B8;
}

// The image at another size: D3DX_FILTER_NONE keeps the top-left pixels (black past the
// image), POINT takes the nearest pixel, every other filter samples bilinearly.
std::vector<uint32_t> scaled(const DecodedImage &image, UINT width, UINT height, DWORD filter)
{
    if (width == image.width && height == image.height) return image.argb;
    std::vector<uint32_t> out(size_t(width) * height, 0);
    const DWORD kind = filter & 0xFF;
    for (UINT y = 0; y < height; ++y)
        for (UINT x = 0; x < width; ++x) {
            uint32_t &o = out[size_t(y) * width + x];
            if (kind == D3DX_FILTER_NONE) {
                if (x < image.width && y < image.height) o = image.argb[size_t(y) * image.width + x];
                continue;
            }
            const double sx = (x + 0.5) * image.width / width - 0.5, sy = (y + 0.5) * image.height / height - 0.5;
            if (kind == D3DX_FILTER_POINT) {
                const UINT px = std::min(image.width - 1, UINT(std::max(0.0, std::floor(sx + 0.5))));
                const UINT py = std::min(image.height - 1, UINT(std::max(0.0, std::floor(sy + 0.5))));
                o = image.argb[size_t(py) * image.width + px];
                continue;
            }
            const double fx = std::clamp(sx, 0.0, double(image.width - 1)), fy = std::clamp(sy, 0.0, double(image.height - 1));
            const UINT x0 = UINT(fx), y0 = UINT(fy);
            const UINT x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
            const double ax = fx - x0, ay = fy - y0;
            auto at = [&](UINT px, UINT py) { return image.argb[size_t(py) * image.width + px]; };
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

// The next level down: POINT takes each block's top-left pixel, NONE leaves the level black.
std::vector<uint32_t> nextLevel(const std::vector<uint32_t> &src, UINT width, UINT height, DWORD mipFilter)
{
    const UINT w = std::max(1u, width / 2), h = std::max(1u, height / 2);
    const DWORD kind = mipFilter & 0xFF;
    if (kind == D3DX_FILTER_NONE) return std::vector<uint32_t>(size_t(w) * h, 0);
    if (kind == D3DX_FILTER_POINT) {
        std::vector<uint32_t> out(size_t(w) * h);
        for (UINT y = 0; y < h; ++y)
            for (UINT x = 0; x < w; ++x) out[size_t(y) * w + x] = src[size_t(std::min(2 * y, height - 1)) * width + std::min(2 * x, width - 1)];
        return out;
    }
    return d3d9emu::halveArgb(src, width, height);
}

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
            argb = nextLevel(argb, width, height, mipFilter);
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

UINT resolveSize(UINT requested, UINT file)
{
    if (requested == 0 || requested == D3DX_DEFAULT) return roundUpToPowerOfTwo(file);
    if (requested == D3DX_DEFAULT_NONPOW2 || requested == D3DX_FROM_FILE) return file;
    return requested;
}

bool resolve(const DecodedImage &image, D3DRESOURCETYPE type, Load &load, D3DXIMAGE_INFO *info)
{
    const UINT fileHeight = image.cube ? image.width : image.height;
    if (info) {
        info->Width = image.width;
        info->Height = fileHeight;
        info->Depth = 1;
        info->MipLevels = 1;
        info->Format = formatOf(image);
        info->ResourceType = type;
        info->ImageFileFormat = fileFormatOf(image.format);
    }
    load.width = resolveSize(load.width, image.width);
    load.height = resolveSize(load.height, fileHeight);
    if (load.mipLevels == D3DX_DEFAULT) load.mipLevels = 0;
    else if (load.mipLevels == D3DX_FROM_FILE) load.mipLevels = 1;
    if (load.format == D3DFMT_UNKNOWN || load.format == D3DFMT_FROM_FILE) load.format = formatOf(image);
    if (load.filter == D3DX_DEFAULT) load.filter = D3DX_FILTER_TRIANGLE | D3DX_FILTER_DITHER;
    if (load.mipFilter == D3DX_DEFAULT) load.mipFilter = D3DX_FILTER_BOX;
    return d3d9emu::textureFormatInfo(load.format).supported;
}

// `image` at the load's size, its colour key's
// pixels made transparent black, as D3DX does.
std::vector<uint32_t> keyed(const DecodedImage &image, const Load &load)
{
    std::vector<uint32_t> argb = scaled(image, load.width, load.height, load.filter);
    if (load.colorKey)
        for (uint32_t &p : argb)
            if (p == load.colorKey) p = 0;
    return argb;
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

// Makes a texture by `create(levels, usage, pool, &texture)` and writes its levels by
// `fill(texture)`: directly where it locks, else through a system-memory twin and
// UpdateTexture (D3DPOOL_DEFAULT without DYNAMIC).
template <class T, class Create, class Fill>
HRESULT createFilled(IDirect3DDevice9 *device, UINT levels, DWORD usage, D3DPOOL pool, Create create, Fill fill,
                     T **out)
{
    T *texture = nullptr;
    HRESULT hr = create(levels, usage, pool, &texture);
    if (FAILED(hr)) return hr;
    if (pool == D3DPOOL_DEFAULT && !(usage & D3DUSAGE_DYNAMIC)) {
        T *staging = nullptr;
        const bool autoGen = (usage & D3DUSAGE_AUTOGENMIPMAP) != 0;
        hr = create(autoGen ? 1 : texture->GetLevelCount(), 0, D3DPOOL_SYSTEMMEM, &staging);
        if (SUCCEEDED(hr)) hr = fill(staging);
        if (SUCCEEDED(hr)) hr = device->UpdateTexture(staging, texture);
        if (staging) staging->Release();
    } else {
        hr = fill(texture);
    }
    if (FAILED(hr)) {
        texture->Release();
        return hr;
    }
    *out = texture;
    return D3D_OK;
}

HRESULT createFromImage(IDirect3DDevice9 *device, const DecodedImage &image, Load load, DWORD usage, D3DPOOL pool,
                        D3DXIMAGE_INFO *info, IDirect3DTexture9 **out)
{
    if (!resolve(image, D3DRTYPE_TEXTURE, load, info)) return D3DERR_INVALIDCALL;
    const std::vector<uint32_t> argb = keyed(image, load);
    return createFilled(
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
    if (!resolve(image, D3DRTYPE_CUBETEXTURE, load, info)) return D3DERR_INVALIDCALL;
    return createFilled(
        device, load.mipLevels, usage, pool,
        [&](UINT levels, DWORD u, D3DPOOL p, IDirect3DCubeTexture9 **t) {
            return device->CreateCubeTexture(load.width, levels, u, load.format, p, t, nullptr);
        },
        [&](IDirect3DCubeTexture9 *t) { return fillFaces(t, image, load); }, out);
}

// Reads a file named with either separator ("..\\sky.dds", as legacy code names them).
bool readNamedImage(LPCSTR path, DecodedImage &image)
{
    std::string file(path);
    std::replace(file.begin(), file.end(), '\\', '/');
    return d3d9emu::readImageFile(file, image);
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
    if (!readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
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
    if (!readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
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

extern "C" HRESULT WINAPI D3DXCreateTexture(IDirect3DDevice9 *device, UINT width, UINT height, UINT mipLevels,
                                            DWORD usage, D3DFORMAT format, D3DPOOL pool, IDirect3DTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !out) return D3DERR_INVALIDCALL;
    if (width == 0 || width == D3DX_DEFAULT) width = 256;
    if (height == 0 || height == D3DX_DEFAULT) height = 256;
    if (mipLevels == D3DX_DEFAULT) mipLevels = 0;
    if (format == D3DFMT_UNKNOWN) format = D3DFMT_A8R8G8B8;
    return device->CreateTexture(width, height, mipLevels, usage, format, pool, out, nullptr);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTexture(IDirect3DDevice9 *device, UINT width, UINT height, UINT depth,
                                                  UINT mipLevels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                  IDirect3DVolumeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !out) return D3DERR_INVALIDCALL;
    if (width == 0 || width == D3DX_DEFAULT) width = 256;
    if (height == 0 || height == D3DX_DEFAULT) height = 256;
    if (depth == 0 || depth == D3DX_DEFAULT) depth = 256;
    if (mipLevels == D3DX_DEFAULT) mipLevels = 0;
    if (format == D3DFMT_UNKNOWN) format = D3DFMT_A8R8G8B8;
    return device->CreateVolumeTexture(width, height, depth, mipLevels, usage, format, pool, out, nullptr);
}

extern "C" HRESULT WINAPI D3DXCreateCubeTexture(IDirect3DDevice9 *device, UINT size, UINT mipLevels, DWORD usage,
                                                D3DFORMAT format, D3DPOOL pool, IDirect3DCubeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !out) return D3DERR_INVALIDCALL;
    if (size == 0 || size == D3DX_DEFAULT) size = 256; // D3DX's default edge
    if (mipLevels == D3DX_DEFAULT) mipLevels = 0;
    if (format == D3DFMT_UNKNOWN) format = D3DFMT_A8R8G8B8;
    return device->CreateCubeTexture(size, mipLevels, usage, format, pool, out, nullptr);
}

extern "C" HRESULT WINAPI D3DXSaveTextureToFileA(LPCSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DBaseTexture9 *base,
                                                 const PALETTEENTRY *palette)
{
    if (!path || !base) return D3DERR_INVALIDCALL;
    IDirect3DTexture9 *texture = nullptr;
    if (FAILED(base->QueryInterface(IID_IDirect3DTexture9, reinterpret_cast<void **>(&texture)))) {
        // A cube texture: its positive x face's top level, as D3DX writes it.
        IDirect3DCubeTexture9 *cube = nullptr;
        if (FAILED(base->QueryInterface(IID_IDirect3DCubeTexture9, reinterpret_cast<void **>(&cube))))
            return D3DERR_INVALIDCALL;
        IDirect3DSurface9 *face = nullptr;
        HRESULT hr = cube->GetCubeMapSurface(D3DCUBEMAP_FACE_POSITIVE_X, 0, &face);
        cube->Release();
        if (FAILED(hr)) return hr;
        hr = D3DXSaveSurfaceToFileA(path, format, face, palette, nullptr);
        face->Release();
        return hr;
    }
    // The top level, as D3DXSaveSurfaceToFile writes a surface.
    D3DSURFACE_DESC desc;
    texture->GetLevelDesc(0, &desc);
    D3DLOCKED_RECT locked;
    HRESULT hr = texture->LockRect(0, &locked, nullptr, D3DLOCK_READONLY);
    if (SUCCEEDED(hr)) {
        hr = d3d9emu::saveLockedPixels("D3DXSaveTextureToFile", path, format, desc.Format, locked, desc.Width,
                                       desc.Height);
        texture->UnlockRect(0);
    }
    texture->Release();
    (void)palette;
    return hr;
}

extern "C" HRESULT WINAPI D3DXSaveTextureToFileW(LPCWSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DBaseTexture9 *base,
                                                 const PALETTEENTRY *palette)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXSaveTextureToFileA(narrow.c_str(), format, base, palette);
}
