// Device9: Set* and Get* of the device state. A rejected call changes nothing.
#include "api/device9.h"
#include "util/log.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace d3d9emu::api {

namespace {

D3DMATRIX multiply(const D3DMATRIX &a, const D3DMATRIX &b)
{
    D3DMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] + a.m[i][3] * b.m[3][j];
    return r;
}

// Render states the fixed-function vertex program reads: a change re-runs the reduction.
bool affectsFfp(D3DRENDERSTATETYPE state)
{
    switch (state) {
    case D3DRS_LIGHTING: case D3DRS_AMBIENT: case D3DRS_COLORVERTEX: case D3DRS_LOCALVIEWER:
    case D3DRS_NORMALIZENORMALS: case D3DRS_SPECULARENABLE: case D3DRS_DIFFUSEMATERIALSOURCE:
    case D3DRS_SPECULARMATERIALSOURCE: case D3DRS_AMBIENTMATERIALSOURCE: case D3DRS_EMISSIVEMATERIALSOURCE:
    case D3DRS_TEXTUREFACTOR: case D3DRS_ALPHATESTENABLE: case D3DRS_ALPHAFUNC:
    case D3DRS_FOGENABLE: case D3DRS_FOGCOLOR: case D3DRS_FOGTABLEMODE: case D3DRS_FOGVERTEXMODE:
    case D3DRS_FOGSTART: case D3DRS_FOGEND: case D3DRS_FOGDENSITY: case D3DRS_RANGEFOGENABLE:
    case D3DRS_CLIPPLANEENABLE: case D3DRS_CLIPPING:
        return true;
    default:
        return false;
    }
}

} // namespace

// While a state block records, Set* calls write into it and leave the device's state as it
// was (Get* still answers the device's), as in Wine.
DeviceState &Device9::setTarget() { return recording_ ? recording_->values : state_; }

HeldStates *Device9::recordingHeld() { return recording_ ? &recording_->held : nullptr; }

// The light SetLight or LightEnable writes: one never set is made with the documented
// default light. A block recording only LightEnable takes the device's light to go with it.
LightSlot &Device9::lightToSet(DWORD index)
{
    if (HeldStates *held = recordingHeld()) held->lights.insert(index);
    DeviceState &s = setTarget();
    auto it = s.lights.find(index);
    if (it == s.lights.end()) {
        auto current = state_.lights.find(index);
        LightSlot slot;
        slot.light = defaultLight();
        if (recording_ && current != state_.lights.end()) slot = current->second;
        it = s.lights.emplace(index, slot).first;
    }
    return it->second;
}

void Device9::setDeclaration(VertexDeclaration9 *declaration)
{
    VertexDeclaration9 *&slot = setTarget().vertexDeclaration;
    if (HeldStates *held = recordingHeld()) held->declaration = true;
    else if (declaration != slot) ffpDirty_ = true;
    rebind<VertexDeclaration9>(slot, declaration);
}

HRESULT Device9::SetTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX *matrix)
{
    const auto guard = lock();
    D3DMATRIX *slot = transformOf(setTarget(), state);
    if (!matrix || !slot) return D3DERR_INVALIDCALL;
    if (HeldStates *held = recordingHeld()) held->transforms.set(state);
    else if (std::memcmp(slot, matrix, sizeof *matrix) != 0) ffpDirty_ = true;
    *slot = *matrix;
    return D3D_OK;
}

HRESULT Device9::GetTransform(D3DTRANSFORMSTATETYPE state, D3DMATRIX *matrix)
{
    const auto guard = lock();
    D3DMATRIX *slot = transformOf(state_, state);
    if (!matrix || !slot) return D3DERR_INVALIDCALL;
    *matrix = *slot;
    return D3D_OK;
}

HRESULT Device9::MultiplyTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX *matrix)
{
    const auto guard = lock();
    D3DMATRIX *slot = transformOf(state_, state);
    if (!matrix || !slot) return D3DERR_INVALIDCALL;
    // The new matrix is applied first: M = matrix * M, in D3D's row-vector order. Not
    // recorded in a state block: Wine's tests find Windows applying it to the device.
    *slot = multiply(*matrix, *slot);
    ffpDirty_ = true;
    return D3D_OK;
}

