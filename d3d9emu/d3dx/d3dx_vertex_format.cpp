// D3DX's vertex-format helpers: FVF codes and vertex declarations, into each other.
// The rules are D3DX's as Windows answers them in Wine's d3dx9 tests: FVF order (position,
// blend weights, blend indices, normal, point size, diffuse, specular, texture coordinates),
// elements packed from offset 0 in stream 0, XYZW with no declaration either way.
#include <d3dx9.h>

namespace {

const BYTE kTypeSize[MAXD3DDECLTYPE] = {4, 8, 12, 16, 4, 4, 4, 8, 4, 4, 8, 4, 8, 4, 4, 4, 8};

// The FLOATn type for n floats (1 to 4).
BYTE floats(UINT n) { return BYTE(D3DDECLTYPE_FLOAT1 + (n - 1)); }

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

class Declaration {
public:
    explicit Declaration(D3DVERTEXELEMENT9 *out) : out_(out) {}
    void add(BYTE type, BYTE usage, BYTE index)
    {
        D3DVERTEXELEMENT9 e = {0, WORD(offset_), type, D3DDECLMETHOD_DEFAULT, usage, index};
        out_[count_++] = e;
        offset_ += kTypeSize[type];
    }
    void end()
    {
        const D3DVERTEXELEMENT9 e = D3DDECL_END();
        out_[count_] = e;
    }

private:
    D3DVERTEXELEMENT9 *out_;
    UINT count_ = 0;
    UINT offset_ = 0;
};

// Reads a declaration element by element in FVF order: take() accepts the next element if it
// is the one expected, at the offset where the previous one ended.
class Reader {
public:
    explicit Reader(const D3DVERTEXELEMENT9 *decl) : e_(decl) {}
    bool take(BYTE usage, BYTE type, int index) // index -1: any
    {
        if (atEnd() || e_->Stream != 0 || e_->Usage != usage || e_->Type != type || e_->Offset != offset_ ||
            e_->Method != D3DDECLMETHOD_DEFAULT || (index >= 0 && e_->UsageIndex != index))
            return false;
        offset_ += kTypeSize[type];
        ++e_;
        return true;
    }
    // The number of floats of a FLOAT1..FLOAT4 element of `usage`, taken; 0 if there is none.
    UINT takeFloats(BYTE usage, int index)
    {
        for (UINT n = 1; n <= 4; ++n)
            if (take(usage, floats(n), index)) return n;
        return 0;
    }
    bool atEnd() const { return e_->Stream == 0xFF; }

private:
    const D3DVERTEXELEMENT9 *e_;
    UINT offset_ = 0;
};

} // namespace

