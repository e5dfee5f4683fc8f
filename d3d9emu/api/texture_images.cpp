#include "api/texture_images.h"
#include "api/device9.h"
#include "api/surface9.h"
#include "api/texture9.h"
#include "formats/texture_formats.h"

#include <algorithm>
#include <cstring>

namespace d3d9emu::api {

namespace {

// A texture level as a surface: its lock is the level's lock.
class LevelSurface final : public backend::Surface {
public:
    LevelSurface(TextureImages &texture, UINT image, UINT level, const backend::SurfaceDesc &desc)
        : backend::Surface(desc), texture_(texture), image_(image), level_(level) {}
    uint8_t *lock(const RECT *rect, DWORD flags, INT *pitch) override
    {
        return texture_.lockLevel(image_, level_, rect, flags, pitch);
    }
    void unlock() override { texture_.unlockLevel(image_, level_); }

private:
    TextureImages &texture_;
    UINT image_, level_;
};

uint64_t chainBytes(D3DFORMAT format, UINT width, UINT height, UINT depth, UINT levels, UINT images)
{
    uint64_t bytes = 0;
    for (UINT l = 0; l < levels; ++l)
        bytes += d3d9emu::levelBytes(format, std::max(1u, width >> l), std::max(1u, height >> l)) * std::max(1u, depth >> l);
    return bytes * images;
}

} // namespace

TextureImages *textureImages(IDirect3DBaseTexture9 *texture)
{
    if (!texture) return nullptr;
    switch (texture->GetType()) {
    case D3DRTYPE_CUBETEXTURE: return static_cast<CubeTexture9 *>(texture);
    case D3DRTYPE_VOLUMETEXTURE: return static_cast<VolumeTexture9 *>(texture);
    default: return static_cast<Texture9 *>(texture);
    }
}

TextureImages::TextureImages(Device9 *device, std::unique_ptr<backend::Texture> texture, UINT width, UINT height,
                             UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool, UINT depth)
    : owner_(device), texture_(std::move(texture)), levels_(levels), usage_(usage), format_(format), pool_(pool),
      regenerate_((usage & D3DUSAGE_AUTOGENMIPMAP) != 0),
      memory_(device, chainBytes(format, width, height, depth, levels, backend::imagesOf(texture_->desc().kind)),
              pool == D3DPOOL_DEFAULT)
{
    for (UINT i = 0; i < backend::imagesOf(texture_->desc().kind); ++i)
        for (UINT l = 0; l < levels; ++l) {
            Level level;
            level.width = std::max(1u, width >> l);
            level.height = std::max(1u, height >> l);
            level.depth = std::max(1u, depth >> l);
            level.pitch = levelPitch(format, level.width);
            level.slicePitch = uint32_t(d3d9emu::levelBytes(format, level.width, level.height));
            if (!drawn()) level.bytes.assign(size_t(level.slicePitch) * level.depth, 0);
            images_.push_back(std::move(level));
        }
}

TextureImages::~TextureImages()
{
    for (Level &l : images_) {
        delete l.surface;
        delete l.volume;
    }
}

DWORD TextureImages::setLod(DWORD lod)
{
    const DWORD old = lod_;
    if (pool_ == D3DPOOL_MANAGED) lod_ = std::min<DWORD>(lod, levels_ - 1); // managed only, as D3D9
    return pool_ == D3DPOOL_MANAGED ? old : 0;
}

HRESULT TextureImages::setAutoGenFilterType(D3DTEXTUREFILTERTYPE filter)
{
    if (filter == D3DTEXF_NONE || filter > D3DTEXF_ANISOTROPIC) return D3DERR_INVALIDCALL;
    autoGenFilter_ = filter; // sublevels are box-filtered whichever filter is named
    if (usage_ & D3DUSAGE_AUTOGENMIPMAP) regenerate_ = true;
    return D3D_OK;
}

void TextureImages::generateMipSubLevels()
{
    if (usage_ & D3DUSAGE_AUTOGENMIPMAP) regenerate_ = true;
}

void TextureImages::changed(UINT level)
{
    if (level == 0 && (usage_ & D3DUSAGE_AUTOGENMIPMAP)) regenerate_ = true;
}

HRESULT TextureImages::levelDesc(UINT level, D3DSURFACE_DESC *desc) const
{
    if (!desc || level >= levels_) return D3DERR_INVALIDCALL;
    desc->Format = format_;
    desc->Type = D3DRTYPE_SURFACE;
    desc->Usage = usage_;
    desc->Pool = pool_;
    desc->MultiSampleType = D3DMULTISAMPLE_NONE;
    desc->MultiSampleQuality = 0;
    desc->Width = images_[level].width;
    desc->Height = images_[level].height;
    return D3D_OK;
}

HRESULT TextureImages::surfaceLevel(UINT image, UINT level, IDirect3DSurface9 **surface)
{
    const auto guard = lockDevice(owner_);
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    if (image >= imageCount() || level >= levels_) return D3DERR_INVALIDCALL;
    Level &l = at(image, level);
    if (!l.surface) {
        const backend::SurfaceDesc desc{l.width, l.height, format_, false};
        l.surface = new Surface9(owner_, std::make_unique<LevelSurface>(*this, image, level, desc), usage_, pool_,
                                 lockable(), this);
    }
    l.surface->AddRef();
    *surface = l.surface;
    return D3D_OK;
}

uint8_t *TextureImages::lockLevel(UINT image, UINT level, const RECT *rect, DWORD flags, INT *pitch)
{
    if (image >= imageCount() || level >= levels_) return nullptr;
    Level &l = at(image, level);
    if (l.locked || !validImageRect(format_, l.width, l.height, rect) || !lockable())
        return nullptr; // (D3D9 locks no default-pool texture)
    l.locked = true;
    if (!(flags & D3DLOCK_READONLY)) {
        l.dirty = true;
        changed(level);
    }
    *pitch = INT(l.pitch);
    return l.bytes.data() + (rect ? imageRectOffset(format_, l.pitch, *rect) : 0);
}

bool TextureImages::validBox(const Level &l, const D3DBOX *box) const
{
    return !box || (box->Left < box->Right && box->Top < box->Bottom && box->Front < box->Back &&
                    box->Right <= l.width && box->Bottom <= l.height && box->Back <= l.depth);
}

uint8_t *TextureImages::lockLevelBox(UINT level, const D3DBOX *box, DWORD flags, INT *rowPitch, INT *slicePitch)
{
    if (level >= levels_) return nullptr;
    Level &l = at(0, level);
    if (l.locked || !validBox(l, box) || !lockable()) return nullptr;
    l.locked = true;
    if (!(flags & D3DLOCK_READONLY)) l.dirty = true;
    *rowPitch = INT(l.pitch);
    *slicePitch = INT(l.slicePitch);
    if (!box) return l.bytes.data();
    return l.bytes.data() + size_t(box->Front) * l.slicePitch + size_t(box->Top) * l.pitch +
           size_t(box->Left) * textureFormatInfo(format_).bytes;
}

HRESULT TextureImages::volumeDesc(UINT level, D3DVOLUME_DESC *desc) const
{
    if (!desc || level >= levels_) return D3DERR_INVALIDCALL;
    desc->Format = format_;
    desc->Type = D3DRTYPE_VOLUME;
    desc->Usage = usage_;
    desc->Pool = pool_;
    desc->Width = images_[level].width;
    desc->Height = images_[level].height;
    desc->Depth = images_[level].depth;
    return D3D_OK;
}

HRESULT TextureImages::volumeLevel(UINT level, IDirect3DVolume9 **volume)
{
    const auto guard = lockDevice(owner_);
    if (!volume) return D3DERR_INVALIDCALL;
    *volume = nullptr;
    if (level >= levels_) return D3DERR_INVALIDCALL;
    Level &l = at(0, level);
    if (!l.volume) l.volume = new Volume9(*this, level);
    l.volume->AddRef();
    *volume = l.volume;
    return D3D_OK;
}

HRESULT TextureImages::lockBox(UINT level, D3DLOCKED_BOX *locked, const D3DBOX *box, DWORD flags)
{
    const auto guard = lockDevice(owner_);
    if (!locked) return D3DERR_INVALIDCALL;
    *locked = {};
    INT row = 0, slice = 0;
    uint8_t *bits = lockLevelBox(level, box, flags, &row, &slice);
    if (!bits) return D3DERR_INVALIDCALL;
    locked->pBits = bits;
    locked->RowPitch = row;
    locked->SlicePitch = slice;
    return D3D_OK;
}

HRESULT TextureImages::addDirtyBox(const D3DBOX *box)
{
    if (box && !validBox(at(0, 0), box)) return D3DERR_INVALIDCALL;
    at(0, 0).dirty = true;
    return D3D_OK;
}

void TextureImages::unlockLevel(UINT image, UINT level)
{
    if (image < imageCount() && level < levels_) at(image, level).locked = false;
}

bool TextureImages::writeLevel(const Surface9 *surface, const RECT &rect, const uint8_t *src, INT srcPitch)
{
    if (drawn()) return false;
    for (UINT i = 0; i < images_.size(); ++i) {
        Level &l = images_[i];
        if (l.surface != surface) continue;
        if (l.locked || !validImageRect(format_, l.width, l.height, &rect)) return false; // (compressed: whole blocks)
        copyImageRect(format_, rect, src, size_t(srcPitch), l.bytes.data(), l.pitch);
        l.dirty = true;
        changed(i % levels_);
        return true;
    }
    return false;
}

HRESULT TextureImages::lockRect(UINT image, UINT level, D3DLOCKED_RECT *locked, const RECT *rect, DWORD flags)
{
    const auto guard = lockDevice(owner_);
    if (!locked) return D3DERR_INVALIDCALL;
    locked->pBits = nullptr;
    locked->Pitch = 0;
    INT pitch = 0;
    uint8_t *bits = lockLevel(image, level, rect, flags, &pitch);
    if (!bits) return D3DERR_INVALIDCALL;
    locked->pBits = bits;
    locked->Pitch = pitch;
    return D3D_OK;
}

HRESULT TextureImages::unlockRect(UINT image, UINT level)
{
    const auto guard = lockDevice(owner_);
    if (image >= imageCount() || level >= levels_ || !at(image, level).locked) return D3DERR_INVALIDCALL;
    at(image, level).locked = false;
    return D3D_OK;
}

HRESULT TextureImages::addDirtyRect(UINT image, const RECT *rect)
{
    if (image >= imageCount() || !validImageRect(format_, at(image, 0).width, at(image, 0).height, rect))
        return D3DERR_INVALIDCALL;
    at(image, 0).dirty = true;
    return D3D_OK;
}

void TextureImages::replaceLevel(UINT image, UINT level, const std::vector<uint8_t> &bytes)
{
    Level &l = at(image, level);
    l.bytes = bytes;
    l.dirty = true;
    changed(level);
}

backend::Texture &TextureImages::prepare()
{
    if (drawn()) {
        for (UINT image = 0; image < imageCount(); ++image)
            for (UINT i = 0; i < levels_; ++i) {
                Level &l = at(image, i);
                if (!l.surface || l.surface->contentSerial() == l.copiedSerial) continue;
                owner_->backend().copyToTexture(l.surface->surface(), *texture_, image, i);
                l.copiedSerial = l.surface->contentSerial();
                // AUTOGENMIPMAP: the sublevels follow the level drawn into.
                if (i == 0 && (usage_ & D3DUSAGE_AUTOGENMIPMAP)) texture_->generateSublevels(image);
            }
        return *texture_;
    }
    const UINT chain = texture_->desc().levels;
    for (UINT image = 0; image < imageCount(); ++image)
        for (UINT i = 0; i < levels_; ++i) {
            Level &l = at(image, i);
            const bool regenerate = i == 0 && regenerate_;
            if (!l.dirty && !regenerate) continue;
            const size_t slice = size_t(l.width) * l.height;
            std::vector<uint32_t> argb(slice * l.depth);
            for (UINT z = 0; z < l.depth; ++z)
                decodeToArgb(format_, l.bytes.data() + size_t(z) * l.slicePitch, l.pitch, l.width, l.height,
                             argb.data() + z * slice);
            texture_->update(image, i, argb.data());
            l.dirty = false;
            if (regenerate) { // the sublevels only the backend holds
                UINT w = l.width, h = l.height;
                for (UINT s = 1; s < chain; ++s) {
                    argb = halveArgb(argb, w, h);
                    w = std::max(1u, w / 2);
                    h = std::max(1u, h / 2);
                    texture_->update(image, s, argb.data());
                }
            }
        }
    regenerate_ = false;
    return *texture_;
}

} // namespace d3d9emu::api
