// The texture interfaces the device makes, each a TextureImages: IDirect3DTexture9 (one image
// of levels, or a render target's levels), IDirect3DCubeTexture9 (six faces of levels) and
// IDirect3DVolumeTexture9 (levels of slices, each level an IDirect3DVolume9).
#pragma once

#include "api/texture_images.h"

namespace d3d9emu::api {

class Texture9 final : public BaseTexture9<IDirect3DTexture9, D3DRTYPE_TEXTURE> {
public:
    Texture9(Device9 *device, std::unique_ptr<backend::Texture> texture, UINT width, UINT height, UINT levels,
             DWORD usage, D3DFORMAT format, D3DPOOL pool)
        : BaseTexture9(device, IID_IDirect3DTexture9, "IDirect3DTexture9", std::move(texture), width, height, levels,
                       usage, format, pool)
    {
    }
    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT level, D3DSURFACE_DESC *desc) override { return levelDesc(level, desc); }
    HRESULT STDMETHODCALLTYPE GetSurfaceLevel(UINT level, IDirect3DSurface9 **surface) override
    {
        return surfaceLevel(0, level, surface);
    }
    HRESULT STDMETHODCALLTYPE LockRect(UINT level, D3DLOCKED_RECT *locked, const RECT *rect, DWORD flags) override
    {
        return lockRect(0, level, locked, rect, flags);
    }
    HRESULT STDMETHODCALLTYPE UnlockRect(UINT level) override { return unlockRect(0, level); }
    HRESULT STDMETHODCALLTYPE AddDirtyRect(const RECT *rect) override { return addDirtyRect(0, rect); }
};

class CubeTexture9 final : public BaseTexture9<IDirect3DCubeTexture9, D3DRTYPE_CUBETEXTURE> {
public:
    CubeTexture9(Device9 *device, std::unique_ptr<backend::Texture> texture, UINT edge, UINT levels, DWORD usage,
                 D3DFORMAT format, D3DPOOL pool)
        : BaseTexture9(device, IID_IDirect3DCubeTexture9, "IDirect3DCubeTexture9", std::move(texture), edge, edge,
                       levels, usage, format, pool)
    {
    }
    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT level, D3DSURFACE_DESC *desc) override { return levelDesc(level, desc); }
    HRESULT STDMETHODCALLTYPE GetCubeMapSurface(D3DCUBEMAP_FACES face, UINT level, IDirect3DSurface9 **surface) override
    {
        return surfaceLevel(UINT(face), level, surface);
    }
    HRESULT STDMETHODCALLTYPE LockRect(D3DCUBEMAP_FACES face, UINT level, D3DLOCKED_RECT *locked, const RECT *rect,
                                       DWORD flags) override
    {
        return lockRect(UINT(face), level, locked, rect, flags);
    }
    HRESULT STDMETHODCALLTYPE UnlockRect(D3DCUBEMAP_FACES face, UINT level) override
    {
        return unlockRect(UINT(face), level);
    }
    HRESULT STDMETHODCALLTYPE AddDirtyRect(D3DCUBEMAP_FACES face, const RECT *rect) override
    {
        return addDirtyRect(UINT(face), rect);
    }
};

} // namespace d3d9emu::api

namespace d3d9emu::api {

class VolumeTexture9 final : public BaseTexture9<IDirect3DVolumeTexture9, D3DRTYPE_VOLUMETEXTURE> {
public:
    VolumeTexture9(Device9 *device, std::unique_ptr<backend::Texture> texture, UINT width, UINT height, UINT depth,
                   UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool)
        : BaseTexture9(device, IID_IDirect3DVolumeTexture9, "IDirect3DVolumeTexture9", std::move(texture), width,
                       height, levels, usage, format, pool, depth)
    {
    }
    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT level, D3DVOLUME_DESC *desc) override { return volumeDesc(level, desc); }
    HRESULT STDMETHODCALLTYPE GetVolumeLevel(UINT level, IDirect3DVolume9 **volume) override
    {
        return volumeLevel(level, volume);
    }
    HRESULT STDMETHODCALLTYPE LockBox(UINT level, D3DLOCKED_BOX *locked, const D3DBOX *box, DWORD flags) override
    {
        return lockBox(level, locked, box, flags);
    }
    HRESULT STDMETHODCALLTYPE UnlockBox(UINT level) override { return unlockBox(level); }
    HRESULT STDMETHODCALLTYPE AddDirtyBox(const D3DBOX *box) override { return addDirtyBox(box); }
};

// IDirect3DVolume9: a volume texture's level. Its references are its texture's, as a
// texture level's are in D3D9, and the texture deletes it.
class Volume9 final : public IDirect3DVolume9 {
public:
    Volume9(TextureImages &texture, UINT level) : texture_(texture), level_(level) {}

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override
    {
        if (!object) return E_POINTER;
        *object = nullptr;
        if (!IsEqualGUID(riid, IID_IUnknown) && !IsEqualGUID(riid, IID_IDirect3DVolume9)) return E_NOINTERFACE;
        AddRef();
        *object = static_cast<IDirect3DVolume9 *>(this);
        return S_OK;
    }
    ULONG STDMETHODCALLTYPE AddRef() override { return texture_.baseTexture()->AddRef(); }
    ULONG STDMETHODCALLTYPE Release() override { return texture_.baseTexture()->Release(); }
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override
    {
        return texture_.baseTexture()->GetDevice(device);
    }
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID guid, const void *data, DWORD size, DWORD flags) override
    {
        const auto guard = lockDevice(texture_.owner());
        return privateData_.set(guid, data, size, flags);
    }
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID guid, void *data, DWORD *size) override
    {
        const auto guard = lockDevice(texture_.owner());
        return privateData_.get(guid, data, size);
    }
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID guid) override
    {
        const auto guard = lockDevice(texture_.owner());
        return privateData_.free(guid);
    }
    HRESULT STDMETHODCALLTYPE GetContainer(REFIID riid, void **container) override
    {
        if (!container) return D3DERR_INVALIDCALL;
        return texture_.baseTexture()->QueryInterface(riid, container);
    }
    HRESULT STDMETHODCALLTYPE GetDesc(D3DVOLUME_DESC *desc) override { return texture_.volumeDesc(level_, desc); }
    HRESULT STDMETHODCALLTYPE LockBox(D3DLOCKED_BOX *locked, const D3DBOX *box, DWORD flags) override
    {
        return texture_.lockBox(level_, locked, box, flags);
    }
    HRESULT STDMETHODCALLTYPE UnlockBox() override { return texture_.unlockBox(level_); }

private:
    TextureImages &texture_;
    UINT level_;
    PrivateData privateData_;
};

} // namespace d3d9emu::api
