/* D3DX math: vectors, matrices, quaternions and colours with D3D's conventions
 * (row vectors, v' = v * M; left-handed helpers named LH). The operators are inline
 * here; the functions live in the d3d9emu library, which implements them on GLM. */
#ifndef D3D9EMU_D3DX9MATH_H
#define D3D9EMU_D3DX9MATH_H

#include "d3d9.h"

/* As the Windows SDK's, so that programs using sinf and cosf compile without <math.h>. */
#include <math.h>

#define D3DX_PI ((FLOAT)3.141592654f)
#define D3DX_1BYPI ((FLOAT)0.318309886f)
#define D3DXToRadian(degree) ((degree) * (D3DX_PI / 180.0f))
#define D3DXToDegree(radian) ((radian) * (180.0f / D3DX_PI))

/* MSVC lets a program take the address of a temporary, as in
 * D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0, 3, -5), ...); so do these types from C++11 on.
 * The temporary lives to the end of the full expression, as on MSVC. */
#if __cplusplus >= 201103L
#define D3D9EMU_ADDRESS_OF_TEMPORARY(T) \
    T *operator&() && { return this; }
#else
#define D3D9EMU_ADDRESS_OF_TEMPORARY(T)
#endif

struct D3DXVECTOR2 {
    D3D9EMU_ADDRESS_OF_TEMPORARY(D3DXVECTOR2)
    FLOAT x, y;

    D3DXVECTOR2() {}
    D3DXVECTOR2(const FLOAT *p) : x(p[0]), y(p[1]) {}
    D3DXVECTOR2(FLOAT fx, FLOAT fy) : x(fx), y(fy) {}

    operator FLOAT *() { return &x; }
    operator const FLOAT *() const { return &x; }

    D3DXVECTOR2 &operator+=(const D3DXVECTOR2 &v) { x += v.x; y += v.y; return *this; }
    D3DXVECTOR2 &operator-=(const D3DXVECTOR2 &v) { x -= v.x; y -= v.y; return *this; }
    D3DXVECTOR2 &operator*=(FLOAT f) { x *= f; y *= f; return *this; }
    D3DXVECTOR2 &operator/=(FLOAT f) { x /= f; y /= f; return *this; }
    D3DXVECTOR2 operator+() const { return *this; }
    D3DXVECTOR2 operator-() const { return D3DXVECTOR2(-x, -y); }
    D3DXVECTOR2 operator+(const D3DXVECTOR2 &v) const { return D3DXVECTOR2(x + v.x, y + v.y); }
    D3DXVECTOR2 operator-(const D3DXVECTOR2 &v) const { return D3DXVECTOR2(x - v.x, y - v.y); }
    D3DXVECTOR2 operator*(FLOAT f) const { return D3DXVECTOR2(x * f, y * f); }
    D3DXVECTOR2 operator/(FLOAT f) const { return D3DXVECTOR2(x / f, y / f); }
    friend D3DXVECTOR2 operator*(FLOAT f, const D3DXVECTOR2 &v) { return v * f; }
    bool operator==(const D3DXVECTOR2 &v) const { return x == v.x && y == v.y; }
    bool operator!=(const D3DXVECTOR2 &v) const { return !(*this == v); }
};

struct D3DXVECTOR3 : public D3DVECTOR {
    D3D9EMU_ADDRESS_OF_TEMPORARY(D3DXVECTOR3)
    D3DXVECTOR3() {}
    D3DXVECTOR3(const FLOAT *p) { x = p[0]; y = p[1]; z = p[2]; }
    D3DXVECTOR3(const D3DVECTOR &v) { x = v.x; y = v.y; z = v.z; }
    D3DXVECTOR3(FLOAT fx, FLOAT fy, FLOAT fz) { x = fx; y = fy; z = fz; }

    operator FLOAT *() { return &x; }
    operator const FLOAT *() const { return &x; }

