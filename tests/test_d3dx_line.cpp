// ID3DXLine: its states and references as Wine's d3dx9 tests record Windows', and the pixels
// of plain, wide, stippled, antialiased and transformed (near-clipped) line strips.
#include "support/test_device.h"

#include <d3dx9.h>

namespace {

constexpr UINT kSize = 64;

uint32_t at(const std::vector<uint32_t> &p, int x, int y) { return p[size_t(y) * kSize + x] & 0xFFFFFFu; }

ID3DXLine *makeLine(IDirect3DDevice9 *d)
{
    ID3DXLine *line = nullptr;
    return SUCCEEDED(D3DXCreateLine(d, &line)) ? line : nullptr;
}

} // namespace

TEST(D3DXLine, BeginSavesEveryStateAndEndPutsItBack)
{
    TestDevice dev(kSize, kSize);
    ASSERT_TRUE(dev);
    ID3DXLine *line = nullptr;
    EXPECT_EQ(D3DXCreateLine(nullptr, &line), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateLine(dev.device, nullptr), D3DERR_INVALIDCALL);
    line = makeLine(dev.device);
    ASSERT_NE(line, nullptr);
    EXPECT_EQ(line->GetDevice(nullptr), D3DERR_INVALIDCALL);
    IDirect3DDevice9 *held = nullptr;
    ASSERT_EQ(line->GetDevice(&held), D3D_OK);
    EXPECT_EQ(held, dev.device);
    EXPECT_EQ(held->Release(), 2u); // the test's and the line's

    EXPECT_EQ(line->GetWidth(), 1.0f);
    EXPECT_EQ(line->GetPattern(), 0xFFFFFFFFu);
    EXPECT_EQ(line->GetPatternScale(), 1.0f);
    EXPECT_FALSE(line->GetAntialias());
    EXPECT_FALSE(line->GetGLLines());
    EXPECT_EQ(line->SetWidth(0.0f), D3DERR_INVALIDCALL);
    EXPECT_EQ(line->SetPatternScale(-1.0f), D3DERR_INVALIDCALL);

    D3DXMATRIX world, got, identity;
    D3DXMatrixIdentity(&identity);
    D3DXMatrixIdentity(&world);
    world._11 = 0.1421f;
    world._14 = 0.4587f;
    dev->SetTransform(D3DTS_WORLD, &world);
    dev->SetFVF(D3DFVF_XYZ);
    EXPECT_EQ(line->End(), D3DERR_INVALIDCALL);
    ASSERT_EQ(line->Begin(), D3D_OK);
    EXPECT_EQ(line->Begin(), D3DERR_INVALIDCALL);
    dev->GetTransform(D3DTS_WORLD, &got);
    EXPECT_EQ(got, identity);
    ASSERT_EQ(line->End(), D3D_OK);
    dev->GetTransform(D3DTS_WORLD, &got);
    EXPECT_EQ(got, world);

    // A Draw outside Begin and End puts the states back too.
    const D3DXVECTOR2 points[2] = {{10, 10}, {30, 10}};
    dev->BeginScene();
    ASSERT_EQ(line->Draw(points, 2, 0xffff0000), D3D_OK);
    dev->EndScene();
    DWORD blend = TRUE, fvf = 0;
    dev->GetRenderState(D3DRS_ALPHABLENDENABLE, &blend);
    dev->GetFVF(&fvf);
    EXPECT_EQ(blend, DWORD(FALSE));
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZ));
    dev->GetTransform(D3DTS_WORLD, &got);
    EXPECT_EQ(got, world);
    EXPECT_EQ(line->Draw(points, 1, 0xffff0000), D3DERR_INVALIDCALL);
    EXPECT_EQ(line->Draw(nullptr, 2, 0xffff0000), D3DERR_INVALIDCALL);
    EXPECT_EQ(line->DrawTransform(nullptr, 2, &identity, 0xffff0000), D3DERR_INVALIDCALL);
    EXPECT_EQ(line->Release(), 0u);
}

