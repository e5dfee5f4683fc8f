// Invalid calls get D3D9's answer, D3DERR_INVALIDCALL, and change nothing.
#include "support/test_device.h"

TEST(Validation, NullOutPointers)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    EXPECT_EQ(dev->CreateVertexBuffer(16, 0, 0, D3DPOOL_DEFAULT, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateIndexBuffer(16, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetRenderState(D3DRS_LIGHTING, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetTransform(D3DTS_VIEW, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetTransform(D3DTS_VIEW, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetMaterial(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetMaterial(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetLight(0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetViewport(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetDeviceCaps(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetFVF(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetDirect3D(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, nullptr, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetRenderTargetData(nullptr, nullptr), D3DERR_INVALIDCALL);
    IDirect3DDevice9 *out = nullptr;
    D3DPRESENT_PARAMETERS pp = {};
    EXPECT_EQ(dev.d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, nullptr, &out),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev.d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev.d3d->CreateDevice(1, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &out),
              D3DERR_INVALIDCALL);
}

TEST(Validation, InvalidEnumsAreRefusedAndStateIsUnchanged)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    EXPECT_EQ(dev->SetRenderState(D3DRENDERSTATETYPE(0), 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetRenderState(D3DRENDERSTATETYPE(500), 1), D3DERR_INVALIDCALL);
    D3DMATRIX m = {};
    EXPECT_EQ(dev->SetTransform(D3DTRANSFORMSTATETYPE(1), &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetTransform(D3DTRANSFORMSTATETYPE(512), &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetTextureStageState(0, D3DTEXTURESTAGESTATETYPE(12), 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetSamplerState(0, D3DSAMPLERSTATETYPE(14), 1), D3DERR_INVALIDCALL);
    IDirect3DVertexBuffer9 *vb = nullptr;
    EXPECT_EQ(dev->CreateVertexBuffer(16, 0, 0, D3DPOOL(7), &vb, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateVertexBuffer(0, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateVertexBuffer(16, 0, D3DFVF_RESERVED0, D3DPOOL_DEFAULT, &vb, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(vb, nullptr);
    IDirect3DSurface9 *s = nullptr;
    EXPECT_EQ(dev->CreateOffscreenPlainSurface(8, 8, D3DFORMAT(12345), D3DPOOL_SYSTEMMEM, &s, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateRenderTarget(0, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, TRUE, &s, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(s, nullptr);
}

TEST(Validation, LightsAndViewports)
{
    TestDevice dev(64, 64);
    ASSERT_TRUE(dev);
    D3DLIGHT9 l = {};
    l.Type = D3DLIGHT_DIRECTIONAL; // zero direction
    EXPECT_EQ(dev->SetLight(3, &l), D3DERR_INVALIDCALL);
    D3DLIGHT9 got;
    EXPECT_EQ(dev->GetLight(3, &got), D3DERR_INVALIDCALL); // nothing half-applied
    l.Type = D3DLIGHT_POINT;
    l.Range = -1.0f;
    EXPECT_EQ(dev->SetLight(3, &l), D3DERR_INVALIDCALL);
    l.Range = 10.0f;
    EXPECT_EQ(dev->SetLight(0xFFFFFFFF, &l), D3D_OK); // any index is a light index
    ASSERT_EQ(dev->GetLight(0xFFFFFFFF, &got), D3D_OK);
    EXPECT_EQ(got.Range, 10.0f);

    D3DVIEWPORT9 vp = {0, 0, 0, 10, 0, 1};
    EXPECT_EQ(dev->SetViewport(&vp), D3DERR_INVALIDCALL); // zero width
    vp = {60, 0, 10, 10, 0, 1};
    EXPECT_EQ(dev->SetViewport(&vp), D3DERR_INVALIDCALL); // past the render target
    D3DVIEWPORT9 now;
    dev->GetViewport(&now);
    EXPECT_EQ(now.Width, 64u);
    vp = {8, 8, 16, 16, 0.25f, 0.75f};
    EXPECT_EQ(dev->SetViewport(&vp), D3D_OK);
}

TEST(Validation, DrawsWithoutWhatTheyNeed)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    TlVertex t[3] = {{0, 0, 0.5f, 1, ~0u}, {8, 0, 0.5f, 1, ~0u}, {0, 8, 0.5f, 1, ~0u}};
    // Outside BeginScene/EndScene.
    dev->SetFVF(kTlFvf);
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, sizeof(TlVertex)), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->BeginScene(), D3D_OK);
    EXPECT_EQ(dev->BeginScene(), D3DERR_INVALIDCALL);
    // No FVF.
    dev->SetFVF(0);
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, sizeof(TlVertex)), D3DERR_INVALIDCALL);
    dev->SetFVF(kTlFvf);
    // No stream.
    EXPECT_EQ(dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 3, 0, 1), D3DERR_INVALIDCALL);
    // Bad primitive type, null data, a stride smaller than the FVF.
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPRIMITIVETYPE(9), 1, t, sizeof(TlVertex)), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, nullptr, sizeof(TlVertex)), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, 8), D3DERR_INVALIDCALL);
    // A primitive count that reads past the vertex buffer.
    IDirect3DVertexBuffer9 *vb = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(3 * sizeof(TlVertex), 0, kTlFvf, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    dev->SetStreamSource(0, vb, 0, sizeof(TlVertex));
    EXPECT_EQ(dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 2), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->DrawPrimitive(D3DPT_TRIANGLELIST, 1, 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 0x7FFFFFFF), D3DERR_INVALIDCALL);
    dev->SetStreamSource(0, vb, 0, 8); // stride smaller than the FVF
    EXPECT_EQ(dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetStreamSource(0, vb, 2, sizeof(TlVertex)), D3DERR_INVALIDCALL); // unaligned offset
    vb->Release();
    ASSERT_EQ(dev->EndScene(), D3D_OK);
    EXPECT_EQ(dev->EndScene(), D3DERR_INVALIDCALL);
}

TEST(Validation, ClearArguments)
{
    TestDevice noDepth(16, 16, D3DFMT_UNKNOWN);
    ASSERT_TRUE(noDepth);
    EXPECT_EQ(noDepth->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(noDepth->Clear(1, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    TestDevice d16(16, 16, D3DFMT_D16);
    ASSERT_TRUE(d16);
    EXPECT_EQ(d16->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1.0f, 0), D3DERR_INVALIDCALL); // no stencil bits
    // Rectangles outside the target are cut away, not written out of bounds.
    D3DRECT r[2] = {{-100, -100, 4, 4}, {10, 10, 1000, 1000}};
    ASSERT_EQ(d16->Clear(2, r, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0), D3D_OK);
    const std::vector<uint32_t> px = d16.readBack();
    EXPECT_EQ(px[0], 0xffffffffu);
    EXPECT_EQ(px[15 * 16 + 15], 0xffffffffu);
    EXPECT_EQ(px[5 * 16 + 5], 0xff000000u);
}

TEST(Validation, SurfacesLockOnceAndReadbackNeedsMatchingSurfaces)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *sys = nullptr, *small = nullptr, *bb = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &sys, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &small, nullptr), D3D_OK);
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(sys->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(lr.Pitch, 64);
    EXPECT_EQ(sys->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL); // already locked
    EXPECT_EQ(dev->GetRenderTargetData(bb, sys), D3DERR_INVALIDCALL); // locked destination
    EXPECT_EQ(sys->UnlockRect(), D3D_OK);
    EXPECT_EQ(sys->UnlockRect(), D3DERR_INVALIDCALL); // not locked
    RECT outside = {8, 8, 20, 20};
    EXPECT_EQ(sys->LockRect(&lr, &outside, 0), D3DERR_INVALIDCALL);
    RECT inside = {4, 2, 8, 6};
    ASSERT_EQ(sys->LockRect(&lr, &inside, 0), D3D_OK);
    sys->UnlockRect();
    EXPECT_EQ(dev->GetRenderTargetData(bb, small), D3DERR_INVALIDCALL); // size mismatch
    EXPECT_EQ(dev->GetRenderTargetData(sys, bb), D3DERR_INVALIDCALL);   // not a render target
    EXPECT_EQ(dev->GetRenderTargetData(bb, sys), D3D_OK);
    // The back buffer is not lockable without D3DPRESENTFLAG_LOCKABLE_BACKBUFFER.
    EXPECT_EQ(bb->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL);
    sys->Release();
    small->Release();
    bb->Release();
}

TEST(Validation, UnimplementedEntryPointsFailLoudlyNotSilently)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *tex = reinterpret_cast<IDirect3DTexture9 *>(1);
    EXPECT_EQ(dev->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(tex, nullptr);
    IDirect3DStateBlock9 *sb = nullptr;
    EXPECT_EQ(dev->CreateStateBlock(D3DSBT_ALL, &sb), D3DERR_INVALIDCALL);
    // Unbinding is fine: fixed-function programs reset these.
    EXPECT_EQ(dev->SetTexture(0, nullptr), D3D_OK);
    EXPECT_EQ(dev->SetVertexShader(nullptr), D3D_OK);
    EXPECT_EQ(dev->SetPixelShader(nullptr), D3D_OK);
}
