// The GDI side of <windows.h>: stock objects, brushes and fonts as handles, device contexts
// that answer what font-sizing code asks (96 dots per inch, the selected font's metrics),
// and text, fills and pixels drawn into the DCs of IDirect3DSurface9::GetDC (a window's DC
// draws nothing: the call fails and says so once).
#include "api/surface_dc.h"
#include "text/font_face.h"
#include "text/text_layout.h"
#include "win32/message_queue.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include <map>
#include <memory>
#include <set>

using d3d9emu::win32::MessageQueue;
using d3d9emu::win32::unsupportedOnce;

namespace {

struct GdiObject {
    GdiObject(int k = 0, COLORREF c = 0) : kind(k), color(c) {}
    int kind; // OBJ_BRUSH, OBJ_FONT, ...
    COLORREF color;
    LOGFONTW font = {}; // fonts: what CreateFont* was given
    std::unique_ptr<d3d9emu::text::FontFace> face; // ...and the face, at its first use
    bool faceTried = false;
};

constexpr int kBrush = 2, kPen = 1, kFont = 6, kPalette = 5;

// The stock objects, one for each index GetStockObject knows; they are never deleted.
GdiObject *stockObject(int index)
{
    static GdiObject stock[DC_PEN + 1];
    static const int kinds[DC_PEN + 1] = {kBrush, kBrush, kBrush, kBrush, kBrush, kBrush, kPen, kPen, kPen, 0,
                                          kFont,  kFont,  kFont,  kFont,  kFont,  kPalette, kFont, kFont, kBrush, kPen};
    static const COLORREF colors[6] = {RGB(255, 255, 255), RGB(192, 192, 192), RGB(128, 128, 128),
                                       RGB(64, 64, 64),    RGB(0, 0, 0),       RGB(0, 0, 0)};
    if (index < 0 || index > DC_PEN || kinds[index] == 0) return nullptr;
    stock[index].kind = kinds[index];
    stock[index].color = index < 6 ? colors[index] : index == WHITE_PEN ? RGB(255, 255, 255) : 0;
    return &stock[index];
}

bool isStock(HGDIOBJ object)
{
    for (int i = 0; i <= DC_PEN; ++i)
        if (object && object == stockObject(i)) return true;
    return false;
}

std::set<GdiObject *> &created()
{
    static std::set<GdiObject *> objects;
    return objects;
}

HGDIOBJ create(int kind, COLORREF color)
{
    GdiObject *object = new GdiObject(kind, color);
    created().insert(object);
    return object;
}

// Device contexts: one per window (and one for the screen), which GetDC hands out again and
// which draw nothing; and those of IDirect3DSurface9::GetDC, which draw into the surface's
// pixels. Each has GDI's state: the selected objects, the text and background colours.
struct DeviceContext {
    HWND window = nullptr;
    d3d9emu::api::SurfaceDc *surface = nullptr; // a surface's DC, while its GetDC lasts
    uint64_t serial = 0;
    GdiObject *brush = nullptr, *pen = nullptr, *font = nullptr; // null: the stock default
    COLORREF textColor = RGB(0, 0, 0), bkColor = RGB(255, 255, 255);
    int bkMode = OPAQUE;
};

std::map<HWND, std::unique_ptr<DeviceContext>> &contexts()
{
    static std::map<HWND, std::unique_ptr<DeviceContext>> dcs;
    return dcs;
}

std::map<HDC, DeviceContext> &surfaceContexts()
{
    static std::map<HDC, DeviceContext> dcs;
    return dcs;
}

DeviceContext *findDc(HDC dc)
{
    if (!dc) return nullptr;
    for (auto &c : contexts())
        if (reinterpret_cast<HDC>(c.second.get()) == dc) return c.second.get();
    d3d9emu::api::SurfaceDc *surface = d3d9emu::api::findSurfaceDc(dc);
    if (!surface) return nullptr;
    DeviceContext &c = surfaceContexts()[dc];
    if (c.serial != surface->serial) c = DeviceContext{nullptr, surface, surface->serial}; // a new GetDC: fresh state
    return &c;
}

// --- Fonts ---------------------------------------------------------------------------------

// The font a DC draws with: the one selected, or for none (or a stock font) Windows'
// System font, a 16-pixel cell in bold.
GdiObject &fontOf(const DeviceContext &dc)
{
    static GdiObject system = [] {
        GdiObject f(kFont);
        f.font.lfHeight = 16;
        f.font.lfWeight = FW_BOLD;
        return f;
    }();
    return dc.font && created().count(dc.font) ? *dc.font : system;
}

// The face of the DC's font, opened at its first use.
d3d9emu::text::FontFace *faceOf(const DeviceContext &dc)
{
    GdiObject &o = fontOf(dc);
    if (!o.face && !o.faceTried) {
        o.faceTried = true;
        const LOGFONTW &f = o.font;
        o.face = d3d9emu::text::FontFace::open(d3d9emu::text::FaceRequest::of(f.lfFaceName, LF_FACESIZE, f.lfHeight,
                                                                               f.lfWidth, unsigned(f.lfWeight),
                                                                               f.lfItalic != 0, f.lfQuality),
                                               "GDI");
    }
    return o.face.get();
}

HGDIOBJ createFont(const LOGFONTW &logFont)
{
    HGDIOBJ object = create(kFont, 0);
    static_cast<GdiObject *>(object)->font = logFont;
    return object;
}

LOGFONTW wideLogFont(const LOGFONTA &a)
{
    LOGFONTW w;
    std::memcpy(&w, &a, offsetof(LOGFONTA, lfFaceName));
    for (int i = 0; i < LF_FACESIZE; ++i) w.lfFaceName[i] = WCHAR(static_cast<unsigned char>(a.lfFaceName[i]));
    return w;
}

LOGFONTW logFontOf(int height, int width, int weight, DWORD italic, DWORD quality, const WCHAR *face)
{
    LOGFONTW f = {};
    f.lfHeight = height;
    f.lfWidth = width;
    f.lfWeight = weight;
    f.lfItalic = BYTE(italic != 0);
    f.lfQuality = BYTE(quality);
    for (int i = 0; face && face[i] && i < LF_FACESIZE - 1; ++i) f.lfFaceName[i] = face[i];
    return f;
}

// --- Pixels of a surface DC ------------------------------------------------------------------

// The bits of a surface DC's format's red, green and blue.
struct Channels {
    int r, g, b; // bits of each; 8 for the 32-bit formats
};

Channels channelsOf(D3DFORMAT format)
{
    if (format == D3DFMT_A8R8G8B8 || format == D3DFMT_X8R8G8B8) return {8, 8, 8};
    if (format == D3DFMT_R5G6B5) return {5, 6, 5};
    if (format == D3DFMT_A4R4G4B4 || format == D3DFMT_X4R4G4B4) return {4, 4, 4};
    return {5, 5, 5}; // X1R5G5B5, A1R5G5B5
}

unsigned widen(unsigned c, int bits) { return (c * 255 + ((1u << bits) - 1) / 2) / ((1u << bits) - 1); }
unsigned narrow(unsigned c, int bits) { return (c * ((1u << bits) - 1) + 127) / 255; }

// A pixel of a surface DC as GDI sees it: a COLORREF (0x00BBGGRR), a 16-bit format's
// channels widened to 8 bits; CLR_INVALID outside the surface.
COLORREF readPixel(const d3d9emu::api::SurfaceDc &s, int x, int y)
{
    if (x < 0 || y < 0 || UINT(x) >= s.width || UINT(y) >= s.height) return CLR_INVALID;
    const uint8_t *p = s.bits + size_t(y) * s.pitch;
    const Channels c = channelsOf(s.format);
    if (c.r == 8) {
        uint32_t v;
        std::memcpy(&v, p + size_t(x) * 4, 4);
        return RGB((v >> 16) & 0xFF, (v >> 8) & 0xFF, v & 0xFF);
    }
    uint16_t v;
    std::memcpy(&v, p + size_t(x) * 2, 2);
    return RGB(widen((v >> (c.b + c.g)) & ((1u << c.r) - 1), c.r), widen((v >> c.b) & ((1u << c.g) - 1), c.g),
               widen(v & ((1u << c.b) - 1), c.b));
}

// A COLORREF into a pixel inside the surface; the alpha (and X) bits, which GDI does not
// define, are left as they were.
void writePixel(const d3d9emu::api::SurfaceDc &s, int x, int y, COLORREF color)
{
    uint8_t *p = s.bits + size_t(y) * s.pitch;
    const Channels c = channelsOf(s.format);
    if (c.r == 8) {
        uint32_t v;
        std::memcpy(&v, p + size_t(x) * 4, 4);
        v = (v & 0xFF000000u) | uint32_t(GetRValue(color)) << 16 | uint32_t(GetGValue(color)) << 8 | GetBValue(color);
        std::memcpy(p + size_t(x) * 4, &v, 4);
        return;
    }
    uint16_t v;
    std::memcpy(&v, p + size_t(x) * 2, 2);
    const unsigned keep = v & ~((1u << (c.r + c.g + c.b)) - 1);
    v = uint16_t(keep | narrow(GetRValue(color), c.r) << (c.b + c.g) | narrow(GetGValue(color), c.g) << c.b |
                 narrow(GetBValue(color), c.b));
    std::memcpy(p + size_t(x) * 2, &v, 2);
}

// `color` over a pixel by `coverage` (255: all of it), as GDI's antialiased text blends.
void blendPixel(const d3d9emu::api::SurfaceDc &s, int x, int y, COLORREF color, unsigned coverage)
{
    if (coverage == 0) return;
    const COLORREF under = readPixel(s, x, y);
    if (under == CLR_INVALID) return;
    auto mix = [&](unsigned dst, unsigned src) {
        return dst + ((int(src) - int(dst)) * int(coverage) + (int(src) >= int(dst) ? 127 : -127)) / 255;
    };
    writePixel(s, x, y, RGB(mix(GetRValue(under), GetRValue(color)), mix(GetGValue(under), GetGValue(color)),
                            mix(GetBValue(under), GetBValue(color))));
}

void fillRect(const d3d9emu::api::SurfaceDc &s, RECT r, COLORREF color)
{
    r.left = std::max<LONG>(r.left, 0);
    r.top = std::max<LONG>(r.top, 0);
    r.right = std::min<LONG>(r.right, LONG(s.width));
    r.bottom = std::min<LONG>(r.bottom, LONG(s.height));
    for (LONG y = r.top; y < r.bottom; ++y)
        for (LONG x = r.left; x < r.right; ++x) blendPixel(s, int(x), int(y), color, 255);
}

// Laid-out text into a surface DC: each glyph's cell filled with the background colour
// first when the mode is OPAQUE, then its coverage in the text colour; cut to `clip`.
void drawLayout(DeviceContext &dc, d3d9emu::text::FontFace &face, const d3d9emu::text::TextLayout &layout,
                const RECT *clip)
{
    const d3d9emu::api::SurfaceDc &s = *dc.surface;
    RECT bounds = {0, 0, LONG(s.width), LONG(s.height)};
    if (clip) IntersectRect(&bounds, &bounds, clip);
    for (const d3d9emu::text::PlacedGlyph &g : layout.glyphs) {
        if (dc.bkMode == OPAQUE) {
            RECT cell = {g.x, g.y, g.x + g.advance, g.y + face.ascent + face.descent}, inside;
            if (IntersectRect(&inside, &cell, &bounds)) fillRect(s, inside, dc.bkColor);
        }
        d3d9emu::text::GlyphImage image;
        if (!face.render(g.index, image)) continue;
        const int left = g.x + image.left, top = g.y + face.ascent - image.top;
        for (unsigned y = 0; y < image.rows; ++y)
            for (unsigned x = 0; x < image.width; ++x) {
                const int px = left + int(x), py = top + int(y);
                if (px < bounds.left || px >= bounds.right || py < bounds.top || py >= bounds.bottom) continue;
                blendPixel(s, px, py, dc.textColor, image.coverage[ptrdiff_t(y) * image.pitch + x]);
            }
    }
}

COLORREF brushColor(HBRUSH brush)
{
    // (HBRUSH)(COLOR_x + 1): the system colours of Windows' classic scheme.
    const uintptr_t index = reinterpret_cast<uintptr_t>(brush);
    if (index >= 1 && index <= 31) {
        switch (int(index) - 1) {
        case COLOR_WINDOW: return RGB(255, 255, 255);
        case COLOR_BTNFACE: return RGB(240, 240, 240);
        case COLOR_APPWORKSPACE: return RGB(171, 171, 171);
        case COLOR_BACKGROUND: return RGB(0, 0, 0);
        default: return RGB(0, 0, 0);
        }
    }
    return static_cast<GdiObject *>(static_cast<void *>(brush))->color;
}

bool isBrush(HBRUSH brush)
{
    const uintptr_t index = reinterpret_cast<uintptr_t>(brush);
    if (index >= 1 && index <= 31) return true;
    GdiObject *o = static_cast<GdiObject *>(static_cast<void *>(brush));
    return (isStock(brush) || created().count(o)) && o->kind == kBrush;
}

template <class TM>
BOOL textMetrics(HDC hdc, TM *metrics)
{
    DeviceContext *dc = findDc(hdc);
    if (!dc || !metrics) return FALSE;
    d3d9emu::text::FontFace *face = faceOf(*dc);
    if (!face) return FALSE;
    const LOGFONTW &lf = fontOf(*dc).font;
    d3d9emu::text::fillTextMetrics(*face, lf.lfWeight ? lf.lfWeight : FW_NORMAL, lf.lfItalic != 0, lf.lfCharSet, *metrics);
    return TRUE;
}

BOOL textExtent(HDC hdc, const std::u32string &text, SIZE *size)
{
    DeviceContext *dc = findDc(hdc);
    d3d9emu::text::FontFace *face = dc ? faceOf(*dc) : nullptr;
    if (!face || !size) return FALSE;
    size->cx = 0;
    for (char32_t c : text) size->cx += face->advance(c);
    size->cy = face->ascent + face->descent;
    return TRUE;
}

// DrawText, and TextOut as its single unclipped line at (x, y); `call` names the one made
// in the note a window's DC gives.
int drawText(HDC hdc, const std::u32string &text, LPRECT rect, UINT format, const char *call)
{
    DeviceContext *dc = findDc(hdc);
    if (!dc || !rect) return 0;
    d3d9emu::text::FontFace *face = faceOf(*dc);
    if (!face) return 0;
    const d3d9emu::text::TextLayout layout = d3d9emu::text::layoutText(*face, text, *rect, format);
    if (format & DT_CALCRECT) {
        rect->right = rect->left + layout.width;
        rect->bottom = rect->top + layout.height;
        return layout.height;
    }
    if (!dc->surface) {
        unsupportedOnce(call, "GDI draws only into a surface's DC here (IDirect3DSurface9::GetDC); or use ID3DXFont");
        return 0;
    }
    drawLayout(*dc, *face, layout, (format & DT_NOCLIP) ? nullptr : rect);
    return (format & (DT_VCENTER | DT_BOTTOM)) ? layout.end : layout.height;
}

BOOL textOut(HDC hdc, int x, int y, const std::u32string &text)
{
    RECT at = {x, y, x, y};
    return drawText(hdc, text, &at, DT_SINGLELINE | DT_NOCLIP, "TextOut") != 0;
}

// SetTextColor and SetBkColor: the colour set before, CLR_INVALID for no DC.
COLORREF setColor(HDC hdc, COLORREF DeviceContext::*which, COLORREF color)
{
    DeviceContext *dc = findDc(hdc);
    if (!dc) return CLR_INVALID;
    const COLORREF old = dc->*which;
    dc->*which = color & 0xFFFFFF;
    return old;
}

} // namespace

