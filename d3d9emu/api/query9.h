// IDirect3DQuery9: EVENT (completion of earlier work) and OCCLUSION (samples that passed
// the depth test between Issue(BEGIN) and Issue(END)).
#pragma once

#include "api/com_object.h"

#include <cstdint>

namespace d3d9emu::api {

class Query9 final : public DeviceChild<IDirect3DQuery9> {
public:
    Query9(Device9 *device, D3DQUERYTYPE type);
    ~Query9() override;

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override;
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override;
    D3DQUERYTYPE STDMETHODCALLTYPE GetType() override { return type_; }
    DWORD STDMETHODCALLTYPE GetDataSize() override;
    HRESULT STDMETHODCALLTYPE Issue(DWORD flags) override;
    HRESULT STDMETHODCALLTYPE GetData(void *data, DWORD size, DWORD flags) override;

    // Samples are counted here while the query is between BEGIN and END.
    uint64_t samples = 0;

private:
    enum class State { Fresh, Building, Issued };
    D3DQUERYTYPE type_;
    State state_ = State::Fresh;
    uint64_t fence_ = 0; // an event's: the backend's point at its Issue
};

} // namespace d3d9emu::api
