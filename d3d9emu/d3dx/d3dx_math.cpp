// D3DX math on GLM.
//
// A D3DXMATRIX is row-major with row vectors (v' = v * M). GLM is column-major with
// column vectors (v' = M * v). Read as GLM, the 16 floats of a D3D matrix M are GLM's
// M^T, which is exactly the column-vector form of the same transform. So the memory of
// glm::rotate, glm::lookAtLH or glm::perspectiveLH_ZO is the memory of the matching D3DX
// matrix, and a D3D product A * B is GLM's B * A.
#include <d3dx9math.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>

namespace {

glm::mat4 load(const D3DXMATRIX *m) { return glm::make_mat4(&m->_11); }

D3DXMATRIX *store(D3DXMATRIX *out, const glm::mat4 &g)
{
    std::memcpy(&out->_11, glm::value_ptr(g), sizeof(float) * 16);
    return out;
}

glm::vec3 load(const D3DXVECTOR3 *v) { return glm::vec3(v->x, v->y, v->z); }

D3DXVECTOR3 *store(D3DXVECTOR3 *out, const glm::vec3 &v)
{
    out->x = v.x;
    out->y = v.y;
    out->z = v.z;
    return out;
}

// D3DX quaternions are (x, y, z, w); GLM's constructor takes (w, x, y, z).
glm::quat load(const D3DXQUATERNION *q) { return glm::quat(q->w, q->x, q->y, q->z); }

D3DXQUATERNION *store(D3DXQUATERNION *out, const glm::quat &q)
{
    out->x = q.x;
    out->y = q.y;
    out->z = q.z;
    out->w = q.w;
    return out;
}

// GLM's rotation about an axis is the D3DX one for the same axis and angle (see above).
glm::mat4 rotation(float angle, const glm::vec3 &axis) { return glm::rotate(glm::mat4(1.0f), angle, axis); }

} // namespace

