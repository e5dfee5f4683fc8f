// Vertex blending: D3DRS_VERTEXBLEND with 1-3 weights, INDEXEDVERTEXBLENDENABLE with UBYTE4
// and D3DCOLOR indices, 0WEIGHTS, tweening. Each picture is held to the same triangles with
// positions and normals blended here, in double precision, drawn unblended: a two-bone arm
// bent at the elbow, lit so that the normals' blend shows too.
#include "support/test_device.h"

#include <cmath>
#include <functional>
#include <vector>

namespace {

D3DMATRIX identity()
{
    D3DMATRIX m = {};
    m._11 = m._22 = m._33 = m._44 = 1.0f;
    return m;
}

// A rotation about z by `angle` around the point (px, py), then a scale.
D3DMATRIX bend(float angle, float px, float py, float scale = 1.0f)
{
    const float c = std::cos(angle) * scale, s = std::sin(angle) * scale;
    D3DMATRIX m = identity();
    m._11 = c, m._12 = s, m._21 = -s, m._22 = c, m._33 = scale;
    m._41 = px - (px * c - py * s);
    m._42 = py - (px * s + py * c);
    return m;
}

struct Plain { // the expected vertices: D3DFVF_XYZ | D3DFVF_NORMAL
    float x, y, z, nx, ny, nz;
};

// An arm of `n` quads along x from -0.8 to 0.8, in a triangle list; `weight` of each vertex
// by its x, a normal leaning towards the viewer.
struct ArmVertex { // D3DFVF_XYZB1 | D3DFVF_NORMAL
    float x, y, z, weight, nx, ny, nz;
};
std::vector<ArmVertex> arm(int n)
{
    std::vector<ArmVertex> out;
    auto vertex = [&](int i, float y) {
        const float x = -0.8f + 1.6f * float(i) / float(n);
        const float w = std::clamp(1.0f - float(i) / float(n) * 1.5f + 0.25f, 0.0f, 1.0f);
        out.push_back({x, y, 0.5f, w, 0.3f * x, 0.4f * y, -1.0f});
    };
    for (int i = 0; i < n; ++i) {
        vertex(i, 0.15f), vertex(i + 1, 0.15f), vertex(i, -0.15f);
        vertex(i, -0.15f), vertex(i + 1, 0.15f), vertex(i + 1, -0.15f);
    }
    return out;
}

// p * m and n * m^-T, in double precision.
void transform(const D3DMATRIX &m, const float p[3], const float n[3], double op[3], double on[3])
{
    for (int c = 0; c < 3; ++c) op[c] = p[0] * m.m[0][c] + p[1] * m.m[1][c] + p[2] * m.m[2][c] + m.m[3][c];
    const double a = m._11, b = m._12, cc = m._13, d = m._21, e = m._22, f = m._23, g = m._31, h = m._32, i = m._33;
    const double det = a * (e * i - f * h) - b * (d * i - f * g) + cc * (d * h - e * g);
    const double t[3][3] = {{(e * i - f * h) / det, -(d * i - f * g) / det, (d * h - e * g) / det},
                            {-(b * i - cc * h) / det, (a * i - cc * g) / det, -(a * h - b * g) / det},
                            {(b * f - cc * e) / det, -(a * f - cc * d) / det, (a * e - b * d) / det}};
    for (int c = 0; c < 3; ++c) on[c] = n[0] * t[0][c] + n[1] * t[1][c] + n[2] * t[2][c];
}

class BlendScene {
public:
    BlendScene() : dev(48, 48)
    {
        if (!dev) return;
        dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        dev->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);
        D3DLIGHT9 light = {};
        light.Type = D3DLIGHT_DIRECTIONAL;
        light.Diffuse = {1, 1, 1, 1};
        light.Direction = {0.4f, -0.3f, 1.0f};
        dev->SetLight(0, &light);
        dev->LightEnable(0, TRUE);
        D3DMATERIAL9 m = {};
        m.Diffuse = {0.9f, 0.6f, 0.3f, 1};
        dev->SetMaterial(&m);
        const D3DMATRIX view = identity();
        dev->SetTransform(D3DTS_VIEW, &view);
    }
    // Draws `vertices` (of `stride` bytes, with `fvf` or the declaration set) and reads back.
    std::vector<uint32_t> draw(const void *vertices, UINT triangles, UINT stride, DWORD fvf)
    {
        if (fvf) dev->SetFVF(fvf);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, triangles, vertices, stride), D3D_OK);
        dev->EndScene();
        return dev.readBack();
    }
    // The expected picture: each vertex blended by `blendOf` (its matrices and weights) here.
    std::vector<uint32_t> expected(const std::vector<ArmVertex> &a,
                                   const std::function<void(size_t, std::vector<std::pair<D3DMATRIX, double>> &)> &blendOf)
    {
        std::vector<Plain> plain;
        for (size_t v = 0; v < a.size(); ++v) {
            std::vector<std::pair<D3DMATRIX, double>> parts;
            blendOf(v, parts);
            const float p[3] = {a[v].x, a[v].y, a[v].z}, n[3] = {a[v].nx, a[v].ny, a[v].nz};
            double bp[3] = {}, bn[3] = {};
            for (const auto &[m, w] : parts) {
                double op[3], on[3];
                transform(m, p, n, op, on);
                for (int c = 0; c < 3; ++c) bp[c] += w * op[c], bn[c] += w * on[c];
            }
            plain.push_back({float(bp[0]), float(bp[1]), float(bp[2]), float(bn[0]), float(bn[1]), float(bn[2])});
        }
        const D3DMATRIX world = identity();
        D3DMATRIX saved;
        dev->GetTransform(D3DTS_WORLD, &saved);
        dev->SetTransform(D3DTS_WORLD, &world);
        DWORD mode = 0;
        dev->GetRenderState(D3DRS_VERTEXBLEND, &mode);
        dev->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_DISABLE);
        std::vector<uint32_t> px = draw(plain.data(), UINT(plain.size() / 3), sizeof(Plain), D3DFVF_XYZ | D3DFVF_NORMAL);
        dev->SetTransform(D3DTS_WORLD, &saved);
        dev->SetRenderState(D3DRS_VERTEXBLEND, mode);
        return px;
    }
    TestDevice dev;
};

} // namespace

