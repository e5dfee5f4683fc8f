// IDirect3DStateBlock9: a set of device states and their values. A block made by
// CreateStateBlock holds the states of its type (D3DSBT_ALL, PIXELSTATE, VERTEXSTATE, with
// the lists Wine's implementation keeps of Windows'), one recorded between BeginStateBlock
// and EndStateBlock exactly the states set in between. Capture takes the held states' values
// from the device; Apply sets them on it through the device's own Set* calls, so that an
// Apply while recording is recorded and an unchanged value reduces nothing.
#pragma once

#include "api/com_object.h"
#include "state/device_state.h"

#include <bitset>
#include <memory>
#include <set>

namespace d3d9emu::api {

constexpr unsigned kTransformStates = 256 + kMaxWorldMatrices; // by D3DTRANSFORMSTATETYPE

// Which states a block holds.
struct HeldStates {
    std::bitset<kRenderStateCount> renderStates;
    std::bitset<kTransformStates> transforms;
    std::array<std::bitset<kTextureStageStateCount>, kMaxTextureStages> stageStates;
    std::array<std::bitset<kSamplerStateCount>, kMaxSamplers> samplerStates;
    std::set<DWORD> lights; // each one's D3DLIGHT9 and enable
    std::bitset<kMaxStreams> streams, frequencies;
    std::bitset<kMaxSamplers> textures; // by samplerSlot
    std::bitset<kMaxClipPlanes> clipPlanes;
    bool material = false, viewport = false, scissor = false, indices = false, declaration = false;
};

// What a block holds and the values; the objects in `values` (buffers, textures, the
// declaration) are bound by it. While recording, the device's Set* calls write here.
struct BlockContents {
    BlockContents() = default;
    BlockContents(const BlockContents &) = delete;
    BlockContents &operator=(const BlockContents &) = delete;
    ~BlockContents();
    HeldStates held;
    DeviceState values;
};

class StateBlock9 final : public DeviceChild<IDirect3DStateBlock9> {
public:
    // A recorded block.
    StateBlock9(Device9 *device, std::unique_ptr<BlockContents> recorded);
    // A block of a predefined type, with the device's values now; `type` is valid.
    StateBlock9(Device9 *device, D3DSTATEBLOCKTYPE type, const DeviceState &current);

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override;
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override;
    HRESULT STDMETHODCALLTYPE Capture() override;
    HRESULT STDMETHODCALLTYPE Apply() override;

private:
    void capture(const DeviceState &from);
    std::unique_ptr<BlockContents> contents_;
};

} // namespace d3d9emu::api
