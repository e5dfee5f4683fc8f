// The Win32 clocks: timeGetTime, GetTickCount(64), QueryPerformanceCounter/Frequency and the
// system time. In real time they count from the process's first call (the system time from
// the real date); with D3D9EMU_FIXED_TIMESTEP_MS=N all of them advance N ms per presented
// frame, so that a program timed by any of them draws the same frames on every run.
#include "util/frame_clock.h"

#include <d3d9.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>

namespace d3d9emu {

namespace {
std::atomic<uint64_t> gPresentedFrames{0};

// Milliseconds on the process's clock.
uint64_t clockMs()
{
    const long step = fixedTimestepMs();
    if (step >= 0) return gPresentedFrames.load() * uint64_t(step);
    static const auto start = std::chrono::steady_clock::now();
    return uint64_t(
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count());
}

// 100-nanosecond ticks since 1601-01-01 UTC, Windows' FILETIME; in fixed-timestep mode the
// clock starts at 2000-01-01 00:00:00, so the date a program prints is the same every run.
uint64_t fileTimeNow()
{
    const uint64_t unixEpoch = 116444736000000000ull; // 1970-01-01 in FILETIME ticks
    if (fixedTimestepMs() >= 0) return unixEpoch + 946684800ull * 10000000ull + clockMs() * 10000ull;
    const auto since = std::chrono::system_clock::now().time_since_epoch();
    return unixEpoch + uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(since).count() / 100);
}

void toSystemTime(uint64_t fileTime, bool local, SYSTEMTIME *out)
{
    const uint64_t ticks = fileTime - 116444736000000000ull;
    const std::time_t seconds = std::time_t(ticks / 10000000ull);
    std::tm t = {};
    if (local && fixedTimestepMs() < 0) localtime_r(&seconds, &t);
    else gmtime_r(&seconds, &t); // fixed-timestep local time is UTC: the same on every machine
    out->wYear = WORD(t.tm_year + 1900);
    out->wMonth = WORD(t.tm_mon + 1);
    out->wDayOfWeek = WORD(t.tm_wday);
    out->wDay = WORD(t.tm_mday);
    out->wHour = WORD(t.tm_hour);
    out->wMinute = WORD(t.tm_min);
    out->wSecond = WORD(t.tm_sec);
    out->wMilliseconds = WORD((ticks / 10000ull) % 1000ull);
}
} // namespace

long fixedTimestepMs()
{
    static const long step = [] {
        const char *v = std::getenv("D3D9EMU_FIXED_TIMESTEP_MS");
        return v && *v ? std::strtol(v, nullptr, 10) : -1L;
    }();
    return step;
}

void advanceFrameClock() { ++gPresentedFrames; }

uint64_t presentedFrames() { return gPresentedFrames.load(); }

} // namespace d3d9emu

extern "C" {

DWORD WINAPI timeGetTime(void) { return DWORD(d3d9emu::clockMs()); }

DWORD WINAPI GetTickCount(void) { return DWORD(d3d9emu::clockMs()); }

ULONGLONG WINAPI GetTickCount64(void) { return d3d9emu::clockMs(); }

BOOL WINAPI QueryPerformanceFrequency(LARGE_INTEGER *frequency)
{
    if (!frequency) return FALSE;
    frequency->QuadPart = 10000000; // 10 MHz, as current Windows reports
    return TRUE;
}

BOOL WINAPI QueryPerformanceCounter(LARGE_INTEGER *count)
{
    if (!count) return FALSE;
    if (d3d9emu::fixedTimestepMs() >= 0) {
        count->QuadPart = LONGLONG(d3d9emu::clockMs() * 10000ull);
        return TRUE;
    }
    static const auto start = std::chrono::steady_clock::now();
    const auto elapsed = std::chrono::steady_clock::now() - start;
    count->QuadPart = LONGLONG(std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count() / 100);
    return TRUE;
}

void WINAPI GetSystemTimeAsFileTime(LPFILETIME time)
{
    if (!time) return;
    const uint64_t t = d3d9emu::fileTimeNow();
    time->dwLowDateTime = DWORD(t);
    time->dwHighDateTime = DWORD(t >> 32);
}

void WINAPI GetSystemTime(LPSYSTEMTIME time)
{
    if (time) d3d9emu::toSystemTime(d3d9emu::fileTimeNow(), false, time);
}

void WINAPI GetLocalTime(LPSYSTEMTIME time)
{
    if (time) d3d9emu::toSystemTime(d3d9emu::fileTimeNow(), true, time);
}

} // extern "C"
