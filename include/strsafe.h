/* The Windows SDK's safer string functions: StringCch* (sizes in characters) and StringCb*
 * (sizes in bytes), A and W, with the HRESULTs and truncation their pages document: a result
 * that does not fit is cut to the buffer, always terminated, and STRSAFE_E_INSUFFICIENT_BUFFER
 * is returned; a size of 0 or over STRSAFE_MAX_CCH is STRSAFE_E_INVALID_PARAMETER.
 * Printf takes MSVC's formats (see d3d9emu/win32_strings.h). Inline: no library needed. */
#ifndef D3D9EMU_STRSAFE_H
#define D3D9EMU_STRSAFE_H

#include "windows.h"

#define STRSAFE_MAX_CCH 2147483647
#define STRSAFE_E_INSUFFICIENT_BUFFER ((HRESULT)0x8007007A)
#define STRSAFE_E_INVALID_PARAMETER ((HRESULT)0x80070057)
#define STRSAFE_E_END_OF_FILE ((HRESULT)0x80070026)

typedef char *STRSAFE_LPSTR;
typedef const char *STRSAFE_LPCSTR;
typedef wchar_t *STRSAFE_LPWSTR;
typedef const wchar_t *STRSAFE_LPCWSTR;

/* Appends src[0..count) (up to its terminator) to dst[0..end): cut to fit `size`. */
template <class C>
HRESULT d3d9emu_strsafe_put(C *dst, size_t size, size_t end, const C *src, size_t count)
{
    size_t i = end;
    for (size_t k = 0; k < count && src[k]; ++k) {
        if (i + 1 >= size) {
            dst[i] = 0;
            return STRSAFE_E_INSUFFICIENT_BUFFER;
        }
        dst[i++] = src[k];
    }
    dst[i] = 0;
    return S_OK;
}

template <class C>
HRESULT d3d9emu_strsafe_copy(C *dst, size_t size, const C *src, size_t count)
{
    if (size == 0 || size > STRSAFE_MAX_CCH || !dst) return STRSAFE_E_INVALID_PARAMETER;
    if (!src) {
        dst[0] = 0;
        return S_OK; /* the SDK's "NULL is an empty string" */
    }
    return d3d9emu_strsafe_put(dst, size, 0, src, count);
}

template <class C>
HRESULT d3d9emu_strsafe_cat(C *dst, size_t size, const C *src, size_t count)
{
    if (size == 0 || size > STRSAFE_MAX_CCH || !dst) return STRSAFE_E_INVALID_PARAMETER;
    size_t end = 0;
    while (end < size && dst[end]) ++end;
    if (end == size) return STRSAFE_E_INVALID_PARAMETER; /* dst is not terminated within size */
    if (!src) return S_OK;
    return d3d9emu_strsafe_put(dst, size, end, src, count);
}

template <class C>
HRESULT d3d9emu_strsafe_vprintf(C *dst, size_t size, const C *format, va_list args)
{
    if (size == 0 || size > STRSAFE_MAX_CCH || !dst) return STRSAFE_E_INVALID_PARAMETER;
    if (!format) {
        dst[0] = 0;
        return STRSAFE_E_INVALID_PARAMETER;
    }
    const int n = d3d9emu_vformat(dst, size, format, args);
    if (n < 0 || size_t(n) >= size) {
        if (n < 0) dst[0] = 0;
        return STRSAFE_E_INSUFFICIENT_BUFFER; /* cut to fit, terminated */
    }
    return S_OK;
}

template <class C>
HRESULT d3d9emu_strsafe_length(const C *s, size_t max, size_t *length)
{
    HRESULT hr = S_OK;
    size_t n = 0;
    if (!s || max > STRSAFE_MAX_CCH) hr = STRSAFE_E_INVALID_PARAMETER;
    else {
        while (n < max && s[n]) ++n;
        if (n == max) hr = STRSAFE_E_INVALID_PARAMETER; /* longer than max */
    }
    if (length) *length = SUCCEEDED(hr) ? n : 0;
    return hr;
}

#define D3D9EMU_STRSAFE_ALL ((size_t)-1)

