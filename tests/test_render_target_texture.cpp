// Render-target textures: a level drawn into with SetRenderTarget, then sampled (copied to
// the texture by the backend: image to image on Vulkan, no readback); the copy follows every
// later draw, clear and StretchRect; X8R8G8B8 samples an alpha of 1; the texture outlives
// its level's use as the render target; and what D3D9 refuses.
#include "support/test_device.h"

namespace {

IDirect3DSurface9 *levelOf(IDirect3DTexture9 *t)
{
    IDirect3DSurface9 *s = nullptr;
    EXPECT_EQ(t->GetSurfaceLevel(0, &s), D3D_OK);
    return s;
}

// The back buffer (16 x 16) covered by a quad sampling `texture` point by point.
std::vector<uint32_t> drawTextured(TestDevice &dev, IDirect3DTexture9 *texture)
{
    struct V {
        float x, y, z, rhw, u, v;
    } quad[4] = {{-0.5f, -0.5f, 0.5f, 1, 0, 0}, {15.5f, -0.5f, 0.5f, 1, 1, 0}, {-0.5f, 15.5f, 0.5f, 1, 0, 1},
                 {15.5f, 15.5f, 0.5f, 1, 1, 1}};
    dev->SetTexture(0, texture);
    dev->SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
    dev->BeginScene();
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(V)), D3D_OK);
    dev->EndScene();
    dev->SetTexture(0, nullptr);
    return dev.readBack();
}

} // namespace

TEST(RenderTargetTexture, DrawnIntoThenSampled)
{
    TestDevice dev(16, 16, D3DFMT_D24S8, D3DFMT_A8R8G8B8); // the texture's format: StretchRect between them
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    IDirect3DTexture9 *rt = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &rt, nullptr), D3D_OK);
    IDirect3DSurface9 *level = levelOf(rt), *back = nullptr;
    dev->GetRenderTarget(0, &back);
    D3DSURFACE_DESC desc;
    level->GetDesc(&desc);
    EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_RENDERTARGET));

    // Into the texture: red, with a green triangle over its top-left half.
    ASSERT_EQ(dev->SetRenderTarget(0, level), D3D_OK);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0);
    const TlVertex tri[3] = {{0, 0, 0.5f, 1, 0xff00ff00}, {16, 0, 0.5f, 1, 0xff00ff00}, {0, 16, 0.5f, 1, 0xff00ff00}};
    dev->BeginScene();
    dev.drawTl(D3DPT_TRIANGLELIST, 1, tri);
    dev->EndScene();
    ASSERT_EQ(dev->SetRenderTarget(0, back), D3D_OK);
    std::vector<uint32_t> px = drawTextured(dev, rt);
    EXPECT_EQ(px[2 * 16 + 2] & 0xffffff, 0x00ff00u);
    EXPECT_EQ(px[13 * 16 + 13] & 0xffffff, 0xff0000u);

    // Drawn into again (a clear): the next draw samples the new pixels.
    dev->SetRenderTarget(0, level);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
    dev->SetRenderTarget(0, back);
    px = drawTextured(dev, rt);
    EXPECT_EQ(px[2 * 16 + 2] & 0xffffff, 0x0000ffu);
    // StretchRect into the level is a write too.
    dev->ColorFill(back, nullptr, 0xffffff00);
    ASSERT_EQ(dev->StretchRect(back, nullptr, level, nullptr, D3DTEXF_NONE), D3D_OK);
    px = drawTextured(dev, rt);
    EXPECT_EQ(px[8 * 16 + 8] & 0xffffff, 0xffff00u);
    // And the level reads back.
    IDirect3DSurface9 *copy = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &copy, nullptr), D3D_OK);
    EXPECT_EQ(dev->GetRenderTargetData(level, copy), D3D_OK);
    D3DLOCKED_RECT lr;
    copy->LockRect(&lr, nullptr, D3DLOCK_READONLY);
    EXPECT_EQ(*static_cast<uint32_t *>(lr.pBits) & 0xffffff, 0xffff00u);
    copy->UnlockRect();
    copy->Release();
    level->Release();
    back->Release();
    rt->Release();
}

