// The Win32 message model on SDL2: window classes, windows with their procedures, the
// thread's message queue with its timers, the keyboard and mouse state, and the translation
// of SDL events (and of D3D9EMU_INPUT's scripted input) into window messages.
#pragma once

#include <windows.h>

#include <SDL.h>

#include "win32/scripted_input.h"

#include <deque>
#include <map>
#include <string>
#include <vector>

namespace d3d9emu::win32 {

struct WindowClass {
    WNDPROC proc = nullptr;
    HINSTANCE instance = nullptr;
    HBRUSH background = nullptr;
    HCURSOR cursor = nullptr;
};

struct Window {
    SDL_Window *sdl = nullptr;
    WNDPROC proc = nullptr;
    HINSTANCE instance = nullptr;
    std::string title; // UTF-8
    DWORD style = 0;
    DWORD exStyle = 0;
    LONG_PTR userData = 0;
    LONG_PTR id = 0;
    int width = 0; // the client size last reported with WM_SIZE
    int height = 0;
    bool invalid = false; // needs a WM_PAINT
    bool visible = false;
};

struct Timer {
    HWND hwnd = nullptr;
    UINT_PTR id = 0;
    UINT interval = 0;
    ULONGLONG due = 0; // on GetTickCount64's clock
    TIMERPROC proc = nullptr;
};

class MessageQueue {
public:
    static MessageQueue &instance();

    ATOM registerClass(const std::string &name, const WindowClass &wc);
    bool unregisterClass(const std::string &name);
    // `create` is the CREATESTRUCT (A or W) that WM_NCCREATE and WM_CREATE point at.
    HWND createWindow(const std::string &className, const std::string &title, int x, int y, int w, int h,
                      DWORD style, DWORD exStyle, LPVOID create);
    bool destroyWindow(HWND hwnd);
    Window *find(HWND hwnd);
    // Sets the client size; sends WM_SIZE at once when it changed.
    void resize(HWND hwnd, int width, int height);

    void post(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam);
    void postQuit(int code);
    // Takes (or, without remove, looks at) the next message; blocks when `wait` is set.
    bool next(MSG &msg, HWND filter, bool remove, bool wait);
    LRESULT send(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam);

    UINT_PTR setTimer(HWND hwnd, UINT_PTR id, UINT elapse, TIMERPROC proc);
    bool killTimer(HWND hwnd, UINT_PTR id);

    // Input state, as the hardware has it: GetKeyState, GetAsyncKeyState, GetCursorPos.
    BYTE keyState(int vk) const { return keys_[vk & 0xFF]; }
    const BYTE *keyboard() const { return keys_; }
    POINT cursor() const { return cursor_; }   // screen coordinates
    void setCursor(POINT screen) { cursor_ = screen; }
    POINT windowOrigin(HWND hwnd);             // the client area's top-left on the screen
    HWND capture = nullptr;
    HWND focus = nullptr;
    int cursorShown = 0;

private:
    MessageQueue() = default;
    bool ensureVideo();
    void pumpEvents(bool wait);
    void translate(const SDL_Event &event);
    HWND hwndOf(Uint32 windowId) const;
    void deliverScriptedInput();
    void key(HWND hwnd, WPARAM vk, bool down);
    void mouseButton(HWND hwnd, UINT message, int x, int y);
    WPARAM mouseKeys() const;
    bool dueTimer(MSG &msg, HWND filter, bool remove, bool anyTime);

    bool videoReady_ = false;
    std::map<std::string, WindowClass> classes_;
    std::map<HWND, Window> windows_;
    std::vector<HWND> order_; // windows in creation order
    std::deque<MSG> queue_;
    std::vector<Timer> timers_;
    bool quitPosted_ = false;
    int quitCode_ = 0;
    BYTE keys_[256] = {};
    POINT cursor_ = {0, 0};
    std::vector<ScriptedInput> script_;
    size_t scriptNext_ = 0;
    bool scriptRead_ = false;
};

// UTF-16/32 wide strings (wchar_t) to UTF-8, for window titles and class names, and back.
std::string narrow(LPCWSTR text);
std::wstring widen(const std::string &utf8);

// Says once per name on stderr that `what` cannot be done here.
void unsupportedOnce(const char *name, const char *what);

} // namespace d3d9emu::win32
