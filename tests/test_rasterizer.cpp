// The rasteriser through the public API: D3D9's pixel centres and top-left rule, no
// pixel drawn twice or missed across shared edges, depth test, culling, fill and shade
// modes, clipping, and the same bits for any number of threads.
#include "backends/cpu/cpu_resources.h"
#include "backends/cpu/pixel_span.h"
#include "support/test_device.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <hwy/targets.h>

namespace {

// Additive blending of a small grey: a pixel drawn n times holds n * 0x10.
void countCoverage(TestDevice &dev)
{
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
    dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
}

constexpr DWORD kStep = 0xff101010;

int timesDrawn(uint32_t pixel) { return blue(pixel) / 0x10; }

TlVertex tl(float x, float y, DWORD c = kStep, float z = 0.5f) { return TlVertex{x, y, z, 1.0f, c}; }

} // namespace

TEST(Rasterizer, AxisAlignedQuadCoversPixelCentresTopLeftInclusive)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    countCoverage(dev);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    // Edges exactly on pixel centres: x = 2 and y = 3 are in, x = 6 and y = 7 are out.
    TlVertex quad[4] = {tl(2, 3), tl(6, 3), tl(2, 7), tl(6, 7)};
    ASSERT_EQ(dev.drawTl(D3DPT_TRIANGLESTRIP, 2, quad), D3D_OK);
    dev->EndScene();
    const std::vector<uint32_t> px = dev.readBack();
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool inside = x >= 2 && x < 6 && y >= 3 && y < 7;
            EXPECT_EQ(timesDrawn(px[y * 16 + x]), inside ? 1 : 0) << x << "," << y;
        }
}

TEST(Rasterizer, PixelCentreOnATopEdgeIsDrawnOnABottomEdgeIsNot)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    countCoverage(dev);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    // A triangle pointing down with its flat top edge on y = 4: row 4 is drawn.
    TlVertex down[3] = {tl(2, 4), tl(10, 4), tl(6, 8)};
    dev.drawTl(D3DPT_TRIANGLELIST, 1, down);
    dev->EndScene();
    std::vector<uint32_t> px = dev.readBack();
    EXPECT_EQ(timesDrawn(px[4 * 16 + 6]), 1);
    EXPECT_EQ(timesDrawn(px[3 * 16 + 6]), 0);
    // A triangle pointing up with its flat bottom edge on y = 12: row 12 is not drawn.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    TlVertex up[3] = {tl(6, 8), tl(10, 12), tl(2, 12)};
    dev.drawTl(D3DPT_TRIANGLELIST, 1, up);
    dev->EndScene();
    px = dev.readBack();
    EXPECT_EQ(timesDrawn(px[11 * 16 + 6]), 1);
    EXPECT_EQ(timesDrawn(px[12 * 16 + 6]), 0);
}

TEST(Rasterizer, StripFanAndQuadGridDrawEachPixelOnce)
{
    TestDevice dev(64, 64);
    ASSERT_TRUE(dev);
    countCoverage(dev);

    // A strip over a band with vertices off the pixel grid.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    std::vector<TlVertex> strip;
    for (int i = 0; i <= 10; ++i) {
        strip.push_back(tl(3.3f + i * 5.7f, 10.25f + (i % 3) * 0.5f));
        strip.push_back(tl(3.3f + i * 5.7f + 0.37f * (i % 2), 30.6f));
    }
    ASSERT_EQ(dev.drawTl(D3DPT_TRIANGLESTRIP, UINT(strip.size() - 2), strip.data()), D3D_OK);
    dev->EndScene();
    std::vector<uint32_t> px = dev.readBack();
    int drawn = 0;
    for (uint32_t p : px) {
        ASSERT_LE(timesDrawn(p), 1);
        drawn += timesDrawn(p);
    }
    EXPECT_GT(drawn, 900);
    for (int y = 12; y < 30; ++y)
        for (int x = 5; x < 58; ++x) EXPECT_EQ(timesDrawn(px[y * 64 + x]), 1) << "hole at " << x << "," << y;

    // A fan round an off-grid centre.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    std::vector<TlVertex> fan = {tl(31.7f, 32.2f)};
    for (int i = 0; i <= 16; ++i) {
        const float a = 2.0f * 3.14159265f * float(i % 16) / 16.0f;
        fan.push_back(tl(31.7f + 20.3f * std::cos(a), 32.2f + 20.3f * std::sin(a)));
    }
    ASSERT_EQ(dev.drawTl(D3DPT_TRIANGLEFAN, 16, fan.data()), D3D_OK);
    dev->EndScene();
    px = dev.readBack();
    for (uint32_t p : px) ASSERT_LE(timesDrawn(p), 1);
    for (int y = 20; y < 44; ++y)
        for (int x = 20; x < 44; ++x) EXPECT_EQ(timesDrawn(px[y * 64 + x]), 1) << "hole at " << x << "," << y;

    // A 2x2 grid of quads sharing edges at x = 20.5 and y = 20 (on pixel centres).
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    const float xs[3] = {4.25f, 20.5f, 37.75f}, ys[3] = {3.6f, 20.0f, 35.1f};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            TlVertex q[4] = {tl(xs[i], ys[j]), tl(xs[i + 1], ys[j]), tl(xs[i], ys[j + 1]), tl(xs[i + 1], ys[j + 1])};
            dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
        }
    dev->EndScene();
    px = dev.readBack();
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool inside = x >= 5 && x <= 37 && y >= 4 && y <= 35;
            EXPECT_EQ(timesDrawn(px[y * 64 + x]), inside ? 1 : 0) << x << "," << y;
        }
}

