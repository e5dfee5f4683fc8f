// The rest of Win32 that programs use: module handles, message boxes, cursors, icons and
// images, system metrics, Sleep, debug output, the last error and MulDiv. (The clocks are
// the library's, util/win32_time.cpp, beside timeGetTime.)
#include "util/environment.h"
#include "win32/message_queue.h"

#include <chrono>
#include <cstdio>
#include <thread>

using d3d9emu::win32::narrow;
using d3d9emu::win32::unsupportedOnce;

namespace {

HINSTANCE__ gModule;
thread_local DWORD gLastError = 0;

// The stock cursors and icons (IDC_*, IDI_*: 32512 to 32651) are handles of their own.
struct StockImage {
    int unused;
};
StockImage gStockImages[200];

HANDLE stockImage(LPCSTR name, const char *function)
{
    const ULONG_PTR id = reinterpret_cast<ULONG_PTR>(name);
    if (IS_INTRESOURCE(name) && id >= 32512 && id < 32512 + 200) return &gStockImages[id - 32512];
    // A resource of the program's .rc file, or a file: not here.
    unsupportedOnce(function, "only the stock cursors and icons exist here (no .rc resources); it returns NULL");
    SetLastError(ERROR_RESOURCE_NAME_NOT_FOUND);
    return nullptr;
}

} // namespace

extern "C" {

HMODULE WINAPI GetModuleHandleA(LPCSTR name) { return name ? nullptr : &gModule; }

HMODULE WINAPI GetModuleHandleW(LPCWSTR name) { return name ? nullptr : &gModule; }

int WINAPI MessageBoxA(HWND, LPCSTR text, LPCSTR caption, UINT type)
{
    const char *t = text ? text : "";
    const char *c = caption ? caption : "";
    // With a display, a real message box; without one (or if it fails), stderr.
    if (!d3d9emu::runHeadless()) {
        Uint32 flags = (type & MB_ICONMASK) == MB_ICONERROR     ? SDL_MESSAGEBOX_ERROR
                       : (type & MB_ICONMASK) == MB_ICONWARNING ? SDL_MESSAGEBOX_WARNING
                                                                : SDL_MESSAGEBOX_INFORMATION;
        if (SDL_ShowSimpleMessageBox(flags, c, t, nullptr) == 0) return IDOK;
    }
    std::fprintf(stderr, "%s: %s\n", c, t);
    return (type & 0xF) == MB_YESNO || (type & 0xF) == MB_YESNOCANCEL ? IDYES : IDOK;
}

int WINAPI MessageBoxW(HWND hwnd, LPCWSTR text, LPCWSTR caption, UINT type)
{
    return MessageBoxA(hwnd, narrow(text).c_str(), narrow(caption).c_str(), type);
}

HCURSOR WINAPI LoadCursorA(HINSTANCE, LPCSTR name) { return static_cast<HCURSOR>(stockImage(name, "LoadCursor")); }

HCURSOR WINAPI LoadCursorW(HINSTANCE i, LPCWSTR name) { return LoadCursorA(i, reinterpret_cast<LPCSTR>(name)); }

HICON WINAPI LoadIconA(HINSTANCE, LPCSTR name) { return static_cast<HICON>(stockImage(name, "LoadIcon")); }

HICON WINAPI LoadIconW(HINSTANCE i, LPCWSTR name) { return LoadIconA(i, reinterpret_cast<LPCSTR>(name)); }

HANDLE WINAPI LoadImageA(HINSTANCE, LPCSTR name, UINT type, int, int, UINT flags)
{
    if (type == IMAGE_BITMAP || (flags & LR_LOADFROMFILE)) {
        unsupportedOnce("LoadImage", "bitmaps and image files load with D3DXCreateTextureFromFile here; it returns NULL");
        SetLastError(ERROR_RESOURCE_TYPE_NOT_FOUND);
        return nullptr;
    }
    return stockImage(name, "LoadImage");
}

HANDLE WINAPI LoadImageW(HINSTANCE i, LPCWSTR name, UINT type, int cx, int cy, UINT flags)
{
    if (!IS_INTRESOURCE(name)) return LoadImageA(i, narrow(name).c_str(), type, cx, cy, flags);
    return LoadImageA(i, reinterpret_cast<LPCSTR>(name), type, cx, cy, flags);
}

int WINAPI GetSystemMetrics(int index)
{
    SDL_DisplayMode mode = {};
    const bool known = SDL_WasInit(SDL_INIT_VIDEO) && SDL_GetDesktopDisplayMode(0, &mode) == 0;
    switch (index) {
    case SM_CXSCREEN:
    case SM_CXFULLSCREEN: return known ? mode.w : 1920;
    case SM_CYSCREEN:
    case SM_CYFULLSCREEN: return known ? mode.h : 1080;
    default: return 0; // frames, borders and captions: a window here has none
    }
}

HWND WINAPI GetDesktopWindow(void)
{
    static HWND__ desktop;
    return &desktop;
}

void WINAPI Sleep(DWORD milliseconds) { std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds)); }

void WINAPI OutputDebugStringA(LPCSTR text)
{
    if (text) std::fputs(text, stderr);
}

void WINAPI OutputDebugStringW(LPCWSTR text)
{
    if (text) std::fputs(narrow(text).c_str(), stderr);
}

DWORD WINAPI GetLastError(void) { return gLastError; }

void WINAPI SetLastError(DWORD error) { gLastError = error; }

int WINAPI MulDiv(int a, int b, int c)
{
    if (c == 0) return -1;
    const long long product = (long long)a * b;
    // Half away from zero: add or take half the divisor before dividing, by the result's sign.
    const long long half = (c < 0 ? -(long long)c : c) / 2;
    const bool negative = (product < 0) != (c < 0);
    const long long result = (negative ? product - (c < 0 ? -half : half) : product + (c < 0 ? -half : half)) / c;
    return result > 2147483647LL || result < -2147483647LL ? -1 : int(result);
}

} // extern "C"
