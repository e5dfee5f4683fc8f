// The output merger beyond depth and blend: the stencil test (ops, masks, two-sided),
// depth bias (constant and slope-scaled) and separate alpha blending.
#include "support/test_device.h"

namespace {

// A pre-transformed quad over the 4x4 target at depth z; `reversed` winds it counter-clockwise.
void quad(TestDevice &dev, DWORD color, float z = 0.5f, bool reversed = false, float slope = 0.0f)
{
    TlVertex q[4] = {{-0.5f, -0.5f, z, 1, color}, {3.5f, -0.5f, z + 4 * slope, 1, color},
                     {-0.5f, 3.5f, z, 1, color}, {3.5f, 3.5f, z + 4 * slope, 1, color}};
    if (reversed) std::swap(q[1], q[2]);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->BeginScene();
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    dev->EndScene();
}

uint32_t pixel(TestDevice &dev) { return dev.readBack()[5] | 0xff000000; }

} // namespace

TEST(Stencil, FunctionsOperationsAndMasks)
{
    TestDevice dev(4, 4, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_STENCIL, 0xff000000, 1, 1);
    dev->SetRenderState(D3DRS_STENCILENABLE, TRUE);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    dev->SetRenderState(D3DRS_STENCILREF, 2);
    quad(dev, 0xffff0000);
    EXPECT_EQ(pixel(dev), 0xff000000u); // 2 != 1: not drawn
    dev->SetRenderState(D3DRS_STENCILREF, 1);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_INCR);
    quad(dev, 0xffff0000);
    EXPECT_EQ(pixel(dev), 0xffff0000u); // drawn, and the stencil is now 2
    dev->SetRenderState(D3DRS_STENCILREF, 2);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    quad(dev, 0xff00ff00);
    EXPECT_EQ(pixel(dev), 0xff00ff00u);
    // LESS: (ref & mask) < (stencil & mask). The mask hides the high bits: 0x12 & 0x0f = 2 < 3.
    dev->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1, 3);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_LESS);
    dev->SetRenderState(D3DRS_STENCILREF, 0x12);
    dev->SetRenderState(D3DRS_STENCILMASK, 0x0f);
    quad(dev, 0xff0000ff);
    EXPECT_EQ(pixel(dev), 0xff0000ffu);
    dev->SetRenderState(D3DRS_STENCILMASK, 0xff);
    // Failing pixels run the FAIL operation: REPLACE writes the reference.
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_NEVER);
    dev->SetRenderState(D3DRS_STENCILFAIL, D3DSTENCILOP_REPLACE);
    dev->SetRenderState(D3DRS_STENCILREF, 5);
    quad(dev, 0xffffffff);
    EXPECT_EQ(pixel(dev), 0xff0000ffu);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    dev->SetRenderState(D3DRS_STENCILFAIL, D3DSTENCILOP_KEEP);
    quad(dev, 0xffffff00);
    EXPECT_EQ(pixel(dev), 0xffffff00u); // the stencil is 5
    // A failing depth test runs ZFAIL: INVERT gives 0xfa; the write mask keeps the high nibble.
    dev->SetRenderState(D3DRS_ZENABLE, TRUE);
    dev->SetRenderState(D3DRS_ZFUNC, D3DCMP_NEVER);
    dev->SetRenderState(D3DRS_STENCILZFAIL, D3DSTENCILOP_INVERT);
    dev->SetRenderState(D3DRS_STENCILWRITEMASK, 0x0f);
    quad(dev, 0xff00ffff);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetRenderState(D3DRS_STENCILWRITEMASK, 0xff);
    dev->SetRenderState(D3DRS_STENCILZFAIL, D3DSTENCILOP_KEEP);
    dev->SetRenderState(D3DRS_STENCILREF, 0x0a); // 0x05 -> 0x0a
    quad(dev, 0xffff00ff);
    EXPECT_EQ(pixel(dev), 0xffff00ffu);
    // Saturating and wrapping: DECRSAT stops at 0, DECR wraps to 255.
    dev->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1, 0);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_DECRSAT);
    quad(dev, 0xff000000);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    dev->SetRenderState(D3DRS_STENCILREF, 0);
    quad(dev, 0xff101010);
    EXPECT_EQ(pixel(dev), 0xff101010u);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_DECR);
    quad(dev, 0xff000000);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    dev->SetRenderState(D3DRS_STENCILREF, 255);
    quad(dev, 0xff202020);
    EXPECT_EQ(pixel(dev), 0xff202020u);
}