// Non-indexed draws of more primitives than the CPU backend takes at a time (it draws a
// long one in chunks, for its memory): the picture of one draw, a strip's windings kept
// from chunk to chunk, every point and line drawn once.
TEST(Rasterizer, LongDrawsAreDrawnWhole)
{
    TestDevice dev(256, 160);
    ASSERT_TRUE(dev);
    countCoverage(dev);
    // A strip of 40,000 sliver triangles across the band 10.3 < y < 60.3: culled all or none.
    std::vector<TlVertex> strip;
    const int columns = 20000;
    for (int i = 0; i <= columns; ++i) {
        const float x = -0.7f + 257.4f * float(i) / columns;
        strip.push_back(tl(x, 10.3f));
        strip.push_back(tl(x, 60.3f));
    }
    int coveredWith[2] = {};
    const D3DCULL culls[2] = {D3DCULL_CW, D3DCULL_CCW};
    for (int c = 0; c < 2; ++c) {
        dev->SetRenderState(D3DRS_CULLMODE, culls[c]);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        ASSERT_EQ(dev.drawTl(D3DPT_TRIANGLESTRIP, UINT(strip.size() - 2), strip.data()), D3D_OK);
        dev->EndScene();
        const std::vector<uint32_t> px = dev.readBack();
        for (int y = 0; y < 160; ++y)
            for (int x = 0; x < 256; ++x) {
                const int n = timesDrawn(px[size_t(y) * 256 + x]);
                ASSERT_LE(n, 1) << x << "," << y;
                if (y < 11 || y > 60) ASSERT_EQ(n, 0) << x << "," << y;
                coveredWith[c] += n;
            }
    }
    EXPECT_EQ(coveredWith[0] + coveredWith[1], 256 * 50); // one cull mode drew the band, the other nothing
    EXPECT_TRUE(coveredWith[0] == 0 || coveredWith[1] == 0);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);

    // 20,480 points, one on each pixel of rows 70-149, and as many one-pixel lines on rows 0-79.
    std::vector<TlVertex> points, lines;
    for (int y = 0; y < 80; ++y)
        for (int x = 0; x < 256; ++x) {
            points.push_back(tl(float(x), float(70 + y)));
            lines.push_back(tl(float(x), float(y)));
            lines.push_back(tl(float(x) + 1.0f, float(y)));
        }
    const D3DPRIMITIVETYPE types[2] = {D3DPT_POINTLIST, D3DPT_LINELIST};
    dev->SetRenderState(D3DRS_LASTPIXEL, FALSE); // a line's end is the next one's start
    for (int t = 0; t < 2; ++t) {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        ASSERT_EQ(dev.drawTl(types[t], 20480, t ? lines.data() : points.data()), D3D_OK);
        dev->EndScene();
        const std::vector<uint32_t> px = dev.readBack();
        const int top = t ? 0 : 70;
        for (int y = 0; y < 160; ++y)
            for (int x = 0; x < 256; ++x)
                ASSERT_EQ(timesDrawn(px[size_t(y) * 256 + x]), y >= top && y < top + 80 ? 1 : 0)
                    << (t ? "lines " : "points ") << x << "," << y;
    }
}

TEST(Rasterizer, DepthTestFunctionsAndWriteMask)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    auto quad = [&](float z, DWORD color) {
        TlVertex q[4] = {tl(0, 0, color, z), tl(8, 0, color, z), tl(0, 8, color, z), tl(8, 8, color, z)};
        dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    };
    auto centre = [&] { return dev.readBack()[4 * 8 + 4] & 0xffffff; };

    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    quad(0.25f, 0xffff0000); // near, red
    quad(0.75f, 0xff00ff00); // far, green: fails LESSEQUAL
    dev->EndScene();
    EXPECT_EQ(centre(), 0xff0000u);

    dev->SetRenderState(D3DRS_ZFUNC, D3DCMP_GREATER);
    dev->BeginScene();
    quad(0.75f, 0xff00ff00);
    dev->EndScene();
    EXPECT_EQ(centre(), 0x00ff00u);

    dev->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    dev->SetRenderState(D3DRS_ZWRITEENABLE, FALSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    quad(0.75f, 0xff00ff00);
    quad(0.9f, 0xff0000ff); // passes: 0.75 was never written
    dev->EndScene();
    EXPECT_EQ(centre(), 0x0000ffu);

    dev->SetRenderState(D3DRS_ZWRITEENABLE, TRUE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 0.5f, 0);
    dev->BeginScene();
    quad(0.9f, 0xffffff00); // behind the cleared depth, but the test is off
    dev->EndScene();
    EXPECT_EQ(centre(), 0xffff00u);
}

