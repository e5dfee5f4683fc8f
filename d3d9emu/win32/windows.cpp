// The Win32 window and message functions of <windows.h>, over MessageQueue.
#include "win32/message_queue.h"

#include <cstdio>

using d3d9emu::win32::MessageQueue;
using d3d9emu::win32::narrow;
using d3d9emu::win32::Window;

namespace {

MessageQueue &queue() { return MessageQueue::instance(); }

template <class WC>
ATOM registerClass(const WC *wc, const std::string &name)
{
    d3d9emu::win32::WindowClass cls;
    cls.proc = wc->lpfnWndProc;
    cls.instance = wc->hInstance;
    cls.background = wc->hbrBackground;
    cls.cursor = wc->hCursor;
    const ATOM atom = queue().registerClass(name, cls);
    if (!atom) SetLastError(ERROR_CLASS_ALREADY_EXISTS);
    return atom;
}

template <class CS>
CS createStruct(LPVOID param, HINSTANCE instance, HMENU menu, HWND parent, int x, int y, int w, int h, DWORD style,
                DWORD exStyle)
{
    CS cs = {};
    cs.lpCreateParams = param;
    cs.hInstance = instance;
    cs.hMenu = menu;
    cs.hwndParent = parent;
    cs.x = x;
    cs.y = y;
    cs.cx = w;
    cs.cy = h;
    cs.style = LONG(style);
    cs.dwExStyle = exStyle;
    return cs;
}

// Text that fits `max` characters, terminated; the count copied.
template <class C>
int copyText(const std::basic_string<C> &text, C *out, int max)
{
    if (!out || max <= 0) return 0;
    const int n = int(text.size()) < max - 1 ? int(text.size()) : max - 1;
    for (int i = 0; i < n; ++i) out[i] = text[size_t(i)];
    out[n] = 0;
    return n;
}

LONG_PTR windowLong(HWND hwnd, int index)
{
    Window *w = queue().find(hwnd);
    if (!w) {
        SetLastError(ERROR_INVALID_WINDOW_HANDLE);
        return 0;
    }
    switch (index) {
    case GWLP_USERDATA: return w->userData;
    case GWLP_WNDPROC: return reinterpret_cast<LONG_PTR>(w->proc);
    case GWLP_HINSTANCE: return reinterpret_cast<LONG_PTR>(w->instance);
    case GWLP_ID: return w->id;
    case GWL_STYLE: return LONG_PTR(LONG(w->style | (w->visible ? WS_VISIBLE : 0)));
    case GWL_EXSTYLE: return LONG_PTR(LONG(w->exStyle));
    default: SetLastError(ERROR_INVALID_PARAMETER); return 0;
    }
}

// The previous value, as SetWindowLongPtr returns it.
LONG_PTR setWindowLong(HWND hwnd, int index, LONG_PTR value)
{
    Window *w = queue().find(hwnd);
    if (!w) {
        SetLastError(ERROR_INVALID_WINDOW_HANDLE);
        return 0;
    }
    const LONG_PTR old = windowLong(hwnd, index);
    switch (index) {
    case GWLP_USERDATA: w->userData = value; break;
    case GWLP_WNDPROC: w->proc = reinterpret_cast<WNDPROC>(value); break;
    case GWLP_HINSTANCE: w->instance = reinterpret_cast<HINSTANCE>(value); break;
    case GWLP_ID: w->id = value; break;
    case GWL_STYLE: w->style = DWORD(value) & ~DWORD(WS_VISIBLE); break;
    case GWL_EXSTYLE: w->exStyle = DWORD(value); break;
    default: return 0;
    }
    return old;
}

} // namespace

