// Swap chains: the implicit one (GetSwapChain(0), counted once, its back buffer the
// device's), additional ones (CreateAdditionalSwapChain: a back buffer of their own, drawn
// into with SetRenderTarget and presented by the chain; what Windows refuses, as Wine's
// tests record), and Present with source and destination rectangles, seen through
// GetFrontBufferData.
#include "support/test_device.h"

namespace {

ULONG refcount(IUnknown *object)
{
    object->AddRef();
    return object->Release();
}

std::vector<uint32_t> frontBuffer(TestDevice &dev, IDirect3DSwapChain9 *chain = nullptr)
{
    IDirect3DSurface9 *copy = nullptr;
    EXPECT_EQ(dev->CreateOffscreenPlainSurface(dev.width, dev.height, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &copy, nullptr),
              D3D_OK);
    std::vector<uint32_t> pixels;
    if (!copy) return pixels;
    EXPECT_EQ(chain ? chain->GetFrontBufferData(copy) : dev->GetFrontBufferData(0, copy), D3D_OK);
    D3DLOCKED_RECT lr;
    if (SUCCEEDED(copy->LockRect(&lr, nullptr, D3DLOCK_READONLY))) {
        for (UINT y = 0; y < dev.height; ++y)
            for (UINT x = 0; x < dev.width; ++x)
                pixels.push_back(reinterpret_cast<const uint32_t *>(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch)[x]);
        copy->UnlockRect();
    }
    copy->Release();
    return pixels;
}

} // namespace

TEST(SwapChain, TheImplicitChainIsTheDevicesOwn)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    EXPECT_EQ(dev->GetNumberOfSwapChains(), 1u);
    const ULONG deviceRefs = refcount(dev.device);
    IDirect3DSwapChain9 *chain = nullptr, *again = nullptr;
    ASSERT_EQ(dev->GetSwapChain(0, &chain), D3D_OK);
    EXPECT_EQ(refcount(dev.device), deviceRefs + 1); // a held chain holds its device
    ASSERT_EQ(dev->GetSwapChain(0, &again), D3D_OK);
    EXPECT_EQ(chain, again);
    again->Release();
    IDirect3DSwapChain9 *none = reinterpret_cast<IDirect3DSwapChain9 *>(1);
    EXPECT_EQ(dev->GetSwapChain(1, &none), D3DERR_INVALIDCALL);
    EXPECT_EQ(none, nullptr);
    EXPECT_EQ(dev->GetSwapChain(0, nullptr), D3DERR_INVALIDCALL);

    D3DPRESENT_PARAMETERS pp = {};
    ASSERT_EQ(chain->GetPresentParameters(&pp), D3D_OK);
    EXPECT_EQ(pp.BackBufferWidth, 32u);
    EXPECT_EQ(pp.BackBufferCount, 1u);
    IDirect3DSurface9 *fromChain = nullptr, *fromDevice = nullptr, *stereo = nullptr;
    ASSERT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &fromChain), D3D_OK);
    ASSERT_EQ(dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &fromDevice), D3D_OK);
    EXPECT_EQ(fromChain, fromDevice);
    ASSERT_EQ(dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_RIGHT, &stereo), D3D_OK); // the type is not looked at
    EXPECT_EQ(stereo, fromDevice);
    stereo->Release();
    EXPECT_EQ(chain->GetBackBuffer(1, D3DBACKBUFFER_TYPE_MONO, &stereo), D3DERR_INVALIDCALL);
    EXPECT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, nullptr), D3DERR_INVALIDCALL);
    fromChain->Release();
    fromDevice->Release();
    IDirect3DDevice9 *owner = nullptr;
    ASSERT_EQ(chain->GetDevice(&owner), D3D_OK);
    EXPECT_EQ(owner, dev.device);
    owner->Release();

    // Its Present is the device's.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff336699, 1.0f, 0);
    EXPECT_EQ(chain->Present(nullptr, nullptr, nullptr, nullptr, 0), D3D_OK);
    EXPECT_EQ(frontBuffer(dev, chain)[0], 0xff336699u);
    chain->Release();
    EXPECT_EQ(refcount(dev.device), deviceRefs);
}

