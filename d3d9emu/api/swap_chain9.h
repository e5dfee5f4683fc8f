// IDirect3DSwapChain9: the device's implicit chain (its back buffer, window and parameters,
// a view the device owns) or an additional chain (CreateAdditionalSwapChain) with a back
// buffer and window of its own, for tools that draw into several windows. Presenting is the
// device's (Device9::presentChain); a chain only says what to present and where.
#pragma once

#include "api/com_object.h"

namespace d3d9emu::api {

class Surface9;

class SwapChain9 final : public DeviceChild<IDirect3DSwapChain9> {
public:
    // implicit: the device's own chain, of public count 0 (as Windows makes it); backBuffer
    // then is null (the device's, which Reset replaces). An additional chain holds a
    // reference to its back buffer.
    SwapChain9(Device9 *device, bool implicit, const D3DPRESENT_PARAMETERS &params, HWND window, Surface9 *backBuffer);
    ~SwapChain9() override;

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override;
    HRESULT STDMETHODCALLTYPE Present(const RECT *src, const RECT *dst, HWND window, const RGNDATA *dirty,
                                      DWORD flags) override;
    HRESULT STDMETHODCALLTYPE GetFrontBufferData(IDirect3DSurface9 *dst) override;
    HRESULT STDMETHODCALLTYPE GetBackBuffer(UINT index, D3DBACKBUFFER_TYPE type, IDirect3DSurface9 **surface) override;
    HRESULT STDMETHODCALLTYPE GetRasterStatus(D3DRASTER_STATUS *status) override;
    HRESULT STDMETHODCALLTYPE GetDisplayMode(D3DDISPLAYMODE *mode) override;
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override;
    HRESULT STDMETHODCALLTYPE GetPresentParameters(D3DPRESENT_PARAMETERS *params) override;

    bool implicit() const { return implicit_; }
    Surface9 *backBuffer() const;
    HWND window() const { return window_; }

private:
    bool implicit_;
    D3DPRESENT_PARAMETERS params_;
    HWND window_;
    Surface9 *backBuffer_;
};

} // namespace d3d9emu::api
