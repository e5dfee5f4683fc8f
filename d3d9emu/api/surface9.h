// IDirect3DSurface9 over a backend surface: back buffers, render targets, depth-stencil
// buffers and offscreen plain surfaces.
#pragma once

#include <optional>

#include "api/resource9.h"
#include "backends/backend.h"

#include <memory>

namespace d3d9emu::api {

class TextureImages;
struct SurfaceDc;

// An offscreen plain surface of a format no backend surface holds (DXT1-5, L8, A4R4G4B4,
// the bump-map formats...): its pixels in D3D9's layout of the format, in memory here.
std::unique_ptr<backend::Surface> formatMemorySurface(const backend::SurfaceDesc &desc);

class Surface9 final : public Resource9<IDirect3DSurface9, D3DRTYPE_SURFACE> {
public:
    Surface9(Device9 *device, bool ownedByDevice, std::unique_ptr<backend::Surface> surface, DWORD usage,
             D3DPOOL pool, bool lockable);
    // A texture's level: its references are the texture's, as in D3D9, and the texture
    // deletes it. A plain texture's level only locks and describes itself; a render-target
    // texture's is a render target like any other (and bound, it keeps its texture).
    Surface9(Device9 *device, std::unique_ptr<backend::Surface> surface, DWORD usage, D3DPOOL pool, bool lockable,
             TextureImages *container);
    ~Surface9() override;

    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;

    HRESULT STDMETHODCALLTYPE GetContainer(REFIID riid, void **container) override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DSURFACE_DESC *desc) override;
    HRESULT STDMETHODCALLTYPE LockRect(D3DLOCKED_RECT *locked, const RECT *rect, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE UnlockRect() override;
    HRESULT STDMETHODCALLTYPE GetDC(HDC *hdc) override;
    HRESULT STDMETHODCALLTYPE ReleaseDC(HDC hdc) override;

    backend::Surface &surface() { return *surface_; }
    const backend::SurfaceDesc &desc() const { return surface_->desc(); }
    DWORD usage() const { return usage_; }
    D3DPOOL pool() const { return pool_; }
    bool isLocked() const { return locked_; }
    // Pixels held by the API layer in the application's format, no backend's: a level of a
    // texture that is no render target or depth buffer, or a formatMemorySurface. No copy,
    // fill or draw goes to it but UpdateSurface's, which writes that memory.
    bool inFormatMemory() const
    {
        return formatMemory_ || (container_ != nullptr && !(usage_ & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL)));
    }
    TextureImages *container() const { return container_; }

    // The device's private references; a render-target texture's level passes them on to
    // its texture, which must outlive its level's use as a render target.
    void bind();
    void unbind();

    // Counts the writes into the surface (draws, clears, copies): a render-target or
    // depth-stencil texture copies a level again only when this has moved.
    void touch() { ++contentSerial_; }
    uint64_t contentSerial() const { return contentSerial_; }

    // The stencil value every pixel of a D24S8 surface holds, while that is known: zero from
    // its creation, or a clear of the whole surface, until a draw with the stencil test on.
    // Clear then clears the stencil to it with the depth: a clear of every bit, which both
    // backends do fastest (no pixel keeps old bits).
    std::optional<uint8_t> uniformStencil = uint8_t(0);

private:
    std::unique_ptr<backend::Surface> surface_;
    DWORD usage_;
    D3DPOOL pool_;
    bool lockable_;
    bool locked_ = false;
    TextureImages *container_ = nullptr;
    bool formatMemory_ = false;
    std::unique_ptr<SurfaceDc> dc_; // while GetDC's DC is held
    uint64_t contentSerial_ = 0;
    // The device's own surfaces do not count as the application's resources for Reset.
    DeviceMemory memory_;
};

} // namespace d3d9emu::api
