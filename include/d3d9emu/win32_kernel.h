/* kernel32 as D3D9 programs use it: module handles, clocks, Sleep, debug output, MulDiv,
 * the last-error value. With D3D9EMU_FIXED_TIMESTEP_MS=N every clock here (and timeGetTime)
 * advances N ms per presented frame. Part of <windows.h>. */
#ifndef D3D9EMU_WIN32_KERNEL_H
#define D3D9EMU_WIN32_KERNEL_H

#include "win32_types.h"

#define MAX_PATH 260
#define INFINITE 0xFFFFFFFF
#define ERROR_SUCCESS 0
#define ERROR_FILE_NOT_FOUND 2
#define ERROR_INVALID_HANDLE 6
#define ERROR_NOT_ENOUGH_MEMORY 8
#define ERROR_INVALID_PARAMETER 87
#define ERROR_CALL_NOT_IMPLEMENTED 120
#define ERROR_INSUFFICIENT_BUFFER 122
#define ERROR_RESOURCE_TYPE_NOT_FOUND 1813
#define ERROR_RESOURCE_NAME_NOT_FOUND 1814
#define ERROR_INVALID_WINDOW_HANDLE 1400
#define ERROR_CLASS_ALREADY_EXISTS 1410
#define ERROR_CLASS_DOES_NOT_EXIST 1411

typedef struct _SYSTEMTIME {
    WORD wYear;
    WORD wMonth;
    WORD wDayOfWeek;
    WORD wDay;
    WORD wHour;
    WORD wMinute;
    WORD wSecond;
    WORD wMilliseconds;
} SYSTEMTIME, *LPSYSTEMTIME;

typedef struct _FILETIME {
    DWORD dwLowDateTime;
    DWORD dwHighDateTime;
} FILETIME, *LPFILETIME;

extern "C" {

HMODULE WINAPI GetModuleHandleA(LPCSTR moduleName);
HMODULE WINAPI GetModuleHandleW(LPCWSTR moduleName);

DWORD WINAPI GetTickCount(void);
ULONGLONG WINAPI GetTickCount64(void);
/* 10 MHz, as on current Windows. */
BOOL WINAPI QueryPerformanceCounter(LARGE_INTEGER *count);
BOOL WINAPI QueryPerformanceFrequency(LARGE_INTEGER *frequency);
void WINAPI GetSystemTime(LPSYSTEMTIME time);
void WINAPI GetLocalTime(LPSYSTEMTIME time);
void WINAPI GetSystemTimeAsFileTime(LPFILETIME time);
void WINAPI Sleep(DWORD milliseconds);

/* To stderr. */
void WINAPI OutputDebugStringA(LPCSTR text);
void WINAPI OutputDebugStringW(LPCWSTR text);

DWORD WINAPI GetLastError(void);
void WINAPI SetLastError(DWORD error);

/* a * b / c, rounded half away from zero; -1 when c is 0 or the result overflows. */
int WINAPI MulDiv(int a, int b, int c);
}

#define GetModuleHandle D3D9EMU_AW(GetModuleHandle)
#define OutputDebugString D3D9EMU_AW(OutputDebugString)

#endif /* D3D9EMU_WIN32_KERNEL_H */