inline HRESULT StringCchCopyA(STRSAFE_LPSTR d, size_t n, STRSAFE_LPCSTR s)
{
    return d3d9emu_strsafe_copy(d, n, s, D3D9EMU_STRSAFE_ALL);
}
inline HRESULT StringCchCopyW(STRSAFE_LPWSTR d, size_t n, STRSAFE_LPCWSTR s)
{
    return d3d9emu_strsafe_copy(d, n, s, D3D9EMU_STRSAFE_ALL);
}
inline HRESULT StringCchCopyNA(STRSAFE_LPSTR d, size_t n, STRSAFE_LPCSTR s, size_t c)
{
    return d3d9emu_strsafe_copy(d, n, s, c);
}
inline HRESULT StringCchCopyNW(STRSAFE_LPWSTR d, size_t n, STRSAFE_LPCWSTR s, size_t c)
{
    return d3d9emu_strsafe_copy(d, n, s, c);
}
inline HRESULT StringCchCatA(STRSAFE_LPSTR d, size_t n, STRSAFE_LPCSTR s)
{
    return d3d9emu_strsafe_cat(d, n, s, D3D9EMU_STRSAFE_ALL);
}
inline HRESULT StringCchCatW(STRSAFE_LPWSTR d, size_t n, STRSAFE_LPCWSTR s)
{
    return d3d9emu_strsafe_cat(d, n, s, D3D9EMU_STRSAFE_ALL);
}
inline HRESULT StringCchCatNA(STRSAFE_LPSTR d, size_t n, STRSAFE_LPCSTR s, size_t c)
{
    return d3d9emu_strsafe_cat(d, n, s, c);
}
inline HRESULT StringCchCatNW(STRSAFE_LPWSTR d, size_t n, STRSAFE_LPCWSTR s, size_t c)
{
    return d3d9emu_strsafe_cat(d, n, s, c);
}
inline HRESULT StringCchVPrintfA(STRSAFE_LPSTR d, size_t n, STRSAFE_LPCSTR f, va_list a)
{
    return d3d9emu_strsafe_vprintf(d, n, f, a);
}
inline HRESULT StringCchVPrintfW(STRSAFE_LPWSTR d, size_t n, STRSAFE_LPCWSTR f, va_list a)
{
    return d3d9emu_strsafe_vprintf(d, n, f, a);
}
inline HRESULT StringCchPrintfA(STRSAFE_LPSTR d, size_t n, STRSAFE_LPCSTR f, ...)
{
    va_list a;
    va_start(a, f);
    const HRESULT hr = StringCchVPrintfA(d, n, f, a);
    va_end(a);
    return hr;
}
inline HRESULT StringCchPrintfW(STRSAFE_LPWSTR d, size_t n, STRSAFE_LPCWSTR f, ...)
{
    va_list a;
    va_start(a, f);
    const HRESULT hr = StringCchVPrintfW(d, n, f, a);
    va_end(a);
    return hr;
}
inline HRESULT StringCchLengthA(STRSAFE_LPCSTR s, size_t max, size_t *length)
{
    return d3d9emu_strsafe_length(s, max, length);
}
inline HRESULT StringCchLengthW(STRSAFE_LPCWSTR s, size_t max, size_t *length)
{
    return d3d9emu_strsafe_length(s, max, length);
}

/* The byte-sized forms: a size in bytes holds size / sizeof(character) characters. */
inline HRESULT StringCbCopyA(STRSAFE_LPSTR d, size_t b, STRSAFE_LPCSTR s) { return StringCchCopyA(d, b, s); }
inline HRESULT StringCbCopyW(STRSAFE_LPWSTR d, size_t b, STRSAFE_LPCWSTR s)
{
    return StringCchCopyW(d, b / sizeof(wchar_t), s);
}
inline HRESULT StringCbCopyNA(STRSAFE_LPSTR d, size_t b, STRSAFE_LPCSTR s, size_t cb)
{
    return StringCchCopyNA(d, b, s, cb);
}
inline HRESULT StringCbCopyNW(STRSAFE_LPWSTR d, size_t b, STRSAFE_LPCWSTR s, size_t cb)
{
    return StringCchCopyNW(d, b / sizeof(wchar_t), s, cb / sizeof(wchar_t));
}
inline HRESULT StringCbCatA(STRSAFE_LPSTR d, size_t b, STRSAFE_LPCSTR s) { return StringCchCatA(d, b, s); }
inline HRESULT StringCbCatW(STRSAFE_LPWSTR d, size_t b, STRSAFE_LPCWSTR s)
{
    return StringCchCatW(d, b / sizeof(wchar_t), s);
}
inline HRESULT StringCbVPrintfA(STRSAFE_LPSTR d, size_t b, STRSAFE_LPCSTR f, va_list a)
{
    return StringCchVPrintfA(d, b, f, a);
}
inline HRESULT StringCbVPrintfW(STRSAFE_LPWSTR d, size_t b, STRSAFE_LPCWSTR f, va_list a)
{
    return StringCchVPrintfW(d, b / sizeof(wchar_t), f, a);
}
inline HRESULT StringCbPrintfA(STRSAFE_LPSTR d, size_t b, STRSAFE_LPCSTR f, ...)
{
    va_list a;
    va_start(a, f);
    const HRESULT hr = StringCbVPrintfA(d, b, f, a);
    va_end(a);
    return hr;
}
inline HRESULT StringCbPrintfW(STRSAFE_LPWSTR d, size_t b, STRSAFE_LPCWSTR f, ...)
{
    va_list a;
    va_start(a, f);
    const HRESULT hr = StringCbVPrintfW(d, b, f, a);
    va_end(a);
    return hr;
}
inline HRESULT StringCbLengthA(STRSAFE_LPCSTR s, size_t max, size_t *length)
{
    return StringCchLengthA(s, max, length);
}
inline HRESULT StringCbLengthW(STRSAFE_LPCWSTR s, size_t max, size_t *length)
{
    size_t n = 0;
    const HRESULT hr = StringCchLengthW(s, max / sizeof(wchar_t), &n);
    if (length) *length = n * sizeof(wchar_t);
    return hr;
}

#define StringCchCopy D3D9EMU_AW(StringCchCopy)
#define StringCchCopyN D3D9EMU_AW(StringCchCopyN)
#define StringCchCat D3D9EMU_AW(StringCchCat)
#define StringCchCatN D3D9EMU_AW(StringCchCatN)
#define StringCchPrintf D3D9EMU_AW(StringCchPrintf)
#define StringCchVPrintf D3D9EMU_AW(StringCchVPrintf)
#define StringCchLength D3D9EMU_AW(StringCchLength)
#define StringCbCopy D3D9EMU_AW(StringCbCopy)
#define StringCbCopyN D3D9EMU_AW(StringCbCopyN)
#define StringCbCat D3D9EMU_AW(StringCbCat)
#define StringCbPrintf D3D9EMU_AW(StringCbPrintf)
#define StringCbVPrintf D3D9EMU_AW(StringCbVPrintf)
#define StringCbLength D3D9EMU_AW(StringCbLength)

#endif /* D3D9EMU_STRSAFE_H */
