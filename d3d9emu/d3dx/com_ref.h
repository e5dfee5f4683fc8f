// Reference counting for the D3DX objects: QueryInterface answers IUnknown, the object's own
// interface and, where it has one, the interface it extends (ID3DXBaseMesh for ID3DXMesh).
#pragma once

#include <d3d9.h>

#include <atomic>

namespace d3d9emu::d3dx {

template <class Interface>
class ComRef : public Interface {
public:
    explicit ComRef(const GUID &iid, const GUID *baseIid = nullptr) : iid_(iid), baseIid_(baseIid) {}
    virtual ~ComRef() = default;

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override
    {
        if (!object) return E_POINTER;
        if (riid == IID_IUnknown || riid == iid_ || (baseIid_ && riid == *baseIid_)) {
            AddRef();
            *object = static_cast<Interface *>(this);
            return S_OK;
        }
        *object = nullptr;
        return E_NOINTERFACE;
    }
    ULONG STDMETHODCALLTYPE AddRef() override { return ++refs_; }
    ULONG STDMETHODCALLTYPE Release() override
    {
        if (refs_ == 0) return 0; // an over-release is ignored rather than wrapping around
        const ULONG r = --refs_;
        if (r == 0) delete this;
        return r;
    }

private:
    const GUID &iid_;
    const GUID *baseIid_;
    std::atomic<ULONG> refs_{1};
};

// GetDevice of an object that holds its device: a new reference to it.
inline HRESULT handOutDevice(IDirect3DDevice9 *held, IDirect3DDevice9 **device)
{
    if (!device) return D3DERR_INVALIDCALL;
    held->AddRef();
    *device = held;
    return D3D_OK;
}

} // namespace d3d9emu::d3dx
