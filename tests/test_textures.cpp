// Textures and the pixel half of the fixed-function pipeline: IDirect3DTexture9, the
// formats, samplers, the texture stage cascade, texture coordinates and the alpha test.
// Every picture test draws pre-transformed quads whose pixels map onto texels one to one
// (D3D9's texel centres at half-texel offsets, pixel centres at integers).
#include "formats/texture_formats.h"
#include "support/test_device.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace {

struct TexVertex { // D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX1
    float x, y, z, rhw;
    DWORD diffuse, specular;
    float u, v;
};
constexpr DWORD kTexFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX1;

// A quad over pixels [x0, x1) x [y0, y1) with texture coordinates (u0, v0) to (u1, v1) at
// its corners, so that pixel centre x samples u0 + (x + 0.5 - x0) / (x1 - x0) * (u1 - u0).
void drawQuad(IDirect3DDevice9 *d, float x0, float y0, float x1, float y1, float u0 = 0, float v0 = 0, float u1 = 1,
              float v1 = 1, DWORD diffuse = 0xffffffff, DWORD specular = 0)
{
    const TexVertex q[4] = {{x0 - 0.5f, y0 - 0.5f, 0.5f, 1, diffuse, specular, u0, v0},
                            {x1 - 0.5f, y0 - 0.5f, 0.5f, 1, diffuse, specular, u1, v0},
                            {x0 - 0.5f, y1 - 0.5f, 0.5f, 1, diffuse, specular, u0, v1},
                            {x1 - 0.5f, y1 - 0.5f, 0.5f, 1, diffuse, specular, u1, v1}};
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    d->SetFVF(kTexFvf);
    d->BeginScene();
    d->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(TexVertex));
    d->EndScene();
}

// A texture whose level 0 holds `pixels` (A8R8G8B8 unless another format's raw bytes).
IDirect3DTexture9 *makeTexture(IDirect3DDevice9 *d, UINT w, UINT h, const std::vector<uint32_t> &pixels,
                               UINT levels = 1, DWORD usage = 0)
{
    IDirect3DTexture9 *t = nullptr;
    if (FAILED(d->CreateTexture(w, h, levels, usage, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr))) return nullptr;
    D3DLOCKED_RECT r;
    t->LockRect(0, &r, nullptr, 0);
    for (UINT y = 0; y < h; ++y) std::memcpy(static_cast<uint8_t *>(r.pBits) + y * r.Pitch, &pixels[y * w], w * 4);
    t->UnlockRect(0);
    return t;
}

void fillLevel(IDirect3DTexture9 *t, UINT level, uint32_t color)
{
    D3DSURFACE_DESC desc;
    t->GetLevelDesc(level, &desc);
    D3DLOCKED_RECT r;
    ASSERT_EQ(t->LockRect(level, &r, nullptr, 0), D3D_OK);
    for (UINT y = 0; y < desc.Height; ++y)
        for (UINT x = 0; x < desc.Width; ++x)
            reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(r.pBits) + y * r.Pitch)[x] = color;
    t->UnlockRect(level);
}

void selectTexture(IDirect3DDevice9 *d)
{
    d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    d->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
}

} // namespace

