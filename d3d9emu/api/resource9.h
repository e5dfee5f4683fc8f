// The IDirect3DResource9 part every resource shares: device, private data, priority.
#pragma once

#include "api/com_object.h"

#include <cstring>
#include <map>
#include <vector>

namespace d3d9emu::api {

IDirect3DDevice9 *deviceInterface(Device9 *device);

// What a buffer or surface holds of its device while it lives: its bytes of the device's
// memory budget and, for the application's D3DPOOL_DEFAULT resources, a place in the
// count that makes Reset refuse. (Defined in device9.cpp.)
class DeviceMemory {
public:
    DeviceMemory(Device9 *device, uint64_t bytes, bool blocksReset);
    ~DeviceMemory();
    DeviceMemory(const DeviceMemory &) = delete;
    DeviceMemory &operator=(const DeviceMemory &) = delete;

private:
    Device9 *device_;
    uint64_t bytes_;
    bool blocksReset_;
};

struct GuidLess {
    bool operator()(const GUID &a, const GUID &b) const { return std::memcmp(&a, &b, sizeof(GUID)) < 0; }
};

// SetPrivateData, GetPrivateData and FreePrivateData's store, for resources and volumes.
class PrivateData {
public:
    HRESULT set(REFGUID guid, const void *data, DWORD size, DWORD flags)
    {
        if (!data && size) return D3DERR_INVALIDCALL;
        if (flags & D3DSPD_IUNKNOWN) return D3DERR_INVALIDCALL; // IUnknown private data is not kept
        const uint8_t *bytes = static_cast<const uint8_t *>(data);
        entries_[guid].assign(bytes, bytes + size);
        return D3D_OK;
    }
    HRESULT get(REFGUID guid, void *data, DWORD *size) const
    {
        if (!size) return D3DERR_INVALIDCALL;
        auto it = entries_.find(guid);
        if (it == entries_.end()) return D3DERR_NOTFOUND;
        const DWORD have = DWORD(it->second.size());
        if (!data || *size < have) {
            *size = have;
            return data ? D3DERR_MOREDATA : D3D_OK;
        }
        std::memcpy(data, it->second.data(), have);
        *size = have;
        return D3D_OK;
    }
    HRESULT free(REFGUID guid) { return entries_.erase(guid) ? D3D_OK : D3DERR_NOTFOUND; }

private:
    std::map<GUID, std::vector<uint8_t>, GuidLess> entries_;
};

template <class Interface, D3DRESOURCETYPE Type>
class Resource9 : public DeviceChild<Interface> {
public:
    Resource9(Device9 *device, bool ownedByDevice, const GUID &iid, const char *kind)
        : DeviceChild<Interface>(device, ownedByDevice, kind), iid_(iid) {}

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override
    {
        if (!object) return E_POINTER;
        if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DResource9) || IsEqualGUID(riid, iid_)) {
            this->AddRef();
            *object = static_cast<Interface *>(this);
            return S_OK;
        }
        *object = nullptr;
        return E_NOINTERFACE;
    }

    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override
    {
        if (!device) return D3DERR_INVALIDCALL;
        *device = deviceInterface(this->device_);
        (*device)->AddRef();
        return D3D_OK;
    }

    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID guid, const void *data, DWORD size, DWORD flags) override
    {
        const auto guard = lockDevice(this->device_);
        return privateData_.set(guid, data, size, flags);
    }
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID guid, void *data, DWORD *size) override
    {
        const auto guard = lockDevice(this->device_);
        return privateData_.get(guid, data, size);
    }
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID guid) override
    {
        const auto guard = lockDevice(this->device_);
        return privateData_.free(guid);
    }

    DWORD STDMETHODCALLTYPE SetPriority(DWORD priority) override
    {
        const DWORD old = priority_;
        priority_ = priority;
        return old;
    }
    DWORD STDMETHODCALLTYPE GetPriority() override { return priority_; }
    void STDMETHODCALLTYPE PreLoad() override {}
    D3DRESOURCETYPE STDMETHODCALLTYPE GetType() override { return Type; }

private:
    GUID iid_;
    DWORD priority_ = 0;
    PrivateData privateData_;
};

} // namespace d3d9emu::api