TEST(SwapChain, AnAdditionalChainHasItsOwnBackBuffer)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    D3DPRESENT_PARAMETERS pp = windowedParams(32, 32);
    pp.BackBufferCount = 0;
    IDirect3DSwapChain9 *chain = nullptr;
    ASSERT_EQ(dev->CreateAdditionalSwapChain(&pp, &chain), D3D_OK);
    EXPECT_EQ(pp.BackBufferCount, 1u); // written back, as Windows does
    EXPECT_EQ(dev->GetNumberOfSwapChains(), 1u); // additional chains are not counted...
    IDirect3DSwapChain9 *second = nullptr;
    EXPECT_EQ(dev->GetSwapChain(1, &second), D3DERR_INVALIDCALL); // ...nor given back

    IDirect3DSurface9 *back = nullptr, *deviceBack = nullptr;
    ASSERT_EQ(chain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &back), D3D_OK);
    ASSERT_EQ(dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &deviceBack), D3D_OK);
    EXPECT_NE(back, deviceBack);
    D3DSURFACE_DESC desc;
    back->GetDesc(&desc);
    EXPECT_EQ(desc.Format, D3DFMT_X8R8G8B8); // UNKNOWN: the display's
    EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_RENDERTARGET));

    // Drawn into as a render target, presented by the chain: the device's picture unchanged.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
    ASSERT_EQ(dev->SetRenderTarget(0, back), D3D_OK);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff8000, 1.0f, 0);
    ASSERT_EQ(dev->SetRenderTarget(0, deviceBack), D3D_OK);
    EXPECT_EQ(chain->Present(nullptr, nullptr, nullptr, nullptr, 0), D3D_OK);
    EXPECT_EQ(frontBuffer(dev, chain)[5], 0xffff8000u);
    EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(frontBuffer(dev)[5], 0xff0000ffu);

    // A chain is a default-pool resource: Reset waits for its release (the device is lost
    // meanwhile).
    D3DPRESENT_PARAMETERS reset = windowedParams(32, 32);
    EXPECT_EQ(dev->Reset(&reset), D3DERR_INVALIDCALL);
    // Bound as the render target, its back buffer outlives the chain.
    dev->SetRenderTarget(0, back);
    back->Release();
    EXPECT_EQ(chain->Release(), 0u);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0);
    dev->SetRenderTarget(0, deviceBack);
    deviceBack->Release();
    reset = windowedParams(32, 32);
    EXPECT_EQ(dev->Reset(&reset), D3D_OK);

    // What Windows refuses.
    pp = windowedParams(32, 32);
    pp.Windowed = FALSE;
    EXPECT_EQ(dev->CreateAdditionalSwapChain(&pp, &chain), D3DERR_INVALIDCALL);
    EXPECT_EQ(chain, nullptr);
    pp = windowedParams(0, 0); // no size, and no window to take one from
    EXPECT_EQ(dev->CreateAdditionalSwapChain(&pp, &chain), D3DERR_INVALIDCALL);
    pp = windowedParams(32, 32);
    pp.BackBufferCount = D3DPRESENT_BACK_BUFFERS_MAX + 1;
    EXPECT_EQ(dev->CreateAdditionalSwapChain(&pp, &chain), D3DERR_INVALIDCALL);
    pp = windowedParams(32, 32);
    pp.BackBufferFormat = D3DFMT_DXT1;
    EXPECT_EQ(dev->CreateAdditionalSwapChain(&pp, &chain), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateAdditionalSwapChain(nullptr, &chain), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateAdditionalSwapChain(&pp, nullptr), D3DERR_INVALIDCALL);
}

TEST(SwapChain, PresentRectanglesComposeTheWindow)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    auto at = [](const std::vector<uint32_t> &p, int x, int y) { return p[size_t(y) * 32 + x]; };
    // The top-left quarter of a red frame into the bottom-right quarter: the rest is black.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0);
    const RECT quarter = {0, 0, 16, 16}, bottomRight = {16, 16, 32, 32};
    ASSERT_EQ(dev->Present(&quarter, &bottomRight, nullptr, nullptr), D3D_OK);
    std::vector<uint32_t> front = frontBuffer(dev);
    EXPECT_EQ(at(front, 20, 20), 0xffff0000u);
    EXPECT_EQ(at(front, 4, 4), 0xff000000u);
    EXPECT_EQ(at(front, 20, 4), 0xff000000u);
    // A green 8 x 8 corner stretched over the top-left quarter; the red one stays.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0);
    const D3DRECT blue = {4, 4, 8, 8};
    dev->Clear(1, &blue, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
    const RECT corner = {0, 0, 8, 8};
    ASSERT_EQ(dev->Present(&corner, &quarter, nullptr, nullptr), D3D_OK);
    front = frontBuffer(dev);
    EXPECT_EQ(at(front, 2, 2), 0xff00ff00u);
    EXPECT_EQ(at(front, 12, 12), 0xff0000ffu); // texel (4..8) doubled: pixels 8..16
    EXPECT_EQ(at(front, 7, 7), 0xff00ff00u);
    EXPECT_EQ(at(front, 20, 20), 0xffff0000u);
    EXPECT_EQ(at(front, 20, 4), 0xff000000u);
    // Rectangles past the edges are clipped; a destination alone takes the whole frame.
    const RECT past = {24, 24, 48, 48};
    EXPECT_EQ(dev->Present(nullptr, &past, nullptr, nullptr), D3D_OK);
    front = frontBuffer(dev);
    EXPECT_EQ(at(front, 28, 28), 0xff00ff00u);
    EXPECT_EQ(at(front, 20, 20), 0xffff0000u);
    const RECT empty = {40, 40, 50, 50};
    EXPECT_EQ(dev->Present(&empty, nullptr, nullptr, nullptr), D3D_OK);
    // A whole Present shows the frame as it is.
    EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    front = frontBuffer(dev);
    EXPECT_EQ(at(front, 20, 20), 0xff00ff00u);
    EXPECT_EQ(at(front, 5, 5), 0xff0000ffu);
}
