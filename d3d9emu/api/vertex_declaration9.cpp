#include "api/vertex_declaration9.h"
#include "api/device9.h"

namespace d3d9emu::api {

VertexDeclaration9::VertexDeclaration9(Device9 *device, std::vector<D3DVERTEXELEMENT9> elements, DWORD fromFvf)
    : DeviceChild(device, fromFvf != 0, "IDirect3DVertexDeclaration9"), elements_(std::move(elements)),
      inputs_(fixedFunctionInputs(elements_)), fromFvf_(fromFvf)
{
    // An FVF's vertices are read as the code lays them out, whatever GetDeclaration reports.
    std::vector<D3DVERTEXELEMENT9> drawn;
    if (fromFvf && declarationFromFvf(fromFvf, drawn, false)) inputs_ = fixedFunctionInputs(drawn);
    std::vector<D3DVERTEXELEMENT9> ended = elements_;
    ended.push_back(D3DDECL_END());
    const D3DVERTEXELEMENT9 &first = ended[0];
    const bool positionFirst = (first.Usage == D3DDECLUSAGE_POSITION || first.Usage == D3DDECLUSAGE_POSITIONT) &&
                               first.UsageIndex == 0 && first.Stream == 0;
    DWORD code = 0;
    if (positionFirst && fvfFromDeclaration(ended.data(), code)) fvf_ = code;
}

HRESULT VertexDeclaration9::QueryInterface(REFIID riid, void **object)
{
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DVertexDeclaration9)) {
        AddRef();
        *object = static_cast<IDirect3DVertexDeclaration9 *>(this);
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

HRESULT VertexDeclaration9::GetDevice(IDirect3DDevice9 **device)
{
    if (!device) return D3DERR_INVALIDCALL;
    *device = deviceInterface(device_);
    (*device)->AddRef();
    return D3D_OK;
}

HRESULT VertexDeclaration9::GetDeclaration(D3DVERTEXELEMENT9 *elements, UINT *count)
{
    if (!count) return D3DERR_INVALIDCALL;
    *count = UINT(elements_.size() + 1); // with D3DDECL_END
    if (elements) {
        for (size_t i = 0; i < elements_.size(); ++i) elements[i] = elements_[i];
        elements[elements_.size()] = D3DDECL_END();
    }
    return D3D_OK;
}

} // namespace d3d9emu::api
