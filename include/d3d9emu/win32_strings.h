/* The string functions Windows programs call: kernel32's lstr* and MSVC's C runtime
 * extensions (the "secure" _s functions with their two-argument array forms, _snprintf,
 * _stricmp, _countof). Inline, so they need no library. Part of <windows.h>.
 *
 * Where MSVC calls its invalid-parameter handler (which ends the program by default), these
 * print one line on stderr, empty the destination and return the error code, as MSVC does
 * when the handler returns. MSVC's printf formats are taken as MSVC means them: in the wide
 * functions %s and %c are wide and %S/%hs narrow; %I64d is %lld. */
#ifndef D3D9EMU_WIN32_STRINGS_H
#define D3D9EMU_WIN32_STRINGS_H

#include "win32_types.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <wchar.h>

typedef int errno_t;
#ifndef _TRUNCATE
#define _TRUNCATE ((size_t)-1)
#endif
#ifndef STRUNCATE
#define STRUNCATE 80
#endif

#if __cplusplus >= 201103L
template <class T, size_t N> char (&d3d9emu_countof_helper(T (&)[N]))[N];
#define _countof(a) (sizeof(d3d9emu_countof_helper(a)))
#else
#define _countof(a) (sizeof(a) / sizeof((a)[0]))
#endif

inline void d3d9emu_crt_invalid(const char *function, const char *why)
{
    fprintf(stderr, "d3d9emu: %s: %s (MSVC would call its invalid-parameter handler)\n", function, why);
}

/* Rewrites an MSVC printf format into the C library's. The result is at most twice as long. */
template <class C>
void d3d9emu_msvc_format(const C *in, C *out, bool wide)
{
    while (*in) {
        if (*in != '%') {
            *out++ = *in++;
            continue;
        }
        *out++ = *in++;
        if (*in == '%') {
            *out++ = *in++;
            continue;
        }
        while (*in > 0 && *in < 128 && strchr("-+ #0123456789.*", char(*in))) *out++ = *in++;
        /* size prefix: h, l, w, I, I32, I64 (MSVC) or the C library's own */
        int size = 0; /* 0 none, 'h' narrow, 'l' wide */
        if (*in == 'h' && (in[1] == 's' || in[1] == 'S' || in[1] == 'c' || in[1] == 'C')) {
            size = 'h';
            ++in;
        } else if ((*in == 'l' || *in == 'w') &&
                   (in[1] == 's' || in[1] == 'S' || in[1] == 'c' || in[1] == 'C')) {
            size = 'l';
            ++in;
        } else if (*in == 'I' && in[1] == '6' && in[2] == '4') {
            *out++ = 'l';
            *out++ = 'l';
            in += 3;
        } else if (*in == 'I' && in[1] == '3' && in[2] == '2') {
            in += 3;
        } else if (*in == 'I') {
            *out++ = 'z';
            ++in;
        }
        const C type = *in;
        if (type == 's' || type == 'S' || type == 'c' || type == 'C') {
            const bool upper = type == 'S' || type == 'C';
            /* a wide argument: %ls/%ws always; %s/%c in wide functions, %S/%C in narrow ones */
            const bool wideArg = size == 'l' || (size == 0 && (wide != upper));
            if (wideArg) *out++ = 'l';
            *out++ = (type == 's' || type == 'S') ? C('s') : C('c');
            ++in;
        } else if (type) {
            *out++ = *in++;
        }
    }
    *out = 0;
}

/* Both behave as vsnprintf: the output cut to size - 1 characters and terminated (when size
 * is not 0), and the length the whole output has (-1 for an encoding error). */
inline int d3d9emu_vformat(char *dst, size_t size, const char *format, va_list args)
{
    char *fmt = (char *)malloc(2 * strlen(format) + 1);
    if (!fmt) return -1;
    d3d9emu_msvc_format(format, fmt, false);
    const int n = vsnprintf(dst, size, fmt, args);
    free(fmt);
    return n;
}