extern "C" {

HRESULT WINAPI D3DXDeclaratorFromFVF(DWORD fvf, D3DVERTEXELEMENT9 decl[MAX_FVF_DECL_SIZE])
{
    if (!decl) return D3DERR_INVALIDCALL;
    const UINT texCount = (fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT;
    if ((fvf & D3DFVF_RESERVED0) || (fvf & 0x2000) || texCount > 8) return D3DERR_INVALIDCALL;
    D3DVERTEXELEMENT9 built[MAX_FVF_DECL_SIZE];
    Declaration d(built);
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    if (position == D3DFVF_XYZ) {
        d.add(D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION, 0);
    } else if (position == D3DFVF_XYZRHW) {
        d.add(D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT, 0);
    } else if (position >= D3DFVF_XYZB1 && position <= D3DFVF_XYZB5) {
        d.add(D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION, 0);
        const UINT betas = (position - D3DFVF_XYZB1) / 2 + 1;
        // The last beta as blend indices: UBYTE4 before D3DCOLOR when both flags are set.
        const BYTE indices = (fvf & D3DFVF_LASTBETA_UBYTE4)     ? BYTE(D3DDECLTYPE_UBYTE4)
                             : (fvf & D3DFVF_LASTBETA_D3DCOLOR) ? BYTE(D3DDECLTYPE_D3DCOLOR)
                                                                : BYTE(D3DDECLTYPE_UNUSED);
        const UINT weights = indices != D3DDECLTYPE_UNUSED ? betas - 1 : betas;
        if (weights > 4) return D3DERR_INVALIDCALL; // five floats: no declaration type
        if (weights) d.add(floats(weights), D3DDECLUSAGE_BLENDWEIGHT, 0);
        if (indices != D3DDECLTYPE_UNUSED) d.add(indices, D3DDECLUSAGE_BLENDINDICES, 0);
    } else if (position != 0) {
        return D3DERR_INVALIDCALL; // XYZW
    }
    if (fvf & D3DFVF_NORMAL) d.add(D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL, 0);
    if (fvf & D3DFVF_PSIZE) d.add(D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_PSIZE, 0);
    if (fvf & D3DFVF_DIFFUSE) d.add(D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 0);
    if (fvf & D3DFVF_SPECULAR) d.add(D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 1);
    for (UINT i = 0; i < texCount; ++i) d.add(floats(texCoordFloats(fvf, i)), D3DDECLUSAGE_TEXCOORD, BYTE(i));
    d.end();
    for (UINT i = 0; i < MAX_FVF_DECL_SIZE; ++i) {
        decl[i] = built[i];
        if (built[i].Stream == 0xFF) break;
    }
    return D3D_OK;
}

HRESULT WINAPI D3DXFVFFromDeclarator(const D3DVERTEXELEMENT9 *decl, DWORD *fvf)
{
    if (!decl || !fvf) return D3DERR_INVALIDCALL;
    *fvf = 0;
    Reader r(decl);
    DWORD out = 0;
    if (r.take(D3DDECLUSAGE_POSITION, D3DDECLTYPE_FLOAT3, -1)) {
        out = D3DFVF_XYZ;
        const UINT weights = r.takeFloats(D3DDECLUSAGE_BLENDWEIGHT, 0);
        DWORD last = 0;
        if (r.take(D3DDECLUSAGE_BLENDINDICES, D3DDECLTYPE_UBYTE4, 0)) last = D3DFVF_LASTBETA_UBYTE4;
        else if (r.take(D3DDECLUSAGE_BLENDINDICES, D3DDECLTYPE_D3DCOLOR, 0)) last = D3DFVF_LASTBETA_D3DCOLOR;
        const UINT betas = weights + (last ? 1 : 0);
        if (betas) out = (D3DFVF_XYZB1 + 2 * (betas - 1)) | last;
    } else if (r.take(D3DDECLUSAGE_POSITIONT, D3DDECLTYPE_FLOAT4, -1)) {
        out = D3DFVF_XYZRHW;
    }
    if (r.take(D3DDECLUSAGE_NORMAL, D3DDECLTYPE_FLOAT3, -1)) out |= D3DFVF_NORMAL;
    if (r.take(D3DDECLUSAGE_PSIZE, D3DDECLTYPE_FLOAT1, 0)) out |= D3DFVF_PSIZE;
    if (r.take(D3DDECLUSAGE_COLOR, D3DDECLTYPE_D3DCOLOR, 0)) out |= D3DFVF_DIFFUSE;
    if (r.take(D3DDECLUSAGE_COLOR, D3DDECLTYPE_D3DCOLOR, 1)) out |= D3DFVF_SPECULAR;
    UINT texCount = 0;
    for (; texCount < 8; ++texCount) {
        const UINT n = r.takeFloats(D3DDECLUSAGE_TEXCOORD, int(texCount));
        if (!n) break;
        const DWORD format = n == 1 ? D3DFVF_TEXTUREFORMAT1 : n == 3 ? D3DFVF_TEXTUREFORMAT3
                             : n == 4 ? D3DFVF_TEXTUREFORMAT4 : D3DFVF_TEXTUREFORMAT2;
        out |= format << (16 + 2 * texCount);
    }
    out |= DWORD(texCount) << D3DFVF_TEXCOUNT_SHIFT;
    if (!r.atEnd()) return D3DERR_INVALIDCALL; // an element no FVF holds, or one out of order
    *fvf = out;
    return D3D_OK;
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
        if (e->Stream != stream || e->Type >= MAXD3DDECLTYPE) continue;
        const UINT end = UINT(e->Offset) + kTypeSize[e->Type];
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