extern "C" {

FLOAT WINAPI D3DXVec2Length(const D3DXVECTOR2 *v) { return glm::length(glm::vec2(v->x, v->y)); }
FLOAT WINAPI D3DXVec2Dot(const D3DXVECTOR2 *a, const D3DXVECTOR2 *b)
{
    return glm::dot(glm::vec2(a->x, a->y), glm::vec2(b->x, b->y));
}
D3DXVECTOR2 *WINAPI D3DXVec2Normalize(D3DXVECTOR2 *out, const D3DXVECTOR2 *v)
{
    const glm::vec2 g(v->x, v->y);
    const float len = glm::length(g);
    const glm::vec2 n = len > 0.0f ? g / len : glm::vec2(0.0f); // a zero vector stays zero
    out->x = n.x;
    out->y = n.y;
    return out;
}

FLOAT WINAPI D3DXVec3Length(const D3DXVECTOR3 *v) { return glm::length(load(v)); }
FLOAT WINAPI D3DXVec3LengthSq(const D3DXVECTOR3 *v) { return glm::dot(load(v), load(v)); }
FLOAT WINAPI D3DXVec3Dot(const D3DXVECTOR3 *a, const D3DXVECTOR3 *b) { return glm::dot(load(a), load(b)); }
D3DXVECTOR3 *WINAPI D3DXVec3Cross(D3DXVECTOR3 *out, const D3DXVECTOR3 *a, const D3DXVECTOR3 *b)
{
    return store(out, glm::cross(load(a), load(b)));
}
D3DXVECTOR3 *WINAPI D3DXVec3Add(D3DXVECTOR3 *out, const D3DXVECTOR3 *a, const D3DXVECTOR3 *b)
{
    return store(out, load(a) + load(b));
}
D3DXVECTOR3 *WINAPI D3DXVec3Subtract(D3DXVECTOR3 *out, const D3DXVECTOR3 *a, const D3DXVECTOR3 *b)
{
    return store(out, load(a) - load(b));
}
D3DXVECTOR3 *WINAPI D3DXVec3Scale(D3DXVECTOR3 *out, const D3DXVECTOR3 *v, FLOAT s) { return store(out, load(v) * s); }
D3DXVECTOR3 *WINAPI D3DXVec3Lerp(D3DXVECTOR3 *out, const D3DXVECTOR3 *a, const D3DXVECTOR3 *b, FLOAT s)
{
    return store(out, glm::mix(load(a), load(b), s));
}
D3DXVECTOR3 *WINAPI D3DXVec3Minimize(D3DXVECTOR3 *out, const D3DXVECTOR3 *a, const D3DXVECTOR3 *b)
{
    return store(out, glm::min(load(a), load(b)));
}
D3DXVECTOR3 *WINAPI D3DXVec3Maximize(D3DXVECTOR3 *out, const D3DXVECTOR3 *a, const D3DXVECTOR3 *b)
{
    return store(out, glm::max(load(a), load(b)));
}
D3DXVECTOR3 *WINAPI D3DXVec3Normalize(D3DXVECTOR3 *out, const D3DXVECTOR3 *v)
{
    const glm::vec3 g = load(v);
    const float len = glm::length(g);
    return store(out, len > 0.0f ? g / len : glm::vec3(0.0f));
}
D3DXVECTOR4 *WINAPI D3DXVec3Transform(D3DXVECTOR4 *out, const D3DXVECTOR3 *v, const D3DXMATRIX *m)
{
    const glm::vec4 r = load(m) * glm::vec4(load(v), 1.0f);
    *out = D3DXVECTOR4(r.x, r.y, r.z, r.w);
    return out;
}
D3DXVECTOR3 *WINAPI D3DXVec3TransformCoord(D3DXVECTOR3 *out, const D3DXVECTOR3 *v, const D3DXMATRIX *m)
{
    const glm::vec4 r = load(m) * glm::vec4(load(v), 1.0f);
    return store(out, glm::vec3(r) / r.w);
}
D3DXVECTOR3 *WINAPI D3DXVec3TransformNormal(D3DXVECTOR3 *out, const D3DXVECTOR3 *v, const D3DXMATRIX *m)
{
    return store(out, glm::vec3(load(m) * glm::vec4(load(v), 0.0f)));
}

FLOAT WINAPI D3DXVec4Length(const D3DXVECTOR4 *v) { return glm::length(glm::make_vec4(&v->x)); }
FLOAT WINAPI D3DXVec4Dot(const D3DXVECTOR4 *a, const D3DXVECTOR4 *b)
{
    return glm::dot(glm::make_vec4(&a->x), glm::make_vec4(&b->x));
}
D3DXVECTOR4 *WINAPI D3DXVec4Normalize(D3DXVECTOR4 *out, const D3DXVECTOR4 *v)
{
    const glm::vec4 g = glm::make_vec4(&v->x);
    const float len = glm::length(g);
    const glm::vec4 n = len > 0.0f ? g / len : glm::vec4(0.0f);
    *out = D3DXVECTOR4(n.x, n.y, n.z, n.w);
    return out;
}
D3DXVECTOR4 *WINAPI D3DXVec4Transform(D3DXVECTOR4 *out, const D3DXVECTOR4 *v, const D3DXMATRIX *m)
{
    const glm::vec4 r = load(m) * glm::make_vec4(&v->x);
    *out = D3DXVECTOR4(r.x, r.y, r.z, r.w);
    return out;
}

D3DXMATRIX *WINAPI D3DXMatrixIdentity(D3DXMATRIX *out) { return store(out, glm::mat4(1.0f)); }
BOOL WINAPI D3DXMatrixIsIdentity(const D3DXMATRIX *m) { return load(m) == glm::mat4(1.0f); }
FLOAT WINAPI D3DXMatrixDeterminant(const D3DXMATRIX *m) { return glm::determinant(load(m)); }
D3DXMATRIX *WINAPI D3DXMatrixMultiply(D3DXMATRIX *out, const D3DXMATRIX *a, const D3DXMATRIX *b)
{
    return store(out, load(b) * load(a));
}
D3DXMATRIX *WINAPI D3DXMatrixMultiplyTranspose(D3DXMATRIX *out, const D3DXMATRIX *a, const D3DXMATRIX *b)
{
    return store(out, glm::transpose(load(b) * load(a)));
}
D3DXMATRIX *WINAPI D3DXMatrixTranspose(D3DXMATRIX *out, const D3DXMATRIX *m) { return store(out, glm::transpose(load(m))); }
D3DXMATRIX *WINAPI D3DXMatrixInverse(D3DXMATRIX *out, FLOAT *determinant, const D3DXMATRIX *m)
{
    const glm::mat4 g = load(m);
    const float det = glm::determinant(g);
    if (determinant) *determinant = det;
    if (det == 0.0f || !std::isfinite(det)) return nullptr;
    return store(out, glm::inverse(g));
}
D3DXMATRIX *WINAPI D3DXMatrixScaling(D3DXMATRIX *out, FLOAT sx, FLOAT sy, FLOAT sz)
{
    return store(out, glm::scale(glm::mat4(1.0f), glm::vec3(sx, sy, sz)));
}
D3DXMATRIX *WINAPI D3DXMatrixTranslation(D3DXMATRIX *out, FLOAT x, FLOAT y, FLOAT z)
{
    return store(out, glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)));
}
D3DXMATRIX *WINAPI D3DXMatrixRotationX(D3DXMATRIX *out, FLOAT angle) { return store(out, rotation(angle, {1, 0, 0})); }
D3DXMATRIX *WINAPI D3DXMatrixRotationY(D3DXMATRIX *out, FLOAT angle) { return store(out, rotation(angle, {0, 1, 0})); }
D3DXMATRIX *WINAPI D3DXMatrixRotationZ(D3DXMATRIX *out, FLOAT angle) { return store(out, rotation(angle, {0, 0, 1})); }
D3DXMATRIX *WINAPI D3DXMatrixRotationAxis(D3DXMATRIX *out, const D3DXVECTOR3 *axis, FLOAT angle)
{
    return store(out, rotation(angle, glm::normalize(load(axis))));
}
D3DXMATRIX *WINAPI D3DXMatrixRotationQuaternion(D3DXMATRIX *out, const D3DXQUATERNION *q)
{
    return store(out, glm::mat4_cast(load(q)));
}
D3DXMATRIX *WINAPI D3DXMatrixRotationYawPitchRoll(D3DXMATRIX *out, FLOAT yaw, FLOAT pitch, FLOAT roll)
{
    // D3D order: roll about z, then pitch about x, then yaw about y: M = Rz * Rx * Ry.
    return store(out, rotation(yaw, {0, 1, 0}) * rotation(pitch, {1, 0, 0}) * rotation(roll, {0, 0, 1}));
}
D3DXMATRIX *WINAPI D3DXMatrixLookAtLH(D3DXMATRIX *out, const D3DXVECTOR3 *eye, const D3DXVECTOR3 *at,
                                      const D3DXVECTOR3 *up)
{
    return store(out, glm::lookAtLH(load(eye), load(at), load(up)));
}
D3DXMATRIX *WINAPI D3DXMatrixLookAtRH(D3DXMATRIX *out, const D3DXVECTOR3 *eye, const D3DXVECTOR3 *at,
                                      const D3DXVECTOR3 *up)
{
    return store(out, glm::lookAtRH(load(eye), load(at), load(up)));
}
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovLH(D3DXMATRIX *out, FLOAT fovy, FLOAT aspect, FLOAT zn, FLOAT zf)
{
    return store(out, glm::perspectiveLH_ZO(fovy, aspect, zn, zf));
}
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovRH(D3DXMATRIX *out, FLOAT fovy, FLOAT aspect, FLOAT zn, FLOAT zf)
{
    return store(out, glm::perspectiveRH_ZO(fovy, aspect, zn, zf));
}
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveLH(D3DXMATRIX *out, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    return store(out, glm::frustumLH_ZO(-w / 2, w / 2, -h / 2, h / 2, zn, zf));
}
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveRH(D3DXMATRIX *out, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    return store(out, glm::frustumRH_ZO(-w / 2, w / 2, -h / 2, h / 2, zn, zf));
}
D3DXMATRIX *WINAPI D3DXMatrixOrthoLH(D3DXMATRIX *out, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    return store(out, glm::orthoLH_ZO(-w / 2, w / 2, -h / 2, h / 2, zn, zf));
}
D3DXMATRIX *WINAPI D3DXMatrixOrthoRH(D3DXMATRIX *out, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    return store(out, glm::orthoRH_ZO(-w / 2, w / 2, -h / 2, h / 2, zn, zf));
}
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterLH(D3DXMATRIX *out, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn, FLOAT zf)
{
    return store(out, glm::orthoLH_ZO(l, r, b, t, zn, zf));
}
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterRH(D3DXMATRIX *out, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn, FLOAT zf)
{
    return store(out, glm::orthoRH_ZO(l, r, b, t, zn, zf));
}

