// IDirect3DVertexDeclaration9: the elements as the application gave them, and what fixed
// function reads of them, worked out once at creation.
#pragma once

#include "api/com_object.h"
#include "ffp/vertex_declaration.h"

#include <vector>

namespace d3d9emu::api {

class VertexDeclaration9 final : public DeviceChild<IDirect3DVertexDeclaration9> {
public:
    // `elements` passed readDeclaration. `fromFvf` is the code of a declaration SetFVF made
    // (owned by the device, shared by every SetFVF of that code), 0 for the application's.
    VertexDeclaration9(Device9 *device, std::vector<D3DVERTEXELEMENT9> elements, DWORD fromFvf);

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override;
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override;
    HRESULT STDMETHODCALLTYPE GetDeclaration(D3DVERTEXELEMENT9 *elements, UINT *count) override;

    const VertexInputs &inputs() const { return inputs_; }
    DWORD fromFvf() const { return fromFvf_; }
    // What GetFVF answers while this declaration is set: Windows gives the FVF code only for
    // a declaration that is one and starts with its position; 0 for every other.
    DWORD fvf() const { return fvf_; }

private:
    std::vector<D3DVERTEXELEMENT9> elements_; // without D3DDECL_END
    VertexInputs inputs_;
    DWORD fromFvf_;
    DWORD fvf_ = 0;
};

} // namespace d3d9emu::api