TEST(Textures, CreationFollowsD3D9Rules)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = nullptr;
    ASSERT_EQ(dev->CreateTexture(64, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    EXPECT_EQ(t->GetLevelCount(), 7u); // 64x16 down to 1x1
    D3DSURFACE_DESC desc;
    ASSERT_EQ(t->GetLevelDesc(3, &desc), D3D_OK);
    EXPECT_EQ(desc.Width, 8u);
    EXPECT_EQ(desc.Height, 2u);
    EXPECT_EQ(desc.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(desc.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(t->GetLevelDesc(7, &desc), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->GetType(), D3DRTYPE_TEXTURE);
    IDirect3DBaseTexture9 *base = nullptr;
    ASSERT_EQ(t->QueryInterface(IID_IDirect3DBaseTexture9, (void **)&base), S_OK);
    EXPECT_EQ(base, static_cast<IDirect3DBaseTexture9 *>(t));
    base->Release();
    EXPECT_EQ(t->Release(), 0u);

    IDirect3DTexture9 *bad = reinterpret_cast<IDirect3DTexture9 *>(1);
    EXPECT_EQ(dev->CreateTexture(0, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &bad, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(bad, nullptr);
    EXPECT_EQ(dev->CreateTexture(16, 16, 6, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &bad, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_D24S8, D3DPOOL_MANAGED, &bad, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 2, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &bad, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &bad, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, nullptr, nullptr), D3DERR_INVALIDCALL);

    // Default-pool textures lock only when dynamic; a level locks once at a time.
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr), D3D_OK);
    D3DLOCKED_RECT r;
    EXPECT_EQ(t->LockRect(0, &r, nullptr, 0), D3DERR_INVALIDCALL);
    t->Release();
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr), D3D_OK);
    ASSERT_EQ(t->LockRect(0, &r, nullptr, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_EQ(r.Pitch, 64);
    EXPECT_EQ(t->LockRect(0, &r, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->UnlockRect(0), D3D_OK);
    EXPECT_EQ(t->UnlockRect(0), D3DERR_INVALIDCALL);
    const RECT outside = {8, 8, 17, 16};
    EXPECT_EQ(t->LockRect(0, &r, &outside, 0), D3DERR_INVALIDCALL);
    t->Release();

    // DXT levels lock in whole blocks; the pitch is a row of blocks.
    ASSERT_EQ(dev->CreateTexture(16, 16, 0, 0, D3DFMT_DXT1, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    ASSERT_EQ(t->LockRect(0, &r, nullptr, 0), D3D_OK);
    EXPECT_EQ(r.Pitch, 32); // 4 blocks of 8 bytes
    t->UnlockRect(0);
    const RECT unaligned = {2, 0, 6, 4};
    EXPECT_EQ(t->LockRect(0, &r, &unaligned, 0), D3DERR_INVALIDCALL);
    t->Release();
}

TEST(Textures, SurfaceLevelsShareTheTexturesReferences)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 2, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    IDirect3DSurface9 *s = nullptr, *again = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(1, &s), D3D_OK);
    ASSERT_EQ(t->GetSurfaceLevel(1, &again), D3D_OK);
    EXPECT_EQ(s, again);
    EXPECT_EQ(t->AddRef(), 4u); // the texture's count: one for it, two for the surface, this one
    t->Release();
    again->Release();
    D3DSURFACE_DESC desc;
    ASSERT_EQ(s->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Width, 4u);
    IDirect3DTexture9 *container = nullptr;
    ASSERT_EQ(s->GetContainer(IID_IDirect3DTexture9, (void **)&container), D3D_OK);
    EXPECT_EQ(container, t);
    container->Release();
    // The surface's lock is the level's memory.
    D3DLOCKED_RECT r;
    ASSERT_EQ(s->LockRect(&r, nullptr, 0), D3D_OK);
    static_cast<uint32_t *>(r.pBits)[0] = 0x12345678;
    s->UnlockRect();
    ASSERT_EQ(t->LockRect(1, &r, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint32_t *>(r.pBits)[0], 0x12345678u);
    t->UnlockRect(1);
    // A level is no render target or copy destination here.
    EXPECT_EQ(dev->SetRenderTarget(0, s), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->ColorFill(s, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(s->Release(), 1u);     // the texture's own reference is left
    EXPECT_EQ(t->Release(), 0u);     // and the surface goes with it
}

TEST(Textures, BindingKeepsTheTextureAlive)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = makeTexture(dev.device, 1, 1, {0xff00ff00});
    ASSERT_NE(t, nullptr);
    ASSERT_EQ(dev->SetTexture(0, t), D3D_OK);
    EXPECT_EQ(t->Release(), 0u); // the application's count is gone; the binding keeps it
    IDirect3DBaseTexture9 *bound = nullptr;
    ASSERT_EQ(dev->GetTexture(0, &bound), D3D_OK);
    EXPECT_EQ(bound, static_cast<IDirect3DBaseTexture9 *>(t));
    bound->Release();
    selectTexture(dev.device);
    drawQuad(dev.device, 0, 0, 4, 4);
    for (uint32_t p : dev.readBack()) EXPECT_TRUE(nearColor(p, 0xff00ff00, 0));
    EXPECT_EQ(dev->SetTexture(0, nullptr), D3D_OK);
    EXPECT_EQ(dev->GetTexture(0, &bound), D3D_OK);
    EXPECT_EQ(bound, nullptr);
    // System-memory textures cannot be bound.
    IDirect3DTexture9 *sys = nullptr;
    ASSERT_EQ(dev->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &sys, nullptr), D3D_OK);
    EXPECT_EQ(dev->SetTexture(0, sys), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetTexture(8, nullptr), D3D_OK);
    sys->Release();
}

// Samplers 8-15, D3DDMAPSAMPLER and the vertex samplers hold their textures as Windows'
// do (for shaders): Get returns them, an ALL state block captures and applies them, and
// fixed function, which samples stages 0-7 only, draws as without them.
TEST(Textures, ShaderOnlySamplersHoldTheirTextures)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *red = makeTexture(dev.device, 1, 1, {0xffff0000});
    IDirect3DTexture9 *blue = makeTexture(dev.device, 1, 1, {0xff0000ff});
    ASSERT_TRUE(red && blue);
    const DWORD samplers[] = {8, 15, D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLER0, D3DVERTEXTEXTURESAMPLER3};
    for (DWORD sampler : samplers) {
        ASSERT_EQ(dev->SetTexture(sampler, red), D3D_OK) << sampler;
        IDirect3DBaseTexture9 *bound = nullptr;
        ASSERT_EQ(dev->GetTexture(sampler, &bound), D3D_OK);
        EXPECT_EQ(bound, static_cast<IDirect3DBaseTexture9 *>(red)) << sampler;
        if (bound) bound->Release();
    }
    IDirect3DBaseTexture9 *none = nullptr;
    EXPECT_EQ(dev->SetTexture(16, red), D3DERR_INVALIDCALL); // between 15 and D3DDMAPSAMPLER
    EXPECT_EQ(dev->GetTexture(D3DVERTEXTEXTURESAMPLER3 + 1, &none), D3DERR_INVALIDCALL);

    IDirect3DStateBlock9 *block = nullptr;
    ASSERT_EQ(dev->CreateStateBlock(D3DSBT_ALL, &block), D3D_OK);
    ASSERT_EQ(dev->SetTexture(D3DVERTEXTEXTURESAMPLER0, blue), D3D_OK);
    ASSERT_EQ(dev->SetTexture(8, nullptr), D3D_OK);
    ASSERT_EQ(block->Apply(), D3D_OK);
    IDirect3DBaseTexture9 *bound = nullptr;
    ASSERT_EQ(dev->GetTexture(D3DVERTEXTEXTURESAMPLER0, &bound), D3D_OK);
    EXPECT_EQ(bound, static_cast<IDirect3DBaseTexture9 *>(red));
    if (bound) bound->Release();
    ASSERT_EQ(dev->GetTexture(8, &bound), D3D_OK);
    EXPECT_EQ(bound, static_cast<IDirect3DBaseTexture9 *>(red));
    if (bound) bound->Release();
    block->Release();

    // Stage 0 untextured: the quad keeps its diffuse colour.
    drawQuad(dev.device, 0, 0, 4, 4);
    for (uint32_t p : dev.readBack()) EXPECT_TRUE(nearColor(p, 0xffffffff, 0));
    for (DWORD sampler : samplers) dev->SetTexture(sampler, nullptr);
    EXPECT_EQ(red->Release(), 0u);
    EXPECT_EQ(blue->Release(), 0u);
}

// Each format's texels decode to the colour D3D9 samples.
TEST(Textures, EveryFormatDecodesAsD3D9SamplesIt)
{
    struct Case {
        D3DFORMAT format;
        std::vector<uint8_t> bytes; // one 1x1 level (DXT: one 4x4 block)
        uint32_t expected;          // what SELECTARG1 TEXTURE writes to an X8R8G8B8 target
        uint32_t alpha;             // the texel's alpha, through ALPHAREPLICATE into blue
    };
    const Case cases[] = {
        {D3DFMT_A8R8G8B8, {0x30, 0x20, 0x10, 0x80}, 0xff102030, 0x80},
        {D3DFMT_X8R8G8B8, {0x30, 0x20, 0x10, 0x00}, 0xff102030, 0xff},
        {D3DFMT_R5G6B5, {0xff, 0x07}, 0xff00ffff & 0xff00ff00 | 0x0000ff, 0xff}, // r 0, g 63, b 31
        {D3DFMT_X1R5G5B5, {0x00, 0x7c}, 0xffff0000, 0xff},                     // r 31
        {D3DFMT_A1R5G5B5, {0x1f, 0x00}, 0xff0000ff, 0x00},                     // b 31, alpha bit 0
        {D3DFMT_A4R4G4B4, {0x0f, 0x8f}, 0xffff00ff, 0x88},                     // a 8, r 15, g 0, b 15
        {D3DFMT_L8, {0x40}, 0xff404040, 0xff},
        {D3DFMT_A8, {0x40}, 0xff000000, 0x40},
        {D3DFMT_A8L8, {0x40, 0x90}, 0xff404040, 0x90},
        // DXT1: c0 = c1 = white, all indices 0.
        {D3DFMT_DXT1, {0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0}, 0xffffffff, 0xff},
        // DXT3: explicit alpha 0x7 (0x77), colour c0 = red.
        {D3DFMT_DXT3, {0x77, 0x77, 0x77, 0x77, 0x77, 0x77, 0x77, 0x77, 0x00, 0xf8, 0x00, 0x00, 0, 0, 0, 0},
         0xffff0000, 0x77},
        // DXT5: alpha endpoints 0x20 and 0x10, all indices 0 (0x20); colour c0 = green.
        {D3DFMT_DXT5, {0x20, 0x10, 0, 0, 0, 0, 0, 0, 0xe0, 0x07, 0x00, 0x00, 0, 0, 0, 0}, 0xff00ff00, 0x20},
    };
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    for (const Case &c : cases) {
        SCOPED_TRACE(testing::Message() << "format " << std::hex << c.format);
        const bool dxt = c.bytes.size() >= 8 && c.format != D3DFMT_A8R8G8B8 && c.format != D3DFMT_X8R8G8B8;
        IDirect3DTexture9 *t = nullptr;
        ASSERT_EQ(dev->CreateTexture(dxt ? 4 : 1, dxt ? 4 : 1, 1, 0, c.format, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
        D3DLOCKED_RECT r;
        ASSERT_EQ(t->LockRect(0, &r, nullptr, 0), D3D_OK);
        std::memcpy(r.pBits, c.bytes.data(), c.bytes.size());
        t->UnlockRect(0);
        dev->SetTexture(0, t);
        dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        dev->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
        dev->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
        drawQuad(dev.device, 0, 0, 4, 4);
        EXPECT_TRUE(nearColor(dev.readBack()[0], c.expected, 0));
        // The alpha, seen as a colour.
        dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE);
        drawQuad(dev.device, 0, 0, 4, 4);
        EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff000000 | c.alpha * 0x010101u, 0));
        dev->SetTexture(0, nullptr);
        t->Release();
    }
}

// D3D9 drivers (and wined3d after them): a stage that reads TEXTURE without a texture
// bound passes CURRENT on.
TEST(Textures, AStageWithoutItsTexturePassesCurrentOn)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    // The default stage 0 (MODULATE TEXTURE CURRENT) with nothing bound: the diffuse colour.
    drawQuad(dev.device, 0, 0, 4, 4, 0, 0, 1, 1, 0xff336699);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff336699, 0));
    // Stage 1 samples its texture while stage 0 has none.
    IDirect3DTexture9 *t = makeTexture(dev.device, 1, 1, {0xff808080});
    dev->SetTexture(1, t);
    dev->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_MODULATE);
    dev->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    dev->SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_CURRENT);
    dev->SetTextureStageState(1, D3DTSS_TEXCOORDINDEX, 0);
    drawQuad(dev.device, 0, 0, 4, 4, 0, 0, 1, 1, 0xff336699);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff1a334d, 1)); // halved
    // A DISABLE stage 0 ends the cascade before stage 1.
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_DISABLE);
    drawQuad(dev.device, 0, 0, 4, 4, 0, 0, 1, 1, 0xff336699);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff336699, 0));
    t->Release();
}

