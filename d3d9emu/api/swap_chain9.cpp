#include "api/swap_chain9.h"
#include "api/device9.h"
#include "api/surface9.h"

namespace d3d9emu::api {

SwapChain9::SwapChain9(Device9 *device, bool implicit, const D3DPRESENT_PARAMETERS &params, HWND window,
                       Surface9 *backBuffer)
    : DeviceChild(device, implicit, "IDirect3DSwapChain9"), implicit_(implicit), params_(params), window_(window),
      backBuffer_(backBuffer)
{
}

SwapChain9::~SwapChain9()
{
    if (backBuffer_) backBuffer_->Release();
}

HRESULT SwapChain9::QueryInterface(REFIID riid, void **object)
{
    if (!object) return E_POINTER;
    *object = nullptr;
    if (!IsEqualGUID(riid, IID_IUnknown) && !IsEqualGUID(riid, IID_IDirect3DSwapChain9)) return E_NOINTERFACE;
    AddRef();
    *object = static_cast<IDirect3DSwapChain9 *>(this);
    return S_OK;
}

Surface9 *SwapChain9::backBuffer() const { return implicit_ ? device_->implicitBackBuffer() : backBuffer_; }

HRESULT SwapChain9::Present(const RECT *src, const RECT *dst, HWND window, const RGNDATA *, DWORD)
{
    return device_->presentChain(*this, src, dst, window);
}

HRESULT SwapChain9::GetFrontBufferData(IDirect3DSurface9 *dst) { return device_->frontBufferData(*this, dst); }

HRESULT SwapChain9::GetBackBuffer(UINT index, D3DBACKBUFFER_TYPE, IDirect3DSurface9 **surface)
{
    // The type is not looked at (Wine's tests: any value gives the back buffer).
    const auto guard = lockDevice(device_);
    if (!surface) return D3DERR_INVALIDCALL;
    const D3DPRESENT_PARAMETERS params = implicit_ ? device_->presentParameters() : params_;
    if (index >= std::max(1u, params.BackBufferCount)) return D3DERR_INVALIDCALL; // (the pointer left as it was)
    // Every back buffer of a chain is the same surface: frames are rendered in place.
    *surface = backBuffer();
    (*surface)->AddRef();
    return D3D_OK;
}

HRESULT SwapChain9::GetRasterStatus(D3DRASTER_STATUS *status) { return device_->GetRasterStatus(0, status); }

HRESULT SwapChain9::GetDisplayMode(D3DDISPLAYMODE *mode) { return device_->GetDisplayMode(0, mode); }

HRESULT SwapChain9::GetDevice(IDirect3DDevice9 **device)
{
    if (!device) return D3DERR_INVALIDCALL;
    *device = deviceInterface(device_);
    (*device)->AddRef();
    return D3D_OK;
}

HRESULT SwapChain9::GetPresentParameters(D3DPRESENT_PARAMETERS *params)
{
    const auto guard = lockDevice(device_);
    if (!params) return D3DERR_INVALIDCALL;
    *params = implicit_ ? device_->presentParameters() : params_;
    return D3D_OK;
}

} // namespace d3d9emu::api
