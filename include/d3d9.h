/* Direct3D 9: the interfaces, creation function, flags and HRESULTs.
 * The interfaces are C++ abstract classes with the methods, parameter types and order
 * of the Windows SDK's d3d9.h. The implementation behind them is d3d9emu. */
#ifndef D3D9EMU_D3D9_H
#define D3D9EMU_D3D9_H

#ifndef DIRECT3D_VERSION
#define DIRECT3D_VERSION 0x0900
#endif

/* As the Windows SDK's d3d9.h: programs that include only <d3d9.h> or <d3dx9.h> use Win32. */
#include "windows.h"
#include "d3d9types.h"
#include "d3d9caps.h"

#define D3D_SDK_VERSION 32
#define D3DADAPTER_DEFAULT 0

/* CreateDevice behaviour flags */
#define D3DCREATE_FPU_PRESERVE 0x00000002
#define D3DCREATE_MULTITHREADED 0x00000004
#define D3DCREATE_PUREDEVICE 0x00000010
#define D3DCREATE_SOFTWARE_VERTEXPROCESSING 0x00000020
#define D3DCREATE_HARDWARE_VERTEXPROCESSING 0x00000040
#define D3DCREATE_MIXED_VERTEXPROCESSING 0x00000080
#define D3DCREATE_DISABLE_DRIVER_MANAGEMENT 0x00000100
#define D3DCREATE_ADAPTERGROUP_DEVICE 0x00000200
#define D3DCREATE_DISABLE_DRIVER_MANAGEMENT_EX 0x00000400
#define D3DCREATE_NOWINDOWCHANGES 0x00000800
#define D3DCREATE_DISABLE_PSGP_THREADING 0x00002000
#define D3DCREATE_ENABLE_PRESENTSTATS 0x00004000
#define D3DCREATE_DISABLE_PRINTSCREEN 0x00008000
#define D3DCREATE_SCREENSAVER 0x10000000

#define D3DSPD_IUNKNOWN 0x00000001
#define D3DENUM_WHQL_LEVEL 0x00000002
#define D3DENUM_NO_DRIVERVERSION 0x00000004
#define D3DPRESENT_DONOTWAIT 0x00000001
#define D3DPRESENT_LINEAR_CONTENT 0x00000002
#define D3DPRESENT_BACK_BUFFERS_MAX 3
#define D3DPRESENT_BACK_BUFFERS_MAX_EX 30
#define D3DSGR_NO_CALIBRATION 0x00000000
#define D3DSGR_CALIBRATE 0x00000001
#define D3DCURSOR_IMMEDIATE_UPDATE 0x00000001

/* HRESULTs */
#define _FACD3D 0x876
#define MAKE_D3DHRESULT(code) MAKE_HRESULT(1, _FACD3D, code)
#define MAKE_D3DSTATUS(code) MAKE_HRESULT(0, _FACD3D, code)
#define D3D_OK S_OK
#define D3DERR_WRONGTEXTUREFORMAT MAKE_D3DHRESULT(2072)
#define D3DERR_UNSUPPORTEDCOLOROPERATION MAKE_D3DHRESULT(2073)
#define D3DERR_UNSUPPORTEDCOLORARG MAKE_D3DHRESULT(2074)
#define D3DERR_UNSUPPORTEDALPHAOPERATION MAKE_D3DHRESULT(2075)
#define D3DERR_UNSUPPORTEDALPHAARG MAKE_D3DHRESULT(2076)
#define D3DERR_TOOMANYOPERATIONS MAKE_D3DHRESULT(2077)
#define D3DERR_CONFLICTINGTEXTUREFILTER MAKE_D3DHRESULT(2078)
#define D3DERR_UNSUPPORTEDFACTORVALUE MAKE_D3DHRESULT(2079)
#define D3DERR_CONFLICTINGRENDERSTATE MAKE_D3DHRESULT(2081)
#define D3DERR_UNSUPPORTEDTEXTUREFILTER MAKE_D3DHRESULT(2082)
#define D3DERR_CONFLICTINGTEXTUREPALETTE MAKE_D3DHRESULT(2086)
#define D3DERR_DRIVERINTERNALERROR MAKE_D3DHRESULT(2087)
#define D3DERR_NOTFOUND MAKE_D3DHRESULT(2150)
#define D3DERR_MOREDATA MAKE_D3DHRESULT(2151)
#define D3DERR_DEVICELOST MAKE_D3DHRESULT(2152)
#define D3DERR_DEVICENOTRESET MAKE_D3DHRESULT(2153)
#define D3DERR_NOTAVAILABLE MAKE_D3DHRESULT(2154)
#define D3DERR_OUTOFVIDEOMEMORY MAKE_D3DHRESULT(380)
#define D3DERR_INVALIDDEVICE MAKE_D3DHRESULT(2155)
#define D3DERR_INVALIDCALL MAKE_D3DHRESULT(2156)
#define D3DERR_DRIVERINVALIDCALL MAKE_D3DHRESULT(2157)
#define D3DERR_WASSTILLDRAWING MAKE_D3DHRESULT(540)
#define D3DOK_NOAUTOGEN MAKE_D3DSTATUS(2159)
#define D3DERR_DEVICEREMOVED MAKE_D3DHRESULT(2160)
#define D3DERR_DEVICEHUNG MAKE_D3DHRESULT(2164)
#define S_NOT_RESIDENT MAKE_D3DSTATUS(2165)
#define S_RESIDENT_IN_SHARED_MEMORY MAKE_D3DSTATUS(2166)
#define S_PRESENT_MODE_CHANGED MAKE_D3DSTATUS(2167)
#define S_PRESENT_OCCLUDED MAKE_D3DSTATUS(2168)
#define D3DERR_UNSUPPORTEDOVERLAY MAKE_D3DHRESULT(2171)
#define D3DERR_UNSUPPORTEDOVERLAYFORMAT MAKE_D3DHRESULT(2172)
#define D3DERR_CANNOTPROTECTCONTENT MAKE_D3DHRESULT(2173)
#define D3DERR_UNSUPPORTEDCRYPTO MAKE_D3DHRESULT(2174)
#define D3DERR_PRESENT_STATISTICS_DISJOINT MAKE_D3DHRESULT(2180)

