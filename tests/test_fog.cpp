// Fog: per vertex (into the specular alpha) and per pixel (table fog, from z or w), the
// three formulas, range fog, the specular alpha as the factor, and the order after specular.
#include "support/test_device.h"

#include <cmath>

namespace {

struct XyzVertex {
    float x, y, z;
    DWORD diffuse;
};

struct TlSpecularVertex { // D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR
    float x, y, z, rhw;
    DWORD diffuse, specular;
};

// A quad of camera-space depth z over the whole 4x4 target (identity world, view and
// projection: clip space is camera space).
uint32_t drawAtDepth(TestDevice &dev, float z, float half = 1.0f)
{
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    const XyzVertex q[4] = {{-half, -half, z, 0xffffffff}, {half, -half, z, 0xffffffff},
                            {-half, half, z, 0xffffffff}, {half, half, z, 0xffffffff}};
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1, 0);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(XyzVertex));
    dev->EndScene();
    return dev.readBack()[5];
}

// White at factor f over a black fog colour.
uint32_t grey(double f)
{
    const uint32_t v = uint32_t(std::floor(f * 255 + 0.5));
    return 0xff000000 | v * 0x010101u;
}

} // namespace

TEST(Fog, VertexFogFormulas)
{
    TestDevice dev(4, 4, D3DFMT_UNKNOWN);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_FOGENABLE, TRUE);
    dev->SetRenderState(D3DRS_FOGCOLOR, 0xff000000);
    dev->SetRenderState(D3DRS_FOGSTART, floatBits(0.0f));
    dev->SetRenderState(D3DRS_FOGEND, floatBits(2.0f));
    dev->SetRenderState(D3DRS_FOGDENSITY, floatBits(1.0f));
    dev->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
    EXPECT_TRUE(nearColor(drawAtDepth(dev, 0.5f), grey(0.75)));
    EXPECT_TRUE(nearColor(drawAtDepth(dev, 1.0f), grey(0.5)));
    dev->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_EXP);
    EXPECT_TRUE(nearColor(drawAtDepth(dev, 0.5f), grey(std::exp(-0.5))));
    dev->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_EXP2);
    EXPECT_TRUE(nearColor(drawAtDepth(dev, 0.5f), grey(std::exp(-0.25))));
    // Range fog: the distance, not the depth (corners at (+-0.5, +-0.5, 0.5): all at sqrt(0.75)).
    dev->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
    dev->SetRenderState(D3DRS_RANGEFOGENABLE, TRUE);
    EXPECT_TRUE(nearColor(drawAtDepth(dev, 0.5f, 0.5f), grey((2 - std::sqrt(0.75)) / 2)));
    // Off: no fog at all.
    dev->SetRenderState(D3DRS_FOGENABLE, FALSE);
    EXPECT_TRUE(nearColor(drawAtDepth(dev, 0.5f, 0.5f), 0xffffffff, 0));
}

TEST(Fog, TableFogFromDepthOrFromW)
{
    TestDevice dev(4, 4, D3DFMT_UNKNOWN);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_FOGENABLE, TRUE);
    dev->SetRenderState(D3DRS_FOGCOLOR, 0xff000000);
    dev->SetRenderState(D3DRS_FOGTABLEMODE, D3DFOG_LINEAR);
    dev->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_EXP); // the table mode wins
    dev->SetRenderState(D3DRS_FOGSTART, floatBits(0.0f));
    dev->SetRenderState(D3DRS_FOGEND, floatBits(1.0f));
    // An affine projection (identity): fog from the depth in [0, 1].
    EXPECT_TRUE(nearColor(drawAtDepth(dev, 0.25f), grey(0.75)));
    // A perspective projection: from w, the eye distance. XYZRHW with rhw 0.5 is at w = 2.
    D3DXMATRIX proj;
    D3DXMatrixPerspectiveFovLH(&proj, 1.0f, 1.0f, 1.0f, 100.0f);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    dev->SetRenderState(D3DRS_FOGEND, floatBits(4.0f));
    const TlVertex q[4] = {{-0.5f, -0.5f, 0.5f, 0.5f, 0xffffffff}, {3.5f, -0.5f, 0.5f, 0.5f, 0xffffffff},
                           {-0.5f, 3.5f, 0.5f, 0.5f, 0xffffffff}, {3.5f, 3.5f, 0.5f, 0.5f, 0xffffffff}};
    dev->BeginScene();
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    dev->EndScene();
    EXPECT_TRUE(nearColor(dev.readBack()[5], grey(0.5)));
    dev->SetRenderState(D3DRS_FOGTABLEMODE, D3DFOG_EXP2);
    dev->SetRenderState(D3DRS_FOGDENSITY, floatBits(0.25f));
    dev->BeginScene();
    dev.drawTl(D3DPT_TRIANGLESTRIP, 2, q);
    dev->EndScene();
    EXPECT_TRUE(nearColor(dev.readBack()[5], grey(std::exp(-0.25))));
}