inline int d3d9emu_vformat(wchar_t *dst, size_t size, const wchar_t *format, va_list args)
{
    wchar_t *fmt = (wchar_t *)malloc((2 * wcslen(format) + 1) * sizeof(wchar_t));
    if (!fmt) return -1;
    d3d9emu_msvc_format(format, fmt, true);
    /* vswprintf says only -1 when the output does not fit: format into room that grows. */
    int n = -1;
    for (size_t room = size > 64 ? size : 64; room <= (size_t(1) << 26); room *= 2) {
        wchar_t *tmp = (wchar_t *)malloc(room * sizeof(wchar_t));
        if (!tmp) break;
        va_list copy;
        __builtin_va_copy(copy, args);
        n = vswprintf(tmp, room, fmt, copy);
        va_end(copy);
        if (n >= 0 && size) {
            const size_t keep = size_t(n) < size ? size_t(n) : size - 1;
            memcpy(dst, tmp, keep * sizeof(wchar_t));
            dst[keep] = 0;
        }
        free(tmp);
        if (n >= 0) break;
    }
    free(fmt);
    return n;
}

/* kernel32 */
inline int WINAPI lstrlenA(LPCSTR s) { return s ? int(strlen(s)) : 0; }
inline int WINAPI lstrlenW(LPCWSTR s) { return s ? int(wcslen(s)) : 0; }
inline LPSTR WINAPI lstrcpyA(LPSTR d, LPCSTR s) { return d && s ? strcpy(d, s) : 0; }
inline LPWSTR WINAPI lstrcpyW(LPWSTR d, LPCWSTR s) { return d && s ? wcscpy(d, s) : 0; }
inline LPSTR WINAPI lstrcatA(LPSTR d, LPCSTR s) { return d && s ? strcat(d, s) : 0; }
inline LPWSTR WINAPI lstrcatW(LPWSTR d, LPCWSTR s) { return d && s ? wcscat(d, s) : 0; }
/* Copies at most n - 1 characters and always terminates. */
inline LPSTR WINAPI lstrcpynA(LPSTR d, LPCSTR s, int n)
{
    if (!d || !s || n <= 0) return 0;
    int i = 0;
    for (; i < n - 1 && s[i]; ++i) d[i] = s[i];
    d[i] = 0;
    return d;
}
inline LPWSTR WINAPI lstrcpynW(LPWSTR d, LPCWSTR s, int n)
{
    if (!d || !s || n <= 0) return 0;
    int i = 0;
    for (; i < n - 1 && s[i]; ++i) d[i] = s[i];
    d[i] = 0;
    return d;
}
inline int WINAPI lstrcmpA(LPCSTR a, LPCSTR b) { return strcmp(a ? a : "", b ? b : ""); }
inline int WINAPI lstrcmpW(LPCWSTR a, LPCWSTR b) { return wcscmp(a ? a : L"", b ? b : L""); }
inline int WINAPI lstrcmpiA(LPCSTR a, LPCSTR b) { return strcasecmp(a ? a : "", b ? b : ""); }
inline int WINAPI lstrcmpiW(LPCWSTR a, LPCWSTR b) { return wcscasecmp(a ? a : L"", b ? b : L""); }

/* The MSVC runtime */
inline int _stricmp(const char *a, const char *b) { return strcasecmp(a, b); }
inline int _strnicmp(const char *a, const char *b, size_t n) { return strncasecmp(a, b, n); }
inline int _wcsicmp(const wchar_t *a, const wchar_t *b) { return wcscasecmp(a, b); }
inline int _wcsnicmp(const wchar_t *a, const wchar_t *b, size_t n) { return wcsncasecmp(a, b, n); }
inline char *_strdup(const char *s) { return strdup(s); }
inline wchar_t *_wcsdup(const wchar_t *s) { return wcsdup(s); }
#define stricmp _stricmp
#define strnicmp _strnicmp

template <class C>
errno_t d3d9emu_copy_s(const char *function, C *dst, size_t size, const C *src, size_t count)
{
    if (!dst || size == 0) {
        d3d9emu_crt_invalid(function, "no destination");
        return EINVAL;
    }
    if (!src) {
        dst[0] = 0;
        d3d9emu_crt_invalid(function, "no source");
        return EINVAL;
    }
    size_t n = 0;
    while (n < count && src[n]) ++n;
    if (n >= size) {
        if (count == _TRUNCATE) {
            for (size_t i = 0; i + 1 < size; ++i) dst[i] = src[i];
            dst[size - 1] = 0;
            return STRUNCATE;
        }
        dst[0] = 0;
        d3d9emu_crt_invalid(function, "the destination is too small");
        return ERANGE;
    }
    for (size_t i = 0; i < n; ++i) dst[i] = src[i];
    dst[n] = 0;
    return 0;
}

