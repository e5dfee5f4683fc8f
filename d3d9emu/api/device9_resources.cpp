// Device9: creating buffers and surfaces, and copying between surfaces.
#include "api/device9.h"
#include "formats/texture_formats.h"
#include "util/log.h"

#include <algorithm>
#include <cstring>
#include <new>

namespace d3d9emu::api {

namespace {

bool isValidPool(D3DPOOL pool) { return pool >= D3DPOOL_DEFAULT && pool <= D3DPOOL_SCRATCH; }

// Surface sizes this build will allocate.
constexpr UINT kMaxSurfaceSize = 16384;

bool validSize(UINT w, UINT h) { return w > 0 && h > 0 && w <= kMaxSurfaceSize && h <= kMaxSurfaceSize; }

// Writes `rect`'s rows (of 4x4 blocks, compressed) in the surface's format, `pitch` apart,
// into its memory: a texture level's or a formatMemorySurface's (held by the API layer), or
// a backend surface's through its lock. False for a locked surface or a rectangle not of
// whole blocks.
bool writeSurfaceRect(Surface9 &dst, const RECT &rect, const uint8_t *bits, INT pitch)
{
    if (dst.isLocked()) return false;
    if (dst.container()) return dst.container()->writeLevel(&dst, rect, bits, pitch);
    const backend::SurfaceDesc &d = dst.desc();
    if (!validImageRect(d.format, d.width, d.height, &rect)) return false;
    INT to = 0;
    uint8_t *memory = dst.surface().lock(nullptr, 0, &to);
    if (!memory) return false;
    copyImageRect(d.format, rect, bits, size_t(pitch), memory, uint32_t(to));
    dst.surface().unlock();
    dst.touch();
    return true;
}

// StretchRect's surfaces, as D3D9's driver table has them: a render target (a render-target
// texture's level too) and an offscreen plain surface, never another texture's level.
bool isRenderTarget(const Surface9 &s) { return (s.usage() & D3DUSAGE_RENDERTARGET) != 0; }
bool isOffscreenPlain(const Surface9 &s)
{
    return !s.container() && !(s.usage() & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL)) && !s.desc().depthStencil;
}

} // namespace

// Makes an object of `bytes`, or answers as D3D9 does when memory runs out: video memory
// for the device's pools, system memory for the others.
template <class Make>
HRESULT Device9::createWithin(D3DPOOL pool, uint64_t bytes, Make make)
{
    const HRESULT outOfMemory =
        pool == D3DPOOL_SYSTEMMEM || pool == D3DPOOL_SCRATCH ? E_OUTOFMEMORY : D3DERR_OUTOFVIDEOMEMORY;
    if (!memoryFits(bytes)) return outOfMemory;
    try {
        make();
    } catch (const std::bad_alloc &) {
        return outOfMemory;
    }
    return D3D_OK;
}

HRESULT Device9::CreateVertexBuffer(UINT length, DWORD usage, DWORD fvf, D3DPOOL pool,
                                    IDirect3DVertexBuffer9 **buffer, HANDLE *shared)
{
    const auto guard = lock();
    if (!buffer) return D3DERR_INVALIDCALL;
    *buffer = nullptr;
    if (shared || length == 0 || !isValidPool(pool) || pool == D3DPOOL_SCRATCH) return D3DERR_INVALIDCALL;
    if (usage & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL)) return D3DERR_INVALIDCALL;
    if (fvf) {
        FvfLayout layout;
        if (!parseFvf(fvf, layout) || length < layout.stride) return D3DERR_INVALIDCALL;
    }
    return createWithin(pool, length, [&] {
        *buffer = new VertexBuffer9(this, backend_->createBuffer(length), usage, fvf, pool);
    });
}

