// D3DX volumes: loaded from memory, from other volumes and from image files (DDS volume
// textures through OpenImageIO; any 2D image as one slice), volume textures made from such
// files, and volumes saved to DDS files. Texels go through A8R8G8B8 as the surface
// loaders' do (d3dx_surface.cpp).
#include "d3dx/dds_file.h"
#include "d3dx/image_pixels.h"
#include "d3dx/wide_path.h"
#include "formats/texture_formats.h"
#include "util/log.h"

#include <d3dx9.h>

#include <string>
#include <vector>

namespace {

using d3d9emu::DecodedImage;

D3DBOX wholeBox(UINT w, UINT h, UINT d) { return D3DBOX{0, 0, w, h, 0, d}; }

bool boxInside(const D3DBOX &b, UINT w, UINT h, UINT d)
{
    return b.Left < b.Right && b.Top < b.Bottom && b.Front < b.Back && b.Right <= w && b.Bottom <= h && b.Back <= d;
}

UINT boxWidth(const D3DBOX &b) { return b.Right - b.Left; }
UINT boxHeight(const D3DBOX &b) { return b.Bottom - b.Top; }
UINT boxDepth(const D3DBOX &b) { return b.Back - b.Front; }
RECT planeOf(const D3DBOX &b) { return RECT{LONG(b.Left), LONG(b.Top), LONG(b.Right), LONG(b.Bottom)}; }

// w x h x d texels at another size: each destination slice from the source slice under its
// centre in depth (NONE: the slice at the same depth, transparent black past the source),
// scaled in its plane by the surface loaders' filter.
std::vector<uint32_t> scaledVolume(const std::vector<uint32_t> &src, UINT w, UINT h, UINT d, UINT tw, UINT th,
                                   UINT td, DWORD filter)
{
    const size_t slice = size_t(w) * h;
    const bool none = (filter & 0x7) == D3DX_FILTER_NONE;
    std::vector<uint32_t> out;
    out.reserve(size_t(tw) * th * td);
    for (UINT z = 0; z < td; ++z) {
        const UINT from = none ? z : UINT((uint64_t(2 * z + 1) * d) / (2 * uint64_t(td)));
        std::vector<uint32_t> plane(slice, 0);
        if (from < d) plane.assign(src.begin() + from * slice, src.begin() + (from + 1) * slice);
        const std::vector<uint32_t> scaled = d3d9emu::scaledArgb(std::move(plane), w, h, tw, th, filter);
        out.insert(out.end(), scaled.begin(), scaled.end());
    }
    return out;
}

// What every D3DXLoadVolumeFrom* does with its source texels (w x h x d): the colour key's
// made transparent black, the rest scaled to `dstBox` (all of `dst` when null) and written.
HRESULT loadVolume(IDirect3DVolume9 *dst, const D3DBOX *dstBox, std::vector<uint32_t> argb, UINT w, UINT h, UINT d,
                   DWORD filter, D3DCOLOR colorKey)
{
    if (!d3d9emu::resolveFilter(filter, D3DX_FILTER_TRIANGLE | D3DX_FILTER_DITHER)) return D3DERR_INVALIDCALL;
    D3DVOLUME_DESC desc;
    if (FAILED(dst->GetDesc(&desc))) return D3DERR_INVALIDCALL;
    const D3DBOX to = dstBox ? *dstBox : wholeBox(desc.Width, desc.Height, desc.Depth);
    if (!boxInside(to, desc.Width, desc.Height, desc.Depth)) return D3DERR_INVALIDCALL;
    d3d9emu::applyColorKey(argb, colorKey);
    const HRESULT hr = d3d9emu::writeVolumeArgb(
        dst, to, scaledVolume(argb, w, h, d, boxWidth(to), boxHeight(to), boxDepth(to), filter));
    if (FAILED(hr)) d3d9emu::logError("D3DX: a volume that does not lock (D3DPOOL_DEFAULT) cannot be loaded");
    return hr;
}

// `srcBox` of an image file's texels (all when null) into `dst`, what it holds in `info`.
HRESULT loadImage(IDirect3DVolume9 *dst, const D3DBOX *dstBox, const DecodedImage &image, const D3DBOX *srcBox,
                  DWORD filter, D3DCOLOR colorKey, D3DXIMAGE_INFO *info)
{
    if (image.cube) return D3DXERR_INVALIDDATA;
    const D3DBOX from = srcBox ? *srcBox : wholeBox(image.width, image.height, image.depth);
    if (!boxInside(from, image.width, image.height, image.depth)) return D3DERR_INVALIDCALL;
    if (info) *info = d3d9emu::imageInfoOf(image);
    std::vector<uint32_t> argb;
    const size_t slice = size_t(image.width) * image.height;
    for (UINT z = from.Front; z < from.Back; ++z) {
        const std::vector<uint32_t> part =
            d3d9emu::croppedArgb(image.argb.data() + z * slice, image.width, planeOf(from));
        argb.insert(argb.end(), part.begin(), part.end());
    }
    return loadVolume(dst, dstBox, std::move(argb), boxWidth(from), boxHeight(from), boxDepth(from), filter,
                      colorKey);
}

// A volume texture from a decoded file, as D3DXCreateVolumeTextureFromFileEx makes it.
HRESULT createFromImage(IDirect3DDevice9 *device, const DecodedImage &image, UINT width, UINT height, UINT depth,
                        UINT mipLevels, DWORD usage, D3DFORMAT format, D3DPOOL pool, DWORD filter, DWORD mipFilter,
                        D3DCOLOR colorKey, D3DXIMAGE_INFO *info, IDirect3DVolumeTexture9 **out)
{
    if (image.cube) return D3DXERR_INVALIDDATA;
    const D3DXIMAGE_INFO file = d3d9emu::imageInfoOf(image);
    if (info) *info = file;
    width = d3d9emu::resolveSize(width, image.width);
    height = d3d9emu::resolveSize(height, image.height);
    depth = d3d9emu::resolveSize(depth, image.depth);
    if (mipLevels == D3DX_DEFAULT) mipLevels = 0;
    else if (mipLevels == D3DX_FROM_FILE) mipLevels = 1;
    if (format == D3DFMT_UNKNOWN || format == D3DFMT_FROM_FILE) format = file.Format;
    if (mipFilter == D3DX_DEFAULT) mipFilter = D3DX_FILTER_BOX;
    HRESULT hr = D3DXCheckVolumeTextureRequirements(device, &width, &height, &depth, &mipLevels, usage, &format, pool);
    if (FAILED(hr)) return hr;
    return d3d9emu::createFilled(
        device, mipLevels, usage, pool,
        [&](UINT levels, DWORD u, D3DPOOL p, IDirect3DVolumeTexture9 **t) {
            return device->CreateVolumeTexture(width, height, depth, levels, u, format, p, t, nullptr);
        },
        [&](IDirect3DVolumeTexture9 *t) {
            IDirect3DVolume9 *top = nullptr;
            HRESULT result = t->GetVolumeLevel(0, &top);
            if (SUCCEEDED(result)) result = loadImage(top, nullptr, image, nullptr, filter, colorKey, nullptr);
            if (top) top->Release();
            // The other levels from the top one, unless the mip filter is NONE (D3DX writes none).
            if (SUCCEEDED(result) && t->GetLevelCount() > 1 && (mipFilter & 0x7) != D3DX_FILTER_NONE)
                result = D3DXFilterTexture(t, nullptr, 0, mipFilter);
            return result;
        },
        out);
}

} // namespace

