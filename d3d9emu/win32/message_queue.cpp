#include "win32/message_queue.h"
#include "util/environment.h"

#include <cstdio>
#include <cstdlib>
#include <cwchar>

namespace d3d9emu::win32 {

std::string narrow(LPCWSTR text)
{
    if (!text) return std::string();
    std::string out;
    for (; *text; ++text) {
        const uint32_t c = uint32_t(*text);
        if (c < 0x80) out += char(c);
        else if (c < 0x800) { out += char(0xC0 | (c >> 6)); out += char(0x80 | (c & 0x3F)); }
        else if (c < 0x10000) {
            out += char(0xE0 | (c >> 12)); out += char(0x80 | ((c >> 6) & 0x3F)); out += char(0x80 | (c & 0x3F));
        } else {
            out += char(0xF0 | (c >> 18)); out += char(0x80 | ((c >> 12) & 0x3F));
            out += char(0x80 | ((c >> 6) & 0x3F)); out += char(0x80 | (c & 0x3F));
        }
    }
    return out;
}

MessageQueue &MessageQueue::instance()
{
    static MessageQueue queue;
    return queue;
}

bool MessageQueue::ensureVideo()
{
    if (videoReady_) return true;
    // Without a display the same program runs on SDL's offscreen driver.
    if (runHeadless()) setenv("SDL_VIDEODRIVER", "offscreen", 0);
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
        std::fprintf(stderr, "d3d9emu: cannot start SDL video: %s\n", SDL_GetError());
        return false;
    }
    videoReady_ = true;
    return true;
}

ATOM MessageQueue::registerClass(const std::string &name, const WindowClass &wc)
{
    if (name.empty() || !wc.proc || classes_.count(name)) return 0;
    classes_[name] = wc;
    return ATOM(classes_.size());
}

bool MessageQueue::unregisterClass(const std::string &name) { return classes_.erase(name) != 0; }

HWND MessageQueue::createWindow(const std::string &className, const std::string &title, int x, int y, int w, int h,
                                DWORD style, LPVOID param)
{
    auto cls = classes_.find(className);
    if (cls == classes_.end() || !ensureVideo()) return nullptr;
    if (x == CW_USEDEFAULT) x = int(SDL_WINDOWPOS_UNDEFINED);
    if (y == CW_USEDEFAULT) y = int(SDL_WINDOWPOS_UNDEFINED);
    if (w == CW_USEDEFAULT || w <= 0) w = 640;
    if (h == CW_USEDEFAULT || h <= 0) h = 480;
    SDL_Window *sdl = SDL_CreateWindow(title.c_str(), x, y, w, h, SDL_WINDOW_HIDDEN | SDL_WINDOW_RESIZABLE);
    if (!sdl) {
        std::fprintf(stderr, "d3d9emu: CreateWindow failed: %s\n", SDL_GetError());
        return nullptr;
    }
    HWND hwnd = reinterpret_cast<HWND>(sdl);
    Window &win = windows_[hwnd];
    win.sdl = sdl;
    win.proc = cls->second.proc;
    // WM_CREATE returning -1 refuses the window, as on Windows.
    if (send(hwnd, WM_CREATE, 0, reinterpret_cast<LPARAM>(param)) == -1) {
        windows_.erase(hwnd);
        SDL_DestroyWindow(sdl);
        return nullptr;
    }
    if (style & WS_VISIBLE) {
        SDL_ShowWindow(sdl);
        win.visible = true;
        win.invalid = true;
    }
    return hwnd;
}

Window *MessageQueue::find(HWND hwnd)
{
    auto it = windows_.find(hwnd);
    return it == windows_.end() ? nullptr : &it->second;
}

bool MessageQueue::destroyWindow(HWND hwnd)
{
    Window *win = find(hwnd);
    if (!win) return false;
    send(hwnd, WM_DESTROY, 0, 0); // the window procedure runs the program's cleanup here
    SDL_Window *sdl = win->sdl;
    windows_.erase(hwnd);
    for (auto it = queue_.begin(); it != queue_.end();) // messages for it are gone with it
        it = it->hwnd == hwnd ? queue_.erase(it) : it + 1;
    SDL_DestroyWindow(sdl);
    return true;
}

void MessageQueue::post(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam)
{
    MSG msg = {};
    msg.hwnd = hwnd;
    msg.message = message;
    msg.wParam = wParam;
    msg.lParam = lParam;
    msg.time = SDL_GetTicks();
    queue_.push_back(msg);
}

void MessageQueue::postQuit(int code)
{
    quitPosted_ = true;
    quitCode_ = code;
}