HRESULT Device9::SetViewport(const D3DVIEWPORT9 *vp)
{
    const auto guard = lock();
    if (!vp) return D3DERR_INVALIDCALL;
    const backend::SurfaceDesc &rt = state_.renderTargets[0]->desc();
    // The viewport must lie inside the render target and cover at least one pixel.
    if (vp->Width == 0 || vp->Height == 0 || uint64_t(vp->X) + vp->Width > rt.width ||
        uint64_t(vp->Y) + vp->Height > rt.height)
        return D3DERR_INVALIDCALL;
    if (!(vp->MinZ >= 0.0f && vp->MinZ <= 1.0f && vp->MaxZ >= 0.0f && vp->MaxZ <= 1.0f))
        return D3DERR_INVALIDCALL;
    setTarget().viewport = *vp;
    if (HeldStates *held = recordingHeld()) held->viewport = true;
    return D3D_OK;
}

HRESULT Device9::GetViewport(D3DVIEWPORT9 *vp)
{
    const auto guard = lock();
    if (!vp) return D3DERR_INVALIDCALL;
    *vp = state_.viewport;
    return D3D_OK;
}

HRESULT Device9::SetMaterial(const D3DMATERIAL9 *material)
{
    const auto guard = lock();
    if (!material) return D3DERR_INVALIDCALL;
    DeviceState &s = setTarget();
    if (HeldStates *held = recordingHeld()) held->material = true;
    else if (std::memcmp(&s.material, material, sizeof *material) != 0) ffpDirty_ = true;
    s.material = *material;
    return D3D_OK;
}

HRESULT Device9::GetMaterial(D3DMATERIAL9 *material)
{
    const auto guard = lock();
    if (!material) return D3DERR_INVALIDCALL;
    *material = state_.material;
    return D3D_OK;
}

HRESULT Device9::SetLight(DWORD index, const D3DLIGHT9 *light)
{
    const auto guard = lock();
    if (!light) return D3DERR_INVALIDCALL;
    // D3D9 accepts a light of an undefined type; such a light lights nothing.
    const bool knownType = light->Type >= D3DLIGHT_POINT && light->Type <= D3DLIGHT_DIRECTIONAL;
    if (knownType) {
        const D3DVECTOR &d = light->Direction;
        const bool needsDirection = light->Type != D3DLIGHT_POINT;
        if (needsDirection && !(d.x * d.x + d.y * d.y + d.z * d.z > 0.0f)) return D3DERR_INVALIDCALL;
        if (light->Type != D3DLIGHT_DIRECTIONAL && !(light->Range >= 0.0f)) return D3DERR_INVALIDCALL;
        if (light->Type == D3DLIGHT_SPOT && !(light->Falloff >= 0.0f)) return D3DERR_INVALIDCALL;
    }
    LightSlot &slot = lightToSet(index); // keeps the enable state of an existing index
    if (!recording_ && std::memcmp(&slot.light, light, sizeof *light) != 0) ffpDirty_ = true;
    slot.light = *light;
    return D3D_OK;
}

HRESULT Device9::GetLight(DWORD index, D3DLIGHT9 *light)
{
    const auto guard = lock();
    if (!light) return D3DERR_INVALIDCALL;
    auto it = state_.lights.find(index);
    if (it == state_.lights.end()) return D3DERR_INVALIDCALL;
    *light = it->second.light;
    return D3D_OK;
}

HRESULT Device9::LightEnable(DWORD index, BOOL enable)
{
    const auto guard = lock();
    LightSlot &slot = lightToSet(index);
    if (!recording_ && slot.enabled != (enable != FALSE)) ffpDirty_ = true;
    slot.enabled = enable != FALSE;
    return D3D_OK;
}

HRESULT Device9::GetLightEnable(DWORD index, BOOL *enable)
{
    const auto guard = lock();
    if (!enable) return D3DERR_INVALIDCALL;
    auto it = state_.lights.find(index);
    if (it == state_.lights.end()) return D3DERR_INVALIDCALL;
    // D3D9 reports an enabled light as 128, not TRUE; programs compare with != 0.
    *enable = it->second.enabled ? 128 : 0;
    return D3D_OK;
}

