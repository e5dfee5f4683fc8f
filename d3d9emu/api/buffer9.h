// IDirect3DVertexBuffer9 and IDirect3DIndexBuffer9 over a backend buffer.
#pragma once

#include "api/resource9.h"
#include "backends/backend.h"

#include <memory>

namespace d3d9emu::api {

// Lock bookkeeping both buffer kinds share. D3D9 allows nested locks of a buffer; each
// Lock needs its Unlock.
struct BufferLocks {
    HRESULT lock(backend::Buffer &buffer, UINT offset, UINT size, void **data, DWORD flags);
    HRESULT unlock(backend::Buffer &buffer);
    unsigned count = 0;
};

class VertexBuffer9 final : public Resource9<IDirect3DVertexBuffer9, D3DRTYPE_VERTEXBUFFER> {
public:
    VertexBuffer9(Device9 *device, std::unique_ptr<backend::Buffer> buffer, DWORD usage, DWORD fvf, D3DPOOL pool);

    HRESULT STDMETHODCALLTYPE Lock(UINT offset, UINT size, void **data, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE Unlock() override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DVERTEXBUFFER_DESC *desc) override;

    backend::Buffer &buffer() { return *buffer_; }
    D3DPOOL pool() const { return pool_; }
    DWORD fvf() const { return fvf_; }

private:
    ~VertexBuffer9() override = default;
    std::unique_ptr<backend::Buffer> buffer_;
    DWORD usage_;
    DWORD fvf_;
    D3DPOOL pool_;
    DeviceMemory memory_;
    BufferLocks locks_;
};

class IndexBuffer9 final : public Resource9<IDirect3DIndexBuffer9, D3DRTYPE_INDEXBUFFER> {
public:
    IndexBuffer9(Device9 *device, std::unique_ptr<backend::Buffer> buffer, DWORD usage, D3DFORMAT format,
                 D3DPOOL pool);

    HRESULT STDMETHODCALLTYPE Lock(UINT offset, UINT size, void **data, DWORD flags) override;
    HRESULT STDMETHODCALLTYPE Unlock() override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DINDEXBUFFER_DESC *desc) override;

    backend::Buffer &buffer() { return *buffer_; }
    D3DFORMAT format() const { return format_; }
    D3DPOOL pool() const { return pool_; }

private:
    ~IndexBuffer9() override = default;
    std::unique_ptr<backend::Buffer> buffer_;
    DWORD usage_;
    D3DFORMAT format_;
    D3DPOOL pool_;
    DeviceMemory memory_;
    BufferLocks locks_;
};

} // namespace d3d9emu::api