TEST(RenderTargetTexture, X8SamplesOpaqueAndTheTextureOutlivesItsUse)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    IDirect3DTexture9 *rt = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &rt, nullptr), D3D_OK);
    IDirect3DSurface9 *level = levelOf(rt), *back = nullptr;
    dev->GetRenderTarget(0, &back);
    dev->SetRenderTarget(0, level);
    // Released while it is the render target: the device keeps it, and draws go on.
    level->Release();
    EXPECT_EQ(rt->Release(), 0u);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0x00204060, 1.0f, 0); // an alpha of 0 given
    const TlVertex tri[3] = {{0, 0, 0.5f, 1, 0x00ffffff}, {16, 0, 0.5f, 1, 0x00ffffff}, {0, 16, 0.5f, 1, 0x00ffffff}};
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->BeginScene();
    EXPECT_EQ(dev.drawTl(D3DPT_TRIANGLELIST, 1, tri), D3D_OK);
    dev->EndScene();
    dev->SetRenderTarget(0, back); // the texture goes now

    IDirect3DTexture9 *opaque = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &opaque, nullptr),
              D3D_OK);
    IDirect3DSurface9 *l = levelOf(opaque);
    dev->SetRenderTarget(0, l);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0x00000000, 1.0f, 0);
    dev->SetRenderTarget(0, back);
    // The texture's alpha, replicated into the colour: white where X8 reads as opaque.
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE);
    const std::vector<uint32_t> px = drawTextured(dev, opaque);
    EXPECT_EQ(px[5 * 16 + 5] & 0xffffff, 0xffffffu);
    l->Release();
    opaque->Release();
    back->Release();
}

TEST(RenderTargetTexture, WhatD3D9Refuses)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = nullptr;
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_DXT1, D3DPOOL_DEFAULT, &t, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 2, D3DUSAGE_RENDERTARGET | D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8,
                                 D3DPOOL_DEFAULT, &t, nullptr),
              D3DERR_INVALIDCALL); // AUTOGENMIPMAP: one level the application sees
    EXPECT_EQ(dev->CreateTexture(16, 16, 6, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr),
              D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->CreateTexture(16, 16, 0, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr), D3D_OK);
    EXPECT_EQ(t->GetLevelCount(), 5u);
    D3DLOCKED_RECT lr;
    EXPECT_EQ(t->LockRect(0, &lr, nullptr, 0), D3DERR_INVALIDCALL); // not lockable, as D3D9's default pool
    IDirect3DSurface9 *level3 = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(3, &level3), D3D_OK); // every level is a render target (2 x 2)
    EXPECT_EQ(dev->SetRenderTarget(0, level3), D3D_OK);
    D3DVIEWPORT9 vp;
    dev->GetViewport(&vp);
    EXPECT_EQ(vp.Width, 2u);
    IDirect3DSurface9 *back = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    dev->SetRenderTarget(0, back);
    back->Release();
    level3->Release();
    t->Release();
}

// UpdateSurface into a default-pool texture's level (the way programs fill textures they
// cannot lock): the rectangle lands at the point, and the next draw samples it.
TEST(RenderTargetTexture, UpdateSurfaceIntoATextureLevel)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    IDirect3DTexture9 *texture = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &texture, nullptr), D3D_OK);
    IDirect3DSurface9 *source = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &source, nullptr), D3D_OK);
    D3DLOCKED_RECT lr;
    source->LockRect(&lr, nullptr, 0);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch)[x] = 0xff00ff00;
    source->UnlockRect();
    IDirect3DSurface9 *level = levelOf(texture);
    const RECT part = {0, 0, 4, 4};
    const POINT at = {8, 8};
    ASSERT_EQ(dev->UpdateSurface(source, &part, level, &at), D3D_OK);
    const std::vector<uint32_t> px = drawTextured(dev, texture);
    EXPECT_EQ(px[9 * 16 + 9] & 0xffffff, 0x00ff00u);
    EXPECT_EQ(px[2 * 16 + 2] & 0xffffff, 0x000000u); // the texture's first contents: zero
    EXPECT_EQ(px[13 * 16 + 13] & 0xffffff, 0x000000u);
    // Past the level's edge: refused.
    const POINT outside = {14, 14};
    EXPECT_EQ(dev->UpdateSurface(source, &part, level, &outside), D3DERR_INVALIDCALL);
    level->Release();
    source->Release();
    texture->Release();
}