HRESULT Device9::SetClipPlane(DWORD index, const float *plane)
{
    const auto guard = lock();
    if (!plane || index >= kMaxClipPlanes) return D3DERR_INVALIDCALL;
    float *slot = setTarget().clipPlanes[index].data();
    if (HeldStates *held = recordingHeld()) held->clipPlanes.set(index);
    else if (std::memcmp(slot, plane, sizeof(float) * 4) != 0) ffpDirty_ = true;
    std::memcpy(slot, plane, sizeof(float) * 4);
    return D3D_OK;
}

HRESULT Device9::GetClipPlane(DWORD index, float *plane)
{
    const auto guard = lock();
    if (!plane || index >= kMaxClipPlanes) return D3DERR_INVALIDCALL;
    std::memcpy(plane, state_.clipPlanes[index].data(), sizeof(float) * 4);
    return D3D_OK;
}

HRESULT Device9::SetRenderState(D3DRENDERSTATETYPE state, DWORD value)
{
    const auto guard = lock();
    if (!isValidRenderState(state)) return D3DERR_INVALIDCALL;
    DWORD &slot = setTarget().renderStates[state];
    if (HeldStates *held = recordingHeld()) held->renderStates.set(state);
    else if (slot != value && affectsFfp(state)) ffpDirty_ = true;
    slot = value;
    return D3D_OK;
}

HRESULT Device9::GetRenderState(D3DRENDERSTATETYPE state, DWORD *value)
{
    const auto guard = lock();
    if (!value || !isValidRenderState(state)) return D3DERR_INVALIDCALL;
    *value = state_.renderStates[state];
    return D3D_OK;
}

HRESULT Device9::GetTextureStageState(DWORD stage, D3DTEXTURESTAGESTATETYPE type, DWORD *value)
{
    const auto guard = lock();
    if (!value || stage >= kMaxTextureStages || !isValidTextureStageState(type)) return D3DERR_INVALIDCALL;
    *value = state_.textureStageStates[stage][type];
    return D3D_OK;
}

HRESULT Device9::SetTextureStageState(DWORD stage, D3DTEXTURESTAGESTATETYPE type, DWORD value)
{
    const auto guard = lock();
    if (stage >= kMaxTextureStages || !isValidTextureStageState(type)) return D3DERR_INVALIDCALL;
    DWORD &slot = setTarget().textureStageStates[stage][type];
    if (HeldStates *held = recordingHeld()) held->stageStates[stage].set(type);
    else if (slot != value) ffpDirty_ = true; // the stages are the key's pixel half
    slot = value;
    return D3D_OK;
}

HRESULT Device9::GetTexture(DWORD stage, IDirect3DBaseTexture9 **texture)
{
    const auto guard = lock();
    const int slot = samplerSlot(stage);
    if (!texture || slot < 0) return D3DERR_INVALIDCALL;
    *texture = nullptr;
    if (TextureImages *t = state_.textures[size_t(slot)]) {
        *texture = t->baseTexture();
        (*texture)->AddRef();
    }
    return D3D_OK;
}

// Samplers 8-15, the displacement map's and the vertex shaders' hold their textures as
// Windows' do, for Get and state blocks; fixed function samples only stages 0-7.
HRESULT Device9::SetTexture(DWORD stage, IDirect3DBaseTexture9 *texture)
{
    const auto guard = lock();
    const int slot = samplerSlot(stage);
    if (slot < 0) return D3DERR_INVALIDCALL;
    // Every texture this device makes is a TextureImages; one of another device is refused.
    TextureImages *t = textureImages(texture);
    if (t && (t->owner() != this || t->pool() == D3DPOOL_SYSTEMMEM || t->pool() == D3DPOOL_SCRATCH))
        return D3DERR_INVALIDCALL;
    TextureImages *&bound = setTarget().textures[size_t(slot)];
    if (HeldStates *held = recordingHeld()) held->textures.set(size_t(slot));
    else if (stage < kMaxTextureStages &&
             ((bound != nullptr) != (t != nullptr) || (bound && bound->kind() != t->kind())))
        ffpDirty_ = true;
    rebind<TextureImages>(bound, t);
    return D3D_OK;
}

HRESULT Device9::GetSamplerState(DWORD sampler, D3DSAMPLERSTATETYPE type, DWORD *value)
{
    const auto guard = lock();
    const int slot = samplerSlot(sampler);
    if (!value || slot < 0 || !isValidSamplerState(type)) return D3DERR_INVALIDCALL;
    *value = state_.samplerStates[size_t(slot)][type];
    return D3D_OK;
}