    D3DXVECTOR3 &operator+=(const D3DXVECTOR3 &v) { x += v.x; y += v.y; z += v.z; return *this; }
    D3DXVECTOR3 &operator-=(const D3DXVECTOR3 &v) { x -= v.x; y -= v.y; z -= v.z; return *this; }
    D3DXVECTOR3 &operator*=(FLOAT f) { x *= f; y *= f; z *= f; return *this; }
    D3DXVECTOR3 &operator/=(FLOAT f) { x /= f; y /= f; z /= f; return *this; }
    D3DXVECTOR3 operator+() const { return *this; }
    D3DXVECTOR3 operator-() const { return D3DXVECTOR3(-x, -y, -z); }
    D3DXVECTOR3 operator+(const D3DXVECTOR3 &v) const { return D3DXVECTOR3(x + v.x, y + v.y, z + v.z); }
    D3DXVECTOR3 operator-(const D3DXVECTOR3 &v) const { return D3DXVECTOR3(x - v.x, y - v.y, z - v.z); }
    D3DXVECTOR3 operator*(FLOAT f) const { return D3DXVECTOR3(x * f, y * f, z * f); }
    D3DXVECTOR3 operator/(FLOAT f) const { return D3DXVECTOR3(x / f, y / f, z / f); }
    friend D3DXVECTOR3 operator*(FLOAT f, const D3DXVECTOR3 &v) { return v * f; }
    bool operator==(const D3DXVECTOR3 &v) const { return x == v.x && y == v.y && z == v.z; }
    bool operator!=(const D3DXVECTOR3 &v) const { return !(*this == v); }
};

struct D3DXVECTOR4 {
    D3D9EMU_ADDRESS_OF_TEMPORARY(D3DXVECTOR4)
    FLOAT x, y, z, w;

    D3DXVECTOR4() {}
    D3DXVECTOR4(const FLOAT *p) : x(p[0]), y(p[1]), z(p[2]), w(p[3]) {}
    D3DXVECTOR4(const D3DVECTOR &v, FLOAT fw) : x(v.x), y(v.y), z(v.z), w(fw) {}
    D3DXVECTOR4(FLOAT fx, FLOAT fy, FLOAT fz, FLOAT fw) : x(fx), y(fy), z(fz), w(fw) {}

    operator FLOAT *() { return &x; }
    operator const FLOAT *() const { return &x; }

    D3DXVECTOR4 &operator+=(const D3DXVECTOR4 &v) { x += v.x; y += v.y; z += v.z; w += v.w; return *this; }
    D3DXVECTOR4 &operator-=(const D3DXVECTOR4 &v) { x -= v.x; y -= v.y; z -= v.z; w -= v.w; return *this; }
    D3DXVECTOR4 &operator*=(FLOAT f) { x *= f; y *= f; z *= f; w *= f; return *this; }
    D3DXVECTOR4 &operator/=(FLOAT f) { x /= f; y /= f; z /= f; w /= f; return *this; }
    D3DXVECTOR4 operator+() const { return *this; }
    D3DXVECTOR4 operator-() const { return D3DXVECTOR4(-x, -y, -z, -w); }
    D3DXVECTOR4 operator+(const D3DXVECTOR4 &v) const { return D3DXVECTOR4(x + v.x, y + v.y, z + v.z, w + v.w); }
    D3DXVECTOR4 operator-(const D3DXVECTOR4 &v) const { return D3DXVECTOR4(x - v.x, y - v.y, z - v.z, w - v.w); }
    D3DXVECTOR4 operator*(FLOAT f) const { return D3DXVECTOR4(x * f, y * f, z * f, w * f); }
    D3DXVECTOR4 operator/(FLOAT f) const { return D3DXVECTOR4(x / f, y / f, z / f, w / f); }
    friend D3DXVECTOR4 operator*(FLOAT f, const D3DXVECTOR4 &v) { return v * f; }
    bool operator==(const D3DXVECTOR4 &v) const { return x == v.x && y == v.y && z == v.z && w == v.w; }
    bool operator!=(const D3DXVECTOR4 &v) const { return !(*this == v); }
};

