// WindowPresenter: shows a back buffer in the SDL window that is the device's HWND, by
// uploading it into a streaming SDL texture (scaled to the window, as a windowed D3D9
// Present stretches to the client area).
#pragma once

#include "backends/backend.h"

#include <d3d9.h>

struct SDL_Renderer;
struct SDL_Texture;
struct SDL_Window;

namespace d3d9emu {

class WindowPresenter {
public:
    explicit WindowPresenter(HWND window);
    ~WindowPresenter();
    WindowPresenter(const WindowPresenter &) = delete;
    WindowPresenter &operator=(const WindowPresenter &) = delete;

    bool present(backend::Surface &backBuffer);

private:
    SDL_Window *window_;
    SDL_Renderer *renderer_ = nullptr;
    SDL_Texture *texture_ = nullptr;
    UINT width_ = 0, height_ = 0;
    bool failed_ = false;
};

// The client size of the window an HWND names, or false.
bool windowClientSize(HWND window, UINT &width, UINT &height);

// Whether the HWND still names a window: asked of d3d9emu_win32 when the program uses it
// (a window it destroyed is gone); any other HWND is the program's own SDL_Window*.
bool windowAlive(HWND window);

// Posts the window's close request (as its close button would).
void requestWindowClose(HWND window);

} // namespace d3d9emu
