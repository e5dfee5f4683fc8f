// D3DX surfaces: loaded from image files, memory and other surfaces of any format, saved
// to image files, and what an image file holds (textures: d3dx_texture.cpp).
#include "d3dx/dds_file.h"
#include "d3dx/image_pixels.h"
#include "d3dx/wide_path.h"
#include "formats/texture_formats.h"
#include "util/log.h"

#include <d3dx9.h>

#include <cstdint>
#include <cstring>
#include <cwchar>
#include <string>
#include <vector>

namespace {

using d3d9emu::DecodedImage;

// OpenImageIO's name for the writer of each D3DX file format.
const char *fileTypeOf(D3DXIMAGE_FILEFORMAT format)
{
    switch (format) {
    case D3DXIFF_BMP: case D3DXIFF_DIB: return "bmp";
    case D3DXIFF_JPG: return "jpeg";
    case D3DXIFF_TGA: return "targa";
    case D3DXIFF_PNG: return "png";
    case D3DXIFF_PPM: return "pnm";
    case D3DXIFF_HDR: return "hdr";
    default: return nullptr;
    }
}

RECT wholeOf(UINT width, UINT height) { return RECT{0, 0, LONG(width), LONG(height)}; }

// A rectangle inside a width x height image; `empty` says whether one of no pixels is.
bool inside(const RECT &r, UINT width, UINT height, bool empty)
{
    if (r.left < 0 || r.top < 0 || UINT(r.right) > width || UINT(r.bottom) > height) return false;
    return empty ? r.left <= r.right && r.top <= r.bottom : r.left < r.right && r.top < r.bottom;
}

// What every D3DXLoadSurfaceFrom* does with its source pixels (width x height, A8R8G8B8):
// the colour key's made transparent black, the rest filtered to `dstRect` (all of `dst`
// when null) and written in its format.
HRESULT loadPixels(IDirect3DSurface9 *dst, const RECT *dstRect, std::vector<uint32_t> argb, UINT width, UINT height,
                   DWORD filter, D3DCOLOR colorKey)
{
    if (!d3d9emu::resolveFilter(filter, D3DX_FILTER_TRIANGLE | D3DX_FILTER_DITHER)) return D3DERR_INVALIDCALL;
    D3DSURFACE_DESC desc;
    if (FAILED(dst->GetDesc(&desc))) return D3DERR_INVALIDCALL;
    const RECT to = dstRect ? *dstRect : wholeOf(desc.Width, desc.Height);
    if (!inside(to, desc.Width, desc.Height, true)) return D3DERR_INVALIDCALL;
    if (to.left == to.right || to.top == to.bottom) return D3D_OK;
    d3d9emu::applyColorKey(argb, colorKey);
    return d3d9emu::writeSurfaceArgb(
        dst, to,
        d3d9emu::scaledArgb(std::move(argb), width, height, UINT(to.right - to.left), UINT(to.bottom - to.top), filter));
}

// An image file's `srcRect` (all when null) into `dst`, and what the file holds in `info`.
HRESULT loadImage(IDirect3DSurface9 *dst, const RECT *dstRect, const DecodedImage &image, const RECT *srcRect,
                  DWORD filter, D3DCOLOR colorKey, D3DXIMAGE_INFO *info)
{
    const UINT height = image.cube ? image.width : image.height; // a cube map: its first face
    const RECT from = srcRect ? *srcRect : wholeOf(image.width, height);
    if (!inside(from, image.width, height, false)) return D3DERR_INVALIDCALL;
    if (info) *info = d3d9emu::imageInfoOf(image);
    return loadPixels(dst, dstRect, d3d9emu::croppedArgb(image.argb.data(), image.width, from),
                      UINT(from.right - from.left), UINT(from.bottom - from.top), filter, colorKey);
}

// A surface's rectangle as a PFM file: RGB floats in [0, 1] (as D3D9 samples the format),
// rows from the bottom up, little-endian (the negative scale).
std::vector<uint8_t> pfmFile(const std::vector<uint32_t> &argb, UINT width, UINT height)
{
    const std::string header = "PF\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
    std::vector<uint8_t> file(header.begin(), header.end());
    file.reserve(file.size() + size_t(width) * height * 12);
    for (UINT y = height; y-- > 0;)
        for (UINT x = 0; x < width; ++x)
            for (int shift : {16, 8, 0}) {
                const float v = float((argb[size_t(y) * width + x] >> shift) & 0xFF) / 255.0f;
                uint8_t bytes[4];
                std::memcpy(bytes, &v, 4);
                file.insert(file.end(), bytes, bytes + 4);
            }
    return file;
}

} // namespace

