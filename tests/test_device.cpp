// The device as an object: creation, reference counting as D3D9 reports it, readback,
// queries, caps, capture and statistics.
#include "support/test_device.h"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include <unistd.h>

namespace {
ULONG refcount(IUnknown *o)
{
    o->AddRef();
    return o->Release();
}
} // namespace

TEST(Device, CreateDeviceHeadlessAndFillsThePresentParameters)
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    EXPECT_EQ(Direct3DCreate9(31), nullptr); // another SDK version
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = 32;
    pp.BackBufferHeight = 16;
    IDirect3DDevice9 *dev = nullptr;
    ASSERT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev), D3D_OK);
    EXPECT_EQ(pp.BackBufferFormat, D3DFMT_X8R8G8B8); // UNKNOWN became the display format
    EXPECT_EQ(pp.BackBufferCount, 1u);
    IDirect3DSurface9 *bb = nullptr;
    ASSERT_EQ(dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    D3DSURFACE_DESC desc;
    bb->GetDesc(&desc);
    EXPECT_EQ(desc.Width, 32u);
    EXPECT_EQ(desc.Height, 16u);
    bb->Release();
    // No window and no size: nothing to take the size from.
    IDirect3DDevice9 *dev2 = nullptr;
    D3DPRESENT_PARAMETERS none = {};
    none.Windowed = TRUE;
    none.SwapEffect = D3DSWAPEFFECT_DISCARD;
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &none, &dev2),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev2, nullptr);
    EXPECT_EQ(dev->Release(), 0u);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Device, UnknownBackendFailsCreateDevice)
{
    ScopedEnv env("D3D9EMU_BACKEND", "no-such-backend");
    TestDevice dev;
    EXPECT_FALSE(dev);
}

TEST(Device, ReferenceCountsAsD3D9ReportsThem)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DDevice9 *d = dev.device;
    const ULONG base = refcount(d);
    EXPECT_EQ(base, 1u);
    EXPECT_EQ(refcount(dev.d3d), 2u); // the device holds its IDirect3D9

    // A resource holds a reference to the device.
    IDirect3DVertexBuffer9 *vb = nullptr;
    ASSERT_EQ(d->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &vb, nullptr), D3D_OK);
    EXPECT_EQ(refcount(d), base + 1);
    EXPECT_EQ(refcount(vb), 1u);

    // Binding keeps the buffer alive without changing the count the application sees.
    ASSERT_EQ(d->SetStreamSource(0, vb, 0, 12), D3D_OK);
    EXPECT_EQ(refcount(vb), 1u);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(refcount(d), base);
    IDirect3DVertexBuffer9 *got = nullptr;
    UINT offset, stride;
    ASSERT_EQ(d->GetStreamSource(0, &got, &offset, &stride), D3D_OK);
    EXPECT_EQ(got, vb); // still alive through the binding
    EXPECT_EQ(refcount(got), 1u); // GetStreamSource added the reference we now hold
    EXPECT_EQ(stride, 12u);
    got->Release();
    d->SetStreamSource(0, nullptr, 0, 0); // now it goes

    // GetBackBuffer adds a reference to the surface and, through it, to the device.
    IDirect3DSurface9 *bb = nullptr;
    ASSERT_EQ(d->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    EXPECT_EQ(refcount(bb), 1u);
    EXPECT_EQ(refcount(d), base + 1);
    IDirect3DSurface9 *rt = nullptr;
    ASSERT_EQ(d->GetRenderTarget(0, &rt), D3D_OK);
    EXPECT_EQ(rt, bb);
    EXPECT_EQ(refcount(bb), 2u);
    rt->Release();
    bb->Release();
    EXPECT_EQ(refcount(d), base);

    // QueryInterface and GetDevice.
    IDirect3DDevice9 *same = nullptr;
    ASSERT_EQ(d->QueryInterface(IID_IDirect3DDevice9, (void **)&same), S_OK);
    EXPECT_EQ(same, d);
    same->Release();
    void *nothing = nullptr;
    EXPECT_EQ(d->QueryInterface(IID_IDirect3DTexture9, &nothing), E_NOINTERFACE);
    IDirect3D9 *parent = nullptr;
    ASSERT_EQ(d->GetDirect3D(&parent), D3D_OK);
    EXPECT_EQ(parent, dev.d3d);
    parent->Release();
}

