// Object lifetime: the counts D3D9 reports, objects that outlive the application's
// references to the device, memory that comes back, and the D3D9EMU_DEBUG leak report.
#include "support/test_device.h"

namespace {

ULONG refcount(IUnknown *object)
{
    object->AddRef();
    return object->Release();
}

} // namespace

TEST(Lifetime, EveryCreatedObjectHoldsTheDevice)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DDevice9 *d = dev.device;
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    IDirect3DSurface9 *rt = nullptr, *ds = nullptr, *plain = nullptr;
    IDirect3DQuery9 *query = nullptr;
    ASSERT_EQ(d->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    ASSERT_EQ(d->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib, nullptr), D3D_OK);
    ASSERT_EQ(d->CreateRenderTarget(8, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &rt, nullptr), D3D_OK);
    ASSERT_EQ(d->CreateDepthStencilSurface(8, 8, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, &ds, nullptr), D3D_OK);
    ASSERT_EQ(d->CreateOffscreenPlainSurface(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &plain, nullptr), D3D_OK);
    ASSERT_EQ(d->CreateQuery(D3DQUERYTYPE_EVENT, &query), D3D_OK);
    EXPECT_EQ(refcount(d), 7u);
    // GetDevice adds a reference the caller releases.
    IDirect3DDevice9 *owner = nullptr;
    ASSERT_EQ(vb->GetDevice(&owner), D3D_OK);
    EXPECT_EQ(owner, d);
    EXPECT_EQ(refcount(d), 8u);
    owner->Release();
    for (IUnknown *o : std::initializer_list<IUnknown *>{vb, ib, rt, ds, plain, query}) EXPECT_EQ(o->Release(), 0u);
    EXPECT_EQ(refcount(d), 1u);
}

TEST(Lifetime, ObjectsOutliveTheApplicationsReferenceToTheDevice)
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    IDirect3DDevice9 *d = createDevice(d3d, 16, 16);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(refcount(d3d), 2u);
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DSurface9 *bb = nullptr;
    ASSERT_EQ(d->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &vb, nullptr), D3D_OK);
    ASSERT_EQ(d->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    // D3D9 returns the count the children still hold.
    EXPECT_EQ(d->Release(), 2u);
    // The children still work, and so does their device.
    void *p = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &p, 0), D3D_OK);
    std::memset(p, 0x5a, 64);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    D3DSURFACE_DESC desc;
    ASSERT_EQ(bb->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Width, 16u);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(refcount(d3d), 2u); // the back buffer still holds the device
    EXPECT_EQ(bb->Release(), 0u); // the last reference: the device goes, and lets go of d3d
    EXPECT_EQ(refcount(d3d), 1u);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Lifetime, BindingsKeepReleasedObjectsAliveUntilUnbound)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *rt = nullptr, *ds = nullptr;
    ASSERT_EQ(dev->CreateRenderTarget(16, 16, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, TRUE, &rt, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateDepthStencilSurface(16, 16, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &ds, nullptr), D3D_OK);
    ASSERT_EQ(dev->SetRenderTarget(0, rt), D3D_OK);
    ASSERT_EQ(dev->SetDepthStencilSurface(ds), D3D_OK);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(ds->Release(), 0u);
    // Still bound, still drawn into.
    ASSERT_EQ(dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff123456, 1.0f, 0), D3D_OK);
    IDirect3DSurface9 *got = nullptr;
    ASSERT_EQ(dev->GetRenderTarget(0, &got), D3D_OK);
    EXPECT_EQ(got, rt);
    EXPECT_EQ(refcount(got), 1u);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(got->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(*static_cast<uint32_t *>(lr.pBits), 0xff123456u);
    got->UnlockRect();
    got->Release();
    // Binding the back buffer again frees both (ASan and valgrind check that nothing leaks).
    IDirect3DSurface9 *bb = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
    ASSERT_EQ(dev->SetRenderTarget(0, bb), D3D_OK);
    ASSERT_EQ(dev->SetDepthStencilSurface(nullptr), D3D_OK);
    bb->Release();
}

TEST(Lifetime, OverReleaseIsHarmless)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *bb = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
    EXPECT_EQ(bb->Release(), 0u);
    EXPECT_EQ(bb->Release(), 0u); // the device owns it: a second Release changes nothing
    EXPECT_EQ(refcount(dev.device), 1u);
}

TEST(Lifetime, MemoryReturnsWhenObjectsGo)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    const UINT before = dev->GetAvailableTextureMem();
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DSurface9 *rt = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(8u << 20, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateRenderTarget(1024, 1024, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &rt, nullptr),
              D3D_OK);
    EXPECT_EQ(dev->GetAvailableTextureMem(), before - (12u << 20));
    vb->Release();
    rt->Release();
    EXPECT_EQ(dev->GetAvailableTextureMem(), before);
}

TEST(Lifetime, DebugReportNamesLeakedObjectsAndWhereTheyWereMade)
{
    ScopedEnv debug("D3D9EMU_DEBUG", "1");
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    IDirect3DDevice9 *d = createDevice(d3d, 16, 16);
    ASSERT_NE(d, nullptr);
    IDirect3DVertexBuffer9 *leaked = nullptr, *released = nullptr;
    IDirect3DSurface9 *bb = nullptr;
    d->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &leaked, nullptr);
    d->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &released, nullptr);
    d->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
    released->Release();

    testing::internal::CaptureStderr();
    d->Release();
    const std::string report = testing::internal::GetCapturedStderr();
    EXPECT_NE(report.find("2 object(s) still referenced"), std::string::npos) << report;
    // (#1 is the back buffer, #2 the implicit swap chain: the device made them first.)
    EXPECT_NE(report.find("IDirect3DVertexBuffer9 #3 refs=1 created at"), std::string::npos) << report;
    EXPECT_NE(report.find("IDirect3DSurface9 #1 refs=1 created at"), std::string::npos) << report;
    // The creation site is this test program, as module+offset for addr2line.
    EXPECT_NE(report.find("d3d9emu_tests+0x"), std::string::npos) << report;

    // Released in full: no report.
    leaked->Release();
    bb->Release();
    d = createDevice(d3d, 16, 16);
    ASSERT_NE(d, nullptr);
    testing::internal::CaptureStderr();
    EXPECT_EQ(d->Release(), 0u);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    d3d->Release();
}

TEST(Lifetime, NoReportWithoutTheDebugSwitch)
{
    ScopedEnv debug("D3D9EMU_DEBUG", nullptr);
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DVertexBuffer9 *vb = nullptr;
    dev->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &vb, nullptr);
    testing::internal::CaptureStderr();
    EXPECT_EQ(dev->Release(), 1u);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    dev.device = nullptr;
    vb->Release(); // the device goes now
}