// Every colour operation on fixed arguments: ARG1 the texture, ARG2 the diffuse colour,
// ARG0 the texture factor, against the operation's formula from the D3DTEXTUREOP page.
TEST(Textures, EveryStageOperation)
{
    const float tex[4] = {0.8f, 0.4f, 0.2f, 0.6f}, dif[4] = {0.5f, 0.25f, 1.0f, 0.3f}, tf[4] = {0.4f, 0.7f, 0.1f, 0.2f};
    auto sat = [](float v) { return v < 0 ? 0.0f : (v > 1 ? 1.0f : v); };
    struct Op {
        D3DTEXTUREOP op;
        std::function<float(int)> f; // channel c (0 red .. 2 blue)
    };
    const Op ops[] = {
        {D3DTOP_SELECTARG1, [&](int c) { return tex[c]; }},
        {D3DTOP_SELECTARG2, [&](int c) { return dif[c]; }},
        {D3DTOP_MODULATE, [&](int c) { return tex[c] * dif[c]; }},
        {D3DTOP_MODULATE2X, [&](int c) { return 2 * tex[c] * dif[c]; }},
        {D3DTOP_MODULATE4X, [&](int c) { return 4 * tex[c] * dif[c]; }},
        {D3DTOP_ADD, [&](int c) { return tex[c] + dif[c]; }},
        {D3DTOP_ADDSIGNED, [&](int c) { return tex[c] + dif[c] - 0.5f; }},
        {D3DTOP_ADDSIGNED2X, [&](int c) { return 2 * (tex[c] + dif[c] - 0.5f); }},
        {D3DTOP_SUBTRACT, [&](int c) { return tex[c] - dif[c]; }},
        {D3DTOP_ADDSMOOTH, [&](int c) { return tex[c] + dif[c] * (1 - tex[c]); }},
        {D3DTOP_BLENDDIFFUSEALPHA, [&](int c) { return tex[c] * dif[3] + dif[c] * (1 - dif[3]); }},
        {D3DTOP_BLENDTEXTUREALPHA, [&](int c) { return tex[c] * tex[3] + dif[c] * (1 - tex[3]); }},
        {D3DTOP_BLENDFACTORALPHA, [&](int c) { return tex[c] * tf[3] + dif[c] * (1 - tf[3]); }},
        {D3DTOP_BLENDTEXTUREALPHAPM, [&](int c) { return tex[c] + dif[c] * (1 - tex[3]); }},
        {D3DTOP_BLENDCURRENTALPHA, [&](int c) { return tex[c] * dif[3] + dif[c] * (1 - dif[3]); }},
        {D3DTOP_MODULATEALPHA_ADDCOLOR, [&](int c) { return tex[c] + tex[3] * dif[c]; }},
        {D3DTOP_MODULATECOLOR_ADDALPHA, [&](int c) { return tex[c] * dif[c] + tex[3]; }},
        {D3DTOP_MODULATEINVALPHA_ADDCOLOR, [&](int c) { return (1 - tex[3]) * dif[c] + tex[c]; }},
        {D3DTOP_MODULATEINVCOLOR_ADDALPHA, [&](int c) { return (1 - tex[c]) * dif[c] + tex[3]; }},
        {D3DTOP_DOTPRODUCT3,
         [&](int) {
             float d = 0;
             for (int k = 0; k < 3; ++k) d += (tex[k] - 0.5f) * (dif[k] - 0.5f);
             return 4 * d;
         }},
        {D3DTOP_MULTIPLYADD, [&](int c) { return tf[c] + tex[c] * dif[c]; }},
        {D3DTOP_LERP, [&](int c) { return tf[c] * tex[c] + (1 - tf[c]) * dif[c]; }},
    };
    auto pack = [](const float c[4]) {
        auto b = [](float v) { return DWORD(std::floor(v * 255 + 0.5f)); };
        return b(c[3]) << 24 | b(c[0]) << 16 | b(c[1]) << 8 | b(c[2]);
    };
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    // The colours as bytes are what the stages see; the formulas take the same bytes.
    float t8[4], d8[4], f8[4];
    for (int c = 0; c < 4; ++c) {
        t8[c] = std::floor(tex[c] * 255 + 0.5f) / 255;
        d8[c] = std::floor(dif[c] * 255 + 0.5f) / 255;
        f8[c] = std::floor(tf[c] * 255 + 0.5f) / 255;
    }
    std::memcpy(const_cast<float *>(tex), t8, sizeof t8);
    std::memcpy(const_cast<float *>(dif), d8, sizeof d8);
    std::memcpy(const_cast<float *>(tf), f8, sizeof f8);
    IDirect3DTexture9 *t = makeTexture(dev.device, 1, 1, {pack(tex)});
    dev->SetTexture(0, t);
    dev->SetRenderState(D3DRS_TEXTUREFACTOR, pack(tf));
    for (const Op &op : ops) {
        SCOPED_TRACE(testing::Message() << "D3DTOP " << op.op);
        dev->SetTextureStageState(0, D3DTSS_COLOROP, op.op);
        dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        dev->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        dev->SetTextureStageState(0, D3DTSS_COLORARG0, D3DTA_TFACTOR);
        drawQuad(dev.device, 0, 0, 4, 4, 0, 0, 1, 1, pack(dif));
        float expected[4] = {sat(op.f(0)), sat(op.f(1)), sat(op.f(2)), 1};
        EXPECT_TRUE(nearColor(dev.readBack()[0], pack(expected), 1));
    }
    t->Release();
}