HRESULT Device9::CreateIndexBuffer(UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                   IDirect3DIndexBuffer9 **buffer, HANDLE *shared)
{
    const auto guard = lock();
    if (!buffer) return D3DERR_INVALIDCALL;
    *buffer = nullptr;
    if (shared || length == 0 || !isValidPool(pool) || pool == D3DPOOL_SCRATCH) return D3DERR_INVALIDCALL;
    if (format != D3DFMT_INDEX16 && format != D3DFMT_INDEX32) return D3DERR_INVALIDCALL;
    if (usage & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL)) return D3DERR_INVALIDCALL;
    return createWithin(pool, length, [&] {
        *buffer = new IndexBuffer9(this, backend_->createBuffer(length), usage, format, pool);
    });
}

HRESULT Device9::CreateRenderTarget(UINT width, UINT height, D3DFORMAT format, D3DMULTISAMPLE_TYPE multiSample,
                                    DWORD quality, BOOL lockable, IDirect3DSurface9 **surface, HANDLE *shared)
{
    const auto guard = lock();
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    if (shared || !validSize(width, height) || multiSample != D3DMULTISAMPLE_NONE || quality != 0)
        return D3DERR_INVALIDCALL;
    if (!backend::isRenderTargetFormat(format)) return D3DERR_INVALIDCALL;
    backend::SurfaceDesc desc{width, height, format, false};
    return createWithin(D3DPOOL_DEFAULT, backend::surfaceBytes(desc), [&] {
        *surface = new Surface9(this, false, backend_->createSurface(desc), D3DUSAGE_RENDERTARGET, D3DPOOL_DEFAULT,
                                lockable != FALSE);
    });
}

HRESULT Device9::CreateDepthStencilSurface(UINT width, UINT height, D3DFORMAT format, D3DMULTISAMPLE_TYPE multiSample,
                                           DWORD quality, BOOL, IDirect3DSurface9 **surface, HANDLE *shared)
{
    const auto guard = lock();
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    if (shared || !validSize(width, height) || multiSample != D3DMULTISAMPLE_NONE || quality != 0)
        return D3DERR_INVALIDCALL;
    if (!backend::isDepthFormat(format)) return D3DERR_INVALIDCALL;
    backend::SurfaceDesc desc{width, height, format, true};
    return createWithin(D3DPOOL_DEFAULT, backend::surfaceBytes(desc), [&] {
        *surface = new Surface9(this, false, backend_->createSurface(desc), D3DUSAGE_DEPTHSTENCIL, D3DPOOL_DEFAULT,
                                false);
    });
}

HRESULT Device9::CreateOffscreenPlainSurface(UINT width, UINT height, D3DFORMAT format, D3DPOOL pool,
                                             IDirect3DSurface9 **surface, HANDLE *shared)
{
    const auto guard = lock();
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    // D3D9 has no managed offscreen plain surfaces.
    if (shared || !validSize(width, height) || !isValidPool(pool) || pool == D3DPOOL_MANAGED) return D3DERR_INVALIDCALL;
    // The formats no backend surface holds (compressed, luminance, 16-bit...) are kept here in
    // their layout: locked, and copied by UpdateSurface, as D3D9 allows them.
    const bool inBackend = backend::bytesPerPixel(format) != 0;
    if (!inBackend && !textureFormatInfo(format).supported) return D3DERR_INVALIDCALL;
    backend::SurfaceDesc desc{width, height, format, false};
    return createWithin(pool, backend::surfaceBytes(desc), [&] {
        *surface = new Surface9(this, false, inBackend ? backend_->createSurface(desc) : formatMemorySurface(desc), 0,
                                pool, true); // offscreen plain surfaces are lockable in every pool
    });
}