D3DXQUATERNION *WINAPI D3DXQuaternionIdentity(D3DXQUATERNION *out) { return store(out, glm::quat(1, 0, 0, 0)); }
D3DXQUATERNION *WINAPI D3DXQuaternionNormalize(D3DXQUATERNION *out, const D3DXQUATERNION *q)
{
    return store(out, glm::normalize(load(q)));
}
D3DXQUATERNION *WINAPI D3DXQuaternionMultiply(D3DXQUATERNION *out, const D3DXQUATERNION *a, const D3DXQUATERNION *b)
{
    // D3DX's product rotates by a, then by b: the Hamilton product b * a.
    return store(out, load(b) * load(a));
}
D3DXQUATERNION *WINAPI D3DXQuaternionRotationAxis(D3DXQUATERNION *out, const D3DXVECTOR3 *axis, FLOAT angle)
{
    return store(out, glm::angleAxis(angle, glm::normalize(load(axis))));
}
D3DXQUATERNION *WINAPI D3DXQuaternionRotationYawPitchRoll(D3DXQUATERNION *out, FLOAT yaw, FLOAT pitch, FLOAT roll)
{
    const glm::quat y = glm::angleAxis(yaw, glm::vec3(0, 1, 0));
    const glm::quat p = glm::angleAxis(pitch, glm::vec3(1, 0, 0));
    const glm::quat r = glm::angleAxis(roll, glm::vec3(0, 0, 1));
    return store(out, y * p * r);
}
D3DXQUATERNION *WINAPI D3DXQuaternionSlerp(D3DXQUATERNION *out, const D3DXQUATERNION *a, const D3DXQUATERNION *b,
                                           FLOAT t)
{
    return store(out, glm::slerp(load(a), load(b), t));
}

