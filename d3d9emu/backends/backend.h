// The seam between the API layer and a renderer. Everything crosses as plain values in
// D3D9's terms; a backend never sees the device, and the device never asks which backend
// it has. Adding a backend is adding a folder under backends/ and a line in the factory.
#pragma once

#include "ffp/ffp_key.h"
#include "ffp/fvf.h"
#include "util/config.h"

#include <d3d9.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

namespace d3d9emu::backend {

// Vertex or index memory. Lock follows D3D9's flags: DISCARD may hand back new memory,
// NOOVERWRITE never waits, READONLY never writes back.
class Buffer {
public:
    virtual ~Buffer() = default;
    virtual uint32_t size() const = 0;
    virtual uint8_t *lock(uint32_t offset, uint32_t size, DWORD flags) = 0;
    virtual void unlock() = 0;
};

// How a copy between rectangles of different sizes samples its source.
enum class CopyFilter { Point, Linear };

struct SurfaceDesc {
    UINT width = 0;
    UINT height = 0;
    D3DFORMAT format = D3DFMT_UNKNOWN;
    bool depthStencil = false;
};

// A 2D image: a render target, a depth-stencil buffer or plain lockable memory.
class Surface {
public:
    virtual ~Surface() = default;
    const SurfaceDesc &desc() const { return desc_; }
    // The pixels of `rect` (whole surface when null); depth-stencil surfaces return null.
    virtual uint8_t *lock(const RECT *rect, DWORD flags, INT *pitch) = 0;
    virtual void unlock() = 0;

protected:
    explicit Surface(const SurfaceDesc &desc) : desc_(desc) {}
    SurfaceDesc desc_;
};

// What a texture's texels are and how coordinates reach them: one 2D image (u, v); six
// square faces picked by the direction (u, v, w) as D3DCUBEMAP_FACES orders them; a
// stack of depth slices (u, v, w); or a depth buffer (u, v), read as a shadow map: each
// texel is 1 where w (clamped to [0, 1]; NaN as 0) is at most its depth and 0 where not,
// before filtering, in all four channels (what Windows' drivers and Wine give fixed
// function; a linear filter so gives the 2x2 percentage-closer filter).
enum class TextureKind : uint8_t { Flat = 0, Cube = 1, Volume = 2, Depth = 3 };

struct TextureDesc {
    UINT width = 0;
    UINT height = 0;
    UINT levels = 1;
    bool opaque = false; // sampled alpha is 1 whatever the texels hold (X8R8G8B8 render targets)
    TextureKind kind = TextureKind::Flat;
    UINT depth = 1; // a volume's slices at level 0
    D3DFORMAT depthFormat = D3DFMT_UNKNOWN; // a Depth texture's: the depth-stencil format its levels are drawn in
};

// The images a texture of this kind has: six faces for a cube, one otherwise.
inline unsigned imagesOf(TextureKind kind) { return kind == TextureKind::Cube ? 6 : 1; }

// A sampled image: its levels held as A8R8G8B8 pixels, whatever the application's format
// (the API layer decodes on upload); a Depth texture's as depths, copied by the backend
// from the depth-stencil surfaces drawn into (copyToTexture), never by update(). Level l
// is max(1, width >> l) x max(1, height >> l) (x max(1, depth >> l) slices for a volume).
class Texture {
public:
    virtual ~Texture() = default;
    const TextureDesc &desc() const { return desc_; }
    // Replaces a level's pixels of one image (a cube's face; 0 otherwise) as tightly packed
    // rows, a volume's slices one after another. Draws recorded before keep the pixels they
    // were recorded with.
    virtual void update(unsigned image, unsigned level, const uint32_t *argb) = 0;
    // Makes levels 1 and up of an image from its level 0, each the 2x2 average of the one
    // above (AUTOGENMIPMAP of a render-target texture, whose level 0 only the backend has).
    virtual void generateSublevels(unsigned image) = 0;

protected:
    explicit Texture(const TextureDesc &desc) : desc_(desc) {}
    TextureDesc desc_;
};

// The sampler states a draw's texture is read with.
struct SamplerState {
    D3DTEXTUREADDRESS addressU = D3DTADDRESS_WRAP;
    D3DTEXTUREADDRESS addressV = D3DTADDRESS_WRAP;
    D3DTEXTUREADDRESS addressW = D3DTADDRESS_WRAP; // volumes only (a cube's faces each take U and V)
    D3DCOLOR border = 0;
    D3DTEXTUREFILTERTYPE magFilter = D3DTEXF_POINT; // NONE, POINT or LINEAR after reduction
    D3DTEXTUREFILTERTYPE minFilter = D3DTEXF_POINT;
    D3DTEXTUREFILTERTYPE mipFilter = D3DTEXF_NONE;
    float lodBias = 0.0f;
    uint32_t maxMipLevel = 0; // the most detailed level sampled
    bool operator==(const SamplerState &o) const
    {
        return addressU == o.addressU && addressV == o.addressV && addressW == o.addressW && border == o.border && magFilter == o.magFilter &&
               minFilter == o.minFilter && mipFilter == o.mipFilter && lodBias == o.lodBias &&
               maxMipLevel == o.maxMipLevel;
    }
};

struct TextureBinding {
    Texture *texture = nullptr; // set for every stage the key samples
    SamplerState sampler;
};

struct VertexStream {
    Buffer *buffer = nullptr;    // or...
    const uint8_t *data = nullptr; // ...caller memory (DrawPrimitiveUP), valid during draw()
    uint32_t offset = 0;
    uint32_t stride = 0;
};

struct IndexStream {
    Buffer *buffer = nullptr;
    const uint8_t *data = nullptr;
    bool index32 = false;
};

// What the stencil test does, for one facing of triangles.
struct StencilFace {
    D3DCMPFUNC func = D3DCMP_ALWAYS; // (ref & mask) func (stored & mask)
    D3DSTENCILOP fail = D3DSTENCILOP_KEEP;
    D3DSTENCILOP depthFail = D3DSTENCILOP_KEEP;
    D3DSTENCILOP pass = D3DSTENCILOP_KEEP;
};

// The fixed-function output state of a draw: what the rasteriser and output merger need.
struct OutputState {
    Surface *renderTarget = nullptr;
    Surface *depthStencil = nullptr; // null: no depth buffer
    D3DVIEWPORT9 viewport{};
    bool scissorEnable = false;
    RECT scissor{};
    bool zEnable = false;
    bool zWriteEnable = true;
    D3DCMPFUNC zFunc = D3DCMP_LESSEQUAL;
    bool blendEnable = false;
    D3DBLEND srcBlend = D3DBLEND_ONE;
    D3DBLEND destBlend = D3DBLEND_ZERO;
    D3DBLENDOP blendOp = D3DBLENDOP_ADD;
    bool separateAlphaBlend = false; // D3DRS_SEPARATEALPHABLENDENABLE: alpha by these three
    D3DBLEND srcBlendAlpha = D3DBLEND_ONE;
    D3DBLEND destBlendAlpha = D3DBLEND_ZERO;
    D3DBLENDOP blendOpAlpha = D3DBLENDOP_ADD;
    D3DCOLOR blendFactor = 0xFFFFFFFF;
    DWORD colorWriteMask = 0xF;
    D3DCULL cull = D3DCULL_CCW;
    D3DFILLMODE fill = D3DFILL_SOLID;
    D3DSHADEMODE shade = D3DSHADE_GOURAUD;
    bool specularEnable = false; // add the specular colour after the texture stages
    bool lastPixel = true;
    // Points: D3DRS_POINTSIZE (or each vertex's PSIZE, for point lists), scaled with the
    // camera distance d by viewport height * sqrt(1 / (A + B d + C d^2)) when pointScale (not
    // for XYZRHW), then clamped to [pointSizeMin, pointSizeMax]; pointSprite: the texture
    // coordinates run from (0, 0) at the square's top left to (1, 1) at its bottom right.
    float pointSize = 1.0f;
    float pointSizeMin = 1.0f, pointSizeMax = 64.0f;
    bool pointScale = false;
    float pointScaleA = 1.0f, pointScaleB = 0.0f, pointScaleC = 0.0f;
    bool pointSprite = false;
    bool alphaTest = false;           // D3DRS_ALPHATESTENABLE: keep pixels whose alpha passes
    D3DCMPFUNC alphaFunc = D3DCMP_ALWAYS;
    uint32_t alphaRef = 0;            // 0-255, compared with the alpha as a byte
    bool stencilEnable = false;       // only with a depth-stencil format that has stencil bits
    StencilFace stencil;              // clockwise triangles, lines and points
    StencilFace ccwStencil;           // counter-clockwise triangles (the same without TWOSIDEDSTENCILMODE)
    uint8_t stencilRef = 0, stencilMask = 0xFF, stencilWriteMask = 0xFF;
    float depthBias = 0.0f;           // D3DRS_DEPTHBIAS: added to filled triangles' depth...
    float slopeScaleDepthBias = 0.0f; // ...with this times their largest depth slope per pixel
};

// D3D9's viewport transform of a clip-space position whose w is above 0: screen x and y
// (pixel centres at integer coordinates), z between MinZ and MaxZ, and 1/w. The CPU backend
// rasterises what this gives, ProcessVertices writes it, and the Vulkan shaders repeat its
// operations (d3d9ViewportXY in ffp_shaders.cpp).
inline void viewportTransform(const D3DVIEWPORT9 &vp, float x, float y, float z, float w, float out[4])
{
    const float rhw = 1.0f / w;
    out[0] = float(vp.X) + (1.0f + x * rhw) * float(vp.Width) * 0.5f;
    out[1] = float(vp.Y) + (1.0f - y * rhw) * float(vp.Height) * 0.5f;
    out[2] = vp.MinZ + z * rhw * (vp.MaxZ - vp.MinZ);
    out[3] = rhw;
}

// A point's size in pixels from `size` (the vertex's PSIZE or POINTSIZE) and its distance
// from the camera, by the output's scale and clamp. Every backend sizes points by this.
// `size` clamped to [pointSizeMin, pointSizeMax]; NaN becomes the minimum. Unscaled, it is
// point fill's corners' size.
inline float clampPointSize(const OutputState &o, float size)
{
    if (!(size >= o.pointSizeMin)) size = o.pointSizeMin;
    return size > o.pointSizeMax ? o.pointSizeMax : size;
}

inline float pointSizeOf(const OutputState &o, float size, float cameraDistance)
{
    if (o.pointScale) {
        const float d = cameraDistance;
        size = float(o.viewport.Height) * size * std::sqrt(1.0f / (o.pointScaleA + o.pointScaleB * d + o.pointScaleC * d * d));
    }
    return clampPointSize(o, size);
}

struct DrawCall {
    FfpKey key;
    const FfpConstants *constants = nullptr;
    FvfLayout layout;
    VertexStream stream;
    IndexStream indices;      // used when indexed
    bool indexed = false;
    D3DPRIMITIVETYPE primitive = D3DPT_TRIANGLELIST;
    uint32_t primitiveCount = 0;
    uint32_t startVertex = 0; // non-indexed: first vertex
    int32_t baseVertex = 0;   // indexed: added to every index
    uint32_t startIndex = 0;
    uint32_t minIndex = 0;    // indexed: the vertex range the indices reach, after baseVertex
    uint32_t vertexCount = 0; // (non-indexed: vertices read from startVertex)
    OutputState output;
    TextureBinding textures[kMaxTextureStages]; // by stage, as the key's stages read them
    uint64_t *occlusionCounter = nullptr; // samples passing depth are added here when set
};

struct ClearCall {
    Surface *renderTarget = nullptr;
    Surface *depthStencil = nullptr;
    const D3DRECT *rects = nullptr; // already clipped to the viewport
    DWORD rectCount = 0;
    DWORD flags = 0;
    D3DCOLOR color = 0;
    float z = 1.0f;
    DWORD stencil = 0;
};

struct Statistics {
    uint64_t draws = 0;
    uint64_t vertices = 0;
    uint64_t primitives = 0;
    uint64_t keysSeen = 0;
    uint64_t routineCacheHits = 0; // draws whose routine (CPU) or pipeline (Vulkan) was made before
    // Backends that generate shaders:
    bool compilesShaders = false;
    uint64_t shaderCompiles = 0;
    uint64_t compileMicros = 0;
    uint64_t shaderCacheHits = 0; // found in memory
    uint64_t shaderDiskHits = 0;  // found in the on-disk cache
    uint64_t pipelines = 0;
    uint64_t pipelineCacheHits = 0; // pipelines the driver's pipeline cache already held
    uint64_t swapchainPresents = 0; // frames shown through the backend's own swap chain
    uint64_t uberStandIns = 0; // draws that took the uber-shader while their own compiled
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual const char *name() const = 0;
    // Out of memory, these throw std::bad_alloc (the device answers D3DERR_OUTOFVIDEOMEMORY
    // or E_OUTOFMEMORY); they never return null.
    virtual std::unique_ptr<Buffer> createBuffer(uint32_t size) = 0;
    virtual std::unique_ptr<Surface> createSurface(const SurfaceDesc &desc) = 0;
    virtual std::unique_ptr<Texture> createTexture(const TextureDesc &desc) = 0;
    virtual void clear(const ClearCall &call) = 0;
    virtual void draw(const DrawCall &call) = 0;
    // Copies src (or srcRect of it) to dst (or dstRect), filtered and converted as
    // copyPixels does. The rectangles lie inside the surfaces. Depth-stencil surfaces: the
    // whole of one into the whole of another of its size and format.
    virtual void copy(Surface &src, const RECT *srcRect, Surface &dst, const RECT *dstRect, CopyFilter filter) = 0;
    // A render target's pixels (A8R8G8B8 or X8R8G8B8, the level's size) into a texture's
    // level of an image (a cube's face): what a render-target texture samples after being
    // drawn into; or a depth-stencil surface's depth into a Depth texture's level. This one
    // reads a render target back; a backend with images of its own copies them instead, and
    // every backend copies depth its own way.
    virtual void copyToTexture(Surface &src, Texture &dst, unsigned image, unsigned level);
    // Waits until every earlier call has reached memory.
    virtual void wait() = 0;
    // A point after every earlier call, and whether the work up to it has completed, asked
    // without waiting (an event query's GetData). `flush` hands work still being recorded to
    // the device, so that the answer becomes true in time. A backend that finishes each call
    // as it is made is always done.
    virtual uint64_t fence() { return 0; }
    virtual bool done(uint64_t fence, bool flush)
    {
        (void)fence, (void)flush;
        return true;
    }
    // Shows the back buffer in the device's window (an SDL_Window); false leaves that to
    // the device, which reads the surface and shows it through SDL.
    virtual bool present(Surface &, HWND) { return false; }
    virtual Statistics statistics() const = 0;
};

// Vertices (or indices) a primitive count reads; 0 for an unknown primitive type.
uint64_t verticesFor(D3DPRIMITIVETYPE type, uint64_t count);

// Bytes per pixel of the colour formats surfaces can hold, 0 for any other.
unsigned bytesPerPixel(D3DFORMAT format);
// The memory a surface takes (depth-stencil: 4 bytes a pixel).
uint64_t surfaceBytes(const SurfaceDesc &desc);
bool isDepthFormat(D3DFORMAT format);
bool isRenderTargetFormat(D3DFORMAT format);

// Copies src's pixels (srcRect of them, or all) to dst (dstRect, or all): the memory side of
// Backend::copy, for surfaces in D3D9's layout (of two formats: converted through A8R8G8B8,
// X8 read opaque). When the sizes differ, Point takes for destination pixel i the source
// pixel i x source size / destination size; Linear blends the four nearest the destination
// pixel's centre (StretchRect's D3DTEXF_LINEAR), never reading outside srcRect: its edge
// pixels repeat.
void copyPixels(const uint8_t *src, uint32_t srcPitch, const SurfaceDesc &srcDesc, const RECT *srcRect, uint8_t *dst,
                uint32_t dstPitch, const SurfaceDesc &dstDesc, const RECT *dstRect, CopyFilter filter);

// Makes the backend D3D9EMU_BACKEND names; null (with one line on stderr) if it is
// unknown or cannot start on this machine.
std::unique_ptr<Backend> createBackend(const Config &config);

} // namespace d3d9emu::backend