namespace {

// A texture's levels: the count the application sees and the chain the backend holds
// (AUTOGENMIPMAP: one, and all). False for more than the chain, or AUTOGENMIPMAP with levels.
bool levelChain(UINT width, UINT height, UINT levels, DWORD usage, UINT &visible, UINT &chain)
{
    const UINT full = fullMipCount(width, height);
    const bool autoGen = (usage & D3DUSAGE_AUTOGENMIPMAP) != 0;
    if (levels > full || (autoGen && levels > 1)) return false;
    visible = autoGen ? 1 : (levels == 0 ? full : levels);
    chain = autoGen ? full : visible;
    return true;
}

// A texture that is no render target. False for what D3D9 refuses.
bool plainChain(UINT width, UINT height, UINT levels, DWORD usage, D3DPOOL pool, UINT &visible, UINT &chain)
{
    if (usage & ~DWORD(D3DUSAGE_AUTOGENMIPMAP | D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY | D3DUSAGE_SOFTWAREPROCESSING))
        return false;
    if ((usage & D3DUSAGE_DYNAMIC) && pool == D3DPOOL_MANAGED) return false;
    if ((usage & D3DUSAGE_AUTOGENMIPMAP) && (pool == D3DPOOL_SYSTEMMEM || pool == D3DPOOL_SCRATCH)) return false;
    return levelChain(width, height, levels, usage, visible, chain);
}

// A render-target texture: in the default pool, in the formats render targets take; every
// level drawable, or with AUTOGENMIPMAP level 0 only and the sublevels made from it.
bool renderTargetChain(UINT width, UINT height, UINT levels, DWORD usage, D3DPOOL pool, D3DFORMAT format, UINT &visible,
                       UINT &chain)
{
    if (pool != D3DPOOL_DEFAULT || !backend::isRenderTargetFormat(format) ||
        (usage & ~DWORD(D3DUSAGE_RENDERTARGET | D3DUSAGE_AUTOGENMIPMAP | D3DUSAGE_SOFTWAREPROCESSING)))
        return false;
    return levelChain(width, height, levels, usage, visible, chain);
}

// A depth-stencil texture: in the default pool, in the depth formats that have no lockable
// variant; drawn into as a depth buffer, sampled as a shadow map.
bool depthChain(UINT width, UINT height, UINT levels, DWORD usage, D3DPOOL pool, D3DFORMAT format, UINT &visible,
                UINT &chain)
{
    if (pool != D3DPOOL_DEFAULT || !backend::isDepthFormat(format) ||
        (usage & ~DWORD(D3DUSAGE_DEPTHSTENCIL | D3DUSAGE_SOFTWAREPROCESSING)))
        return false;
    return levelChain(width, height, levels, usage, visible, chain);
}

// The device memory a texture's chain takes: `perTexel` bytes a texel of every level and
// slice (a cube's six faces counted in `perTexel`).
uint64_t chainMemory(UINT width, UINT height, UINT depth, UINT chain, uint64_t perTexel)
{
    uint64_t bytes = 0;
    for (UINT l = 0; l < chain; ++l)
        bytes += uint64_t(std::max(1u, width >> l)) * std::max(1u, height >> l) * std::max(1u, depth >> l);
    return bytes * perTexel;
}

} // namespace

void Device9::adoptDrawnLevels(TextureImages &texture)
{
    const DWORD usage = texture.usage() & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL);
    for (UINT image = 0; image < texture.imageCount(); ++image)
        for (UINT l = 0; l < texture.levelCount(); ++l) {
            D3DSURFACE_DESC d;
            texture.levelDesc(l, &d);
            const backend::SurfaceDesc level{d.Width, d.Height, d.Format, usage == D3DUSAGE_DEPTHSTENCIL};
            texture.adoptLevelSurface(
                image, l, new Surface9(this, backend_->createSurface(level), usage, D3DPOOL_DEFAULT, false, &texture));
        }
}

