// TextureImages: what every kind of texture holds, whichever COM interface it answers to.
// Its images (one, or a cube's six faces) each have a chain of levels (a volume's levels:
// slices one after another) in the application's format, kept in memory the API layer owns (so a lock is plain memory on every backend),
// decoded to A8R8G8B8 and handed to the backend's texture when a draw first reads it after a
// change. The device and its state hold textures as TextureImages.
#pragma once

#include "api/com_object.h"
#include "api/resource9.h"
#include "backends/backend.h"

#include <memory>
#include <vector>

namespace d3d9emu::api {

class Surface9;
class Volume9;

// A volume texture's largest side: the caps' MaxVolumeExtent, what every Vulkan device takes.
constexpr UINT kMaxVolumeExtent = 256;

class TextureImages {
public:
    // levels: the count the application sees (1 for AUTOGENMIPMAP, whose sublevels the
    // backend texture alone holds). The backend texture's desc gives the kind and the faces.
    TextureImages(Device9 *device, std::unique_ptr<backend::Texture> texture, UINT width, UINT height, UINT levels,
                  DWORD usage, D3DFORMAT format, D3DPOOL pool, UINT depth = 1);
    virtual ~TextureImages();
    TextureImages(const TextureImages &) = delete;
    TextureImages &operator=(const TextureImages &) = delete;

    // The COM object this is: its identity, references and the device's private binds.
    virtual IDirect3DBaseTexture9 *baseTexture() = 0;
    virtual TrackedChild &tracked() = 0;
    virtual void bind() = 0;
    virtual void unbind() = 0;

    Device9 *owner() const { return owner_; }
    backend::TextureKind kind() const { return texture_->desc().kind; }
    D3DFORMAT format() const { return format_; }
    D3DPOOL pool() const { return pool_; }
    DWORD usage() const { return usage_; }
    UINT levelCount() const { return levels_; }
    UINT imageCount() const { return UINT(images_.size() / levels_); }
    DWORD lod() const { return lod_; }

    // The backend texture with every change uploaded (a render-target or depth-stencil
    // texture: the levels drawn into since, copied by the backend): what a draw samples.
    backend::Texture &prepare();

    // IDirect3DBaseTexture9's calls, and the per-level ones of the texture interfaces.
    DWORD setLod(DWORD lod);
    HRESULT setAutoGenFilterType(D3DTEXTUREFILTERTYPE filter);
    D3DTEXTUREFILTERTYPE autoGenFilterType() const { return autoGenFilter_; }
    void generateMipSubLevels();
    HRESULT levelDesc(UINT level, D3DSURFACE_DESC *desc) const;
    HRESULT surfaceLevel(UINT image, UINT level, IDirect3DSurface9 **surface);
    HRESULT lockRect(UINT image, UINT level, D3DLOCKED_RECT *locked, const RECT *rect, DWORD flags);
    HRESULT unlockRect(UINT image, UINT level);
    HRESULT addDirtyRect(UINT image, const RECT *rect);
    // A volume's: its levels' description and boxes of texels.
    HRESULT volumeDesc(UINT level, D3DVOLUME_DESC *desc) const;
    HRESULT volumeLevel(UINT level, IDirect3DVolume9 **volume);
    HRESULT lockBox(UINT level, D3DLOCKED_BOX *locked, const D3DBOX *box, DWORD flags);
    HRESULT unlockBox(UINT level) { return unlockRect(0, level); }
    HRESULT addDirtyBox(const D3DBOX *box);

    // A render-target (depth-stencil) texture's level: a render-target (depth-stencil)
    // surface the device made for it.
    void adoptLevelSurface(UINT image, UINT level, Surface9 *surface) { at(image, level).surface = surface; }
    // The bytes of a level (UpdateTexture copies them).
    const std::vector<uint8_t> &levelBytes(UINT image, UINT level) { return at(image, level).bytes; }
    void replaceLevel(UINT image, UINT level, const std::vector<uint8_t> &bytes);

    // UpdateSurface into the level whose surface is `level`: rows of `rect`'s width from
    // `src` (compressed formats: rows of 4x4 blocks). False for a render target, or a
    // rectangle outside the level or not of whole blocks.
    bool writeLevel(const Surface9 *level, const RECT &rect, const uint8_t *src, INT srcPitch);

