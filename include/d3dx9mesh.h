/* D3DX's vertex-format helpers: flexible vertex formats and vertex declarations, into each
 * other, and their sizes. (The mesh objects of the SDK's d3dx9mesh.h are not here yet.) */
#ifndef D3D9EMU_D3DX9MESH_H
#define D3D9EMU_D3DX9MESH_H

#include "d3d9.h"

enum _MAX_FVF_DECL_SIZE {
    MAX_FVF_DECL_SIZE = MAXD3DDECLLENGTH + 1 /* the elements and D3DDECL_END */
};

extern "C" {

/* The declaration of an FVF's vertex, in FVF order, ended by D3DDECL_END; D3DERR_INVALIDCALL
 * for a code with no declaration (XYZW, five weights without a LASTBETA flag, reserved bits,
 * more than 8 texture coordinate sets). A LASTBETA flag without blend weights is ignored. */
HRESULT WINAPI D3DXDeclaratorFromFVF(DWORD FVF, D3DVERTEXELEMENT9 pDeclarator[MAX_FVF_DECL_SIZE]);
/* The FVF a declaration spells, or D3DERR_INVALIDCALL (and 0) where none does: elements out of
 * FVF order, gaps between them, a second stream, types an FVF cannot hold. */
HRESULT WINAPI D3DXFVFFromDeclarator(const D3DVERTEXELEMENT9 *pDeclarator, DWORD *pFVF);
UINT WINAPI D3DXGetFVFVertexSize(DWORD FVF);
/* The bytes a vertex of `Stream` spans: the end of its last element. */
UINT WINAPI D3DXGetDeclVertexSize(const D3DVERTEXELEMENT9 *pDecl, DWORD Stream);
/* The elements before D3DDECL_END. */
UINT WINAPI D3DXGetDeclLength(const D3DVERTEXELEMENT9 *pDecl);
}

#endif /* D3D9EMU_D3DX9MESH_H */
