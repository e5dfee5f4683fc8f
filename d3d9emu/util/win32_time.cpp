// timeGetTime: milliseconds on a monotonic clock, counted from the first call.
#include <d3d9.h>

#include <chrono>

extern "C" DWORD WINAPI timeGetTime(void)
{
    static const auto start = std::chrono::steady_clock::now();
    const auto elapsed = std::chrono::steady_clock::now() - start;
    return DWORD(std::chrono::duration_cast<std::chrono::milliseconds>(elapsed).count());
}