TEST(Device, ReleasingTheDeviceFreesBoundResources)
{
    // Buffers released by the application but still bound die with the device.
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    dev->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr);
    dev->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib, nullptr);
    dev->SetStreamSource(0, vb, 0, 16);
    dev->SetIndices(ib);
    vb->Release();
    ib->Release();
    EXPECT_EQ(dev->Release(), 0u); // run under ASan/valgrind: nothing leaks
    dev.device = nullptr;
}

TEST(Device, ReadbackThroughGetRenderTargetData)
{
    TestDevice dev(8, 4);
    ASSERT_TRUE(dev);
    ASSERT_EQ(dev->Clear(0, nullptr, D3DCLEAR_TARGET, D3DCOLOR_XRGB(10, 20, 30), 1.0f, 0), D3D_OK);
    const std::vector<uint32_t> px = dev.readBack();
    ASSERT_EQ(px.size(), 32u);
    for (uint32_t p : px) EXPECT_EQ(p, 0xff0a141eu);
    // Clear with rectangles touches only them.
    D3DRECT r = {2, 1, 4, 3};
    dev->Clear(1, &r, D3DCLEAR_TARGET, D3DCOLOR_XRGB(255, 0, 0), 1.0f, 0);
    const std::vector<uint32_t> px2 = dev.readBack();
    EXPECT_EQ(px2[1 * 8 + 2], 0xffff0000u);
    EXPECT_EQ(px2[2 * 8 + 3], 0xffff0000u);
    EXPECT_EQ(px2[0], 0xff0a141eu);
    EXPECT_EQ(px2[3 * 8 + 4], 0xff0a141eu);
}