struct D3DXMATRIX;
extern "C" D3DXMATRIX *WINAPI D3DXMatrixMultiply(D3DXMATRIX *pOut, const D3DXMATRIX *pM1, const D3DXMATRIX *pM2);

struct D3DXMATRIX : public D3DMATRIX {
    D3D9EMU_ADDRESS_OF_TEMPORARY(D3DXMATRIX)
    D3DXMATRIX() {}
    D3DXMATRIX(const FLOAT *p) { memcpy(&_11, p, sizeof(D3DMATRIX)); }
    D3DXMATRIX(const D3DMATRIX &mat) { memcpy(&_11, &mat, sizeof(D3DMATRIX)); }
    D3DXMATRIX(FLOAT f11, FLOAT f12, FLOAT f13, FLOAT f14, FLOAT f21, FLOAT f22, FLOAT f23, FLOAT f24,
               FLOAT f31, FLOAT f32, FLOAT f33, FLOAT f34, FLOAT f41, FLOAT f42, FLOAT f43, FLOAT f44)
    {
        _11 = f11; _12 = f12; _13 = f13; _14 = f14;
        _21 = f21; _22 = f22; _23 = f23; _24 = f24;
        _31 = f31; _32 = f32; _33 = f33; _34 = f34;
        _41 = f41; _42 = f42; _43 = f43; _44 = f44;
    }

    FLOAT &operator()(UINT row, UINT col) { return m[row][col]; }
    FLOAT operator()(UINT row, UINT col) const { return m[row][col]; }
    operator FLOAT *() { return &_11; }
    operator const FLOAT *() const { return &_11; }

    D3DXMATRIX &operator*=(const D3DXMATRIX &mat) { D3DXMatrixMultiply(this, this, &mat); return *this; }
    D3DXMATRIX &operator+=(const D3DXMATRIX &mat)
    {
        for (int i = 0; i < 16; ++i) (&_11)[i] += (&mat._11)[i];
        return *this;
    }
    D3DXMATRIX &operator-=(const D3DXMATRIX &mat)
    {
        for (int i = 0; i < 16; ++i) (&_11)[i] -= (&mat._11)[i];
        return *this;
    }
    D3DXMATRIX &operator*=(FLOAT f)
    {
        for (int i = 0; i < 16; ++i) (&_11)[i] *= f;
        return *this;
    }
    D3DXMATRIX &operator/=(FLOAT f) { return *this *= 1.0f / f; }
    D3DXMATRIX operator+() const { return *this; }
    D3DXMATRIX operator-() const { D3DXMATRIX r(*this); return r *= -1.0f; }
    D3DXMATRIX operator*(const D3DXMATRIX &mat) const { D3DXMATRIX r; D3DXMatrixMultiply(&r, this, &mat); return r; }
    D3DXMATRIX operator+(const D3DXMATRIX &mat) const { D3DXMATRIX r(*this); return r += mat; }
    D3DXMATRIX operator-(const D3DXMATRIX &mat) const { D3DXMATRIX r(*this); return r -= mat; }
    D3DXMATRIX operator*(FLOAT f) const { D3DXMATRIX r(*this); return r *= f; }
    D3DXMATRIX operator/(FLOAT f) const { D3DXMATRIX r(*this); return r /= f; }
    friend D3DXMATRIX operator*(FLOAT f, const D3DXMATRIX &mat) { return mat * f; }
    bool operator==(const D3DXMATRIX &mat) const { return memcmp(&_11, &mat._11, sizeof(D3DMATRIX)) == 0; }
    bool operator!=(const D3DXMATRIX &mat) const { return !(*this == mat); }
};