D3DXCOLOR *WINAPI D3DXColorModulate(D3DXCOLOR *out, const D3DXCOLOR *a, const D3DXCOLOR *b)
{
    *out = D3DXCOLOR(a->r * b->r, a->g * b->g, a->b * b->b, a->a * b->a);
    return out;
}
D3DXCOLOR *WINAPI D3DXColorLerp(D3DXCOLOR *out, const D3DXCOLOR *a, const D3DXCOLOR *b, FLOAT s)
{
    *out = D3DXCOLOR(a->r + s * (b->r - a->r), a->g + s * (b->g - a->g), a->b + s * (b->b - a->b),
                     a->a + s * (b->a - a->a));
    return out;
}

FLOAT WINAPI D3DXPlaneDot(const D3DXPLANE *p, const D3DXVECTOR4 *v)
{
    return p->a * v->x + p->b * v->y + p->c * v->z + p->d * v->w;
}
FLOAT WINAPI D3DXPlaneDotCoord(const D3DXPLANE *p, const D3DXVECTOR3 *v) { return p->a * v->x + p->b * v->y + p->c * v->z + p->d; }
FLOAT WINAPI D3DXPlaneDotNormal(const D3DXPLANE *p, const D3DXVECTOR3 *v) { return p->a * v->x + p->b * v->y + p->c * v->z; }
D3DXPLANE *WINAPI D3DXPlaneScale(D3DXPLANE *out, const D3DXPLANE *p, FLOAT s)
{
    *out = *p * s;
    return out;
}