TEST(D3DXLine, PlainWideStippledAndAntialiasedPixels)
{
    TestDevice dev(kSize, kSize);
    ASSERT_TRUE(dev);
    ID3DXLine *line = makeLine(dev.device);
    ASSERT_NE(line, nullptr);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
    dev->BeginScene();
    ASSERT_EQ(line->Begin(), D3D_OK);
    // Plain: a line strip's pixels, the last point's left out as D3D9 draws lines.
    const D3DXVECTOR2 plain[3] = {{10, 4}, {30, 4}, {30, 8}};
    ASSERT_EQ(line->Draw(plain, 3, 0xffff0000), D3D_OK);
    // Three pixels wide.
    line->SetWidth(3);
    const D3DXVECTOR2 wide[2] = {{10, 14}, {30, 14}};
    ASSERT_EQ(line->Draw(wide, 2, 0xff00ff00), D3D_OK);
    // Sixteen pixels on, sixteen off, two wide; the line starts between pixel centres.
    line->SetWidth(2);
    line->SetPattern(0x0000FFFF);
    const D3DXVECTOR2 dashed[2] = {{10.5f, 24}, {60.5f, 24}};
    ASSERT_EQ(line->Draw(dashed, 2, 0xff0000ff), D3D_OK);
    // Antialiased, one pixel wide: a one-pixel ramp each side.
    line->SetPattern(0xFFFFFFFF);
    line->SetWidth(1);
    line->SetAntialias(TRUE);
    const D3DXVECTOR2 smooth[2] = {{10, 34}, {30, 34}};
    ASSERT_EQ(line->Draw(smooth, 2, 0xffffffff), D3D_OK);
    ASSERT_EQ(line->End(), D3D_OK);
    dev->EndScene();
    const std::vector<uint32_t> p = dev.readBack();

    EXPECT_EQ(at(p, 10, 4), 0xff0000u);
    EXPECT_EQ(at(p, 29, 4), 0xff0000u);
    EXPECT_EQ(at(p, 30, 6), 0xff0000u);
    EXPECT_EQ(at(p, 9, 4), 0u);
    EXPECT_EQ(at(p, 20, 3), 0u);
    EXPECT_EQ(at(p, 20, 5), 0u);

    for (int y = 13; y <= 15; ++y) EXPECT_EQ(at(p, 20, y), 0x00ff00u) << y;
    EXPECT_EQ(at(p, 20, 12), 0u);
    EXPECT_EQ(at(p, 20, 16), 0u);

    for (int x : {11, 20, 26, 43, 58}) EXPECT_EQ(at(p, x, 24), 0x0000ffu) << x;
    for (int x : {27, 35, 42}) EXPECT_EQ(at(p, x, 24), 0u) << x;
    EXPECT_EQ(at(p, 20, 23), 0x0000ffu);
    EXPECT_EQ(at(p, 20, 25), 0u);

    EXPECT_EQ(at(p, 20, 34), 0xffffffu);
    for (int y : {33, 35}) {
        const int r = red(at(p, 20, y));
        EXPECT_GT(r, 100) << y; // half covered by the ramp
        EXPECT_LT(r, 160) << y;
    }
    EXPECT_EQ(at(p, 20, 32), 0u);
    EXPECT_EQ(at(p, 20, 36), 0u);
    line->Release();
}

// DrawTransform: through an orthographic matrix onto the same pixels as Draw, and a segment
// crossing the near plane drawn from where it crosses.
TEST(D3DXLine, DrawTransformProjectsAndClipsAtTheNearPlane)
{
    TestDevice dev(kSize, kSize);
    ASSERT_TRUE(dev);
    ID3DXLine *line = makeLine(dev.device);
    ASSERT_NE(line, nullptr);
    D3DXMATRIX toScreen;
    D3DXMatrixOrthoOffCenterLH(&toScreen, 0, float(kSize), float(kSize), 0, 0, 1);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
    dev->BeginScene();
    const D3DXVECTOR3 flat[2] = {{10, 30, 0.5f}, {30, 30, 0.5f}};
    ASSERT_EQ(line->DrawTransform(flat, 2, &toScreen, 0xffffff00), D3D_OK);
    const D3DXVECTOR3 crossing[2] = {{10, 40, -1}, {30, 40, 1}};
    ASSERT_EQ(line->DrawTransform(crossing, 2, &toScreen, 0xff00ffff), D3D_OK);
    dev->EndScene();
    const std::vector<uint32_t> p = dev.readBack();
    EXPECT_EQ(at(p, 10, 30), 0xffff00u);
    EXPECT_EQ(at(p, 29, 30), 0xffff00u);
    EXPECT_EQ(at(p, 9, 30), 0u);
    EXPECT_EQ(at(p, 15, 40), 0u); // behind the near plane
    EXPECT_EQ(at(p, 21, 40), 0x00ffffu);
    EXPECT_EQ(at(p, 29, 40), 0x00ffffu);
    line->Release();
}