TEST(Rasterizer, CullModes)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    TlVertex cw[3] = {tl(0, 0, 0xffffffff), tl(8, 0, 0xffffffff), tl(0, 8, 0xffffffff)};  // clockwise on screen
    TlVertex ccw[3] = {tl(0, 0, 0xffffffff), tl(0, 8, 0xffffffff), tl(8, 0, 0xffffffff)};
    auto drawn = [&](const TlVertex *t) {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        dev.drawTl(D3DPT_TRIANGLELIST, 1, t);
        dev->EndScene();
        return (dev.readBack()[1 * 8 + 1] & 0xffffff) != 0;
    };
    // Default D3DCULL_CCW removes counter-clockwise triangles.
    EXPECT_TRUE(drawn(cw));
    EXPECT_FALSE(drawn(ccw));
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW);
    EXPECT_FALSE(drawn(cw));
    EXPECT_TRUE(drawn(ccw));
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    EXPECT_TRUE(drawn(cw));
    EXPECT_TRUE(drawn(ccw));
}

TEST(Rasterizer, WireframeDrawsTheOutlineOnly)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_FILLMODE, D3DFILL_WIREFRAME);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    TlVertex t[3] = {tl(2, 2, 0xffffffff), tl(28, 2, 0xffffffff), tl(2, 28, 0xffffffff)};
    dev.drawTl(D3DPT_TRIANGLELIST, 1, t);
    dev->EndScene();
    const std::vector<uint32_t> px = dev.readBack();
    EXPECT_NE(px[2 * 32 + 10] & 0xffffff, 0u); // on the top edge
    EXPECT_NE(px[10 * 32 + 2] & 0xffffff, 0u); // on the left edge
    EXPECT_EQ(px[8 * 32 + 8] & 0xffffff, 0u);  // inside
}

TEST(Rasterizer, FlatShadingTakesTheFirstVertex)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    TlVertex t[3] = {tl(0, 0, 0xff00ff00), tl(16, 0, 0xffff0000), tl(0, 16, 0xff0000ff)};
    dev.drawTl(D3DPT_TRIANGLELIST, 1, t);
    dev->EndScene();
    const std::vector<uint32_t> px = dev.readBack();
    EXPECT_EQ(px[1 * 16 + 12] & 0xffffff, 0x00ff00u);
    EXPECT_EQ(px[12 * 16 + 1] & 0xffffff, 0x00ff00u);
    // Gouraud interpolates instead.
    dev->SetRenderState(D3DRS_SHADEMODE, D3DSHADE_GOURAUD);
    dev->BeginScene();
    dev.drawTl(D3DPT_TRIANGLELIST, 1, t);
    dev->EndScene();
    EXPECT_GT(red(dev.readBack()[1 * 16 + 12]), 0x80);
}

TEST(Rasterizer, GouraudColoursArePerspectiveCorrect)
{
    // A quad whose right side is four times as far (rhw 1/4): halfway across the screen is
    // only a fifth of the way along the quad, so the colour there is 0.2 of the right one.
    TestDevice dev(64, 8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    TlVertex q[4] = {{0, 0, 0.5f, 1.0f, 0xff000000}, {64, 0, 0.5f, 0.25f, 0xffff0000},
                     {0, 8, 0.5f, 1.0f, 0xff000000}, {64, 8, 0.5f, 0.25f, 0xffff0000}};
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    dev->EndScene();
    const uint32_t mid = dev.readBack()[4 * 64 + 32];
    EXPECT_NEAR(red(mid), 0.2 * 255, 1.5);
}

TEST(Rasterizer, ScissorAndViewportBoundTheDrawing)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    RECT sc = {4, 4, 8, 8};
    dev->SetScissorRect(&sc);
    dev->SetRenderState(D3DRS_SCISSORTESTENABLE, TRUE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    TlVertex q[4] = {tl(0, 0, 0xffffffff), tl(16, 0, 0xffffffff), tl(0, 16, 0xffffffff), tl(16, 16, 0xffffffff)};
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    dev->EndScene();
    std::vector<uint32_t> px = dev.readBack();
    int count = 0;
    for (uint32_t p : px) count += (p & 0xffffff) != 0;
    EXPECT_EQ(count, 16);
    EXPECT_NE(px[5 * 16 + 5] & 0xffffff, 0u);
}

TEST(Rasterizer, TrianglesCrossingTheNearPlaneAreClipped)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    D3DXMATRIX proj;
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 2, 1.0f, 1.0f, 100.0f);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    struct V {
        float x, y, z;
        DWORD c;
    };
    // A floor running from behind the camera (z = -10) to z = 50: it must be drawn in
    // front of the near plane only, with no garbage from the part behind the eye.
    V floor[4] = {{-5, -1, -10, 0xffffffff}, {5, -1, -10, 0xffffffff}, {-5, -1, 50, 0xffffffff}, {5, -1, 50, 0xffffffff}};
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    ASSERT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floor, sizeof(V)), D3D_OK);
    dev->EndScene();
    std::vector<uint32_t> px = dev.readBack();
    EXPECT_NE(px[31 * 32 + 16] & 0xffffff, 0u); // bottom of the screen: the floor
    EXPECT_EQ(px[4 * 32 + 16] & 0xffffff, 0u);  // top of the screen: sky
    // Entirely behind the eye: nothing.
    V behind[3] = {{-1, 0, -5, 0xffffffff}, {1, 0, -5, 0xffffffff}, {0, 1, -5, 0xffffffff}};
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, behind, sizeof(V));
    dev->EndScene();
    px = dev.readBack();
    for (uint32_t p : px) EXPECT_EQ(p & 0xffffff, 0u);
}