TEST(Device, OcclusionAndEventQueries)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DQuery9 *occlusion = nullptr, *event = nullptr;
    EXPECT_EQ(dev->CreateQuery(D3DQUERYTYPE_OCCLUSION, nullptr), D3D_OK); // supported?
    EXPECT_EQ(dev->CreateQuery(D3DQUERYTYPE_VCACHE, nullptr), D3DERR_NOTAVAILABLE);
    ASSERT_EQ(dev->CreateQuery(D3DQUERYTYPE_OCCLUSION, &occlusion), D3D_OK);
    ASSERT_EQ(dev->CreateQuery(D3DQUERYTYPE_EVENT, &event), D3D_OK);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    ASSERT_EQ(occlusion->Issue(D3DISSUE_BEGIN), D3D_OK);
    DWORD samples = 0;
    EXPECT_EQ(occlusion->GetData(&samples, sizeof samples, D3DGETDATA_FLUSH), S_FALSE); // still open
    TlVertex q[4] = {{2, 2, 0.5f, 1, ~0u}, {6, 2, 0.5f, 1, ~0u}, {2, 7, 0.5f, 1, ~0u}, {6, 7, 0.5f, 1, ~0u}};
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q); // the same pixels again: equal depth passes LESSEQUAL
    ASSERT_EQ(occlusion->Issue(D3DISSUE_END), D3D_OK);
    dev->EndScene();
    ASSERT_EQ(occlusion->GetData(&samples, sizeof samples, D3DGETDATA_FLUSH), S_OK);
    EXPECT_EQ(samples, 2u * 4 * 5);
    EXPECT_EQ(occlusion->GetDataSize(), sizeof(DWORD));
    BOOL done = FALSE;
    EXPECT_EQ(event->GetData(&done, sizeof done, 0), S_OK); // never issued: nothing to wait for
    ASSERT_EQ(event->Issue(D3DISSUE_END), D3D_OK);
    // Polled with FLUSH as programs sync on it: S_FALSE until the work is done, then S_OK.
    HRESULT hr = S_FALSE;
    for (int i = 0; i < 100000 && hr == S_FALSE; ++i) hr = event->GetData(&done, sizeof done, D3DGETDATA_FLUSH);
    EXPECT_EQ(hr, S_OK);
    EXPECT_EQ(done, TRUE);
    EXPECT_EQ(event->GetData(nullptr, 0, 0), S_OK);
    EXPECT_EQ(event->GetData(nullptr, 4, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(event->Issue(D3DISSUE_BEGIN), D3DERR_INVALIDCALL);
    occlusion->Release();
    event->Release();
}

TEST(Device, CapsAreHonest)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    D3DCAPS9 caps;
    ASSERT_EQ(dev->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(caps.MaxActiveLights, 8u);
    EXPECT_EQ(caps.NumSimultaneousRTs, 1u);
    EXPECT_EQ(caps.VertexShaderVersion, DWORD(D3DVS_VERSION(0, 0))); // fixed function only
    EXPECT_TRUE(caps.VertexProcessingCaps & D3DVTXPCAPS_LOCALVIEWER);
    EXPECT_TRUE(caps.PrimitiveMiscCaps & D3DPMISCCAPS_CULLNONE);
    D3DCAPS9 fromD3d;
    ASSERT_EQ(dev.d3d->GetDeviceCaps(0, D3DDEVTYPE_HAL, &fromD3d), D3D_OK);
    EXPECT_EQ(std::memcmp(&caps, &fromD3d, sizeof caps), 0);
    EXPECT_EQ(dev.d3d->GetAdapterCount(), 1u);
    EXPECT_EQ(dev.d3d->CheckDeviceType(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DFMT_X8R8G8B8, TRUE), D3D_OK);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_DEPTHSTENCIL, D3DRTYPE_SURFACE,
                                         D3DFMT_D24S8),
              D3D_OK);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_TEXTURE, D3DFMT_DXT1), D3D_OK);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_RENDERTARGET, D3DRTYPE_TEXTURE,
                                         D3DFMT_A8R8G8B8),
              D3D_OK);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_RENDERTARGET | D3DUSAGE_AUTOGENMIPMAP,
                                         D3DRTYPE_TEXTURE, D3DFMT_A8R8G8B8),
              D3D_OK); // the sublevels follow the rendered level
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_RENDERTARGET, D3DRTYPE_TEXTURE,
                                         D3DFMT_DXT1),
              D3DERR_NOTAVAILABLE);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_CUBETEXTURE, D3DFMT_A8R8G8B8),
              D3D_OK);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_RENDERTARGET, D3DRTYPE_CUBETEXTURE,
                                         D3DFMT_A8R8G8B8),
              D3D_OK); // each face's levels are render targets
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_AUTOGENMIPMAP,
                                         D3DRTYPE_VOLUMETEXTURE, D3DFMT_A8R8G8B8),
              D3DERR_NOTAVAILABLE);
    EXPECT_TRUE(caps.TextureCaps & D3DPTEXTURECAPS_CUBEMAP);
    EXPECT_FALSE(caps.TextureCaps & D3DPTEXTURECAPS_CUBEMAP_POW2);
    EXPECT_TRUE(caps.TextureCaps & D3DPTEXTURECAPS_VOLUMEMAP);
    EXPECT_FALSE(caps.TextureCaps & D3DPTEXTURECAPS_VOLUMEMAP_POW2);
    // The caps say what renders: texture stages, filters, fog, the alpha and stencil tests.
    EXPECT_TRUE(caps.TextureOpCaps & D3DTEXOPCAPS_LERP);
    EXPECT_TRUE(caps.TextureOpCaps & D3DTEXOPCAPS_BUMPENVMAPLUMINANCE);
    EXPECT_FALSE(caps.TextureOpCaps & D3DTEXOPCAPS_PREMODULATE);
    EXPECT_TRUE(caps.TextureFilterCaps & D3DPTFILTERCAPS_MIPFLINEAR);
    EXPECT_FALSE(caps.TextureFilterCaps & D3DPTFILTERCAPS_MINFANISOTROPIC);
    EXPECT_EQ(caps.MaxAnisotropy, 1u);
    EXPECT_TRUE(caps.RasterCaps & D3DPRASTERCAPS_FOGTABLE);
    EXPECT_TRUE(caps.StencilCaps & D3DSTENCILCAPS_TWOSIDED);
    EXPECT_TRUE(caps.AlphaCmpCaps & D3DPCMPCAPS_GREATEREQUAL);
}

