// DeviceState: everything the application has set on a device, as plain data.
// The API layer writes it; the FFP reduction reads it at draw time. No behaviour here
// beyond the documented defaults and the question "is this a state D3D9 has?".
#pragma once

#include <d3d9.h>

#include <array>
#include <cstdint>
#include <map>

namespace d3d9emu {

namespace api {
class VertexBuffer9;
class IndexBuffer9;
class Surface9;
class TextureImages;
class VertexDeclaration9;
} // namespace api

constexpr unsigned kMaxActiveLights = 8;
constexpr unsigned kMaxStreams = 16;
constexpr unsigned kMaxTextureStages = 8;
constexpr unsigned kMaxSamplers = 16 + 5; // 16 pixel samplers, then DMAP and 4 vertex samplers
constexpr unsigned kMaxWorldMatrices = 256;
constexpr unsigned kRenderStateCount = D3DRS_BLENDOPALPHA + 1;
constexpr unsigned kTextureStageStateCount = D3DTSS_CONSTANT + 1;
constexpr unsigned kSamplerStateCount = D3DSAMP_DMAPOFFSET + 1;
constexpr unsigned kMaxClipPlanes = 6;
constexpr unsigned kMaxRenderTargets = 4;

struct LightSlot {
    D3DLIGHT9 light;
    bool enabled = false;
};

struct StreamSource {
    api::VertexBuffer9 *buffer = nullptr;
    UINT offset = 0;
    UINT stride = 0;
    UINT frequency = 1;
};

struct DeviceState {
    std::array<DWORD, kRenderStateCount> renderStates{};
    std::array<D3DMATRIX, kMaxWorldMatrices> world{};
    D3DMATRIX view{};
    D3DMATRIX projection{};
    std::array<D3DMATRIX, kMaxTextureStages> textureTransform{};
    std::map<DWORD, LightSlot> lights; // sparse: any DWORD index may be set
    D3DMATERIAL9 material{};
    api::VertexDeclaration9 *vertexDeclaration = nullptr; // SetFVF sets one made of its code
    std::array<StreamSource, kMaxStreams> streams{};
    api::IndexBuffer9 *indices = nullptr;
    D3DVIEWPORT9 viewport{};
    RECT scissorRect{};
    std::array<std::array<DWORD, kTextureStageStateCount>, kMaxTextureStages> textureStageStates{};
    std::array<std::array<DWORD, kSamplerStateCount>, kMaxSamplers> samplerStates{};
    std::array<std::array<float, 4>, kMaxClipPlanes> clipPlanes{};
    std::array<api::Surface9 *, kMaxRenderTargets> renderTargets{};
    api::Surface9 *depthStencil = nullptr;
    // By samplerSlot. Fixed function samples 0-7; the others are kept for Get and state
    // blocks, as Windows keeps them for shaders.
    std::array<api::TextureImages *, kMaxSamplers> textures{};

    // Every state at its documented default; hasAutoDepthStencil decides D3DRS_ZENABLE.
    void setDefaults(bool hasAutoDepthStencil);
};

// Whether D3D9 defines this render state, texture stage state or sampler state.
bool isValidRenderState(DWORD state);
bool isValidTextureStageState(DWORD type);
bool isValidSamplerState(DWORD type);

// Maps a sampler number as the API takes it (0-15, D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLER0-3)
// to an index into DeviceState::samplerStates and textures, or -1; samplerNumber(slot) back.
int samplerSlot(DWORD sampler);
DWORD samplerNumber(unsigned slot);

// The D3DLIGHT9 that LightEnable creates for an index that was never set.
D3DLIGHT9 defaultLight();

// The matrix of a transform state (VIEW, PROJECTION, TEXTURE0-7, WORLDMATRIX(0-255)), or
// null for any other value.
D3DMATRIX *transformOf(DeviceState &state, D3DTRANSFORMSTATETYPE type);
const D3DMATRIX *transformOf(const DeviceState &state, D3DTRANSFORMSTATETYPE type);

// The identity matrix.
D3DMATRIX identityMatrix();

} // namespace d3d9emu