HRESULT Device9::CreateTexture(UINT width, UINT height, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                               IDirect3DTexture9 **texture, HANDLE *shared)
{
    const auto guard = lock();
    if (!texture) return D3DERR_INVALIDCALL;
    *texture = nullptr;
    if (shared || !validSize(width, height) || !isValidPool(pool)) return D3DERR_INVALIDCALL;
    if (usage & D3DUSAGE_DEPTHSTENCIL) { // levels drawn as depth buffers, sampled as shadow maps
        UINT visible, chain;
        if (!depthChain(width, height, levels, usage, pool, format, visible, chain)) return D3DERR_INVALIDCALL;
        return createWithin(pool, chainMemory(width, height, 1, chain, 8), [&] {
            backend::TextureDesc desc{width, height, chain};
            desc.kind = backend::TextureKind::Depth;
            desc.depthFormat = format;
            auto *t = new Texture9(this, backend_->createTexture(desc), width, height, visible, usage, format, pool);
            adoptDrawnLevels(*t);
            *texture = t;
        });
    }
    if (!textureFormatInfo(format).supported) return D3DERR_INVALIDCALL;
    if (usage & D3DUSAGE_RENDERTARGET) {
        UINT visible, chain;
        if (!renderTargetChain(width, height, levels, usage, pool, format, visible, chain)) return D3DERR_INVALIDCALL;
        return createWithin(pool, chainMemory(width, height, 1, chain, 8), [&] {
            backend::TextureDesc desc{width, height, chain};
            desc.opaque = format == D3DFMT_X8R8G8B8;
            auto *t = new Texture9(this, backend_->createTexture(desc), width, height, visible, usage, format, pool);
            adoptDrawnLevels(*t);
            *texture = t;
        });
    }
    UINT visible, chain;
    if (!plainChain(width, height, levels, usage, pool, visible, chain)) return D3DERR_INVALIDCALL;
    return createWithin(pool, chainMemory(width, height, 1, chain, 4), [&] {
        *texture = new Texture9(this, backend_->createTexture(backend::TextureDesc{width, height, chain}), width,
                                height, visible, usage, format, pool);
    });
}

HRESULT Device9::CreateCubeTexture(UINT edge, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                   IDirect3DCubeTexture9 **texture, HANDLE *shared)
{
    const auto guard = lock();
    if (!texture) return D3DERR_INVALIDCALL;
    *texture = nullptr;
    if (shared || !validSize(edge, edge) || !isValidPool(pool)) return D3DERR_INVALIDCALL;
    if (!textureFormatInfo(format).supported) return D3DERR_INVALIDCALL;
    if (usage & D3DUSAGE_DEPTHSTENCIL) return D3DERR_INVALIDCALL; // 2D only, as CheckDeviceFormat says
    if (usage & D3DUSAGE_RENDERTARGET) { // each face's levels drawable, as a 2D one's
        UINT visible, chain;
        if (!renderTargetChain(edge, edge, levels, usage, pool, format, visible, chain)) return D3DERR_INVALIDCALL;
        return createWithin(pool, chainMemory(edge, edge, 1, chain, 8 * 6), [&] {
            backend::TextureDesc desc{edge, edge, chain};
            desc.kind = backend::TextureKind::Cube;
            desc.opaque = format == D3DFMT_X8R8G8B8;
            auto *t = new CubeTexture9(this, backend_->createTexture(desc), edge, visible, usage, format, pool);
            adoptDrawnLevels(*t);
            *texture = t;
        });
    }
    UINT visible, chain;
    if (!plainChain(edge, edge, levels, usage, pool, visible, chain)) return D3DERR_INVALIDCALL;
    return createWithin(pool, chainMemory(edge, edge, 1, chain, 4 * 6), [&] {
        backend::TextureDesc desc{edge, edge, chain};
        desc.kind = backend::TextureKind::Cube;
        *texture = new CubeTexture9(this, backend_->createTexture(desc), edge, visible, usage, format, pool);
    });
}

HRESULT Device9::CreateVolumeTexture(UINT width, UINT height, UINT depth, UINT levels, DWORD usage, D3DFORMAT format,
                                     D3DPOOL pool, IDirect3DVolumeTexture9 **texture, HANDLE *shared)
{
    const auto guard = lock();
    if (!texture) return D3DERR_INVALIDCALL;
    *texture = nullptr;
    // Uncompressed formats, no mipmap generation, at most kMaxVolumeExtent a side (the caps').
    const TextureFormatInfo info = textureFormatInfo(format);
    if (shared || !isValidPool(pool) || !info.supported || info.compressed) return D3DERR_INVALIDCALL;
    if (width == 0 || height == 0 || depth == 0 || std::max({width, height, depth}) > kMaxVolumeExtent)
        return D3DERR_INVALIDCALL;
    if (usage & (D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL | D3DUSAGE_AUTOGENMIPMAP)) return D3DERR_INVALIDCALL;
    UINT visible, chain;
    if (!plainChain(std::max(width, depth), std::max(height, depth), levels, usage, pool, visible, chain))
        return D3DERR_INVALIDCALL;
    return createWithin(pool, chainMemory(width, height, depth, chain, 4), [&] {
        backend::TextureDesc desc{width, height, chain};
        desc.kind = backend::TextureKind::Volume;
        desc.depth = depth;
        *texture = new VolumeTexture9(this, backend_->createTexture(desc), width, height, depth, visible, usage, format,
                                      pool);
    });
}

