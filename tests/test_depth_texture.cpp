// Depth-stencil textures: a level drawn into as the depth buffer, then sampled as a shadow
// map (each texel 1 where the coordinates' third component is at most its depth, 0 where
// not, before filtering: what Windows' drivers give fixed function); the copy follows later
// draws and clears; the texture outlives its use as the depth buffer; and what D3D9 refuses.
#include "support/test_device.h"

namespace {

IDirect3DSurface9 *levelOf(IDirect3DTexture9 *t)
{
    IDirect3DSurface9 *s = nullptr;
    EXPECT_EQ(t->GetSurfaceLevel(0, &s), D3D_OK);
    return s;
}

// Into `depth` (as the depth buffer, colour writes off): cleared to 1, then a rectangle of
// depth `z` over columns [x0, x1) of every row.
void drawDepth(TestDevice &dev, IDirect3DSurface9 *depth, float x0, float x1, float z)
{
    IDirect3DSurface9 *old = nullptr;
    dev->GetDepthStencilSurface(&old);
    ASSERT_EQ(dev->SetDepthStencilSurface(depth), D3D_OK);
    dev->SetRenderState(D3DRS_ZENABLE, TRUE);
    dev->SetRenderState(D3DRS_COLORWRITEENABLE, 0);
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    const float h = float(dev.height);
    const TlVertex quad[4] = {{x0, 0, z, 1, 0xffffffff}, {x1, 0, z, 1, 0xffffffff}, {x0, h, z, 1, 0xffffffff},
                              {x1, h, z, 1, 0xffffffff}};
    dev->BeginScene();
    EXPECT_EQ(dev.drawTl(D3DPT_TRIANGLESTRIP, 2, quad), D3D_OK);
    dev->EndScene();
    dev->SetRenderState(D3DRS_COLORWRITEENABLE, 0xf);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetDepthStencilSurface(old);
    if (old) old->Release();
}

} // namespace

TEST(DepthTexture, DrawnAsTheDepthBufferThenSampledAsAShadowMap)
{
    for (D3DFORMAT format : {D3DFMT_D24S8, D3DFMT_D24X8, D3DFMT_D16}) {
        SCOPED_TRACE(format);
        TestDevice dev(16, 16, D3DFMT_D24S8);
        ASSERT_TRUE(dev);
        IDirect3DTexture9 *shadow = nullptr;
        ASSERT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL, format, D3DPOOL_DEFAULT, &shadow, nullptr), D3D_OK);
        IDirect3DSurface9 *level = levelOf(shadow);
        D3DSURFACE_DESC desc;
        level->GetDesc(&desc);
        EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_DEPTHSTENCIL));
        EXPECT_EQ(desc.Format, format);
        drawDepth(dev, level, 0, 8, 0.25f); // the left half at 0.25, the right at 1

        showTextureOnly(dev);
        dev->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
        dev->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP);
        dev->SetTexture(0, shadow);
        // Point-sampled: 1 (white) where the reference is at most the depth, in every channel.
        EXPECT_EQ(sampleUvw(dev, 0.25f, 0.5f, 0.5f), 0xff000000u); // 0.5 > 0.25: in shadow
        EXPECT_EQ(sampleUvw(dev, 0.75f, 0.5f, 0.5f), 0xffffffffu); // 0.5 <= 1
        EXPECT_EQ(sampleUvw(dev, 0.25f, 0.5f, 0.2f), 0xffffffffu); // 0.2 <= 0.25
        // The reference clamped to [0, 1], NaN as 0: lit whatever the depth.
        EXPECT_EQ(sampleUvw(dev, 0.75f, 0.5f, 2.0f), 0xffffffffu);
        EXPECT_EQ(sampleUvw(dev, 0.25f, 0.5f, -1.0f), 0xffffffffu);
        EXPECT_EQ(sampleUvw(dev, 0.25f, 0.5f, std::nanf("")), 0xffffffffu);
        // The alpha is the comparison too.
        dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE);
        EXPECT_EQ(sampleUvw(dev, 0.25f, 0.5f, 0.5f), 0xff000000u);
        EXPECT_EQ(sampleUvw(dev, 0.75f, 0.5f, 0.5f), 0xffffffffu);
        dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);

        // Linear: the four texels compared, then weighted (percentage-closer filtering). At
        // the boundary between columns 7 and 8, half of them pass.
        dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        dev->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
        EXPECT_TRUE(nearColor(sampleUvw(dev, 0.5f, 0.5f, 0.5f), 0x808080, 1));
        EXPECT_TRUE(nearColor(sampleUvw(dev, 0.5f - 0.25f / 16, 0.5f, 0.5f), 0x404040, 1)); // a quarter passes
        dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
        dev->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT);

        // Drawn into again: the next draw samples the new depths (all at 0.75 now).
        drawDepth(dev, level, 0, 16, 0.75f);
        EXPECT_EQ(sampleUvw(dev, 0.25f, 0.5f, 0.5f), 0xffffffffu);
        EXPECT_EQ(sampleUvw(dev, 0.75f, 0.5f, 0.8f), 0xff000000u);
        // A clear of the depth is a write too.
        IDirect3DSurface9 *old = nullptr;
        dev->GetDepthStencilSurface(&old);
        dev->SetDepthStencilSurface(level);
        dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 0.1f, 0);
        dev->SetDepthStencilSurface(old);
        old->Release();
        EXPECT_EQ(sampleUvw(dev, 0.75f, 0.5f, 0.5f), 0xff000000u);
        dev->SetTexture(0, nullptr);
        level->Release();
        EXPECT_EQ(shadow->Release(), 0u);
    }
}

