// D3DX math against matrices worked out by hand from D3D's row-vector, left-handed rules.
#include <d3dx9.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace {

void expectMatrix(const D3DXMATRIX &m, const float (&e)[16], float tol = 1e-5f)
{
    for (int i = 0; i < 16; ++i) EXPECT_NEAR((&m._11)[i], e[i], tol) << "element _" << (i / 4 + 1) << (i % 4 + 1);
}

} // namespace

TEST(D3DXMath, IdentityAndIsIdentity)
{
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    expectMatrix(m, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    EXPECT_TRUE(D3DXMatrixIsIdentity(&m));
    m._42 = 2;
    EXPECT_FALSE(D3DXMatrixIsIdentity(&m));
}

TEST(D3DXMath, TranslationIsInTheFourthRow)
{
    D3DXMATRIX m;
    D3DXMatrixTranslation(&m, 1, 2, 3);
    expectMatrix(m, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1});
}

TEST(D3DXMath, Scaling)
{
    D3DXMATRIX m;
    D3DXMatrixScaling(&m, 2, 3, 4);
    expectMatrix(m, {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1});
}

TEST(D3DXMath, RotationsFollowTheLeftHandedRowVectorForm)
{
    const float a = 0.3f, c = std::cos(a), s = std::sin(a);
    D3DXMATRIX m;
    D3DXMatrixRotationX(&m, a);
    expectMatrix(m, {1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1});
    D3DXMatrixRotationY(&m, a);
    expectMatrix(m, {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1});
    D3DXMatrixRotationZ(&m, a);
    expectMatrix(m, {c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    // A quarter turn about x takes +y to +z.
    D3DXMatrixRotationX(&m, D3DX_PI / 2);
    D3DXVECTOR3 v(0, 1, 0), r;
    D3DXVec3TransformCoord(&r, &v, &m);
    EXPECT_NEAR(r.x, 0, 1e-6);
    EXPECT_NEAR(r.y, 0, 1e-6);
    EXPECT_NEAR(r.z, 1, 1e-6);
}

TEST(D3DXMath, RotationAxisMatchesTheAxisRotations)
{
    D3DXMATRIX a, b;
    D3DXVECTOR3 y(0, 2, 0); // not unit: D3DX normalises the axis
    D3DXMatrixRotationAxis(&a, &y, 0.7f);
    D3DXMatrixRotationY(&b, 0.7f);
    float e[16];
    std::memcpy(e, &b._11, sizeof e);
    expectMatrix(a, e);
}

TEST(D3DXMath, YawPitchRollIsRollThenPitchThenYaw)
{
    D3DXMATRIX ypr, z, x, y, zx, expected;
    D3DXMatrixRotationYawPitchRoll(&ypr, 0.4f, 0.5f, 0.6f);
    D3DXMatrixRotationZ(&z, 0.6f);
    D3DXMatrixRotationX(&x, 0.5f);
    D3DXMatrixRotationY(&y, 0.4f);
    D3DXMatrixMultiply(&zx, &z, &x);
    D3DXMatrixMultiply(&expected, &zx, &y);
    float e[16];
    std::memcpy(e, &expected._11, sizeof e);
    expectMatrix(ypr, e);
}

TEST(D3DXMath, MultiplyAppliesTheFirstMatrixFirst)
{
    D3DXMATRIX s, t, st;
    D3DXMatrixScaling(&s, 2, 2, 2);
    D3DXMatrixTranslation(&t, 1, 0, 0);
    D3DXMatrixMultiply(&st, &s, &t); // scale, then translate
    expectMatrix(st, {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 0, 0, 1});
    D3DXMATRIX op = s * t;
    EXPECT_TRUE(op == st);
}

TEST(D3DXMath, InverseAndSingular)
{
    D3DXMATRIX t, inv;
    D3DXMatrixTranslation(&t, 1, 2, 3);
    float det = 0;
    ASSERT_EQ(D3DXMatrixInverse(&inv, &det, &t), &inv);
    EXPECT_FLOAT_EQ(det, 1.0f);
    expectMatrix(inv, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -2, -3, 1});
    D3DXMATRIX zero;
    D3DXMatrixScaling(&zero, 0, 1, 1);
    EXPECT_EQ(D3DXMatrixInverse(&inv, &det, &zero), nullptr);
    EXPECT_EQ(det, 0.0f);
}

TEST(D3DXMath, TransposeAndDeterminant)
{
    D3DXMATRIX m(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16), t;
    D3DXMatrixTranspose(&t, &m);
    expectMatrix(t, {1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16});
    D3DXMATRIX s;
    D3DXMatrixScaling(&s, 2, 3, 4);
    EXPECT_FLOAT_EQ(D3DXMatrixDeterminant(&s), 24.0f);
}

TEST(D3DXMath, LookAtLHOfTheTutorialCamera)
{
    // Eye (0, 3, -5) looking at the origin: z = (0, -3, 5)/sqrt(34), x = (1, 0, 0),
    // y = (0, 5, 3)/sqrt(34), and the eye is at distance sqrt(34) along z.
    D3DXVECTOR3 eye(0, 3, -5), at(0, 0, 0), up(0, 1, 0);
    D3DXMATRIX v;
    D3DXMatrixLookAtLH(&v, &eye, &at, &up);
    const float r = std::sqrt(34.0f);
    expectMatrix(v, {1, 0, 0, 0, 0, 5 / r, -3 / r, 0, 0, 3 / r, 5 / r, 0, 0, 0, r, 1});
}

TEST(D3DXMath, LookAtRHMirrorsZ)
{
    D3DXVECTOR3 eye(0, 0, 0), at(0, 0, 1), up(0, 1, 0);
    D3DXMATRIX v;
    D3DXMatrixLookAtRH(&v, &eye, &at, &up);
    expectMatrix(v, {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1});
}

TEST(D3DXMath, PerspectiveFovLHOfTheTutorials)
{
    D3DXMATRIX p;
    D3DXMatrixPerspectiveFovLH(&p, D3DX_PI / 4, 1.0f, 1.0f, 100.0f);
    const float ys = 1.0f / std::tan(D3DX_PI / 8);
    expectMatrix(p, {ys, 0, 0, 0, 0, ys, 0, 0, 0, 0, 100.0f / 99.0f, 1, 0, 0, -100.0f / 99.0f, 0});
    D3DXMatrixPerspectiveFovRH(&p, D3DX_PI / 4, 2.0f, 1.0f, 100.0f);
    expectMatrix(p, {ys / 2, 0, 0, 0, 0, ys, 0, 0, 0, 0, 100.0f / -99.0f, -1, 0, 0, 100.0f / -99.0f, 0});
}

TEST(D3DXMath, PerspectiveLHAndOrtho)
{
    D3DXMATRIX p;
    D3DXMatrixPerspectiveLH(&p, 2, 4, 1, 3);
    expectMatrix(p, {1, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1.5f, 1, 0, 0, -1.5f, 0});
    D3DXMatrixOrthoLH(&p, 4, 2, 1, 3);
    expectMatrix(p, {0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5f, 0, 0, 0, -0.5f, 1});
    D3DXMatrixOrthoRH(&p, 4, 2, 1, 3);
    expectMatrix(p, {0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, -0.5f, 0, 0, 0, -0.5f, 1});
    D3DXMatrixOrthoOffCenterLH(&p, 0, 4, 0, 2, 0, 1);
    expectMatrix(p, {0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -1, 0, 1});
}

TEST(D3DXMath, VectorFunctions)
{
    D3DXVECTOR3 a(1, 2, 3), b(4, 5, 6), r;
    EXPECT_FLOAT_EQ(D3DXVec3Dot(&a, &b), 32.0f);
    D3DXVec3Cross(&r, &a, &b);
    EXPECT_TRUE(r == D3DXVECTOR3(-3, 6, -3));
    EXPECT_FLOAT_EQ(D3DXVec3Length(&a), std::sqrt(14.0f));
    D3DXVec3Normalize(&r, &a);
    EXPECT_NEAR(D3DXVec3Length(&r), 1.0f, 1e-6);
    D3DXVECTOR3 zero(0, 0, 0);
    D3DXVec3Normalize(&r, &zero);
    EXPECT_TRUE(r == zero); // no NaN from a zero vector
    EXPECT_TRUE(a + b == D3DXVECTOR3(5, 7, 9));
    EXPECT_TRUE(2.0f * a == D3DXVECTOR3(2, 4, 6));
}

TEST(D3DXMath, TransformCoordDividesByWAndTransformNormalIgnoresTranslation)
{
    D3DXMATRIX p;
    D3DXMatrixPerspectiveFovLH(&p, D3DX_PI / 2, 1.0f, 1.0f, 10.0f);
    D3DXVECTOR3 v(1, 1, 2), r;
    D3DXVec3TransformCoord(&r, &v, &p);
    EXPECT_NEAR(r.x, 0.5f, 1e-6); // x / z with a 90 degree field of view
    EXPECT_NEAR(r.y, 0.5f, 1e-6);
    D3DXMATRIX t;
    D3DXMatrixTranslation(&t, 5, 5, 5);
    D3DXVec3TransformNormal(&r, &v, &t);
    EXPECT_TRUE(r == v);
    D3DXVECTOR4 h;
    D3DXVec3Transform(&h, &v, &t);
    EXPECT_TRUE(h == D3DXVECTOR4(6, 6, 7, 1));
}

TEST(D3DXMath, QuaternionRotationMatchesMatrixRotation)
{
    D3DXQUATERNION q;
    D3DXVECTOR3 axis(0, 1, 0);
    D3DXQuaternionRotationAxis(&q, &axis, 0.9f);
    EXPECT_NEAR(q.y, std::sin(0.45f), 1e-6);
    EXPECT_NEAR(q.w, std::cos(0.45f), 1e-6);
    D3DXMATRIX a, b;
    D3DXMatrixRotationQuaternion(&a, &q);
    D3DXMatrixRotationY(&b, 0.9f);
    float e[16];
    std::memcpy(e, &b._11, sizeof e);
    expectMatrix(a, e);
    D3DXQUATERNION ypr;
    D3DXQuaternionRotationYawPitchRoll(&ypr, 0.4f, 0.5f, 0.6f);
    D3DXMatrixRotationQuaternion(&a, &ypr);
    D3DXMatrixRotationYawPitchRoll(&b, 0.4f, 0.5f, 0.6f);
    std::memcpy(e, &b._11, sizeof e);
    expectMatrix(a, e);
}

TEST(D3DXMath, AlignedMatrixAndColor)
{
    EXPECT_EQ(alignof(D3DXMATRIXA16), 16u);
    D3DXMATRIXA16 m;
    EXPECT_EQ(reinterpret_cast<uintptr_t>(&m) % 16, 0u);
    D3DXCOLOR c(0xff804020);
    EXPECT_NEAR(c.r, 128 / 255.0f, 1e-6);
    EXPECT_EQ(DWORD(c), 0xff804020u);
    EXPECT_EQ(DWORD(D3DXCOLOR(2.0f, -1.0f, 0.5f, 1.0f)), 0xffff0080u); // clamped, rounded
}

TEST(D3DXMath, ToRadian)
{
    EXPECT_NEAR(D3DXToRadian(180.0f), D3DX_PI, 1e-6);
}

// MSVC takes the address of a temporary, and legacy code does it everywhere; the temporary
// lives to the end of the full expression, so the call sees the values it was given.
TEST(D3DXMath, TheAddressOfATemporaryAsMsvcAllows)
{
    D3DXMATRIX fromTemporaries, fromNamed;
    D3DXMatrixLookAtLH(&fromTemporaries, &D3DXVECTOR3(0.0f, 3.0f, -5.0f), &D3DXVECTOR3(0.0f, 0.0f, 0.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    const D3DXVECTOR3 eye(0.0f, 3.0f, -5.0f), at(0.0f, 0.0f, 0.0f), up(0.0f, 1.0f, 0.0f);
    D3DXMatrixLookAtLH(&fromNamed, &eye, &at, &up);
    EXPECT_EQ(std::memcmp(&fromTemporaries, &fromNamed, sizeof(D3DXMATRIX)), 0);

    D3DXMATRIX product;
    D3DXMatrixMultiply(&product, &D3DXMATRIX(fromNamed), &D3DXMATRIXA16(fromNamed));
    D3DXMATRIX expected;
    D3DXMatrixMultiply(&expected, &fromNamed, &fromNamed);
    EXPECT_EQ(std::memcmp(&product, &expected, sizeof(D3DXMATRIX)), 0);
    D3DXVECTOR4 v;
    D3DXVec4Transform(&v, &D3DXVECTOR4(1.0f, 2.0f, 3.0f, 1.0f), &fromNamed);
    EXPECT_NE(v.w, 0.0f);
    const D3DXCOLOR *c = &D3DXCOLOR(1.0f, 0.5f, 0.25f, 1.0f);
    (void)c; // compiles; the pointer dangles after this statement, as on MSVC
    D3DXVECTOR3 lvalue(1.0f, 2.0f, 3.0f);
    EXPECT_EQ(&lvalue.x, reinterpret_cast<float *>(&lvalue)); // & of an lvalue is the built-in one
}

TEST(D3dxMath, Planes)
{
    // y = 2, facing +y, from three points (wound so that the normal is +y).
    D3DXPLANE p;
    const D3DXVECTOR3 a(0, 2, 0), b(0, 2, 1), c(1, 2, 0);
    D3DXPlaneFromPoints(&p, &a, &b, &c);
    EXPECT_NEAR(p.b, 1.0f, 1e-6f);
    EXPECT_NEAR(p.d, -2.0f, 1e-6f);
    const D3DXVECTOR3 above(3, 5, -1);
    EXPECT_NEAR(D3DXPlaneDotCoord(&p, &above), 3.0f, 1e-6f);
    EXPECT_NEAR(D3DXPlaneDotNormal(&p, &above), 5.0f, 1e-6f);
    D3DXPLANE scaled(0, 4, 0, -8), unit;
    D3DXPlaneNormalize(&unit, &scaled);
    EXPECT_EQ(unit, D3DXPLANE(0, 1, 0, -2));
    D3DXPLANE zero(0, 0, 0, 5);
    D3DXPlaneNormalize(&unit, &zero);
    EXPECT_EQ(unit, D3DXPLANE(0, 0, 0, 0));
    // Reflection: (3, 5, -1) mirrors to (3, -1, -1); the matrix is its own inverse.
    D3DXMATRIX r, rr;
    D3DXMatrixReflect(&r, &scaled); // normalised first
    D3DXVECTOR3 mirrored;
    D3DXVec3TransformCoord(&mirrored, &above, &r);
    EXPECT_NEAR(mirrored.x, 3.0f, 1e-5f);
    EXPECT_NEAR(mirrored.y, -1.0f, 1e-5f);
    EXPECT_NEAR(mirrored.z, -1.0f, 1e-5f);
    D3DXMatrixMultiply(&rr, &r, &r);
    EXPECT_TRUE(D3DXMatrixIsIdentity(&rr));
    // A shadow from a point light at (0, 10, 0): (3, 5, -1) lands on y = 2 on the ray from it.
    D3DXMATRIX s;
    const D3DXVECTOR4 light(0, 10, 0, 1);
    D3DXMatrixShadow(&s, &light, &p);
    D3DXVECTOR3 shadow;
    D3DXVec3TransformCoord(&shadow, &above, &s);
    EXPECT_NEAR(shadow.y, 2.0f, 1e-5f);
    EXPECT_NEAR(shadow.x, 3.0f * 8.0f / 5.0f, 1e-5f); // 8 below the light where the point is 5 below
    // The line from (1, 0, 0) to (1, 4, 0) meets it at (1, 2, 0); a parallel one never does.
    D3DXVECTOR3 hit;
    const D3DXVECTOR3 v1(1, 0, 0), v2(1, 4, 0), v3(5, 0, 0);
    ASSERT_TRUE(D3DXPlaneIntersectLine(&hit, &p, &v1, &v2));
    EXPECT_NEAR(hit.y, 2.0f, 1e-6f);
    EXPECT_EQ(D3DXPlaneIntersectLine(&hit, &p, &v1, &v3), nullptr);
    // Moved up by 3: the plane through the inverse transpose of the translation is y = 5.
    D3DXMATRIX t, inverse, it;
    D3DXMatrixTranslation(&t, 0, 3, 0);
    D3DXMatrixInverse(&inverse, nullptr, &t);
    D3DXMatrixTranspose(&it, &inverse);
    D3DXPLANE moved;
    D3DXPlaneTransform(&moved, &p, &it);
    EXPECT_NEAR(moved.d, -5.0f, 1e-5f);
}
