/* D3DX's core objects: ID3DXBuffer, the block of memory D3DX hands results back in
 * (materials, adjacency, error text); ID3DXSprite, textured screen-space (or object-space)
 * quads drawn in batches; ID3DXFont, text drawn through a sprite with glyphs rasterised by
 * FreeType from the installed font that fontconfig matches to the face name. */
#ifndef D3D9EMU_D3DX9CORE_H
#define D3D9EMU_D3DX9CORE_H

#include "d3d9.h"
#include "d3dx9math.h"

extern "C" const GUID IID_ID3DXBuffer;

struct ID3DXBuffer : public IUnknown {
    virtual LPVOID STDMETHODCALLTYPE GetBufferPointer() = 0;
    virtual DWORD STDMETHODCALLTYPE GetBufferSize() = 0;
};
typedef ID3DXBuffer *LPD3DXBUFFER;

/* A buffer of NumBytes zeroed bytes; E_OUTOFMEMORY when they cannot be had. */
extern "C" HRESULT WINAPI D3DXCreateBuffer(DWORD NumBytes, LPD3DXBUFFER *ppBuffer);

/* ID3DXSprite */
#define D3DXSPRITE_DONOTSAVESTATE 0x00000001
#define D3DXSPRITE_DONOTMODIFY_RENDERSTATE 0x00000002
#define D3DXSPRITE_OBJECTSPACE 0x00000004
#define D3DXSPRITE_BILLBOARD 0x00000008
#define D3DXSPRITE_ALPHABLEND 0x00000010
#define D3DXSPRITE_SORT_TEXTURE 0x00000020
#define D3DXSPRITE_SORT_DEPTH_FRONTTOBACK 0x00000040
#define D3DXSPRITE_SORT_DEPTH_BACKTOFRONT 0x00000080
#define D3DXSPRITE_DO_NOT_ADDREF_TEXTURE 0x00000100

extern "C" const GUID IID_ID3DXSprite;

struct ID3DXSprite : public IUnknown {
    virtual HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **ppDevice) = 0;
    virtual HRESULT STDMETHODCALLTYPE GetTransform(D3DXMATRIX *pTransform) = 0;
    virtual HRESULT STDMETHODCALLTYPE SetTransform(const D3DXMATRIX *pTransform) = 0;
    virtual HRESULT STDMETHODCALLTYPE SetWorldViewRH(const D3DXMATRIX *pWorld, const D3DXMATRIX *pView) = 0;
    virtual HRESULT STDMETHODCALLTYPE SetWorldViewLH(const D3DXMATRIX *pWorld, const D3DXMATRIX *pView) = 0;
    virtual HRESULT STDMETHODCALLTYPE Begin(DWORD Flags) = 0;
    virtual HRESULT STDMETHODCALLTYPE Draw(IDirect3DTexture9 *pTexture, const RECT *pSrcRect,
                                           const D3DXVECTOR3 *pCenter, const D3DXVECTOR3 *pPosition,
                                           D3DCOLOR Color) = 0;
    virtual HRESULT STDMETHODCALLTYPE Flush() = 0;
    virtual HRESULT STDMETHODCALLTYPE End() = 0;
    virtual HRESULT STDMETHODCALLTYPE OnLostDevice() = 0;
    virtual HRESULT STDMETHODCALLTYPE OnResetDevice() = 0;
};
typedef ID3DXSprite *LPD3DXSPRITE;

extern "C" HRESULT WINAPI D3DXCreateSprite(IDirect3DDevice9 *pDevice, LPD3DXSPRITE *ppSprite);

/* ID3DXLine: line strips in screen space (Draw) or through a matrix (DrawTransform), of any
   width, with a 32-pixel stipple pattern (bit 0 first; SetPatternScale stretches it) and
   antialiased edges (a one-pixel alpha ramp each side). Begin saves every state and End puts
   it back; a Draw outside Begin and End does both. */
extern "C" const GUID IID_ID3DXLine;