extern "C" HRESULT WINAPI D3DXLoadVolumeFromMemory(IDirect3DVolume9 *dst, const PALETTEENTRY *, const D3DBOX *dstBox,
                                                   const void *src, D3DFORMAT srcFormat, UINT srcRowPitch,
                                                   UINT srcSlicePitch, const PALETTEENTRY *, const D3DBOX *srcBox,
                                                   DWORD filter, D3DCOLOR colorKey)
{
    if (!dst || !src || !srcBox || !d3d9emu::textureFormatInfo(srcFormat).supported) return D3DERR_INVALIDCALL;
    const D3DBOX &b = *srcBox;
    const RECT plane = planeOf(b);
    if (b.Left >= b.Right || b.Top >= b.Bottom || b.Front >= b.Back ||
        !d3d9emu::validImageRect(srcFormat, b.Right, b.Bottom, &plane))
        return D3DERR_INVALIDCALL;
    const UINT w = boxWidth(b), h = boxHeight(b);
    std::vector<uint32_t> argb(size_t(w) * h * boxDepth(b));
    const size_t offset = d3d9emu::imageRectOffset(srcFormat, srcRowPitch, plane);
    for (UINT z = 0; z < boxDepth(b); ++z)
        d3d9emu::decodeToArgb(srcFormat,
                              static_cast<const uint8_t *>(src) + size_t(b.Front + z) * srcSlicePitch + offset,
                              srcRowPitch, w, h, &argb[size_t(z) * w * h]);
    return loadVolume(dst, dstBox, std::move(argb), w, h, boxDepth(b), filter, colorKey);
}

