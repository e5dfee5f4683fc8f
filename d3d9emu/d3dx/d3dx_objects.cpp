// ID3DXBuffer and ID3DXMatrixStack.
#include "d3dx/com_ref.h"

#include <d3dx9.h>

#include <new>
#include <vector>

namespace d3d9emu::d3dx {

namespace {

class Buffer final : public ComRef<ID3DXBuffer> {
public:
    explicit Buffer(DWORD size) : ComRef(IID_ID3DXBuffer), bytes_(size) {}
    LPVOID STDMETHODCALLTYPE GetBufferPointer() override { return bytes_.empty() ? nullptr : bytes_.data(); }
    DWORD STDMETHODCALLTYPE GetBufferSize() override { return DWORD(bytes_.size()); }

private:
    std::vector<unsigned char> bytes_;
};

class MatrixStack final : public ComRef<ID3DXMatrixStack> {
public:
    MatrixStack() : ComRef(IID_ID3DXMatrixStack), stack_(1) { D3DXMatrixIdentity(&stack_.back()); }

    HRESULT STDMETHODCALLTYPE Pop() override
    {
        if (stack_.size() > 1) stack_.pop_back();
        else D3DXMatrixIdentity(&stack_.back()); // the last one: the identity again, as D3DX leaves it
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE Push() override
    {
        try {
            stack_.push_back(stack_.back());
        } catch (const std::bad_alloc &) {
            return E_OUTOFMEMORY;
        }
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE LoadIdentity() override
    {
        D3DXMatrixIdentity(&top());
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE LoadMatrix(const D3DXMATRIX *m) override
    {
        if (!m) return D3DERR_INVALIDCALL;
        top() = *m;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE MultMatrix(const D3DXMATRIX *m) override { return right(m); }
    HRESULT STDMETHODCALLTYPE MultMatrixLocal(const D3DXMATRIX *m) override { return left(m); }
    HRESULT STDMETHODCALLTYPE RotateAxis(const D3DXVECTOR3 *v, FLOAT angle) override
    {
        D3DXMATRIX r;
        return v ? right(D3DXMatrixRotationAxis(&r, v, angle)) : D3DERR_INVALIDCALL;
    }
    HRESULT STDMETHODCALLTYPE RotateAxisLocal(const D3DXVECTOR3 *v, FLOAT angle) override
    {
        D3DXMATRIX r;
        return v ? left(D3DXMatrixRotationAxis(&r, v, angle)) : D3DERR_INVALIDCALL;
    }
    HRESULT STDMETHODCALLTYPE RotateYawPitchRoll(FLOAT yaw, FLOAT pitch, FLOAT roll) override
    {
        D3DXMATRIX r;
        return right(D3DXMatrixRotationYawPitchRoll(&r, yaw, pitch, roll));
    }
    HRESULT STDMETHODCALLTYPE RotateYawPitchRollLocal(FLOAT yaw, FLOAT pitch, FLOAT roll) override
    {
        D3DXMATRIX r;
        return left(D3DXMatrixRotationYawPitchRoll(&r, yaw, pitch, roll));
    }
    HRESULT STDMETHODCALLTYPE Scale(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX s;
        return right(D3DXMatrixScaling(&s, x, y, z));
    }
    HRESULT STDMETHODCALLTYPE ScaleLocal(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX s;
        return left(D3DXMatrixScaling(&s, x, y, z));
    }
    HRESULT STDMETHODCALLTYPE Translate(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX t;
        return right(D3DXMatrixTranslation(&t, x, y, z));
    }
    HRESULT STDMETHODCALLTYPE TranslateLocal(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX t;
        return left(D3DXMatrixTranslation(&t, x, y, z));
    }
    D3DXMATRIX *STDMETHODCALLTYPE GetTop() override { return &top(); }

private:
    D3DXMATRIX &top() { return stack_.back(); }
    HRESULT right(const D3DXMATRIX *m) // top = top * m
    {
        if (!m) return D3DERR_INVALIDCALL;
        D3DXMatrixMultiply(&top(), &top(), m);
        return D3D_OK;
    }
    HRESULT left(const D3DXMATRIX *m) // top = m * top
    {
        if (!m) return D3DERR_INVALIDCALL;
        D3DXMatrixMultiply(&top(), m, &top());
        return D3D_OK;
    }

    std::vector<D3DXMATRIX> stack_;
};

} // namespace

} // namespace d3d9emu::d3dx

extern "C" {

const GUID IID_ID3DXBuffer = {0x8ba5fb08, 0x5195, 0x40e2, {0xac, 0x58, 0x0d, 0x98, 0x9c, 0x3a, 0x01, 0x02}};
const GUID IID_ID3DXMatrixStack = {0xc7885ba7, 0xf990, 0x4fe7, {0x92, 0x2d, 0x85, 0x15, 0xe4, 0x77, 0xdd, 0x85}};

HRESULT WINAPI D3DXCreateBuffer(DWORD size, LPD3DXBUFFER *buffer)
{
    if (!buffer) return D3DERR_INVALIDCALL;
    *buffer = nullptr;
    try {
        *buffer = new d3d9emu::d3dx::Buffer(size);
    } catch (const std::bad_alloc &) {
        return E_OUTOFMEMORY;
    }
    return D3D_OK;
}

// The flags are documented as unused (0); others are ignored, as Wine's D3DX does.
HRESULT WINAPI D3DXCreateMatrixStack(DWORD, LPD3DXMATRIXSTACK *stack)
{
    if (!stack) return D3DERR_INVALIDCALL;
    *stack = nullptr;
    try {
        *stack = new d3d9emu::d3dx::MatrixStack();
    } catch (const std::bad_alloc &) {
        return E_OUTOFMEMORY;
    }
    return D3D_OK;
}

} // extern "C"