struct ID3DXLine : public IUnknown {
    virtual HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **ppDevice) = 0;
    virtual HRESULT STDMETHODCALLTYPE Begin() = 0;
    virtual HRESULT STDMETHODCALLTYPE Draw(const D3DXVECTOR2 *pVertexList, DWORD dwVertexListCount,
                                           D3DCOLOR Color) = 0;
    virtual HRESULT STDMETHODCALLTYPE DrawTransform(const D3DXVECTOR3 *pVertexList, DWORD dwVertexListCount,
                                                    const D3DXMATRIX *pTransform, D3DCOLOR Color) = 0;
    virtual HRESULT STDMETHODCALLTYPE SetPattern(DWORD dwPattern) = 0;
    virtual DWORD STDMETHODCALLTYPE GetPattern() = 0;
    virtual HRESULT STDMETHODCALLTYPE SetPatternScale(FLOAT fPatternScale) = 0;
    virtual FLOAT STDMETHODCALLTYPE GetPatternScale() = 0;
    virtual HRESULT STDMETHODCALLTYPE SetWidth(FLOAT fWidth) = 0;
    virtual FLOAT STDMETHODCALLTYPE GetWidth() = 0;
    virtual HRESULT STDMETHODCALLTYPE SetAntialias(BOOL bAntialias) = 0;
    virtual BOOL STDMETHODCALLTYPE GetAntialias() = 0;
    virtual HRESULT STDMETHODCALLTYPE SetGLLines(BOOL bGLLines) = 0;
    virtual BOOL STDMETHODCALLTYPE GetGLLines() = 0;
    virtual HRESULT STDMETHODCALLTYPE End() = 0;
    virtual HRESULT STDMETHODCALLTYPE OnLostDevice() = 0;
    virtual HRESULT STDMETHODCALLTYPE OnResetDevice() = 0;
};
typedef ID3DXLine *LPD3DXLINE;

extern "C" HRESULT WINAPI D3DXCreateLine(IDirect3DDevice9 *pDevice, LPD3DXLINE *ppLine);

/* ID3DXFont */
typedef struct _D3DXFONT_DESCA {
    INT Height;
    UINT Width;
    UINT Weight;
    UINT MipLevels;
    BOOL Italic;
    BYTE CharSet;
    BYTE OutputPrecision;
    BYTE Quality;
    BYTE PitchAndFamily;
    CHAR FaceName[LF_FACESIZE];
} D3DXFONT_DESCA, *LPD3DXFONT_DESCA;

typedef struct _D3DXFONT_DESCW {
    INT Height;
    UINT Width;
    UINT Weight;
    UINT MipLevels;
    BOOL Italic;
    BYTE CharSet;
    BYTE OutputPrecision;
    BYTE Quality;
    BYTE PitchAndFamily;
    WCHAR FaceName[LF_FACESIZE];
} D3DXFONT_DESCW, *LPD3DXFONT_DESCW;

extern "C" const GUID IID_ID3DXFont;