extern "C" {

ATOM WINAPI RegisterClassA(const WNDCLASSA *wc) { return wc ? registerClass(wc, wc->lpszClassName ? wc->lpszClassName : "") : 0; }

ATOM WINAPI RegisterClassW(const WNDCLASSW *wc) { return wc ? registerClass(wc, narrow(wc->lpszClassName)) : 0; }

ATOM WINAPI RegisterClassExA(const WNDCLASSEXA *wc)
{
    if (!wc || wc->cbSize != sizeof(WNDCLASSEXA)) return 0;
    return registerClass(wc, wc->lpszClassName ? wc->lpszClassName : "");
}

ATOM WINAPI RegisterClassExW(const WNDCLASSEXW *wc)
{
    if (!wc || wc->cbSize != sizeof(WNDCLASSEXW)) return 0;
    return registerClass(wc, narrow(wc->lpszClassName));
}

BOOL WINAPI UnregisterClassA(LPCSTR name, HINSTANCE) { return name && queue().unregisterClass(name); }

BOOL WINAPI UnregisterClassW(LPCWSTR name, HINSTANCE) { return name && queue().unregisterClass(narrow(name)); }

HWND WINAPI CreateWindowExA(DWORD exStyle, LPCSTR className, LPCSTR windowName, DWORD style, int x, int y, int width,
                            int height, HWND parent, HMENU menu, HINSTANCE instance, LPVOID param)
{
    if (!className) return nullptr;
    CREATESTRUCTA cs = createStruct<CREATESTRUCTA>(param, instance, menu, parent, x, y, width, height, style, exStyle);
    cs.lpszName = windowName;
    cs.lpszClass = className;
    return queue().createWindow(className, windowName ? windowName : "", x, y, width, height, style, exStyle, &cs);
}

HWND WINAPI CreateWindowExW(DWORD exStyle, LPCWSTR className, LPCWSTR windowName, DWORD style, int x, int y,
                            int width, int height, HWND parent, HMENU menu, HINSTANCE instance, LPVOID param)
{
    if (!className) return nullptr;
    CREATESTRUCTW cs = createStruct<CREATESTRUCTW>(param, instance, menu, parent, x, y, width, height, style, exStyle);
    cs.lpszName = windowName;
    cs.lpszClass = className;
    return queue().createWindow(narrow(className), narrow(windowName), x, y, width, height, style, exStyle, &cs);
}

BOOL WINAPI ShowWindow(HWND hwnd, int cmdShow)
{
    Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    const BOOL wasVisible = w->visible;
    if (cmdShow == SW_HIDE) {
        SDL_HideWindow(w->sdl);
        w->visible = false;
    } else {
        SDL_ShowWindow(w->sdl);
        w->visible = true;
        w->invalid = true; // a newly shown window needs painting
        if (cmdShow == SW_SHOWMAXIMIZED) SDL_MaximizeWindow(w->sdl);
        if (cmdShow == SW_MINIMIZE || cmdShow == SW_SHOWMINIMIZED || cmdShow == SW_SHOWMINNOACTIVE)
            SDL_MinimizeWindow(w->sdl);
        if (cmdShow == SW_RESTORE) SDL_RestoreWindow(w->sdl);
    }
    return wasVisible;
}

BOOL WINAPI UpdateWindow(HWND hwnd)
{
    Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    if (w->invalid) queue().send(hwnd, WM_PAINT, 0, 0); // sent at once, not queued
    return TRUE;
}

BOOL WINAPI DestroyWindow(HWND hwnd) { return queue().destroyWindow(hwnd); }

BOOL WINAPI IsWindow(HWND hwnd) { return queue().find(hwnd) != nullptr; }

BOOL WINAPI IsWindowVisible(HWND hwnd)
{
    Window *w = queue().find(hwnd);
    return w && w->visible;
}

BOOL WINAPI IsIconic(HWND hwnd)
{
    Window *w = queue().find(hwnd);
    return w && (SDL_GetWindowFlags(w->sdl) & SDL_WINDOW_MINIMIZED) != 0;
}

BOOL WINAPI GetClientRect(HWND hwnd, LPRECT rect)
{
    Window *w = queue().find(hwnd);
    if (!w || !rect) return FALSE;
    int width = 0, height = 0;
    SDL_GetWindowSize(w->sdl, &width, &height);
    *rect = RECT{0, 0, width, height};
    return TRUE;
}

// A window's rectangle on the screen: here its client area (a window has no frame).
BOOL WINAPI GetWindowRect(HWND hwnd, LPRECT rect)
{
    if (!GetClientRect(hwnd, rect)) return FALSE;
    const POINT origin = queue().windowOrigin(hwnd);
    OffsetRect(rect, origin.x, origin.y);
    return TRUE;
}

// Windows adds the frame and title bar; a window here is its client area, so a program that
// sizes its window this way gets the client size it asked for.
BOOL WINAPI AdjustWindowRect(LPRECT rect, DWORD, BOOL) { return rect != nullptr; }

BOOL WINAPI AdjustWindowRectEx(LPRECT rect, DWORD, BOOL, DWORD) { return rect != nullptr; }

BOOL WINAPI SetWindowPos(HWND hwnd, HWND, int x, int y, int cx, int cy, UINT flags)
{
    Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    if (!(flags & SWP_NOMOVE)) SDL_SetWindowPosition(w->sdl, x, y);
    if (!(flags & SWP_NOSIZE)) queue().resize(hwnd, cx, cy);
    if (flags & SWP_SHOWWINDOW) ShowWindow(hwnd, SW_SHOW);
    if (flags & SWP_HIDEWINDOW) ShowWindow(hwnd, SW_HIDE);
    return TRUE;
}

BOOL WINAPI MoveWindow(HWND hwnd, int x, int y, int width, int height, BOOL)
{
    return SetWindowPos(hwnd, nullptr, x, y, width, height, SWP_NOZORDER);
}

BOOL WINAPI SetWindowTextA(HWND hwnd, LPCSTR text)
{
    Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    w->title = text ? text : "";
    SDL_SetWindowTitle(w->sdl, w->title.c_str());
    return TRUE;
}

BOOL WINAPI SetWindowTextW(HWND hwnd, LPCWSTR text) { return SetWindowTextA(hwnd, narrow(text).c_str()); }

int WINAPI GetWindowTextA(HWND hwnd, LPSTR text, int max)
{
    Window *w = queue().find(hwnd);
    if (!w) {
        if (text && max > 0) text[0] = 0;
        return 0;
    }
    return copyText(w->title, text, max);
}

int WINAPI GetWindowTextW(HWND hwnd, LPWSTR text, int max)
{
    Window *w = queue().find(hwnd);
    if (!w) {
        if (text && max > 0) text[0] = 0;
        return 0;
    }
    return copyText(d3d9emu::win32::widen(w->title), text, max);
}

int WINAPI GetWindowTextLengthA(HWND hwnd)
{
    Window *w = queue().find(hwnd);
    return w ? int(w->title.size()) : 0;
}

int WINAPI GetWindowTextLengthW(HWND hwnd)
{
    Window *w = queue().find(hwnd);
    return w ? int(d3d9emu::win32::widen(w->title).size()) : 0;
}

LONG_PTR WINAPI GetWindowLongPtrA(HWND hwnd, int index) { return windowLong(hwnd, index); }
LONG_PTR WINAPI GetWindowLongPtrW(HWND hwnd, int index) { return windowLong(hwnd, index); }
LONG_PTR WINAPI SetWindowLongPtrA(HWND hwnd, int index, LONG_PTR v) { return setWindowLong(hwnd, index, v); }
LONG_PTR WINAPI SetWindowLongPtrW(HWND hwnd, int index, LONG_PTR v) { return setWindowLong(hwnd, index, v); }
LONG WINAPI GetWindowLongA(HWND hwnd, int index) { return LONG(windowLong(hwnd, index)); }
LONG WINAPI GetWindowLongW(HWND hwnd, int index) { return LONG(windowLong(hwnd, index)); }
LONG WINAPI SetWindowLongA(HWND hwnd, int index, LONG v) { return LONG(setWindowLong(hwnd, index, v)); }
LONG WINAPI SetWindowLongW(HWND hwnd, int index, LONG v) { return LONG(setWindowLong(hwnd, index, v)); }

HWND WINAPI SetFocus(HWND hwnd)
{
    HWND old = queue().focus;
    if (hwnd && !queue().find(hwnd)) return nullptr;
    queue().focus = hwnd;
    return old;
}

HWND WINAPI GetFocus(void) { return queue().focus; }
HWND WINAPI GetActiveWindow(void) { return queue().focus; }
HWND WINAPI GetForegroundWindow(void) { return queue().focus; }

BOOL WINAPI SetForegroundWindow(HWND hwnd)
{
    if (!queue().find(hwnd)) return FALSE;
    queue().focus = hwnd;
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

BOOL WINAPI WaitMessage(void)
{
    MSG msg;
    return queue().next(msg, nullptr, false, true);
}

BOOL WINAPI TranslateMessage(const MSG *msg)
{
    // A key that produces a character also posts WM_CHAR (Escape is character 27).
    if (!msg || msg->message != WM_KEYDOWN) return FALSE;
    const WPARAM vk = msg->wParam;
    const bool shift = (queue().keyState(VK_SHIFT) & 0x80) != 0;
    const bool caps = (queue().keyState(VK_CAPITAL) & 0x01) != 0;
    WPARAM ch = 0;
    if (vk == VK_ESCAPE || vk == VK_RETURN || vk == VK_SPACE || vk == VK_BACK || vk == VK_TAB) ch = vk;
    else if (vk >= 'A' && vk <= 'Z') ch = (shift != caps) ? vk : vk - 'A' + 'a';
    else if (vk >= '0' && vk <= '9') ch = vk;
    else if (vk >= VK_NUMPAD0 && vk <= VK_NUMPAD9) ch = '0' + (vk - VK_NUMPAD0);
    if (!ch) return FALSE;
    queue().post(msg->hwnd, WM_CHAR, ch, msg->lParam);
    return TRUE;
}

LRESULT WINAPI DispatchMessageA(const MSG *msg)
{
    if (!msg) return 0;
    // WM_TIMER with a TIMERPROC calls it instead of the window procedure.
    if (msg->message == WM_TIMER && msg->lParam) {
        reinterpret_cast<TIMERPROC>(msg->lParam)(msg->hwnd, WM_TIMER, msg->wParam, msg->time);
        return 0;
    }
    if (!msg->hwnd) return 0;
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

LRESULT WINAPI DefWindowProcA(HWND hwnd, UINT message, WPARAM wParam, LPARAM)
{
    switch (message) {
    case WM_NCCREATE: return TRUE; // go on creating the window
    case WM_CLOSE: DestroyWindow(hwnd); return 0; // closing a window destroys it
    case WM_PAINT: ValidateRect(hwnd, nullptr); return 0;
    case WM_ERASEBKGND: return 1;
    case WM_SYSCOMMAND:
        if ((wParam & 0xFFF0) == SC_CLOSE) PostMessageA(hwnd, WM_CLOSE, 0, 0);
        return 0;
    case WM_SYSKEYDOWN:
        if (wParam == VK_F4 && (queue().keyState(VK_MENU) & 0x80)) PostMessageA(hwnd, WM_CLOSE, 0, 0); // Alt+F4
        return 0;
    default: return 0;
    }
}

LRESULT WINAPI DefWindowProcW(HWND hwnd, UINT m, WPARAM w, LPARAM l) { return DefWindowProcA(hwnd, m, w, l); }

LRESULT WINAPI CallWindowProcA(WNDPROC proc, HWND hwnd, UINT m, WPARAM w, LPARAM l)
{
    return proc ? proc(hwnd, m, w, l) : 0;
}

LRESULT WINAPI CallWindowProcW(WNDPROC proc, HWND hwnd, UINT m, WPARAM w, LPARAM l)
{
    return CallWindowProcA(proc, hwnd, m, w, l);
}

void WINAPI PostQuitMessage(int exitCode) { queue().postQuit(exitCode); }

BOOL WINAPI ValidateRect(HWND hwnd, const RECT *)
{
    Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    w->invalid = false;
    return TRUE;
}

BOOL WINAPI InvalidateRect(HWND hwnd, const RECT *, BOOL)
{
    Window *w = queue().find(hwnd);
    if (!w) return FALSE;
    w->invalid = true;
    return TRUE;
}

// BeginPaint validates the window, as on Windows; the DC it gives draws nothing.
HDC WINAPI BeginPaint(HWND hwnd, LPPAINTSTRUCT paint)
{
    if (!paint || !ValidateRect(hwnd, nullptr)) return nullptr;
    *paint = PAINTSTRUCT{};
    GetClientRect(hwnd, &paint->rcPaint);
    paint->hdc = GetDC(hwnd);
    return paint->hdc;
}

BOOL WINAPI EndPaint(HWND hwnd, const PAINTSTRUCT *paint)
{
    if (paint) ReleaseDC(hwnd, paint->hdc);
    return TRUE;
}

UINT_PTR WINAPI SetTimer(HWND hwnd, UINT_PTR id, UINT elapse, TIMERPROC proc)
{
    return queue().setTimer(hwnd, id, elapse, proc);
}

BOOL WINAPI KillTimer(HWND hwnd, UINT_PTR id) { return queue().killTimer(hwnd, id); }

} // extern "C"
