#include "api/buffer9.h"
#include "api/device9.h"

namespace d3d9emu::api {

HRESULT BufferLocks::lock(backend::Buffer &buffer, UINT offset, UINT size, void **data, DWORD flags)
{
    if (!data) return D3DERR_INVALIDCALL;
    const UINT total = buffer.size();
    // Size 0 locks from the offset to the end, as documented for Lock.
    if (offset > total || (size != 0 && uint64_t(offset) + size > total)) {
        *data = nullptr;
        return D3DERR_INVALIDCALL;
    }
    if (size == 0) size = total - offset;
    *data = buffer.lock(offset, size, flags);
    ++count;
    return D3D_OK;
}

HRESULT BufferLocks::unlock(backend::Buffer &buffer)
{
    // An Unlock without a Lock is accepted and does nothing, as D3D9 does for buffers.
    if (count == 0) return D3D_OK;
    if (--count == 0) buffer.unlock();
    return D3D_OK;
}

VertexBuffer9::VertexBuffer9(Device9 *device, std::unique_ptr<backend::Buffer> buffer, DWORD usage, DWORD fvf,
                             D3DPOOL pool)
    : Resource9(device, false, IID_IDirect3DVertexBuffer9, "IDirect3DVertexBuffer9"), buffer_(std::move(buffer)),
      usage_(usage), fvf_(fvf), pool_(pool), memory_(device, buffer_->size(), pool == D3DPOOL_DEFAULT)
{
}

HRESULT VertexBuffer9::Lock(UINT offset, UINT size, void **data, DWORD flags)
{
    const auto guard = lockDevice(device_);
    return locks_.lock(*buffer_, offset, size, data, flags);
}

HRESULT VertexBuffer9::Unlock()
{
    const auto guard = lockDevice(device_);
    return locks_.unlock(*buffer_);
}

HRESULT VertexBuffer9::GetDesc(D3DVERTEXBUFFER_DESC *desc)
{
    if (!desc) return D3DERR_INVALIDCALL;
    desc->Format = D3DFMT_VERTEXDATA;
    desc->Type = D3DRTYPE_VERTEXBUFFER;
    desc->Usage = usage_;
    desc->Pool = pool_;
    desc->Size = buffer_->size();
    desc->FVF = fvf_;
    return D3D_OK;
}

IndexBuffer9::IndexBuffer9(Device9 *device, std::unique_ptr<backend::Buffer> buffer, DWORD usage, D3DFORMAT format,
                           D3DPOOL pool)
    : Resource9(device, false, IID_IDirect3DIndexBuffer9, "IDirect3DIndexBuffer9"), buffer_(std::move(buffer)),
      usage_(usage), format_(format), pool_(pool), memory_(device, buffer_->size(), pool == D3DPOOL_DEFAULT)
{
}

HRESULT IndexBuffer9::Lock(UINT offset, UINT size, void **data, DWORD flags)
{
    const auto guard = lockDevice(device_);
    return locks_.lock(*buffer_, offset, size, data, flags);
}

HRESULT IndexBuffer9::Unlock()
{
    const auto guard = lockDevice(device_);
    return locks_.unlock(*buffer_);
}

HRESULT IndexBuffer9::GetDesc(D3DINDEXBUFFER_DESC *desc)
{
    if (!desc) return D3DERR_INVALIDCALL;
    desc->Format = format_;
    desc->Type = D3DRTYPE_INDEXBUFFER;
    desc->Usage = usage_;
    desc->Pool = pool_;
    desc->Size = buffer_->size();
    return D3D_OK;
}

} // namespace d3d9emu::api