extern "C" {

HGDIOBJ WINAPI GetStockObject(int index) { return stockObject(index); }

HBRUSH WINAPI CreateSolidBrush(COLORREF color) { return static_cast<HBRUSH>(create(kBrush, color)); }

HFONT WINAPI CreateFontA(int height, int width, int, int, int weight, DWORD italic, DWORD, DWORD, DWORD, DWORD, DWORD,
                         DWORD quality, DWORD, LPCSTR face)
{
    WCHAR wide[LF_FACESIZE] = {};
    for (int i = 0; face && face[i] && i < LF_FACESIZE - 1; ++i) wide[i] = WCHAR(static_cast<unsigned char>(face[i]));
    return static_cast<HFONT>(createFont(logFontOf(height, width, weight, italic, quality, wide)));
}

HFONT WINAPI CreateFontW(int height, int width, int, int, int weight, DWORD italic, DWORD, DWORD, DWORD, DWORD, DWORD,
                         DWORD quality, DWORD, LPCWSTR face)
{
    return static_cast<HFONT>(createFont(logFontOf(height, width, weight, italic, quality, face)));
}

HFONT WINAPI CreateFontIndirectA(const LOGFONTA *font) { return font ? static_cast<HFONT>(createFont(wideLogFont(*font))) : nullptr; }

HFONT WINAPI CreateFontIndirectW(const LOGFONTW *font) { return font ? static_cast<HFONT>(createFont(*font)) : nullptr; }

// The object selected before of the same kind (the stock default at first).
HGDIOBJ WINAPI SelectObject(HDC hdc, HGDIOBJ object)
{
    DeviceContext *dc = findDc(hdc);
    if (!dc || !object) return nullptr;
    GdiObject *o = static_cast<GdiObject *>(object);
    if (!isStock(object) && !created().count(o)) return nullptr;
    GdiObject **slot = o->kind == kBrush ? &dc->brush : o->kind == kPen ? &dc->pen : o->kind == kFont ? &dc->font : nullptr;
    if (!slot) return stockObject(DEFAULT_PALETTE);
    GdiObject *old = *slot;
    *slot = o;
    if (old) return old;
    return o->kind == kBrush ? stockObject(WHITE_BRUSH) : o->kind == kPen ? stockObject(BLACK_PEN) : stockObject(SYSTEM_FONT);
}

// Deleting a stock object does nothing and succeeds, as on Windows.
BOOL WINAPI DeleteObject(HGDIOBJ object)
{
    if (isStock(object)) return TRUE;
    GdiObject *o = static_cast<GdiObject *>(object);
    if (!created().erase(o)) return FALSE;
    auto forget = [o](DeviceContext &dc) {
        for (GdiObject **slot : {&dc.brush, &dc.pen, &dc.font})
            if (*slot == o) *slot = nullptr;
    };
    for (auto &c : contexts()) forget(*c.second);
    for (auto &c : surfaceContexts()) forget(c.second);
    delete o;
    return TRUE;
}

HDC WINAPI GetDC(HWND hwnd)
{
    if (hwnd && !MessageQueue::instance().find(hwnd)) return nullptr;
    std::unique_ptr<DeviceContext> &dc = contexts()[hwnd];
    if (!dc) {
        dc.reset(new DeviceContext);
        dc->window = hwnd;
    }
    return reinterpret_cast<HDC>(dc.get());
}

int WINAPI ReleaseDC(HWND, HDC dc) { return findDc(dc) ? 1 : 0; }

int WINAPI GetDeviceCaps(HDC dc, int index)
{
    if (!findDc(dc)) return 0;
    SDL_DisplayMode mode = {};
    if (SDL_WasInit(SDL_INIT_VIDEO) == 0 || SDL_GetDesktopDisplayMode(0, &mode) != 0) {
        mode.w = 1920;
        mode.h = 1080;
        mode.refresh_rate = 60;
    }
    switch (index) {
    case LOGPIXELSX:
    case LOGPIXELSY: return 96;
    case HORZRES: return mode.w;
    case VERTRES: return mode.h;
    case HORZSIZE: return mode.w * 254 / 960; // millimetres at 96 dots per inch
    case VERTSIZE: return mode.h * 254 / 960;
    case BITSPIXEL: return 32;
    case PLANES: return 1;
    case NUMCOLORS: return -1; // more than 256 colours
    case TECHNOLOGY: return DT_RASDISPLAY;
    case VREFRESH: return mode.refresh_rate ? mode.refresh_rate : 60;
    default: return 0;
    }
}

COLORREF WINAPI SetTextColor(HDC hdc, COLORREF color) { return setColor(hdc, &DeviceContext::textColor, color); }

COLORREF WINAPI SetBkColor(HDC hdc, COLORREF color) { return setColor(hdc, &DeviceContext::bkColor, color); }

int WINAPI SetBkMode(HDC hdc, int mode)
{
    DeviceContext *dc = findDc(hdc);
    if (!dc || (mode != TRANSPARENT && mode != OPAQUE)) return 0;
    const int old = dc->bkMode;
    dc->bkMode = mode;
    return old;
}

BOOL WINAPI GetTextMetricsA(HDC dc, LPTEXTMETRICA metrics) { return textMetrics(dc, metrics); }

BOOL WINAPI GetTextMetricsW(HDC dc, LPTEXTMETRICW metrics) { return textMetrics(dc, metrics); }

BOOL WINAPI GetTextExtentPoint32A(HDC dc, LPCSTR text, int count, LPSIZE size)
{
    return count >= 0 && textExtent(dc, d3d9emu::text::decodeText(text, count), size);
}

BOOL WINAPI GetTextExtentPoint32W(HDC dc, LPCWSTR text, int count, LPSIZE size)
{
    return count >= 0 && textExtent(dc, d3d9emu::text::decodeText(text, count), size);
}

BOOL WINAPI TextOutA(HDC dc, int x, int y, LPCSTR text, int count)
{
    return text && count >= 0 && textOut(dc, x, y, d3d9emu::text::decodeText(text, count));
}

BOOL WINAPI TextOutW(HDC dc, int x, int y, LPCWSTR text, int count)
{
    return text && count >= 0 && textOut(dc, x, y, d3d9emu::text::decodeText(text, count));
}

int WINAPI DrawTextA(HDC dc, LPCSTR text, int count, LPRECT rect, UINT format)
{
    return text ? drawText(dc, d3d9emu::text::decodeText(text, count), rect, format, "DrawText") : 0;
}

int WINAPI DrawTextW(HDC dc, LPCWSTR text, int count, LPRECT rect, UINT format)
{
    return text ? drawText(dc, d3d9emu::text::decodeText(text, count), rect, format, "DrawText") : 0;
}

int WINAPI FillRect(HDC hdc, const RECT *rect, HBRUSH brush)
{
    DeviceContext *dc = findDc(hdc);
    if (!dc || !rect || !brush || !isBrush(brush)) return 0;
    if (!dc->surface) {
        unsupportedOnce("FillRect", "GDI draws only into a surface's DC here (IDirect3DSurface9::GetDC); clear with IDirect3DDevice9::Clear");
        return 0;
    }
    if (static_cast<void *>(brush) != stockObject(NULL_BRUSH)) fillRect(*dc->surface, *rect, brushColor(brush));
    return 1;
}

COLORREF WINAPI SetPixel(HDC hdc, int x, int y, COLORREF color)
{
    DeviceContext *dc = findDc(hdc);
    if (!dc || !dc->surface) return CLR_INVALID;
    if (readPixel(*dc->surface, x, y) == CLR_INVALID) return CLR_INVALID; // outside
    blendPixel(*dc->surface, x, y, color, 255);
    return readPixel(*dc->surface, x, y); // the colour the pixel holds now
}

COLORREF WINAPI GetPixel(HDC hdc, int x, int y)
{
    DeviceContext *dc = findDc(hdc);
    return dc && dc->surface ? readPixel(*dc->surface, x, y) : CLR_INVALID;
}

} // extern "C"
