// Reference counting for the D3DX objects that belong to no device (buffers, matrix stacks):
// QueryInterface answers IUnknown and the object's own interface.
#pragma once

#include <d3d9.h>

#include <atomic>

namespace d3d9emu::d3dx {

template <class Interface>
class ComRef : public Interface {
public:
    explicit ComRef(const GUID &iid) : iid_(iid) {}
    virtual ~ComRef() = default;

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override
    {
        if (!object) return E_POINTER;
        if (riid == IID_IUnknown || riid == iid_) {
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
    std::atomic<ULONG> refs_{1};
};

} // namespace d3d9emu::d3dx
