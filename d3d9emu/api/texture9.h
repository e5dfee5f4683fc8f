// The texture interfaces the device makes, each a TextureImages: IDirect3DTexture9 (one image
// of levels, or a render target's levels) and IDirect3DCubeTexture9 (six faces of levels).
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