HRESULT Device9::UpdateTexture(IDirect3DBaseTexture9 *source, IDirect3DBaseTexture9 *destination)
{
    const auto guard = lock();
    TextureImages *src = textureImages(source), *dst = textureImages(destination);
    if (!src || !dst || src == dst || src->owner() != this || dst->owner() != this) return D3DERR_INVALIDCALL;
    if (src->pool() != D3DPOOL_SYSTEMMEM || dst->pool() != D3DPOOL_DEFAULT || src->format() != dst->format() ||
        src->kind() != dst->kind() || (dst->usage() & D3DUSAGE_RENDERTARGET))
        return D3DERR_INVALIDCALL;
    // The source level as large as the destination's top level, and as many below it.
    D3DSURFACE_DESC top;
    dst->levelDesc(0, &top);
    for (UINT k = 0; k < src->levelCount(); ++k) {
        D3DSURFACE_DESC d;
        src->levelDesc(k, &d);
        if (d.Width != top.Width || d.Height != top.Height) continue;
        if (src->levelCount() - k < dst->levelCount()) return D3DERR_INVALIDCALL;
        for (UINT image = 0; image < dst->imageCount(); ++image)
            for (UINT l = 0; l < dst->levelCount(); ++l) dst->replaceLevel(image, l, src->levelBytes(image, k + l));
        return D3D_OK;
    }
    return D3DERR_INVALIDCALL;
}

HRESULT Device9::GetRenderTargetData(IDirect3DSurface9 *renderTarget, IDirect3DSurface9 *dst)
{
    const auto guard = lock();
    auto *src = static_cast<Surface9 *>(renderTarget);
    auto *out = static_cast<Surface9 *>(dst);
    if (!src || !out || src == out || src->inFormatMemory()) return D3DERR_INVALIDCALL;
    if (!isRenderTarget(*src) || out->pool() != D3DPOOL_SYSTEMMEM) return D3DERR_INVALIDCALL;
    const backend::SurfaceDesc &a = src->desc(), &b = out->desc();
    if (a.width != b.width || a.height != b.height || a.format != b.format) return D3DERR_INVALIDCALL;
    if (out->isLocked()) return D3DERR_INVALIDCALL;
    backend_->wait();
    if (out->inFormatMemory()) { // a level of a system-memory texture: its memory written
        INT pitch = 0;
        const uint8_t *pixels = src->surface().lock(nullptr, D3DLOCK_READONLY, &pitch);
        if (!pixels) return D3DERR_INVALIDCALL;
        const bool written = writeSurfaceRect(*out, RECT{0, 0, LONG(a.width), LONG(a.height)}, pixels, pitch);
        src->surface().unlock();
        return written ? D3D_OK : D3DERR_INVALIDCALL;
    }
    backend_->copy(src->surface(), nullptr, out->surface(), nullptr, backend::CopyFilter::Point);
    return D3D_OK;
}