TEST(Rasterizer, LinesAndPoints)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    TlVertex line[2] = {tl(2, 5, 0xffffffff), tl(12, 5, 0xffffffff)};
    dev.drawTl(D3DPT_LINELIST, 1, line);
    TlVertex point = tl(9, 11, 0xffffffff);
    dev.drawTl(D3DPT_POINTLIST, 1, &point);
    dev->EndScene();
    std::vector<uint32_t> px = dev.readBack();
    for (int x = 2; x < 12; ++x) EXPECT_NE(px[5 * 16 + x] & 0xffffff, 0u) << x;
    EXPECT_EQ(px[4 * 16 + 6] & 0xffffff, 0u);
    EXPECT_EQ(px[6 * 16 + 6] & 0xffffff, 0u);
    int points = 0;
    for (int y = 8; y < 16; ++y)
        for (int x = 0; x < 16; ++x) points += (px[y * 16 + x] & 0xffffff) != 0;
    EXPECT_EQ(points, 1);
    EXPECT_NE(px[11 * 16 + 9] & 0xffffff, 0u);
}

// Pre-transformed vertices are never clipped, and D3D9 draws what of them falls on the
// target however far the others lie (Windows does at x = 1e6): a triangle and a line reaching
// x = 1e6 and 1e20 draw their visible part, each pixel its colour interpolated across the
// whole primitive (green from 0 at y = 0 to 255 at y = 16; perspective-correct with rhw 1/2
// at the far vertex), and one far out on every side covers the whole target. The
// rasteriser's fixed-point range lies far inside: they are cut to the target first.
TEST(Rasterizer, PretransformedPrimitivesFarOffScreenDrawTheirVisiblePart)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE); // each draw on its own, whatever depth the last left
    for (float far : {1e6f, 1e20f}) {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        TlVertex triangle[3] = {{0, 0, 0.5f, 1.0f, 0xff000000}, {far, 0, 0.5f, 0.5f, 0xff000000},
                                {0, 16, 0.5f, 1.0f, 0xff00ff00}};
        ASSERT_EQ(dev.drawTl(D3DPT_TRIANGLELIST, 1, triangle), D3D_OK);
        dev->EndScene();
        std::vector<uint32_t> px = dev.readBack();
        int wrong = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                if (std::abs(int(green(px[y * 16 + x])) - int(std::lround(255.0 * (y + 0.0) / 16.0))) > 1 ||
                    (px[y * 16 + x] >> 24) == 0 || blue(px[y * 16 + x]) != 0)
                    ++wrong;
        EXPECT_EQ(wrong, 0) << far;

        // (The Vulkan backend does not draw these two yet: README, "Not yet on the Vulkan backend".)
        const char *backend = std::getenv("D3D9EMU_BACKEND");
        if (backend && std::strcmp(backend, "vulkan") == 0) continue;
        // A triangle far out on every side: cut on both axes, the whole target covered (the
        // cuts land on the cut box exactly: interpolating between 3e30s misses it by more
        // than the fixed-point range, which the asan preset's UBSan would report).
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        const float huge = far * 3e10f; // 3e16 and 3e30
        TlVertex around[3] = {tl(-huge, -huge, 0xffffffff), tl(huge, -huge, 0xffffffff), tl(0, huge, 0xffffffff)};
        ASSERT_EQ(dev.drawTl(D3DPT_TRIANGLELIST, 1, around), D3D_OK);
        dev->EndScene();
        px = dev.readBack();
        int covered = 0;
        for (uint32_t p : px) covered += (p & 0xffffff) == 0xffffff;
        EXPECT_EQ(covered, 256) << far;

        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        TlVertex line[2] = {tl(2, 8, 0xffffffff), tl(far, 8, 0xffffffff)};
        ASSERT_EQ(dev.drawTl(D3DPT_LINELIST, 1, line), D3D_OK);
        dev->EndScene();
        px = dev.readBack();
        for (int x = 2; x < 16; ++x) EXPECT_NE(px[8 * 16 + x] & 0xffffff, 0u) << far << " " << x;
        EXPECT_EQ(px[8 * 16 + 1] & 0xffffff, 0u);
        EXPECT_EQ(px[7 * 16 + 8] & 0xffffff, 0u);
    }
}

namespace {

std::vector<uint32_t> renderLitCylinder(const char *threads, bool blendOneZero = false)
{
    ScopedEnv env("D3D9EMU_THREADS", threads);
    TestDevice dev(256, 192);
    if (!dev) return {};
    struct V {
        float x, y, z, nx, ny, nz;
    };
    std::vector<V> v;
    for (int i = 0; i < 50; ++i) {
        const float t = 2 * D3DX_PI * i / 49;
        v.push_back({std::sin(t), -1, std::cos(t), std::sin(t), 0, std::cos(t)});
        v.push_back({std::sin(t), 1, std::cos(t), std::sin(t), 0, std::cos(t)});
    }
    D3DXMATRIX world, view, proj;
    D3DXMatrixRotationX(&world, 0.7f);
    D3DXVECTOR3 eye(0, 3, -5), at(0, 0, 0), up(0, 1, 0);
    D3DXMatrixLookAtLH(&view, &eye, &at, &up);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, 4.0f / 3, 1, 100);
    dev->SetTransform(D3DTS_WORLD, &world);
    dev->SetTransform(D3DTS_VIEW, &view);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    D3DMATERIAL9 m = {};
    m.Diffuse = m.Ambient = {1, 1, 0, 1};
    dev->SetMaterial(&m);
    D3DLIGHT9 l = {};
    l.Type = D3DLIGHT_DIRECTIONAL;
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0.3f, -0.5f, 0.8f};
    dev->SetLight(0, &l);
    dev->LightEnable(0, TRUE);
    dev->SetRenderState(D3DRS_AMBIENT, 0x00202020);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    if (blendOneZero) {
        dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
        dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
        dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ZERO);
    }
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff0000ff, 1.0f, 0);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 98, v.data(), sizeof(V));
    dev->EndScene();
    return dev.readBack();
}