HRESULT Device9::SetSamplerState(DWORD sampler, D3DSAMPLERSTATETYPE type, DWORD value)
{
    const auto guard = lock();
    const int slot = samplerSlot(sampler);
    if (slot < 0 || !isValidSamplerState(type)) return D3DERR_INVALIDCALL;
    setTarget().samplerStates[size_t(slot)][type] = value;
    if (HeldStates *held = recordingHeld()) held->samplerStates[size_t(slot)].set(type);
    return D3D_OK;
}

HRESULT Device9::SetScissorRect(const RECT *rect)
{
    const auto guard = lock();
    if (!rect) return D3DERR_INVALIDCALL;
    setTarget().scissorRect = *rect;
    if (HeldStates *held = recordingHeld()) held->scissor = true;
    return D3D_OK;
}

HRESULT Device9::GetScissorRect(RECT *rect)
{
    const auto guard = lock();
    if (!rect) return D3DERR_INVALIDCALL;
    *rect = state_.scissorRect;
    return D3D_OK;
}

// SetFVF sets a declaration made of the code, one per code for the device's life (Wine's
// tests record Windows handing the same object back). SetFVF(0) changes nothing. D3D9 takes
// any code: an invalid one gets a declaration with nothing to draw, and the draw fails.
VertexDeclaration9 *Device9::fvfDeclaration(DWORD fvf)
{
    VertexDeclaration9 *&declaration = fvfDeclarations_[fvf];
    if (!declaration) {
        std::vector<D3DVERTEXELEMENT9> elements;
        if (!declarationFromFvf(fvf, elements)) elements.clear();
        declaration = new VertexDeclaration9(this, std::move(elements), fvf);
    }
    return declaration;
}

HRESULT Device9::SetFVF(DWORD fvf)
{
    const auto guard = lock();
    if (fvf == 0) return D3D_OK;
    setDeclaration(fvfDeclaration(fvf));
    return D3D_OK;
}

HRESULT Device9::GetFVF(DWORD *fvf)
{
    const auto guard = lock();
    if (!fvf) return D3DERR_INVALIDCALL;
    const VertexDeclaration9 *d = state_.vertexDeclaration;
    *fvf = !d ? 0 : d->fromFvf() ? d->fromFvf() : d->fvf();
    return D3D_OK;
}

HRESULT Device9::CreateVertexDeclaration(const D3DVERTEXELEMENT9 *elements, IDirect3DVertexDeclaration9 **declaration)
{
    const auto guard = lock();
    if (!declaration) return D3DERR_INVALIDCALL;
    *declaration = nullptr;
    if (!elements) return D3DERR_INVALIDCALL;
    std::vector<D3DVERTEXELEMENT9> read;
    const HRESULT hr = readDeclaration(elements, read);
    if (FAILED(hr)) return hr;
    *declaration = new VertexDeclaration9(this, std::move(read), 0);
    return D3D_OK;
}

HRESULT Device9::SetVertexDeclaration(IDirect3DVertexDeclaration9 *declaration)
{
    const auto guard = lock();
    setDeclaration(static_cast<VertexDeclaration9 *>(declaration));
    return D3D_OK;
}

HRESULT Device9::GetVertexDeclaration(IDirect3DVertexDeclaration9 **declaration)
{
    const auto guard = lock();
    if (!declaration) return D3DERR_INVALIDCALL;
    *declaration = state_.vertexDeclaration;
    if (*declaration) (*declaration)->AddRef();
    return D3D_OK;
}

HRESULT Device9::SetStreamSource(UINT stream, IDirect3DVertexBuffer9 *buffer, UINT offset, UINT stride)
{
    const auto guard = lock();
    if (stream >= kMaxStreams) return D3DERR_INVALIDCALL;
    if (offset & 3) return D3DERR_INVALIDCALL; // offsets are multiples of 4, as on D3D9 hardware
    StreamSource &s = setTarget().streams[stream];
    if (HeldStates *held = recordingHeld()) held->streams.set(stream);
    rebind<VertexBuffer9>(s.buffer, static_cast<VertexBuffer9 *>(buffer));
    s.offset = offset;
    s.stride = stride;
    return D3D_OK;
}