    // The level memory a level surface's lock returns (null where D3D9 refuses the lock).
    uint8_t *lockLevel(UINT image, UINT level, const RECT *rect, DWORD flags, INT *pitch);
    // A volume's level memory of `box` (all when null), its row and slice pitches.
    uint8_t *lockLevelBox(UINT level, const D3DBOX *box, DWORD flags, INT *rowPitch, INT *slicePitch);
    void unlockLevel(UINT image, UINT level);

private:
    struct Level {
        UINT width, height, depth;
        uint32_t pitch, slicePitch;
        std::vector<uint8_t> bytes;
        bool locked = false;
        bool dirty = true;
        Surface9 *surface = nullptr; // made by the first GetSurfaceLevel (render targets: at creation)
        Volume9 *volume = nullptr; // a volume's, made by the first GetVolumeLevel
        uint64_t copiedSerial = ~uint64_t(0); // render targets: the surface's serial last copied
    };
    Level &at(UINT image, UINT level) { return images_[size_t(image) * levels_ + level]; }
    bool validBox(const Level &l, const D3DBOX *box) const;
    bool lockable() const { return pool_ != D3DPOOL_DEFAULT || (usage_ & D3DUSAGE_DYNAMIC); }
    // Render-target and depth-stencil textures: their pixels are in their level surfaces.
    bool drawn() const { return (usage_ & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL)) != 0; }
    void changed(UINT level); // a write: an AUTOGENMIPMAP texture's sublevels follow level 0

    Device9 *owner_;
    std::unique_ptr<backend::Texture> texture_;
    UINT levels_;
    std::vector<Level> images_; // by image, then level
    DWORD usage_;
    D3DFORMAT format_;
    D3DPOOL pool_;
    DWORD lod_ = 0;
    D3DTEXTUREFILTERTYPE autoGenFilter_ = D3DTEXF_LINEAR;
    bool regenerate_ = false; // AUTOGENMIPMAP: sublevels follow level 0 at the next upload
    DeviceMemory memory_;
};

// The TextureImages of a texture this device made (a 2D or cube texture); null for null.
TextureImages *textureImages(IDirect3DBaseTexture9 *texture);

// IDirect3DBaseTexture9 on TextureImages, for each texture interface.
template <class Interface, D3DRESOURCETYPE Type>
class BaseTexture9 : public Resource9<Interface, Type>, public TextureImages {
public:
    BaseTexture9(Device9 *device, const GUID &iid, const char *kind, std::unique_ptr<backend::Texture> texture,
                 UINT width, UINT height, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool, UINT depth = 1)
        : Resource9<Interface, Type>(device, false, iid, kind),
          TextureImages(device, std::move(texture), width, height, levels, usage, format, pool, depth)
    {
    }

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override
    {
        if (object && IsEqualGUID(riid, IID_IDirect3DBaseTexture9)) {
            this->AddRef();
            *object = static_cast<IDirect3DBaseTexture9 *>(this);
            return S_OK;
        }
        return Resource9<Interface, Type>::QueryInterface(riid, object);
    }
    DWORD STDMETHODCALLTYPE SetLOD(DWORD lod) override { return setLod(lod); }
    DWORD STDMETHODCALLTYPE GetLOD() override { return lod(); }
    DWORD STDMETHODCALLTYPE GetLevelCount() override { return levelCount(); }
    HRESULT STDMETHODCALLTYPE SetAutoGenFilterType(D3DTEXTUREFILTERTYPE filter) override
    {
        return setAutoGenFilterType(filter);
    }
    D3DTEXTUREFILTERTYPE STDMETHODCALLTYPE GetAutoGenFilterType() override { return autoGenFilterType(); }
    void STDMETHODCALLTYPE GenerateMipSubLevels() override { generateMipSubLevels(); }

    IDirect3DBaseTexture9 *baseTexture() override { return this; }
    TrackedChild &tracked() override { return *this; }
    void bind() override { DeviceChild<Interface>::bind(); }
    void unbind() override { DeviceChild<Interface>::unbind(); }
};

} // namespace d3d9emu::api