template <class C>
errno_t d3d9emu_cat_s(const char *function, C *dst, size_t size, const C *src, size_t count)
{
    if (!dst || size == 0) {
        d3d9emu_crt_invalid(function, "no destination");
        return EINVAL;
    }
    size_t used = 0;
    while (used < size && dst[used]) ++used;
    if (used == size) {
        dst[0] = 0;
        d3d9emu_crt_invalid(function, "the destination is not terminated");
        return EINVAL;
    }
    const errno_t e = d3d9emu_copy_s(function, dst + used, size - used, src, count);
    if (e == ERANGE || e == EINVAL) dst[0] = 0;
    return e;
}

inline errno_t strcpy_s(char *d, size_t n, const char *s) { return d3d9emu_copy_s("strcpy_s", d, n, s, size_t(-2)); }
inline errno_t wcscpy_s(wchar_t *d, size_t n, const wchar_t *s)
{
    return d3d9emu_copy_s("wcscpy_s", d, n, s, size_t(-2));
}
inline errno_t strncpy_s(char *d, size_t n, const char *s, size_t c) { return d3d9emu_copy_s("strncpy_s", d, n, s, c); }
inline errno_t wcsncpy_s(wchar_t *d, size_t n, const wchar_t *s, size_t c)
{
    return d3d9emu_copy_s("wcsncpy_s", d, n, s, c);
}
inline errno_t strcat_s(char *d, size_t n, const char *s) { return d3d9emu_cat_s("strcat_s", d, n, s, size_t(-2)); }
inline errno_t wcscat_s(wchar_t *d, size_t n, const wchar_t *s) { return d3d9emu_cat_s("wcscat_s", d, n, s, size_t(-2)); }
inline errno_t strncat_s(char *d, size_t n, const char *s, size_t c) { return d3d9emu_cat_s("strncat_s", d, n, s, c); }
inline errno_t wcsncat_s(wchar_t *d, size_t n, const wchar_t *s, size_t c)
{
    return d3d9emu_cat_s("wcsncat_s", d, n, s, c);
}
template <size_t N> errno_t strcpy_s(char (&d)[N], const char *s) { return strcpy_s(d, N, s); }
template <size_t N> errno_t wcscpy_s(wchar_t (&d)[N], const wchar_t *s) { return wcscpy_s(d, N, s); }
template <size_t N> errno_t strncpy_s(char (&d)[N], const char *s, size_t c) { return strncpy_s(d, N, s, c); }
template <size_t N> errno_t wcsncpy_s(wchar_t (&d)[N], const wchar_t *s, size_t c) { return wcsncpy_s(d, N, s, c); }
template <size_t N> errno_t strcat_s(char (&d)[N], const char *s) { return strcat_s(d, N, s); }
template <size_t N> errno_t wcscat_s(wchar_t (&d)[N], const wchar_t *s) { return wcscat_s(d, N, s); }

/* The count of characters written; -1 with an empty destination when they did not fit. */
template <class C>
int d3d9emu_vsprintf_s(const char *function, C *d, size_t n, const C *format, va_list args)
{
    if (!d || n == 0 || !format) {
        if (d && n) d[0] = 0;
        d3d9emu_crt_invalid(function, "no destination or format");
        return -1;
    }
    const int r = d3d9emu_vformat(d, n, format, args);
    if (r < 0 || size_t(r) >= n) {
        d[0] = 0;
        d3d9emu_crt_invalid(function, "the destination is too small");
        return -1;
    }
    return r;
}

