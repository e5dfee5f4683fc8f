/* D3DX image file helpers. Images are read and written through OpenImageIO. */
#ifndef D3D9EMU_D3DX9TEX_H
#define D3D9EMU_D3DX9TEX_H

#include "d3d9.h"
#include "d3dx9math.h"

#define _FACDD 0x876
#define MAKE_DDHRESULT(code) MAKE_HRESULT(1, _FACDD, code)
#define D3DXERR_CANNOTMODIFYINDEXBUFFER MAKE_DDHRESULT(2900)
#define D3DXERR_INVALIDMESH MAKE_DDHRESULT(2901)
#define D3DXERR_CANNOTATTRSORT MAKE_DDHRESULT(2902)
#define D3DXERR_SKINNINGNOTSUPPORTED MAKE_DDHRESULT(2903)
#define D3DXERR_TOOMANYINFLUENCES MAKE_DDHRESULT(2904)
#define D3DXERR_INVALIDDATA MAKE_DDHRESULT(2905)
#define D3DXERR_LOADEDMESHASNODATA MAKE_DDHRESULT(2906)
#define D3DXERR_DUPLICATENAMEDFRAGMENT MAKE_DDHRESULT(2907)
#define D3DXERR_CANNOTREMOVELASTITEM MAKE_DDHRESULT(2908)

typedef enum _D3DXIMAGE_FILEFORMAT {
    D3DXIFF_BMP = 0,
    D3DXIFF_JPG = 1,
    D3DXIFF_TGA = 2,
    D3DXIFF_PNG = 3,
    D3DXIFF_DDS = 4,
    D3DXIFF_PPM = 5,
    D3DXIFF_DIB = 6,
    D3DXIFF_HDR = 7,
    D3DXIFF_PFM = 8,
    D3DXIFF_FORCE_DWORD = 0x7fffffff
} D3DXIMAGE_FILEFORMAT;

#define D3DX_FILTER_NONE 0x00000001
#define D3DX_FILTER_POINT 0x00000002
#define D3DX_FILTER_LINEAR 0x00000003
#define D3DX_FILTER_TRIANGLE 0x00000004
#define D3DX_FILTER_BOX 0x00000005
#define D3DX_FILTER_MIRROR_U 0x00010000
#define D3DX_FILTER_MIRROR_V 0x00020000
#define D3DX_FILTER_MIRROR_W 0x00040000
#define D3DX_FILTER_MIRROR 0x00070000
#define D3DX_FILTER_DITHER 0x00080000
#define D3DX_FILTER_DITHER_DIFFUSION 0x00100000
#define D3DX_FILTER_SRGB_IN 0x00200000
#define D3DX_FILTER_SRGB_OUT 0x00400000
#define D3DX_FILTER_SRGB 0x00600000

#ifndef D3DX_FROM_FILE
#define D3DX_FROM_FILE ((UINT)-3)
#define D3DFMT_FROM_FILE ((D3DFORMAT)-3)
#endif

typedef struct _D3DXIMAGE_INFO {
    UINT Width;
    UINT Height;
    UINT Depth;
    UINT MipLevels;
    D3DFORMAT Format;
    D3DRESOURCETYPE ResourceType;
    D3DXIMAGE_FILEFORMAT ImageFileFormat;
} D3DXIMAGE_INFO;

