#include "win32/message_queue.h"
#include "win32/virtual_keys.h"
#include "util/environment.h"
#include "util/frame_clock.h"

#include <cstdio>
#include <cstdlib>
#include <cwchar>
#include <set>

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

std::wstring widen(const std::string &utf8)
{
    std::wstring out;
    for (size_t i = 0; i < utf8.size();) {
        const unsigned char c = static_cast<unsigned char>(utf8[i]);
        const int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
        uint32_t cp = extra == 0 ? c : c & (0x3F >> extra);
        for (int k = 1; k <= extra && i + k < utf8.size(); ++k) cp = (cp << 6) | (utf8[i + k] & 0x3F);
        out += wchar_t(cp);
        i += size_t(extra) + 1;
    }
    return out;
}

void unsupportedOnce(const char *name, const char *what)
{
    static std::set<std::string> said;
    if (said.insert(name).second) std::fprintf(stderr, "d3d9emu: %s: %s\n", name, what);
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
                                DWORD style, DWORD exStyle, LPVOID create)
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
    win.instance = cls->second.instance;
    win.title = title;
    win.style = style;
    win.exStyle = exStyle;
    SDL_GetWindowSize(sdl, &win.width, &win.height);
    order_.push_back(hwnd);
    // WM_NCCREATE answered FALSE, or WM_CREATE answered -1, refuses the window, as on Windows.
    const LPARAM cs = reinterpret_cast<LPARAM>(create);
    if (!send(hwnd, WM_NCCREATE, 0, cs) || send(hwnd, WM_CREATE, 0, cs) == -1) {
        send(hwnd, WM_NCDESTROY, 0, 0);
        windows_.erase(hwnd);
        order_.pop_back();
        SDL_DestroyWindow(sdl);
        return nullptr;
    }
    if (!focus) focus = hwnd;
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
    send(hwnd, WM_NCDESTROY, 0, 0);
    SDL_Window *sdl = win->sdl;
    windows_.erase(hwnd);
    for (auto it = order_.begin(); it != order_.end(); ++it)
        if (*it == hwnd) {
            order_.erase(it);
            break;
        }
    for (auto it = queue_.begin(); it != queue_.end();) // messages for it are gone with it
        it = it->hwnd == hwnd ? queue_.erase(it) : it + 1;
    for (auto it = timers_.begin(); it != timers_.end();) it = it->hwnd == hwnd ? timers_.erase(it) : it + 1;
    if (focus == hwnd) focus = order_.empty() ? nullptr : order_.front();
    if (capture == hwnd) capture = nullptr;
    SDL_DestroyWindow(sdl);
    return true;
}

void MessageQueue::resize(HWND hwnd, int width, int height)
{
    Window *win = find(hwnd);
    if (!win || width < 0 || height < 0) return;
    if (width == win->width && height == win->height) return;
    SDL_SetWindowSize(win->sdl, width, height);
    win->width = width;
    win->height = height;
    win->invalid = true;
    send(hwnd, WM_SIZE, SIZE_RESTORED, MAKELPARAM(width, height));
}

POINT MessageQueue::windowOrigin(HWND hwnd)
{
    POINT p = {0, 0};
    Window *win = find(hwnd);
    if (win) {
        int x = 0, y = 0;
        SDL_GetWindowPosition(win->sdl, &x, &y);
        p.x = x;
        p.y = y;
    }
    return p;
}

