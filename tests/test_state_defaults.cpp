// Every render state, texture stage state and sampler state starts at its documented
// default (DDI page for D3DRENDERSTATETYPE; IDirect3DDevice9::SetTextureStageState and
// SetSamplerState pages), and so do transforms, material, lights and viewport.
#include "support/test_device.h"

#include <cstring>

namespace {

struct Expected {
    D3DRENDERSTATETYPE state;
    DWORD value;
};

const Expected kRenderStates[] = {
    {D3DRS_ZENABLE, D3DZB_TRUE}, // the device below has an automatic depth buffer
    {D3DRS_FILLMODE, D3DFILL_SOLID},
    {D3DRS_SHADEMODE, D3DSHADE_GOURAUD},
    {D3DRS_ZWRITEENABLE, TRUE},
    {D3DRS_ALPHATESTENABLE, FALSE},
    {D3DRS_LASTPIXEL, TRUE},
    {D3DRS_SRCBLEND, D3DBLEND_ONE},
    {D3DRS_DESTBLEND, D3DBLEND_ZERO},
    {D3DRS_CULLMODE, D3DCULL_CCW},
    {D3DRS_ZFUNC, D3DCMP_LESSEQUAL},
    {D3DRS_ALPHAREF, 0},
    {D3DRS_ALPHAFUNC, D3DCMP_ALWAYS},
    {D3DRS_DITHERENABLE, FALSE},
    {D3DRS_ALPHABLENDENABLE, FALSE},
    {D3DRS_FOGENABLE, FALSE},
    {D3DRS_SPECULARENABLE, FALSE},
    {D3DRS_FOGCOLOR, 0},
    {D3DRS_FOGTABLEMODE, D3DFOG_NONE},
    {D3DRS_FOGSTART, floatBits(0.0f)},
    {D3DRS_FOGEND, floatBits(1.0f)},
    {D3DRS_FOGDENSITY, floatBits(1.0f)},
    {D3DRS_RANGEFOGENABLE, FALSE},
    {D3DRS_STENCILENABLE, FALSE},
    {D3DRS_STENCILFAIL, D3DSTENCILOP_KEEP},
    {D3DRS_STENCILZFAIL, D3DSTENCILOP_KEEP},
    {D3DRS_STENCILPASS, D3DSTENCILOP_KEEP},
    {D3DRS_STENCILFUNC, D3DCMP_ALWAYS},
    {D3DRS_STENCILREF, 0},
    {D3DRS_STENCILMASK, 0xFFFFFFFF},
    {D3DRS_STENCILWRITEMASK, 0xFFFFFFFF},
    {D3DRS_TEXTUREFACTOR, 0xFFFFFFFF},
    {D3DRS_WRAP0, 0}, {D3DRS_WRAP1, 0}, {D3DRS_WRAP2, 0}, {D3DRS_WRAP3, 0},
    {D3DRS_WRAP4, 0}, {D3DRS_WRAP5, 0}, {D3DRS_WRAP6, 0}, {D3DRS_WRAP7, 0},
    {D3DRS_CLIPPING, TRUE},
    {D3DRS_LIGHTING, TRUE},
    {D3DRS_AMBIENT, 0},
    {D3DRS_FOGVERTEXMODE, D3DFOG_NONE},
    {D3DRS_COLORVERTEX, TRUE},
    {D3DRS_LOCALVIEWER, TRUE},
    {D3DRS_NORMALIZENORMALS, FALSE},
    {D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1},
    {D3DRS_SPECULARMATERIALSOURCE, D3DMCS_COLOR2},
    {D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_MATERIAL},
    {D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_MATERIAL},
    {D3DRS_VERTEXBLEND, D3DVBF_DISABLE},
    {D3DRS_CLIPPLANEENABLE, 0},
    {D3DRS_POINTSIZE, floatBits(1.0f)},
    {D3DRS_POINTSIZE_MIN, floatBits(1.0f)},
    {D3DRS_POINTSPRITEENABLE, FALSE},
    {D3DRS_POINTSCALEENABLE, FALSE},
    {D3DRS_POINTSCALE_A, floatBits(1.0f)},
    {D3DRS_POINTSCALE_B, floatBits(0.0f)},
    {D3DRS_POINTSCALE_C, floatBits(0.0f)},
    {D3DRS_MULTISAMPLEANTIALIAS, TRUE},
    {D3DRS_MULTISAMPLEMASK, 0xFFFFFFFF},
    {D3DRS_PATCHEDGESTYLE, D3DPATCHEDGE_DISCRETE},
    {D3DRS_DEBUGMONITORTOKEN, D3DDMT_ENABLE},
    {D3DRS_POINTSIZE_MAX, floatBits(64.0f)},
    {D3DRS_INDEXEDVERTEXBLENDENABLE, FALSE},
    {D3DRS_COLORWRITEENABLE, 0x0000000F},
    {D3DRS_TWEENFACTOR, floatBits(0.0f)},
    {D3DRS_BLENDOP, D3DBLENDOP_ADD},
    {D3DRS_POSITIONDEGREE, D3DDEGREE_CUBIC},
    {D3DRS_NORMALDEGREE, D3DDEGREE_LINEAR},
    {D3DRS_SCISSORTESTENABLE, FALSE},
    {D3DRS_SLOPESCALEDEPTHBIAS, 0},
    {D3DRS_ANTIALIASEDLINEENABLE, FALSE},
    {D3DRS_MINTESSELLATIONLEVEL, floatBits(1.0f)},
    {D3DRS_MAXTESSELLATIONLEVEL, floatBits(1.0f)},
    {D3DRS_ADAPTIVETESS_X, floatBits(0.0f)},
    {D3DRS_ADAPTIVETESS_Y, floatBits(0.0f)},
    {D3DRS_ADAPTIVETESS_Z, floatBits(1.0f)},
    {D3DRS_ADAPTIVETESS_W, floatBits(0.0f)},
    {D3DRS_ENABLEADAPTIVETESSELLATION, FALSE},
    {D3DRS_TWOSIDEDSTENCILMODE, FALSE},
    {D3DRS_CCW_STENCILFAIL, D3DSTENCILOP_KEEP},
    {D3DRS_CCW_STENCILZFAIL, D3DSTENCILOP_KEEP},
    {D3DRS_CCW_STENCILPASS, D3DSTENCILOP_KEEP},
    {D3DRS_CCW_STENCILFUNC, D3DCMP_ALWAYS},
    {D3DRS_COLORWRITEENABLE1, 0x0000000F},
    {D3DRS_COLORWRITEENABLE2, 0x0000000F},
    {D3DRS_COLORWRITEENABLE3, 0x0000000F},
    {D3DRS_BLENDFACTOR, 0xFFFFFFFF},
    {D3DRS_SRGBWRITEENABLE, 0},
    {D3DRS_DEPTHBIAS, 0},
    {D3DRS_WRAP8, 0}, {D3DRS_WRAP9, 0}, {D3DRS_WRAP10, 0}, {D3DRS_WRAP11, 0},
    {D3DRS_WRAP12, 0}, {D3DRS_WRAP13, 0}, {D3DRS_WRAP14, 0}, {D3DRS_WRAP15, 0},
    {D3DRS_SEPARATEALPHABLENDENABLE, FALSE},
    {D3DRS_SRCBLENDALPHA, D3DBLEND_ONE},
    {D3DRS_DESTBLENDALPHA, D3DBLEND_ZERO},
    {D3DRS_BLENDOPALPHA, D3DBLENDOP_ADD},
};

} // namespace