TEST(Stencil, TwoSidedUsesTheCounterClockwiseStates)
{
    TestDevice dev(4, 4, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_STENCIL, 0xff000000, 1, 0);
    dev->SetRenderState(D3DRS_STENCILENABLE, TRUE);
    dev->SetRenderState(D3DRS_TWOSIDEDSTENCILMODE, TRUE);
    dev->SetRenderState(D3DRS_STENCILREF, 7);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    dev->SetRenderState(D3DRS_CCW_STENCILPASS, D3DSTENCILOP_REPLACE);
    quad(dev, 0xff000000, 0.5f, false); // clockwise: KEEP
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    dev->SetRenderState(D3DRS_CCW_STENCILFUNC, D3DCMP_ALWAYS);
    quad(dev, 0xffff0000, 0.5f, false);
    EXPECT_EQ(pixel(dev), 0xff000000u); // the stencil is still 0
    quad(dev, 0xff000000, 0.5f, true);  // counter-clockwise: REPLACE with 7
    quad(dev, 0xff00ff00, 0.5f, false);
    EXPECT_EQ(pixel(dev), 0xff00ff00u);
    // Without two-sided mode both windings take the clockwise states.
    dev->SetRenderState(D3DRS_TWOSIDEDSTENCILMODE, FALSE);
    dev->SetRenderState(D3DRS_STENCILREF, 6);
    quad(dev, 0xff0000ff, 0.5f, true); // EQUAL 6 fails against 7
    EXPECT_EQ(pixel(dev), 0xff00ff00u);
}

TEST(DepthBias, ConstantAndSlopeScaled)
{
    TestDevice dev(4, 4, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1, 0);
    dev->SetRenderState(D3DRS_ZENABLE, TRUE);
    quad(dev, 0xffff0000, 0.5f);
    dev->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESS);
    quad(dev, 0xff00ff00, 0.5f);
    EXPECT_EQ(pixel(dev), 0xffff0000u); // the same depth is not less
    dev->SetRenderState(D3DRS_DEPTHBIAS, floatBits(-0.001f));
    quad(dev, 0xff00ff00, 0.5f);
    EXPECT_EQ(pixel(dev), 0xff00ff00u); // pulled in front
    // By the bias in depth units: 0.5 + 0.01 lies between 0.505 and 0.515.
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1, 0);
    dev->SetRenderState(D3DRS_DEPTHBIAS, floatBits(0.01f));
    quad(dev, 0xffff0000, 0.5f);
    dev->SetRenderState(D3DRS_DEPTHBIAS, floatBits(0.0f));
    quad(dev, 0xff0000ff, 0.515f);
    EXPECT_EQ(pixel(dev), 0xffff0000u);
    quad(dev, 0xff00ff00, 0.505f);
    EXPECT_EQ(pixel(dev), 0xff00ff00u);
    // A quad whose depth rises 0.01 a pixel: -1 times the slope pulls it in front...
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1, 0);
    dev->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    quad(dev, 0xffff0000, 0.5f, false, 0.01f);
    dev->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESS);
    dev->SetRenderState(D3DRS_SLOPESCALEDEPTHBIAS, floatBits(-1.0f));
    quad(dev, 0xff0000ff, 0.5f, false, 0.01f);
    EXPECT_EQ(pixel(dev), 0xff0000ffu);
    // ...and +1 pushes it behind.
    dev->SetRenderState(D3DRS_SLOPESCALEDEPTHBIAS, floatBits(1.0f));
    dev->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    quad(dev, 0xffffffff, 0.5f, false, 0.01f);
    EXPECT_EQ(pixel(dev), 0xff0000ffu);
}