TEST(Textures, ArgumentModifiersTempAndAlphaOperations)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = makeTexture(dev.device, 1, 1, {0x40c08000}); // a 0x40, r 0xc0, g 0x80, b 0
    dev->SetTexture(0, t);
    // COMPLEMENT: 1 - texture.
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE | D3DTA_COMPLEMENT);
    drawQuad(dev.device, 0, 0, 4, 4);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff3f7fff, 1));
    // Stage 0 into TEMP, stage 1 selects the diffuse colour, stage 2 adds TEMP back.
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    dev->SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_TEMP);
    dev->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
    dev->SetTextureStageState(2, D3DTSS_COLOROP, D3DTOP_ADD);
    dev->SetTextureStageState(2, D3DTSS_COLORARG1, D3DTA_CURRENT);
    dev->SetTextureStageState(2, D3DTSS_COLORARG2, D3DTA_TEMP);
    drawQuad(dev.device, 0, 0, 4, 4, 0, 0, 1, 1, 0xff000010);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xffc08010, 1));
    dev->SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_CURRENT);
    dev->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
    // The alpha cascade reaches the target through alpha blending: SRCALPHA of the texture.
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
    dev->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_MODULATE);
    dev->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
    dev->SetTextureStageState(0, D3DTSS_ALPHAARG2, D3DTA_TFACTOR);
    dev->SetRenderState(D3DRS_TEXTUREFACTOR, 0x80000000);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    drawQuad(dev.device, 0, 0, 4, 4, 0, 0, 1, 1, 0xffffffff);
    // alpha = 0x40/255 * 0x80/255 = 0.1259: white over black.
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff202020, 1));
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
    t->Release();
}

TEST(Textures, SpecularIsAddedAfterTheStages)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = makeTexture(dev.device, 1, 1, {0xff404040});
    dev->SetTexture(0, t);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    dev->SetRenderState(D3DRS_SPECULARENABLE, TRUE);
    drawQuad(dev.device, 0, 0, 4, 4, 0, 0, 1, 1, 0xff808080, 0x00102030);
    // 0x40 * 0x80 / 255 = 0x20, then the specular added
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff304050, 1));
    t->Release();
}

// Pixel centre x of a 12-pixel quad samples u = (x + 0.5) / 4 - 1: from -0.875 to 1.875
// over a 2-texel texture (red, green), one texel per two pixels.
TEST(Textures, AddressModes)
{
    const uint32_t R = 0xffff0000, G = 0xff00ff00, B = 0xff0000ff;
    struct Case {
        D3DTEXTUREADDRESS mode;
        uint32_t expected[6]; // texel under pixels 0-1, 2-3, ... 10-11
    };
    const Case cases[] = {
        {D3DTADDRESS_WRAP, {R, G, R, G, R, G}},
        {D3DTADDRESS_MIRROR, {G, R, R, G, G, R}},
        {D3DTADDRESS_CLAMP, {R, R, R, G, G, G}},
        {D3DTADDRESS_BORDER, {B, B, R, G, B, B}},
        {D3DTADDRESS_MIRRORONCE, {G, R, R, G, G, G}},
    };
    TestDevice dev(12, 1);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = makeTexture(dev.device, 2, 1, {R, G});
    dev->SetTexture(0, t);
    selectTexture(dev.device);
    dev->SetSamplerState(0, D3DSAMP_BORDERCOLOR, B);
    for (const Case &c : cases) {
        SCOPED_TRACE(testing::Message() << "address mode " << c.mode);
        dev->SetSamplerState(0, D3DSAMP_ADDRESSU, c.mode);
        drawQuad(dev.device, 0, 0, 12, 1, -1, 0, 2, 1);
        const std::vector<uint32_t> p = dev.readBack();
        for (int i = 0; i < 12; ++i) EXPECT_TRUE(nearColor(p[i], c.expected[i / 2], 0)) << "pixel " << i;
    }
    t->Release();
}

TEST(Textures, LinearFilteringBetweenTexelCentres)
{
    TestDevice dev(4, 1);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = makeTexture(dev.device, 2, 1, {0xff000000, 0xffffffff});
    dev->SetTexture(0, t);
    selectTexture(dev.device);
    dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    dev->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
    drawQuad(dev.device, 0, 0, 4, 1); // u = 0.125, 0.375, 0.625, 0.875: texel x = 0.25 .. 1.75
    const std::vector<uint32_t> p = dev.readBack();
    EXPECT_TRUE(nearColor(p[0], 0xff000000, 1)); // clamped: before the first centre
    EXPECT_TRUE(nearColor(p[1], 0xff404040, 1)); // a quarter of the way
    EXPECT_TRUE(nearColor(p[2], 0xffbfbfbf, 1));
    EXPECT_TRUE(nearColor(p[3], 0xffffffff, 1));
    t->Release();
}

