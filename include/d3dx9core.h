/* D3DX's core objects: ID3DXBuffer, the block of memory D3DX hands results back in
 * (materials, adjacency, error text). */
#ifndef D3D9EMU_D3DX9CORE_H
#define D3D9EMU_D3DX9CORE_H

#include "d3d9.h"

extern "C" const GUID IID_ID3DXBuffer;

struct ID3DXBuffer : public IUnknown {
    virtual LPVOID STDMETHODCALLTYPE GetBufferPointer() = 0;
    virtual DWORD STDMETHODCALLTYPE GetBufferSize() = 0;
};
typedef ID3DXBuffer *LPD3DXBUFFER;

/* A buffer of NumBytes zeroed bytes; E_OUTOFMEMORY when they cannot be had. */
extern "C" HRESULT WINAPI D3DXCreateBuffer(DWORD NumBytes, LPD3DXBUFFER *ppBuffer);

#endif /* D3D9EMU_D3DX9CORE_H */
