// The GDI side of <windows.h>: stock objects, brushes and fonts as handles, device contexts
// that answer what font-sizing code asks (96 dots per inch), and drawing calls that cannot
// draw here, which fail and say so once.
#include "win32/message_queue.h"

#include <map>
#include <memory>
#include <set>

using d3d9emu::win32::MessageQueue;
using d3d9emu::win32::unsupportedOnce;

namespace {

struct GdiObject {
    int kind; // OBJ_BRUSH, OBJ_FONT, ...
    COLORREF color;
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
    GdiObject *object = new GdiObject{kind, color};
    created().insert(object);
    return object;
}

// One device context per window (and one for the screen): GetDC hands out the same handle.
struct DeviceContext {
    HWND window;
};

std::map<HWND, std::unique_ptr<DeviceContext>> &contexts()
{
    static std::map<HWND, std::unique_ptr<DeviceContext>> dcs;
    return dcs;
}

DeviceContext *findDc(HDC dc)
{
    for (auto &c : contexts())
        if (reinterpret_cast<HDC>(c.second.get()) == dc) return c.second.get();
    return nullptr;
}

} // namespace

extern "C" {

HGDIOBJ WINAPI GetStockObject(int index) { return stockObject(index); }

HBRUSH WINAPI CreateSolidBrush(COLORREF color) { return static_cast<HBRUSH>(create(kBrush, color)); }

HFONT WINAPI CreateFontA(int, int, int, int, int, DWORD, DWORD, DWORD, DWORD, DWORD, DWORD, DWORD, DWORD, LPCSTR)
{
    return static_cast<HFONT>(create(kFont, 0));
}

HFONT WINAPI CreateFontW(int, int, int, int, int, DWORD, DWORD, DWORD, DWORD, DWORD, DWORD, DWORD, DWORD, LPCWSTR)
{
    return static_cast<HFONT>(create(kFont, 0));
}

HFONT WINAPI CreateFontIndirectA(const LOGFONTA *font) { return font ? static_cast<HFONT>(create(kFont, 0)) : nullptr; }

HFONT WINAPI CreateFontIndirectW(const LOGFONTW *font) { return font ? static_cast<HFONT>(create(kFont, 0)) : nullptr; }

// The object selected before of the same kind: here the stock one, as a new DC has.
HGDIOBJ WINAPI SelectObject(HDC dc, HGDIOBJ object)
{
    if (!findDc(dc) || !object) return nullptr;
    GdiObject *o = static_cast<GdiObject *>(object);
    if (!isStock(object) && !created().count(o)) return nullptr;
    switch (o->kind) {
    case kBrush: return stockObject(WHITE_BRUSH);
    case kPen: return stockObject(BLACK_PEN);
    case kFont: return stockObject(SYSTEM_FONT);
    default: return stockObject(DEFAULT_PALETTE);
    }
}

// Deleting a stock object does nothing and succeeds, as on Windows.
BOOL WINAPI DeleteObject(HGDIOBJ object)
{
    if (isStock(object)) return TRUE;
    GdiObject *o = static_cast<GdiObject *>(object);
    if (!created().erase(o)) return FALSE;
    delete o;
    return TRUE;
}

HDC WINAPI GetDC(HWND hwnd)
{
    if (hwnd && !MessageQueue::instance().find(hwnd)) return nullptr;
    std::unique_ptr<DeviceContext> &dc = contexts()[hwnd];
    if (!dc) dc.reset(new DeviceContext{hwnd});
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

COLORREF WINAPI SetTextColor(HDC dc, COLORREF) { return findDc(dc) ? RGB(0, 0, 0) : 0xFFFFFFFF; }

COLORREF WINAPI SetBkColor(HDC dc, COLORREF) { return findDc(dc) ? RGB(255, 255, 255) : 0xFFFFFFFF; }

int WINAPI SetBkMode(HDC dc, int mode) { return findDc(dc) && (mode == TRANSPARENT || mode == OPAQUE) ? OPAQUE : 0; }

BOOL WINAPI GetTextMetricsA(HDC, LPTEXTMETRICA)
{
    unsupportedOnce("GetTextMetrics", "GDI fonts are not rasterised here; ID3DXFont::GetTextMetrics answers for its font");
    return FALSE;
}

BOOL WINAPI GetTextMetricsW(HDC dc, LPTEXTMETRICW) { return GetTextMetricsA(dc, nullptr); }

BOOL WINAPI TextOutA(HDC, int, int, LPCSTR, int)
{
    unsupportedOnce("TextOut", "GDI cannot draw here; draw text with ID3DXFont");
    return FALSE;
}

BOOL WINAPI TextOutW(HDC dc, int x, int y, LPCWSTR, int n) { return TextOutA(dc, x, y, nullptr, n); }

int WINAPI DrawTextA(HDC, LPCSTR, int, LPRECT, UINT)
{
    unsupportedOnce("DrawText", "GDI cannot draw here; draw text with ID3DXFont");
    return 0;
}

int WINAPI DrawTextW(HDC dc, LPCWSTR, int n, LPRECT r, UINT f) { return DrawTextA(dc, nullptr, n, r, f); }

int WINAPI FillRect(HDC, const RECT *, HBRUSH)
{
    unsupportedOnce("FillRect", "GDI cannot draw here; clear with IDirect3DDevice9::Clear");
    return 0;
}

} // extern "C"