extern "C" HRESULT WINAPI D3DXSaveSurfaceToFileA(LPCSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DSurface9 *surface,
                                                 const PALETTEENTRY *, const RECT *rect)
{
    if (!path || !surface) return D3DERR_INVALIDCALL;
    D3DSURFACE_DESC desc;
    if (FAILED(surface->GetDesc(&desc))) return D3DERR_INVALIDCALL;
    const d3d9emu::TextureFormatInfo info = d3d9emu::textureFormatInfo(desc.Format);
    if (!info.supported) return D3DERR_INVALIDCALL; // depth formats
    const RECT area = rect ? *rect : wholeOf(desc.Width, desc.Height);
    if (!inside(area, desc.Width, desc.Height, false)) return D3DERR_INVALIDCALL;
    const UINT w = UINT(area.right - area.left), h = UINT(area.bottom - area.top);
    if (format == D3DXIFF_DDS) { // the surface's own format, its bytes as they are
        d3d9emu::DdsImage image;
        image.format = desc.Format;
        image.width = w;
        image.height = h;
        image.data.emplace_back();
        std::vector<uint8_t> file;
        if (FAILED(d3d9emu::readSurfaceBytes(surface, area, image.data[0])) || !d3d9emu::encodeDds(image, file))
            return D3DERR_INVALIDCALL;
        return d3d9emu::writeFileBytes(path, file) ? D3D_OK : D3DERR_INVALIDCALL;
    }
    const char *fileType = fileTypeOf(format);
    if (!fileType && format != D3DXIFF_PFM) {
        d3d9emu::logError("D3DXSaveSurfaceToFile: file format %d is not supported", int(format));
        return D3DERR_INVALIDCALL;
    }
    std::vector<uint32_t> argb; // as D3D9 samples the format
    if (FAILED(d3d9emu::readSurfaceArgb(surface, area, argb))) return D3DERR_INVALIDCALL;
    if (format == D3DXIFF_PFM) return d3d9emu::writeFileBytes(path, pfmFile(argb, w, h)) ? D3D_OK : D3DERR_INVALIDCALL;
    return d3d9emu::writeImageFile(path, reinterpret_cast<const uint8_t *>(argb.data()), w, h, int(w * 4),
                                   info.alpha ? D3DFMT_A8R8G8B8 : D3DFMT_X8R8G8B8, fileType)
               ? D3D_OK
               : D3DERR_INVALIDCALL;
}

bool d3d9emu::narrowPath(LPCWSTR path, std::string &out)
{
    if (!path) return false;
    std::mbstate_t state{};
    const wchar_t *src = path;
    const size_t n = std::wcsrtombs(nullptr, &src, 0, &state);
    if (n == size_t(-1)) return false;
    out.assign(n, '\0');
    src = path;
    std::wcsrtombs(out.data(), &src, n, &state);
    return true;
}

extern "C" HRESULT WINAPI D3DXSaveSurfaceToFileW(LPCWSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DSurface9 *surface,
                                                 const PALETTEENTRY *palette, const RECT *rect)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXSaveSurfaceToFileA(narrow.c_str(), format, surface, palette, rect);
}

extern "C" HRESULT WINAPI D3DXLoadSurfaceFromMemory(IDirect3DSurface9 *dst, const PALETTEENTRY *, const RECT *dstRect,
                                                    const void *src, D3DFORMAT srcFormat, UINT srcPitch,
                                                    const PALETTEENTRY *, const RECT *srcRect, DWORD filter,
                                                    D3DCOLOR colorKey)
{
    if (!dst || !src || !srcRect) return D3DERR_INVALIDCALL;
    const d3d9emu::TextureFormatInfo info = d3d9emu::textureFormatInfo(srcFormat);
    if (!info.supported) {
        d3d9emu::logError("D3DXLoadSurfaceFromMemory: source format %u is not supported", unsigned(srcFormat));
        return E_FAIL;
    }
    const RECT &r = *srcRect;
    if (r.left < 0 || r.top < 0 || r.left > r.right || r.top > r.bottom) return D3DERR_INVALIDCALL;
    if (info.compressed && ((r.left | r.top) & 3)) return D3DERR_INVALIDCALL; // whole blocks
    const UINT w = UINT(r.right - r.left), h = UINT(r.bottom - r.top);
    if (w == 0 || h == 0) return D3D_OK;
    std::vector<uint32_t> argb(size_t(w) * h);
    d3d9emu::decodeToArgb(srcFormat, static_cast<const uint8_t *>(src) + d3d9emu::imageRectOffset(srcFormat, srcPitch, r),
                          srcPitch, w, h, argb.data());
    return loadPixels(dst, dstRect, std::move(argb), w, h, filter, colorKey);
}

