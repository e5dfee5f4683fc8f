// ID3DXFont: text as D3DX draws it, through a sprite, from glyphs rasterised by FreeType into
// texture atlases (white, the coverage in alpha, modulated by the text's colour). The face is
// the installed font fontconfig matches to the face name, weight and italic; sizes follow
// GDI's LOGFONT (a negative height is the em, a positive one the cell of ascent plus descent,
// both from the font's OS/2 table as Windows takes them). Layout follows GDI's DrawText for
// the DT_ flags D3DX honours.
#include "d3dx/com_ref.h"

#include <d3dx9.h>

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_TABLES_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <new>
#include <string>
#include <vector>

namespace d3d9emu::d3dx {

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

std::string narrowFace(const WCHAR *w)
{
    std::string out;
    for (; w && *w; ++w) out += *w < 0x80 ? char(*w) : '?';
    return out;
}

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
        if (face_) FT_Done_Face(face_);
        if (library_) FT_Done_FreeType(library_);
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
    BOOL STDMETHODCALLTYPE GetTextMetricsA(TEXTMETRICA *m) override
    {
        if (!m) return FALSE;
        fillMetrics(*m);
        m->tmFirstChar = 32;
        m->tmLastChar = 255;
        m->tmDefaultChar = 31;
        m->tmBreakChar = 32;
        return TRUE;
    }
    BOOL STDMETHODCALLTYPE GetTextMetricsW(TEXTMETRICW *m) override
    {
        if (!m) return FALSE;
        fillMetrics(*m);
        m->tmFirstChar = 32;
        m->tmLastChar = 0xFFFC;
        m->tmDefaultChar = 31;
        m->tmBreakChar = 32;
        return TRUE;
    }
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
            cellInc->y = ascent_ - g->top;
        }
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE PreloadCharacters(UINT first, UINT last) override
    {
        for (UINT c = first; c <= last && c <= 0x10FFFF; ++c)
            if (!glyphAt(FT_Get_Char_Index(face_, c))) return E_OUTOFMEMORY;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE PreloadGlyphs(UINT first, UINT last) override
    {
        for (UINT g = first; g <= last && g < UINT(face_->num_glyphs); ++g)
            if (!glyphAt(g)) return E_OUTOFMEMORY;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE PreloadTextA(LPCSTR text, INT count) override { return preload(decode(text, count)); }
    HRESULT STDMETHODCALLTYPE PreloadTextW(LPCWSTR text, INT count) override { return preload(decode(text, count)); }
    INT STDMETHODCALLTYPE DrawTextA(LPD3DXSPRITE sprite, LPCSTR text, INT count, LPRECT rect, DWORD format,
                                    D3DCOLOR color) override
    {
        return text ? drawText(sprite, decode(text, count), rect, format, color) : 0;
    }
    INT STDMETHODCALLTYPE DrawTextW(LPD3DXSPRITE sprite, LPCWSTR text, INT count, LPRECT rect, DWORD format,
                                    D3DCOLOR color) override
    {
        return text ? drawText(sprite, decode(text, count), rect, format, color) : 0;
    }
    // The glyphs live in managed textures, which a reset keeps.
    HRESULT STDMETHODCALLTYPE OnLostDevice() override { return D3D_OK; }
    HRESULT STDMETHODCALLTYPE OnResetDevice() override { return D3D_OK; }

private:
    template <class TM>
    void fillMetrics(TM &m)
    {
        std::memset(&m, 0, sizeof(m));
        m.tmHeight = ascent_ + descent_;
        m.tmAscent = ascent_;
        m.tmDescent = descent_;
        m.tmInternalLeading = ascent_ + descent_ - em_;
        m.tmExternalLeading = externalLeading_;
        m.tmAveCharWidth = averageWidth_;
        m.tmMaxCharWidth = maxWidth_;
        m.tmWeight = LONG(desc_.Weight ? desc_.Weight : FW_NORMAL);
        m.tmItalic = desc_.Italic ? 255 : 0;
        m.tmPitchAndFamily = BYTE((FT_IS_FIXED_WIDTH(face_) ? 0 : TMPF_VARIABLE) | TMPF_TRUETYPE | TMPF_VECTOR);
        m.tmCharSet = desc_.CharSet;
        m.tmDigitizedAspectX = m.tmDigitizedAspectY = 96;
    }
    enum { TMPF_VARIABLE = 0x01, TMPF_VECTOR = 0x02, TMPF_TRUETYPE = 0x04 };

    // Code points; a count of -1 reads to the terminator. Narrow text is Windows-1252's
    // Latin-1 part (as the ANSI code page of Western Windows).
    static std::u32string decode(LPCSTR text, INT count)
    {
        std::u32string out;
        for (INT i = 0; text && (count < 0 ? text[i] != 0 : i < count); ++i) out += char32_t(static_cast<unsigned char>(text[i]));
        return out;
    }
    static std::u32string decode(LPCWSTR text, INT count)
    {
        std::u32string out;
        for (INT i = 0; text && (count < 0 ? text[i] != 0 : i < count); ++i) out += char32_t(text[i]);
        return out;
    }
    HRESULT preload(const std::u32string &text)
    {
        for (char32_t c : text)
            if (!glyphAt(FT_Get_Char_Index(face_, c))) return E_OUTOFMEMORY;
        return D3D_OK;
    }
    const Glyph *glyphAt(UINT index);
    bool place(const FT_Bitmap &bitmap, Glyph &g);
    int advanceOf(char32_t c)
    {
        const Glyph *g = glyphAt(FT_Get_Char_Index(face_, c));
        return g ? g->advance : 0;
    }
    INT drawText(LPD3DXSPRITE sprite, const std::u32string &text, LPRECT rect, DWORD format, D3DCOLOR color);

    IDirect3DDevice9 *device_;
    D3DXFONT_DESCW desc_;
    FT_Library library_ = nullptr;
    FT_Face face_ = nullptr;
    bool synthesizeBold_ = false, synthesizeItalic_ = false, mono_ = false;
    int em_ = 0, ascent_ = 0, descent_ = 0, externalLeading_ = 0, averageWidth_ = 0, maxWidth_ = 0;
    std::map<UINT, Glyph> glyphs_;
    std::vector<Atlas> atlases_;
};

HRESULT Font::open()
{
    // The face: fontconfig's best match for the name, weight and slant (Arial to Liberation Sans).
    // The match uses a configuration of its own, destroyed after it (about 4 ms with the font
    // caches built): fontconfig's process-wide one is only freed by FcFini, which would pull it
    // from under an application that uses fontconfig too, and left alone it is memory that
    // LeakSanitizer reports at exit with Debian 12's fontconfig.
    const std::string name = narrowFace(desc_.FaceName);
    FcConfig *config = FcInitLoadConfigAndFonts();
    FcPattern *pattern = FcPatternCreate();
    if (!name.empty()) FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8 *>(name.c_str()));
    const UINT weight = desc_.Weight ? desc_.Weight : FW_NORMAL;
    FcPatternAddInteger(pattern, FC_WEIGHT, FcWeightFromOpenType(int(weight)));
    FcPatternAddInteger(pattern, FC_SLANT, desc_.Italic ? FC_SLANT_ITALIC : FC_SLANT_ROMAN);
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    FcPattern *match = config ? FcFontMatch(config, pattern, &result) : nullptr;
    FcPatternDestroy(pattern);
    FcChar8 *file = nullptr;
    int index = 0, matchedWeight = FC_WEIGHT_REGULAR, matchedSlant = FC_SLANT_ROMAN;
    if (match) {
        FcPatternGetString(match, FC_FILE, 0, &file);
        FcPatternGetInteger(match, FC_INDEX, 0, &index);
        FcPatternGetInteger(match, FC_WEIGHT, 0, &matchedWeight);
        FcPatternGetInteger(match, FC_SLANT, 0, &matchedSlant);
    }
    const std::string path = file ? reinterpret_cast<const char *>(file) : "";
    if (match) FcPatternDestroy(match);
    if (config) FcConfigDestroy(config);
    if (path.empty() || FT_Init_FreeType(&library_) != 0 || FT_New_Face(library_, path.c_str(), index, &face_) != 0) {
        std::fprintf(stderr, "d3d9emu: D3DXCreateFont: no font for \"%s\" (install fonts-liberation2)\n", name.c_str());
        return D3DXERR_INVALIDDATA;
    }
    // What the file lacks is made, as GDI makes it: emboldened or slanted outlines.
    synthesizeBold_ = weight >= FW_SEMIBOLD && matchedWeight < FC_WEIGHT_DEMIBOLD;
    synthesizeItalic_ = desc_.Italic && matchedSlant == FC_SLANT_ROMAN;
    mono_ = desc_.Quality == NONANTIALIASED_QUALITY;

    // Sizes as GDI takes them from the OS/2 table: the cell is winAscent + winDescent.
    const TT_OS2 *os2 = static_cast<const TT_OS2 *>(FT_Get_Sfnt_Table(face_, FT_SFNT_OS2));
    const double upem = face_->units_per_EM ? face_->units_per_EM : 2048;
    const double winAscent = os2 && os2->usWinAscent ? os2->usWinAscent : face_->ascender;
    const double winDescent = os2 && os2->usWinAscent ? os2->usWinDescent : -face_->descender;
    const int height = desc_.Height ? desc_.Height : -16;
    const double em = height < 0 ? -height : height * upem / (winAscent + winDescent);
    em_ = int(std::lround(em));
    ascent_ = int(std::lround(winAscent * em / upem));
    descent_ = int(std::lround(winDescent * em / upem));
    if (height > 0) descent_ = height - ascent_; // the cell is exactly the height asked for
    const TT_HoriHeader *hhea = static_cast<const TT_HoriHeader *>(FT_Get_Sfnt_Table(face_, FT_SFNT_HHEA));
    if (hhea) {
        const double gap = hhea->Line_Gap - ((winAscent + winDescent) - (hhea->Ascender - hhea->Descender));
        externalLeading_ = std::max(0, int(std::lround(gap * em / upem)));
    }
    FT_UInt xPixels = 0;
    if (desc_.Width && os2 && os2->xAvgCharWidth) xPixels = FT_UInt(std::lround(desc_.Width * upem / os2->xAvgCharWidth));
    if (FT_Set_Pixel_Sizes(face_, xPixels, FT_UInt(std::max(1, em_))) != 0) return D3DXERR_INVALIDDATA;
    averageWidth_ = os2 && os2->xAvgCharWidth ? int(std::lround(os2->xAvgCharWidth * em / upem)) : advanceOf('x');
    if (desc_.Width) averageWidth_ = int(desc_.Width);
    maxWidth_ = int(std::lround((face_->bbox.xMax - face_->bbox.xMin) * (xPixels ? double(xPixels) : em) / upem));
    return D3D_OK;
}