TEST(Blending, SeparateAlphaFactors)
{
    TestDevice dev(4, 4, D3DFMT_UNKNOWN, D3DFMT_A8R8G8B8);
    ASSERT_TRUE(dev);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0x80404040, 1, 0);
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
    dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ZERO);
    dev->SetRenderState(D3DRS_SEPARATEALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLENDALPHA, D3DBLEND_ZERO);
    dev->SetRenderState(D3DRS_DESTBLENDALPHA, D3DBLEND_ONE);
    quad(dev, 0xffc0c0c0);
    EXPECT_EQ(dev.readBack()[5], 0x80c0c0c0u); // colour replaced, alpha kept
    dev->SetRenderState(D3DRS_BLENDOPALPHA, D3DBLENDOP_ADD);
    dev->SetRenderState(D3DRS_SRCBLENDALPHA, D3DBLEND_ONE);
    quad(dev, 0x20c0c0c0);
    EXPECT_EQ(dev.readBack()[5], 0xa0c0c0c0u); // 0x80 + 0x20
    // Off: the alpha blends by the colour's factors.
    dev->SetRenderState(D3DRS_SEPARATEALPHABLENDENABLE, FALSE);
    quad(dev, 0x10c0c0c0);
    EXPECT_EQ(dev.readBack()[5], 0x10c0c0c0u);
}

TEST(Stencil, SurvivesDepthClearsWhateverWroteIt)
{
    // A depth-only clear of a D24S8 surface whose stencil is one value everywhere clears the
    // stencil to that value too (the fastest clear on both backends): it must be that value.
    // After a clear of part of the stencil, or a draw that writes it, it is not one value.
    TestDevice dev(4, 4, D3DFMT_D24S8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    auto drawnWhereStencilIs = [&](DWORD ref) {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
        dev->SetRenderState(D3DRS_STENCILENABLE, TRUE);
        dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
        dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
        dev->SetRenderState(D3DRS_STENCILREF, ref);
        quad(dev, 0xff00ff00);
        dev->SetRenderState(D3DRS_STENCILENABLE, FALSE);
        std::vector<bool> drawn;
        for (uint32_t p : dev.readBack()) drawn.push_back((p & 0xffffff) == 0x00ff00);
        return drawn;
    };
    const std::vector<bool> all(16, true), none(16, false);
    // Zero from creation, kept by a depth clear.
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 0.5f, 0);
    EXPECT_EQ(drawnWhereStencilIs(0), all);
    // 3 everywhere, kept.
    dev->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1, 3);
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER | D3DCLEAR_TARGET, 0, 1, 0);
    EXPECT_EQ(drawnWhereStencilIs(3), all);
    // 3 everywhere again (the draw that looked may have written it), 5 on the top row, then
    // a depth clear: the rest is still 3.
    dev->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1, 3);
    const D3DRECT top = {0, 0, 4, 1};
    dev->Clear(1, &top, D3DCLEAR_STENCIL, 0, 1, 5);
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1, 0);
    std::vector<bool> topRow(16, false);
    for (int x = 0; x < 4; ++x) topRow[size_t(x)] = true;
    EXPECT_EQ(drawnWhereStencilIs(5), topRow);
    // 7 everywhere by a draw, then a depth clear.
    dev->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1, 1);
    dev->SetRenderState(D3DRS_STENCILENABLE, TRUE);
    dev->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    dev->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_REPLACE);
    dev->SetRenderState(D3DRS_STENCILREF, 7);
    quad(dev, 0xff0000ff);
    dev->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1, 0);
    EXPECT_EQ(drawnWhereStencilIs(7), all);
    EXPECT_EQ(drawnWhereStencilIs(1), none);
}