TEST(Device, CaptureWritesPresentedFrames)
{
    // Named by process: the suite runs in several processes at once (once per backend).
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("d3d9emu_capture_test_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    {
        ScopedEnv env("D3D9EMU_CAPTURE", dir.c_str());
        TestDevice dev(8, 8);
        ASSERT_TRUE(dev);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0);
        EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
        EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    }
    EXPECT_TRUE(std::filesystem::exists(dir / "frame_00000.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "frame_00001.png"));
    std::filesystem::remove_all(dir);
}

TEST(Device, StatisticsLineAtRelease)
{
    ScopedEnv env("D3D9EMU_STATS", "1");
    testing::internal::CaptureStderr();
    {
        TestDevice dev(8, 8);
        ASSERT_TRUE(dev);
        dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        dev->BeginScene();
        TlVertex t[3] = {{0, 0, 0.5f, 1, ~0u}, {8, 0, 0.5f, 1, ~0u}, {0, 8, 0.5f, 1, ~0u}};
        for (int i = 0; i < 3; ++i) dev.drawTl(D3DPT_TRIANGLELIST, 1, t);
        dev->EndScene();
    }
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("draws=3 "), std::string::npos) << err;
    EXPECT_NE(err.find("vertices=9 "), std::string::npos) << err;
    EXPECT_NE(err.find("keys=1 "), std::string::npos) << err;
    EXPECT_NE(err.find("routine-cache-hits=2"), std::string::npos) << err;
}

TEST(Device, ResetRecreatesTheSwapChainAndRefusesWithDefaultPoolResources)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    IDirect3DVertexBuffer9 *vb = nullptr;
    dev->CreateVertexBuffer(16, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr);
    D3DPRESENT_PARAMETERS pp = windowedParams(20, 10);
    EXPECT_EQ(dev->Reset(&pp), D3DERR_INVALIDCALL);
    vb->Release();
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    ASSERT_EQ(dev->Reset(&pp), D3D_OK);
    DWORD lighting = 0;
    dev->GetRenderState(D3DRS_LIGHTING, &lighting);
    EXPECT_EQ(lighting, DWORD(TRUE)); // state is back to its defaults
    D3DVIEWPORT9 vp;
    dev->GetViewport(&vp);
    EXPECT_EQ(vp.Width, 20u);
    EXPECT_EQ(dev.readBack().size(), 200u);
}

// Programs release their default-pool resources before Reset without unbinding them (a
// window's WM_SIZE handler, DXUT's OnLostDevice): only the application's own references hold
// Reset back, and the reset frees what only the device still had bound.
TEST(Device, ResetIgnoresReleasedDefaultPoolResourcesThatAreStillBound)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    IDirect3DVertexBuffer9 *vb = nullptr, *kept = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    IDirect3DSurface9 *rt = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &rt, nullptr), D3D_OK);
    dev->SetStreamSource(0, vb, 0, 16);
    dev->SetStreamSource(1, vb, 0, 16); // bound twice, counted once
    dev->SetIndices(ib);
    dev->SetRenderTarget(1, rt);
    vb->Release();
    ib->Release();
    rt->Release();
    D3DPRESENT_PARAMETERS pp = windowedParams(16, 16);
    EXPECT_EQ(dev->Reset(&pp), D3D_OK);
    IDirect3DVertexBuffer9 *bound = nullptr;
    UINT offset = 0, stride = 0;
    dev->GetStreamSource(0, &bound, &offset, &stride);
    EXPECT_EQ(bound, nullptr); // Reset unbound it (and so freed it)

    // One the application still holds does hold Reset back, bound or not.
    ASSERT_EQ(dev->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &kept, nullptr), D3D_OK);
    dev->SetStreamSource(0, kept, 0, 16);
    EXPECT_EQ(dev->Reset(&pp), D3DERR_INVALIDCALL);
    kept->Release();
    EXPECT_EQ(dev->Reset(&pp), D3D_OK);
}