extern "C" HRESULT WINAPI D3DXLoadVolumeFromVolume(IDirect3DVolume9 *dst, const PALETTEENTRY *, const D3DBOX *dstBox,
                                                   IDirect3DVolume9 *src, const PALETTEENTRY *, const D3DBOX *srcBox,
                                                   DWORD filter, D3DCOLOR colorKey)
{
    D3DVOLUME_DESC desc;
    if (!dst || !src || FAILED(src->GetDesc(&desc))) return D3DERR_INVALIDCALL;
    const D3DBOX from = srcBox ? *srcBox : wholeBox(desc.Width, desc.Height, desc.Depth);
    if (!boxInside(from, desc.Width, desc.Height, desc.Depth)) return D3DERR_INVALIDCALL;
    std::vector<uint32_t> argb;
    if (FAILED(d3d9emu::readVolumeArgb(src, from, argb))) return D3DERR_INVALIDCALL;
    return loadVolume(dst, dstBox, std::move(argb), boxWidth(from), boxHeight(from), boxDepth(from), filter,
                      colorKey);
}

extern "C" HRESULT WINAPI D3DXLoadVolumeFromFileInMemory(IDirect3DVolume9 *dst, const PALETTEENTRY *,
                                                         const D3DBOX *dstBox, const void *data, UINT size,
                                                         const D3DBOX *srcBox, DWORD filter, D3DCOLOR colorKey,
                                                         D3DXIMAGE_INFO *info)
{
    if (!dst || !data || size == 0) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readImageMemory(data, size, image)) return D3DXERR_INVALIDDATA;
    return loadImage(dst, dstBox, image, srcBox, filter, colorKey, info);
}

extern "C" HRESULT WINAPI D3DXLoadVolumeFromFileA(IDirect3DVolume9 *dst, const PALETTEENTRY *, const D3DBOX *dstBox,
                                                  LPCSTR path, const D3DBOX *srcBox, DWORD filter, D3DCOLOR colorKey,
                                                  D3DXIMAGE_INFO *info)
{
    if (!dst || !path) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
    return loadImage(dst, dstBox, image, srcBox, filter, colorKey, info);
}