// A glyph's box in an atlas with a texel of space round it; a new atlas when this one is full.
bool Font::place(const FT_Bitmap &bitmap, Glyph &g)
{
    const UINT w = bitmap.width, h = bitmap.rows;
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
        const unsigned char *src = bitmap.buffer + ptrdiff_t(y) * bitmap.pitch;
        for (UINT x = 0; x < w; ++x) {
            const unsigned coverage =
                bitmap.pixel_mode == FT_PIXEL_MODE_MONO ? ((src[x >> 3] >> (7 - (x & 7))) & 1) * 255u : src[x];
            row[x] = (coverage << 24) | 0x00FFFFFFu; // white, the coverage in alpha
        }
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
    if (index >= UINT(face_->num_glyphs)) return nullptr;
    Glyph g;
    FT_Int32 load = FT_LOAD_DEFAULT | (mono_ ? FT_LOAD_TARGET_MONO : FT_LOAD_TARGET_NORMAL);
    if (FT_Load_Glyph(face_, index, load) != 0) return nullptr;
    FT_GlyphSlot slot = face_->glyph;
    if (synthesizeBold_ && slot->format == FT_GLYPH_FORMAT_OUTLINE) FT_Outline_Embolden(&slot->outline, em_ * 2);
    if (synthesizeItalic_ && slot->format == FT_GLYPH_FORMAT_OUTLINE) {
        FT_Matrix shear = {0x10000, 0x3800, 0, 0x10000}; // about 12 degrees, as GDI slants
        FT_Outline_Transform(&slot->outline, &shear);
    }
    if (FT_Render_Glyph(slot, mono_ ? FT_RENDER_MODE_MONO : FT_RENDER_MODE_NORMAL) != 0) return nullptr;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = int((slot->advance.x + 32) >> 6) + (synthesizeBold_ ? 1 : 0);
    if (slot->bitmap.width && slot->bitmap.rows && !place(slot->bitmap, g)) return nullptr;
    return &glyphs_.emplace(index, g).first->second;
}