TEST(StateDefaults, EveryRenderState)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    for (const Expected &e : kRenderStates) {
        DWORD v = 0xdeadbeef;
        ASSERT_EQ(dev->GetRenderState(e.state, &v), D3D_OK) << "state " << e.state;
        EXPECT_EQ(v, e.value) << "render state " << e.state;
    }
}

TEST(StateDefaults, ZEnableIsFalseWithoutAutomaticDepthBuffer)
{
    TestDevice dev(16, 16, D3DFMT_UNKNOWN);
    ASSERT_TRUE(dev);
    DWORD v = 1;
    ASSERT_EQ(dev->GetRenderState(D3DRS_ZENABLE, &v), D3D_OK);
    EXPECT_EQ(v, DWORD(D3DZB_FALSE));
}

TEST(StateDefaults, TextureStagesAndSamplers)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    for (DWORD stage = 0; stage < 8; ++stage) {
        DWORD v;
        dev->GetTextureStageState(stage, D3DTSS_COLOROP, &v);
        EXPECT_EQ(v, DWORD(stage == 0 ? D3DTOP_MODULATE : D3DTOP_DISABLE));
        dev->GetTextureStageState(stage, D3DTSS_ALPHAOP, &v);
        EXPECT_EQ(v, DWORD(stage == 0 ? D3DTOP_SELECTARG1 : D3DTOP_DISABLE));
        dev->GetTextureStageState(stage, D3DTSS_COLORARG1, &v);
        EXPECT_EQ(v, DWORD(D3DTA_TEXTURE));
        dev->GetTextureStageState(stage, D3DTSS_COLORARG2, &v);
        EXPECT_EQ(v, DWORD(D3DTA_CURRENT));
        dev->GetTextureStageState(stage, D3DTSS_ALPHAARG1, &v);
        EXPECT_EQ(v, DWORD(D3DTA_TEXTURE));
        dev->GetTextureStageState(stage, D3DTSS_ALPHAARG2, &v);
        EXPECT_EQ(v, DWORD(D3DTA_CURRENT));
        dev->GetTextureStageState(stage, D3DTSS_TEXCOORDINDEX, &v);
        EXPECT_EQ(v, stage);
        dev->GetTextureStageState(stage, D3DTSS_TEXTURETRANSFORMFLAGS, &v);
        EXPECT_EQ(v, DWORD(D3DTTFF_DISABLE));
        dev->GetTextureStageState(stage, D3DTSS_RESULTARG, &v);
        EXPECT_EQ(v, DWORD(D3DTA_CURRENT));
        dev->GetTextureStageState(stage, D3DTSS_BUMPENVMAT00, &v);
        EXPECT_EQ(v, 0u);
    }
    const DWORD samplers[] = {0, 7, 15, D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLER3};
    for (DWORD s : samplers) {
        DWORD v;
        dev->GetSamplerState(s, D3DSAMP_ADDRESSU, &v);
        EXPECT_EQ(v, DWORD(D3DTADDRESS_WRAP));
        dev->GetSamplerState(s, D3DSAMP_ADDRESSV, &v);
        EXPECT_EQ(v, DWORD(D3DTADDRESS_WRAP));
        dev->GetSamplerState(s, D3DSAMP_ADDRESSW, &v);
        EXPECT_EQ(v, DWORD(D3DTADDRESS_WRAP));
        dev->GetSamplerState(s, D3DSAMP_MAGFILTER, &v);
        EXPECT_EQ(v, DWORD(D3DTEXF_POINT));
        dev->GetSamplerState(s, D3DSAMP_MINFILTER, &v);
        EXPECT_EQ(v, DWORD(D3DTEXF_POINT));
        dev->GetSamplerState(s, D3DSAMP_MIPFILTER, &v);
        EXPECT_EQ(v, DWORD(D3DTEXF_NONE));
        dev->GetSamplerState(s, D3DSAMP_MAXANISOTROPY, &v);
        EXPECT_EQ(v, 1u);
        dev->GetSamplerState(s, D3DSAMP_BORDERCOLOR, &v);
        EXPECT_EQ(v, 0u);
    }
    DWORD v;
    EXPECT_EQ(dev->GetSamplerState(16, D3DSAMP_ADDRESSU, &v), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetTextureStageState(8, D3DTSS_COLOROP, &v), D3DERR_INVALIDCALL);
    // Stored before texturing renders: a value set is the value read.
    ASSERT_EQ(dev->SetTextureStageState(3, D3DTSS_COLOROP, D3DTOP_ADD), D3D_OK);
    dev->GetTextureStageState(3, D3DTSS_COLOROP, &v);
    EXPECT_EQ(v, DWORD(D3DTOP_ADD));
}

