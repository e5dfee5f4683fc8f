// The device's surface copies and fills (StretchRect, ColorFill, GetRenderTargetData) between
// the kinds of surface D3D9 allows them on, in every format a surface can have.
#include "support/test_device.h"

namespace {

// The device's pool: a render target or an offscreen plain surface of a size and format.
IDirect3DSurface9 *renderTarget(IDirect3DDevice9 *dev, UINT w, UINT h, D3DFORMAT format = D3DFMT_A8R8G8B8)
{
    IDirect3DSurface9 *s = nullptr;
    dev->CreateRenderTarget(w, h, format, D3DMULTISAMPLE_NONE, 0, TRUE, &s, nullptr);
    return s;
}

IDirect3DSurface9 *plainSurface(IDirect3DDevice9 *dev, UINT w, UINT h, D3DFORMAT format,
                                D3DPOOL pool = D3DPOOL_DEFAULT)
{
    IDirect3DSurface9 *s = nullptr;
    dev->CreateOffscreenPlainSurface(w, h, format, pool, &s, nullptr);
    return s;
}

// A surface's first row of 32-bit pixels, locked (any lockable surface).
std::vector<uint32_t> firstRow(IDirect3DSurface9 *s, UINT count)
{
    std::vector<uint32_t> row(count);
    D3DLOCKED_RECT lr;
    if (FAILED(s->LockRect(&lr, nullptr, D3DLOCK_READONLY))) return {};
    std::memcpy(row.data(), lr.pBits, count * 4);
    s->UnlockRect();
    return row;
}

void fillRow(IDirect3DSurface9 *s, const std::vector<uint32_t> &row)
{
    D3DLOCKED_RECT lr;
    ASSERT_EQ(s->LockRect(&lr, nullptr, 0), D3D_OK);
    std::memcpy(lr.pBits, row.data(), row.size() * 4);
    s->UnlockRect();
}

} // namespace

// LINEAR blends the two nearest source pixels at each destination pixel's centre, the
// source's edge pixels repeating; POINT (and NONE) take one pixel.
TEST(SurfaceCopies, StretchRectFiltersLinearlyOrByPoint)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *plain = plainSurface(dev.device, 2, 1, D3DFMT_A8R8G8B8);
    IDirect3DSurface9 *wide = renderTarget(dev.device, 4, 1);
    ASSERT_TRUE(plain && wide);
    fillRow(plain, {0xff000000, 0x80ffffff});
    ASSERT_EQ(dev->StretchRect(plain, nullptr, wide, nullptr, D3DTEXF_LINEAR), D3D_OK);
    // Centres at source x -0.25, 0.25, 0.75, 1.25: the first and last clamped to the edges.
    const std::vector<uint32_t> linear = readSurface(dev.device, wide);
    ASSERT_EQ(linear.size(), 4u);
    EXPECT_EQ(linear[0], 0xff000000u);
    EXPECT_EQ(linear[1], 0xdf404040u);
    EXPECT_EQ(linear[2], 0xa0bfbfbfu);
    EXPECT_EQ(linear[3], 0x80ffffffu);
    ASSERT_EQ(dev->StretchRect(plain, nullptr, wide, nullptr, D3DTEXF_POINT), D3D_OK);
    EXPECT_EQ(readSurface(dev.device, wide), (std::vector<uint32_t>{0xff000000, 0xff000000, 0x80ffffff, 0x80ffffff}));

    // Down by two, LINEAR averages each pair; a rectangle's pixels outside it are not read.
    IDirect3DSurface9 *four = plainSurface(dev.device, 4, 1, D3DFMT_A8R8G8B8);
    IDirect3DSurface9 *two = renderTarget(dev.device, 2, 1);
    ASSERT_TRUE(four && two);
    fillRow(four, {0xff000000, 0xff0000ff, 0xff00ff00, 0xffff0000});
    ASSERT_EQ(dev->StretchRect(four, nullptr, two, nullptr, D3DTEXF_LINEAR), D3D_OK);
    EXPECT_EQ(readSurface(dev.device, two), (std::vector<uint32_t>{0xff000080, 0xff808000}));
    const RECT middle = {1, 0, 3, 1}, one = {0, 0, 1, 1};
    ASSERT_EQ(dev->StretchRect(four, &middle, two, &one, D3DTEXF_LINEAR), D3D_OK);
    EXPECT_EQ(readSurface(dev.device, two)[0], 0xff008080u);

    D3DCAPS9 caps;
    dev->GetDeviceCaps(&caps);
    EXPECT_TRUE(caps.StretchRectFilterCaps & D3DPTFILTERCAPS_MINFLINEAR);
    EXPECT_TRUE(caps.StretchRectFilterCaps & D3DPTFILTERCAPS_MAGFLINEAR);
    four->Release();
    two->Release();
    plain->Release();
    wide->Release();
}