struct IDirect3D9;
struct IDirect3DDevice9;
struct IDirect3DResource9;
struct IDirect3DBaseTexture9;
struct IDirect3DTexture9;
struct IDirect3DCubeTexture9;
struct IDirect3DVolumeTexture9;
struct IDirect3DVertexBuffer9;
struct IDirect3DIndexBuffer9;
struct IDirect3DSurface9;
struct IDirect3DVolume9;
struct IDirect3DSwapChain9;
struct IDirect3DVertexDeclaration9;
struct IDirect3DVertexShader9;
struct IDirect3DPixelShader9;
struct IDirect3DStateBlock9;
struct IDirect3DQuery9;

typedef struct IDirect3D9 *LPDIRECT3D9, *PDIRECT3D9;
typedef struct IDirect3DDevice9 *LPDIRECT3DDEVICE9, *PDIRECT3DDEVICE9;
typedef struct IDirect3DResource9 *LPDIRECT3DRESOURCE9, *PDIRECT3DRESOURCE9;
typedef struct IDirect3DBaseTexture9 *LPDIRECT3DBASETEXTURE9, *PDIRECT3DBASETEXTURE9;
typedef struct IDirect3DTexture9 *LPDIRECT3DTEXTURE9, *PDIRECT3DTEXTURE9;
typedef struct IDirect3DCubeTexture9 *LPDIRECT3DCUBETEXTURE9, *PDIRECT3DCUBETEXTURE9;
typedef struct IDirect3DVolumeTexture9 *LPDIRECT3DVOLUMETEXTURE9, *PDIRECT3DVOLUMETEXTURE9;
typedef struct IDirect3DVertexBuffer9 *LPDIRECT3DVERTEXBUFFER9, *PDIRECT3DVERTEXBUFFER9;
typedef struct IDirect3DIndexBuffer9 *LPDIRECT3DINDEXBUFFER9, *PDIRECT3DINDEXBUFFER9;
typedef struct IDirect3DSurface9 *LPDIRECT3DSURFACE9, *PDIRECT3DSURFACE9;
typedef struct IDirect3DVolume9 *LPDIRECT3DVOLUME9, *PDIRECT3DVOLUME9;
typedef struct IDirect3DSwapChain9 *LPDIRECT3DSWAPCHAIN9, *PDIRECT3DSWAPCHAIN9;
typedef struct IDirect3DVertexDeclaration9 *LPDIRECT3DVERTEXDECLARATION9, *PDIRECT3DVERTEXDECLARATION9;
typedef struct IDirect3DVertexShader9 *LPDIRECT3DVERTEXSHADER9, *PDIRECT3DVERTEXSHADER9;
typedef struct IDirect3DPixelShader9 *LPDIRECT3DPIXELSHADER9, *PDIRECT3DPIXELSHADER9;
typedef struct IDirect3DStateBlock9 *LPDIRECT3DSTATEBLOCK9, *PDIRECT3DSTATEBLOCK9;
typedef struct IDirect3DQuery9 *LPDIRECT3DQUERY9, *PDIRECT3DQUERY9;