HRESULT Device9::GetStreamSource(UINT stream, IDirect3DVertexBuffer9 **buffer, UINT *offset, UINT *stride)
{
    const auto guard = lock();
    if (stream >= kMaxStreams || !buffer || !offset || !stride) return D3DERR_INVALIDCALL;
    const StreamSource &s = state_.streams[stream];
    *buffer = s.buffer;
    if (s.buffer) s.buffer->AddRef();
    *offset = s.offset;
    *stride = s.stride;
    return D3D_OK;
}

HRESULT Device9::SetStreamSourceFreq(UINT stream, UINT setting)
{
    const auto guard = lock();
    // Refused: a zero divider and instance data in stream 0 (recorded answers of Windows),
    // both kinds of data at once (as Wine refuses it).
    const UINT kinds = setting & (D3DSTREAMSOURCE_INDEXEDDATA | D3DSTREAMSOURCE_INSTANCEDATA);
    if (stream >= kMaxStreams || setting == 0) return D3DERR_INVALIDCALL;
    if (kinds == (D3DSTREAMSOURCE_INDEXEDDATA | D3DSTREAMSOURCE_INSTANCEDATA)) return D3DERR_INVALIDCALL;
    if (stream == 0 && kinds == D3DSTREAMSOURCE_INSTANCEDATA) return D3DERR_INVALIDCALL;
    setTarget().streams[stream].frequency = setting;
    if (HeldStates *held = recordingHeld()) held->frequencies.set(stream);
    return D3D_OK;
}

HRESULT Device9::GetStreamSourceFreq(UINT stream, UINT *setting)
{
    const auto guard = lock();
    if (stream >= kMaxStreams || !setting) return D3DERR_INVALIDCALL;
    *setting = state_.streams[stream].frequency;
    return D3D_OK;
}

HRESULT Device9::SetIndices(IDirect3DIndexBuffer9 *buffer)
{
    const auto guard = lock();
    rebind<IndexBuffer9>(setTarget().indices, static_cast<IndexBuffer9 *>(buffer));
    if (HeldStates *held = recordingHeld()) held->indices = true;
    return D3D_OK;
}

HRESULT Device9::GetIndices(IDirect3DIndexBuffer9 **buffer)
{
    const auto guard = lock();
    if (!buffer) return D3DERR_INVALIDCALL;
    *buffer = state_.indices;
    if (state_.indices) state_.indices->AddRef();
    return D3D_OK;
}

HRESULT Device9::SetRenderTarget(DWORD index, IDirect3DSurface9 *surface)
{
    const auto guard = lock();
    if (index >= 1) return D3DERR_INVALIDCALL; // NumSimultaneousRTs is 1
    auto *s = static_cast<Surface9 *>(surface);
    if (!s || !(s->usage() & D3DUSAGE_RENDERTARGET)) return D3DERR_INVALIDCALL;
    rebind<Surface9>(state_.renderTargets[0], s);
    // Setting render target 0 resets the viewport and scissor rectangle to the whole target.
    const backend::SurfaceDesc &d = s->desc();
    state_.viewport = D3DVIEWPORT9{0, 0, d.width, d.height, 0.0f, 1.0f};
    state_.scissorRect = RECT{0, 0, LONG(d.width), LONG(d.height)};
    return D3D_OK;
}

HRESULT Device9::GetRenderTarget(DWORD index, IDirect3DSurface9 **surface)
{
    const auto guard = lock();
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    if (index >= kMaxRenderTargets) return D3DERR_INVALIDCALL;
    Surface9 *s = state_.renderTargets[index];
    if (!s) return D3DERR_NOTFOUND;
    s->AddRef();
    *surface = s;
    return D3D_OK;
}

HRESULT Device9::SetDepthStencilSurface(IDirect3DSurface9 *surface)
{
    const auto guard = lock();
    auto *s = static_cast<Surface9 *>(surface);
    if (s && !(s->usage() & D3DUSAGE_DEPTHSTENCIL)) return D3DERR_INVALIDCALL;
    rebind<Surface9>(state_.depthStencil, s);
    return D3D_OK;
}