TEST(StateDefaults, TransformsMaterialViewportLights)
{
    TestDevice dev(40, 30);
    ASSERT_TRUE(dev);
    D3DMATRIX m;
    const D3DTRANSFORMSTATETYPE transforms[] = {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION, D3DTS_TEXTURE0,
                                                D3DTS_WORLDMATRIX(255)};
    for (D3DTRANSFORMSTATETYPE t : transforms) {
        ASSERT_EQ(dev->GetTransform(t, &m), D3D_OK);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) EXPECT_EQ(m.m[i][j], i == j ? 1.0f : 0.0f);
    }
    D3DMATERIAL9 mat;
    std::memset(&mat, 0xff, sizeof mat);
    ASSERT_EQ(dev->GetMaterial(&mat), D3D_OK);
    const D3DMATERIAL9 zero = {};
    EXPECT_EQ(std::memcmp(&mat, &zero, sizeof mat), 0);
    D3DVIEWPORT9 vp;
    ASSERT_EQ(dev->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.X, 0u);
    EXPECT_EQ(vp.Width, 40u);
    EXPECT_EQ(vp.Height, 30u);
    EXPECT_EQ(vp.MinZ, 0.0f);
    EXPECT_EQ(vp.MaxZ, 1.0f);
    DWORD fvf = 1;
    dev->GetFVF(&fvf);
    EXPECT_EQ(fvf, 0u);
}

TEST(StateDefaults, LightEnableOnAnUnsetIndexCreatesTheDefaultLight)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    D3DLIGHT9 l;
    BOOL enabled;
    EXPECT_EQ(dev->GetLight(1000, &l), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->GetLightEnable(1000, &enabled), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->LightEnable(1000, TRUE), D3D_OK);
    ASSERT_EQ(dev->GetLight(1000, &l), D3D_OK);
    EXPECT_EQ(l.Type, D3DLIGHT_DIRECTIONAL);
    EXPECT_EQ(l.Diffuse.r, 1.0f);
    EXPECT_EQ(l.Diffuse.g, 1.0f);
    EXPECT_EQ(l.Diffuse.b, 1.0f);
    EXPECT_EQ(l.Diffuse.a, 0.0f);
    EXPECT_EQ(l.Specular.r, 0.0f);
    EXPECT_EQ(l.Ambient.r, 0.0f);
    EXPECT_EQ(l.Direction.x, 0.0f);
    EXPECT_EQ(l.Direction.y, 0.0f);
    EXPECT_EQ(l.Direction.z, 1.0f);
    EXPECT_EQ(l.Range, 0.0f);
    ASSERT_EQ(dev->GetLightEnable(1000, &enabled), D3D_OK);
    EXPECT_NE(enabled, FALSE);
    // Sparse indices: a huge one is as good as a small one.
    EXPECT_EQ(dev->LightEnable(0xFFFFFFFF, TRUE), D3D_OK);
    EXPECT_EQ(dev->GetLight(0xFFFFFFFF, &l), D3D_OK);
}