TEST(Device, RenderingIntoCreatedTargets)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *rt = nullptr, *ds = nullptr, *sys = nullptr;
    ASSERT_EQ(dev->CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &rt, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateDepthStencilSurface(32, 16, D3DFMT_D24X8, D3DMULTISAMPLE_NONE, 0, FALSE, &ds, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(32, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &sys, nullptr), D3D_OK);
    ASSERT_EQ(dev->SetRenderTarget(0, rt), D3D_OK);
    ASSERT_EQ(dev->SetDepthStencilSurface(ds), D3D_OK);
    D3DVIEWPORT9 vp;
    dev->GetViewport(&vp);
    EXPECT_EQ(vp.Width, 32u); // SetRenderTarget resets the viewport to the new target
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x80000000, 1.0f, 0);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->BeginScene();
    TlVertex q[4] = {{16, 0, 0.5f, 1, 0x40ff0000}, {32, 0, 0.5f, 1, 0x40ff0000}, {16, 16, 0.5f, 1, 0x40ff0000},
                     {32, 16, 0.5f, 1, 0x40ff0000}};
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    dev->EndScene();
    ASSERT_EQ(dev->GetRenderTargetData(rt, sys), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(sys->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    const uint32_t *row = static_cast<const uint32_t *>(lr.pBits);
    EXPECT_EQ(row[0], 0x80000000u);  // A8R8G8B8 keeps the alpha it was cleared with
    EXPECT_EQ(row[20], 0x40ff0000u); // and the alpha drawn
    sys->UnlockRect();
    // The back buffer was left alone.
    IDirect3DSurface9 *bb = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
    dev->SetRenderTarget(0, bb);
    EXPECT_EQ(dev->SetRenderTarget(0, nullptr), D3DERR_INVALIDCALL); // target 0 cannot be unset
    EXPECT_EQ(dev->SetRenderTarget(1, rt), D3DERR_INVALIDCALL);      // one render target
    bb->Release();
    for (uint32_t px : dev.readBack()) EXPECT_EQ(px, 0xff000000u);
    rt->Release();
    ds->Release();
    sys->Release();
}

TEST(Device, NonFiniteVerticesDrawNothingAndLeaveLaterFramesIntact)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    struct V {
        float x, y, z;
        DWORD c;
    };
    const V bad[6] = {{nan, 0, 0.5f, ~0u}, {1, 0, 0.5f, ~0u}, {0, 1, 0.5f, ~0u},
                      {inf, -inf, 0.5f, ~0u}, {1e30f, 1e30f, 0.5f, ~0u}, {-1e30f, 1, 0.5f, ~0u}};
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 2, bad, sizeof(V)), D3D_OK);
    TlVertex tlBad[3] = {{nan, 0, 0.5f, 1, ~0u}, {1e9f, 0, 0.5f, 1, ~0u}, {0, inf, 0.5f, 1, ~0u}};
    EXPECT_EQ(dev.drawTl(D3DPT_TRIANGLELIST, 1, tlBad), D3D_OK);
    EXPECT_EQ(dev.drawTl(D3DPT_POINTLIST, 3, tlBad), D3D_OK);
    EXPECT_EQ(dev.drawTl(D3DPT_LINESTRIP, 2, tlBad), D3D_OK);
    dev->EndScene();
    // Only the finite triangle [1, 0] [0, 1] of the first list could have drawn; a later
    // draw is unaffected.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    TlVertex good[3] = {{0, 0, 0.5f, 1, 0xff00ff00}, {16, 0, 0.5f, 1, 0xff00ff00}, {0, 16, 0.5f, 1, 0xff00ff00}};
    dev.drawTl(D3DPT_TRIANGLELIST, 1, good);
    dev->EndScene();
    const std::vector<uint32_t> px = dev.readBack();
    EXPECT_EQ(px[1 * 16 + 1] & 0xffffff, 0x00ff00u);
    EXPECT_EQ(px[15 * 16 + 15] & 0xffffff, 0u);
}