/* The 16-byte-aligned matrix the SDK samples declare on the stack. */
struct __attribute__((aligned(16))) D3DXMATRIXA16 : public D3DXMATRIX {
    D3DXMATRIXA16() {}
    D3DXMATRIXA16(const FLOAT *p) : D3DXMATRIX(p) {}
    D3DXMATRIXA16(const D3DMATRIX &mat) : D3DXMATRIX(mat) {}
    D3DXMATRIXA16(FLOAT f11, FLOAT f12, FLOAT f13, FLOAT f14, FLOAT f21, FLOAT f22, FLOAT f23, FLOAT f24,
                  FLOAT f31, FLOAT f32, FLOAT f33, FLOAT f34, FLOAT f41, FLOAT f42, FLOAT f43, FLOAT f44)
        : D3DXMATRIX(f11, f12, f13, f14, f21, f22, f23, f24, f31, f32, f33, f34, f41, f42, f43, f44) {}
    D3DXMATRIXA16 &operator=(const D3DXMATRIX &mat) { memcpy(&_11, &mat, sizeof(D3DMATRIX)); return *this; }
};
typedef D3DXMATRIX *LPD3DXMATRIX;
typedef D3DXMATRIXA16 *LPD3DXMATRIXA16;

struct D3DXQUATERNION {
    D3D9EMU_ADDRESS_OF_TEMPORARY(D3DXQUATERNION)
    FLOAT x, y, z, w;

    D3DXQUATERNION() {}
    D3DXQUATERNION(const FLOAT *p) : x(p[0]), y(p[1]), z(p[2]), w(p[3]) {}
    D3DXQUATERNION(FLOAT fx, FLOAT fy, FLOAT fz, FLOAT fw) : x(fx), y(fy), z(fz), w(fw) {}

    operator FLOAT *() { return &x; }
    operator const FLOAT *() const { return &x; }

    D3DXQUATERNION &operator+=(const D3DXQUATERNION &q) { x += q.x; y += q.y; z += q.z; w += q.w; return *this; }
    D3DXQUATERNION &operator-=(const D3DXQUATERNION &q) { x -= q.x; y -= q.y; z -= q.z; w -= q.w; return *this; }
    D3DXQUATERNION &operator*=(FLOAT f) { x *= f; y *= f; z *= f; w *= f; return *this; }
    D3DXQUATERNION &operator/=(FLOAT f) { x /= f; y /= f; z /= f; w /= f; return *this; }
    D3DXQUATERNION operator+() const { return *this; }
    D3DXQUATERNION operator-() const { return D3DXQUATERNION(-x, -y, -z, -w); }
    D3DXQUATERNION operator+(const D3DXQUATERNION &q) const
    {
        return D3DXQUATERNION(x + q.x, y + q.y, z + q.z, w + q.w);
    }
    D3DXQUATERNION operator-(const D3DXQUATERNION &q) const
    {
        return D3DXQUATERNION(x - q.x, y - q.y, z - q.z, w - q.w);
    }
    D3DXQUATERNION operator*(FLOAT f) const { return D3DXQUATERNION(x * f, y * f, z * f, w * f); }
    D3DXQUATERNION operator/(FLOAT f) const { return D3DXQUATERNION(x / f, y / f, z / f, w / f); }
    friend D3DXQUATERNION operator*(FLOAT f, const D3DXQUATERNION &q) { return q * f; }
    bool operator==(const D3DXQUATERNION &q) const { return x == q.x && y == q.y && z == q.z && w == q.w; }
    bool operator!=(const D3DXQUATERNION &q) const { return !(*this == q); }
};

/* A plane a x + b y + c z + d = 0; (a, b, c) is its normal. */
struct D3DXPLANE {
    D3D9EMU_ADDRESS_OF_TEMPORARY(D3DXPLANE)
    FLOAT a, b, c, d;

    D3DXPLANE() {}
    D3DXPLANE(const FLOAT *p) : a(p[0]), b(p[1]), c(p[2]), d(p[3]) {}
    D3DXPLANE(FLOAT fa, FLOAT fb, FLOAT fc, FLOAT fd) : a(fa), b(fb), c(fc), d(fd) {}

    operator FLOAT *() { return &a; }
    operator const FLOAT *() const { return &a; }