// An 8x8 texture on 2x2 pixels: 4 texels per pixel, level of detail 2.
TEST(Textures, MipLevelsByLevelOfDetail)
{
    TestDevice dev(2, 2);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    const uint32_t colors[4] = {0xffff0000, 0xff00ff00, 0xff0000ff, 0xffffffff};
    for (UINT l = 0; l < 4; ++l) fillLevel(t, l, colors[l]);
    dev->SetTexture(0, t);
    selectTexture(dev.device);
    auto draw = [&] {
        drawQuad(dev.device, 0, 0, 2, 2);
        return dev.readBack()[0];
    };
    EXPECT_TRUE(nearColor(draw(), colors[0], 0)); // MIPFILTER NONE: level 0
    dev->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
    EXPECT_TRUE(nearColor(draw(), colors[2], 0));
    dev->SetSamplerState(0, D3DSAMP_MIPMAPLODBIAS, 0xbf800000); // -1.0f
    EXPECT_TRUE(nearColor(draw(), colors[1], 0));
    dev->SetSamplerState(0, D3DSAMP_MIPMAPLODBIAS, 0);
    dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 3); // no level larger than 3
    EXPECT_TRUE(nearColor(draw(), colors[3], 0));
    dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 0);
    // Linear between levels 1 and 2 at level of detail 1.5: half green, half blue.
    dev->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR);
    dev->SetSamplerState(0, D3DSAMP_MIPMAPLODBIAS, 0xbf000000); // -0.5f
    EXPECT_TRUE(nearColor(draw(), 0xff008080, 2));
    t->Release();
}

TEST(Textures, AutoGeneratedMipLevelsFollowLevelZero)
{
    TestDevice dev(2, 2);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    EXPECT_EQ(t->GetLevelCount(), 1u); // the application sees level 0 only
    fillLevel(t, 0, 0xffff0000);
    dev->SetTexture(0, t);
    selectTexture(dev.device);
    dev->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
    drawQuad(dev.device, 0, 0, 2, 2);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xffff0000, 0));
    fillLevel(t, 0, 0xff0000ff);
    drawQuad(dev.device, 0, 0, 2, 2);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff0000ff, 0));
    t->Release();
}

TEST(Textures, UpdateTextureCopiesTheMatchingLevels)
{
    TestDevice dev(2, 2);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *src = nullptr, *dst = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &src, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateTexture(4, 4, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &dst, nullptr), D3D_OK);
    for (UINT l = 0; l < 4; ++l) fillLevel(src, l, 0xff000000 | (0x40u << (8 * (l % 3))));
    ASSERT_EQ(dev->UpdateTexture(src, dst), D3D_OK);
    EXPECT_EQ(dev->UpdateTexture(dst, src), D3DERR_INVALIDCALL); // from the default pool
    dev->SetTexture(0, dst);
    selectTexture(dev.device);
    drawQuad(dev.device, 0, 0, 2, 2); // dst level 0 is src level 1
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xff004000, 0));
    src->Release();
    dst->Release();
}

// TCI_CAMERASPACEPOSITION through a texture transform: with identity view and world the
// camera-space x picks the texel.
TEST(Textures, GeneratedCoordinatesAndTextureTransforms)
{
    TestDevice dev(4, 1);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = makeTexture(dev.device, 2, 1, {0xffff0000, 0xff00ff00});
    dev->SetTexture(0, t);
    selectTexture(dev.device);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    // A quad from x = -1 to 1 in clip space (identity matrices), coordinates from x: u = x / 2 + 0.5.
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    m._11 = 0.5f;
    m._41 = 0.5f;
    dev->SetTransform(D3DTS_TEXTURE0, &m);
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2);
    struct V {
        float x, y, z;
    } q[4] = {{-1, -1, 0.5f}, {1, -1, 0.5f}, {-1, 1, 0.5f}, {1, 1, 0.5f}};
    dev->SetFVF(D3DFVF_XYZ);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(V));
    dev->EndScene();
    std::vector<uint32_t> p = dev.readBack();
    EXPECT_TRUE(nearColor(p[0], 0xffff0000, 0));
    EXPECT_TRUE(nearColor(p[1], 0xffff0000, 0));
    EXPECT_TRUE(nearColor(p[2], 0xff00ff00, 0));
    EXPECT_TRUE(nearColor(p[3], 0xff00ff00, 0));
    // PROJECTED with COUNT3: (u, v, w) / w. The matrix puts 2 in w and doubles u: the same texels.
    m._11 = 1.0f;
    m._41 = 1.0f;
    m._33 = 0.0f;
    m._43 = 2.0f;
    dev->SetTransform(D3DTS_TEXTURE0, &m);
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3 | D3DTTFF_PROJECTED);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(V));
    dev->EndScene();
    p = dev.readBack();
    EXPECT_TRUE(nearColor(p[0], 0xffff0000, 0));
    EXPECT_TRUE(nearColor(p[3], 0xff00ff00, 0));
    // The vertex's own coordinates through a 2D transform: a scroll by half the texture.
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 0);
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2);
    D3DXMatrixIdentity(&m);
    m._31 = 0.5f; // 2D coordinates are (u, v, 1, 0): the third row translates
    dev->SetTransform(D3DTS_TEXTURE0, &m);
    struct VT {
        float x, y, z, u, v;
    } qt[4] = {{-1, -1, 0.5f, 0, 0}, {1, -1, 0.5f, 1, 0}, {-1, 1, 0.5f, 0, 1}, {1, 1, 0.5f, 1, 1}};
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_TEX1);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, qt, sizeof(VT));
    dev->EndScene();
    p = dev.readBack();
    EXPECT_TRUE(nearColor(p[0], 0xff00ff00, 0));
    EXPECT_TRUE(nearColor(p[3], 0xffff0000, 0)); // wrapped
    t->Release();
}

