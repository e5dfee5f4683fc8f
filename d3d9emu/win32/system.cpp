// The rest of Win32 the tutorials use: module handles, message boxes, cursors and icons,
// tick counters and Sleep.
#include "util/environment.h"
#include "win32/message_queue.h"

#include <chrono>
#include <cstdio>
#include <thread>

using d3d9emu::win32::narrow;

namespace {
const auto kStart = std::chrono::steady_clock::now();
HINSTANCE__ gModule;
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
        Uint32 flags = (type & 0xF0) == MB_ICONERROR ? SDL_MESSAGEBOX_ERROR
                       : (type & 0xF0) == MB_ICONWARNING ? SDL_MESSAGEBOX_WARNING
                                                         : SDL_MESSAGEBOX_INFORMATION;
        if (SDL_ShowSimpleMessageBox(flags, c, t, nullptr) == 0) return IDOK;
    }
    std::fprintf(stderr, "%s: %s\n", c, t);
    return IDOK;
}

int WINAPI MessageBoxW(HWND hwnd, LPCWSTR text, LPCWSTR caption, UINT type)
{
    return MessageBoxA(hwnd, narrow(text).c_str(), narrow(caption).c_str(), type);
}

HCURSOR WINAPI LoadCursorA(HINSTANCE, LPCSTR) { return nullptr; }

HICON WINAPI LoadIconA(HINSTANCE, LPCSTR) { return nullptr; }

DWORD WINAPI GetTickCount(void)
{
    return DWORD(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - kStart).count());
}

BOOL WINAPI QueryPerformanceCounter(LARGE_INTEGER *count)
{
    if (!count) return FALSE;
    count->QuadPart = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - kStart).count();
    return TRUE;
}

BOOL WINAPI QueryPerformanceFrequency(LARGE_INTEGER *frequency)
{
    if (!frequency) return FALSE;
    frequency->QuadPart = 1000000000; // the counter counts nanoseconds
    return TRUE;
}

void WINAPI Sleep(DWORD milliseconds) { std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds)); }

} // extern "C"
