// IDirect3DTexture9: a 2D texture's levels in the application's format, kept in memory
// the API layer owns (so Lock is plain memory on every backend), decoded to A8R8G8B8 and
// handed to the backend's texture when a draw first reads it after a change.
#pragma once

#include "api/resource9.h"
#include "api/surface9.h"
#include "backends/backend.h"

#include <memory>
#include <vector>

namespace d3d9emu::api {

class Texture9 final : public Resource9<IDirect3DTexture9, D3DRTYPE_TEXTURE> {
public:
    // levels: the count the application sees (1 for AUTOGENMIPMAP, whose sublevels the
    // backend texture alone holds).
    Texture9(Device9 *device, std::unique_ptr<backend::Texture> texture, UINT width, UINT height, UINT levels,
             DWORD usage, D3DFORMAT format, D3DPOOL pool);
    ~Texture9() override;

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override;
    // IDirect3DBaseTexture9
    DWORD STDMETHODCALLTYPE SetLOD(DWORD lod) override;
    DWORD STDMETHODCALLTYPE GetLOD() override;
    DWORD STDMETHODCALLTYPE GetLevelCount() override;
    HRESULT STDMETHODCALLTYPE SetAutoGenFilterType(D3DTEXTUREFILTERTYPE filter) override;
    D3DTEXTUREFILTERTYPE STDMETHODCALLTYPE GetAutoGenFilterType() override;
    void STDMETHODCALLTYPE GenerateMipSubLevels() override;
    // IDirect3DTexture9
    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT level, D3DSURFACE_DESC *desc) override;
    HRESULT STDMETHODCALLTYPE GetSurfaceLevel(UINT level, IDirect3DSurface9 **surface) override;
    HRESULT STDMETHODCALLTYPE LockRect(UINT level, D3DLOCKED_RECT *locked, const RECT *rect, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE UnlockRect(UINT level) override;
    HRESULT STDMETHODCALLTYPE AddDirtyRect(const RECT *rect) override;

    // The backend texture with every change uploaded (a render-target texture: the levels
    // drawn into since, copied by the backend): what a draw samples.
    backend::Texture &prepare();
    // A render-target texture's level: a render-target surface the device made for it.
    void adoptLevelSurface(UINT level, Surface9 *surface) { levels_[level].surface = surface; }
    D3DFORMAT format() const { return format_; }
    D3DPOOL pool() const { return pool_; }
    UINT levelCount() const { return UINT(levels_.size()); }
    // The bytes of a level (UpdateTexture copies them).
    const std::vector<uint8_t> &levelBytes(UINT level) const { return levels_[level].bytes; }
    void replaceLevel(UINT level, const std::vector<uint8_t> &bytes);

    // UpdateSurface into the level whose surface is `level`: rows of `rect`'s width from
    // `src`. False for a compressed format, a render target or a rectangle outside the level.
    bool writeLevel(const Surface9 *level, const RECT &rect, const uint8_t *src, INT srcPitch);

    // The level memory a LevelSurface's lock returns.
    uint8_t *lockLevel(UINT level, const RECT *rect, DWORD flags, INT *pitch);
    void unlockLevel(UINT level);

private:
    struct Level {
        UINT width, height;
        uint32_t pitch;
        std::vector<uint8_t> bytes;
        bool locked = false;
        bool dirty = true;
        Surface9 *surface = nullptr; // made by the first GetSurfaceLevel (render targets: at creation)
        uint64_t copiedSerial = ~uint64_t(0); // render targets: the surface's serial last copied
    };
    bool validRect(const Level &l, const RECT *rect) const;

    std::unique_ptr<backend::Texture> texture_;
    std::vector<Level> levels_;
    DWORD usage_;
    D3DFORMAT format_;
    D3DPOOL pool_;
    DWORD lod_ = 0;
    D3DTEXTUREFILTERTYPE autoGenFilter_ = D3DTEXF_LINEAR;
    bool regenerate_ = false; // AUTOGENMIPMAP: sublevels follow level 0 at the next upload
    DeviceMemory memory_;
};

} // namespace d3d9emu::api
