#include "state/device_state.h"

#include <cstring>

namespace d3d9emu {

namespace {

DWORD floatBits(float f)
{
    DWORD d;
    std::memcpy(&d, &f, sizeof d);
    return d;
}

struct RenderStateDefault {
    D3DRENDERSTATETYPE state;
    DWORD value;
};

// The defaults of the DDI page for D3DRENDERSTATETYPE. ZENABLE is set separately.
const RenderStateDefault kRenderStateDefaults[] = {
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
    {D3DRS_POINTSIZE_MAX, floatBits(64.0f)}, // equals D3DCAPS9::MaxPointSize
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

// Which indices below kRenderStateCount are render states: ZENABLE plus the table.
struct ValidRenderStates {
    bool valid[kRenderStateCount] = {};
    ValidRenderStates()
    {
        valid[D3DRS_ZENABLE] = true;
        for (const RenderStateDefault &d : kRenderStateDefaults) valid[d.state] = true;
    }
};
const ValidRenderStates kValidRenderStates;

} // namespace

bool isValidRenderState(DWORD state)
{
    return state < kRenderStateCount && kValidRenderStates.valid[state];
}

bool isValidTextureStageState(DWORD type)
{
    switch (type) {
    case D3DTSS_COLOROP: case D3DTSS_COLORARG1: case D3DTSS_COLORARG2:
    case D3DTSS_ALPHAOP: case D3DTSS_ALPHAARG1: case D3DTSS_ALPHAARG2:
    case D3DTSS_BUMPENVMAT00: case D3DTSS_BUMPENVMAT01: case D3DTSS_BUMPENVMAT10: case D3DTSS_BUMPENVMAT11:
    case D3DTSS_TEXCOORDINDEX: case D3DTSS_BUMPENVLSCALE: case D3DTSS_BUMPENVLOFFSET:
    case D3DTSS_TEXTURETRANSFORMFLAGS: case D3DTSS_COLORARG0: case D3DTSS_ALPHAARG0:
    case D3DTSS_RESULTARG: case D3DTSS_CONSTANT:
        return true;
    default:
        return false;
    }
}

bool isValidSamplerState(DWORD type)
{
    return type >= D3DSAMP_ADDRESSU && type <= D3DSAMP_DMAPOFFSET;
}

int samplerSlot(DWORD sampler)
{
    if (sampler < 16) return int(sampler);
    if (sampler >= D3DDMAPSAMPLER && sampler <= D3DVERTEXTEXTURESAMPLER3) return int(16 + sampler - D3DDMAPSAMPLER);
    return -1;
}

DWORD samplerNumber(unsigned slot) { return slot < 16 ? slot : D3DDMAPSAMPLER + (slot - 16); }

D3DLIGHT9 defaultLight()
{
    D3DLIGHT9 light;
    std::memset(&light, 0, sizeof light);
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    light.Direction.z = 1.0f;
    return light;
}

D3DMATRIX *transformOf(DeviceState &s, D3DTRANSFORMSTATETYPE type)
{
    if (type >= 256 && type < 256 + int(kMaxWorldMatrices)) return &s.world[size_t(type) - 256];
    if (type == D3DTS_VIEW) return &s.view;
    if (type == D3DTS_PROJECTION) return &s.projection;
    if (type >= D3DTS_TEXTURE0 && type <= D3DTS_TEXTURE7) return &s.textureTransform[size_t(type - D3DTS_TEXTURE0)];
    return nullptr;
}

const D3DMATRIX *transformOf(const DeviceState &s, D3DTRANSFORMSTATETYPE type)
{
    return transformOf(const_cast<DeviceState &>(s), type);
}

D3DMATRIX identityMatrix()
{
    D3DMATRIX m;
    std::memset(&m, 0, sizeof m);
    m._11 = m._22 = m._33 = m._44 = 1.0f;
    return m;
}

void DeviceState::setDefaults(bool hasAutoDepthStencil)
{
    renderStates.fill(0);
    renderStates[D3DRS_ZENABLE] = hasAutoDepthStencil ? D3DZB_TRUE : D3DZB_FALSE;
    for (const RenderStateDefault &d : kRenderStateDefaults) renderStates[d.state] = d.value;

    world.fill(identityMatrix());
    view = identityMatrix();
    projection = identityMatrix();
    textureTransform.fill(identityMatrix());
    lights.clear();
    std::memset(&material, 0, sizeof material);
    vertexDeclaration = nullptr;
    streams.fill(StreamSource{});
    indices = nullptr;
    std::memset(&scissorRect, 0, sizeof scissorRect);

    for (unsigned stage = 0; stage < kMaxTextureStages; ++stage) {
        std::array<DWORD, kTextureStageStateCount> &s = textureStageStates[stage];
        s.fill(0);
        s[D3DTSS_COLOROP] = stage == 0 ? D3DTOP_MODULATE : D3DTOP_DISABLE;
        s[D3DTSS_COLORARG1] = D3DTA_TEXTURE;
        s[D3DTSS_COLORARG2] = D3DTA_CURRENT;
        s[D3DTSS_ALPHAOP] = stage == 0 ? D3DTOP_SELECTARG1 : D3DTOP_DISABLE;
        s[D3DTSS_ALPHAARG1] = D3DTA_TEXTURE;
        s[D3DTSS_ALPHAARG2] = D3DTA_CURRENT;
        s[D3DTSS_TEXCOORDINDEX] = stage;
        s[D3DTSS_TEXTURETRANSFORMFLAGS] = D3DTTFF_DISABLE;
        s[D3DTSS_COLORARG0] = D3DTA_CURRENT;
        s[D3DTSS_ALPHAARG0] = D3DTA_CURRENT;
        s[D3DTSS_RESULTARG] = D3DTA_CURRENT;
    }
    for (std::array<DWORD, kSamplerStateCount> &s : samplerStates) {
        s.fill(0);
        s[D3DSAMP_ADDRESSU] = D3DTADDRESS_WRAP;
        s[D3DSAMP_ADDRESSV] = D3DTADDRESS_WRAP;
        s[D3DSAMP_ADDRESSW] = D3DTADDRESS_WRAP;
        s[D3DSAMP_MAGFILTER] = D3DTEXF_POINT;
        s[D3DSAMP_MINFILTER] = D3DTEXF_POINT;
        s[D3DSAMP_MIPFILTER] = D3DTEXF_NONE;
        s[D3DSAMP_MAXANISOTROPY] = 1;
    }
    for (std::array<float, 4> &p : clipPlanes) p.fill(0.0f);
}

} // namespace d3d9emu