namespace {

// A quad 1 unit in front of a point light that sits just before its centre: lit at its
// vertices, the centre is dim; lit at every pixel, the centre is bright.
std::vector<uint32_t> renderNearLight(D3DLIGHTTYPE type)
{
    TestDevice dev(32, 32);
    if (!dev) return {};
    struct V {
        float x, y, z, nx, ny, nz;
    } quad[4] = {{-1, -1, 2, 0, 0, -1}, {-1, 1, 2, 0, 0, -1}, {1, -1, 2, 0, 0, -1}, {1, 1, 2, 0, 0, -1}};
    D3DXMATRIX projection;
    D3DXMatrixPerspectiveFovLH(&projection, D3DX_PI / 2, 1.0f, 0.5f, 10.0f);
    dev->SetTransform(D3DTS_PROJECTION, &projection);
    D3DLIGHT9 l = {};
    l.Type = type;
    l.Diffuse = {1, 1, 1, 1};
    l.Position = {0, 0, 1.5f};
    l.Direction = {0, 0, 1};
    l.Range = 10;
    l.Attenuation0 = 1;
    dev->SetLight(0, &l);
    dev->LightEnable(0, TRUE);
    D3DMATERIAL9 m = {};
    m.Diffuse = {1, 0, 0, 1};
    dev->SetMaterial(&m);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(V));
    dev->EndScene();
    return dev.readBack();
}

} // namespace

TEST(Device, PerPixelLightingIsAnOptionThatLightsEveryPixel)
{
    std::vector<uint32_t> perVertex, perPixel, directionalVertex, directionalPixel;
    {
        ScopedEnv lighting("D3D9EMU_LIGHTING", nullptr);
        perVertex = renderNearLight(D3DLIGHT_POINT);
        directionalVertex = renderNearLight(D3DLIGHT_DIRECTIONAL);
    }
    {
        ScopedEnv lighting("D3D9EMU_LIGHTING", "per-pixel");
        perPixel = renderNearLight(D3DLIGHT_POINT);
        directionalPixel = renderNearLight(D3DLIGHT_DIRECTIONAL);
    }
    ASSERT_EQ(perVertex.size(), 32u * 32u);
    ASSERT_EQ(perPixel.size(), 32u * 32u);
    const size_t centre = 16 * 32 + 16;
    EXPECT_LT(red(perVertex[centre]), 120);  // N.L about 1/3 at the corners, interpolated
    EXPECT_GT(red(perPixel[centre]), 245);   // N.L = 1 under the light
    const size_t nearCorner = 9 * 32 + 9; // close to a vertex both are nearly the vertex's light
    EXPECT_NEAR(red(perPixel[nearCorner]), red(perVertex[nearCorner]), 16);
    // A directional light on a flat quad is the same everywhere: both modes agree.
    ASSERT_EQ(directionalPixel.size(), directionalVertex.size());
    for (size_t i = 0; i < directionalPixel.size(); ++i)
        ASSERT_LE(std::abs(red(directionalPixel[i]) - red(directionalVertex[i])), 1) << i;
    // An unknown mode is refused at CreateDevice.
    ScopedEnv bad("D3D9EMU_LIGHTING", "per-fragment");
    TestDevice refused;
    EXPECT_FALSE(refused);
}