LRESULT MessageQueue::send(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam)
{
    Window *win = find(hwnd);
    if (!win || !win->proc) return 0;
    return win->proc(hwnd, message, wParam, lParam);
}

HWND MessageQueue::hwndOf(Uint32 windowId) const
{
    SDL_Window *sdl = SDL_GetWindowFromID(windowId);
    HWND hwnd = reinterpret_cast<HWND>(sdl);
    return windows_.count(hwnd) ? hwnd : nullptr;
}

namespace {

// SDL key codes to Win32 virtual keys, for the keys programs test for.
WPARAM virtualKey(SDL_Keycode key)
{
    if (key >= SDLK_a && key <= SDLK_z) return WPARAM('A' + (key - SDLK_a));
    if (key >= SDLK_0 && key <= SDLK_9) return WPARAM('0' + (key - SDLK_0));
    if (key >= SDLK_F1 && key <= SDLK_F12) return WPARAM(VK_F1 + (key - SDLK_F1));
    switch (key) {
    case SDLK_ESCAPE: return VK_ESCAPE;
    case SDLK_RETURN: return VK_RETURN;
    case SDLK_SPACE: return VK_SPACE;
    case SDLK_BACKSPACE: return VK_BACK;
    case SDLK_TAB: return VK_TAB;
    case SDLK_LEFT: return VK_LEFT;
    case SDLK_RIGHT: return VK_RIGHT;
    case SDLK_UP: return VK_UP;
    case SDLK_DOWN: return VK_DOWN;
    default: return 0;
    }
}

} // namespace

void MessageQueue::translate(const SDL_Event &e)
{
    switch (e.type) {
    case SDL_WINDOWEVENT: {
        HWND hwnd = hwndOf(e.window.windowID);
        if (!hwnd) return;
        switch (e.window.event) {
        case SDL_WINDOWEVENT_CLOSE: post(hwnd, WM_CLOSE, 0, 0); break;
        case SDL_WINDOWEVENT_EXPOSED: find(hwnd)->invalid = true; break;
        case SDL_WINDOWEVENT_SIZE_CHANGED:
            post(hwnd, WM_SIZE, SIZE_RESTORED, MAKELPARAM(e.window.data1, e.window.data2));
            find(hwnd)->invalid = true;
            break;
        default: break;
        }
        break;
    }
    case SDL_KEYDOWN:
    case SDL_KEYUP: {
        HWND hwnd = hwndOf(e.key.windowID);
        const WPARAM vk = virtualKey(e.key.keysym.sym);
        if (hwnd && vk) post(hwnd, e.type == SDL_KEYDOWN ? WM_KEYDOWN : WM_KEYUP, vk, 1);
        break;
    }
    case SDL_QUIT:
        // The last window's close button: each remaining window gets WM_CLOSE.
        for (auto &w : windows_) post(w.first, WM_CLOSE, 0, 0);
        break;
    default:
        break;
    }
}

void MessageQueue::pumpEvents(bool wait)
{
    if (!videoReady_) return;
    SDL_Event e;
    if (wait) {
        if (SDL_WaitEventTimeout(&e, 10)) translate(e);
    }
    while (SDL_PollEvent(&e)) translate(e);
}

bool MessageQueue::next(MSG &msg, HWND filter, bool remove, bool wait)
{
    for (;;) {
        pumpEvents(false);
        for (auto it = queue_.begin(); it != queue_.end(); ++it) {
            if (filter && it->hwnd != filter) continue;
            msg = *it;
            if (remove) queue_.erase(it);
            return true;
        }
        if (quitPosted_) {
            msg = MSG{};
            msg.message = WM_QUIT;
            msg.wParam = WPARAM(quitCode_);
            if (remove) quitPosted_ = false;
            return true;
        }
        // WM_PAINT comes when nothing else is waiting and a window needs painting; it
        // keeps coming until the window is validated (ValidateRect, DefWindowProc).
        // Headless, nothing ever exposes a window again, and a program that draws only on
        // WM_PAINT inside a blocking GetMessage loop would wait forever: there a visible
        // window counts as exposed again whenever GetMessage would block.
        for (auto &w : windows_) {
            if (filter && w.first != filter) continue;
            if (w.second.invalid || (wait && w.second.visible && runHeadless())) {
                msg = MSG{};
                msg.hwnd = w.first;
                msg.message = WM_PAINT;
                return true;
            }
        }
        if (!wait) return false;
        if (windows_.empty() && !quitPosted_) {
            // Nothing can ever arrive: rather than hang, report a quit.
            msg = MSG{};
            msg.message = WM_QUIT;
            return true;
        }
        pumpEvents(true);
    }
}

} // namespace d3d9emu::win32