inline int vsprintf_s(char *d, size_t n, const char *f, va_list a) { return d3d9emu_vsprintf_s("vsprintf_s", d, n, f, a); }
inline int vswprintf_s(wchar_t *d, size_t n, const wchar_t *f, va_list a)
{
    return d3d9emu_vsprintf_s("vswprintf_s", d, n, f, a);
}
inline int sprintf_s(char *d, size_t n, const char *f, ...)
{
    va_list a;
    va_start(a, f);
    const int r = vsprintf_s(d, n, f, a);
    va_end(a);
    return r;
}
inline int swprintf_s(wchar_t *d, size_t n, const wchar_t *f, ...)
{
    va_list a;
    va_start(a, f);
    const int r = vswprintf_s(d, n, f, a);
    va_end(a);
    return r;
}
template <size_t N> int sprintf_s(char (&d)[N], const char *f, ...)
{
    va_list a;
    va_start(a, f);
    const int r = vsprintf_s(d, N, f, a);
    va_end(a);
    return r;
}
template <size_t N> int swprintf_s(wchar_t (&d)[N], const wchar_t *f, ...)
{
    va_list a;
    va_start(a, f);
    const int r = vswprintf_s(d, N, f, a);
    va_end(a);
    return r;
}

/* _snprintf: at most `count` characters and no terminator when they fill it; the length,
 * or -1 when it was longer than `count`. */
template <class C>
int d3d9emu_vsnprintf_msvc(C *d, size_t count, const C *format, va_list args)
{
    if (!d || !format) return -1;
    C *tmp = (C *)malloc((count + 1) * sizeof(C));
    if (!tmp) return -1;
    const int n = d3d9emu_vformat(tmp, count + 1, format, args);
    if (n >= 0) {
        const size_t copy = size_t(n) < count ? size_t(n) : count;
        memcpy(d, tmp, copy * sizeof(C));
        if (size_t(n) < count) d[n] = 0;
    }
    free(tmp);
    return n >= 0 && size_t(n) <= count ? n : -1;
}
inline int _vsnprintf(char *d, size_t c, const char *f, va_list a) { return d3d9emu_vsnprintf_msvc(d, c, f, a); }
inline int _vsnwprintf(wchar_t *d, size_t c, const wchar_t *f, va_list a) { return d3d9emu_vsnprintf_msvc(d, c, f, a); }
inline int _snprintf(char *d, size_t c, const char *f, ...)
{
    va_list a;
    va_start(a, f);
    const int r = _vsnprintf(d, c, f, a);
    va_end(a);
    return r;
}
inline int _snwprintf(wchar_t *d, size_t c, const wchar_t *f, ...)
{
    va_list a;
    va_start(a, f);
    const int r = _vsnwprintf(d, c, f, a);
    va_end(a);
    return r;
}
/* _snprintf_s: as sprintf_s, but `count` (or _TRUNCATE) may cut the result short. */
inline int _snprintf_s(char *d, size_t n, size_t count, const char *f, ...)
{
    if (!d || n == 0) return -1;
    va_list a;
    va_start(a, f);
    const int r = d3d9emu_vformat(d, n, f, a);
    va_end(a);
    if (r >= 0 && size_t(r) < n && (count == _TRUNCATE || size_t(r) <= count)) return r;
    if (count == _TRUNCATE) return -1; /* cut at n - 1, terminated */
    if (count < n && r >= 0) {
        d[count] = 0;
        return -1;
    }
    d[0] = 0;
    d3d9emu_crt_invalid("_snprintf_s", "the destination is too small");
    return -1;
}

inline errno_t fopen_s(FILE **file, const char *name, const char *mode)
{
    if (!file) return EINVAL;
    *file = name && mode ? fopen(name, mode) : 0;
    return *file ? 0 : errno ? errno : EINVAL;
}
inline char *strtok_s(char *s, const char *delim, char **context) { return strtok_r(s, delim, context); }

#define lstrlen D3D9EMU_AW(lstrlen)
#define lstrcpy D3D9EMU_AW(lstrcpy)
#define lstrcpyn D3D9EMU_AW(lstrcpyn)
#define lstrcat D3D9EMU_AW(lstrcat)
#define lstrcmp D3D9EMU_AW(lstrcmp)
#define lstrcmpi D3D9EMU_AW(lstrcmpi)

#endif /* D3D9EMU_WIN32_STRINGS_H */