    D3DXPLANE &operator*=(FLOAT f) { a *= f; b *= f; c *= f; d *= f; return *this; }
    D3DXPLANE &operator/=(FLOAT f) { a /= f; b /= f; c /= f; d /= f; return *this; }
    D3DXPLANE operator+() const { return *this; }
    D3DXPLANE operator-() const { return D3DXPLANE(-a, -b, -c, -d); }
    D3DXPLANE operator*(FLOAT f) const { return D3DXPLANE(a * f, b * f, c * f, d * f); }
    D3DXPLANE operator/(FLOAT f) const { return D3DXPLANE(a / f, b / f, c / f, d / f); }
    friend D3DXPLANE operator*(FLOAT f, const D3DXPLANE &p) { return p * f; }
    bool operator==(const D3DXPLANE &p) const { return a == p.a && b == p.b && c == p.c && d == p.d; }
    bool operator!=(const D3DXPLANE &p) const { return !(*this == p); }
};

struct D3DXCOLOR {
    D3D9EMU_ADDRESS_OF_TEMPORARY(D3DXCOLOR)
    FLOAT r, g, b, a;

    D3DXCOLOR() {}
    D3DXCOLOR(DWORD argb)
        : r(((argb >> 16) & 0xff) / 255.0f), g(((argb >> 8) & 0xff) / 255.0f), b((argb & 0xff) / 255.0f),
          a(((argb >> 24) & 0xff) / 255.0f) {}
    D3DXCOLOR(const FLOAT *p) : r(p[0]), g(p[1]), b(p[2]), a(p[3]) {}
    D3DXCOLOR(const D3DCOLORVALUE &c) : r(c.r), g(c.g), b(c.b), a(c.a) {}
    D3DXCOLOR(FLOAT fr, FLOAT fg, FLOAT fb, FLOAT fa) : r(fr), g(fg), b(fb), a(fa) {}

    /* To a D3DCOLOR: each channel clamped to [0, 1] and rounded to 8 bits. */
    operator DWORD() const
    {
        return ((DWORD)ToByte(a) << 24) | ((DWORD)ToByte(r) << 16) | ((DWORD)ToByte(g) << 8) | (DWORD)ToByte(b);
    }
    operator FLOAT *() { return &r; }
    operator const FLOAT *() const { return &r; }
    operator D3DCOLORVALUE *() { return (D3DCOLORVALUE *)&r; }
    operator const D3DCOLORVALUE *() const { return (const D3DCOLORVALUE *)&r; }
    operator D3DCOLORVALUE &() { return *(D3DCOLORVALUE *)&r; }
    operator const D3DCOLORVALUE &() const { return *(const D3DCOLORVALUE *)&r; }

    D3DXCOLOR &operator+=(const D3DXCOLOR &c) { r += c.r; g += c.g; b += c.b; a += c.a; return *this; }
    D3DXCOLOR &operator-=(const D3DXCOLOR &c) { r -= c.r; g -= c.g; b -= c.b; a -= c.a; return *this; }
    D3DXCOLOR &operator*=(FLOAT f) { r *= f; g *= f; b *= f; a *= f; return *this; }
    D3DXCOLOR &operator/=(FLOAT f) { r /= f; g /= f; b /= f; a /= f; return *this; }
    D3DXCOLOR operator+() const { return *this; }
    D3DXCOLOR operator-() const { return D3DXCOLOR(-r, -g, -b, -a); }
    D3DXCOLOR operator+(const D3DXCOLOR &c) const { return D3DXCOLOR(r + c.r, g + c.g, b + c.b, a + c.a); }
    D3DXCOLOR operator-(const D3DXCOLOR &c) const { return D3DXCOLOR(r - c.r, g - c.g, b - c.b, a - c.a); }
    D3DXCOLOR operator*(FLOAT f) const { return D3DXCOLOR(r * f, g * f, b * f, a * f); }
    D3DXCOLOR operator/(FLOAT f) const { return D3DXCOLOR(r / f, g / f, b / f, a / f); }
    friend D3DXCOLOR operator*(FLOAT f, const D3DXCOLOR &c) { return c * f; }
    bool operator==(const D3DXCOLOR &c) const { return r == c.r && g == c.g && b == c.b && a == c.a; }
    bool operator!=(const D3DXCOLOR &c) const { return !(*this == c); }

private:
    static unsigned ToByte(FLOAT f)
    {
        if (!(f > 0.0f)) return 0; /* also NaN */
        if (f >= 1.0f) return 255;
        return (unsigned)(f * 255.0f + 0.5f);
    }
};

