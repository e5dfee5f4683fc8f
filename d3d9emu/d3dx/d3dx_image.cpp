// D3DX image files: D3DXSaveSurfaceToFile through OpenImageIO (textures: d3dx_texture.cpp).
#include "d3dx/wide_path.h"
#include "present/image_file.h"
#include "util/log.h"

#include <d3dx9.h>

#include <cwchar>
#include <string>

namespace {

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

} // namespace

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

extern "C" HRESULT WINAPI D3DXSaveSurfaceToFileA(LPCSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DSurface9 *surface,
                                                 const PALETTEENTRY *, const RECT *rect)
{
    if (!path || !surface) return D3DERR_INVALIDCALL;
    const char *fileType = fileTypeOf(format);
    if (!fileType) {
        d3d9emu::logError("D3DXSaveSurfaceToFile: file format %d is not supported", int(format));
        return D3DERR_INVALIDCALL;
    }
    D3DSURFACE_DESC desc;
    if (FAILED(surface->GetDesc(&desc))) return D3DERR_INVALIDCALL;
    if (desc.Format != D3DFMT_A8R8G8B8 && desc.Format != D3DFMT_X8R8G8B8) return D3DERR_INVALIDCALL;
    D3DLOCKED_RECT locked;
    if (FAILED(surface->LockRect(&locked, rect, D3DLOCK_READONLY))) return D3DERR_INVALIDCALL;
    const UINT w = rect ? UINT(rect->right - rect->left) : desc.Width;
    const UINT h = rect ? UINT(rect->bottom - rect->top) : desc.Height;
    const bool ok = d3d9emu::writeImageFile(path, static_cast<const uint8_t *>(locked.pBits), w, h, locked.Pitch,
                                            desc.Format, fileType);
    surface->UnlockRect();
    return ok ? D3D_OK : D3DERR_INVALIDCALL;
}

extern "C" HRESULT WINAPI D3DXSaveSurfaceToFileW(LPCWSTR path, D3DXIMAGE_FILEFORMAT format, IDirect3DSurface9 *surface,
                                                 const PALETTEENTRY *palette, const RECT *rect)
{
    std::string narrow;
    if (!d3d9emu::narrowPath(path, narrow)) return D3DERR_INVALIDCALL;
    return D3DXSaveSurfaceToFileA(narrow.c_str(), format, surface, palette, rect);
}