TEST(VertexBlend, Caps)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    D3DCAPS9 caps;
    dev->GetDeviceCaps(&caps);
    EXPECT_EQ(caps.MaxVertexBlendMatrices, 4u);
    EXPECT_EQ(caps.MaxVertexBlendMatrixIndex, 255u);
    EXPECT_TRUE(caps.VertexProcessingCaps & D3DVTXPCAPS_TWEENING);
}

// XYZB1: one weight for WORLDMATRIX(0), 1 - weight for WORLDMATRIX(1): the forearm bends.
TEST(VertexBlend, OneWeightBendsTheArm)
{
    BlendScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<ArmVertex> a = arm(8);
    const D3DMATRIX upper = identity(), fore = bend(1.0f, 0.0f, 0.0f);
    s.dev->SetTransform(D3DTS_WORLDMATRIX(0), &upper);
    s.dev->SetTransform(D3DTS_WORLDMATRIX(1), &fore);
    s.dev->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_1WEIGHTS);
    const std::vector<uint32_t> blended = s.draw(a.data(), UINT(a.size() / 3), sizeof(ArmVertex),
                                                 D3DFVF_XYZB1 | D3DFVF_NORMAL);
    const std::vector<uint32_t> expected = s.expected(a, [&](size_t v, auto &parts) {
        parts = {{upper, a[v].weight}, {fore, 1.0 - a[v].weight}};
    });
    ASSERT_GT(litPixels(expected), 200);
    EXPECT_LE(maxDifference(blended, expected, false), 1);
    // Blending off: the weights are ignored and WORLDMATRIX(0) places every vertex.
    s.dev->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_DISABLE);
    const std::vector<uint32_t> straight = s.draw(a.data(), UINT(a.size() / 3), sizeof(ArmVertex),
                                                  D3DFVF_XYZB1 | D3DFVF_NORMAL);
    EXPECT_LE(maxDifference(straight, s.expected(a, [&](size_t, auto &parts) { parts = {{upper, 1.0}}; }), false), 1);
    EXPECT_GT(maxDifference(straight, blended, false), 16);
}

// Three weights for four matrices, the last weight what is left of 1.
TEST(VertexBlend, ThreeWeightsBlendFourMatrices)
{
    BlendScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<ArmVertex> a = arm(6);
    struct V {
        float x, y, z, w[3], nx, ny, nz;
    };
    std::vector<V> v;
    for (size_t i = 0; i < a.size(); ++i) {
        const float t = (a[i].x + 0.8f) / 1.6f;
        v.push_back({a[i].x, a[i].y, a[i].z, {0.5f * (1 - t), 0.3f * t, 0.1f}, a[i].nx, a[i].ny, a[i].nz});
    }
    const D3DMATRIX m[4] = {identity(), bend(0.5f, 0.2f, 0.0f), bend(-0.4f, -0.3f, 0.1f, 0.8f), bend(0.9f, 0.0f, 0.3f)};
    for (int k = 0; k < 4; ++k) s.dev->SetTransform(D3DTS_WORLDMATRIX(k), &m[k]);
    s.dev->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_3WEIGHTS);
    const std::vector<uint32_t> blended = s.draw(v.data(), UINT(v.size() / 3), sizeof(V), D3DFVF_XYZB3 | D3DFVF_NORMAL);
    EXPECT_LE(maxDifference(blended, s.expected(a, [&](size_t i, auto &parts) {
                  const float *w = v[i].w;
                  parts = {{m[0], w[0]}, {m[1], w[1]}, {m[2], w[2]}, {m[3], 1.0 - w[0] - w[1] - w[2]}};
              }), false),
              1);
}