INT Font::drawText(LPD3DXSPRITE sprite, const std::u32string &text, LPRECT rect, DWORD format, D3DCOLOR color)
{
    if (text.empty() || ((format & DT_CALCRECT) && !rect)) return 0;
    RECT area = rect ? *rect : RECT{0, 0, 0, 0};
    if (!rect) format |= DT_NOCLIP;
    const int tab = 8 * std::max(1, averageWidth_);
    const int areaWidth = area.right - area.left;

    // Lines: broken at line feeds (not with DT_SINGLELINE) and, with DT_WORDBREAK, between
    // words that would run past the rectangle's right edge.
    struct Line {
        std::u32string text;
        int width = 0;
    };
    std::vector<Line> lines(1);
    auto widthOf = [&](const std::u32string &s) {
        int w = 0;
        for (char32_t c : s) w = c == '\t' ? ((format & DT_EXPANDTABS) ? (w / tab + 1) * tab : w) : w + advanceOf(c);
        return w;
    };
    std::u32string word;
    auto flushWord = [&]() {
        Line &line = lines.back();
        if ((format & DT_WORDBREAK) && !line.text.empty() && widthOf(line.text + word) > areaWidth) {
            while (!line.text.empty() && line.text.back() == ' ') line.text.pop_back(); // GDI drops the space
            line.width = widthOf(line.text);
            std::u32string rest = word;
            while (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
            lines.push_back(Line());
            lines.back().text = rest;
        } else {
            line.text += word;
        }
        lines.back().width = widthOf(lines.back().text);
        word.clear();
    };
    for (size_t i = 0; i < text.size(); ++i) {
        const char32_t c = text[i];
        if (c == '\r' || c == '\n') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            if (format & DT_SINGLELINE) continue;
            flushWord();
            lines.push_back(Line());
            continue;
        }
        if (c == ' ' && !word.empty() && word.back() != ' ') flushWord();
        word += c;
    }
    flushWord();

    const int lineHeight = ascent_ + descent_ + ((format & DT_EXTERNALLEADING) ? externalLeading_ : 0);
    const int total = int(lines.size()) * lineHeight;
    int widest = 0;
    for (const Line &l : lines) widest = std::max(widest, l.width);
    if (format & DT_CALCRECT) {
        rect->right = rect->left + widest;
        rect->bottom = rect->top + total;
        return total;
    }
    int y = area.top;
    if (format & DT_BOTTOM) y = area.bottom - total;
    else if (format & DT_VCENTER) y = area.top + (area.bottom - area.top - total) / 2;

    ID3DXSprite *drawWith = sprite;
    if (!drawWith) {
        if (FAILED(D3DXCreateSprite(device_, &drawWith))) return 0;
        drawWith->Begin(D3DXSPRITE_ALPHABLEND | D3DXSPRITE_SORT_TEXTURE);
    }
    for (const Line &line : lines) {
        int x = area.left;
        if (format & DT_RIGHT) x = area.right - line.width;
        else if (format & DT_CENTER) x = area.left + (areaWidth - line.width) / 2;
        int pen = 0;
        for (char32_t c : line.text) {
            if (c == '\t') {
                if (format & DT_EXPANDTABS) pen = (pen / tab + 1) * tab;
                continue;
            }
            const Glyph *g = glyphAt(FT_Get_Char_Index(face_, c));
            if (!g) continue;
            if (g->atlas >= 0) {
                RECT src = g->box;
                LONG left = x + pen + g->left, top = y + ascent_ - g->top;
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
            pen += g->advance;
        }
        y += lineHeight;
    }
    if (!sprite) {
        drawWith->End();
        drawWith->Release();
    }
    return (format & (DT_VCENTER | DT_BOTTOM)) ? (y - area.top) : total;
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