void MessageQueue::post(HWND hwnd, UINT message, WPARAM wParam, LPARAM lParam)
{
    MSG msg = {};
    msg.hwnd = hwnd;
    msg.message = message;
    msg.wParam = wParam;
    msg.lParam = lParam;
    msg.time = GetTickCount();
    msg.pt = cursor_;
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

UINT_PTR MessageQueue::setTimer(HWND hwnd, UINT_PTR id, UINT elapse, TIMERPROC proc)
{
    if (hwnd && !find(hwnd)) return 0;
    // As documented: below USER_TIMER_MINIMUM (10 ms) counts as 10 ms.
    if (elapse < 10) elapse = 10;
    if (!hwnd) { // a thread timer: the id is chosen here
        static UINT_PTR nextId = 1;
        id = nextId++;
    }
    const ULONGLONG due = GetTickCount64() + elapse;
    for (Timer &t : timers_)
        if (t.hwnd == hwnd && t.id == id) { // the same timer again: replaced
            t.interval = elapse;
            t.due = due;
            t.proc = proc;
            return hwnd ? 1 : id;
        }
    timers_.push_back(Timer{hwnd, id, elapse, due, proc});
    return hwnd ? (id ? id : 1) : id;
}

bool MessageQueue::killTimer(HWND hwnd, UINT_PTR id)
{
    for (auto it = timers_.begin(); it != timers_.end(); ++it)
        if (it->hwnd == hwnd && it->id == id) {
            timers_.erase(it);
            return true;
        }
    return false;
}

// WM_TIMER for the timer due first, when one is due (or, with `anyTime`, when any exists).
bool MessageQueue::dueTimer(MSG &msg, HWND filter, bool remove, bool anyTime)
{
    Timer *first = nullptr;
    for (Timer &t : timers_)
        if ((!filter || t.hwnd == filter) && (!first || t.due < first->due)) first = &t;
    const ULONGLONG now = GetTickCount64();
    if (!first || (!anyTime && first->due > now)) return false;
    msg = MSG{};
    msg.hwnd = first->hwnd;
    msg.message = WM_TIMER;
    msg.wParam = first->id;
    msg.lParam = reinterpret_cast<LPARAM>(first->proc);
    msg.time = DWORD(now);
    msg.pt = cursor_;
    if (remove) first->due = (first->due > now ? first->due : now) + first->interval;
    return true;
}

WPARAM MessageQueue::mouseKeys() const
{
    WPARAM keys = 0;
    if (keys_[VK_LBUTTON] & 0x80) keys |= MK_LBUTTON;
    if (keys_[VK_RBUTTON] & 0x80) keys |= MK_RBUTTON;
    if (keys_[VK_MBUTTON] & 0x80) keys |= MK_MBUTTON;
    if (keys_[VK_SHIFT] & 0x80) keys |= MK_SHIFT;
    if (keys_[VK_CONTROL] & 0x80) keys |= MK_CONTROL;
    return keys;
}

// A key goes down or up: the keyboard state changes and the window gets the message.
void MessageQueue::key(HWND hwnd, WPARAM vk, bool down)
{
    const int k = int(vk & 0xFF);
    const bool wasDown = keys_[k] & 0x80;
    if (down && !wasDown) keys_[k] ^= 0x01; // the toggle (Caps Lock's light) flips on each press
    keys_[k] = BYTE((keys_[k] & 0x01) | (down ? 0x80 : 0));
    // The left and right Shift, Ctrl and Alt keys are also the plain key.
    int generic = 0;
    if (k == VK_LSHIFT || k == VK_RSHIFT) generic = VK_SHIFT;
    if (k == VK_LCONTROL || k == VK_RCONTROL) generic = VK_CONTROL;
    if (k == VK_LMENU || k == VK_RMENU) generic = VK_MENU;
    if (generic) {
        const int other = (k == VK_LSHIFT) ? VK_RSHIFT : (k == VK_RSHIFT) ? VK_LSHIFT
                        : (k == VK_LCONTROL) ? VK_RCONTROL : (k == VK_RCONTROL) ? VK_LCONTROL
                        : (k == VK_LMENU) ? VK_RMENU : VK_LMENU;
        const bool any = down || (keys_[other] & 0x80);
        keys_[generic] = BYTE((keys_[generic] & 0x01) | (any ? 0x80 : 0));
        vk = WPARAM(generic); // messages carry VK_SHIFT, VK_CONTROL, VK_MENU
    }
    if (!hwnd) return;
    // lParam: repeat count 1, bit 30 the previous state, bit 31 set on release.
    LPARAM lParam = 1;
    if (wasDown) lParam |= LPARAM(1) << 30;
    if (!down) lParam |= (LPARAM(1) << 30) | (LPARAM(1) << 31);
    // With Alt held, and for F10, keys are system keys.
    const bool system = (keys_[VK_MENU] & 0x80) || vk == VK_F10;
    const UINT message = system ? (down ? WM_SYSKEYDOWN : WM_SYSKEYUP) : (down ? WM_KEYDOWN : WM_KEYUP);
    post(hwnd, message, vk, lParam);
}

void MessageQueue::mouseButton(HWND hwnd, UINT message, int x, int y)
{
    const bool down = message == WM_LBUTTONDOWN || message == WM_RBUTTONDOWN || message == WM_MBUTTONDOWN;
    const int vk = (message == WM_LBUTTONDOWN || message == WM_LBUTTONUP)   ? VK_LBUTTON
                   : (message == WM_RBUTTONDOWN || message == WM_RBUTTONUP) ? VK_RBUTTON
                                                                           : VK_MBUTTON;
    keys_[vk] = BYTE((keys_[vk] & 0x01) | (down ? 0x80 : 0));
    if (hwnd) post(hwnd, message, mouseKeys(), MAKELPARAM(x, y));
}

void MessageQueue::translate(const SDL_Event &e)
{
    switch (e.type) {
    case SDL_WINDOWEVENT: {
        HWND hwnd = hwndOf(e.window.windowID);
        if (!hwnd) return;
        Window *win = find(hwnd);
        switch (e.window.event) {
        case SDL_WINDOWEVENT_CLOSE: post(hwnd, WM_CLOSE, 0, 0); break;
        case SDL_WINDOWEVENT_EXPOSED: win->invalid = true; break;
        case SDL_WINDOWEVENT_SIZE_CHANGED:
            // A size the program set itself (MoveWindow, SetWindowPos) was reported then.
            if (e.window.data1 != win->width || e.window.data2 != win->height) {
                win->width = e.window.data1;
                win->height = e.window.data2;
                post(hwnd, WM_SIZE, SIZE_RESTORED, MAKELPARAM(e.window.data1, e.window.data2));
            }
            win->invalid = true;
            break;
        case SDL_WINDOWEVENT_FOCUS_GAINED: focus = hwnd; break;
        default: break;
        }
        break;
    }
    case SDL_KEYDOWN:
    case SDL_KEYUP: {
        const int vk = virtualKeyOf(e.key.keysym.sym);
        if (vk) key(hwndOf(e.key.windowID), WPARAM(vk), e.type == SDL_KEYDOWN);
        break;
    }
    case SDL_MOUSEMOTION: {
        HWND hwnd = capture ? capture : hwndOf(e.motion.windowID);
        const POINT origin = windowOrigin(hwnd);
        cursor_ = POINT{origin.x + e.motion.x, origin.y + e.motion.y};
        if (hwnd) post(hwnd, WM_MOUSEMOVE, mouseKeys(), MAKELPARAM(cursor_.x - origin.x, cursor_.y - origin.y));
        break;
    }
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP: {
        const bool down = e.type == SDL_MOUSEBUTTONDOWN;
        UINT message = 0;
        if (e.button.button == SDL_BUTTON_LEFT) message = down ? WM_LBUTTONDOWN : WM_LBUTTONUP;
        if (e.button.button == SDL_BUTTON_RIGHT) message = down ? WM_RBUTTONDOWN : WM_RBUTTONUP;
        if (e.button.button == SDL_BUTTON_MIDDLE) message = down ? WM_MBUTTONDOWN : WM_MBUTTONUP;
        HWND hwnd = capture ? capture : hwndOf(e.button.windowID);
        const POINT origin = windowOrigin(hwnd);
        cursor_ = POINT{origin.x + e.button.x, origin.y + e.button.y};
        if (message) mouseButton(hwnd, message, e.button.x, e.button.y);
        break;
    }
    case SDL_MOUSEWHEEL: {
        HWND hwnd = focus ? focus : hwndOf(e.wheel.windowID);
        // WM_MOUSEWHEEL: the distance in HIWORD(wParam), in WHEEL_DELTA steps; lParam in screen coordinates.
        if (hwnd && e.wheel.y)
            post(hwnd, WM_MOUSEWHEEL, MAKEWPARAM(mouseKeys(), e.wheel.y * WHEEL_DELTA), MAKELPARAM(cursor_.x, cursor_.y));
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

// D3D9EMU_INPUT: the entries whose frame has come go to the focused window, as input would.
void MessageQueue::deliverScriptedInput()
{
    if (!scriptRead_) {
        scriptRead_ = true;
        if (const char *text = std::getenv("D3D9EMU_INPUT"); text && *text) script_ = parseScriptedInput(text);
    }
    const uint64_t frames = presentedFrames();
    while (scriptNext_ < script_.size() && script_[scriptNext_].frame <= frames) {
        const ScriptedInput &in = script_[scriptNext_++];
        HWND hwnd = focus && find(focus) ? focus : (order_.empty() ? nullptr : order_.front());
        const POINT origin = windowOrigin(hwnd);
        switch (in.kind) {
        case ScriptedInput::KeyDown:
        case ScriptedInput::KeyUp:
            if (in.vk == VK_LBUTTON || in.vk == VK_RBUTTON || in.vk == VK_MBUTTON) {
                keys_[in.vk] = BYTE((keys_[in.vk] & 0x01) | (in.kind == ScriptedInput::KeyDown ? 0x80 : 0));
                break;
            }
            key(hwnd, WPARAM(in.vk), in.kind == ScriptedInput::KeyDown);
            break;
        case ScriptedInput::MouseMove:
            cursor_ = POINT{origin.x + in.x, origin.y + in.y};
            if (hwnd) post(hwnd, WM_MOUSEMOVE, mouseKeys(), MAKELPARAM(in.x, in.y));
            break;
        case ScriptedInput::ButtonDown:
        case ScriptedInput::ButtonUp: {
            const bool down = in.kind == ScriptedInput::ButtonDown;
            const UINT message = in.vk == VK_LBUTTON   ? (down ? WM_LBUTTONDOWN : WM_LBUTTONUP)
                                 : in.vk == VK_RBUTTON ? (down ? WM_RBUTTONDOWN : WM_RBUTTONUP)
                                                       : (down ? WM_MBUTTONDOWN : WM_MBUTTONUP);
            const POINT at = {origin.x + in.x, origin.y + in.y};
            if (at.x != cursor_.x || at.y != cursor_.y) { // the mouse moves there first
                cursor_ = at;
                if (hwnd) post(hwnd, WM_MOUSEMOVE, mouseKeys(), MAKELPARAM(in.x, in.y));
            }
            mouseButton(hwnd, message, in.x, in.y);
            break;
        }
        case ScriptedInput::Wheel:
            if (in.x || in.y) cursor_ = POINT{origin.x + in.x, origin.y + in.y};
            if (hwnd) post(hwnd, WM_MOUSEWHEEL, MAKEWPARAM(mouseKeys(), in.delta), MAKELPARAM(cursor_.x, cursor_.y));
            break;
        }
    }
}

void MessageQueue::pumpEvents(bool wait)
{
    deliverScriptedInput();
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
        for (auto &w : windows_) {
            if (filter && w.first != filter) continue;
            if (w.second.invalid) {
                msg = MSG{};
                msg.hwnd = w.first;
                msg.message = WM_PAINT;
                return true;
            }
        }
        if (dueTimer(msg, filter, remove, false)) return true;
        if (!wait) return false;
        // A program that waits in GetMessage for its timer, when its clock moves only with
        // presented frames (D3D9EMU_FIXED_TIMESTEP_MS), would wait forever: the timer comes now.
        if (fixedTimestepMs() >= 0 && dueTimer(msg, filter, remove, true)) return true;
        // Headless, nothing ever exposes a window again, and a program that draws only on
        // WM_PAINT inside a blocking GetMessage loop would wait forever: there a visible
        // window counts as exposed again whenever GetMessage would block (and no timer runs).
        if (runHeadless() && timers_.empty()) {
            for (auto &w : windows_) {
                if (filter && w.first != filter) continue;
                if (w.second.visible) {
                    msg = MSG{};
                    msg.hwnd = w.first;
                    msg.message = WM_PAINT;
                    return true;
                }
            }
        }
        if (windows_.empty() && timers_.empty() && !quitPosted_) {
            // Nothing can ever arrive: rather than hang, report a quit.
            msg = MSG{};
            msg.message = WM_QUIT;
            return true;
        }
        pumpEvents(true);
    }
}

} // namespace d3d9emu::win32