TEST(Textures, CameraSpaceNormalAndReflection)
{
    TestDevice dev(2, 2);
    ASSERT_TRUE(dev);
    // A 2x2 texture: red left, green right; the u coordinate is the generated x.
    IDirect3DTexture9 *t = makeTexture(dev.device, 2, 2, {0xffff0000, 0xff00ff00, 0xffff0000, 0xff00ff00});
    dev->SetTexture(0, t);
    selectTexture(dev.device);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
    struct V {
        float x, y, z, nx, ny, nz;
    } q[4] = {{-1, -1, 0.5f, 0.6f, 0, -0.8f}, {1, -1, 0.5f, 0.6f, 0, -0.8f}, {-1, 1, 0.5f, 0.6f, 0, -0.8f},
              {1, 1, 0.5f, 0.6f, 0, -0.8f}};
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
    auto draw = [&] {
        dev->BeginScene();
        dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(V));
        dev->EndScene();
        return dev.readBack()[0];
    };
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACENORMAL);
    EXPECT_TRUE(nearColor(draw(), 0xff00ff00, 0)); // u = nx = 0.6: the right texel
    q[0].nx = q[1].nx = q[2].nx = q[3].nx = 0.2f;
    EXPECT_TRUE(nearColor(draw(), 0xffff0000, 0)); // u = 0.2
    // Reflection of the viewer's +z about n = (0.2, 0, -0.8): r = e - 2 (e.n) n, rx = 0.32.
    dev->SetRenderState(D3DRS_LOCALVIEWER, FALSE);
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR);
    EXPECT_TRUE(nearColor(draw(), 0xffff0000, 0));
    q[0].nx = q[1].nx = q[2].nx = q[3].nx = 0.6f; // rx = 0.96
    EXPECT_TRUE(nearColor(draw(), 0xff00ff00, 0));
    t->Release();
}

TEST(Textures, AlphaTestKeepsThePixelsThatPass)
{
    TestDevice dev(4, 1);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = makeTexture(dev.device, 4, 1, {0x00ff0000, 0x7fff0000, 0x80ff0000, 0xffff0000});
    dev->SetTexture(0, t);
    selectTexture(dev.device);
    dev->SetRenderState(D3DRS_ALPHATESTENABLE, TRUE);
    dev->SetRenderState(D3DRS_ALPHAREF, 0x80);
    const struct {
        D3DCMPFUNC func;
        bool kept[4];
    } cases[] = {
        {D3DCMP_GREATEREQUAL, {false, false, true, true}}, {D3DCMP_LESS, {true, true, false, false}},
        {D3DCMP_EQUAL, {false, false, true, false}},       {D3DCMP_NOTEQUAL, {true, true, false, true}},
        {D3DCMP_NEVER, {false, false, false, false}},      {D3DCMP_ALWAYS, {true, true, true, true}},
    };
    for (const auto &c : cases) {
        SCOPED_TRACE(testing::Message() << "D3DCMP " << c.func);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1, 0);
        dev->SetRenderState(D3DRS_ALPHAFUNC, c.func);
        drawQuad(dev.device, 0, 0, 4, 1);
        const std::vector<uint32_t> p = dev.readBack();
        for (int i = 0; i < 4; ++i) EXPECT_TRUE(nearColor(p[i], c.kept[i] ? 0xffff0000 : 0xff0000ff, 0)) << "pixel " << i;
    }
    t->Release();
}

TEST(D3DXTextures, FromFileMemoryAndBack)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    // A texture written to a PNG and read back, from the file and from memory.
    IDirect3DTexture9 *t = makeTexture(dev.device, 3, 2, {0xffff0000, 0xff00ff00, 0xff0000ff, 0x80ffffff, 0xff000000,
                                                          0xff808080});
    const std::string path = testing::TempDir() + "d3dx_texture_" + std::to_string(getpid()) + ".png";
    ASSERT_EQ(D3DXSaveTextureToFileA(path.c_str(), D3DXIFF_PNG, t, nullptr), D3D_OK);
    t->Release();
    IDirect3DTexture9 *loaded = nullptr;
    D3DXIMAGE_INFO info;
    ASSERT_EQ(D3DXCreateTextureFromFileExA(dev.device, path.c_str(), D3DX_DEFAULT_NONPOW2, D3DX_DEFAULT_NONPOW2, 1, 0,
                                           D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_FILTER_NONE, D3DX_DEFAULT, 0, &info,
                                           nullptr, &loaded),
              D3D_OK);
    EXPECT_EQ(info.Width, 3u);
    EXPECT_EQ(info.Height, 2u);
    EXPECT_EQ(info.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_PNG);
    D3DLOCKED_RECT r;
    ASSERT_EQ(loaded->LockRect(0, &r, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint32_t *>(r.pBits)[2], 0xff0000ffu);
    EXPECT_EQ(reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(r.pBits) + r.Pitch)[0], 0x80ffffffu);
    loaded->UnlockRect(0);
    loaded->Release();
    // The defaults: sizes rounded up to powers of two, a full chain, the managed pool.
    ASSERT_EQ(D3DXCreateTextureFromFileA(dev.device, path.c_str(), &loaded), D3D_OK);
    D3DSURFACE_DESC desc;
    loaded->GetLevelDesc(0, &desc);
    EXPECT_EQ(desc.Width, 4u);
    EXPECT_EQ(desc.Height, 2u);
    EXPECT_EQ(loaded->GetLevelCount(), 3u);
    loaded->Release();
    // From memory, into the default pool (through UpdateTexture), with a colour key.
    FILE *f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    std::vector<uint8_t> bytes(4096);
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
    std::fclose(f);
    ASSERT_EQ(D3DXCreateTextureFromFileInMemoryEx(dev.device, bytes.data(), UINT(bytes.size()), 3, 2, 1, 0,
                                                  D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, D3DX_FILTER_NONE, D3DX_DEFAULT,
                                                  0xff00ff00, nullptr, nullptr, &loaded),
              D3D_OK);
    dev->SetTexture(0, loaded);
    selectTexture(dev.device);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff123456, 1, 0);
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    drawQuad(dev.device, 0, 0, 3, 2);
    const std::vector<uint32_t> p = dev.readBack();
    EXPECT_TRUE(nearColor(p[0], 0xffff0000, 0));
    EXPECT_TRUE(nearColor(p[1], 0xff123456, 0)); // the colour key: transparent
    loaded->Release();
    std::remove(path.c_str());
}

