/* D3DX 9: the utility library beside Direct3D 9 (math, matrix stacks, buffers, image files). */
#ifndef D3D9EMU_D3DX9_H
#define D3D9EMU_D3DX9_H

#include "d3d9.h"
#include "d3dx9core.h"
#include "d3dx9math.h"
#include "d3dx9mesh.h"
#include "d3dx9shape.h"
#include "d3dx9tex.h"

#include <float.h> /* FLT_MAX for D3DX_DEFAULT_FLOAT */

#define D3DX_DEFAULT ((UINT)-1)
#define D3DX_DEFAULT_NONPOW2 ((UINT)-2)
#define D3DX_DEFAULT_FLOAT FLT_MAX
#define D3DX_FROM_FILE ((UINT)-3)
#define D3DFMT_FROM_FILE ((D3DFORMAT)-3)

#endif /* D3D9EMU_D3DX9_H */