struct V { // a cloud triangle's corner
    float x, y, z;
    D3DCOLOR color;
};

// The triangle clouds' camera and states, blended without a depth test, and the scene begun.
void beginCloud(TestDevice &dev)
{
    D3DXMATRIX view, proj;
    D3DXVECTOR3 eye(0, 0, -3), at(0, 0, 0), up(0, 1, 0);
    D3DXMatrixLookAtLH(&view, &eye, &at, &up);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 2, 4.0f / 3, 0.5f, 100);
    dev->SetTransform(D3DTS_VIEW, &view);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
    dev->BeginScene();
}

// Thousands of overlapping, blended triangles (many cross the near plane and are clipped,
// some are culled), without a depth test: the picture depends on their order.
std::vector<uint32_t> renderTriangleCloud(const char *threads)
{
    ScopedEnv env("D3D9EMU_THREADS", threads);
    TestDevice dev(160, 120);
    if (!dev) return {};
    std::vector<V> v;
    uint32_t seed = 7;
    auto unit = [&] { return float((seed = seed * 1664525u + 1013904223u) >> 8) / float(1 << 24); };
    for (int i = 0; i < 3 * 6000; ++i)
        v.push_back({unit() * 6 - 3, unit() * 4.5f - 2.25f, unit() * 6 - 1, 0x60000000u | (seed & 0xFFFFFFu)});
    beginCloud(dev);
    dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(v.size() / 3), v.data(), sizeof(V));
    dev->EndScene();
    return dev.readBack();
}

// 22,000 triangles of the cloud's kind drawn from an index buffer (more indices than one
// thread copies alone), their vertices after 100 unused ones that BaseVertexIndex skips;
// or, with `expanded`, the same triangles' vertices one after another, not indexed.
std::vector<uint32_t> renderIndexedCloud(const char *threads, bool index32, bool expanded = false)
{
    ScopedEnv env("D3D9EMU_THREADS", threads);
    TestDevice dev(160, 120);
    if (!dev) return {};
    constexpr int kSkipped = 100, kVertices = 20000, kTriangles = 22000;
    std::vector<V> v(kSkipped, V{0, 0, 0, 0});
    uint32_t seed = 11;
    auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    auto unit = [&] { return float(next() >> 8) / float(1 << 24); };
    for (int i = 0; i < kVertices; ++i)
        v.push_back({unit() * 6 - 3, unit() * 4.5f - 2.25f, unit() * 6 - 1, 0x60000000u | (seed & 0xFFFFFFu)});
    std::vector<uint32_t> indices;
    for (int i = 0; i < 3 * kTriangles; ++i) indices.push_back(next() % kVertices);
    beginCloud(dev);
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    if (expanded) {
        std::vector<V> list;
        for (uint32_t i : indices) list.push_back(v[kSkipped + i]);
        dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, kTriangles, list.data(), sizeof(V));
    } else {
        void *p = nullptr;
        if (FAILED(dev->CreateVertexBuffer(UINT(v.size() * sizeof(V)), 0, D3DFVF_XYZ | D3DFVF_DIFFUSE, D3DPOOL_MANAGED,
                                           &vb, nullptr)) ||
            FAILED(dev->CreateIndexBuffer(UINT(indices.size() * (index32 ? 4 : 2)), 0,
                                          index32 ? D3DFMT_INDEX32 : D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib, nullptr)))
            return {};
        vb->Lock(0, 0, &p, 0);
        std::memcpy(p, v.data(), v.size() * sizeof(V));
        vb->Unlock();
        ib->Lock(0, 0, &p, 0);
        for (size_t i = 0; i < indices.size(); ++i)
            if (index32) static_cast<uint32_t *>(p)[i] = indices[i];
            else static_cast<uint16_t *>(p)[i] = uint16_t(indices[i]);
        ib->Unlock();
        dev->SetStreamSource(0, vb, 0, sizeof(V));
        dev->SetIndices(ib);
        dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, kSkipped, 0, kVertices, 0, kTriangles);
    }
    dev->EndScene();
    std::vector<uint32_t> picture = dev.readBack();
    if (vb) vb->Release();
    if (ib) ib->Release();
    return picture;
}

// The picture `render` draws with one thread, checked to be the same with several.
template <class Render>
std::vector<uint32_t> sameOnAnyThreadCount(Render render, const char *more, const char *many)
{
    const std::vector<uint32_t> one = render("1");
    EXPECT_FALSE(one.empty());
    EXPECT_EQ(one, render(more)) << more << " threads";
    EXPECT_EQ(one, render(many)) << many << " threads";
    return one;
}

} // namespace

TEST(Rasterizer, SameBitsWhenThreadsSetUpTrianglesTogether)
{
    // 6000 triangles: enough that every thread sets up a share of them.
    const std::vector<uint32_t> one = sameOnAnyThreadCount(renderTriangleCloud, "2", "5");
    int lit = 0;
    for (uint32_t p : one) lit += (p & 0xFFFFFF) != 0;
    EXPECT_GT(lit, int(one.size()) * 3 / 4); // the triangles cover most of the target
}