// D3D9's table of what StretchRect copies: into render targets from render targets and
// offscreen plain surfaces; into offscreen plain surfaces only from offscreen plain ones;
// never from or into a texture's level that is no render target. Between the two
// render-target formats it converts (X8 read opaque).
TEST(SurfaceCopies, StretchRectBetweenTheKindsD3D9Allows)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *target = renderTarget(dev.device, 4, 4);
    IDirect3DSurface9 *opaque = renderTarget(dev.device, 4, 4, D3DFMT_X8R8G8B8);
    IDirect3DSurface9 *plain = plainSurface(dev.device, 4, 4, D3DFMT_A8R8G8B8);
    IDirect3DSurface9 *small = plainSurface(dev.device, 2, 2, D3DFMT_A8R8G8B8);
    ASSERT_TRUE(target && opaque && plain && small);
    ASSERT_EQ(dev->ColorFill(target, nullptr, 0x40102030), D3D_OK);
    ASSERT_EQ(dev->StretchRect(target, nullptr, opaque, nullptr, D3DTEXF_NONE), D3D_OK);
    ASSERT_EQ(dev->StretchRect(opaque, nullptr, target, nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(readSurface(dev.device, target)[5], 0xff102030u);
    EXPECT_EQ(dev.d3d->CheckDeviceFormatConversion(0, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8), D3D_OK);
    EXPECT_EQ(dev.d3d->CheckDeviceFormatConversion(0, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, D3DFMT_R5G6B5),
              D3DERR_NOTAVAILABLE);

    EXPECT_EQ(dev->StretchRect(target, nullptr, plain, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->ColorFill(plain, nullptr, 0xff00ff00), D3D_OK);
    ASSERT_EQ(dev->StretchRect(plain, nullptr, small, nullptr, D3DTEXF_POINT), D3D_OK); // plain into plain
    EXPECT_EQ(firstRow(small, 2), (std::vector<uint32_t>{0xff00ff00, 0xff00ff00}));

    IDirect3DTexture9 *texture = nullptr, *drawn = nullptr;
    ASSERT_EQ(dev->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &texture, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateTexture(4, 4, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &drawn, nullptr),
              D3D_OK);
    IDirect3DSurface9 *level = nullptr, *drawnLevel = nullptr;
    texture->GetSurfaceLevel(0, &level);
    drawn->GetSurfaceLevel(0, &drawnLevel);
    EXPECT_EQ(dev->StretchRect(plain, nullptr, level, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->StretchRect(level, nullptr, target, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->StretchRect(plain, nullptr, drawnLevel, nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(dev->StretchRect(drawnLevel, nullptr, target, nullptr, D3DTEXF_LINEAR), D3D_OK);
    EXPECT_EQ(readSurface(dev.device, target)[0], 0xff00ff00u);
    EXPECT_EQ(dev->StretchRect(target, nullptr, target, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->StretchRect(plain, nullptr, target, nullptr, D3DTEXF_ANISOTROPIC), D3DERR_INVALIDCALL);

    level->Release();
    drawnLevel->Release();
    texture->Release();
    drawn->Release();
    small->Release();
    plain->Release();
    opaque->Release();
    target->Release();
}

// ColorFill fills render targets and offscreen plain surfaces of the default pool in every
// format, the colour rounded into it (Wine's color_fill_test: 0xdeadbeef is 0xadfd in
// R5G6B5); compressed ones by whole 4x4 blocks of the one colour.
TEST(SurfaceCopies, ColorFillEncodesTheColourInTheSurfacesFormat)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *argb = plainSurface(dev.device, 4, 4, D3DFMT_A8R8G8B8);
    IDirect3DSurface9 *rgb565 = plainSurface(dev.device, 4, 4, D3DFMT_R5G6B5);
    IDirect3DSurface9 *dxt = plainSurface(dev.device, 10, 8, D3DFMT_DXT1);
    IDirect3DSurface9 *system = plainSurface(dev.device, 4, 4, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    ASSERT_TRUE(argb && rgb565 && dxt && system);
    ASSERT_EQ(dev->ColorFill(argb, nullptr, 0xdeadbeef), D3D_OK);
    EXPECT_EQ(firstRow(argb, 1)[0], 0xdeadbeefu);
    ASSERT_EQ(dev->ColorFill(rgb565, nullptr, 0xdeadbeef), D3D_OK);
    const RECT corner = {2, 2, 4, 4};
    ASSERT_EQ(dev->ColorFill(rgb565, &corner, 0xff0000ff), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(rgb565->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    auto at = [&](int x, int y) {
        uint16_t v;
        std::memcpy(&v, static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch + 2 * x, 2);
        return v;
    };
    EXPECT_EQ(at(0, 0), 0xadfd);
    EXPECT_EQ(at(1, 1), 0xadfd);
    EXPECT_EQ(at(2, 2), 0x001f);
    EXPECT_EQ(at(3, 3), 0x001f);
    rgb565->UnlockRect();

    // DXT1: whole blocks (the last column ending at the surface's edge), colour 0 the fill's.
    const RECT unaligned = {2, 0, 6, 4}, lastColumn = {8, 0, 10, 8};
    EXPECT_EQ(dev->ColorFill(dxt, &unaligned, 0xffffffff), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->ColorFill(dxt, nullptr, 0xffff0000), D3D_OK);
    ASSERT_EQ(dev->ColorFill(dxt, &lastColumn, 0xff00ff00), D3D_OK);
    ASSERT_EQ(dxt->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    auto colour0 = [&](int bx, int by) {
        uint16_t v;
        std::memcpy(&v, static_cast<uint8_t *>(lr.pBits) + by * lr.Pitch + 8 * bx, 2);
        return v;
    };
    EXPECT_EQ(colour0(0, 0), 0xf800);
    EXPECT_EQ(colour0(1, 1), 0xf800);
    EXPECT_EQ(colour0(2, 0), 0x07e0);
    EXPECT_EQ(colour0(2, 1), 0x07e0);
    dxt->UnlockRect();

    // Not in system memory, not a locked surface, not a texture's level that is no target.
    EXPECT_EQ(dev->ColorFill(system, nullptr, 0), D3DERR_INVALIDCALL);
    ASSERT_EQ(rgb565->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(dev->ColorFill(rgb565, nullptr, 0), D3DERR_INVALIDCALL);
    rgb565->UnlockRect();
    system->Release();
    dxt->Release();
    rgb565->Release();
    argb->Release();
}

// GetRenderTargetData into a level of a system-memory texture (a cube's face too), as
// D3D9 documents, not only into an offscreen plain surface.
TEST(SurfaceCopies, GetRenderTargetDataIntoASystemMemoryTexturesLevel)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *target = renderTarget(dev.device, 4, 4);
    ASSERT_TRUE(target);
    ASSERT_EQ(dev->ColorFill(target, nullptr, 0xff336699), D3D_OK);
    IDirect3DTexture9 *texture = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &texture, nullptr), D3D_OK);
    IDirect3DSurface9 *top = nullptr, *second = nullptr;
    texture->GetSurfaceLevel(0, &top);
    texture->GetSurfaceLevel(1, &second);
    EXPECT_EQ(dev->GetRenderTargetData(target, top), D3DERR_INVALIDCALL); // 8x8: sizes differ
    ASSERT_EQ(dev->GetRenderTargetData(target, second), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(texture->LockRect(1, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint32_t *>(lr.pBits)[0], 0xff336699u);
    EXPECT_EQ(static_cast<uint32_t *>(lr.pBits)[lr.Pitch / 4 * 3 + 3], 0xff336699u);
    // A locked level is refused.
    EXPECT_EQ(dev->GetRenderTargetData(target, second), D3DERR_INVALIDCALL);
    texture->UnlockRect(1);

    IDirect3DCubeTexture9 *cube = nullptr;
    ASSERT_EQ(dev->CreateCubeTexture(4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &cube, nullptr), D3D_OK);
    IDirect3DSurface9 *face = nullptr;
    cube->GetCubeMapSurface(D3DCUBEMAP_FACE_NEGATIVE_Z, 0, &face);
    ASSERT_EQ(dev->ColorFill(target, nullptr, 0xff00ff00), D3D_OK);
    ASSERT_EQ(dev->GetRenderTargetData(target, face), D3D_OK);
    ASSERT_EQ(cube->LockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint32_t *>(lr.pBits)[5], 0xff00ff00u);
    cube->UnlockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0);

    // A managed texture's level is no system-memory surface.
    IDirect3DTexture9 *managed = nullptr;
    ASSERT_EQ(dev->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &managed, nullptr), D3D_OK);
    IDirect3DSurface9 *managedLevel = nullptr;
    managed->GetSurfaceLevel(0, &managedLevel);
    EXPECT_EQ(dev->GetRenderTargetData(target, managedLevel), D3DERR_INVALIDCALL);

    managedLevel->Release();
    managed->Release();
    face->Release();
    cube->Release();
    top->Release();
    second->Release();
    texture->Release();
    target->Release();
}

// Offscreen plain surfaces in the formats no backend surface holds copy by whole blocks,
// unstretched.
TEST(SurfaceCopies, CompressedPlainSurfacesStretchRectUnstretched)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *from = plainSurface(dev.device, 8, 8, D3DFMT_DXT5);
    IDirect3DSurface9 *to = plainSurface(dev.device, 8, 8, D3DFMT_DXT5);
    ASSERT_TRUE(from && to);
    ASSERT_EQ(dev->ColorFill(from, nullptr, 0xff0000ff), D3D_OK);
    const RECT block = {4, 4, 8, 8}, first = {0, 0, 4, 4}, bigger = {0, 0, 8, 8};
    ASSERT_EQ(dev->StretchRect(from, &block, to, &first, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(dev->StretchRect(from, &block, to, &bigger, D3DTEXF_LINEAR), D3DERR_INVALIDCALL);
    const RECT unaligned = {1, 0, 5, 4};
    EXPECT_EQ(dev->StretchRect(from, &unaligned, to, &first, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    D3DLOCKED_RECT a, b;
    ASSERT_EQ(from->LockRect(&a, nullptr, D3DLOCK_READONLY), D3D_OK);
    ASSERT_EQ(to->LockRect(&b, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(std::memcmp(a.pBits, b.pBits, 16), 0);
    from->UnlockRect();
    to->UnlockRect();
    to->Release();
    from->Release();
}

// A depth-stencil surface copies whole into another of its size and format, depth and
// stencil, outside a scene; a draw against the copy is tested by the copied values.
TEST(SurfaceCopies, StretchRectCopiesDepthStencilSurfacesWhole)
{
    TestDevice dev(8, 8, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *automatic = nullptr, *copy = nullptr, *small = nullptr, *d16 = nullptr;
    ASSERT_EQ(dev->GetDepthStencilSurface(&automatic), D3D_OK);
    ASSERT_EQ(dev->CreateDepthStencilSurface(8, 8, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, &copy, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateDepthStencilSurface(4, 4, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, &small, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateDepthStencilSurface(8, 8, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &d16, nullptr), D3D_OK);
    // Depth 0.25 and stencil 5 on the left half, 1.0 and 0 on the right.
    const D3DRECT left = {0, 0, 4, 8};
    ASSERT_EQ(dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0), D3D_OK);
    ASSERT_EQ(dev->Clear(1, &left, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 0.25f, 5), D3D_OK);

    const RECT part = {0, 0, 4, 4};
    EXPECT_EQ(dev->StretchRect(automatic, &part, copy, &part, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->StretchRect(automatic, nullptr, small, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->StretchRect(automatic, nullptr, d16, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    IDirect3DSurface9 *back = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    EXPECT_EQ(dev->StretchRect(automatic, nullptr, back, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->BeginScene(), D3D_OK);
    EXPECT_EQ(dev->StretchRect(automatic, nullptr, copy, nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->EndScene(), D3D_OK);
    ASSERT_EQ(dev->StretchRect(automatic, nullptr, copy, nullptr, D3DTEXF_NONE), D3D_OK);
    // Cleared after the copy: the copy keeps what it was given.
    ASSERT_EQ(dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0), D3D_OK);

    ASSERT_EQ(dev->SetDepthStencilSurface(copy), D3D_OK);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 0, 0);
    dev->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    auto quad = [&](float z, DWORD color) {
        const TlVertex q[4] = {{-0.5f, -0.5f, z, 1, color}, {7.5f, -0.5f, z, 1, color},
                               {-0.5f, 7.5f, z, 1, color}, {7.5f, 7.5f, z, 1, color}};
        dev->BeginScene();
        dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
        dev->EndScene();
    };
    quad(0.5f, 0xffff0000); // behind 0.25 on the left, in front of 1.0 on the right
    std::vector<uint32_t> px = dev.readBack();
    ASSERT_EQ(px.size(), 64u);
    EXPECT_EQ(px[3 * 8 + 1] & 0xffffff, 0u);
    EXPECT_EQ(px[3 * 8 + 6] & 0xffffff, 0xff0000u);
    // The stencil came too: EQUAL 5 passes on the left only.
    dev->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
    dev->SetRenderState(D3DRS_STENCILENABLE, TRUE);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    dev->SetRenderState(D3DRS_STENCILREF, 5);
    quad(0.5f, 0xff00ff00);
    px = dev.readBack();
    EXPECT_EQ(px[5 * 8 + 2] & 0xffffff, 0x00ff00u);
    EXPECT_EQ(px[5 * 8 + 5] & 0xffffff, 0xff0000u);

    dev->SetDepthStencilSurface(automatic);
    back->Release();
    d16->Release();
    small->Release();
    copy->Release();
    automatic->Release();
}
