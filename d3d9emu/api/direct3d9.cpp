#include "api/direct3d9.h"
#include "formats/texture_formats.h"
#include "api/device9.h"
#include "backends/backend.h"
#include "util/log.h"

#include <cstring>

namespace d3d9emu::api {

namespace {

// The one display mode a headless adapter reports.
constexpr UINT kModeWidth = 1920, kModeHeight = 1080, kModeRefresh = 60;

bool isDisplayFormat(D3DFORMAT f) { return f == D3DFMT_X8R8G8B8; }

bool isBackBufferFormat(D3DFORMAT f) { return f == D3DFMT_X8R8G8B8 || f == D3DFMT_A8R8G8B8; }

} // namespace

bool isValidDeviceType(D3DDEVTYPE type)
{
    return type == D3DDEVTYPE_HAL || type == D3DDEVTYPE_REF || type == D3DDEVTYPE_SW || type == D3DDEVTYPE_NULLREF;
}

Direct3D9::Direct3D9() = default;

HRESULT Direct3D9::QueryInterface(REFIID riid, void **object)
{
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3D9)) {
        AddRef();
        *object = static_cast<IDirect3D9 *>(this);
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

ULONG Direct3D9::AddRef() { return ++refs_; }

ULONG Direct3D9::Release()
{
    if (refs_ == 0) return 0;
    const ULONG r = --refs_;
    if (r == 0) delete this;
    return r;
}

HRESULT Direct3D9::RegisterSoftwareDevice(void *) { return D3DERR_INVALIDCALL; }

UINT Direct3D9::GetAdapterCount() { return 1; }

HRESULT Direct3D9::GetAdapterIdentifier(UINT adapter, DWORD, D3DADAPTER_IDENTIFIER9 *id)
{
    if (adapter != 0 || !id) return D3DERR_INVALIDCALL;
    std::memset(id, 0, sizeof *id);
    std::strcpy(id->Driver, "d3d9emu");
    std::strcpy(id->Description, "d3d9emu fixed-function renderer");
    std::strcpy(id->DeviceName, "\\\\.\\DISPLAY1");
    return D3D_OK;
}

UINT Direct3D9::GetAdapterModeCount(UINT adapter, D3DFORMAT format)
{
    return adapter == 0 && isDisplayFormat(format) ? 1 : 0;
}

HRESULT Direct3D9::EnumAdapterModes(UINT adapter, D3DFORMAT format, UINT mode, D3DDISPLAYMODE *out)
{
    if (adapter != 0 || !out || !isDisplayFormat(format) || mode != 0) return D3DERR_INVALIDCALL;
    *out = D3DDISPLAYMODE{kModeWidth, kModeHeight, kModeRefresh, D3DFMT_X8R8G8B8};
    return D3D_OK;
}

HRESULT Direct3D9::GetAdapterDisplayMode(UINT adapter, D3DDISPLAYMODE *mode)
{
    if (adapter != 0 || !mode) return D3DERR_INVALIDCALL;
    *mode = D3DDISPLAYMODE{kModeWidth, kModeHeight, kModeRefresh, D3DFMT_X8R8G8B8};
    return D3D_OK;
}

HRESULT Direct3D9::CheckDeviceType(UINT adapter, D3DDEVTYPE type, D3DFORMAT adapterFormat, D3DFORMAT backBufferFormat,
                                   BOOL windowed)
{
    if (adapter != 0 || !isValidDeviceType(type)) return D3DERR_INVALIDCALL;
    if (windowed && backBufferFormat == D3DFMT_UNKNOWN) backBufferFormat = adapterFormat;
    if (!isDisplayFormat(adapterFormat) || !isBackBufferFormat(backBufferFormat)) return D3DERR_NOTAVAILABLE;
    return D3D_OK;
}

HRESULT Direct3D9::CheckDeviceFormat(UINT adapter, D3DDEVTYPE type, D3DFORMAT adapterFormat, DWORD usage,
                                     D3DRESOURCETYPE resourceType, D3DFORMAT format)
{
    if (adapter != 0 || !isValidDeviceType(type)) return D3DERR_INVALIDCALL;
    if (!isDisplayFormat(adapterFormat)) return D3DERR_NOTAVAILABLE;
    if (usage & D3DUSAGE_DEPTHSTENCIL) // surfaces, and 2D textures sampled as shadow maps
        return (resourceType == D3DRTYPE_SURFACE || resourceType == D3DRTYPE_TEXTURE) && backend::isDepthFormat(format)
                   ? D3D_OK
                   : D3DERR_NOTAVAILABLE;
    if (usage & D3DUSAGE_RENDERTARGET) { // surfaces, 2D and cube textures (AUTOGENMIPMAP too)
        const bool texture = resourceType == D3DRTYPE_TEXTURE || resourceType == D3DRTYPE_CUBETEXTURE;
        return (resourceType == D3DRTYPE_SURFACE || texture) && backend::isRenderTargetFormat(format)
                   ? D3D_OK
                   : D3DERR_NOTAVAILABLE;
    }
    if (resourceType == D3DRTYPE_SURFACE) // offscreen plain surfaces: the backends' formats and the textures'
        return backend::bytesPerPixel(format) || textureFormatInfo(format).supported ? D3D_OK : D3DERR_NOTAVAILABLE;
    if (resourceType == D3DRTYPE_VERTEXBUFFER) return format == D3DFMT_VERTEXDATA ? D3D_OK : D3DERR_NOTAVAILABLE;
    if (resourceType == D3DRTYPE_INDEXBUFFER)
        return format == D3DFMT_INDEX16 || format == D3DFMT_INDEX32 ? D3D_OK : D3DERR_NOTAVAILABLE;
    if (resourceType == D3DRTYPE_TEXTURE || resourceType == D3DRTYPE_CUBETEXTURE) // in every format they take
        return textureFormatInfo(format).supported && !(usage & ~DWORD(D3DUSAGE_AUTOGENMIPMAP | D3DUSAGE_DYNAMIC))
                   ? D3D_OK
                   : D3DERR_NOTAVAILABLE;
    if (resourceType == D3DRTYPE_VOLUMETEXTURE) // uncompressed, without mipmap generation
        return textureFormatInfo(format).supported && !textureFormatInfo(format).compressed &&
                       !(usage & ~DWORD(D3DUSAGE_DYNAMIC))
                   ? D3D_OK
                   : D3DERR_NOTAVAILABLE;
    return D3DERR_NOTAVAILABLE;
}

HRESULT Direct3D9::CheckDeviceMultiSampleType(UINT adapter, D3DDEVTYPE type, D3DFORMAT, BOOL,
                                              D3DMULTISAMPLE_TYPE samples, DWORD *quality)
{
    if (adapter != 0 || !isValidDeviceType(type)) return D3DERR_INVALIDCALL;
    if (samples != D3DMULTISAMPLE_NONE) return D3DERR_NOTAVAILABLE;
    if (quality) *quality = 1;
    return D3D_OK;
}

HRESULT Direct3D9::CheckDepthStencilMatch(UINT adapter, D3DDEVTYPE type, D3DFORMAT adapterFormat,
                                          D3DFORMAT renderTargetFormat, D3DFORMAT depthFormat)
{
    if (adapter != 0 || !isValidDeviceType(type)) return D3DERR_INVALIDCALL;
    if (!isDisplayFormat(adapterFormat) || !backend::isRenderTargetFormat(renderTargetFormat) ||
        !backend::isDepthFormat(depthFormat))
        return D3DERR_NOTAVAILABLE;
    return D3D_OK;
}

HRESULT Direct3D9::CheckDeviceFormatConversion(UINT adapter, D3DDEVTYPE type, D3DFORMAT src, D3DFORMAT dst)
{
    if (adapter != 0 || !isValidDeviceType(type)) return D3DERR_INVALIDCALL;
    // StretchRect converts between the render-target formats.
    return backend::isRenderTargetFormat(src) && backend::isRenderTargetFormat(dst) ? D3D_OK : D3DERR_NOTAVAILABLE;
}

HRESULT Direct3D9::GetDeviceCaps(UINT adapter, D3DDEVTYPE type, D3DCAPS9 *caps)
{
    if (adapter != 0 || !caps || !isValidDeviceType(type)) return D3DERR_INVALIDCALL;
    fillCaps(*caps, type);
    return D3D_OK;
}

HMONITOR Direct3D9::GetAdapterMonitor(UINT adapter)
{
    // A stable, non-null handle for the one adapter; nothing dereferences it.
    static HMONITOR__ monitor;
    return adapter == 0 ? &monitor : nullptr;
}

HRESULT Direct3D9::CreateDevice(UINT adapter, D3DDEVTYPE type, HWND focusWindow, DWORD flags,
                                D3DPRESENT_PARAMETERS *params, IDirect3DDevice9 **device)
{
    if (!device) return D3DERR_INVALIDCALL;
    *device = nullptr;
    if (adapter != 0 || !params || !isValidDeviceType(type)) return D3DERR_INVALIDCALL;
    Device9 *created = nullptr;
    const HRESULT hr = Device9::create(this, Config::fromEnvironment(), type, focusWindow, flags, params, &created);
    if (FAILED(hr)) return hr;
    *device = created;
    return D3D_OK;
}

void fillCaps(D3DCAPS9 &c, D3DDEVTYPE type)
{
    std::memset(&c, 0, sizeof c);
    c.DeviceType = type;
    c.AdapterOrdinal = 0;
    c.Caps2 = D3DCAPS2_DYNAMICTEXTURES;
    c.Caps3 = D3DCAPS3_COPY_TO_VIDMEM | D3DCAPS3_COPY_TO_SYSTEMMEM;
    c.PresentationIntervals = D3DPRESENT_INTERVAL_IMMEDIATE | D3DPRESENT_INTERVAL_ONE;
    c.DevCaps = D3DDEVCAPS_EXECUTESYSTEMMEMORY | D3DDEVCAPS_TLVERTEXSYSTEMMEMORY | D3DDEVCAPS_DRAWPRIMTLVERTEX |
                D3DDEVCAPS_DRAWPRIMITIVES2 | D3DDEVCAPS_DRAWPRIMITIVES2EX | D3DDEVCAPS_HWTRANSFORMANDLIGHT |
                D3DDEVCAPS_HWRASTERIZATION | D3DDEVCAPS_PUREDEVICE;
    c.PrimitiveMiscCaps = D3DPMISCCAPS_MASKZ | D3DPMISCCAPS_CULLNONE | D3DPMISCCAPS_CULLCW | D3DPMISCCAPS_CULLCCW |
                          D3DPMISCCAPS_COLORWRITEENABLE | D3DPMISCCAPS_BLENDOP | D3DPMISCCAPS_TSSARGTEMP |
                          D3DPMISCCAPS_PERSTAGECONSTANT | D3DPMISCCAPS_SEPARATEALPHABLEND |
                          D3DPMISCCAPS_FOGANDSPECULARALPHA;
    c.RasterCaps = D3DPRASTERCAPS_ZTEST | D3DPRASTERCAPS_SCISSORTEST | D3DPRASTERCAPS_COLORPERSPECTIVE |
                   D3DPRASTERCAPS_FOGVERTEX | D3DPRASTERCAPS_FOGTABLE | D3DPRASTERCAPS_FOGRANGE |
                   D3DPRASTERCAPS_WFOG | D3DPRASTERCAPS_ZFOG | D3DPRASTERCAPS_MIPMAPLODBIAS |
                   D3DPRASTERCAPS_DEPTHBIAS | D3DPRASTERCAPS_SLOPESCALEDEPTHBIAS;
    const DWORD cmp = D3DPCMPCAPS_NEVER | D3DPCMPCAPS_LESS | D3DPCMPCAPS_EQUAL | D3DPCMPCAPS_LESSEQUAL |
                      D3DPCMPCAPS_GREATER | D3DPCMPCAPS_NOTEQUAL | D3DPCMPCAPS_GREATEREQUAL | D3DPCMPCAPS_ALWAYS;
    c.ZCmpCaps = cmp;
    const DWORD blend = D3DPBLENDCAPS_ZERO | D3DPBLENDCAPS_ONE | D3DPBLENDCAPS_SRCCOLOR | D3DPBLENDCAPS_INVSRCCOLOR |
                        D3DPBLENDCAPS_SRCALPHA | D3DPBLENDCAPS_INVSRCALPHA | D3DPBLENDCAPS_DESTALPHA |
                        D3DPBLENDCAPS_INVDESTALPHA | D3DPBLENDCAPS_DESTCOLOR | D3DPBLENDCAPS_INVDESTCOLOR |
                        D3DPBLENDCAPS_SRCALPHASAT | D3DPBLENDCAPS_BOTHSRCALPHA | D3DPBLENDCAPS_BOTHINVSRCALPHA |
                        D3DPBLENDCAPS_BLENDFACTOR;
    c.SrcBlendCaps = blend;
    c.DestBlendCaps = blend;
    c.AlphaCmpCaps = cmp;
    c.StencilCaps = D3DSTENCILCAPS_KEEP | D3DSTENCILCAPS_ZERO | D3DSTENCILCAPS_REPLACE | D3DSTENCILCAPS_INCRSAT |
                    D3DSTENCILCAPS_DECRSAT | D3DSTENCILCAPS_INVERT | D3DSTENCILCAPS_INCR | D3DSTENCILCAPS_DECR |
                    D3DSTENCILCAPS_TWOSIDED;
    // 2D textures of any size (no cube or volume maps yet); anisotropic filters filter
    // linearly, so they are not claimed (MaxAnisotropy 1).
    c.TextureCaps = D3DPTEXTURECAPS_PERSPECTIVE | D3DPTEXTURECAPS_ALPHA | D3DPTEXTURECAPS_PROJECTED |
                    D3DPTEXTURECAPS_MIPMAP | D3DPTEXTURECAPS_CUBEMAP | D3DPTEXTURECAPS_MIPCUBEMAP |
                    D3DPTEXTURECAPS_VOLUMEMAP | D3DPTEXTURECAPS_MIPVOLUMEMAP;
    c.TextureFilterCaps = D3DPTFILTERCAPS_MINFPOINT | D3DPTFILTERCAPS_MINFLINEAR | D3DPTFILTERCAPS_MIPFPOINT |
                          D3DPTFILTERCAPS_MIPFLINEAR | D3DPTFILTERCAPS_MAGFPOINT | D3DPTFILTERCAPS_MAGFLINEAR;
    c.CubeTextureFilterCaps = c.VolumeTextureFilterCaps = c.TextureFilterCaps;
    c.TextureAddressCaps = D3DPTADDRESSCAPS_WRAP | D3DPTADDRESSCAPS_MIRROR | D3DPTADDRESSCAPS_CLAMP |
                           D3DPTADDRESSCAPS_BORDER | D3DPTADDRESSCAPS_INDEPENDENTUV | D3DPTADDRESSCAPS_MIRRORONCE;
    c.VolumeTextureAddressCaps = c.TextureAddressCaps;
    c.MaxVolumeExtent = kMaxVolumeExtent;
    // Every operation but PREMODULATE.
    c.TextureOpCaps = 0x03FFFFFF & ~DWORD(D3DTEXOPCAPS_PREMODULATE);
    c.ShadeCaps = D3DPSHADECAPS_COLORGOURAUDRGB | D3DPSHADECAPS_SPECULARGOURAUDRGB | D3DPSHADECAPS_ALPHAGOURAUDBLEND;
    c.LineCaps = D3DLINECAPS_ZTEST | D3DLINECAPS_BLEND;
    c.MaxTextureWidth = c.MaxTextureHeight = 4096;
    c.MaxTextureRepeat = 8192;
    c.MaxTextureAspectRatio = 4096;
    c.MaxAnisotropy = 1;
    c.MaxVertexW = 1e10f;
    // The rasteriser's guard band: how far outside the viewport a vertex may lie unclipped.
    c.GuardBandLeft = -8192.0f;
    c.GuardBandTop = -8192.0f;
    c.GuardBandRight = 8192.0f;
    c.GuardBandBottom = 8192.0f;
    c.FVFCaps = 8 | D3DFVFCAPS_PSIZE;
    c.MaxTextureBlendStages = 8;
    c.MaxSimultaneousTextures = 8;
    c.VertexProcessingCaps = D3DVTXPCAPS_MATERIALSOURCE7 | D3DVTXPCAPS_DIRECTIONALLIGHTS |
                             D3DVTXPCAPS_POSITIONALLIGHTS | D3DVTXPCAPS_LOCALVIEWER | D3DVTXPCAPS_TEXGEN |
                             D3DVTXPCAPS_TEXGEN_SPHEREMAP | D3DVTXPCAPS_TWEENING;
    c.MaxActiveLights = kMaxActiveLights;
    c.MaxUserClipPlanes = 6; // in world space, for triangles, lines and points
    // Vertex blending of up to four matrices, indexed into all 256 world matrices.
    c.MaxVertexBlendMatrices = 4;
    c.MaxVertexBlendMatrixIndex = 255;
    c.MaxPointSize = 64.0f;
    c.MaxPrimitiveCount = 0x00FFFFFF;
    c.MaxVertexIndex = 0x00FFFFFF;
    // Vertex declarations: 16 streams, offsets in them, every declaration type (gathered
    // into floats where a backend does not read the type itself).
    c.MaxStreams = 16;
    c.MaxStreamStride = 508;
    c.DevCaps2 |= D3DDEVCAPS2_STREAMOFFSET | D3DDEVCAPS2_VERTEXELEMENTSCANSHARESTREAMOFFSET;
    c.DeclTypes = D3DDTCAPS_UBYTE4 | D3DDTCAPS_UBYTE4N | D3DDTCAPS_SHORT2N | D3DDTCAPS_SHORT4N | D3DDTCAPS_USHORT2N |
                  D3DDTCAPS_USHORT4N | D3DDTCAPS_UDEC3 | D3DDTCAPS_DEC3N | D3DDTCAPS_FLOAT16_2 | D3DDTCAPS_FLOAT16_4;
    c.VertexShaderVersion = D3DVS_VERSION(0, 0);
    c.PixelShaderVersion = D3DPS_VERSION(0, 0);
    c.MasterAdapterOrdinal = 0;
    c.AdapterOrdinalInGroup = 0;
    c.NumberOfAdaptersInGroup = 1;
    c.NumSimultaneousRTs = 1;
    c.StretchRectFilterCaps =
        D3DPTFILTERCAPS_MINFPOINT | D3DPTFILTERCAPS_MAGFPOINT | D3DPTFILTERCAPS_MINFLINEAR | D3DPTFILTERCAPS_MAGFLINEAR;
}

} // namespace d3d9emu::api

extern "C" IDirect3D9 *WINAPI Direct3DCreate9(UINT sdkVersion)
{
    if (sdkVersion != D3D_SDK_VERSION) {
        d3d9emu::logError("Direct3DCreate9: SDK version %u, expected %u", sdkVersion, D3D_SDK_VERSION);
        return nullptr;
    }
    return new d3d9emu::api::Direct3D9();
}
