#include "api/state_block9.h"
#include "api/device9.h"

#include <initializer_list>

namespace d3d9emu::api {

namespace {

// The render states of D3DSBT_PIXELSTATE and D3DSBT_VERTEXSTATE, as Wine lists Windows'
// (fog's start, end and density and the shade mode are in both).
const D3DRENDERSTATETYPE kPixelRenderStates[] = {
    D3DRS_ALPHABLENDENABLE, D3DRS_ALPHAFUNC, D3DRS_ALPHAREF, D3DRS_ALPHATESTENABLE, D3DRS_ANTIALIASEDLINEENABLE,
    D3DRS_BLENDFACTOR, D3DRS_BLENDOP, D3DRS_BLENDOPALPHA, D3DRS_CCW_STENCILFAIL, D3DRS_CCW_STENCILPASS,
    D3DRS_CCW_STENCILZFAIL, D3DRS_COLORWRITEENABLE, D3DRS_COLORWRITEENABLE1, D3DRS_COLORWRITEENABLE2,
    D3DRS_COLORWRITEENABLE3, D3DRS_DEPTHBIAS, D3DRS_DESTBLEND, D3DRS_DESTBLENDALPHA, D3DRS_DITHERENABLE,
    D3DRS_FILLMODE, D3DRS_FOGDENSITY, D3DRS_FOGEND, D3DRS_FOGSTART, D3DRS_LASTPIXEL, D3DRS_SCISSORTESTENABLE,
    D3DRS_SEPARATEALPHABLENDENABLE, D3DRS_SHADEMODE, D3DRS_SLOPESCALEDEPTHBIAS, D3DRS_SRCBLEND,
    D3DRS_SRCBLENDALPHA, D3DRS_SRGBWRITEENABLE, D3DRS_STENCILENABLE, D3DRS_STENCILFAIL, D3DRS_STENCILFUNC,
    D3DRS_STENCILMASK, D3DRS_STENCILPASS, D3DRS_STENCILREF, D3DRS_STENCILWRITEMASK, D3DRS_STENCILZFAIL,
    D3DRS_TEXTUREFACTOR, D3DRS_TWOSIDEDSTENCILMODE, D3DRS_WRAP0, D3DRS_WRAP1, D3DRS_WRAP2, D3DRS_WRAP3,
    D3DRS_WRAP4, D3DRS_WRAP5, D3DRS_WRAP6, D3DRS_WRAP7, D3DRS_WRAP8, D3DRS_WRAP9, D3DRS_WRAP10, D3DRS_WRAP11,
    D3DRS_WRAP12, D3DRS_WRAP13, D3DRS_WRAP14, D3DRS_WRAP15, D3DRS_ZENABLE, D3DRS_ZFUNC, D3DRS_ZWRITEENABLE,
};
const D3DRENDERSTATETYPE kVertexRenderStates[] = {
    D3DRS_ADAPTIVETESS_W, D3DRS_ADAPTIVETESS_X, D3DRS_ADAPTIVETESS_Y, D3DRS_ADAPTIVETESS_Z, D3DRS_AMBIENT,
    D3DRS_AMBIENTMATERIALSOURCE, D3DRS_CLIPPING, D3DRS_CLIPPLANEENABLE, D3DRS_COLORVERTEX, D3DRS_CULLMODE,
    D3DRS_DIFFUSEMATERIALSOURCE, D3DRS_EMISSIVEMATERIALSOURCE, D3DRS_ENABLEADAPTIVETESSELLATION, D3DRS_FOGCOLOR,
    D3DRS_FOGDENSITY, D3DRS_FOGENABLE, D3DRS_FOGEND, D3DRS_FOGSTART, D3DRS_FOGTABLEMODE, D3DRS_FOGVERTEXMODE,
    D3DRS_INDEXEDVERTEXBLENDENABLE, D3DRS_LIGHTING, D3DRS_LOCALVIEWER, D3DRS_MAXTESSELLATIONLEVEL,
    D3DRS_MINTESSELLATIONLEVEL, D3DRS_MULTISAMPLEANTIALIAS, D3DRS_MULTISAMPLEMASK, D3DRS_NORMALDEGREE,
    D3DRS_NORMALIZENORMALS, D3DRS_PATCHEDGESTYLE, D3DRS_POINTSCALE_A, D3DRS_POINTSCALE_B, D3DRS_POINTSCALE_C,
    D3DRS_POINTSCALEENABLE, D3DRS_POINTSIZE, D3DRS_POINTSIZE_MAX, D3DRS_POINTSIZE_MIN, D3DRS_POINTSPRITEENABLE,
    D3DRS_POSITIONDEGREE, D3DRS_RANGEFOGENABLE, D3DRS_SHADEMODE, D3DRS_SPECULARENABLE,
    D3DRS_SPECULARMATERIALSOURCE, D3DRS_TWEENFACTOR, D3DRS_VERTEXBLEND,
};

// The API's sampler number of a DeviceState sampler slot (samplerSlot's inverse).
DWORD samplerOfSlot(unsigned slot) { return slot < 16 ? slot : D3DDMAPSAMPLER + (slot - 16); }

// The states of a predefined block type.
HeldStates heldBy(D3DSTATEBLOCKTYPE type, const DeviceState &current)
{
    HeldStates h;
    const bool all = type == D3DSBT_ALL, pixel = all || type == D3DSBT_PIXELSTATE,
               vertex = all || type == D3DSBT_VERTEXSTATE;
    for (unsigned rs = 0; rs < kRenderStateCount; ++rs)
        if (all && isValidRenderState(rs)) h.renderStates.set(rs);
    if (pixel)
        for (D3DRENDERSTATETYPE rs : kPixelRenderStates) h.renderStates.set(rs);
    if (vertex)
        for (D3DRENDERSTATETYPE rs : kVertexRenderStates) h.renderStates.set(rs);
    for (unsigned stage = 0; stage < kMaxTextureStages; ++stage)
        for (unsigned tss = 0; tss < kTextureStageStateCount; ++tss) {
            const bool vertexState = tss == D3DTSS_TEXCOORDINDEX || tss == D3DTSS_TEXTURETRANSFORMFLAGS;
            if (isValidTextureStageState(tss) && (pixel || vertexState)) h.stageStates[stage].set(tss);
        }
    for (unsigned slot = 0; slot < kMaxSamplers; ++slot)
        for (unsigned ss = 0; ss < kSamplerStateCount; ++ss) {
            const bool vertexState = ss == D3DSAMP_DMAPOFFSET;
            if (isValidSamplerState(ss) && (vertexState ? vertex : pixel)) h.samplerStates[slot].set(ss);
        }
    if (vertex) {
        for (const auto &[index, slot] : current.lights) h.lights.insert(index);
        h.declaration = true;
    }
    if (all) {
        h.transforms.set(D3DTS_VIEW).set(D3DTS_PROJECTION);
        for (unsigned t = D3DTS_TEXTURE0; t <= D3DTS_TEXTURE7; ++t) h.transforms.set(t);
        for (unsigned t = 256; t < kTransformStates; ++t) h.transforms.set(t);
        h.streams.set();
        h.frequencies.set();
        h.textures.set();
        h.clipPlanes.set();
        h.material = h.viewport = h.scissor = h.indices = true;
    }
    return h;
}

} // namespace

BlockContents::~BlockContents()
{
    for (StreamSource &s : values.streams) rebind<VertexBuffer9>(s.buffer, nullptr);
    rebind<IndexBuffer9>(values.indices, nullptr);
    for (TextureImages *&t : values.textures) rebind<TextureImages>(t, nullptr);
    rebind<VertexDeclaration9>(values.vertexDeclaration, nullptr);
}

StateBlock9::StateBlock9(Device9 *device, std::unique_ptr<BlockContents> recorded)
    : DeviceChild(device, false, "IDirect3DStateBlock9"), contents_(std::move(recorded))
{
}

StateBlock9::StateBlock9(Device9 *device, D3DSTATEBLOCKTYPE type, const DeviceState &current)
    : DeviceChild(device, false, "IDirect3DStateBlock9"), contents_(std::make_unique<BlockContents>())
{
    contents_->held = heldBy(type, current);
    capture(current);
}

HRESULT StateBlock9::QueryInterface(REFIID riid, void **object)
{
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DStateBlock9)) {
        AddRef();
        *object = static_cast<IDirect3DStateBlock9 *>(this);
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

HRESULT StateBlock9::GetDevice(IDirect3DDevice9 **device)
{
    if (!device) return D3DERR_INVALIDCALL;
    *device = deviceInterface(device_);
    (*device)->AddRef();
    return D3D_OK;
}

void StateBlock9::capture(const DeviceState &from)
{
    const HeldStates &h = contents_->held;
    DeviceState &to = contents_->values;
    for (unsigned rs = 0; rs < kRenderStateCount; ++rs)
        if (h.renderStates[rs]) to.renderStates[rs] = from.renderStates[rs];
    for (unsigned t = 0; t < kTransformStates; ++t)
        if (h.transforms[t])
            *transformOf(to, D3DTRANSFORMSTATETYPE(t)) = *transformOf(from, D3DTRANSFORMSTATETYPE(t));
    for (unsigned stage = 0; stage < kMaxTextureStages; ++stage)
        for (unsigned tss = 0; tss < kTextureStageStateCount; ++tss)
            if (h.stageStates[stage][tss]) to.textureStageStates[stage][tss] = from.textureStageStates[stage][tss];
    for (unsigned slot = 0; slot < kMaxSamplers; ++slot)
        for (unsigned ss = 0; ss < kSamplerStateCount; ++ss)
            if (h.samplerStates[slot][ss]) to.samplerStates[slot][ss] = from.samplerStates[slot][ss];
    for (DWORD index : h.lights) {
        auto it = from.lights.find(index);
        if (it != from.lights.end()) to.lights[index] = it->second;
    }
    for (unsigned s = 0; s < kMaxStreams; ++s) {
        if (h.streams[s]) {
            rebind<VertexBuffer9>(to.streams[s].buffer, from.streams[s].buffer);
            to.streams[s].offset = from.streams[s].offset;
            to.streams[s].stride = from.streams[s].stride;
        }
        if (h.frequencies[s]) to.streams[s].frequency = from.streams[s].frequency;
    }
    for (unsigned slot = 0; slot < kMaxSamplers; ++slot)
        if (h.textures[slot]) rebind<TextureImages>(to.textures[slot], from.textures[slot]);
    for (unsigned p = 0; p < kMaxClipPlanes; ++p)
        if (h.clipPlanes[p]) to.clipPlanes[p] = from.clipPlanes[p];
    if (h.material) to.material = from.material;
    if (h.viewport) to.viewport = from.viewport;
    if (h.scissor) to.scissorRect = from.scissorRect;
    if (h.indices) rebind<IndexBuffer9>(to.indices, from.indices);
    if (h.declaration) rebind<VertexDeclaration9>(to.vertexDeclaration, from.vertexDeclaration);
}

HRESULT StateBlock9::Capture()
{
    const auto guard = lockDevice(device_);
    capture(device_->state());
    return D3D_OK;
}

HRESULT StateBlock9::Apply()
{
    const auto guard = lockDevice(device_);
    const HeldStates &h = contents_->held;
    const DeviceState &v = contents_->values;
    IDirect3DDevice9 *d = deviceInterface(device_);
    for (unsigned rs = 0; rs < kRenderStateCount; ++rs)
        if (h.renderStates[rs]) d->SetRenderState(D3DRENDERSTATETYPE(rs), v.renderStates[rs]);
    for (unsigned t = 0; t < kTransformStates; ++t)
        if (h.transforms[t])
            d->SetTransform(D3DTRANSFORMSTATETYPE(t), transformOf(v, D3DTRANSFORMSTATETYPE(t)));
    for (unsigned stage = 0; stage < kMaxTextureStages; ++stage)
        for (unsigned tss = 0; tss < kTextureStageStateCount; ++tss)
            if (h.stageStates[stage][tss])
                d->SetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(tss), v.textureStageStates[stage][tss]);
    for (unsigned slot = 0; slot < kMaxSamplers; ++slot)
        for (unsigned ss = 0; ss < kSamplerStateCount; ++ss)
            if (h.samplerStates[slot][ss])
                d->SetSamplerState(samplerOfSlot(slot), D3DSAMPLERSTATETYPE(ss), v.samplerStates[slot][ss]);
    for (DWORD index : h.lights) {
        auto it = v.lights.find(index);
        if (it == v.lights.end()) continue; // held, but the device had no such light to capture
        d->SetLight(index, &it->second.light);
        d->LightEnable(index, it->second.enabled);
    }
    for (unsigned s = 0; s < kMaxStreams; ++s) {
        if (h.streams[s]) d->SetStreamSource(s, v.streams[s].buffer, v.streams[s].offset, v.streams[s].stride);
        if (h.frequencies[s]) d->SetStreamSourceFreq(s, v.streams[s].frequency);
    }
    for (unsigned slot = 0; slot < kMaxSamplers; ++slot)
        if (h.textures[slot])
            d->SetTexture(samplerNumber(slot), v.textures[slot] ? v.textures[slot]->baseTexture() : nullptr);
    for (unsigned p = 0; p < kMaxClipPlanes; ++p)
        if (h.clipPlanes[p]) d->SetClipPlane(p, v.clipPlanes[p].data());
    if (h.material) d->SetMaterial(&v.material);
    if (h.viewport) d->SetViewport(&v.viewport); // refused when it no longer fits the target
    if (h.scissor) d->SetScissorRect(&v.scissorRect);
    if (h.indices) d->SetIndices(v.indices);
    if (h.declaration) d->SetVertexDeclaration(v.vertexDeclaration);
    return D3D_OK;
}

} // namespace d3d9emu::api