// UpdateSurface of compressed levels (whole 4x4 blocks, copied as they are), and out of a
// system-memory texture's level into a render target.
TEST(RenderTargetTexture, UpdateSurfaceOfCompressedLevelsAndIntoSurfaces)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    IDirect3DTexture9 *staging = nullptr, *texture = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM, &staging, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_DXT1, D3DPOOL_DEFAULT, &texture, nullptr), D3D_OK);
    // Every block of the staging texture a solid colour: color0 = color1, indices 0.
    D3DLOCKED_RECT lr;
    ASSERT_EQ(staging->LockRect(0, &lr, nullptr, 0), D3D_OK);
    for (int by = 0; by < 4; ++by)
        for (int bx = 0; bx < 4; ++bx) {
            uint8_t *block = static_cast<uint8_t *>(lr.pBits) + by * lr.Pitch + bx * 8;
            const uint16_t c = bx == 1 && by == 2 ? 0xF800 : 0x07E0; // block (1, 2) red, the rest green
            std::memcpy(block, &c, 2);
            std::memcpy(block + 2, &c, 2);
            std::memset(block + 4, 0, 4);
        }
    staging->UnlockRect(0);
    IDirect3DSurface9 *from = levelOf(staging), *to = levelOf(texture);
    const RECT blocks = {4, 8, 8, 12}; // block (1, 2)
    const POINT corner = {0, 0};
    ASSERT_EQ(dev->UpdateSurface(from, &blocks, to, &corner), D3D_OK);
    std::vector<uint32_t> px = drawTextured(dev, texture);
    EXPECT_EQ(px[1 * 16 + 1] & 0xffffff, 0xff0000u); // the red block, at the corner
    EXPECT_EQ(px[1 * 16 + 6] & 0xffffff, 0x000000u); // the rest as it was: zero blocks
    const RECT unaligned = {2, 0, 6, 4};
    EXPECT_EQ(dev->UpdateSurface(from, &unaligned, to, &corner), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->UpdateSurface(from, nullptr, to, nullptr), D3D_OK);
    px = drawTextured(dev, texture);
    EXPECT_EQ(px[9 * 16 + 5] & 0xffffff, 0xff0000u);
    EXPECT_EQ(px[1 * 16 + 1] & 0xffffff, 0x00ff00u);
    from->Release();
    to->Release();

    // An uncompressed system-memory texture's level into a render target.
    IDirect3DTexture9 *plain = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &plain, nullptr), D3D_OK);
    plain->LockRect(0, &lr, nullptr, 0);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch)[x] = 0xff2040c0;
    plain->UnlockRect(0);
    IDirect3DSurface9 *level = levelOf(plain), *back = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
    const RECT part = {0, 0, 4, 4};
    const POINT at = {10, 10};
    ASSERT_EQ(dev->UpdateSurface(level, &part, back, &at), D3D_OK);
    px = dev.readBack();
    EXPECT_EQ(px[11 * 16 + 11] & 0xffffff, 0x2040c0u);
    EXPECT_EQ(px[9 * 16 + 9] & 0xffffff, 0x000000u);
    level->Release();
    back->Release();
    plain->Release();
    staging->Release();
    texture->Release();
}

