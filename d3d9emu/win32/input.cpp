// Keyboard and mouse state: GetKeyState and friends, the cursor, capture.
#include "win32/message_queue.h"

using d3d9emu::win32::MessageQueue;

namespace {
MessageQueue &queue() { return MessageQueue::instance(); }
} // namespace

extern "C" {

// The high bit: the key is down; the low bit: it is toggled (Caps Lock on).
SHORT WINAPI GetKeyState(int vk)
{
    const BYTE s = queue().keyState(vk);
    return SHORT(((s & 0x80) ? 0x8000 : 0) | (s & 0x01));
}

SHORT WINAPI GetAsyncKeyState(int vk) { return SHORT((queue().keyState(vk) & 0x80) ? 0x8000 : 0); }

BOOL WINAPI GetKeyboardState(BYTE *state)
{
    if (!state) return FALSE;
    for (int i = 0; i < 256; ++i) state[i] = queue().keyboard()[i];
    return TRUE;
}

BOOL WINAPI GetCursorPos(LPPOINT point)
{
    if (!point) return FALSE;
    *point = queue().cursor();
    return TRUE;
}

// Moves the pointer (a real one with a display); GetCursorPos reports it at once.
BOOL WINAPI SetCursorPos(int x, int y)
{
    queue().setCursor(POINT{x, y});
    if (HWND focus = queue().focus) {
        if (d3d9emu::win32::Window *w = queue().find(focus)) {
            const POINT origin = queue().windowOrigin(focus);
            SDL_WarpMouseInWindow(w->sdl, x - origin.x, y - origin.y);
        }
    }
    return TRUE;
}

BOOL WINAPI ScreenToClient(HWND hwnd, LPPOINT point)
{
    if (!point || !queue().find(hwnd)) return FALSE;
    const POINT origin = queue().windowOrigin(hwnd);
    point->x -= origin.x;
    point->y -= origin.y;
    return TRUE;
}

BOOL WINAPI ClientToScreen(HWND hwnd, LPPOINT point)
{
    if (!point || !queue().find(hwnd)) return FALSE;
    const POINT origin = queue().windowOrigin(hwnd);
    point->x += origin.x;
    point->y += origin.y;
    return TRUE;
}

HWND WINAPI SetCapture(HWND hwnd)
{
    HWND old = queue().capture;
    if (!queue().find(hwnd)) return old;
    queue().capture = hwnd;
    SDL_CaptureMouse(SDL_TRUE);
    return old;
}

BOOL WINAPI ReleaseCapture(void)
{
    HWND old = queue().capture;
    queue().capture = nullptr;
    SDL_CaptureMouse(SDL_FALSE);
    if (old) SendMessageA(old, WM_CAPTURECHANGED, 0, 0);
    return TRUE;
}

HWND WINAPI GetCapture(void) { return queue().capture; }

// The display counter: the cursor shows while it is 0 or more.
int WINAPI ShowCursor(BOOL show)
{
    int &count = queue().cursorShown;
    count += show ? 1 : -1;
    SDL_ShowCursor(count >= 0 ? SDL_ENABLE : SDL_DISABLE);
    return count;
}

HCURSOR WINAPI SetCursor(HCURSOR cursor)
{
    static HCURSOR current = nullptr;
    HCURSOR old = current;
    current = cursor;
    return old;
}

} // extern "C"