extern "C" const GUID IID_IDirect3D9;
extern "C" const GUID IID_IDirect3DDevice9;
extern "C" const GUID IID_IDirect3DResource9;
extern "C" const GUID IID_IDirect3DBaseTexture9;
extern "C" const GUID IID_IDirect3DTexture9;
extern "C" const GUID IID_IDirect3DCubeTexture9;
extern "C" const GUID IID_IDirect3DVolumeTexture9;
extern "C" const GUID IID_IDirect3DVertexBuffer9;
extern "C" const GUID IID_IDirect3DIndexBuffer9;
extern "C" const GUID IID_IDirect3DSurface9;
extern "C" const GUID IID_IDirect3DVolume9;
extern "C" const GUID IID_IDirect3DSwapChain9;
extern "C" const GUID IID_IDirect3DVertexDeclaration9;
extern "C" const GUID IID_IDirect3DVertexShader9;
extern "C" const GUID IID_IDirect3DPixelShader9;
extern "C" const GUID IID_IDirect3DStateBlock9;
extern "C" const GUID IID_IDirect3DQuery9;

/* Local shorthands for the declarations below; undefined at the end of this file. */
#define D3D9EMU_M(name) virtual HRESULT STDMETHODCALLTYPE name
#define D3D9EMU_M_(type, name) virtual type STDMETHODCALLTYPE name

struct IDirect3D9 : public IUnknown {
    D3D9EMU_M(RegisterSoftwareDevice)(void *pInitializeFunction) = 0;
    D3D9EMU_M_(UINT, GetAdapterCount)() = 0;
    D3D9EMU_M(GetAdapterIdentifier)(UINT Adapter, DWORD Flags, D3DADAPTER_IDENTIFIER9 *pIdentifier) = 0;
    D3D9EMU_M_(UINT, GetAdapterModeCount)(UINT Adapter, D3DFORMAT Format) = 0;
    D3D9EMU_M(EnumAdapterModes)(UINT Adapter, D3DFORMAT Format, UINT Mode, D3DDISPLAYMODE *pMode) = 0;
    D3D9EMU_M(GetAdapterDisplayMode)(UINT Adapter, D3DDISPLAYMODE *pMode) = 0;
    D3D9EMU_M(CheckDeviceType)(UINT Adapter, D3DDEVTYPE DevType, D3DFORMAT AdapterFormat,
                               D3DFORMAT BackBufferFormat, BOOL bWindowed) = 0;
    D3D9EMU_M(CheckDeviceFormat)(UINT Adapter, D3DDEVTYPE DeviceType, D3DFORMAT AdapterFormat, DWORD Usage,
                                 D3DRESOURCETYPE RType, D3DFORMAT CheckFormat) = 0;
    D3D9EMU_M(CheckDeviceMultiSampleType)(UINT Adapter, D3DDEVTYPE DeviceType, D3DFORMAT SurfaceFormat,
                                          BOOL Windowed, D3DMULTISAMPLE_TYPE MultiSampleType,
                                          DWORD *pQualityLevels) = 0;
    D3D9EMU_M(CheckDepthStencilMatch)(UINT Adapter, D3DDEVTYPE DeviceType, D3DFORMAT AdapterFormat,
                                      D3DFORMAT RenderTargetFormat, D3DFORMAT DepthStencilFormat) = 0;
    D3D9EMU_M(CheckDeviceFormatConversion)(UINT Adapter, D3DDEVTYPE DeviceType, D3DFORMAT SourceFormat,
                                           D3DFORMAT TargetFormat) = 0;
    D3D9EMU_M(GetDeviceCaps)(UINT Adapter, D3DDEVTYPE DeviceType, D3DCAPS9 *pCaps) = 0;
    D3D9EMU_M_(HMONITOR, GetAdapterMonitor)(UINT Adapter) = 0;
    D3D9EMU_M(CreateDevice)(UINT Adapter, D3DDEVTYPE DeviceType, HWND hFocusWindow, DWORD BehaviorFlags,
                            D3DPRESENT_PARAMETERS *pPresentationParameters,
                            IDirect3DDevice9 **ppReturnedDeviceInterface) = 0;
};

struct IDirect3DResource9 : public IUnknown {
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M(SetPrivateData)(REFGUID refguid, const void *pData, DWORD SizeOfData, DWORD Flags) = 0;
    D3D9EMU_M(GetPrivateData)(REFGUID refguid, void *pData, DWORD *pSizeOfData) = 0;
    D3D9EMU_M(FreePrivateData)(REFGUID refguid) = 0;
    D3D9EMU_M_(DWORD, SetPriority)(DWORD PriorityNew) = 0;
    D3D9EMU_M_(DWORD, GetPriority)() = 0;
    D3D9EMU_M_(void, PreLoad)() = 0;
    D3D9EMU_M_(D3DRESOURCETYPE, GetType)() = 0;
};

