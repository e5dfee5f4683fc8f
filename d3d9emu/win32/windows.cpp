// The Win32 window and message functions of <windows.h>, over MessageQueue.
#include "win32/message_queue.h"

#include <cstdio>

using d3d9emu::win32::MessageQueue;
using d3d9emu::win32::narrow;

namespace {

MessageQueue &queue() { return MessageQueue::instance(); }

template <class WC>
ATOM registerClass(const WC *wc, const std::string &name)
{
    if (!wc || wc->cbSize != sizeof(WC)) return 0;
    d3d9emu::win32::WindowClass cls;
    cls.proc = wc->lpfnWndProc;
    cls.instance = wc->hInstance;
    return queue().registerClass(name, cls);
}

} // namespace

extern "C" {

ATOM WINAPI RegisterClassExA(const WNDCLASSEXA *wc)
{
    return wc ? registerClass(wc, wc->lpszClassName ? wc->lpszClassName : "") : 0;
}

ATOM WINAPI RegisterClassExW(const WNDCLASSEXW *wc) { return wc ? registerClass(wc, narrow(wc->lpszClassName)) : 0; }

BOOL WINAPI UnregisterClassA(LPCSTR name, HINSTANCE) { return name && queue().unregisterClass(name); }

BOOL WINAPI UnregisterClassW(LPCWSTR name, HINSTANCE) { return name && queue().unregisterClass(narrow(name)); }

HWND WINAPI CreateWindowExA(DWORD, LPCSTR className, LPCSTR windowName, DWORD style, int x, int y, int width,
                            int height, HWND, HMENU, HINSTANCE, LPVOID param)
{
    if (!className) return nullptr;
    return queue().createWindow(className, windowName ? windowName : "", x, y, width, height, style, param);
}

HWND WINAPI CreateWindowExW(DWORD, LPCWSTR className, LPCWSTR windowName, DWORD style, int x, int y, int width,
                            int height, HWND, HMENU, HINSTANCE, LPVOID param)
{
    if (!className) return nullptr;
    return queue().createWindow(narrow(className), narrow(windowName), x, y, width, height, style, param);
}

BOOL WINAPI ShowWindow(HWND hwnd, int cmdShow)
{
    d3d9emu::win32::Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    const BOOL wasVisible = w->visible;
    if (cmdShow == SW_HIDE) {
        SDL_HideWindow(w->sdl);
        w->visible = false;
    } else {
        SDL_ShowWindow(w->sdl);
        w->visible = true;
        w->invalid = true; // a newly shown window needs painting
    }
    return wasVisible;
}

BOOL WINAPI UpdateWindow(HWND hwnd)
{
    d3d9emu::win32::Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    if (w->invalid) queue().send(hwnd, WM_PAINT, 0, 0); // sent at once, not queued
    return TRUE;
}

BOOL WINAPI DestroyWindow(HWND hwnd) { return queue().destroyWindow(hwnd); }

BOOL WINAPI IsWindow(HWND hwnd) { return queue().find(hwnd) != nullptr; }

BOOL WINAPI GetClientRect(HWND hwnd, LPRECT rect)
{
    d3d9emu::win32::Window *w = queue().find(hwnd);
    if (!w || !rect) return FALSE;
    int width = 0, height = 0;
    SDL_GetWindowSize(w->sdl, &width, &height);
    *rect = RECT{0, 0, width, height};
    return TRUE;
}

BOOL WINAPI GetMessageA(LPMSG msg, HWND hwnd, UINT, UINT)
{
    if (!msg) return -1;
    queue().next(*msg, hwnd, true, true);
    return msg->message != WM_QUIT;
}

BOOL WINAPI GetMessageW(LPMSG msg, HWND hwnd, UINT a, UINT b) { return GetMessageA(msg, hwnd, a, b); }

BOOL WINAPI PeekMessageA(LPMSG msg, HWND hwnd, UINT, UINT, UINT removeMsg)
{
    if (!msg) return FALSE;
    return queue().next(*msg, hwnd, (removeMsg & PM_REMOVE) != 0, false);
}

BOOL WINAPI PeekMessageW(LPMSG msg, HWND hwnd, UINT a, UINT b, UINT r) { return PeekMessageA(msg, hwnd, a, b, r); }

BOOL WINAPI TranslateMessage(const MSG *msg)
{
    // A key that produces a character also posts WM_CHAR (Escape is character 27).
    if (!msg || msg->message != WM_KEYDOWN) return FALSE;
    const WPARAM vk = msg->wParam;
    WPARAM ch = 0;
    if (vk == VK_ESCAPE || vk == VK_RETURN || vk == VK_SPACE || vk == VK_BACK || vk == VK_TAB) ch = vk;
    else if (vk >= 'A' && vk <= 'Z') ch = vk - 'A' + 'a';
    else if (vk >= '0' && vk <= '9') ch = vk;
    if (!ch) return FALSE;
    queue().post(msg->hwnd, WM_CHAR, ch, msg->lParam);
    return TRUE;
}

LRESULT WINAPI DispatchMessageA(const MSG *msg)
{
    if (!msg || !msg->hwnd) return 0;
    return queue().send(msg->hwnd, msg->message, msg->wParam, msg->lParam);
}

LRESULT WINAPI DispatchMessageW(const MSG *msg) { return DispatchMessageA(msg); }

BOOL WINAPI PostMessageA(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam)
{
    if (hwnd && !queue().find(hwnd)) return FALSE;
    queue().post(hwnd, message, wParam, lParam);
    return TRUE;
}

BOOL WINAPI PostMessageW(HWND hwnd, UINT m, WPARAM w, LPARAM l) { return PostMessageA(hwnd, m, w, l); }

LRESULT WINAPI SendMessageA(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam)
{
    return queue().send(hwnd, message, wParam, lParam);
}

LRESULT WINAPI SendMessageW(HWND hwnd, UINT m, WPARAM w, LPARAM l) { return SendMessageA(hwnd, m, w, l); }

LRESULT WINAPI DefWindowProcA(HWND hwnd, UINT message, WPARAM, LPARAM)
{
    switch (message) {
    case WM_CLOSE: DestroyWindow(hwnd); return 0; // closing a window destroys it
    case WM_PAINT: ValidateRect(hwnd, nullptr); return 0;
    default: return 0;
    }
}

LRESULT WINAPI DefWindowProcW(HWND hwnd, UINT m, WPARAM w, LPARAM l) { return DefWindowProcA(hwnd, m, w, l); }

void WINAPI PostQuitMessage(int exitCode) { queue().postQuit(exitCode); }

BOOL WINAPI ValidateRect(HWND hwnd, const RECT *)
{
    d3d9emu::win32::Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    w->invalid = false;
    return TRUE;
}

BOOL WINAPI InvalidateRect(HWND hwnd, const RECT *, BOOL)
{
    d3d9emu::win32::Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    w->invalid = true;
    return TRUE;
}

} // extern "C"