// Offscreen plain surfaces of formats no backend surface holds (DXT1 here; L8 and
// A4R4G4B4 too): lockable in every pool by whole 4x4 blocks, copied by UpdateSurface out of
// system memory into a default-pool surface and into a compressed texture's level, refused
// by what needs a backend's surface (test_surface_copies.cpp fills and copies them).
TEST(RenderTargetTexture, CompressedPlainSurfacesLockAndUpdate)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_SURFACE, D3DFMT_DXT1), D3D_OK);
    IDirect3DSurface9 *staging = nullptr, *plain = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(10, 8, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM, &staging, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(10, 8, D3DFMT_DXT1, D3DPOOL_DEFAULT, &plain, nullptr), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(staging->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(lr.Pitch, 3 * 8); // three blocks across 10 pixels
    for (int i = 0; i < 6; ++i) std::memset(static_cast<uint8_t *>(lr.pBits) + (i / 3) * lr.Pitch + (i % 3) * 8, 0x10 + i, 8);
    staging->UnlockRect();
    const RECT unaligned = {2, 0, 6, 4}, edge = {8, 4, 10, 8};
    EXPECT_EQ(staging->LockRect(&lr, &unaligned, 0), D3DERR_INVALIDCALL);
    ASSERT_EQ(staging->LockRect(&lr, &edge, D3DLOCK_READONLY), D3D_OK); // the last block, ending at the edge
    EXPECT_EQ(static_cast<uint8_t *>(lr.pBits)[0], 0x15);
    staging->UnlockRect();

    const RECT second = {4, 0, 8, 4};
    const POINT origin = {0, 4};
    ASSERT_EQ(dev->UpdateSurface(staging, nullptr, plain, nullptr), D3D_OK);
    ASSERT_EQ(dev->UpdateSurface(staging, &second, plain, &origin), D3D_OK); // block (1, 0) to (0, 1)
    EXPECT_EQ(dev->UpdateSurface(staging, &unaligned, plain, nullptr), D3DERR_INVALIDCALL);
    const POINT off = {2, 0};
    EXPECT_EQ(dev->UpdateSurface(staging, &second, plain, &off), D3DERR_INVALIDCALL); // not on a block
    ASSERT_EQ(plain->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK); // plain surfaces lock in every pool
    const uint8_t *b = static_cast<uint8_t *>(lr.pBits);
    EXPECT_EQ(b[0], 0x10);
    EXPECT_EQ(b[2 * 8], 0x12);
    EXPECT_EQ(b[lr.Pitch], 0x11); // the copied block
    EXPECT_EQ(b[lr.Pitch + 8], 0x14);
    plain->UnlockRect();

    // Into a compressed texture's level: the blocks arrive as they are.
    IDirect3DTexture9 *texture = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM, &texture, nullptr), D3D_OK);
    IDirect3DSurface9 *level = levelOf(texture);
    const POINT at = {8, 8};
    ASSERT_EQ(dev->UpdateSurface(staging, &second, level, &at), D3DERR_INVALIDCALL); // (system memory: no)
    texture->Release();
    level->Release();
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_DXT1, D3DPOOL_DEFAULT, &texture, nullptr), D3D_OK);
    level = levelOf(texture);
    ASSERT_EQ(dev->UpdateSurface(staging, &second, level, &at), D3D_OK);
    D3DSURFACE_DESC desc;
    level->GetDesc(&desc);
    EXPECT_EQ(desc.Format, D3DFMT_DXT1);

    // What needs a backend's surface refuses them.
    IDirect3DSurface9 *back = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    EXPECT_EQ(dev->StretchRect(plain, nullptr, back, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL); // formats differ
    EXPECT_EQ(dev->SetRenderTarget(0, plain), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->UpdateSurface(staging, nullptr, back, nullptr), D3DERR_INVALIDCALL); // formats differ
    for (D3DFORMAT format : {D3DFMT_L8, D3DFMT_A4R4G4B4}) {
        IDirect3DSurface9 *other = nullptr;
        EXPECT_EQ(dev->CreateOffscreenPlainSurface(4, 4, format, D3DPOOL_SCRATCH, &other, nullptr), D3D_OK);
        if (other) other->Release();
    }
    back->Release();
    level->Release();
    texture->Release();
    plain->Release();
    staging->Release();
}

TEST(RenderTargetTexture, AutoGenMipMapFollowsTheRenderedLevel)
{
    // The top level drawn into, the texture sampled through its smallest levels: they are
    // the rendered picture averaged down (a half red, half blue picture gives purple).
    TestDevice dev(16, 16, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    IDirect3DTexture9 *rt = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 0, D3DUSAGE_RENDERTARGET | D3DUSAGE_AUTOGENMIPMAP, D3DFMT_X8R8G8B8,
                                 D3DPOOL_DEFAULT, &rt, nullptr),
              D3D_OK);
    EXPECT_EQ(rt->GetLevelCount(), 1u);
    IDirect3DSurface9 *level = levelOf(rt), *back = nullptr, *none = nullptr;
    EXPECT_EQ(rt->GetSurfaceLevel(1, &none), D3DERR_INVALIDCALL);
    dev->GetRenderTarget(0, &back);
    ASSERT_EQ(dev->SetRenderTarget(0, level), D3D_OK);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0);
    const D3DRECT right = {8, 0, 16, 16};
    dev->Clear(1, &right, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
    dev->SetRenderTarget(0, back);
    dev->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
    dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 4); // the 1 x 1 level
    std::vector<uint32_t> px = drawTextured(dev, rt);
    EXPECT_TRUE(nearColor(px[8 * 16 + 8], 0xff800080, 1));
    dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 1); // 8 x 8: still half and half
    px = drawTextured(dev, rt);
    EXPECT_TRUE(nearColor(px[8 * 16 + 2], 0xffff0000, 0));
    EXPECT_TRUE(nearColor(px[8 * 16 + 13], 0xff0000ff, 0));
    // Drawn into again: the sublevels follow.
    dev->SetRenderTarget(0, level);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0);
    dev->SetRenderTarget(0, back);
    dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 4);
    px = drawTextured(dev, rt);
    EXPECT_TRUE(nearColor(px[8 * 16 + 8], 0xff00ff00, 0));
    level->Release();
    back->Release();
    rt->Release();
}
