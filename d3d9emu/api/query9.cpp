#include "api/query9.h"
#include "api/device9.h"

#include <cstring>

namespace d3d9emu::api {

Query9::Query9(Device9 *device, D3DQUERYTYPE type) : DeviceChild(device, false, "IDirect3DQuery9"), type_(type) {}

Query9::~Query9()
{
    const auto guard = lockDevice(device_);
    device_->endOcclusionQuery(this);
}

HRESULT Query9::QueryInterface(REFIID riid, void **object)
{
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DQuery9)) {
        AddRef();
        *object = static_cast<IDirect3DQuery9 *>(this);
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

HRESULT Query9::GetDevice(IDirect3DDevice9 **device)
{
    if (!device) return D3DERR_INVALIDCALL;
    *device = deviceInterface(device_);
    (*device)->AddRef();
    return D3D_OK;
}

DWORD Query9::GetDataSize() { return type_ == D3DQUERYTYPE_EVENT ? sizeof(BOOL) : sizeof(DWORD); }

HRESULT Query9::Issue(DWORD flags)
{
    const auto guard = lockDevice(device_);
    if (type_ == D3DQUERYTYPE_EVENT) {
        // An event only has an end: it signals once the work before it is done.
        if (flags != D3DISSUE_END) return D3DERR_INVALIDCALL;
        fence_ = device_->backend().fence();
        state_ = State::Issued;
        return D3D_OK;
    }
    if (flags == D3DISSUE_BEGIN) {
        samples = 0;
        state_ = State::Building;
        device_->beginOcclusionQuery(this);
        return D3D_OK;
    }
    if (flags == D3DISSUE_END) {
        // END without BEGIN is an empty query, as D3D9 treats it.
        if (state_ != State::Building) samples = 0;
        device_->endOcclusionQuery(this);
        state_ = State::Issued;
        return D3D_OK;
    }
    return D3DERR_INVALIDCALL;
}

HRESULT Query9::GetData(void *data, DWORD size, DWORD flags)
{
    const auto guard = lockDevice(device_);
    if (flags & ~DWORD(D3DGETDATA_FLUSH)) return D3DERR_INVALIDCALL;
    if (state_ == State::Building) return S_FALSE;
    if (state_ == State::Fresh && type_ == D3DQUERYTYPE_OCCLUSION) return D3DERR_INVALIDCALL;
    if (data ? size < GetDataSize() : size != 0) return D3DERR_INVALIDCALL;
    if (type_ == D3DQUERYTYPE_EVENT) {
        // Done once the work before the Issue has completed; asked, never waited for.
        if (state_ == State::Issued && !device_->backend().done(fence_, (flags & D3DGETDATA_FLUSH) != 0)) return S_FALSE;
        const BOOL done = TRUE;
        if (data) std::memcpy(data, &done, sizeof done);
        return S_OK;
    }
    if (!data) return S_OK;
    const DWORD count = samples > 0xFFFFFFFFu ? 0xFFFFFFFFu : DWORD(samples);
    std::memcpy(data, &count, sizeof count);
    return S_OK;
}

} // namespace d3d9emu::api