// Texture palettes as Windows' runtime keeps them: set and read back by number, the current
// one chosen; alpha other than 255 refused (no ALPHAPALETTE cap); P8 no texture format, as
// on Windows' drivers since DirectX 9 (Wine's d3d9 tests record the same).
TEST(Device, PalettesAreKeptAndNoFormatSamplesThem)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    PALETTEENTRY entries[256], read[256];
    for (int i = 0; i < 256; ++i) entries[i] = {BYTE(i), BYTE(255 - i), BYTE(i ^ 0x5a), 0xFF};
    UINT current = 0;
    EXPECT_EQ(dev->GetCurrentTexturePalette(&current), D3D_OK);
    EXPECT_EQ(current, 0xFFFFu); // none chosen yet
    EXPECT_EQ(dev->GetPaletteEntries(3, read), D3DERR_INVALIDCALL); // never set
    ASSERT_EQ(dev->SetPaletteEntries(3, entries), D3D_OK);
    std::memset(read, 0xcc, sizeof read);
    ASSERT_EQ(dev->GetPaletteEntries(3, read), D3D_OK);
    EXPECT_EQ(std::memcmp(read, entries, sizeof read), 0);
    EXPECT_EQ(dev->SetCurrentTexturePalette(3), D3D_OK);
    EXPECT_EQ(dev->GetCurrentTexturePalette(&current), D3D_OK);
    EXPECT_EQ(current, 3u);

    entries[17].peFlags = 0x80; // translucent: needs D3DPTEXTURECAPS_ALPHAPALETTE
    EXPECT_EQ(dev->SetPaletteEntries(3, entries), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->GetPaletteEntries(3, read), D3D_OK);
    EXPECT_EQ(read[17].peFlags, 0xFF); // unchanged
    EXPECT_EQ(dev->SetPaletteEntries(3, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetPaletteEntries(0x10000, read), D3DERR_INVALIDCALL); // 65536 palettes at most
    EXPECT_EQ(dev->GetPaletteEntries(3, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetCurrentTexturePalette(0x10000), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetCurrentTexturePalette(nullptr), D3DERR_INVALIDCALL);

    D3DCAPS9 caps;
    ASSERT_EQ(dev->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_FALSE(caps.TextureCaps & D3DPTEXTURECAPS_ALPHAPALETTE);
    for (D3DFORMAT format : {D3DFMT_P8, D3DFMT_A8P8})
        EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_TEXTURE, format),
                  D3DERR_NOTAVAILABLE);
    IDirect3DTexture9 *texture = nullptr;
    EXPECT_EQ(dev->CreateTexture(8, 8, 1, 0, D3DFMT_P8, D3DPOOL_MANAGED, &texture, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(texture, nullptr);
}

// High-order patches as Windows' drivers answer them without the caps: DrawRectPatch and
// DrawTriPatch refused, SetNPatchMode kept (a hint; draws stay untessellated).
TEST(Device, PatchesAnswerAsDriversWithoutTheCaps)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    D3DCAPS9 caps;
    ASSERT_EQ(dev->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_FALSE(caps.DevCaps & (D3DDEVCAPS_RTPATCHES | D3DDEVCAPS_NPATCHES | D3DDEVCAPS_QUINTICRTPATCHES));
    EXPECT_EQ(caps.MaxNpatchTessellationLevel, 0.0f);
    const float segments[4] = {4, 4, 4, 4};
    D3DRECTPATCH_INFO rect = {0, 0, 4, 4, 4, D3DBASIS_BEZIER, D3DDEGREE_CUBIC};
    D3DTRIPATCH_INFO tri = {0, 10, D3DBASIS_BEZIER, D3DDEGREE_CUBIC};
    dev->BeginScene();
    EXPECT_EQ(dev->DrawRectPatch(1, segments, &rect), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->DrawTriPatch(2, segments, &tri), D3DERR_INVALIDCALL);
    dev->EndScene();
    EXPECT_EQ(dev->DeletePatch(1), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetNPatchMode(), 0.0f);
    EXPECT_EQ(dev->SetNPatchMode(3.0f), D3D_OK);
    EXPECT_EQ(dev->GetNPatchMode(), 3.0f);
    // A draw in N-patch mode draws the triangles as they are.
    const TlVertex quad[4] = {{-0.5f, -0.5f, 0.5f, 1, 0xff00ff00}, {63.5f, -0.5f, 0.5f, 1, 0xff00ff00},
                              {-0.5f, 63.5f, 0.5f, 1, 0xff00ff00}, {63.5f, 63.5f, 0.5f, 1, 0xff00ff00}};
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->BeginScene();
    EXPECT_EQ(dev.drawTl(D3DPT_TRIANGLESTRIP, 2, quad), D3D_OK);
    dev->EndScene();
    EXPECT_EQ(dev.readBack()[32 * 64 + 32] & 0xffffff, 0x00ff00u);
}

// Clear as Windows' drivers answer it (Wine's visual.c clear_test, 640 x 480): an inverted
// rectangle is dropped and the others cleared; the viewport and the scissor rectangle cut
// clears, COLORWRITEENABLE does not; rectangles with a count of 0 clear nothing, a count
// with no rectangles clears everything.
TEST(Device, ClearsAsWindowsDriversDo)
{
    TestDevice dev(640, 480);
    ASSERT_TRUE(dev);
    auto at = [&](const std::vector<uint32_t> &px, int x, int y) { return px[size_t(y) * 640 + x] & 0xffffff; };
    ASSERT_EQ(dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 0.0f, 0), D3D_OK);
    const D3DRECT lists[2] = {{0, 480, 320, 240}, {0, 0, 320, 240}}; // an inverted one, then a good one
    EXPECT_EQ(dev->Clear(2, lists, D3DCLEAR_TARGET, 0xffff0000, 0.0f, 0), D3D_OK);
    const D3DRECT negneg = {640, 240, 320, 0};
    EXPECT_EQ(dev->Clear(1, &negneg, D3DCLEAR_TARGET, 0xff00ff00, 0.0f, 0), D3D_OK);
    std::vector<uint32_t> px = dev.readBack();
    EXPECT_EQ(at(px, 160, 360), 0xffffffu);
    EXPECT_EQ(at(px, 160, 120), 0xff0000u);
    EXPECT_EQ(at(px, 480, 360), 0xffffffu);
    EXPECT_EQ(at(px, 480, 120), 0xffffffu);

    // The viewport cuts the clear, and a rectangle with it.
    D3DVIEWPORT9 old, vp = {160, 120, 160, 120, 0.0f, 1.0f};
    dev->GetViewport(&old);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 0.0f, 0);
    dev->SetViewport(&vp);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 0.0f, 0);
    vp = {320, 240, 320, 240, 0.0f, 1.0f};
    dev->SetViewport(&vp);
    const D3DRECT middle = {160, 120, 480, 360};
    dev->Clear(1, &middle, D3DCLEAR_TARGET, 0xff00ff00, 0.0f, 0);
    dev->SetViewport(&old);
    px = dev.readBack();
    const struct {
        int x, y;
        uint32_t color;
    } viewportProbes[] = {{158, 118, 0xffffff}, {162, 118, 0xffffff}, {158, 122, 0xffffff}, {162, 122, 0x0000ff},
                          {318, 238, 0x0000ff}, {322, 238, 0xffffff}, {318, 242, 0xffffff}, {322, 242, 0x00ff00},
                          {478, 358, 0x00ff00}, {482, 358, 0xffffff}, {478, 362, 0xffffff}, {482, 362, 0xffffff}};
    for (const auto &p : viewportProbes) EXPECT_EQ(at(px, p.x, p.y), p.color) << p.x << "," << p.y;

    // The scissor rectangle too.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 0.0f, 0);
    const RECT scissor = {160, 120, 480, 360};
    dev->SetScissorRect(&scissor);
    dev->SetRenderState(D3DRS_SCISSORTESTENABLE, TRUE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 0.0f, 0);
    dev->Clear(1, &lists[1], D3DCLEAR_TARGET, 0xffff0000, 0.0f, 0);
    dev->SetRenderState(D3DRS_SCISSORTESTENABLE, FALSE);
    px = dev.readBack();
    const struct {
        int x, y;
        uint32_t color;
    } scissorProbes[] = {{158, 118, 0xffffff}, {162, 118, 0xffffff}, {158, 122, 0xffffff}, {162, 122, 0xff0000},
                         {158, 358, 0xffffff}, {162, 358, 0x00ff00}, {162, 362, 0xffffff}, {478, 118, 0xffffff},
                         {478, 122, 0x00ff00}, {482, 122, 0xffffff}, {478, 358, 0x00ff00}, {478, 362, 0xffffff},
                         {482, 358, 0xffffff}, {318, 238, 0xff0000}, {318, 242, 0x00ff00}, {322, 238, 0x00ff00}};
    for (const auto &p : scissorProbes) EXPECT_EQ(at(px, p.x, p.y), p.color) << p.x << "," << p.y;

    // COLORWRITEENABLE leaves clears alone.
    dev->SetRenderState(D3DRS_COLORWRITEENABLE, D3DCOLORWRITEENABLE_RED);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xdeadbeef, 0.0f, 0);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 0.0f, 0);
    dev->SetRenderState(D3DRS_COLORWRITEENABLE, 0xf);
    EXPECT_EQ(at(dev.readBack(), 320, 240), 0xffffffu);

    // Rectangles with a count of 0: nothing; a count of 1 with none: everything.
    const D3DRECT all = {0, 0, 640, 480};
    EXPECT_EQ(dev->Clear(0, &all, D3DCLEAR_TARGET, 0x00ff0000, 0.0f, 0), D3D_OK);
    EXPECT_EQ(at(dev.readBack(), 320, 240), 0xffffffu);
    EXPECT_EQ(dev->Clear(1, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 0.0f, 0), D3D_OK);
    EXPECT_EQ(at(dev.readBack(), 320, 240), 0x00ff00u);
}