HRESULT Device9::StretchRect(IDirect3DSurface9 *srcSurface, const RECT *srcRect, IDirect3DSurface9 *dstSurface,
                             const RECT *dstRect, D3DTEXTUREFILTERTYPE filter)
{
    const auto guard = lock();
    auto *src = static_cast<Surface9 *>(srcSurface);
    auto *dst = static_cast<Surface9 *>(dstSurface);
    if (!src || !dst || src == dst) return D3DERR_INVALIDCALL;
    if (filter != D3DTEXF_NONE && filter != D3DTEXF_POINT && filter != D3DTEXF_LINEAR) return D3DERR_INVALIDCALL;
    if (src->pool() != D3DPOOL_DEFAULT || dst->pool() != D3DPOOL_DEFAULT) return D3DERR_INVALIDCALL;
    if (src->desc().depthStencil || dst->desc().depthStencil) {
        // Depth-stencil surfaces (no texture's): whole into whole of the same size and format,
        // outside a scene (Wine's d3d9 records Windows' refusals).
        const backend::SurfaceDesc &a = src->desc(), &b = dst->desc();
        auto whole = [](const RECT *r, const backend::SurfaceDesc &d) {
            return !r || (r->left == 0 && r->top == 0 && UINT(r->right) == d.width && UINT(r->bottom) == d.height);
        };
        if (!a.depthStencil || !b.depthStencil || src->container() || dst->container() || inScene_ ||
            a.width != b.width || a.height != b.height || a.format != b.format || !whole(srcRect, a) ||
            !whole(dstRect, b))
            return D3DERR_INVALIDCALL;
        backend_->copy(src->surface(), nullptr, dst->surface(), nullptr, backend::CopyFilter::Point);
        dst->uniformStencil = src->uniformStencil;
        dst->touch();
        return D3D_OK;
    }
    // Into a render target from either kind; into an offscreen plain surface from another.
    if (!isRenderTarget(*src) && !isOffscreenPlain(*src)) return D3DERR_INVALIDCALL;
    if (!isRenderTarget(*dst) && !(isOffscreenPlain(*dst) && isOffscreenPlain(*src))) return D3DERR_INVALIDCALL;
    const backend::SurfaceDesc &a = src->desc(), &b = dst->desc();
    // Between formats only from one render-target format into the other (A8R8G8B8, X8R8G8B8:
    // CheckDeviceFormatConversion's answer).
    if (a.format != b.format && !(backend::isRenderTargetFormat(a.format) && backend::isRenderTargetFormat(b.format)))
        return D3DERR_INVALIDCALL;
    auto inside = [](const RECT *r, const backend::SurfaceDesc &d) {
        return !r || (r->left >= 0 && r->top >= 0 && r->left < r->right && r->top < r->bottom &&
                      UINT(r->right) <= d.width && UINT(r->bottom) <= d.height);
    };
    if (!inside(srcRect, a) || !inside(dstRect, b)) return D3DERR_INVALIDCALL;
    const RECT s = srcRect ? *srcRect : RECT{0, 0, LONG(a.width), LONG(a.height)};
    const RECT d = dstRect ? *dstRect : RECT{0, 0, LONG(b.width), LONG(b.height)};
    if (src->inFormatMemory() || dst->inFormatMemory()) {
        // Formats no backend surface holds (DXTn, the bump-map formats): copied unstretched, in
        // whole blocks, as drivers do; stretching them is refused, as many drivers refuse it.
        if (s.right - s.left != d.right - d.left || s.bottom - s.top != d.bottom - d.top) return D3DERR_INVALIDCALL;
        D3DLOCKED_RECT from;
        if (FAILED(src->LockRect(&from, &s, D3DLOCK_READONLY))) return D3DERR_INVALIDCALL;
        const bool written = writeSurfaceRect(*dst, d, static_cast<const uint8_t *>(from.pBits), from.Pitch);
        src->UnlockRect();
        return written ? D3D_OK : D3DERR_INVALIDCALL;
    }
    backend_->copy(src->surface(), &s, dst->surface(), &d,
                   filter == D3DTEXF_LINEAR ? backend::CopyFilter::Linear : backend::CopyFilter::Point);
    dst->touch();
    return D3D_OK;
}