struct IDirect3DSurface9 : public IDirect3DResource9 {
    D3D9EMU_M(GetContainer)(REFIID riid, void **ppContainer) = 0;
    D3D9EMU_M(GetDesc)(D3DSURFACE_DESC *pDesc) = 0;
    D3D9EMU_M(LockRect)(D3DLOCKED_RECT *pLockedRect, const RECT *pRect, DWORD Flags) = 0;
    D3D9EMU_M(UnlockRect)() = 0;
    D3D9EMU_M(GetDC)(HDC *phdc) = 0;
    D3D9EMU_M(ReleaseDC)(HDC hdc) = 0;
};

struct IDirect3DVolume9 : public IUnknown {
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M(SetPrivateData)(REFGUID refguid, const void *pData, DWORD SizeOfData, DWORD Flags) = 0;
    D3D9EMU_M(GetPrivateData)(REFGUID refguid, void *pData, DWORD *pSizeOfData) = 0;
    D3D9EMU_M(FreePrivateData)(REFGUID refguid) = 0;
    D3D9EMU_M(GetContainer)(REFIID riid, void **ppContainer) = 0;
    D3D9EMU_M(GetDesc)(D3DVOLUME_DESC *pDesc) = 0;
    D3D9EMU_M(LockBox)(D3DLOCKED_BOX *pLockedVolume, const D3DBOX *pBox, DWORD Flags) = 0;
    D3D9EMU_M(UnlockBox)() = 0;
};

struct IDirect3DVertexBuffer9 : public IDirect3DResource9 {
    D3D9EMU_M(Lock)(UINT OffsetToLock, UINT SizeToLock, void **ppbData, DWORD Flags) = 0;
    D3D9EMU_M(Unlock)() = 0;
    D3D9EMU_M(GetDesc)(D3DVERTEXBUFFER_DESC *pDesc) = 0;
};

struct IDirect3DIndexBuffer9 : public IDirect3DResource9 {
    D3D9EMU_M(Lock)(UINT OffsetToLock, UINT SizeToLock, void **ppbData, DWORD Flags) = 0;
    D3D9EMU_M(Unlock)() = 0;
    D3D9EMU_M(GetDesc)(D3DINDEXBUFFER_DESC *pDesc) = 0;
};

struct IDirect3DBaseTexture9 : public IDirect3DResource9 {
    D3D9EMU_M_(DWORD, SetLOD)(DWORD LODNew) = 0;
    D3D9EMU_M_(DWORD, GetLOD)() = 0;
    D3D9EMU_M_(DWORD, GetLevelCount)() = 0;
    D3D9EMU_M(SetAutoGenFilterType)(D3DTEXTUREFILTERTYPE FilterType) = 0;
    D3D9EMU_M_(D3DTEXTUREFILTERTYPE, GetAutoGenFilterType)() = 0;
    D3D9EMU_M_(void, GenerateMipSubLevels)() = 0;
};

struct IDirect3DTexture9 : public IDirect3DBaseTexture9 {
    D3D9EMU_M(GetLevelDesc)(UINT Level, D3DSURFACE_DESC *pDesc) = 0;
    D3D9EMU_M(GetSurfaceLevel)(UINT Level, IDirect3DSurface9 **ppSurfaceLevel) = 0;
    D3D9EMU_M(LockRect)(UINT Level, D3DLOCKED_RECT *pLockedRect, const RECT *pRect, DWORD Flags) = 0;
    D3D9EMU_M(UnlockRect)(UINT Level) = 0;
    D3D9EMU_M(AddDirtyRect)(const RECT *pDirtyRect) = 0;
};

struct IDirect3DCubeTexture9 : public IDirect3DBaseTexture9 {
    D3D9EMU_M(GetLevelDesc)(UINT Level, D3DSURFACE_DESC *pDesc) = 0;
    D3D9EMU_M(GetCubeMapSurface)(D3DCUBEMAP_FACES FaceType, UINT Level, IDirect3DSurface9 **ppCubeMapSurface) = 0;
    D3D9EMU_M(LockRect)(D3DCUBEMAP_FACES FaceType, UINT Level, D3DLOCKED_RECT *pLockedRect, const RECT *pRect,
                        DWORD Flags) = 0;
    D3D9EMU_M(UnlockRect)(D3DCUBEMAP_FACES FaceType, UINT Level) = 0;
    D3D9EMU_M(AddDirtyRect)(D3DCUBEMAP_FACES FaceType, const RECT *pDirtyRect) = 0;
};

