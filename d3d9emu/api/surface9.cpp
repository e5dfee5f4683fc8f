#include "api/surface9.h"
#include "api/surface_dc.h"
#include "api/texture9.h"
#include "api/device9.h"
#include "formats/texture_formats.h"
#include "util/log.h"

#include <atomic>
#include <mutex>
#include <set>
#include <vector>

namespace d3d9emu::api {

namespace {

class FormatMemory final : public backend::Surface {
public:
    explicit FormatMemory(const backend::SurfaceDesc &desc)
        : backend::Surface(desc), pitch_(levelPitch(desc.format, desc.width)),
          bytes_(size_t(levelBytes(desc.format, desc.width, desc.height)))
    {
    }
    uint8_t *lock(const RECT *rect, DWORD, INT *pitch) override
    {
        if (!validImageRect(desc_.format, desc_.width, desc_.height, rect)) return nullptr; // compressed: whole blocks
        *pitch = INT(pitch_);
        return bytes_.data() + (rect ? imageRectOffset(desc_.format, pitch_, *rect) : 0);
    }
    void unlock() override {}

private:
    uint32_t pitch_;
    std::vector<uint8_t> bytes_;
};

// The DCs handed out and not yet released.
std::mutex dcMutex;
std::set<SurfaceDc *> &liveDcs()
{
    static std::set<SurfaceDc *> dcs;
    return dcs;
}
std::atomic<uint64_t> dcSerial{0};

// The handle stops naming the DC (ReleaseDC, or a surface released with its DC held).
void forgetDc(SurfaceDc *dc)
{
    std::lock_guard<std::mutex> guard(dcMutex);
    liveDcs().erase(dc);
}

} // namespace

SurfaceDc *findSurfaceDc(HDC dc)
{
    std::lock_guard<std::mutex> guard(dcMutex);
    SurfaceDc *s = reinterpret_cast<SurfaceDc *>(dc);
    return liveDcs().count(s) ? s : nullptr;
}

bool formatHasDc(D3DFORMAT format)
{
    switch (format) {
    case D3DFMT_A8R8G8B8: case D3DFMT_X8R8G8B8: case D3DFMT_R5G6B5: case D3DFMT_X1R5G5B5: case D3DFMT_A1R5G5B5:
    case D3DFMT_A4R4G4B4: case D3DFMT_X4R4G4B4: return true;
    default: return false;
    }
}

std::unique_ptr<backend::Surface> formatMemorySurface(const backend::SurfaceDesc &desc)
{
    return std::make_unique<FormatMemory>(desc);
}

Surface9::Surface9(Device9 *device, bool ownedByDevice, std::unique_ptr<backend::Surface> surface, DWORD usage,
                   D3DPOOL pool, bool lockable)
    : Resource9(device, ownedByDevice, IID_IDirect3DSurface9, "IDirect3DSurface9"), surface_(std::move(surface)),
      usage_(usage), pool_(pool), lockable_(lockable),
      formatMemory_(!surface_->desc().depthStencil && backend::bytesPerPixel(surface_->desc().format) == 0),
      memory_(device, backend::surfaceBytes(surface_->desc()), !ownedByDevice && pool == D3DPOOL_DEFAULT)
{
}

Surface9::Surface9(Device9 *device, std::unique_ptr<backend::Surface> surface, DWORD usage, D3DPOOL pool,
                   bool lockable, TextureImages *container)
    : Resource9(device, true, IID_IDirect3DSurface9, "IDirect3DSurface9"), surface_(std::move(surface)), usage_(usage),
      pool_(pool), lockable_(lockable), container_(container), memory_(device, 0, false)
{
}

Surface9::~Surface9()
{
    if (dc_) forgetDc(dc_.get());
}

ULONG Surface9::AddRef() { return container_ ? container_->baseTexture()->AddRef() : Resource9::AddRef(); }

void Surface9::bind()
{
    Resource9::bind();
    if (container_) container_->bind();
}

void Surface9::unbind()
{
    TextureImages *texture = container_; // may go with the texture's last reference
    Resource9::unbind();
    if (texture) texture->unbind();
}

ULONG Surface9::Release() { return container_ ? container_->baseTexture()->Release() : Resource9::Release(); }

HRESULT Surface9::GetContainer(REFIID riid, void **container)
{
    if (!container) return D3DERR_INVALIDCALL;
    if (container_) return container_->baseTexture()->QueryInterface(riid, container);
    // Stand-alone surfaces are contained by the device.
    return deviceInterface(device_)->QueryInterface(riid, container);
}

HRESULT Surface9::GetDesc(D3DSURFACE_DESC *desc)
{
    if (!desc) return D3DERR_INVALIDCALL;
    const backend::SurfaceDesc &d = surface_->desc();
    desc->Format = d.format;
    desc->Type = D3DRTYPE_SURFACE;
    desc->Usage = usage_;
    desc->Pool = pool_;
    desc->MultiSampleType = D3DMULTISAMPLE_NONE;
    desc->MultiSampleQuality = 0;
    desc->Width = d.width;
    desc->Height = d.height;
    return D3D_OK;
}

HRESULT Surface9::LockRect(D3DLOCKED_RECT *locked, const RECT *rect, DWORD flags)
{
    const auto guard = lockDevice(device_);
    if (!locked) return D3DERR_INVALIDCALL;
    locked->pBits = nullptr;
    locked->Pitch = 0;
    if (!lockable_ || locked_) return D3DERR_INVALIDCALL;
    const backend::SurfaceDesc &d = surface_->desc();
    if (rect && (rect->left < 0 || rect->top < 0 || rect->left >= rect->right || rect->top >= rect->bottom ||
                 UINT(rect->right) > d.width || UINT(rect->bottom) > d.height))
        return D3DERR_INVALIDCALL;
    device_->backend().wait();
    INT pitch = 0;
    uint8_t *bits = surface_->lock(rect, flags, &pitch);
    if (!bits) return D3DERR_INVALIDCALL;
    locked->pBits = bits;
    locked->Pitch = pitch;
    locked_ = true;
    return D3D_OK;
}

HRESULT Surface9::UnlockRect()
{
    const auto guard = lockDevice(device_);
    if (!locked_) return D3DERR_INVALIDCALL;
    surface_->unlock();
    locked_ = false;
    return D3D_OK;
}

// GDI on the surface: the pixels locked (LockRect refuses meanwhile) and handed to the
// Win32 layer's GDI through the DC. A DC held, a lock held or a format GDI cannot draw in
// is refused.
HRESULT Surface9::GetDC(HDC *hdc)
{
    const auto guard = lockDevice(device_);
    if (!hdc) return D3DERR_INVALIDCALL;
    *hdc = nullptr;
    const backend::SurfaceDesc &d = surface_->desc();
    if (locked_ || dc_ || d.depthStencil || !formatHasDc(d.format)) return D3DERR_INVALIDCALL;
    device_->backend().wait();
    INT pitch = 0;
    uint8_t *bits = surface_->lock(nullptr, 0, &pitch);
    if (!bits) return D3DERR_INVALIDCALL; // a default-pool texture's level
    dc_ = std::make_unique<SurfaceDc>(SurfaceDc{bits, pitch, d.width, d.height, d.format, ++dcSerial});
    {
        std::lock_guard<std::mutex> dcs(dcMutex);
        liveDcs().insert(dc_.get());
    }
    locked_ = true;
    *hdc = reinterpret_cast<HDC>(dc_.get());
    return D3D_OK;
}

HRESULT Surface9::ReleaseDC(HDC hdc)
{
    const auto guard = lockDevice(device_);
    if (!dc_ || hdc != reinterpret_cast<HDC>(dc_.get())) return D3DERR_INVALIDCALL;
    forgetDc(dc_.get());
    dc_.reset();
    surface_->unlock();
    locked_ = false;
    touch();
    return D3D_OK;
}

} // namespace d3d9emu::api