extern "C" HRESULT WINAPI D3DXLoadVolumeFromFileW(IDirect3DVolume9 *dst, const PALETTEENTRY *palette,
                                                  const D3DBOX *dstBox, LPCWSTR path, const D3DBOX *srcBox,
                                                  DWORD filter, D3DCOLOR colorKey, D3DXIMAGE_INFO *info)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXLoadVolumeFromFileA(dst, palette, dstBox, narrow.c_str(), srcBox, filter, colorKey, info);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTextureFromFileInMemoryEx(
    IDirect3DDevice9 *device, const void *data, UINT size, UINT width, UINT height, UINT depth, UINT mipLevels,
    DWORD usage, D3DFORMAT format, D3DPOOL pool, DWORD filter, DWORD mipFilter, D3DCOLOR colorKey,
    D3DXIMAGE_INFO *info, PALETTEENTRY *, IDirect3DVolumeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !data || size == 0 || !out) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readImageMemory(data, size, image)) return D3DXERR_INVALIDDATA;
    return createFromImage(device, image, width, height, depth, mipLevels, usage, format, pool, filter, mipFilter,
                           colorKey, info, out);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTextureFromFileInMemory(IDirect3DDevice9 *device, const void *data,
                                                                  UINT size, IDirect3DVolumeTexture9 **out)
{
    return D3DXCreateVolumeTextureFromFileInMemoryEx(device, data, size, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT,
                                                     D3DX_DEFAULT, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_DEFAULT,
                                                     D3DX_DEFAULT, 0, nullptr, nullptr, out);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTextureFromFileExA(IDirect3DDevice9 *device, LPCSTR path, UINT width,
                                                             UINT height, UINT depth, UINT mipLevels, DWORD usage,
                                                             D3DFORMAT format, D3DPOOL pool, DWORD filter,
                                                             DWORD mipFilter, D3DCOLOR colorKey, D3DXIMAGE_INFO *info,
                                                             PALETTEENTRY *, IDirect3DVolumeTexture9 **out)
{
    if (out) *out = nullptr;
    if (!device || !path || !out) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
    return createFromImage(device, image, width, height, depth, mipLevels, usage, format, pool, filter, mipFilter,
                           colorKey, info, out);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTextureFromFileExW(IDirect3DDevice9 *device, LPCWSTR path, UINT width,
                                                             UINT height, UINT depth, UINT mipLevels, DWORD usage,
                                                             D3DFORMAT format, D3DPOOL pool, DWORD filter,
                                                             DWORD mipFilter, D3DCOLOR colorKey, D3DXIMAGE_INFO *info,
                                                             PALETTEENTRY *palette, IDirect3DVolumeTexture9 **out)
{
    std::string narrow;
    if (out) *out = nullptr;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXCreateVolumeTextureFromFileExA(device, narrow.c_str(), width, height, depth, mipLevels, usage, format,
                                              pool, filter, mipFilter, colorKey, info, palette, out);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTextureFromFileA(IDirect3DDevice9 *device, LPCSTR path,
                                                           IDirect3DVolumeTexture9 **out)
{
    return D3DXCreateVolumeTextureFromFileExA(device, path, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                              D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr,
                                              nullptr, out);
}

extern "C" HRESULT WINAPI D3DXCreateVolumeTextureFromFileW(IDirect3DDevice9 *device, LPCWSTR path,
                                                           IDirect3DVolumeTexture9 **out)
{
    return D3DXCreateVolumeTextureFromFileExW(device, path, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                              D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr,
                                              nullptr, out);
}

extern "C" HRESULT WINAPI D3DXSaveVolumeToFileA(LPCSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DVolume9 *volume,
                                                const PALETTEENTRY *, const D3DBOX *box)
{
    D3DVOLUME_DESC desc;
    if (!path || !volume || FAILED(volume->GetDesc(&desc))) return D3DERR_INVALIDCALL;
    if (format != D3DXIFF_DDS) { // the other files hold no volume
        d3d9emu::logError("D3DXSaveVolumeToFile: file format %d is not supported (DDS is)", int(format));
        return D3DERR_INVALIDCALL;
    }
    const D3DBOX b = box ? *box : wholeBox(desc.Width, desc.Height, desc.Depth);
    d3d9emu::DdsImage image;
    image.format = desc.Format;
    image.width = boxWidth(b);
    image.height = boxHeight(b);
    image.depth = boxDepth(b);
    image.kind = d3d9emu::DdsImage::Kind::Volume;
    image.data.emplace_back();
    if (!boxInside(b, desc.Width, desc.Height, desc.Depth) ||
        FAILED(d3d9emu::readVolumeBytes(volume, b, image.data[0])))
        return D3DERR_INVALIDCALL;
    std::vector<uint8_t> file;
    if (!d3d9emu::encodeDds(image, file)) return D3DERR_INVALIDCALL;
    return d3d9emu::writeFileBytes(path, file) ? D3D_OK : D3DERR_INVALIDCALL;
}

extern "C" HRESULT WINAPI D3DXSaveVolumeToFileW(LPCWSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DVolume9 *volume,
                                                const PALETTEENTRY *palette, const D3DBOX *box)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXSaveVolumeToFileA(narrow.c_str(), format, volume, palette, box);
}