extern "C" HRESULT WINAPI D3DXLoadSurfaceFromSurface(IDirect3DSurface9 *dst, const PALETTEENTRY *, const RECT *dstRect,
                                                     IDirect3DSurface9 *src, const PALETTEENTRY *, const RECT *srcRect,
                                                     DWORD filter, D3DCOLOR colorKey)
{
    if (!dst || !src) return D3DERR_INVALIDCALL;
    D3DSURFACE_DESC desc;
    if (FAILED(src->GetDesc(&desc))) return D3DERR_INVALIDCALL;
    const RECT from = srcRect ? *srcRect : wholeOf(desc.Width, desc.Height);
    if (!inside(from, desc.Width, desc.Height, false)) return D3DERR_INVALIDCALL;
    std::vector<uint32_t> argb;
    const HRESULT hr = d3d9emu::readSurfaceArgb(src, from, argb);
    if (FAILED(hr)) return hr;
    return loadPixels(dst, dstRect, std::move(argb), UINT(from.right - from.left), UINT(from.bottom - from.top), filter,
                      colorKey);
}

extern "C" HRESULT WINAPI D3DXLoadSurfaceFromFileInMemory(IDirect3DSurface9 *dst, const PALETTEENTRY *,
                                                          const RECT *dstRect, const void *data, UINT size,
                                                          const RECT *srcRect, DWORD filter, D3DCOLOR colorKey,
                                                          D3DXIMAGE_INFO *info)
{
    if (!dst || !data || !size) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readImageMemory(data, size, image)) return D3DXERR_INVALIDDATA;
    return loadImage(dst, dstRect, image, srcRect, filter, colorKey, info);
}

extern "C" HRESULT WINAPI D3DXLoadSurfaceFromFileA(IDirect3DSurface9 *dst, const PALETTEENTRY *, const RECT *dstRect,
                                                   LPCSTR path, const RECT *srcRect, DWORD filter, D3DCOLOR colorKey,
                                                   D3DXIMAGE_INFO *info)
{
    if (!dst || !path) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
    return loadImage(dst, dstRect, image, srcRect, filter, colorKey, info);
}

extern "C" HRESULT WINAPI D3DXLoadSurfaceFromFileW(IDirect3DSurface9 *dst, const PALETTEENTRY *palette,
                                                   const RECT *dstRect, LPCWSTR path, const RECT *srcRect, DWORD filter,
                                                   D3DCOLOR colorKey, D3DXIMAGE_INFO *info)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXLoadSurfaceFromFileA(dst, palette, dstRect, narrow.c_str(), srcRect, filter, colorKey, info);
}

extern "C" HRESULT WINAPI D3DXGetImageInfoFromFileInMemory(const void *data, UINT size, D3DXIMAGE_INFO *info)
{
    if (!data || !size) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readImageMemory(data, size, image)) return D3DXERR_INVALIDDATA;
    if (info) *info = d3d9emu::imageInfoOf(image);
    return D3D_OK;
}

extern "C" HRESULT WINAPI D3DXGetImageInfoFromFileA(LPCSTR path, D3DXIMAGE_INFO *info)
{
    if (!path) return D3DERR_INVALIDCALL;
    DecodedImage image;
    if (!d3d9emu::readNamedImage(path, image)) return D3DXERR_INVALIDDATA;
    if (info) *info = d3d9emu::imageInfoOf(image);
    return D3D_OK;
}

extern "C" HRESULT WINAPI D3DXGetImageInfoFromFileW(LPCWSTR path, D3DXIMAGE_INFO *info)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXGetImageInfoFromFileA(narrow.c_str(), info);
}