HRESULT Device9::GetDepthStencilSurface(IDirect3DSurface9 **surface)
{
    const auto guard = lock();
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = state_.depthStencil;
    if (!state_.depthStencil) return D3DERR_NOTFOUND;
    state_.depthStencil->AddRef();
    return D3D_OK;
}

HRESULT Device9::SetSoftwareVertexProcessing(BOOL) { return D3D_OK; }

BOOL Device9::GetSoftwareVertexProcessing()
{
    const auto guard = lock();
    return (creation_.BehaviorFlags & D3DCREATE_SOFTWARE_VERTEXPROCESSING) ? TRUE : FALSE;
}

// N-patches: the segments are kept, and draws stay untessellated, as on Windows' drivers
// without D3DDEVCAPS_NPATCHES (which the caps do not claim): the mode is a hint.
HRESULT Device9::SetNPatchMode(float segments)
{
    const auto guard = lock();
    nPatchSegments_ = segments;
    return D3D_OK;
}

float Device9::GetNPatchMode()
{
    const auto guard = lock();
    return nPatchSegments_;
}

HRESULT Device9::SetClipStatus(const D3DCLIPSTATUS9 *status) { return status ? D3D_OK : D3DERR_INVALIDCALL; }

HRESULT Device9::GetClipStatus(D3DCLIPSTATUS9 *status)
{
    const auto guard = lock();
    if (!status) return D3DERR_INVALIDCALL;
    status->ClipUnion = 0;
    status->ClipIntersection = 0xFFFFFFFF;
    return D3D_OK;
}

HRESULT Device9::ValidateDevice(DWORD *passes)
{
    const auto guard = lock();
    if (!passes) return D3DERR_INVALIDCALL;
    *passes = 1;
    return D3D_OK;
}

HRESULT Device9::CreateStateBlock(D3DSTATEBLOCKTYPE type, IDirect3DStateBlock9 **block)
{
    const auto guard = lock();
    if (!block) return D3DERR_INVALIDCALL;
    *block = nullptr;
    if (recording_ || (type != D3DSBT_ALL && type != D3DSBT_PIXELSTATE && type != D3DSBT_VERTEXSTATE))
        return D3DERR_INVALIDCALL;
    *block = new StateBlock9(this, type, state_);
    return D3D_OK;
}

HRESULT Device9::BeginStateBlock()
{
    const auto guard = lock();
    if (recording_) return D3DERR_INVALIDCALL;
    recording_ = std::make_unique<BlockContents>();
    return D3D_OK;
}

HRESULT Device9::EndStateBlock(IDirect3DStateBlock9 **block)
{
    const auto guard = lock();
    if (!block) return D3DERR_INVALIDCALL;
    *block = nullptr;
    if (!recording_) return D3DERR_INVALIDCALL;
    *block = new StateBlock9(this, std::move(recording_));
    return D3D_OK;
}

// Texture palettes: numbers 0 to 65535, 256 entries each. The caps do not claim
// D3DPTEXTURECAPS_ALPHAPALETTE, so every entry's alpha (peFlags) must be 255.
HRESULT Device9::SetPaletteEntries(UINT number, const PALETTEENTRY *entries)
{
    const auto guard = lock();
    if (!entries || number > 0xFFFF) return D3DERR_INVALIDCALL;
    for (unsigned i = 0; i < 256; ++i)
        if (entries[i].peFlags != 0xFF) return D3DERR_INVALIDCALL;
    std::copy(entries, entries + 256, palettes_[number].begin());
    return D3D_OK;
}

HRESULT Device9::GetPaletteEntries(UINT number, PALETTEENTRY *entries)
{
    const auto guard = lock();
    const auto it = palettes_.find(number);
    if (!entries || it == palettes_.end()) return D3DERR_INVALIDCALL; // never set
    std::copy(it->second.begin(), it->second.end(), entries);
    return D3D_OK;
}

HRESULT Device9::SetCurrentTexturePalette(UINT number)
{
    const auto guard = lock();
    if (number > 0xFFFF) return D3DERR_INVALIDCALL;
    currentPalette_ = number;
    return D3D_OK;
}

HRESULT Device9::GetCurrentTexturePalette(UINT *number)
{
    const auto guard = lock();
    if (!number) return D3DERR_INVALIDCALL;
    *number = currentPalette_;
    return D3D_OK;
}

} // namespace d3d9emu::api
