// The Win32 message model on SDL2: window classes, windows with their procedures, the
// thread's message queue, and the translation of SDL events into window messages.
#pragma once

#include <windows.h>

#include <SDL.h>

#include <deque>
#include <map>
#include <string>

namespace d3d9emu::win32 {

struct WindowClass {
    WNDPROC proc = nullptr;
    HINSTANCE instance = nullptr;
};

struct Window {
    SDL_Window *sdl = nullptr;
    WNDPROC proc = nullptr;
    bool invalid = false; // needs a WM_PAINT
    bool visible = false;
};

class MessageQueue {
public:
    static MessageQueue &instance();

    ATOM registerClass(const std::string &name, const WindowClass &wc);
    bool unregisterClass(const std::string &name);
    HWND createWindow(const std::string &className, const std::string &title, int x, int y, int w, int h,
                      DWORD style, LPVOID param);
    bool destroyWindow(HWND hwnd);
    Window *find(HWND hwnd);

    void post(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam);
    void postQuit(int code);
    // Takes (or, without remove, looks at) the next message; blocks when `wait` is set.
    bool next(MSG &msg, HWND filter, bool remove, bool wait);
    LRESULT send(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam);

private:
    MessageQueue() = default;
    bool ensureVideo();
    void pumpEvents(bool wait);
    void translate(const SDL_Event &event);
    HWND hwndOf(Uint32 windowId) const;

    bool videoReady_ = false;
    std::map<std::string, WindowClass> classes_;
    std::map<HWND, Window> windows_;
    std::deque<MSG> queue_;
    bool quitPosted_ = false;
    int quitCode_ = 0;
};

// UTF-16/32 wide strings (wchar_t) to UTF-8, for window titles and class names.
std::string narrow(LPCWSTR text);

} // namespace d3d9emu::win32
