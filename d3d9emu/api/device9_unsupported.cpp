// Device9: the entry points this build does not implement (shaders) or that the caps do not
// claim (patches). Each returns D3DERR_INVALIDCALL (never a silent success) and says so once
// on stderr; README.md lists them. Unbinding calls (SetTexture(stage, NULL), SetVertexShader(NULL), ...) succeed,
// since fixed-function programs make them to reset state.
#include "api/device9.h"
#include "util/log.h"

namespace d3d9emu::api {

namespace {
HRESULT notImplemented(const char *what)
{
    notImplementedOnce(what);
    return D3DERR_INVALIDCALL;
}

HRESULT noPatches(const char *what)
{
    logOnce(std::string(what) + ": D3DERR_INVALIDCALL, the caps claim no patches (as Windows' drivers)");
    return D3DERR_INVALIDCALL;
}
} // namespace

HRESULT Device9::CreateVertexShader(const DWORD *, IDirect3DVertexShader9 **shader)
{
    if (shader) *shader = nullptr;
    return notImplemented("IDirect3DDevice9::CreateVertexShader");
}

HRESULT Device9::SetVertexShader(IDirect3DVertexShader9 *shader)
{
    return shader ? notImplemented("IDirect3DDevice9::SetVertexShader") : D3D_OK;
}

HRESULT Device9::GetVertexShader(IDirect3DVertexShader9 **shader)
{
    if (!shader) return D3DERR_INVALIDCALL;
    *shader = nullptr;
    return D3D_OK;
}

HRESULT Device9::CreatePixelShader(const DWORD *, IDirect3DPixelShader9 **shader)
{
    if (shader) *shader = nullptr;
    return notImplemented("IDirect3DDevice9::CreatePixelShader");
}

HRESULT Device9::SetPixelShader(IDirect3DPixelShader9 *shader)
{
    return shader ? notImplemented("IDirect3DDevice9::SetPixelShader") : D3D_OK;
}

HRESULT Device9::GetPixelShader(IDirect3DPixelShader9 **shader)
{
    if (!shader) return D3DERR_INVALIDCALL;
    *shader = nullptr;
    return D3D_OK;
}

#define D3D9EMU_SHADER_CONSTANTS(Stage, Kind, Type)                                                      \
    HRESULT Device9::Set##Stage##ShaderConstant##Kind(UINT, const Type *, UINT)                          \
    {                                                                                                    \
        return notImplemented("IDirect3DDevice9::Set" #Stage "ShaderConstant" #Kind);                    \
    }                                                                                                    \
    HRESULT Device9::Get##Stage##ShaderConstant##Kind(UINT, Type *, UINT)                                \
    {                                                                                                    \
        return notImplemented("IDirect3DDevice9::Get" #Stage "ShaderConstant" #Kind);                    \
    }
D3D9EMU_SHADER_CONSTANTS(Vertex, F, float)
D3D9EMU_SHADER_CONSTANTS(Vertex, I, int)
D3D9EMU_SHADER_CONSTANTS(Vertex, B, BOOL)
D3D9EMU_SHADER_CONSTANTS(Pixel, F, float)
D3D9EMU_SHADER_CONSTANTS(Pixel, I, int)
D3D9EMU_SHADER_CONSTANTS(Pixel, B, BOOL)
#undef D3D9EMU_SHADER_CONSTANTS

// High-order patches: the caps claim neither D3DDEVCAPS_RTPATCHES nor NPATCHES, as Windows'
// drivers have not since the DirectX 9 generation (and Wine's and DXVK's d3d9 do not), so
// the calls answer as there: D3DERR_INVALIDCALL.
HRESULT Device9::DrawRectPatch(UINT, const float *, const D3DRECTPATCH_INFO *)
{
    return noPatches("IDirect3DDevice9::DrawRectPatch");
}

HRESULT Device9::DrawTriPatch(UINT, const float *, const D3DTRIPATCH_INFO *)
{
    return noPatches("IDirect3DDevice9::DrawTriPatch");
}

HRESULT Device9::DeletePatch(UINT) { return noPatches("IDirect3DDevice9::DeletePatch"); }

} // namespace d3d9emu::api