struct ID3DXFont : public IUnknown {
    virtual HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **ppDevice) = 0;
    virtual HRESULT STDMETHODCALLTYPE GetDescA(D3DXFONT_DESCA *pDesc) = 0;
    virtual HRESULT STDMETHODCALLTYPE GetDescW(D3DXFONT_DESCW *pDesc) = 0;
    virtual BOOL STDMETHODCALLTYPE GetTextMetricsA(TEXTMETRICA *pTextMetrics) = 0;
    virtual BOOL STDMETHODCALLTYPE GetTextMetricsW(TEXTMETRICW *pTextMetrics) = 0;
    /* There is no GDI to draw with here: NULL. */
    virtual HDC STDMETHODCALLTYPE GetDC() = 0;
    virtual HRESULT STDMETHODCALLTYPE GetGlyphData(UINT Glyph, IDirect3DTexture9 **ppTexture, RECT *pBlackBox,
                                                   POINT *pCellInc) = 0;
    virtual HRESULT STDMETHODCALLTYPE PreloadCharacters(UINT First, UINT Last) = 0;
    virtual HRESULT STDMETHODCALLTYPE PreloadGlyphs(UINT First, UINT Last) = 0;
    virtual HRESULT STDMETHODCALLTYPE PreloadTextA(LPCSTR pString, INT Count) = 0;
    virtual HRESULT STDMETHODCALLTYPE PreloadTextW(LPCWSTR pString, INT Count) = 0;
    /* The DT_ flags of GDI's DrawText; the height of the text drawn (or, with DT_VCENTER or
     * DT_BOTTOM, the offset from the rectangle's top to its bottom), 0 on failure. */
    virtual INT STDMETHODCALLTYPE DrawTextA(LPD3DXSPRITE pSprite, LPCSTR pString, INT Count, LPRECT pRect,
                                            DWORD Format, D3DCOLOR Color) = 0;
    virtual INT STDMETHODCALLTYPE DrawTextW(LPD3DXSPRITE pSprite, LPCWSTR pString, INT Count, LPRECT pRect,
                                            DWORD Format, D3DCOLOR Color) = 0;
    virtual HRESULT STDMETHODCALLTYPE OnLostDevice() = 0;
    virtual HRESULT STDMETHODCALLTYPE OnResetDevice() = 0;

    /* As the SDK's header has them for C++: the spelling UNICODE selects. */
#ifdef UNICODE
    HRESULT GetDesc(D3DXFONT_DESCW *pDesc) { return GetDescW(pDesc); }
    HRESULT PreloadText(LPCWSTR pString, INT Count) { return PreloadTextW(pString, Count); }
#else
    HRESULT GetDesc(D3DXFONT_DESCA *pDesc) { return GetDescA(pDesc); }
    HRESULT PreloadText(LPCSTR pString, INT Count) { return PreloadTextA(pString, Count); }
#endif
};
typedef ID3DXFont *LPD3DXFONT;

extern "C" {
/* Height < 0: the characters' em height in pixels; > 0: the cell height (ascent + descent),
 * as GDI's LOGFONT; 0 a default of 16. Width 0: the face's own proportions. FaceName is matched
 * by fontconfig ("Arial" to Liberation Sans and so on; Debian's fonts-liberation2). */
HRESULT WINAPI D3DXCreateFontA(IDirect3DDevice9 *pDevice, INT Height, UINT Width, UINT Weight, UINT MipLevels,
                               BOOL Italic, DWORD CharSet, DWORD OutputPrecision, DWORD Quality,
                               DWORD PitchAndFamily, LPCSTR pFaceName, LPD3DXFONT *ppFont);
HRESULT WINAPI D3DXCreateFontW(IDirect3DDevice9 *pDevice, INT Height, UINT Width, UINT Weight, UINT MipLevels,
                               BOOL Italic, DWORD CharSet, DWORD OutputPrecision, DWORD Quality,
                               DWORD PitchAndFamily, LPCWSTR pFaceName, LPD3DXFONT *ppFont);
HRESULT WINAPI D3DXCreateFontIndirectA(IDirect3DDevice9 *pDevice, const D3DXFONT_DESCA *pDesc, LPD3DXFONT *ppFont);
HRESULT WINAPI D3DXCreateFontIndirectW(IDirect3DDevice9 *pDevice, const D3DXFONT_DESCW *pDesc, LPD3DXFONT *ppFont);
}

#define D3DXFONT_DESC D3D9EMU_AW(D3DXFONT_DESC)
#define LPD3DXFONT_DESC D3D9EMU_AW(LPD3DXFONT_DESC)
#define D3DXCreateFont D3D9EMU_AW(D3DXCreateFont)
#define D3DXCreateFontIndirect D3D9EMU_AW(D3DXCreateFontIndirect)

#endif /* D3D9EMU_D3DX9CORE_H */
