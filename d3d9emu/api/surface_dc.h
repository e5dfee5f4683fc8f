// What IDirect3DSurface9::GetDC hands out: a device context over the surface's pixels, which
// stay locked until ReleaseDC. The Win32 layer's GDI finds one by its handle and draws into
// those pixels; the DC's GDI state (selected objects, colours) is the Win32 layer's.
#pragma once

#include <d3d9.h>

#include <cstdint>

namespace d3d9emu::api {

struct SurfaceDc {
    uint8_t *bits = nullptr;
    int pitch = 0;
    UINT width = 0, height = 0;
    D3DFORMAT format = D3DFMT_UNKNOWN; // one GetDC takes: 32-bit or 16-bit RGB
    uint64_t serial = 0;               // a new one each GetDC, so GDI state starts afresh
};

// The surface DC a handle is, or null when it is none (any other value, freed ones too).
SurfaceDc *findSurfaceDc(HDC dc);

// Whether GetDC takes a surface of this format (Windows' drivers give DCs of these).
bool formatHasDc(D3DFORMAT format);

} // namespace d3d9emu::api