struct IDirect3DVolumeTexture9 : public IDirect3DBaseTexture9 {
    D3D9EMU_M(GetLevelDesc)(UINT Level, D3DVOLUME_DESC *pDesc) = 0;
    D3D9EMU_M(GetVolumeLevel)(UINT Level, IDirect3DVolume9 **ppVolumeLevel) = 0;
    D3D9EMU_M(LockBox)(UINT Level, D3DLOCKED_BOX *pLockedVolume, const D3DBOX *pBox, DWORD Flags) = 0;
    D3D9EMU_M(UnlockBox)(UINT Level) = 0;
    D3D9EMU_M(AddDirtyBox)(const D3DBOX *pDirtyBox) = 0;
};

struct IDirect3DSwapChain9 : public IUnknown {
    D3D9EMU_M(Present)(const RECT *pSourceRect, const RECT *pDestRect, HWND hDestWindowOverride,
                       const RGNDATA *pDirtyRegion, DWORD dwFlags) = 0;
    D3D9EMU_M(GetFrontBufferData)(IDirect3DSurface9 *pDestSurface) = 0;
    D3D9EMU_M(GetBackBuffer)(UINT iBackBuffer, D3DBACKBUFFER_TYPE Type, IDirect3DSurface9 **ppBackBuffer) = 0;
    D3D9EMU_M(GetRasterStatus)(D3DRASTER_STATUS *pRasterStatus) = 0;
    D3D9EMU_M(GetDisplayMode)(D3DDISPLAYMODE *pMode) = 0;
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M(GetPresentParameters)(D3DPRESENT_PARAMETERS *pPresentationParameters) = 0;
};

struct IDirect3DVertexDeclaration9 : public IUnknown {
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M(GetDeclaration)(D3DVERTEXELEMENT9 *pElement, UINT *pNumElements) = 0;
};

struct IDirect3DVertexShader9 : public IUnknown {
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M(GetFunction)(void *pData, UINT *pSizeOfData) = 0;
};

struct IDirect3DPixelShader9 : public IUnknown {
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M(GetFunction)(void *pData, UINT *pSizeOfData) = 0;
};

struct IDirect3DStateBlock9 : public IUnknown {
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M(Capture)() = 0;
    D3D9EMU_M(Apply)() = 0;
};

struct IDirect3DQuery9 : public IUnknown {
    D3D9EMU_M(GetDevice)(IDirect3DDevice9 **ppDevice) = 0;
    D3D9EMU_M_(D3DQUERYTYPE, GetType)() = 0;
    D3D9EMU_M_(DWORD, GetDataSize)() = 0;
    D3D9EMU_M(Issue)(DWORD dwIssueFlags) = 0;
    D3D9EMU_M(GetData)(void *pData, DWORD dwSize, DWORD dwGetDataFlags) = 0;
};