TEST(Rasterizer, LargeIndexedDrawsReadTheVerticesTheirIndicesName)
{
    // Indices copied by several threads, BaseVertexIndex added: the same picture as the
    // triangles' vertices drawn one after another, for both index sizes.
    const std::vector<uint32_t> expanded = renderIndexedCloud("1", false, true);
    ASSERT_FALSE(expanded.empty());
    for (bool index32 : {false, true}) {
        const std::vector<uint32_t> one =
            sameOnAnyThreadCount([&](const char *t) { return renderIndexedCloud(t, index32); }, "2", "5");
        EXPECT_EQ(one, expanded) << (index32 ? "32" : "16") << "-bit indices";
    }
    int lit = 0;
    for (uint32_t p : expanded) lit += (p & 0xFFFFFF) != 0;
    EXPECT_GT(lit, int(expanded.size()) * 3 / 4);
}

TEST(Rasterizer, SameBitsForOneOrManyThreads)
{
    const std::vector<uint32_t> one = sameOnAnyThreadCount([](const char *t) { return renderLitCylinder(t); }, "4", "7");
    int yellow = 0;
    for (uint32_t p : one) yellow += red(p) > 0x20 && blue(p) < 0x40;
    EXPECT_GT(yellow, 2000); // the cylinder is there
}

TEST(Rasterizer, EveryInstructionSetGivesTheSameBits)
{
    // The pixel spans run on SIMD lanes chosen at run time; each target Highway built
    // must give the picture the others give, bit for bit.
    const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
    ASSERT_FALSE(targets.empty());
    std::vector<uint32_t> first;
    for (int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        const std::vector<uint32_t> picture = renderLitCylinder("2");
        if (first.empty()) first = picture;
        else EXPECT_EQ(picture, first) << "target " << hwy::TargetName(target);
    }
    hwy::SetSupportedTargetsForTest(0);
    std::printf("compared %zu instruction sets\n", targets.size());
}

TEST(Rasterizer, FastAndGeneralPixelPathsAgree)
{
    // Blending ONE/ZERO writes what no blending writes, but through the general path.
    const std::vector<uint32_t> fast = renderLitCylinder("1");
    const std::vector<uint32_t> general = renderLitCylinder("1", true);
    ASSERT_FALSE(fast.empty());
    EXPECT_EQ(fast, general);
}

TEST(Rasterizer, BlendedRunsAreOneResultOnEveryInstructionSet)
{
    // Every blend factor pair and operation, with write masks and depth tests, through
    // shadeSpan() on each instruction set: the same bits on all of them, each pixel within
    // one step of a byte of what mergePixel() makes of the colour in double precision, and
    // the depth test and written depth exactly the scalar path's.
    using namespace d3d9emu::backend::cpu;
    uint32_t seed = 12345;
    auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    auto unit = [&] { return float(next() >> 8) / float(1 << 24) * 1.2f - 0.1f; }; // a little outside [0, 1]
    // Runs of every vector width the span path picks, whole lane groups and remainders.
    const int counts[] = {1, 3, 4, 5, 8, 11, 16, 37};
    const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
    int checked = 0;
    for (int alpha = 0; alpha < 2; ++alpha) // X8R8G8B8 and A8R8G8B8
    for (int src = D3DBLEND_ZERO; src <= D3DBLEND_INVBLENDFACTOR; ++src)
        for (int dst = D3DBLEND_ZERO; dst <= D3DBLEND_INVBLENDFACTOR; ++dst)
            for (int op = D3DBLENDOP_ADD; op <= D3DBLENDOP_MAX; ++op) {
                SpanJob job{};
                const int count = counts[(src * 7 + dst * 3 + op) % 8];
                std::vector<uint32_t> pixels(count), depth(count);
                for (uint32_t &p : pixels) p = next();
                for (uint32_t &d : depth) d = next();
                job.count = count;
                job.e[0] = 1000, job.e[1] = 2000; // inside, varying along the run
                job.step[0] = 7, job.step[1] = -11;
                job.invArea = 1.0 / 6000.0;
                job.z[0] = 0.2, job.z[1] = 0.9, job.z[2] = 0.5;
                job.depthMax = 0xFFFFFF;
                job.depthFunc = D3DCMPFUNC(D3DCMP_NEVER + (src + dst + op) % 8);
                job.depthWrite = op % 2 == 0;
                job.perspective = src % 2 == 0;
                job.w = 0.75f, job.wStep = 0.01f;
                for (int ch = 0; ch < 8; ++ch) {
                    job.colorBase[ch] = unit() * (job.perspective ? job.w : 1.0f);
                    job.colorStep[ch] = (unit() - 0.5f) * 0.02f;
                }
                job.merge.alpha = alpha == 1;
                job.merge.specular = (dst + op) % 2 == 0;
                job.merge.blend = true;
                job.merge.srcBlend = D3DBLEND(src);
                job.merge.destBlend = D3DBLEND(dst);
                job.merge.blendOp = D3DBLENDOP(op);
                // The alpha channel by the colour's factors, or by others (separate alpha blending).
                const bool separate = (src + dst) % 2 == 0;
                job.merge.srcBlendAlpha = D3DBLEND(separate ? dst : src);
                job.merge.destBlendAlpha = D3DBLEND(separate ? src : dst);
                job.merge.blendOpAlpha = separate ? D3DBLENDOP(D3DBLENDOP_MAX + D3DBLENDOP_ADD - op) : D3DBLENDOP(op);
                for (double &c : job.merge.constant) c = double(next() & 0xFF) / 255.0;
                job.merge.keep = op == D3DBLENDOP_MIN ? 0x0000FF00u : 0;

                // The double-precision merge and the scalar depth path.
                std::vector<uint32_t> expected = pixels, expectedDepth = depth;
                for (int x = 0; x < count; ++x) {
                    const double e[3] = {job.e[0] + job.step[0] * x, job.e[1] + job.step[1] * x, 0};
                    const uint32_t q = quantizeDepth(interpolateDepth(e, job.invArea, job.z), job.depthMax);
                    if (!depthPasses(job.depthFunc, q, depth[x] & job.depthMax)) continue;
                    if (job.depthWrite) expectedDepth[x] = (depth[x] & ~job.depthMax) | q;
                    const double w = job.perspective ? double(job.w) + double(job.wStep) * x : 1.0;
                    double color[8];
                    for (int ch = 0; ch < 8; ++ch) color[ch] = (job.colorBase[ch] + double(job.colorStep[ch]) * x) / w;
                    expected[x] = mergePixel(pixels[x], color, job.merge);
                }
                std::vector<uint32_t> first;
                for (int64_t target : targets) {
                    hwy::SetSupportedTargetsForTest(target);
                    std::vector<uint32_t> out = pixels, outDepth = depth;
                    job.color = out.data();
                    job.depth = outDepth.data();
                    shadeSpan(job);
                    const std::string where = std::string(hwy::TargetName(target)) + " src " + std::to_string(src) +
                                              " dst " + std::to_string(dst) + " op " + std::to_string(op);
                    ASSERT_EQ(outDepth, expectedDepth) << where;
                    if (first.empty()) first = out;
                    ASSERT_EQ(out, first) << where;
                    for (int x = 0; x < count; ++x)
                        for (int shift = 0; shift < 32; shift += 8) {
                            const int got = int(out[size_t(x)] >> shift & 0xFF);
                            const int want = int(expected[size_t(x)] >> shift & 0xFF);
                            ASSERT_LE(std::abs(got - want), 1) << where << " pixel " << x << " shift " << shift;
                        }
                    ++checked;
                }
            }
    hwy::SetSupportedTargetsForTest(0);
    std::printf("checked %d blended runs on %zu instruction sets\n", checked, targets.size());
}