// Both modes NONE: the factor is the vertex's specular alpha. Fog comes after specular.
TEST(Fog, FactorFromTheSpecularAlphaAfterSpecular)
{
    TestDevice dev(4, 4, D3DFMT_UNKNOWN);
    ASSERT_TRUE(dev);
    const DWORD spec = 0x40204060; // alpha 0x40: f = 0.251
    const TlSpecularVertex q[4] = {{-0.5f, -0.5f, 0.5f, 1, 0xff808080, spec}, {3.5f, -0.5f, 0.5f, 1, 0xff808080, spec},
                                   {-0.5f, 3.5f, 0.5f, 1, 0xff808080, spec}, {3.5f, 3.5f, 0.5f, 1, 0xff808080, spec}};
    dev->SetRenderState(D3DRS_FOGENABLE, TRUE);
    dev->SetRenderState(D3DRS_FOGCOLOR, 0xffffffff);
    dev->SetRenderState(D3DRS_SPECULARENABLE, TRUE);
    dev->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(TlSpecularVertex));
    dev->EndScene();
    const double f = 0x40 / 255.0;
    auto mix = [&](int lit) { return uint32_t(std::floor((f * lit / 255.0 + (1 - f)) * 255 + 0.5)); };
    const uint32_t expected = 0xff000000 | mix(0x80 + 0x20) << 16 | mix(0x80 + 0x40) << 8 | mix(0x80 + 0x60);
    EXPECT_TRUE(nearColor(dev.readBack()[5], expected));
}

// Flat shading: the factor in the specular alpha is interpolated (the colours are the first
// vertex's), and a stage reading the specular alpha reads the interpolated factor too.
TEST(Fog, FlatShadingStagesReadTheInterpolatedFactor)
{
    TestDevice dev(64, 4, D3DFMT_UNKNOWN);
    ASSERT_TRUE(dev);
    // The factor runs from 1 at the left edge to 0 at the right; the flat value is 1.
    const TlSpecularVertex q[4] = {{-0.5f, -0.5f, 0.5f, 1, 0xffffffff, 0xff000000},
                                   {-0.5f, 3.5f, 0.5f, 1, 0xffffffff, 0xff000000},
                                   {63.5f, -0.5f, 0.5f, 1, 0xffffffff, 0x00000000},
                                   {63.5f, 3.5f, 0.5f, 1, 0xffffffff, 0x00000000}};
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT);
    dev->SetRenderState(D3DRS_FOGENABLE, TRUE);
    dev->SetRenderState(D3DRS_FOGCOLOR, 0xff000000);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_SPECULAR | D3DTA_ALPHAREPLICATE);
    dev->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR);
    dev->BeginScene();
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(TlSpecularVertex));
    dev->EndScene();
    // Pixel 32's centre is at 32.5/64 of the way: the stage gives f, fog then f * f.
    const double f = 1.0 - 32.5 / 64.0;
    EXPECT_TRUE(nearColor(dev.readBack()[2 * 64 + 32], grey(f * f)));
}