D3DXPLANE *WINAPI D3DXPlaneNormalize(D3DXPLANE *out, const D3DXPLANE *p)
{
    const FLOAT length = std::sqrt(p->a * p->a + p->b * p->b + p->c * p->c);
    *out = length != 0.0f ? *p / length : D3DXPLANE(0.0f, 0.0f, 0.0f, 0.0f);
    return out;
}

D3DXPLANE *WINAPI D3DXPlaneFromPointNormal(D3DXPLANE *out, const D3DXVECTOR3 *point, const D3DXVECTOR3 *normal)
{
    *out = D3DXPLANE(normal->x, normal->y, normal->z, -D3DXVec3Dot(point, normal));
    return out;
}

D3DXPLANE *WINAPI D3DXPlaneFromPoints(D3DXPLANE *out, const D3DXVECTOR3 *v1, const D3DXVECTOR3 *v2, const D3DXVECTOR3 *v3)
{
    const D3DXVECTOR3 e1 = *v2 - *v1, e2 = *v3 - *v1;
    D3DXVECTOR3 normal;
    D3DXVec3Cross(&normal, &e1, &e2);
    D3DXVec3Normalize(&normal, &normal);
    return D3DXPlaneFromPointNormal(out, v1, &normal);
}

D3DXPLANE *WINAPI D3DXPlaneTransform(D3DXPLANE *out, const D3DXPLANE *p, const D3DXMATRIX *m)
{
    const D3DXPLANE q = *p; // out may be p
    *out = D3DXPLANE(q.a * m->_11 + q.b * m->_21 + q.c * m->_31 + q.d * m->_41,
                     q.a * m->_12 + q.b * m->_22 + q.c * m->_32 + q.d * m->_42,
                     q.a * m->_13 + q.b * m->_23 + q.c * m->_33 + q.d * m->_43,
                     q.a * m->_14 + q.b * m->_24 + q.c * m->_34 + q.d * m->_44);
    return out;
}

D3DXVECTOR3 *WINAPI D3DXPlaneIntersectLine(D3DXVECTOR3 *out, const D3DXPLANE *p, const D3DXVECTOR3 *v1,
                                           const D3DXVECTOR3 *v2)
{
    const D3DXVECTOR3 direction = *v2 - *v1;
    const FLOAT along = D3DXPlaneDotNormal(p, &direction);
    if (along == 0.0f) return nullptr;
    *out = *v1 - direction * (D3DXPlaneDotCoord(p, v1) / along);
    return out;
}

D3DXMATRIX *WINAPI D3DXMatrixReflect(D3DXMATRIX *out, const D3DXPLANE *plane)
{
    D3DXPLANE n;
    D3DXPlaneNormalize(&n, plane);
    const FLOAT p[4] = {n.a, n.b, n.c, n.d};
    D3DXMATRIX r;
    for (int i = 0; i < 4; ++i) // row i: the reflection of axis i (and of the origin, row 3)
        for (int j = 0; j < 4; ++j)
            r.m[i][j] = j == 3 ? (i == 3 ? 1.0f : 0.0f) : (i == j ? 1.0f : 0.0f) - 2.0f * p[i] * p[j];
    *out = r;
    return out;
}

D3DXMATRIX *WINAPI D3DXMatrixShadow(D3DXMATRIX *out, const D3DXVECTOR4 *light, const D3DXPLANE *plane)
{
    D3DXPLANE n;
    D3DXPlaneNormalize(&n, plane);
    const FLOAT dot = D3DXPlaneDot(&n, light);
    const FLOAT p[4] = {n.a, n.b, n.c, n.d}, l[4] = {light->x, light->y, light->z, light->w};
    D3DXMATRIX s;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) s.m[i][j] = (i == j ? dot : 0.0f) - p[i] * l[j];
    *out = s;
    return out;
}

} // extern "C"
