/* The part of Win32 that Direct3D 9 programs use, implemented on SDL2 by the d3d9emu_win32
 * library: window classes and windows, the message queue, keyboard and mouse input, timers,
 * clocks, the GDI calls font-sizing code makes, and MSVC's string functions. An HWND is an
 * SDL_Window*, as Direct3D9 expects. Both spellings compile: ANSI (WinMain, "strings", the
 * A functions) and, with UNICODE defined, Unicode (wWinMain, L"strings", TCHAR, the W
 * functions). Values are the Windows SDK's (a test compares them with mingw-w64's).
 *
 * Left out on purpose: the min and max macros (they break every C++ header included after
 * them; use std::min/std::max or define them yourself) and the empty near/far/IN/OUT macros. */
#ifndef D3D9EMU_WINDOWS_H
#define D3D9EMU_WINDOWS_H

/* MSVC's #pragma warning and #pragma comment(lib, ...) mean nothing here. Clang takes this;
 * GCC 12 does not, so the pkg-config module and the CMake target pass -Wno-unknown-pragmas. */
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wunknown-pragmas"
#pragma clang diagnostic ignored "-Wignored-pragmas"
#endif

#include "d3d9emu/win32_types.h"

#include <stdlib.h>
#include <string.h>
#include <wchar.h>

#ifdef UNICODE
typedef WCHAR TCHAR;
#define TEXT(s) L##s
#define D3D9EMU_AW(name) name##W
#else
typedef CHAR TCHAR;
#define TEXT(s) s
#define D3D9EMU_AW(name) name##A
#endif
#ifndef _T
#define _T(s) TEXT(s)
#endif
typedef TCHAR *LPTSTR;
typedef const TCHAR *LPCTSTR;

#ifndef UNREFERENCED_PARAMETER
#define UNREFERENCED_PARAMETER(p) (void)(p)
#endif

#include "d3d9emu/win32_kernel.h"
#include "d3d9emu/win32_user.h"
#include "d3d9emu/win32_gdi.h"
#include "d3d9emu/win32_strings.h"
#ifndef WIN32_LEAN_AND_MEAN
#include "mmsystem.h"
#endif

#endif /* D3D9EMU_WINDOWS_H */
