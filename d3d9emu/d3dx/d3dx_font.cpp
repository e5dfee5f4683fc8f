// ID3DXFont: text as D3DX draws it, through a sprite, from glyphs of a text::FontFace
// (FreeType, the face fontconfig matches, sized as GDI sizes it) placed in texture atlases
// (white, the coverage in alpha, modulated by the text's colour), laid out as GDI's DrawText.
#include "d3dx/com_ref.h"
#include "text/font_face.h"
#include "text/text_layout.h"

#include <d3dx9.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace d3d9emu::d3dx {

namespace txt = d3d9emu::text;

namespace {

const UINT kAtlasSize = 256;

struct Glyph {
    int atlas = -1;    // -1: nothing to draw (a space)
    RECT box = {};     // in the atlas
    int left = 0;      // from the pen to the box
    int top = 0;       // from the baseline up to the box's top
    int advance = 0;
};

struct Atlas {
    IDirect3DTexture9 *texture = nullptr;
    UINT shelfX = 0, shelfY = 0, shelfHeight = 0, size = 0;
};

class Font final : public ComRef<ID3DXFont> {
public:
    Font(IDirect3DDevice9 *device, const D3DXFONT_DESCW &desc) : ComRef(IID_ID3DXFont), device_(device), desc_(desc)
    {
        device_->AddRef();
    }
    ~Font() override
    {
        for (Atlas &a : atlases_)
            if (a.texture) a.texture->Release();
        device_->Release();
    }
    HRESULT open();

    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override { return handOutDevice(device_, device); }
    HRESULT STDMETHODCALLTYPE GetDescA(D3DXFONT_DESCA *desc) override
    {
        if (!desc) return D3DERR_INVALIDCALL;
        std::memcpy(desc, &desc_, offsetof(D3DXFONT_DESCA, FaceName));
        for (int i = 0; i < LF_FACESIZE; ++i) desc->FaceName[i] = desc_.FaceName[i] < 0x80 ? char(desc_.FaceName[i]) : '?';
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE GetDescW(D3DXFONT_DESCW *desc) override
    {
        if (!desc) return D3DERR_INVALIDCALL;
        *desc = desc_;
        return D3D_OK;
    }
    BOOL STDMETHODCALLTYPE GetTextMetricsA(TEXTMETRICA *m) override { return fillMetrics(m); }
    BOOL STDMETHODCALLTYPE GetTextMetricsW(TEXTMETRICW *m) override { return fillMetrics(m); }
    HDC STDMETHODCALLTYPE GetDC() override { return nullptr; }
    HRESULT STDMETHODCALLTYPE GetGlyphData(UINT glyph, IDirect3DTexture9 **texture, RECT *blackBox,
                                           POINT *cellInc) override
    {
        const Glyph *g = glyphAt(glyph);
        if (!g) return D3DERR_INVALIDCALL;
        if (texture) {
            *texture = g->atlas >= 0 ? atlases_[size_t(g->atlas)].texture : nullptr;
            if (*texture) (*texture)->AddRef();
        }
        if (blackBox) *blackBox = g->box;
        if (cellInc) {
            cellInc->x = g->left;
            cellInc->y = face_->ascent - g->top;
        }
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE PreloadCharacters(UINT first, UINT last) override
    {
        for (UINT c = first; c <= last && c <= 0x10FFFF; ++c)
            if (!glyphAt(face_->glyphIndex(c))) return E_OUTOFMEMORY;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE PreloadGlyphs(UINT first, UINT last) override
    {
        for (UINT g = first; g <= last && g < face_->glyphCount(); ++g)
            if (!glyphAt(g)) return E_OUTOFMEMORY;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE PreloadTextA(LPCSTR text, INT count) override { return preload(txt::decodeText(text, count)); }
    HRESULT STDMETHODCALLTYPE PreloadTextW(LPCWSTR text, INT count) override { return preload(txt::decodeText(text, count)); }
    INT STDMETHODCALLTYPE DrawTextA(LPD3DXSPRITE sprite, LPCSTR text, INT count, LPRECT rect, DWORD format,
                                    D3DCOLOR color) override
    {
        return text ? drawText(sprite, txt::decodeText(text, count), rect, format, color) : 0;
    }
    INT STDMETHODCALLTYPE DrawTextW(LPD3DXSPRITE sprite, LPCWSTR text, INT count, LPRECT rect, DWORD format,
                                    D3DCOLOR color) override
    {
        return text ? drawText(sprite, txt::decodeText(text, count), rect, format, color) : 0;
    }
    // The glyphs live in managed textures, which a reset keeps.
    HRESULT STDMETHODCALLTYPE OnLostDevice() override { return D3D_OK; }
    HRESULT STDMETHODCALLTYPE OnResetDevice() override { return D3D_OK; }

private:
    template <class TM>
    BOOL fillMetrics(TM *m)
    {
        if (!m) return FALSE;
        txt::fillTextMetrics(*face_, LONG(desc_.Weight ? desc_.Weight : FW_NORMAL), desc_.Italic != FALSE, desc_.CharSet, *m);
        return TRUE;
    }

    HRESULT preload(const std::u32string &text)
    {
        for (char32_t c : text)
            if (!glyphAt(face_->glyphIndex(c))) return E_OUTOFMEMORY;
        return D3D_OK;
    }
    const Glyph *glyphAt(UINT index);
    bool place(const txt::GlyphImage &image, Glyph &g);
    INT drawText(LPD3DXSPRITE sprite, const std::u32string &text, LPRECT rect, DWORD format, D3DCOLOR color);

    IDirect3DDevice9 *device_;
    D3DXFONT_DESCW desc_;
    std::unique_ptr<txt::FontFace> face_;
    std::map<UINT, Glyph> glyphs_;
    std::vector<Atlas> atlases_;
};

HRESULT Font::open()
{
    face_ = txt::FontFace::open(txt::FaceRequest::of(desc_.FaceName, LF_FACESIZE, desc_.Height, int(desc_.Width),
                                                     desc_.Weight, desc_.Italic != FALSE, desc_.Quality),
                                "D3DXCreateFont");
    return face_ ? D3D_OK : D3DXERR_INVALIDDATA;
}

// A glyph's box in an atlas with a texel of space round it; a new atlas when this one is full.
bool Font::place(const txt::GlyphImage &image, Glyph &g)
{
    const UINT w = image.width, h = image.rows;
    if (atlases_.empty() || atlases_.back().shelfY + std::max(atlases_.back().shelfHeight, h + 1) > atlases_.back().size ||
        (atlases_.back().shelfX + w + 1 > atlases_.back().size &&
         atlases_.back().shelfY + atlases_.back().shelfHeight + h + 1 > atlases_.back().size)) {
        Atlas a;
        a.size = kAtlasSize;
        while (a.size < w + 2 || a.size < h + 2) a.size *= 2;
        if (FAILED(device_->CreateTexture(a.size, a.size, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &a.texture, nullptr)))
            return false;
        D3DLOCKED_RECT lr;
        if (SUCCEEDED(a.texture->LockRect(0, &lr, nullptr, 0))) {
            for (UINT y = 0; y < a.size; ++y) std::memset(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch, 0, a.size * 4);
            a.texture->UnlockRect(0);
        }
        a.shelfX = a.shelfY = 1;
        atlases_.push_back(a);
    }
    Atlas &a = atlases_.back();
    if (a.shelfX + w + 1 > a.size) { // the next shelf
        a.shelfY += a.shelfHeight + 1;
        a.shelfX = 1;
        a.shelfHeight = 0;
    }
    RECT box = {LONG(a.shelfX), LONG(a.shelfY), LONG(a.shelfX + w), LONG(a.shelfY + h)};
    D3DLOCKED_RECT lr;
    if (FAILED(a.texture->LockRect(0, &lr, &box, 0))) return false;
    for (UINT y = 0; y < h; ++y) {
        DWORD *row = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch);
        const uint8_t *src = image.coverage + ptrdiff_t(y) * image.pitch;
        for (UINT x = 0; x < w; ++x) row[x] = (DWORD(src[x]) << 24) | 0x00FFFFFFu; // white, the coverage in alpha
    }
    a.texture->UnlockRect(0);
    g.atlas = int(atlases_.size() - 1);
    g.box = box;
    a.shelfX += w + 1;
    a.shelfHeight = std::max(a.shelfHeight, h);
    return true;
}

const Glyph *Font::glyphAt(UINT index)
{
    auto found = glyphs_.find(index);
    if (found != glyphs_.end()) return &found->second;
    txt::GlyphImage image;
    if (!face_->render(index, image)) return nullptr;
    Glyph g;
    g.left = image.left;
    g.top = image.top;
    g.advance = image.advance;
    if (image.width && image.rows && !place(image, g)) return nullptr;
    return &glyphs_.emplace(index, g).first->second;
}

INT Font::drawText(LPD3DXSPRITE sprite, const std::u32string &text, LPRECT rect, DWORD format, D3DCOLOR color)
{
    if (text.empty() || ((format & DT_CALCRECT) && !rect)) return 0;
    const RECT area = rect ? *rect : RECT{0, 0, 0, 0};
    if (!rect) format |= DT_NOCLIP;
    const txt::TextLayout layout = txt::layoutText(*face_, text, area, format);
    if (format & DT_CALCRECT) {
        rect->right = rect->left + layout.width;
        rect->bottom = rect->top + layout.height;
        return layout.height;
    }
    ID3DXSprite *drawWith = sprite;
    if (!drawWith) {
        if (FAILED(D3DXCreateSprite(device_, &drawWith))) return 0;
        drawWith->Begin(D3DXSPRITE_ALPHABLEND | D3DXSPRITE_SORT_TEXTURE);
    }
    for (const txt::PlacedGlyph &placed : layout.glyphs) {
        const Glyph *g = glyphAt(placed.index);
        if (!g || g->atlas < 0) continue;
        RECT src = g->box;
        LONG left = placed.x + g->left, top = placed.y + face_->ascent - g->top;
        if (!(format & DT_NOCLIP)) { // cut to the rectangle, texel for pixel
            const LONG cutLeft = std::max<LONG>(0, area.left - left), cutTop = std::max<LONG>(0, area.top - top);
            const LONG cutRight = std::max<LONG>(0, left + (src.right - src.left) - area.right);
            const LONG cutBottom = std::max<LONG>(0, top + (src.bottom - src.top) - area.bottom);
            src.left += cutLeft;
            src.top += cutTop;
            src.right -= cutRight;
            src.bottom -= cutBottom;
            left += cutLeft;
            top += cutTop;
        }
        if (src.right > src.left && src.bottom > src.top) {
            const D3DXVECTOR3 at(float(left), float(top), 0.0f);
            drawWith->Draw(atlases_[size_t(g->atlas)].texture, &src, nullptr, &at, color);
        }
    }
    if (!sprite) {
        drawWith->End();
        drawWith->Release();
    }
    return (format & (DT_VCENTER | DT_BOTTOM)) ? layout.end : layout.height;
}

template <class Desc>
HRESULT createFont(IDirect3DDevice9 *device, const D3DXFONT_DESCW &desc, LPD3DXFONT *font)
{
    if (!device || !font) return D3DERR_INVALIDCALL;
    *font = nullptr;
    Font *f = new (std::nothrow) Font(device, desc);
    if (!f) return E_OUTOFMEMORY;
    const HRESULT hr = f->open();
    if (FAILED(hr)) {
        f->Release();
        return hr;
    }
    *font = f;
    return D3D_OK;
}

D3DXFONT_DESCW describe(INT height, UINT width, UINT weight, UINT mipLevels, BOOL italic, DWORD charSet,
                        DWORD precision, DWORD quality, DWORD pitchAndFamily)
{
    D3DXFONT_DESCW d = {};
    d.Height = height;
    d.Width = width;
    d.Weight = weight;
    d.MipLevels = mipLevels;
    d.Italic = italic;
    d.CharSet = BYTE(charSet);
    d.OutputPrecision = BYTE(precision);
    d.Quality = BYTE(quality);
    d.PitchAndFamily = BYTE(pitchAndFamily);
    return d;
}

} // namespace

} // namespace d3d9emu::d3dx

extern "C" {

const GUID IID_ID3DXFont = {0xd79dbb70, 0x5f21, 0x4d36, {0xbb, 0xc2, 0xff, 0x52, 0x5c, 0x21, 0x3c, 0xdc}};

HRESULT WINAPI D3DXCreateFontIndirectW(IDirect3DDevice9 *device, const D3DXFONT_DESCW *desc, LPD3DXFONT *font)
{
    if (!desc) return D3DERR_INVALIDCALL;
    return d3d9emu::d3dx::createFont<D3DXFONT_DESCW>(device, *desc, font);
}

HRESULT WINAPI D3DXCreateFontIndirectA(IDirect3DDevice9 *device, const D3DXFONT_DESCA *desc, LPD3DXFONT *font)
{
    if (!desc) return D3DERR_INVALIDCALL;
    D3DXFONT_DESCW w = {};
    std::memcpy(&w, desc, offsetof(D3DXFONT_DESCA, FaceName));
    for (int i = 0; i < LF_FACESIZE; ++i) w.FaceName[i] = WCHAR(static_cast<unsigned char>(desc->FaceName[i]));
    w.FaceName[LF_FACESIZE - 1] = 0;
    return D3DXCreateFontIndirectW(device, &w, font);
}

HRESULT WINAPI D3DXCreateFontW(IDirect3DDevice9 *device, INT height, UINT width, UINT weight, UINT mipLevels,
                               BOOL italic, DWORD charSet, DWORD precision, DWORD quality, DWORD pitchAndFamily,
                               LPCWSTR face, LPD3DXFONT *font)
{
    D3DXFONT_DESCW d = d3d9emu::d3dx::describe(height, width, weight, mipLevels, italic, charSet, precision, quality,
                                               pitchAndFamily);
    for (int i = 0; face && i < LF_FACESIZE - 1 && face[i]; ++i) d.FaceName[i] = face[i];
    return D3DXCreateFontIndirectW(device, &d, font);
}

HRESULT WINAPI D3DXCreateFontA(IDirect3DDevice9 *device, INT height, UINT width, UINT weight, UINT mipLevels,
                               BOOL italic, DWORD charSet, DWORD precision, DWORD quality, DWORD pitchAndFamily,
                               LPCSTR face, LPD3DXFONT *font)
{
    D3DXFONT_DESCW d = d3d9emu::d3dx::describe(height, width, weight, mipLevels, italic, charSet, precision, quality,
                                               pitchAndFamily);
    for (int i = 0; face && i < LF_FACESIZE - 1 && face[i]; ++i) d.FaceName[i] = WCHAR(static_cast<unsigned char>(face[i]));
    return D3DXCreateFontIndirectW(device, &d, font);
}

} // extern "C"
