// timeGetTime: milliseconds on a monotonic clock, counted from the first call; or, with
// D3D9EMU_FIXED_TIMESTEP_MS=N, N milliseconds per presented frame, so that a program
// animated by timeGetTime draws the same frames on every run.
#include "util/frame_clock.h"

#include <d3d9.h>

#include <atomic>
#include <chrono>
#include <cstdlib>

namespace d3d9emu {

namespace {
std::atomic<uint64_t> gPresentedFrames{0};

long fixedTimestep()
{
    static const long step = [] {
        const char *v = std::getenv("D3D9EMU_FIXED_TIMESTEP_MS");
        return v && *v ? std::strtol(v, nullptr, 10) : -1L;
    }();
    return step;
}
} // namespace

void advanceFrameClock() { ++gPresentedFrames; }

} // namespace d3d9emu

extern "C" DWORD WINAPI timeGetTime(void)
{
    const long step = d3d9emu::fixedTimestep();
    if (step >= 0) return DWORD(d3d9emu::gPresentedFrames.load() * uint64_t(step));
    static const auto start = std::chrono::steady_clock::now();
    const auto elapsed = std::chrono::steady_clock::now() - start;
    return DWORD(std::chrono::duration_cast<std::chrono::milliseconds>(elapsed).count());
}