extern "C" {
/* Textures from image files (PNG, JPEG, BMP, TGA, DDS: whatever OpenImageIO reads). A
   missing or unreadable file gives D3DXERR_INVALIDDATA and a line naming it on stderr. */
HRESULT WINAPI D3DXCreateTextureFromFileA(IDirect3DDevice9 *pDevice, LPCSTR pSrcFile, IDirect3DTexture9 **ppTexture);
HRESULT WINAPI D3DXCreateTextureFromFileW(IDirect3DDevice9 *pDevice, LPCWSTR pSrcFile, IDirect3DTexture9 **ppTexture);
HRESULT WINAPI D3DXCreateTextureFromFileExA(IDirect3DDevice9 *pDevice, LPCSTR pSrcFile, UINT Width, UINT Height,
                                            UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter,
                                            DWORD MipFilter, D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                            PALETTEENTRY *pPalette, IDirect3DTexture9 **ppTexture);
HRESULT WINAPI D3DXCreateTextureFromFileExW(IDirect3DDevice9 *pDevice, LPCWSTR pSrcFile, UINT Width, UINT Height,
                                            UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter,
                                            DWORD MipFilter, D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                            PALETTEENTRY *pPalette, IDirect3DTexture9 **ppTexture);
HRESULT WINAPI D3DXCreateTextureFromFileInMemory(IDirect3DDevice9 *pDevice, const void *pSrcData, UINT SrcDataSize,
                                                 IDirect3DTexture9 **ppTexture);
HRESULT WINAPI D3DXCreateTextureFromFileInMemoryEx(IDirect3DDevice9 *pDevice, const void *pSrcData, UINT SrcDataSize,
                                                   UINT Width, UINT Height, UINT MipLevels, DWORD Usage,
                                                   D3DFORMAT Format, D3DPOOL Pool, DWORD Filter, DWORD MipFilter,
                                                   D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                                   PALETTEENTRY *pPalette, IDirect3DTexture9 **ppTexture);
/* Procedural textures: the function is called once a texel of every level (and face) with
   the texel centre's coordinates ((u, v) in [0, 1]; a cube's direction through the texel on
   the unit cube; a volume's (u, v, w)) and the texel's size, and gives its colour (x, y, z,
   w = r, g, b, a in [0, 1]), written in the texture's format. */
typedef VOID(WINAPI *LPD3DXFILL2D)(D3DXVECTOR4 *pOut, const D3DXVECTOR2 *pTexCoord, const D3DXVECTOR2 *pTexelSize,
                                   LPVOID pData);
typedef VOID(WINAPI *LPD3DXFILL3D)(D3DXVECTOR4 *pOut, const D3DXVECTOR3 *pTexCoord, const D3DXVECTOR3 *pTexelSize,
                                   LPVOID pData);
HRESULT WINAPI D3DXFillTexture(IDirect3DTexture9 *pTexture, LPD3DXFILL2D pFunction, LPVOID pData);
HRESULT WINAPI D3DXFillCubeTexture(IDirect3DCubeTexture9 *pCubeTexture, LPD3DXFILL3D pFunction, LPVOID pData);
HRESULT WINAPI D3DXFillVolumeTexture(IDirect3DVolumeTexture9 *pVolumeTexture, LPD3DXFILL3D pFunction, LPVOID pData);
/* The sizes, levels and format a texture will get (D3DX_DEFAULT: 256 a side, or the other
   side's; 0: 1; levels 0, D3DX_DEFAULT or more than the chain: the whole chain;
   D3DFMT_UNKNOWN: A8R8G8B8; a format the device lacks: the smallest it has that keeps its
   channels). The D3DXCreate*Texture functions create what these answer. */
HRESULT WINAPI D3DXCheckTextureRequirements(IDirect3DDevice9 *pDevice, UINT *pWidth, UINT *pHeight,
                                            UINT *pNumMipLevels, DWORD Usage, D3DFORMAT *pFormat, D3DPOOL Pool);
HRESULT WINAPI D3DXCheckCubeTextureRequirements(IDirect3DDevice9 *pDevice, UINT *pSize, UINT *pNumMipLevels,
                                                DWORD Usage, D3DFORMAT *pFormat, D3DPOOL Pool);
HRESULT WINAPI D3DXCheckVolumeTextureRequirements(IDirect3DDevice9 *pDevice, UINT *pWidth, UINT *pHeight,
                                                  UINT *pDepth, UINT *pNumMipLevels, DWORD Usage,
                                                  D3DFORMAT *pFormat, D3DPOOL Pool);
HRESULT WINAPI D3DXCreateTexture(IDirect3DDevice9 *pDevice, UINT Width, UINT Height, UINT MipLevels, DWORD Usage,
                                 D3DFORMAT Format, D3DPOOL Pool, IDirect3DTexture9 **ppTexture);
HRESULT WINAPI D3DXCreateVolumeTexture(IDirect3DDevice9 *pDevice, UINT Width, UINT Height, UINT Depth, UINT MipLevels,
                                       DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                       IDirect3DVolumeTexture9 **ppVolumeTexture);

/* Cube textures from cube map files (DDS); any other image gives D3DXERR_INVALIDDATA. */
HRESULT WINAPI D3DXCreateCubeTexture(IDirect3DDevice9 *pDevice, UINT Size, UINT MipLevels, DWORD Usage,
                                     D3DFORMAT Format, D3DPOOL Pool, IDirect3DCubeTexture9 **ppCubeTexture);
HRESULT WINAPI D3DXCreateCubeTextureFromFileA(IDirect3DDevice9 *pDevice, LPCSTR pSrcFile,
                                              IDirect3DCubeTexture9 **ppCubeTexture);
HRESULT WINAPI D3DXCreateCubeTextureFromFileW(IDirect3DDevice9 *pDevice, LPCWSTR pSrcFile,
                                              IDirect3DCubeTexture9 **ppCubeTexture);
HRESULT WINAPI D3DXCreateCubeTextureFromFileExA(IDirect3DDevice9 *pDevice, LPCSTR pSrcFile, UINT Size,
                                                UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                DWORD Filter, DWORD MipFilter, D3DCOLOR ColorKey,
                                                D3DXIMAGE_INFO *pSrcInfo, PALETTEENTRY *pPalette,
                                                IDirect3DCubeTexture9 **ppCubeTexture);
HRESULT WINAPI D3DXCreateCubeTextureFromFileExW(IDirect3DDevice9 *pDevice, LPCWSTR pSrcFile, UINT Size,
                                                UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                DWORD Filter, DWORD MipFilter, D3DCOLOR ColorKey,
                                                D3DXIMAGE_INFO *pSrcInfo, PALETTEENTRY *pPalette,
                                                IDirect3DCubeTexture9 **ppCubeTexture);
HRESULT WINAPI D3DXCreateCubeTextureFromFileInMemory(IDirect3DDevice9 *pDevice, const void *pSrcData,
                                                     UINT SrcDataSize, IDirect3DCubeTexture9 **ppCubeTexture);
HRESULT WINAPI D3DXCreateCubeTextureFromFileInMemoryEx(IDirect3DDevice9 *pDevice, const void *pSrcData,
                                                       UINT SrcDataSize, UINT Size, UINT MipLevels, DWORD Usage,
                                                       D3DFORMAT Format, D3DPOOL Pool, DWORD Filter, DWORD MipFilter,
                                                       D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                                       PALETTEENTRY *pPalette, IDirect3DCubeTexture9 **ppCubeTexture);
/* Writes a texture to a file: a DDS file holds all of it (every level, face or slice) in its
   format; the others its top level (a cube texture's positive x face). */
HRESULT WINAPI D3DXSaveTextureToFileA(LPCSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      IDirect3DBaseTexture9 *pSrcTexture, const PALETTEENTRY *pSrcPalette);
HRESULT WINAPI D3DXSaveTextureToFileW(LPCWSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      IDirect3DBaseTexture9 *pSrcTexture, const PALETTEENTRY *pSrcPalette);

/* Writes the pSrcRect part of a surface (the whole surface when NULL) to a file (DDS: in the
   surface's format, whole blocks of a compressed one; PFM: RGB floats); a render target that
   cannot be locked (the back buffer) is read back first. */
HRESULT WINAPI D3DXSaveSurfaceToFileA(LPCSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      IDirect3DSurface9 *pSrcSurface, const PALETTEENTRY *pSrcPalette,
                                      const RECT *pSrcRect);
HRESULT WINAPI D3DXSaveSurfaceToFileW(LPCWSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      IDirect3DSurface9 *pSrcSurface, const PALETTEENTRY *pSrcPalette,
                                      const RECT *pSrcRect);
/* What an image file holds. info may be NULL. */
HRESULT WINAPI D3DXGetImageInfoFromFileA(LPCSTR pSrcFile, D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXGetImageInfoFromFileW(LPCWSTR pSrcFile, D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXGetImageInfoFromFileInMemory(LPCVOID pSrcData, UINT SrcDataSize, D3DXIMAGE_INFO *pSrcInfo);

/* Pixels into pDestRect of a surface of any sampled format (the whole surface when NULL),
   converted and resized by Filter (D3DX_DEFAULT: TRIANGLE | DITHER; no dithering is done),
   ColorKey's pixels made transparent black (0: none). Palettes are not used: the P8
   formats are not read. */
HRESULT WINAPI D3DXLoadSurfaceFromFileA(IDirect3DSurface9 *pDestSurface, const PALETTEENTRY *pDestPalette,
                                        const RECT *pDestRect, LPCSTR pSrcFile, const RECT *pSrcRect, DWORD Filter,
                                        D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXLoadSurfaceFromFileW(IDirect3DSurface9 *pDestSurface, const PALETTEENTRY *pDestPalette,
                                        const RECT *pDestRect, LPCWSTR pSrcFile, const RECT *pSrcRect, DWORD Filter,
                                        D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXLoadSurfaceFromFileInMemory(IDirect3DSurface9 *pDestSurface, const PALETTEENTRY *pDestPalette,
                                               const RECT *pDestRect, LPCVOID pSrcData, UINT SrcDataSize,
                                               const RECT *pSrcRect, DWORD Filter, D3DCOLOR ColorKey,
                                               D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXLoadSurfaceFromSurface(IDirect3DSurface9 *pDestSurface, const PALETTEENTRY *pDestPalette,
                                          const RECT *pDestRect, IDirect3DSurface9 *pSrcSurface,
                                          const PALETTEENTRY *pSrcPalette, const RECT *pSrcRect, DWORD Filter,
                                          D3DCOLOR ColorKey);
HRESULT WINAPI D3DXLoadSurfaceFromMemory(IDirect3DSurface9 *pDestSurface, const PALETTEENTRY *pDestPalette,
                                         const RECT *pDestRect, LPCVOID pSrcMemory, D3DFORMAT SrcFormat,
                                         UINT SrcPitch, const PALETTEENTRY *pSrcPalette, const RECT *pSrcRect,
                                         DWORD Filter, D3DCOLOR ColorKey);

/* Volumes: texels into pDestBox of a volume (the whole volume when NULL) from memory in any
   texture format (pSrcBox required), from another volume, or from an image file (a DDS
   volume texture, or any 2D image as one slice), converted as the surface loaders do and
   scaled in each slice's plane by Filter, each destination slice taken from the source slice
   under its centre in depth. The volume must lock (not D3DPOOL_DEFAULT); the volume texture
   loaders fill D3DPOOL_DEFAULT textures through a system-memory one. Volumes are saved to
   DDS files only. */
HRESULT WINAPI D3DXLoadVolumeFromMemory(IDirect3DVolume9 *pDestVolume, const PALETTEENTRY *pDestPalette,
                                        const D3DBOX *pDestBox, LPCVOID pSrcMemory, D3DFORMAT SrcFormat,
                                        UINT SrcRowPitch, UINT SrcSlicePitch, const PALETTEENTRY *pSrcPalette,
                                        const D3DBOX *pSrcBox, DWORD Filter, D3DCOLOR ColorKey);
HRESULT WINAPI D3DXLoadVolumeFromVolume(IDirect3DVolume9 *pDestVolume, const PALETTEENTRY *pDestPalette,
                                        const D3DBOX *pDestBox, IDirect3DVolume9 *pSrcVolume,
                                        const PALETTEENTRY *pSrcPalette, const D3DBOX *pSrcBox, DWORD Filter,
                                        D3DCOLOR ColorKey);
HRESULT WINAPI D3DXLoadVolumeFromFileA(IDirect3DVolume9 *pDestVolume, const PALETTEENTRY *pDestPalette,
                                       const D3DBOX *pDestBox, LPCSTR pSrcFile, const D3DBOX *pSrcBox, DWORD Filter,
                                       D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXLoadVolumeFromFileW(IDirect3DVolume9 *pDestVolume, const PALETTEENTRY *pDestPalette,
                                       const D3DBOX *pDestBox, LPCWSTR pSrcFile, const D3DBOX *pSrcBox, DWORD Filter,
                                       D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXLoadVolumeFromFileInMemory(IDirect3DVolume9 *pDestVolume, const PALETTEENTRY *pDestPalette,
                                              const D3DBOX *pDestBox, LPCVOID pSrcData, UINT SrcDataSize,
                                              const D3DBOX *pSrcBox, DWORD Filter, D3DCOLOR ColorKey,
                                              D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXCreateVolumeTextureFromFileA(IDirect3DDevice9 *pDevice, LPCSTR pSrcFile,
                                                IDirect3DVolumeTexture9 **ppVolumeTexture);
HRESULT WINAPI D3DXCreateVolumeTextureFromFileW(IDirect3DDevice9 *pDevice, LPCWSTR pSrcFile,
                                                IDirect3DVolumeTexture9 **ppVolumeTexture);
HRESULT WINAPI D3DXCreateVolumeTextureFromFileExA(IDirect3DDevice9 *pDevice, LPCSTR pSrcFile, UINT Width,
                                                  UINT Height, UINT Depth, UINT MipLevels, DWORD Usage,
                                                  D3DFORMAT Format, D3DPOOL Pool, DWORD Filter, DWORD MipFilter,
                                                  D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                                  PALETTEENTRY *pPalette, IDirect3DVolumeTexture9 **ppVolumeTexture);
HRESULT WINAPI D3DXCreateVolumeTextureFromFileExW(IDirect3DDevice9 *pDevice, LPCWSTR pSrcFile, UINT Width,
                                                  UINT Height, UINT Depth, UINT MipLevels, DWORD Usage,
                                                  D3DFORMAT Format, D3DPOOL Pool, DWORD Filter, DWORD MipFilter,
                                                  D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                                  PALETTEENTRY *pPalette, IDirect3DVolumeTexture9 **ppVolumeTexture);
HRESULT WINAPI D3DXCreateVolumeTextureFromFileInMemory(IDirect3DDevice9 *pDevice, LPCVOID pSrcData,
                                                       UINT SrcDataSize, IDirect3DVolumeTexture9 **ppVolumeTexture);
HRESULT WINAPI D3DXCreateVolumeTextureFromFileInMemoryEx(IDirect3DDevice9 *pDevice, LPCVOID pSrcData,
                                                         UINT SrcDataSize, UINT Width, UINT Height, UINT Depth,
                                                         UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                         DWORD Filter, DWORD MipFilter, D3DCOLOR ColorKey,
                                                         D3DXIMAGE_INFO *pSrcInfo, PALETTEENTRY *pPalette,
                                                         IDirect3DVolumeTexture9 **ppVolumeTexture);
HRESULT WINAPI D3DXSaveVolumeToFileA(LPCSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat, IDirect3DVolume9 *pSrcVolume,
                                     const PALETTEENTRY *pSrcPalette, const D3DBOX *pSrcBox);
HRESULT WINAPI D3DXSaveVolumeToFileW(LPCWSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat, IDirect3DVolume9 *pSrcVolume,
                                     const PALETTEENTRY *pSrcPalette, const D3DBOX *pSrcBox);

/* Rebuilds the levels after SrcLevel (D3DX_DEFAULT: 0) from it by MipFilter (D3DX_DEFAULT:
   BOX), for 2D, cube and volume textures. */
HRESULT WINAPI D3DXFilterTexture(IDirect3DBaseTexture9 *pBaseTexture, const PALETTEENTRY *pPalette, UINT SrcLevel,
                                 DWORD MipFilter);
#define D3DXFilterCubeTexture D3DXFilterTexture
#define D3DXFilterVolumeTexture D3DXFilterTexture
}

#ifdef UNICODE
#define D3DXGetImageInfoFromFile D3DXGetImageInfoFromFileW
#define D3DXLoadSurfaceFromFile D3DXLoadSurfaceFromFileW
#define D3DXSaveSurfaceToFile D3DXSaveSurfaceToFileW
#define D3DXSaveTextureToFile D3DXSaveTextureToFileW
#define D3DXCreateTextureFromFile D3DXCreateTextureFromFileW
#define D3DXCreateTextureFromFileEx D3DXCreateTextureFromFileExW
#define D3DXCreateCubeTextureFromFile D3DXCreateCubeTextureFromFileW
#define D3DXCreateCubeTextureFromFileEx D3DXCreateCubeTextureFromFileExW
#define D3DXLoadVolumeFromFile D3DXLoadVolumeFromFileW
#define D3DXCreateVolumeTextureFromFile D3DXCreateVolumeTextureFromFileW
#define D3DXCreateVolumeTextureFromFileEx D3DXCreateVolumeTextureFromFileExW
#define D3DXSaveVolumeToFile D3DXSaveVolumeToFileW
#else
#define D3DXGetImageInfoFromFile D3DXGetImageInfoFromFileA
#define D3DXLoadSurfaceFromFile D3DXLoadSurfaceFromFileA
#define D3DXSaveSurfaceToFile D3DXSaveSurfaceToFileA
#define D3DXSaveTextureToFile D3DXSaveTextureToFileA
#define D3DXCreateTextureFromFile D3DXCreateTextureFromFileA
#define D3DXCreateTextureFromFileEx D3DXCreateTextureFromFileExA
#define D3DXCreateCubeTextureFromFile D3DXCreateCubeTextureFromFileA
#define D3DXCreateCubeTextureFromFileEx D3DXCreateCubeTextureFromFileExA
#define D3DXLoadVolumeFromFile D3DXLoadVolumeFromFileA
#define D3DXCreateVolumeTextureFromFile D3DXCreateVolumeTextureFromFileA
#define D3DXCreateVolumeTextureFromFileEx D3DXCreateVolumeTextureFromFileExA
#define D3DXSaveVolumeToFile D3DXSaveVolumeToFileA
#endif

#endif /* D3D9EMU_D3DX9TEX_H */