extern "C" {

/* Vectors */
FLOAT WINAPI D3DXVec2Length(const D3DXVECTOR2 *pV);
FLOAT WINAPI D3DXVec2Dot(const D3DXVECTOR2 *pV1, const D3DXVECTOR2 *pV2);
D3DXVECTOR2 *WINAPI D3DXVec2Normalize(D3DXVECTOR2 *pOut, const D3DXVECTOR2 *pV);

FLOAT WINAPI D3DXVec3Length(const D3DXVECTOR3 *pV);
FLOAT WINAPI D3DXVec3LengthSq(const D3DXVECTOR3 *pV);
FLOAT WINAPI D3DXVec3Dot(const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2);
D3DXVECTOR3 *WINAPI D3DXVec3Cross(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2);
D3DXVECTOR3 *WINAPI D3DXVec3Add(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2);
D3DXVECTOR3 *WINAPI D3DXVec3Subtract(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2);
D3DXVECTOR3 *WINAPI D3DXVec3Scale(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV, FLOAT s);
D3DXVECTOR3 *WINAPI D3DXVec3Lerp(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2, FLOAT s);
D3DXVECTOR3 *WINAPI D3DXVec3Minimize(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2);
D3DXVECTOR3 *WINAPI D3DXVec3Maximize(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2);
D3DXVECTOR3 *WINAPI D3DXVec3Normalize(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV);
D3DXVECTOR4 *WINAPI D3DXVec3Transform(D3DXVECTOR4 *pOut, const D3DXVECTOR3 *pV, const D3DXMATRIX *pM);
D3DXVECTOR3 *WINAPI D3DXVec3TransformCoord(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV, const D3DXMATRIX *pM);
D3DXVECTOR3 *WINAPI D3DXVec3TransformNormal(D3DXVECTOR3 *pOut, const D3DXVECTOR3 *pV, const D3DXMATRIX *pM);

FLOAT WINAPI D3DXVec4Length(const D3DXVECTOR4 *pV);
FLOAT WINAPI D3DXVec4Dot(const D3DXVECTOR4 *pV1, const D3DXVECTOR4 *pV2);
D3DXVECTOR4 *WINAPI D3DXVec4Normalize(D3DXVECTOR4 *pOut, const D3DXVECTOR4 *pV);
D3DXVECTOR4 *WINAPI D3DXVec4Transform(D3DXVECTOR4 *pOut, const D3DXVECTOR4 *pV, const D3DXMATRIX *pM);

/* Matrices */
D3DXMATRIX *WINAPI D3DXMatrixIdentity(D3DXMATRIX *pOut);
BOOL WINAPI D3DXMatrixIsIdentity(const D3DXMATRIX *pM);
FLOAT WINAPI D3DXMatrixDeterminant(const D3DXMATRIX *pM);
D3DXMATRIX *WINAPI D3DXMatrixMultiplyTranspose(D3DXMATRIX *pOut, const D3DXMATRIX *pM1, const D3DXMATRIX *pM2);
D3DXMATRIX *WINAPI D3DXMatrixTranspose(D3DXMATRIX *pOut, const D3DXMATRIX *pM);
/* Returns NULL, leaving pOut untouched, when pM is singular. */
D3DXMATRIX *WINAPI D3DXMatrixInverse(D3DXMATRIX *pOut, FLOAT *pDeterminant, const D3DXMATRIX *pM);
D3DXMATRIX *WINAPI D3DXMatrixScaling(D3DXMATRIX *pOut, FLOAT sx, FLOAT sy, FLOAT sz);
D3DXMATRIX *WINAPI D3DXMatrixTranslation(D3DXMATRIX *pOut, FLOAT x, FLOAT y, FLOAT z);
D3DXMATRIX *WINAPI D3DXMatrixRotationX(D3DXMATRIX *pOut, FLOAT Angle);
D3DXMATRIX *WINAPI D3DXMatrixRotationY(D3DXMATRIX *pOut, FLOAT Angle);
D3DXMATRIX *WINAPI D3DXMatrixRotationZ(D3DXMATRIX *pOut, FLOAT Angle);
D3DXMATRIX *WINAPI D3DXMatrixRotationAxis(D3DXMATRIX *pOut, const D3DXVECTOR3 *pV, FLOAT Angle);
D3DXMATRIX *WINAPI D3DXMatrixRotationQuaternion(D3DXMATRIX *pOut, const D3DXQUATERNION *pQ);
D3DXMATRIX *WINAPI D3DXMatrixRotationYawPitchRoll(D3DXMATRIX *pOut, FLOAT Yaw, FLOAT Pitch, FLOAT Roll);
D3DXMATRIX *WINAPI D3DXMatrixLookAtLH(D3DXMATRIX *pOut, const D3DXVECTOR3 *pEye, const D3DXVECTOR3 *pAt,
                                      const D3DXVECTOR3 *pUp);
D3DXMATRIX *WINAPI D3DXMatrixLookAtRH(D3DXMATRIX *pOut, const D3DXVECTOR3 *pEye, const D3DXVECTOR3 *pAt,
                                      const D3DXVECTOR3 *pUp);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovLH(D3DXMATRIX *pOut, FLOAT fovy, FLOAT Aspect, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovRH(D3DXMATRIX *pOut, FLOAT fovy, FLOAT Aspect, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveLH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveRH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoLH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoRH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                              FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                              FLOAT zf);

/* Quaternions */
D3DXQUATERNION *WINAPI D3DXQuaternionIdentity(D3DXQUATERNION *pOut);
D3DXQUATERNION *WINAPI D3DXQuaternionNormalize(D3DXQUATERNION *pOut, const D3DXQUATERNION *pQ);
D3DXQUATERNION *WINAPI D3DXQuaternionMultiply(D3DXQUATERNION *pOut, const D3DXQUATERNION *pQ1,
                                              const D3DXQUATERNION *pQ2);
D3DXQUATERNION *WINAPI D3DXQuaternionRotationAxis(D3DXQUATERNION *pOut, const D3DXVECTOR3 *pV, FLOAT Angle);
D3DXQUATERNION *WINAPI D3DXQuaternionRotationYawPitchRoll(D3DXQUATERNION *pOut, FLOAT Yaw, FLOAT Pitch,
                                                          FLOAT Roll);
D3DXQUATERNION *WINAPI D3DXQuaternionSlerp(D3DXQUATERNION *pOut, const D3DXQUATERNION *pQ1,
                                           const D3DXQUATERNION *pQ2, FLOAT t);

/* Colours */
D3DXCOLOR *WINAPI D3DXColorModulate(D3DXCOLOR *pOut, const D3DXCOLOR *pC1, const D3DXCOLOR *pC2);
D3DXCOLOR *WINAPI D3DXColorLerp(D3DXCOLOR *pOut, const D3DXCOLOR *pC1, const D3DXCOLOR *pC2, FLOAT s);

/* Planes: (a, b, c, d) . (x, y, z, w); with w = 1 (DotCoord) and w = 0 (DotNormal). */
FLOAT WINAPI D3DXPlaneDot(const D3DXPLANE *pP, const D3DXVECTOR4 *pV);
FLOAT WINAPI D3DXPlaneDotCoord(const D3DXPLANE *pP, const D3DXVECTOR3 *pV);
FLOAT WINAPI D3DXPlaneDotNormal(const D3DXPLANE *pP, const D3DXVECTOR3 *pV);
D3DXPLANE *WINAPI D3DXPlaneScale(D3DXPLANE *pOut, const D3DXPLANE *pP, FLOAT s);
/* Divided by the length of (a, b, c); all zero when that is 0. */
D3DXPLANE *WINAPI D3DXPlaneNormalize(D3DXPLANE *pOut, const D3DXPLANE *pP);
D3DXPLANE *WINAPI D3DXPlaneFromPointNormal(D3DXPLANE *pOut, const D3DXVECTOR3 *pPoint, const D3DXVECTOR3 *pNormal);
/* Through three points, its normal (v2 - v1) x (v3 - v1) normalised. */
D3DXPLANE *WINAPI D3DXPlaneFromPoints(D3DXPLANE *pOut, const D3DXVECTOR3 *pV1, const D3DXVECTOR3 *pV2,
                                      const D3DXVECTOR3 *pV3);
/* The plane as a row vector times M (M: the inverse transpose of the points' transform). */
D3DXPLANE *WINAPI D3DXPlaneTransform(D3DXPLANE *pOut, const D3DXPLANE *pP, const D3DXMATRIX *pM);
/* Where the line through v1 and v2 meets the plane; NULL when it is parallel. */
D3DXVECTOR3 *WINAPI D3DXPlaneIntersectLine(D3DXVECTOR3 *pOut, const D3DXPLANE *pP, const D3DXVECTOR3 *pV1,
                                           const D3DXVECTOR3 *pV2);
/* The reflection in the (normalised) plane. */
D3DXMATRIX *WINAPI D3DXMatrixReflect(D3DXMATRIX *pOut, const D3DXPLANE *pPlane);
/* Flattens geometry onto the plane as seen from the light (w = 0: a direction, 1: a point). */
D3DXMATRIX *WINAPI D3DXMatrixShadow(D3DXMATRIX *pOut, const D3DXVECTOR4 *pLight, const D3DXPLANE *pPlane);

} /* extern "C" */

/* A stack of matrices, as hierarchies are drawn: the top starts as the identity; Push
 * duplicates it, Pop drops it (popping the last one leaves the identity). The plain calls
 * multiply the top by the new matrix on the right (top * M), the Local ones on the left
 * (M * top). */
extern "C" const GUID IID_ID3DXMatrixStack;

struct ID3DXMatrixStack : public IUnknown {
    virtual HRESULT STDMETHODCALLTYPE Pop() = 0;
    virtual HRESULT STDMETHODCALLTYPE Push() = 0;
    virtual HRESULT STDMETHODCALLTYPE LoadIdentity() = 0;
    virtual HRESULT STDMETHODCALLTYPE LoadMatrix(const D3DXMATRIX *pM) = 0;
    virtual HRESULT STDMETHODCALLTYPE MultMatrix(const D3DXMATRIX *pM) = 0;
    virtual HRESULT STDMETHODCALLTYPE MultMatrixLocal(const D3DXMATRIX *pM) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateAxis(const D3DXVECTOR3 *pV, FLOAT Angle) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateAxisLocal(const D3DXVECTOR3 *pV, FLOAT Angle) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateYawPitchRoll(FLOAT Yaw, FLOAT Pitch, FLOAT Roll) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateYawPitchRollLocal(FLOAT Yaw, FLOAT Pitch, FLOAT Roll) = 0;
    virtual HRESULT STDMETHODCALLTYPE Scale(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual HRESULT STDMETHODCALLTYPE ScaleLocal(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual HRESULT STDMETHODCALLTYPE Translate(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual HRESULT STDMETHODCALLTYPE TranslateLocal(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual D3DXMATRIX *STDMETHODCALLTYPE GetTop() = 0;
};
typedef ID3DXMatrixStack *LPD3DXMATRIXSTACK;

extern "C" HRESULT WINAPI D3DXCreateMatrixStack(DWORD Flags, LPD3DXMATRIXSTACK *ppStack);

#endif /* D3D9EMU_D3DX9MATH_H */