// Through the texture matrix with D3DTTFF_PROJECTED: the reference is z / w, the way
// programs project a scene into their light's view.
TEST(DepthTexture, ProjectedCoordinatesDivideTheReference)
{
    TestDevice dev(16, 16, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *shadow = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, D3DPOOL_DEFAULT, &shadow, nullptr), D3D_OK);
    IDirect3DSurface9 *level = levelOf(shadow);
    drawDepth(dev, level, 0, 16, 0.5f);
    showTextureOnly(dev);
    dev->SetTexture(0, shadow);
    // Camera-space positions (the identity view) through the identity: (x, y, z, 1)...
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
    // ...with w scaled to 0.5: the reference is 2 z (every texel's depth is 0.5).
    D3DMATRIX m = {};
    m._11 = m._22 = m._33 = 1.0f;
    m._44 = 0.5f;
    dev->SetTransform(D3DTS_TEXTURE0, &m);
    struct V {
        float x, y, z;
    };
    auto drawAt = [&](float z) {
        const V quad[4] = {{-1, 1, z}, {1, 1, z}, {-1, -1, z}, {1, -1, z}};
        dev->SetFVF(D3DFVF_XYZ);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(V)), D3D_OK);
        dev->EndScene();
        return dev.readBack()[8 * 16 + 8] | 0xff000000u;
    };
    EXPECT_EQ(drawAt(0.2f), 0xffffffffu); // 0.4 <= 0.5
    EXPECT_EQ(drawAt(0.3f), 0xff000000u); // 0.6 > 0.5
    // Without the divide, the reference is z itself.
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3);
    EXPECT_EQ(drawAt(0.3f), 0xffffffffu);
    dev->SetTexture(0, nullptr);
    level->Release();
    shadow->Release();
}

TEST(DepthTexture, TheTextureOutlivesItsUseAsTheDepthBuffer)
{
    TestDevice dev(16, 16, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *old = nullptr;
    dev->GetDepthStencilSurface(&old);
    IDirect3DTexture9 *shadow = nullptr;
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, D3DPOOL_DEFAULT, &shadow, nullptr), D3D_OK);
    IDirect3DSurface9 *level = levelOf(shadow);
    ASSERT_EQ(dev->SetDepthStencilSurface(level), D3D_OK);
    level->Release();
    EXPECT_EQ(shadow->Release(), 0u); // the device keeps it while it is the depth buffer
    dev->SetRenderState(D3DRS_ZENABLE, TRUE);
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER | D3DCLEAR_TARGET, 0, 0.5f, 0);
    const TlVertex near[3] = {{0, 0, 0.25f, 1, 0xff00ff00}, {16, 0, 0.25f, 1, 0xff00ff00}, {0, 16, 0.25f, 1, 0xff00ff00}};
    const TlVertex far[3] = {{0, 0, 0.75f, 1, 0xffff0000}, {16, 0, 0.75f, 1, 0xffff0000}, {0, 16, 0.75f, 1, 0xffff0000}};
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->BeginScene();
    EXPECT_EQ(dev.drawTl(D3DPT_TRIANGLELIST, 1, near), D3D_OK);
    EXPECT_EQ(dev.drawTl(D3DPT_TRIANGLELIST, 1, far), D3D_OK); // behind: depth-tested away
    dev->EndScene();
    EXPECT_EQ(dev.readBack()[2 * 16 + 2] & 0xffffff, 0x00ff00u);
    dev->SetDepthStencilSurface(old); // the texture goes now
    old->Release();
}

TEST(DepthTexture, WhatD3D9Refuses)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3D9 *d3d = dev.d3d;
    EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_DEPTHSTENCIL, D3DRTYPE_TEXTURE,
                                     D3DFMT_D24S8),
              D3D_OK);
    EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_DEPTHSTENCIL, D3DRTYPE_CUBETEXTURE,
                                     D3DFMT_D24S8),
              D3DERR_NOTAVAILABLE);
    EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_DEPTHSTENCIL, D3DRTYPE_TEXTURE,
                                     D3DFMT_A8R8G8B8),
              D3DERR_NOTAVAILABLE);
    IDirect3DTexture9 *t = nullptr;
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, D3DPOOL_MANAGED, &t, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL | D3DUSAGE_RENDERTARGET, D3DFMT_D24S8,
                                 D3DPOOL_DEFAULT, &t, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL | D3DUSAGE_AUTOGENMIPMAP, D3DFMT_D24S8,
                                 D3DPOOL_DEFAULT, &t, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(t, nullptr);
    IDirect3DCubeTexture9 *cube = nullptr;
    EXPECT_EQ(dev->CreateCubeTexture(16, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, D3DPOOL_DEFAULT, &cube, nullptr),
              D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->CreateTexture(16, 16, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, D3DPOOL_DEFAULT, &t, nullptr), D3D_OK);
    D3DLOCKED_RECT lr;
    EXPECT_EQ(t->LockRect(0, &lr, nullptr, 0), D3DERR_INVALIDCALL); // not lockable
    IDirect3DSurface9 *level = levelOf(t), *back = nullptr;
    EXPECT_EQ(level->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL);
    dev->GetRenderTarget(0, &back);
    EXPECT_EQ(dev->SetRenderTarget(0, level), D3DERR_INVALIDCALL); // a depth buffer, not a render target
    EXPECT_EQ(dev->ColorFill(level, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->StretchRect(back, nullptr, level, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    back->Release();
    level->Release();
    t->Release();
}