TEST(Rasterizer, DeferredClearsEndAsImmediateClearsWould)
{
    // Clears that keep bits (a depth clear keeps the stencil), clears that keep none, tiles
    // written and drawn into between them, and the memory settled now and then: always
    // the pixels of clears applied to every pixel at once.
    using namespace d3d9emu::backend;
    SurfaceDesc desc;
    desc.width = 3 * cpu::kTileSize + 5, desc.height = 2 * cpu::kTileSize + 7;
    desc.format = D3DFMT_D24S8, desc.depthStencil = true;
    cpu::CpuSurface surface(desc);
    const unsigned tilesX = 4, tilesY = 3;
    std::vector<uint32_t> model(size_t(desc.width) * desc.height, 0);
    uint32_t seed = 99;
    auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    auto memory = [&] {
        std::vector<uint32_t> m(model.size());
        std::memcpy(m.data(), surface.pixels32(), m.size() * 4);
        return m;
    };
    const uint32_t keeps[] = {0, 0xFF000000u, 0x00FFFFFFu, 0xFF00FF00u, 0x0000FFFFu};
    for (int step = 0; step < 3000; ++step) {
        const unsigned what = next() % 16;
        if (what < 5) {
            const uint32_t keep = keeps[next() % 5], value = next() & ~keep;
            surface.clear(value, keep);
            for (uint32_t &p : model) p = (p & keep) | value;
        } else if (what < 15) { // a draw: the tile is written, then some of its pixels
            const unsigned tx = next() % tilesX, ty = next() % tilesY;
            surface.writeTile(tx, ty);
            for (int k = 0; k < 20; ++k) {
                const unsigned x = tx * cpu::kTileSize + next() % cpu::kTileSize;
                const unsigned y = ty * cpu::kTileSize + next() % cpu::kTileSize;
                if (x >= desc.width || y >= desc.height) continue;
                const uint32_t v = next();
                surface.pixels32()[size_t(y) * desc.width + x] = v;
                model[size_t(y) * desc.width + x] = v;
            }
        } else {
            surface.settle();
            EXPECT_FALSE(surface.clearPending());
            ASSERT_EQ(memory(), model) << "step " << step;
        }
    }
    surface.settle();
    EXPECT_EQ(memory(), model);
}

