// D3DX's vertex-format helpers: FVF codes and vertex declarations, into each other.
// The rules are D3DX's as Windows answers them in Wine's d3dx9 tests: FVF order (position,
// blend weights, blend indices, normal, point size, diffuse, specular, texture coordinates),
// elements packed from offset 0 in stream 0, XYZW with no declaration either way. The
// conversions themselves are the device's (ffp/vertex_declaration.h).
#include <d3dx9.h>

#include "ffp/vertex_declaration.h"

#include <vector>

namespace {

// Floats in texture coordinate set `i` of an FVF (D3DFVF_TEXCOORDSIZEn).
UINT texCoordFloats(DWORD fvf, UINT i)
{
    switch ((fvf >> (16 + 2 * i)) & 3) {
    case D3DFVF_TEXTUREFORMAT1: return 1;
    case D3DFVF_TEXTUREFORMAT3: return 3;
    case D3DFVF_TEXTUREFORMAT4: return 4;
    default: return 2;
    }
}

} // namespace

extern "C" {

// The device's conversion (the one SetFVF makes) with D3DX's refusals on top: XYZW and five
// betas without a LASTBETA flag have no declaration here, and XYZB2 with LASTBETA_D3DCOLOR is
// a FLOAT1 weight with D3DCOLOR indices, not the device's recorded D3DCOLOR weight.
HRESULT WINAPI D3DXDeclaratorFromFVF(DWORD fvf, D3DVERTEXELEMENT9 decl[MAX_FVF_DECL_SIZE])
{
    if (!decl) return D3DERR_INVALIDCALL;
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    const DWORD lastBeta = fvf & (D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR);
    if ((fvf & 0x2000) || position == D3DFVF_XYZW || (position == D3DFVF_XYZB5 && !lastBeta))
        return D3DERR_INVALIDCALL;
    // D3DX ignores LASTBETA flags without betas and takes both (UBYTE4 wins); the device refuses both.
    if (position < D3DFVF_XYZB1 || position > D3DFVF_XYZB5) fvf &= ~lastBeta;
    else if (lastBeta == (D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR)) fvf &= ~DWORD(D3DFVF_LASTBETA_D3DCOLOR);
    std::vector<D3DVERTEXELEMENT9> elements;
    if (!d3d9emu::declarationFromFvf(fvf, elements)) return D3DERR_INVALIDCALL;
    if (position == D3DFVF_XYZB2 && (fvf & D3DFVF_LASTBETA_D3DCOLOR)) {
        elements[1].Type = D3DDECLTYPE_FLOAT1;
        elements[2].Type = D3DDECLTYPE_D3DCOLOR;
    }
    UINT i = 0;
    for (; i < elements.size(); ++i) decl[i] = elements[i];
    decl[i] = D3DDECL_END();
    return D3D_OK;
}

HRESULT WINAPI D3DXFVFFromDeclarator(const D3DVERTEXELEMENT9 *decl, DWORD *fvf)
{
    if (!decl || !fvf) return D3DERR_INVALIDCALL;
    return d3d9emu::fvfFromDeclaration(decl, *fvf) ? D3D_OK : D3DERR_INVALIDCALL;
}

UINT WINAPI D3DXGetFVFVertexSize(DWORD fvf)
{
    UINT size = 0;
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    if (position == D3DFVF_XYZ) size = 12;
    else if (position == D3DFVF_XYZRHW || position == D3DFVF_XYZW) size = 16;
    else if (position >= D3DFVF_XYZB1 && position <= D3DFVF_XYZB5) size = 12 + 4 * ((position - D3DFVF_XYZB1) / 2 + 1);
    if (fvf & D3DFVF_NORMAL) size += 12;
    if (fvf & D3DFVF_PSIZE) size += 4;
    if (fvf & D3DFVF_DIFFUSE) size += 4;
    if (fvf & D3DFVF_SPECULAR) size += 4;
    const UINT texCount = (fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT;
    for (UINT i = 0; i < texCount && i < 8; ++i) size += 4 * texCoordFloats(fvf, i);
    return size;
}

UINT WINAPI D3DXGetDeclVertexSize(const D3DVERTEXELEMENT9 *decl, DWORD stream)
{
    if (!decl) return 0;
    UINT size = 0;
    for (const D3DVERTEXELEMENT9 *e = decl; e->Stream != 0xFF; ++e) {
        if (e->Stream != stream) continue;
        const UINT end = UINT(e->Offset) + d3d9emu::declTypeSize(e->Type);
        if (end > size) size = end;
    }
    return size;
}

UINT WINAPI D3DXGetDeclLength(const D3DVERTEXELEMENT9 *decl)
{
    if (!decl) return 0;
    UINT n = 0;
    while (decl[n].Stream != 0xFF) ++n;
    return n;
}

} // extern "C"
