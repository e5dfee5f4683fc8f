// What D3DX's image functions share: pixels as A8R8G8B8 (as D3D9 samples their format), read
// from and written into surfaces of any format through the public API, resized by D3DX's
// filters, and the image files named as legacy code names them.
#pragma once

#include "present/image_file.h"

#include <d3dx9.h>

#include <cstdint>
#include <vector>

namespace d3d9emu {

// D3DX_DEFAULT replaced by `defaultFilter`; false for a value D3DX refuses: a filter kind
// other than NONE..BOX, or bits that are no D3DX_FILTER_ flag.
bool resolveFilter(DWORD &filter, DWORD defaultFilter);

// A width x height image at another size by a D3DX filter: NONE keeps the top-left pixels
// (transparent black past the image), POINT takes the nearest, the others sample bilinearly
// (a box at exactly half the size). The same size gives `src` back.
std::vector<uint32_t> scaledArgb(std::vector<uint32_t> src, UINT width, UINT height, UINT toWidth, UINT toHeight,
                                 DWORD filter);

// `rect` of a width-wide image.
std::vector<uint32_t> croppedArgb(const uint32_t *src, UINT width, const RECT &rect);

// The next mip level down as the loaders make it: POINT takes each block's top-left pixel,
// NONE leaves it black (D3DX writes no levels then), the others average 2x2 blocks.
std::vector<uint32_t> nextMipLevel(const std::vector<uint32_t> &src, UINT width, UINT height, DWORD mipFilter);

// The colour key's pixels made transparent black, as D3DX does (0: no key).
void applyColorKey(std::vector<uint32_t> &argb, D3DCOLOR key);

// `rect` of `surface` as A8R8G8B8: locked where it locks, else (a render target: the back
// buffer, a render-target texture's level) read back into system memory first.
HRESULT readSurfaceArgb(IDirect3DSurface9 *surface, const RECT &rect, std::vector<uint32_t> &argb);

// `rect` of `surface` in its format's own layout, rows (of 4x4 blocks, compressed) at
// levelPitch of its width, as a DDS file holds them: locked where it locks, else a render
// target read back. A compressed rectangle must be of whole blocks.
HRESULT readSurfaceBytes(IDirect3DSurface9 *surface, const RECT &rect, std::vector<uint8_t> &bytes);

// `box` of a volume as A8R8G8B8, slice after slice, and `argb` (box's size) written into it
// in its format: the volume must lock.
HRESULT readVolumeArgb(IDirect3DVolume9 *volume, const D3DBOX &box, std::vector<uint32_t> &argb);
HRESULT writeVolumeArgb(IDirect3DVolume9 *volume, const D3DBOX &box, const std::vector<uint32_t> &argb);

// `box` of a volume in its format's layout, slice after slice, each at levelPitch.
HRESULT readVolumeBytes(IDirect3DVolume9 *volume, const D3DBOX &box, std::vector<uint8_t> &bytes);

// Writes `bytes` to `path`; false, with the reason on stderr, when it cannot.
bool writeFileBytes(LPCSTR path, const std::vector<uint8_t> &bytes);

// `argb` (rect's size) written into `rect` of `surface` in its format: locked where it
// locks, else through a system-memory surface and UpdateSurface (D3DPOOL_DEFAULT). The
// compressed formats keep the pixels of their edge blocks outside `rect`.
HRESULT writeSurfaceArgb(IDirect3DSurface9 *surface, const RECT &rect, const std::vector<uint32_t> &argb);

// Reads a file named with either separator ("..\\sky.dds", as legacy code names them).
bool readNamedImage(LPCSTR path, DecodedImage &image);

// What a file holds, as D3DXGetImageInfoFromFile tells it.
D3DXIMAGE_INFO imageInfoOf(const DecodedImage &image);

// A loader's size for a side from the one it asked for and the file's: D3DX_DEFAULT (or 0)
// the file's rounded up to a power of two, D3DX_DEFAULT_NONPOW2 and D3DX_FROM_FILE the file's.
UINT resolveSize(UINT requested, UINT file);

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

} // namespace d3d9emu