// Indexed: the last beta's bytes pick the matrices, as UBYTE4 (bytes in order) and as
// D3DCOLOR (R, G, B, A); 0WEIGHTS with indices is one matrix a vertex.
TEST(VertexBlend, IndexedBlendingPicksWorldMatricesByIndex)
{
    BlendScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<ArmVertex> a = arm(8);
    const D3DMATRIX m5 = bend(0.3f, 0.0f, 0.0f), m9 = bend(-0.8f, 0.1f, 0.0f), m200 = bend(1.2f, -0.2f, 0.1f);
    s.dev->SetTransform(D3DTS_WORLDMATRIX(5), &m5);
    s.dev->SetTransform(D3DTS_WORLDMATRIX(9), &m9);
    s.dev->SetTransform(D3DTS_WORLDMATRIX(200), &m200);
    s.dev->SetRenderState(D3DRS_INDEXEDVERTEXBLENDENABLE, TRUE);
    s.dev->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_1WEIGHTS);
    struct V {
        float x, y, z, weight;
        DWORD indices;
        float nx, ny, nz;
    };
    std::vector<V> ub, color;
    for (const ArmVertex &x : a) {
        const bool tip = x.x > 0.3f;
        ub.push_back({x.x, x.y, x.z, x.weight, tip ? 0x000009c8u : 0x00000905u, x.nx, x.ny, x.nz}); // bytes 200|5, 9
        color.push_back({x.x, x.y, x.z, x.weight, tip ? 0x00c80900u : 0x00050900u, x.nx, x.ny, x.nz}); // R, G
    }
    auto expectedOf = [&](size_t i, auto &parts) {
        const bool tip = a[i].x > 0.3f;
        parts = {{tip ? m200 : m5, a[i].weight}, {m9, 1.0 - a[i].weight}};
    };
    const std::vector<uint32_t> want = s.expected(a, expectedOf);
    EXPECT_LE(maxDifference(s.draw(ub.data(), UINT(ub.size() / 3), sizeof(V),
                                   D3DFVF_XYZB2 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_NORMAL),
                            want, false),
              1);
    EXPECT_LE(maxDifference(s.draw(color.data(), UINT(color.size() / 3), sizeof(V),
                                   D3DFVF_XYZB2 | D3DFVF_LASTBETA_D3DCOLOR | D3DFVF_NORMAL),
                            want, false),
              1);
    // 0WEIGHTS: each vertex wholly in the matrix of its first index.
    s.dev->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_0WEIGHTS);
    EXPECT_LE(maxDifference(s.draw(ub.data(), UINT(ub.size() / 3), sizeof(V),
                                   D3DFVF_XYZB2 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_NORMAL),
                            s.expected(a, [&](size_t i, auto &parts) { parts = {{a[i].x > 0.3f ? m200 : m5, 1.0}}; }), false),
              1);
}

// Tweening: a declaration with two positions and two normals, TWEENFACTOR between them.
TEST(VertexBlend, TweeningBetweenTwoPositions)
{
    BlendScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<ArmVertex> a = arm(4);
    struct V {
        float p0[3], n0[3], p1[3], n1[3];
    };
    std::vector<V> v;
    std::vector<ArmVertex> mid;
    const float factor = 0.25f;
    for (const ArmVertex &x : a) {
        V t = {{x.x, x.y, x.z}, {x.nx, x.ny, x.nz}, {x.x * 0.5f, x.y * 2.0f + 0.2f, x.z}, {-x.nx, x.ny, x.nz}};
        v.push_back(t);
        ArmVertex m = x;
        m.x += (t.p1[0] - x.x) * factor, m.y += (t.p1[1] - x.y) * factor;
        m.nx += (t.n1[0] - x.nx) * factor;
        mid.push_back(m);
    }
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                          {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0},
                                          {0, 24, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 1},
                                          {0, 36, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 1},
                                          D3DDECL_END()};
    IDirect3DVertexDeclaration9 *d = nullptr;
    ASSERT_EQ(s.dev->CreateVertexDeclaration(elements, &d), D3D_OK);
    const D3DMATRIX world = bend(0.2f, 0.0f, 0.0f);
    s.dev->SetTransform(D3DTS_WORLD, &world);
    s.dev->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_TWEENING);
    const float f = factor;
    DWORD bits;
    std::memcpy(&bits, &f, 4);
    s.dev->SetRenderState(D3DRS_TWEENFACTOR, bits);
    s.dev->SetVertexDeclaration(d);
    const std::vector<uint32_t> tweened = s.draw(v.data(), UINT(v.size() / 3), sizeof(V), 0);
    EXPECT_LE(maxDifference(tweened, s.expected(mid, [&](size_t, auto &parts) { parts = {{world, 1.0}}; }), false), 1);
    d->Release();
}