struct IDirect3DDevice9 : public IUnknown {
    D3D9EMU_M(TestCooperativeLevel)() = 0;
    D3D9EMU_M_(UINT, GetAvailableTextureMem)() = 0;
    D3D9EMU_M(EvictManagedResources)() = 0;
    D3D9EMU_M(GetDirect3D)(IDirect3D9 **ppD3D9) = 0;
    D3D9EMU_M(GetDeviceCaps)(D3DCAPS9 *pCaps) = 0;
    D3D9EMU_M(GetDisplayMode)(UINT iSwapChain, D3DDISPLAYMODE *pMode) = 0;
    D3D9EMU_M(GetCreationParameters)(D3DDEVICE_CREATION_PARAMETERS *pParameters) = 0;
    D3D9EMU_M(SetCursorProperties)(UINT XHotSpot, UINT YHotSpot, IDirect3DSurface9 *pCursorBitmap) = 0;
    D3D9EMU_M_(void, SetCursorPosition)(int X, int Y, DWORD Flags) = 0;
    D3D9EMU_M_(BOOL, ShowCursor)(BOOL bShow) = 0;
    D3D9EMU_M(CreateAdditionalSwapChain)(D3DPRESENT_PARAMETERS *pPresentationParameters,
                                         IDirect3DSwapChain9 **pSwapChain) = 0;
    D3D9EMU_M(GetSwapChain)(UINT iSwapChain, IDirect3DSwapChain9 **pSwapChain) = 0;
    D3D9EMU_M_(UINT, GetNumberOfSwapChains)() = 0;
    D3D9EMU_M(Reset)(D3DPRESENT_PARAMETERS *pPresentationParameters) = 0;
    D3D9EMU_M(Present)(const RECT *pSourceRect, const RECT *pDestRect, HWND hDestWindowOverride,
                       const RGNDATA *pDirtyRegion) = 0;
    D3D9EMU_M(GetBackBuffer)(UINT iSwapChain, UINT iBackBuffer, D3DBACKBUFFER_TYPE Type,
                             IDirect3DSurface9 **ppBackBuffer) = 0;
    D3D9EMU_M(GetRasterStatus)(UINT iSwapChain, D3DRASTER_STATUS *pRasterStatus) = 0;
    D3D9EMU_M(SetDialogBoxMode)(BOOL bEnableDialogs) = 0;
    D3D9EMU_M_(void, SetGammaRamp)(UINT iSwapChain, DWORD Flags, const D3DGAMMARAMP *pRamp) = 0;
    D3D9EMU_M_(void, GetGammaRamp)(UINT iSwapChain, D3DGAMMARAMP *pRamp) = 0;
    D3D9EMU_M(CreateTexture)(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                             IDirect3DTexture9 **ppTexture, HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(CreateVolumeTexture)(UINT Width, UINT Height, UINT Depth, UINT Levels, DWORD Usage,
                                   D3DFORMAT Format, D3DPOOL Pool, IDirect3DVolumeTexture9 **ppVolumeTexture,
                                   HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(CreateCubeTexture)(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                 IDirect3DCubeTexture9 **ppCubeTexture, HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(CreateVertexBuffer)(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool,
                                  IDirect3DVertexBuffer9 **ppVertexBuffer, HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(CreateIndexBuffer)(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                 IDirect3DIndexBuffer9 **ppIndexBuffer, HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(CreateRenderTarget)(UINT Width, UINT Height, D3DFORMAT Format, D3DMULTISAMPLE_TYPE MultiSample,
                                  DWORD MultisampleQuality, BOOL Lockable, IDirect3DSurface9 **ppSurface,
                                  HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(CreateDepthStencilSurface)(UINT Width, UINT Height, D3DFORMAT Format,
                                         D3DMULTISAMPLE_TYPE MultiSample, DWORD MultisampleQuality, BOOL Discard,
                                         IDirect3DSurface9 **ppSurface, HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(UpdateSurface)(IDirect3DSurface9 *pSourceSurface, const RECT *pSourceRect,
                             IDirect3DSurface9 *pDestinationSurface, const POINT *pDestPoint) = 0;
    D3D9EMU_M(UpdateTexture)(IDirect3DBaseTexture9 *pSourceTexture, IDirect3DBaseTexture9 *pDestinationTexture) = 0;
    D3D9EMU_M(GetRenderTargetData)(IDirect3DSurface9 *pRenderTarget, IDirect3DSurface9 *pDestSurface) = 0;
    D3D9EMU_M(GetFrontBufferData)(UINT iSwapChain, IDirect3DSurface9 *pDestSurface) = 0;
    D3D9EMU_M(StretchRect)(IDirect3DSurface9 *pSourceSurface, const RECT *pSourceRect, IDirect3DSurface9 *pDestSurface,
                           const RECT *pDestRect, D3DTEXTUREFILTERTYPE Filter) = 0;
    D3D9EMU_M(ColorFill)(IDirect3DSurface9 *pSurface, const RECT *pRect, D3DCOLOR color) = 0;
    D3D9EMU_M(CreateOffscreenPlainSurface)(UINT Width, UINT Height, D3DFORMAT Format, D3DPOOL Pool,
                                           IDirect3DSurface9 **ppSurface, HANDLE *pSharedHandle) = 0;
    D3D9EMU_M(SetRenderTarget)(DWORD RenderTargetIndex, IDirect3DSurface9 *pRenderTarget) = 0;
    D3D9EMU_M(GetRenderTarget)(DWORD RenderTargetIndex, IDirect3DSurface9 **ppRenderTarget) = 0;
    D3D9EMU_M(SetDepthStencilSurface)(IDirect3DSurface9 *pNewZStencil) = 0;
    D3D9EMU_M(GetDepthStencilSurface)(IDirect3DSurface9 **ppZStencilSurface) = 0;
    D3D9EMU_M(BeginScene)() = 0;
    D3D9EMU_M(EndScene)() = 0;
    D3D9EMU_M(Clear)(DWORD Count, const D3DRECT *pRects, DWORD Flags, D3DCOLOR Color, float Z, DWORD Stencil) = 0;
    D3D9EMU_M(SetTransform)(D3DTRANSFORMSTATETYPE State, const D3DMATRIX *pMatrix) = 0;
    D3D9EMU_M(GetTransform)(D3DTRANSFORMSTATETYPE State, D3DMATRIX *pMatrix) = 0;
    D3D9EMU_M(MultiplyTransform)(D3DTRANSFORMSTATETYPE State, const D3DMATRIX *pMatrix) = 0;
    D3D9EMU_M(SetViewport)(const D3DVIEWPORT9 *pViewport) = 0;
    D3D9EMU_M(GetViewport)(D3DVIEWPORT9 *pViewport) = 0;
    D3D9EMU_M(SetMaterial)(const D3DMATERIAL9 *pMaterial) = 0;
    D3D9EMU_M(GetMaterial)(D3DMATERIAL9 *pMaterial) = 0;
    D3D9EMU_M(SetLight)(DWORD Index, const D3DLIGHT9 *pLight) = 0;
    D3D9EMU_M(GetLight)(DWORD Index, D3DLIGHT9 *pLight) = 0;
    D3D9EMU_M(LightEnable)(DWORD Index, BOOL Enable) = 0;
    D3D9EMU_M(GetLightEnable)(DWORD Index, BOOL *pEnable) = 0;
    D3D9EMU_M(SetClipPlane)(DWORD Index, const float *pPlane) = 0;
    D3D9EMU_M(GetClipPlane)(DWORD Index, float *pPlane) = 0;
    D3D9EMU_M(SetRenderState)(D3DRENDERSTATETYPE State, DWORD Value) = 0;
    D3D9EMU_M(GetRenderState)(D3DRENDERSTATETYPE State, DWORD *pValue) = 0;
    D3D9EMU_M(CreateStateBlock)(D3DSTATEBLOCKTYPE Type, IDirect3DStateBlock9 **ppSB) = 0;
    D3D9EMU_M(BeginStateBlock)() = 0;
    D3D9EMU_M(EndStateBlock)(IDirect3DStateBlock9 **ppSB) = 0;
    D3D9EMU_M(SetClipStatus)(const D3DCLIPSTATUS9 *pClipStatus) = 0;
    D3D9EMU_M(GetClipStatus)(D3DCLIPSTATUS9 *pClipStatus) = 0;
    D3D9EMU_M(GetTexture)(DWORD Stage, IDirect3DBaseTexture9 **ppTexture) = 0;
    D3D9EMU_M(SetTexture)(DWORD Stage, IDirect3DBaseTexture9 *pTexture) = 0;
    D3D9EMU_M(GetTextureStageState)(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD *pValue) = 0;
    D3D9EMU_M(SetTextureStageState)(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD Value) = 0;
    D3D9EMU_M(GetSamplerState)(DWORD Sampler, D3DSAMPLERSTATETYPE Type, DWORD *pValue) = 0;
    D3D9EMU_M(SetSamplerState)(DWORD Sampler, D3DSAMPLERSTATETYPE Type, DWORD Value) = 0;
    D3D9EMU_M(ValidateDevice)(DWORD *pNumPasses) = 0;
    D3D9EMU_M(SetPaletteEntries)(UINT PaletteNumber, const PALETTEENTRY *pEntries) = 0;
    D3D9EMU_M(GetPaletteEntries)(UINT PaletteNumber, PALETTEENTRY *pEntries) = 0;
    D3D9EMU_M(SetCurrentTexturePalette)(UINT PaletteNumber) = 0;
    D3D9EMU_M(GetCurrentTexturePalette)(UINT *PaletteNumber) = 0;
    D3D9EMU_M(SetScissorRect)(const RECT *pRect) = 0;
    D3D9EMU_M(GetScissorRect)(RECT *pRect) = 0;
    D3D9EMU_M(SetSoftwareVertexProcessing)(BOOL bSoftware) = 0;
    D3D9EMU_M_(BOOL, GetSoftwareVertexProcessing)() = 0;
    D3D9EMU_M(SetNPatchMode)(float nSegments) = 0;
    D3D9EMU_M_(float, GetNPatchMode)() = 0;
    D3D9EMU_M(DrawPrimitive)(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex, UINT PrimitiveCount) = 0;
    D3D9EMU_M(DrawIndexedPrimitive)(D3DPRIMITIVETYPE PrimitiveType, INT BaseVertexIndex, UINT MinVertexIndex,
                                    UINT NumVertices, UINT startIndex, UINT primCount) = 0;
    D3D9EMU_M(DrawPrimitiveUP)(D3DPRIMITIVETYPE PrimitiveType, UINT PrimitiveCount,
                               const void *pVertexStreamZeroData, UINT VertexStreamZeroStride) = 0;
    D3D9EMU_M(DrawIndexedPrimitiveUP)(D3DPRIMITIVETYPE PrimitiveType, UINT MinVertexIndex, UINT NumVertices,
                                      UINT PrimitiveCount, const void *pIndexData, D3DFORMAT IndexDataFormat,
                                      const void *pVertexStreamZeroData, UINT VertexStreamZeroStride) = 0;
    D3D9EMU_M(ProcessVertices)(UINT SrcStartIndex, UINT DestIndex, UINT VertexCount,
                               IDirect3DVertexBuffer9 *pDestBuffer, IDirect3DVertexDeclaration9 *pVertexDecl,
                               DWORD Flags) = 0;
    D3D9EMU_M(CreateVertexDeclaration)(const D3DVERTEXELEMENT9 *pVertexElements,
                                       IDirect3DVertexDeclaration9 **ppDecl) = 0;
    D3D9EMU_M(SetVertexDeclaration)(IDirect3DVertexDeclaration9 *pDecl) = 0;
    D3D9EMU_M(GetVertexDeclaration)(IDirect3DVertexDeclaration9 **ppDecl) = 0;
    D3D9EMU_M(SetFVF)(DWORD FVF) = 0;
    D3D9EMU_M(GetFVF)(DWORD *pFVF) = 0;
    D3D9EMU_M(CreateVertexShader)(const DWORD *pFunction, IDirect3DVertexShader9 **ppShader) = 0;
    D3D9EMU_M(SetVertexShader)(IDirect3DVertexShader9 *pShader) = 0;
    D3D9EMU_M(GetVertexShader)(IDirect3DVertexShader9 **ppShader) = 0;
    D3D9EMU_M(SetVertexShaderConstantF)(UINT StartRegister, const float *pConstantData, UINT Vector4fCount) = 0;
    D3D9EMU_M(GetVertexShaderConstantF)(UINT StartRegister, float *pConstantData, UINT Vector4fCount) = 0;
    D3D9EMU_M(SetVertexShaderConstantI)(UINT StartRegister, const int *pConstantData, UINT Vector4iCount) = 0;
    D3D9EMU_M(GetVertexShaderConstantI)(UINT StartRegister, int *pConstantData, UINT Vector4iCount) = 0;
    D3D9EMU_M(SetVertexShaderConstantB)(UINT StartRegister, const BOOL *pConstantData, UINT BoolCount) = 0;
    D3D9EMU_M(GetVertexShaderConstantB)(UINT StartRegister, BOOL *pConstantData, UINT BoolCount) = 0;
    D3D9EMU_M(SetStreamSource)(UINT StreamNumber, IDirect3DVertexBuffer9 *pStreamData, UINT OffsetInBytes,
                               UINT Stride) = 0;
    D3D9EMU_M(GetStreamSource)(UINT StreamNumber, IDirect3DVertexBuffer9 **ppStreamData, UINT *pOffsetInBytes,
                               UINT *pStride) = 0;
    D3D9EMU_M(SetStreamSourceFreq)(UINT StreamNumber, UINT Setting) = 0;
    D3D9EMU_M(GetStreamSourceFreq)(UINT StreamNumber, UINT *pSetting) = 0;
    D3D9EMU_M(SetIndices)(IDirect3DIndexBuffer9 *pIndexData) = 0;
    D3D9EMU_M(GetIndices)(IDirect3DIndexBuffer9 **ppIndexData) = 0;
    D3D9EMU_M(CreatePixelShader)(const DWORD *pFunction, IDirect3DPixelShader9 **ppShader) = 0;
    D3D9EMU_M(SetPixelShader)(IDirect3DPixelShader9 *pShader) = 0;
    D3D9EMU_M(GetPixelShader)(IDirect3DPixelShader9 **ppShader) = 0;
    D3D9EMU_M(SetPixelShaderConstantF)(UINT StartRegister, const float *pConstantData, UINT Vector4fCount) = 0;
    D3D9EMU_M(GetPixelShaderConstantF)(UINT StartRegister, float *pConstantData, UINT Vector4fCount) = 0;
    D3D9EMU_M(SetPixelShaderConstantI)(UINT StartRegister, const int *pConstantData, UINT Vector4iCount) = 0;
    D3D9EMU_M(GetPixelShaderConstantI)(UINT StartRegister, int *pConstantData, UINT Vector4iCount) = 0;
    D3D9EMU_M(SetPixelShaderConstantB)(UINT StartRegister, const BOOL *pConstantData, UINT BoolCount) = 0;
    D3D9EMU_M(GetPixelShaderConstantB)(UINT StartRegister, BOOL *pConstantData, UINT BoolCount) = 0;
    D3D9EMU_M(DrawRectPatch)(UINT Handle, const float *pNumSegs, const D3DRECTPATCH_INFO *pRectPatchInfo) = 0;
    D3D9EMU_M(DrawTriPatch)(UINT Handle, const float *pNumSegs, const D3DTRIPATCH_INFO *pTriPatchInfo) = 0;
    D3D9EMU_M(DeletePatch)(UINT Handle) = 0;
    D3D9EMU_M(CreateQuery)(D3DQUERYTYPE Type, IDirect3DQuery9 **ppQuery) = 0;
};

#undef D3D9EMU_M
#undef D3D9EMU_M_

extern "C" IDirect3D9 *WINAPI Direct3DCreate9(UINT SDKVersion);

#endif /* D3D9EMU_D3D9_H */
