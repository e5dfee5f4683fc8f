#include "present/window_presenter.h"
#include "util/log.h"

#include <SDL.h>

// Defined by d3d9emu_win32 when the program links it.
extern "C" BOOL WINAPI IsWindow(HWND window) __attribute__((weak));

namespace d3d9emu {

bool windowAlive(HWND window)
{
    if (!window) return false;
    return IsWindow ? IsWindow(window) != FALSE : true;
}

bool windowClientSize(HWND window, UINT &width, UINT &height)
{
    if (!windowAlive(window)) return false;
    int w = 0, h = 0;
    SDL_GetWindowSize(reinterpret_cast<SDL_Window *>(window), &w, &h);
    if (w <= 0 || h <= 0) return false;
    width = UINT(w);
    height = UINT(h);
    return true;
}

void requestWindowClose(HWND window)
{
    SDL_Event e = {};
    e.type = SDL_WINDOWEVENT;
    e.window.event = SDL_WINDOWEVENT_CLOSE;
    e.window.windowID = SDL_GetWindowID(reinterpret_cast<SDL_Window *>(window));
    SDL_PushEvent(&e);
}

WindowPresenter::WindowPresenter(HWND window) : window_(reinterpret_cast<SDL_Window *>(window)) {}

WindowPresenter::~WindowPresenter()
{
    if (texture_) SDL_DestroyTexture(texture_);
    if (renderer_) SDL_DestroyRenderer(renderer_);
}

bool WindowPresenter::present(backend::Surface &backBuffer)
{
    if (failed_) return false;
    const backend::SurfaceDesc &d = backBuffer.desc();
    if (!renderer_) {
        renderer_ = SDL_CreateRenderer(window_, -1, 0);
        if (!renderer_) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
        if (!renderer_) {
            logError("cannot present to the window: %s", SDL_GetError());
            failed_ = true;
            return false;
        }
    }
    if (!texture_ || width_ != d.width || height_ != d.height) {
        if (texture_) SDL_DestroyTexture(texture_);
        // D3DFMT_X8R8G8B8 in memory is SDL's ARGB8888 on a little-endian machine.
        texture_ = SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING, int(d.width),
                                     int(d.height));
        width_ = d.width;
        height_ = d.height;
        if (!texture_) {
            logError("cannot present to the window: %s", SDL_GetError());
            failed_ = true;
            return false;
        }
    }
    INT pitch = 0;
    const uint8_t *pixels = backBuffer.lock(nullptr, D3DLOCK_READONLY, &pitch);
    SDL_UpdateTexture(texture_, nullptr, pixels, pitch);
    backBuffer.unlock();
    SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
    SDL_RenderPresent(renderer_);
    return true;
}

} // namespace d3d9emu