TEST(Rasterizer, ClearsOfTheWholeTargetMeetLaterDrawsAndReads)
{
    // A target of several tiles: the stencil survives depth-only clears in tiles drawn
    // into and tiles not, a rectangle clear and a line meet the full clear before them,
    // and the copy read back sees every pixel.
    TestDevice dev(200, 140, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    auto rect = [&](float x0, float y0, float x1, float y1, DWORD color) {
        const TlVertex q[4] = {{x0 - 0.5f, y0 - 0.5f, 0.5f, 1, color}, {x1 - 0.5f, y0 - 0.5f, 0.5f, 1, color},
                               {x0 - 0.5f, y1 - 0.5f, 0.5f, 1, color}, {x1 - 0.5f, y1 - 0.5f, 0.5f, 1, color}};
        dev->BeginScene();
        dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
        dev->EndScene();
    };
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0xff000000, 1, 0);
    // Stencil 1 in the left half (two tiles wide and more), by a draw.
    dev->SetRenderState(D3DRS_STENCILENABLE, TRUE);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_REPLACE);
    dev->SetRenderState(D3DRS_STENCILREF, 1);
    rect(0, 0, 100, 140, 0xff101010);
    // Depth-only clears keep it; a colour clear in between, and one of only the stencil on the bottom rows.
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 0.5f, 0);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000080, 1, 0);
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    const D3DRECT bottom = {0, 130, 200, 140};
    dev->Clear(1, &bottom, D3DCLEAR_STENCIL, 0, 1, 2);
    // Green where the stencil is 1, over every tile.
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    rect(0, 0, 200, 140, 0xff00ff00);
    dev->SetRenderState(D3DRS_STENCILENABLE, FALSE);
    std::vector<uint32_t> pixels = dev.readBack();
    ASSERT_EQ(pixels.size(), size_t(200 * 140));
    for (int y = 0; y < 140; ++y)
        for (int x = 0; x < 200; ++x)
            ASSERT_EQ(pixels[size_t(y) * 200 + x] | 0xff000000u, x < 100 && y < 130 ? 0xff00ff00u : 0xff000080u)
                << x << ", " << y;
    // A clear of the whole target, a line across the last row of tiles, a clear of the top rows.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff404040, 1, 0);
    const TlVertex line[2] = {{0, 120, 0.5f, 1, 0xffff0000}, {200, 120, 0.5f, 1, 0xffff0000}};
    dev->BeginScene();
    dev.drawTl(D3DPT_LINELIST, 1, line);
    dev->EndScene();
    const D3DRECT top = {0, 0, 200, 10};
    dev->Clear(1, &top, D3DCLEAR_TARGET, 0xff808080, 1, 0);
    pixels = dev.readBack();
    for (int y = 0; y < 140; ++y)
        for (int x = 0; x < 200; ++x) {
            const uint32_t want = y == 120 ? 0xffff0000u : y < 10 ? 0xff808080u : 0xff404040u;
            ASSERT_EQ(pixels[size_t(y) * 200 + x] | 0xff000000u, want) << x << ", " << y;
        }
    // A clear read back before anything draws.
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff123456, 1, 0);
    pixels = dev.readBack();
    for (uint32_t p : pixels) ASSERT_EQ(p | 0xff000000u, 0xff123456u);
}

// A line and a wireframe triangle reaching behind the near plane: the part in front is
// drawn, cut where the plane crosses it, and no edge is drawn along the cut.
TEST(Rasterizer, LinesAndOutlinesCrossingTheNearPlaneDrawTheirPartInFront)
{
    TestDevice dev(64, 64, D3DFMT_UNKNOWN);
    ASSERT_TRUE(dev);
    struct V {
        float x, y, z;
        DWORD diffuse;
    };
    // 90 degrees, near 1, far 10: (x, y, z) lands at 32 + 32 x / z, 32 - 32 y / z.
    const D3DMATRIX projection = {{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 10.0f / 9, 1, 0, 0, -10.0f / 9, 0}}};
    dev->SetTransform(D3DTS_PROJECTION, &projection);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    const DWORD white = 0xffffffff;
    // From z = 0.5 (behind the near plane) to (56, 8) on the screen: the part from the
    // crossing at (48, 16) is drawn; the rest would run on towards (32, 32).
    const V line[2] = {{0, 0, 0.5f, white}, {1.5f, 1.5f, 2, white}};
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
    dev->BeginScene();
    ASSERT_EQ(dev->DrawPrimitiveUP(D3DPT_LINELIST, 1, line, sizeof(V)), D3D_OK);
    dev->EndScene();
    std::vector<uint32_t> px = dev.readBack();
    EXPECT_GE(litPixels(px), 8);
    EXPECT_EQ(px[size_t(24) * 64 + 40] & 0xffffff, 0u);
    EXPECT_NE(px[size_t(12) * 64 + 52] & 0xffffff, 0u); // on the part in front
    // The triangle adds the edge to (56, 56), cut at (48, 48), and the far edge; the cut
    // along x = 48 has no edge.
    const V triangle[3] = {{0, 0, 0.5f, white}, {1.5f, 1.5f, 2, white}, {1.5f, -1.5f, 2, white}};
    dev->SetRenderState(D3DRS_FILLMODE, D3DFILL_WIREFRAME);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
    dev->BeginScene();
    ASSERT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, sizeof(V)), D3D_OK);
    dev->EndScene();
    px = dev.readBack();
    EXPECT_GE(litPixels(px), 8 + 8 + 47);
    EXPECT_EQ(px[size_t(32) * 64 + 48] & 0xffffff, 0u);
    EXPECT_NE(px[size_t(52) * 64 + 52] & 0xffffff, 0u); // on the lower edge's part in front
    EXPECT_NE(px[size_t(32) * 64 + 56] & 0xffffff, 0u); // on the far edge
}