// D3DXSaveSurfaceToFile of the back buffer (a screenshot: it cannot be locked, so its pixels
// are read back first), of a rectangle of it, and of a 16-bit offscreen surface; a depth
// surface and a rectangle outside the surface are refused.
TEST(D3DXTextures, SurfacesAndTheBackBufferSaveToFiles)
{
    TestDevice dev(8, 4);
    ASSERT_TRUE(dev);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff336699, 1, 0);
    const D3DRECT right = {4, 0, 8, 4};
    dev->Clear(1, &right, D3DCLEAR_TARGET, 0xffcc0000, 1, 0);
    IDirect3DSurface9 *back = nullptr;
    ASSERT_EQ(dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back), D3D_OK);
    const std::string path = testing::TempDir() + "d3dx_back_" + std::to_string(getpid()) + ".png";
    auto pixelsOf = [&](UINT &w, UINT &h) {
        IDirect3DTexture9 *loaded = nullptr;
        D3DXIMAGE_INFO info = {};
        std::vector<uint32_t> out;
        if (FAILED(D3DXCreateTextureFromFileExA(dev.device, path.c_str(), D3DX_DEFAULT_NONPOW2, D3DX_DEFAULT_NONPOW2, 1,
                                                0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DX_FILTER_NONE, D3DX_DEFAULT, 0,
                                                &info, nullptr, &loaded)))
            return out;
        w = info.Width;
        h = info.Height;
        D3DLOCKED_RECT r;
        loaded->LockRect(0, &r, nullptr, D3DLOCK_READONLY);
        for (UINT y = 0; y < h; ++y)
            for (UINT x = 0; x < w; ++x) out.push_back(reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(r.pBits) + y * r.Pitch)[x]);
        loaded->UnlockRect(0);
        loaded->Release();
        return out;
    };
    UINT w = 0, h = 0;
    ASSERT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_PNG, back, nullptr, nullptr), D3D_OK);
    std::vector<uint32_t> p = pixelsOf(w, h);
    ASSERT_EQ(p.size(), 32u);
    EXPECT_EQ(w, 8u);
    EXPECT_EQ(p[0], 0xff336699u);
    EXPECT_EQ(p[7], 0xffcc0000u);
    const RECT rightHalf = {4, 1, 8, 3};
    ASSERT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_BMP, back, nullptr, &rightHalf), D3D_OK);
    p = pixelsOf(w, h);
    ASSERT_EQ(p.size(), 8u);
    EXPECT_EQ(h, 2u);
    EXPECT_EQ(p[0], 0xffcc0000u);
    const RECT outside = {4, 0, 9, 4};
    EXPECT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_PNG, back, nullptr, &outside), D3DERR_INVALIDCALL);
    back->Release();

    IDirect3DSurface9 *r5g6b5 = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(2, 1, D3DFMT_R5G6B5, D3DPOOL_SYSTEMMEM, &r5g6b5, nullptr), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(r5g6b5->LockRect(&lr, nullptr, 0), D3D_OK);
    static_cast<uint16_t *>(lr.pBits)[0] = 0xF800; // red
    static_cast<uint16_t *>(lr.pBits)[1] = 0x07E0; // green
    r5g6b5->UnlockRect();
    ASSERT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_PNG, r5g6b5, nullptr, nullptr), D3D_OK);
    p = pixelsOf(w, h);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0], 0xffff0000u);
    EXPECT_EQ(p[1], 0xff00ff00u);
    r5g6b5->Release();

    IDirect3DSurface9 *depth = nullptr;
    ASSERT_EQ(dev->CreateDepthStencilSurface(8, 4, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, TRUE, &depth, nullptr), D3D_OK);
    EXPECT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_PNG, depth, nullptr, nullptr), D3DERR_INVALIDCALL);
    depth->Release();
    std::remove(path.c_str());
}

TEST(D3DXTextures, MissingOrCorruptImagesAreInvalidData)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = reinterpret_cast<IDirect3DTexture9 *>(1);
    EXPECT_EQ(D3DXCreateTextureFromFileA(dev.device, "no/such/file.png", &t), D3DXERR_INVALIDDATA);
    EXPECT_EQ(t, nullptr);
    const uint8_t garbage[64] = {0x89, 'P', 'N', 'G', 1, 2, 3};
    EXPECT_EQ(D3DXCreateTextureFromFileInMemory(dev.device, garbage, sizeof garbage, &t), D3DXERR_INVALIDDATA);
    EXPECT_EQ(D3DXCreateTextureFromFileInMemory(dev.device, garbage, 0, &t), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTextureFromFileA(nullptr, "x.png", &t), D3DERR_INVALIDCALL);
}

TEST(D3DXTextures, CompressesToDxtWhenAsked)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    // An image of one colour survives DXT1 and DXT5 within the 5:6:5 rounding.
    IDirect3DTexture9 *src = makeTexture(dev.device, 4, 4, std::vector<uint32_t>(16, 0xff3366cc));
    const std::string path = testing::TempDir() + "d3dx_dxt_" + std::to_string(getpid()) + ".png";
    ASSERT_EQ(D3DXSaveTextureToFileA(path.c_str(), D3DXIFF_PNG, src, nullptr), D3D_OK);
    src->Release();
    for (D3DFORMAT format : {D3DFMT_DXT1, D3DFMT_DXT3, D3DFMT_DXT5}) {
        IDirect3DTexture9 *t = nullptr;
        ASSERT_EQ(D3DXCreateTextureFromFileExA(dev.device, path.c_str(), 4, 4, 1, 0, format, D3DPOOL_MANAGED,
                                               D3DX_FILTER_NONE, D3DX_DEFAULT, 0, nullptr, nullptr, &t),
                  D3D_OK);
        dev->SetTexture(0, t);
        selectTexture(dev.device);
        drawQuad(dev.device, 0, 0, 4, 4);
        EXPECT_TRUE(nearColor(dev.readBack()[5], 0xff3366cc, 4)) << "format " << std::hex << format;
        dev->SetTexture(0, nullptr);
        t->Release();
    }
    std::remove(path.c_str());
}