HRESULT Device9::UpdateSurface(IDirect3DSurface9 *srcSurface, const RECT *srcRect, IDirect3DSurface9 *dstSurface,
                               const POINT *dstPoint)
{
    const auto guard = lock();
    auto *src = static_cast<Surface9 *>(srcSurface);
    auto *dst = static_cast<Surface9 *>(dstSurface);
    if (!src || !dst || src == dst) return D3DERR_INVALIDCALL;
    if (src->pool() != D3DPOOL_SYSTEMMEM || dst->pool() != D3DPOOL_DEFAULT) return D3DERR_INVALIDCALL;
    const backend::SurfaceDesc &a = src->desc(), &b = dst->desc();
    if (a.format != b.format || a.depthStencil || b.depthStencil) return D3DERR_INVALIDCALL;
    const RECT s = srcRect ? *srcRect : RECT{0, 0, LONG(a.width), LONG(a.height)};
    if (s.left < 0 || s.top < 0 || s.left >= s.right || s.top >= s.bottom || UINT(s.right) > a.width ||
        UINT(s.bottom) > a.height)
        return D3DERR_INVALIDCALL;
    const LONG x = dstPoint ? dstPoint->x : 0, y = dstPoint ? dstPoint->y : 0;
    const RECT d = {x, y, x + (s.right - s.left), y + (s.bottom - s.top)};
    if (x < 0 || y < 0 || UINT(d.right) > b.width || UINT(d.bottom) > b.height) return D3DERR_INVALIDCALL;
    if (dst->inFormatMemory()) { // into memory in the format's layout, copied here
        D3DLOCKED_RECT from;
        if (FAILED(src->LockRect(&from, &s, D3DLOCK_READONLY))) return D3DERR_INVALIDCALL;
        const bool written = writeSurfaceRect(*dst, d, static_cast<const uint8_t *>(from.pBits), from.Pitch);
        src->UnlockRect();
        return written ? D3D_OK : D3DERR_INVALIDCALL;
    }
    if (src->inFormatMemory()) { // a system-memory texture's level into a backend's surface: through one of its own
        if (textureFormatInfo(a.format).compressed || !backend::bytesPerPixel(a.format)) return D3DERR_INVALIDCALL;
        D3DLOCKED_RECT from;
        if (FAILED(src->LockRect(&from, &s, D3DLOCK_READONLY))) return D3DERR_INVALIDCALL;
        const UINT w = UINT(s.right - s.left), h = UINT(s.bottom - s.top);
        std::unique_ptr<backend::Surface> staging = backend_->createSurface(backend::SurfaceDesc{w, h, a.format, false});
        INT pitch = 0;
        if (uint8_t *to = staging->lock(nullptr, 0, &pitch)) {
            for (UINT y = 0; y < h; ++y)
                std::memcpy(to + size_t(y) * pitch, static_cast<uint8_t *>(from.pBits) + size_t(y) * from.Pitch,
                            size_t(w) * backend::bytesPerPixel(a.format));
            staging->unlock();
        }
        src->UnlockRect();
        backend_->copy(*staging, nullptr, dst->surface(), &d, backend::CopyFilter::Point);
        dst->touch();
        return D3D_OK;
    }
    backend_->copy(src->surface(), &s, dst->surface(), &d, backend::CopyFilter::Point);
    dst->touch();
    return D3D_OK;
}