// DDS files through OpenImageIO's reader: a 4x4 DXT1 image of one colour.
TEST(D3DXTextures, ReadsDdsFiles)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    std::vector<uint8_t> dds(128 + 8, 0);
    auto put32 = [&](size_t at, uint32_t v) { std::memcpy(&dds[at], &v, 4); };
    std::memcpy(&dds[0], "DDS ", 4);
    put32(4, 124);                                 // header size
    put32(8, 0x1 | 0x2 | 0x4 | 0x1000 | 0x80000); // caps, height, width, pixel format, linear size
    put32(12, 4);                                  // height
    put32(16, 4);                                  // width
    put32(20, 8);                                  // one block
    put32(76, 32);                                 // pixel format size
    put32(80, 0x4);                                // DDPF_FOURCC
    std::memcpy(&dds[84], "DXT1", 4);
    put32(108, 0x1000);                            // DDSCAPS_TEXTURE
    const uint8_t block[8] = {0x00, 0xf8, 0x00, 0xf8, 0, 0, 0, 0}; // c0 = c1 = red
    std::memcpy(&dds[128], block, 8);
    IDirect3DTexture9 *t = nullptr;
    D3DXIMAGE_INFO info;
    ASSERT_EQ(D3DXCreateTextureFromFileInMemoryEx(dev.device, dds.data(), UINT(dds.size()), D3DX_DEFAULT_NONPOW2,
                                                  D3DX_DEFAULT_NONPOW2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED,
                                                  D3DX_FILTER_NONE, D3DX_DEFAULT, 0, &info, nullptr, &t),
              D3D_OK);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_DDS);
    EXPECT_EQ(info.Width, 4u);
    D3DLOCKED_RECT r;
    ASSERT_EQ(t->LockRect(0, &r, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_TRUE(nearColor(static_cast<uint32_t *>(r.pBits)[5], 0xffff0000, 0));
    t->UnlockRect(0);
    t->Release();
}

// BUMPENVMAP: stage 0's (du, dv) through its BUMPENVMAT moves stage 1's coordinates;
// BUMPENVMAPLUMINANCE also scales stage 1's texel by L * LSCALE + LOFFSET.
TEST(Textures, BumpMappingMovesTheNextStagesCoordinates)
{
    TestDevice dev(4, 1);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *bump = nullptr;
    ASSERT_EQ(dev->CreateTexture(1, 1, 1, 0, D3DFMT_X8L8V8U8, D3DPOOL_MANAGED, &bump, nullptr), D3D_OK);
    D3DLOCKED_RECT r;
    ASSERT_EQ(bump->LockRect(0, &r, nullptr, 0), D3D_OK);
    const uint8_t texel[4] = {64, 0, 128, 0}; // du = 64/127, dv = 0, luminance 128
    std::memcpy(r.pBits, texel, 4);
    bump->UnlockRect(0);
    IDirect3DTexture9 *env = makeTexture(dev.device, 4, 1, {0xffff0000, 0xff00ff00, 0xff0000ff, 0xffffffff});
    dev->SetTexture(0, bump);
    dev->SetTexture(1, env);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_BUMPENVMAP);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    dev->SetTextureStageState(0, D3DTSS_BUMPENVMAT00, floatBits(1.0f));
    dev->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    dev->SetTextureStageState(1, D3DTSS_TEXCOORDINDEX, 0);
    dev->SetSamplerState(1, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
    drawQuad(dev.device, 0, 0, 4, 1); // u = 0.125 + 0.504: two texels on
    std::vector<uint32_t> p = dev.readBack();
    EXPECT_TRUE(nearColor(p[0], 0xff0000ff, 0));
    EXPECT_TRUE(nearColor(p[1], 0xffffffff, 0));
    // A negative matrix moves the other way: half a texel's width back, clamped at the edge.
    dev->SetTextureStageState(0, D3DTSS_BUMPENVMAT00, floatBits(-0.5f));
    drawQuad(dev.device, 0, 0, 4, 1);
    p = dev.readBack();
    EXPECT_TRUE(nearColor(p[0], 0xffff0000, 0));
    EXPECT_TRUE(nearColor(p[2], 0xff00ff00, 0));
    // With luminance: the next stage's texel times 128/255 * 1 + 0.
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_BUMPENVMAPLUMINANCE);
    dev->SetTextureStageState(0, D3DTSS_BUMPENVMAT00, 0);
    dev->SetTextureStageState(0, D3DTSS_BUMPENVLSCALE, floatBits(1.0f));
    dev->SetTextureStageState(0, D3DTSS_BUMPENVLOFFSET, floatBits(0.0f));
    drawQuad(dev.device, 0, 0, 4, 1);
    EXPECT_TRUE(nearColor(dev.readBack()[3], 0xff808080, 1));
    // No texture on the bump stage: it passes CURRENT on, and stage 1 is not moved.
    dev->SetTexture(0, nullptr);
    drawQuad(dev.device, 0, 0, 4, 1);
    EXPECT_TRUE(nearColor(dev.readBack()[0], 0xffff0000, 0));
    bump->Release();
    env->Release();
}

// The signed bump-map formats are held biased around 128, as signedFromBiased() reads them.
TEST(Textures, BumpFormatsDecodeBiased)
{
    uint32_t out = 0;
    const uint8_t v8u8[2] = {0x40, 0xC0}; // du = 64, dv = -64
    d3d9emu::decodeToArgb(D3DFMT_V8U8, v8u8, 2, 1, 1, &out);
    EXPECT_EQ(out, 0xffc040ffu);
    EXPECT_NEAR(d3d9emu::signedFromBiased(((out >> 16) & 0xff) / 255.0f), 64 / 127.0f, 1e-6);
    const uint16_t l6v5u5 = uint16_t(63 << 10 | 0x10 << 5 | 0x0F); // du = 15/15, dv = -16/15 (-1), l = 63
    d3d9emu::decodeToArgb(D3DFMT_L6V5U5, reinterpret_cast<const uint8_t *>(&l6v5u5), 2, 1, 1, &out);
    EXPECT_EQ(out, 0xffff01ffu);
    EXPECT_EQ(d3d9emu::signedFromBiased(1 / 255.0f), -1.0f);
    const uint8_t x8l8v8u8[4] = {0x80, 0x7F, 0x33, 0xAA}; // du = -128 (-1), dv = 127, l = 0x33
    d3d9emu::decodeToArgb(D3DFMT_X8L8V8U8, x8l8v8u8, 4, 1, 1, &out);
    EXPECT_EQ(out, 0xff01ff33u);
}

// BLENDTEXTUREALPHA blends by its stage's texture alpha whatever its arguments read; on a
// stage without a texture it passes CURRENT on, as a stage reading TEXTURE without one.
TEST(Textures, BlendTextureAlphaSamplesItsStage)
{
    TestDevice dev(4, 4, D3DFMT_UNKNOWN);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *texture = nullptr;
    ASSERT_EQ(dev->CreateTexture(1, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture, nullptr), D3D_OK);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(texture->LockRect(0, &locked, nullptr, 0), D3D_OK);
    *static_cast<DWORD *>(locked.pBits) = 0x40ffffff; // alpha 0.251
    texture->UnlockRect(0);
    const TlVertex q[4] = {{-0.5f, -0.5f, 0.5f, 1, 0xff0000ff}, {3.5f, -0.5f, 0.5f, 1, 0xff0000ff},
                           {-0.5f, 3.5f, 0.5f, 1, 0xff0000ff}, {3.5f, 3.5f, 0.5f, 1, 0xff0000ff}};
    dev->SetRenderState(D3DRS_TEXTUREFACTOR, 0xffff0000);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TFACTOR);
    dev->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_BLENDTEXTUREALPHA);
    dev->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_CURRENT);
    dev->SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
    for (bool bound : {true, false}) {
        dev->SetTexture(1, bound ? texture : nullptr);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
        dev->BeginScene();
        dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
        dev->EndScene();
        // Red from the factor by the texel's alpha, blue from the vertices by the rest.
        EXPECT_TRUE(nearColor(dev.readBack()[5], bound ? 0xff4000bf : 0xffff0000)) << (bound ? "bound" : "unbound");
    }
    dev->SetTexture(1, nullptr);
    texture->Release();
}