HRESULT Device9::ColorFill(IDirect3DSurface9 *surface, const RECT *rect, D3DCOLOR color)
{
    const auto guard = lock();
    auto *s = static_cast<Surface9 *>(surface);
    // Render targets and offscreen plain surfaces of the device's pool, no other texture's level.
    if (!s || s->pool() != D3DPOOL_DEFAULT || (!isRenderTarget(*s) && !isOffscreenPlain(*s)))
        return D3DERR_INVALIDCALL;
    const backend::SurfaceDesc &d = s->desc();
    const RECT r = rect ? *rect : RECT{0, 0, LONG(d.width), LONG(d.height)};
    if (r.left < 0 || r.top < 0 || r.left > r.right || r.top > r.bottom || UINT(r.right) > d.width ||
        UINT(r.bottom) > d.height)
        return D3DERR_INVALIDCALL;
    if (!s->inFormatMemory() && backend::isRenderTargetFormat(d.format)) {
        const D3DRECT area = {r.left, r.top, r.right, r.bottom};
        backend::ClearCall clear;
        clear.renderTarget = &s->surface();
        clear.rects = &area;
        clear.rectCount = 1;
        clear.flags = D3DCLEAR_TARGET;
        clear.color = color;
        backend_->clear(clear);
        s->touch();
        return D3D_OK;
    }
    // Any other format: the colour encoded in it (DXTn: a block of the one colour) once, its
    // row of pixels or blocks repeated down the rectangle. A compressed one must be of whole blocks.
    if (!validImageRect(d.format, d.width, d.height, &r)) return D3DERR_INVALIDCALL;
    if (r.left == r.right || r.top == r.bottom) return D3D_OK;
    const UINT width = UINT(r.right - r.left);
    const UINT rows = textureFormatInfo(d.format).compressed ? 4 : 1;
    const std::vector<uint32_t> argb(size_t(width) * rows, color);
    const uint32_t pitch = levelPitch(d.format, width);
    std::vector<uint8_t> bits(size_t(levelBytes(d.format, width, UINT(r.bottom - r.top))));
    encodeFromArgb(d.format, argb.data(), width, rows, bits.data(), pitch);
    for (size_t at = pitch; at < bits.size(); at += pitch) std::memcpy(&bits[at], bits.data(), pitch);
    return writeSurfaceRect(*s, r, bits.data(), INT(pitch)) ? D3D_OK : D3DERR_INVALIDCALL;
}

HRESULT Device9::CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS *params, IDirect3DSwapChain9 **swapChain)
{
    const auto guard = lock();
    if (!swapChain) return D3DERR_INVALIDCALL;
    *swapChain = nullptr;
    if (!params) return D3DERR_INVALIDCALL;
    // Windowed chains of a windowed device only (Windows refuses the others).
    if (!params->Windowed || !presentParams_.Windowed) return D3DERR_INVALIDCALL;
    if (params->BackBufferCount > D3DPRESENT_BACK_BUFFERS_MAX) return D3DERR_INVALIDCALL;
    if (params->BackBufferCount == 0) params->BackBufferCount = 1; // written back, as Windows does
    D3DPRESENT_PARAMETERS p = *params;
    const HWND window = p.hDeviceWindow ? p.hDeviceWindow : creation_.hFocusWindow;
    if (window && !windowAlive(window)) return D3DERR_INVALIDCALL;
    if (p.BackBufferWidth == 0 || p.BackBufferHeight == 0) {
        UINT w = 0, h = 0;
        if (!window || !windowClientSize(window, w, h)) return D3DERR_INVALIDCALL;
        if (p.BackBufferWidth == 0) p.BackBufferWidth = w;
        if (p.BackBufferHeight == 0) p.BackBufferHeight = h;
    }
    if (p.BackBufferFormat == D3DFMT_UNKNOWN) p.BackBufferFormat = D3DFMT_X8R8G8B8; // the display's
    if (!backend::isRenderTargetFormat(p.BackBufferFormat) || p.BackBufferWidth > 16384 || p.BackBufferHeight > 16384 ||
        p.MultiSampleType != D3DMULTISAMPLE_NONE || p.EnableAutoDepthStencil)
        return D3DERR_INVALIDCALL; // (its own depth buffer: CreateDepthStencilSurface)
    const backend::SurfaceDesc color{p.BackBufferWidth, p.BackBufferHeight, p.BackBufferFormat, false};
    return createWithin(D3DPOOL_DEFAULT, backend::surfaceBytes(color), [&] {
        auto *back = new Surface9(this, false, backend_->createSurface(color), D3DUSAGE_RENDERTARGET, D3DPOOL_DEFAULT,
                                  (p.Flags & D3DPRESENTFLAG_LOCKABLE_BACKBUFFER) != 0);
        *swapChain = new SwapChain9(this, false, p, window, back);
    });
}

HRESULT Device9::GetFrontBufferData(UINT swapChain, IDirect3DSurface9 *dst)
{
    if (swapChain != 0) return D3DERR_INVALIDCALL;
    return frontBufferData(*implicitChain_, dst);
}

} // namespace d3d9emu::api
