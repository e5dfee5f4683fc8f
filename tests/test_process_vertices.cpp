// ProcessVertices: the fixed-function vertex pipeline run into a vertex buffer. The screen
// positions follow the viewport transform, the colours are lit with the vertex fog factor
// in the specular alpha, and the result drawn as pre-transformed vertices gives the same
// picture as the draw it stands for. Also what D3D9 refuses and what DONOTCOPYDATA keeps.
#include "support/test_device.h"

#include <d3dx9.h>

#include <cmath>

namespace {

struct LitVertex { // D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1
    float x, y, z, nx, ny, nz, u, v;
};
constexpr DWORD kLitFvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1;

struct ScreenVertex { // D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX1
    float x, y, z, rhw;
    DWORD diffuse, specular;
    float u, v;
};
constexpr DWORD kScreenFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX1;

IDirect3DVertexBuffer9 *vertexBuffer(TestDevice &dev, UINT bytes, DWORD fvf, const void *data = nullptr)
{
    IDirect3DVertexBuffer9 *vb = nullptr;
    EXPECT_EQ(dev->CreateVertexBuffer(bytes, 0, fvf, D3DPOOL_SYSTEMMEM, &vb, nullptr), D3D_OK);
    void *p = nullptr;
    if (vb && data && SUCCEEDED(vb->Lock(0, 0, &p, 0))) {
        std::memcpy(p, data, bytes);
        vb->Unlock();
    }
    return vb;
}

template <typename T>
std::vector<T> contents(IDirect3DVertexBuffer9 *vb, size_t n)
{
    std::vector<T> out(n);
    void *p = nullptr;
    if (SUCCEEDED(vb->Lock(0, 0, &p, D3DLOCK_READONLY))) {
        std::memcpy(out.data(), p, n * sizeof(T));
        vb->Unlock();
    }
    return out;
}

void setCamera(TestDevice &dev)
{
    D3DXMATRIX world, view, proj;
    D3DXMatrixRotationYawPitchRoll(&world, 0.6f, 0.4f, 0.0f);
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0, 0, -4), &D3DXVECTOR3(0, 0, 0), &D3DXVECTOR3(0, 1, 0));
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, 1.0f, 1.0f, 10.0f);
    dev->SetTransform(D3DTS_WORLD, &world);
    dev->SetTransform(D3DTS_VIEW, &view);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
}

// A bumpy square of 12 x 12 quads in [-1, 1]^2, its normals from the bumps.
void bumpySquare(std::vector<LitVertex> &vertices, std::vector<WORD> &indices)
{
    const int n = 12;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = -1 + 2.0f * i / n, y = -1 + 2.0f * j / n;
            const float z = 0.15f * std::sin(3 * x) * std::cos(3 * y);
            const float dx = 0.45f * std::cos(3 * x) * std::cos(3 * y), dy = -0.45f * std::sin(3 * x) * std::sin(3 * y);
            const float len = std::sqrt(dx * dx + dy * dy + 1);
            vertices.push_back({x, y, z, dx / len, dy / len, -1 / len, float(i) / n * 2, float(j) / n * 2});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const WORD a = WORD(j * (n + 1) + i), b = WORD(a + 1), c = WORD(a + n + 1), d = WORD(c + 1);
            for (WORD k : {a, c, b, b, c, d}) indices.push_back(k);
        }
}

} // namespace

TEST(ProcessVertices, PositionsGoThroughTheTransformsAndTheViewport)
{
    TestDevice dev(64, 48);
    ASSERT_TRUE(dev);
    const LitVertex in[3] = {{0, 0, 0, 0, 0, -1, 0.25f, 0.5f}, {1, 1, 1, 0, 0, -1, 1, 2}, {-2, 0.5f, 3, 0, 0, -1, 3, 4}};
    IDirect3DVertexBuffer9 *src = vertexBuffer(dev, sizeof in, kLitFvf, in);
    IDirect3DVertexBuffer9 *dst = vertexBuffer(dev, 4 * sizeof(ScreenVertex), kScreenFvf);
    D3DXMATRIX world, view, proj;
    D3DXMatrixTranslation(&world, 0.5f, 0, 0);
    D3DXMatrixTranslation(&view, 0, 0, 3);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 2, 4.0f / 3, 1.0f, 11.0f);
    dev->SetTransform(D3DTS_WORLD, &world);
    dev->SetTransform(D3DTS_VIEW, &view);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    const D3DVIEWPORT9 vp = {8, 4, 40, 30, 0.25f, 0.75f};
    dev->SetViewport(&vp);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetFVF(kLitFvf);
    dev->SetStreamSource(0, src, 0, sizeof(LitVertex));
    ASSERT_EQ(dev->ProcessVertices(0, 1, 3, dst, nullptr, 0), D3D_OK); // into vertices 1-3
    const std::vector<ScreenVertex> out = contents<ScreenVertex>(dst, 4);
    const D3DXMATRIX m = world * view * proj;
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(i);
        D3DXVECTOR4 clip;
        D3DXVec3Transform(&clip, &D3DXVECTOR3(in[i].x, in[i].y, in[i].z), &m);
        const ScreenVertex &v = out[i + 1];
        EXPECT_NEAR(v.x, 8 + (1 + clip.x / clip.w) * 20, 1e-4f);
        EXPECT_NEAR(v.y, 4 + (1 - clip.y / clip.w) * 15, 1e-4f);
        EXPECT_NEAR(v.z, 0.25f + clip.z / clip.w * 0.5f, 1e-5f);
        EXPECT_NEAR(v.rhw, 1 / clip.w, 1e-6f);
        EXPECT_EQ(v.diffuse, 0xffffffffu); // unlit, no colour in the source: D3D9's white
        EXPECT_EQ(v.specular, 0x00000000u);
        EXPECT_EQ(v.u, in[i].u); // copied
        EXPECT_EQ(v.v, in[i].v);
    }
    EXPECT_EQ(out[0].x, 0.0f); // before destIndex: untouched
    src->Release();
    dst->Release();
}

TEST(ProcessVertices, ColoursAreLitAndFoggedAsADrawLightsThem)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    const LitVertex in[2] = {{0, 0, 0, 0, 0, -1, 0, 0}, {0, 0, 4, 0.6f, 0, -0.8f, 0, 0}};
    IDirect3DVertexBuffer9 *src = vertexBuffer(dev, sizeof in, kLitFvf, in);
    IDirect3DVertexBuffer9 *dst = vertexBuffer(dev, 2 * sizeof(ScreenVertex), kScreenFvf);
    D3DXMATRIX view, proj;
    D3DXMatrixTranslation(&view, 0, 0, 2);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 2, 1.0f, 1.0f, 10.0f);
    dev->SetTransform(D3DTS_VIEW, &view);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    D3DLIGHT9 light = {};
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse = {1, 1, 1, 1};
    light.Direction = {0, 0, 1};
    dev->SetLight(0, &light);
    dev->LightEnable(0, TRUE);
    D3DMATERIAL9 material = {};
    material.Diffuse = {0.8f, 0.4f, 0.2f, 0.5f};
    material.Ambient = {1, 1, 1, 1};
    dev->SetMaterial(&material);
    dev->SetRenderState(D3DRS_AMBIENT, 0x00202020);
    dev->SetRenderState(D3DRS_FOGENABLE, TRUE);
    dev->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
    const float start = 1, end = 9;
    dev->SetRenderState(D3DRS_FOGSTART, *reinterpret_cast<const DWORD *>(&start));
    dev->SetRenderState(D3DRS_FOGEND, *reinterpret_cast<const DWORD *>(&end));
    dev->SetFVF(kLitFvf);
    dev->SetStreamSource(0, src, 0, sizeof(LitVertex));
    ASSERT_EQ(dev->ProcessVertices(0, 0, 2, dst, nullptr, 0), D3D_OK);
    const std::vector<ScreenVertex> out = contents<ScreenVertex>(dst, 2);
    // N.L = 1, then 0.8; ambient 0x20 = 0.1255. Alpha: the material's diffuse alpha.
    auto lit = [](float ndotl, float m) { return int(std::lround(std::min(1.0f, 0x20 / 255.0f + m * ndotl) * 255)); };
    EXPECT_TRUE(nearColor(out[0].diffuse, D3DCOLOR_XRGB(lit(1, 0.8f), lit(1, 0.4f), lit(1, 0.2f)), 1));
    EXPECT_TRUE(nearColor(out[1].diffuse, D3DCOLOR_XRGB(lit(0.8f, 0.8f), lit(0.8f, 0.4f), lit(0.8f, 0.2f)), 1));
    EXPECT_NEAR(int(out[0].diffuse >> 24), 128, 1);
    // The fog factor in the specular alpha: camera z 2 and 6 -> (9 - z) / 8.
    EXPECT_NEAR(int(out[0].specular >> 24), std::lround(7.0 / 8 * 255), 1);
    EXPECT_NEAR(int(out[1].specular >> 24), std::lround(3.0 / 8 * 255), 1);
    src->Release();
    dst->Release();
}

// The same lit, specular, textured and fogged mesh drawn as it is and drawn from what
// ProcessVertices made of it: the same pixels within 1/255 (the colours are rounded to bytes).
TEST(ProcessVertices, DrawingTheResultGivesThePictureOfTheDraw)
{
    TestDevice dev(96, 96);
    ASSERT_TRUE(dev);
    std::vector<LitVertex> vertices;
    std::vector<WORD> indices;
    bumpySquare(vertices, indices);
    const UINT n = UINT(vertices.size());
    IDirect3DVertexBuffer9 *src = vertexBuffer(dev, n * sizeof(LitVertex), kLitFvf, vertices.data());
    IDirect3DVertexBuffer9 *dst = vertexBuffer(dev, n * sizeof(ScreenVertex), kScreenFvf);
    IDirect3DTexture9 *checker = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &checker, nullptr), D3D_OK);
    D3DLOCKED_RECT r;
    checker->LockRect(0, &r, nullptr, 0);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            static_cast<DWORD *>(r.pBits)[y * r.Pitch / 4 + x] = (x ^ y) & 1 ? 0xffffffff : 0xff60a0ff;
    checker->UnlockRect(0);

    setCamera(dev);
    D3DLIGHT9 light = {};
    light.Type = D3DLIGHT_POINT;
    light.Diffuse = {1, 0.9f, 0.8f, 1};
    light.Specular = {1, 1, 1, 1};
    light.Position = {-1, 1.5f, -3};
    light.Range = 20;
    light.Attenuation0 = 1;
    dev->SetLight(0, &light);
    dev->LightEnable(0, TRUE);
    D3DMATERIAL9 material = {};
    material.Diffuse = material.Ambient = {0.9f, 0.8f, 0.7f, 1};
    material.Specular = {0.8f, 0.8f, 0.8f, 1};
    material.Power = 12;
    dev->SetMaterial(&material);
    dev->SetRenderState(D3DRS_AMBIENT, 0x00303030);
    dev->SetRenderState(D3DRS_SPECULARENABLE, TRUE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, TRUE);
    dev->SetRenderState(D3DRS_FOGENABLE, TRUE);
    dev->SetRenderState(D3DRS_FOGCOLOR, 0x00406080);
    dev->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
    const float start = 3, end = 6;
    dev->SetRenderState(D3DRS_FOGSTART, *reinterpret_cast<const DWORD *>(&start));
    dev->SetRenderState(D3DRS_FOGEND, *reinterpret_cast<const DWORD *>(&end));
    dev->SetTexture(0, checker);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    dev->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);

    IDirect3DIndexBuffer9 *ib = nullptr;
    ASSERT_EQ(dev->CreateIndexBuffer(UINT(indices.size() * 2), 0, D3DFMT_INDEX16, D3DPOOL_SYSTEMMEM, &ib, nullptr), D3D_OK);
    void *p = nullptr;
    ib->Lock(0, 0, &p, 0);
    std::memcpy(p, indices.data(), indices.size() * 2);
    ib->Unlock();
    auto drawFrom = [&](IDirect3DVertexBuffer9 *vb, DWORD fvf, UINT stride) {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
        dev->SetFVF(fvf);
        dev->SetStreamSource(0, vb, 0, stride);
        dev->SetIndices(ib);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, n, 0, UINT(indices.size() / 3)), D3D_OK);
        dev->EndScene();
        return dev.readBack();
    };
    const std::vector<uint32_t> direct = drawFrom(src, kLitFvf, sizeof(LitVertex));

    dev->SetFVF(kLitFvf);
    dev->SetStreamSource(0, src, 0, sizeof(LitVertex));
    ASSERT_EQ(dev->ProcessVertices(0, 0, n, dst, nullptr, 0), D3D_OK);
    const std::vector<uint32_t> processed = drawFrom(dst, kScreenFvf, sizeof(ScreenVertex));

    EXPECT_GT(litPixels(direct), 96 * 96 / 4);
    EXPECT_LE(maxDifference(direct, processed, false), 1);
    // The fog reached the picture: without it, the drawn result differs.
    dev->SetRenderState(D3DRS_FOGENABLE, FALSE);
    EXPECT_GT(maxDifference(direct, drawFrom(dst, kScreenFvf, sizeof(ScreenVertex)), false), 8);
    ib->Release();
    checker->Release();
    src->Release();
    dst->Release();
}

TEST(ProcessVertices, AnOutputDeclarationAndDoNotCopyData)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    const LitVertex in[2] = {{0, 0, 0.5f, 0, 0, -1, 7, 8}, {0.5f, -0.5f, 0.5f, 0, 0, -1, 9, 10}};
    IDirect3DVertexBuffer9 *src = vertexBuffer(dev, sizeof in, kLitFvf, in);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetFVF(kLitFvf);
    dev->SetStreamSource(0, src, 0, sizeof(LitVertex));

    // A buffer of no FVF, its layout from the declaration: POSITIONT, then one TEXCOORD.
    struct Out {
        float x, y, z, rhw, u, v;
    };
    IDirect3DVertexBuffer9 *dst = vertexBuffer(dev, 2 * sizeof(Out), 0);
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
                                          {0, 16, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0}, D3DDECL_END()};
    IDirect3DVertexDeclaration9 *decl = nullptr;
    ASSERT_EQ(dev->CreateVertexDeclaration(elements, &decl), D3D_OK);
    EXPECT_EQ(dev->ProcessVertices(0, 0, 2, dst, nullptr, 0), D3DERR_INVALIDCALL); // no layout to write
    ASSERT_EQ(dev->ProcessVertices(0, 0, 2, dst, decl, 0), D3D_OK);
    std::vector<Out> out = contents<Out>(dst, 2);
    EXPECT_FLOAT_EQ(out[0].x, 16); // the identity transforms: the centre of the 32 x 32 viewport
    EXPECT_FLOAT_EQ(out[0].y, 16);
    EXPECT_FLOAT_EQ(out[1].x, 24);
    EXPECT_FLOAT_EQ(out[1].y, 24);
    EXPECT_FLOAT_EQ(out[0].u, 7);
    EXPECT_FLOAT_EQ(out[1].v, 10);

    // DONOTCOPYDATA: the position is written, the texture coordinates left as they were.
    void *p = nullptr;
    dst->Lock(0, 0, &p, 0);
    std::memset(p, 0, 2 * sizeof(Out));
    dst->Unlock();
    ASSERT_EQ(dev->ProcessVertices(0, 0, 2, dst, decl, D3DPV_DONOTCOPYDATA), D3D_OK);
    out = contents<Out>(dst, 2);
    EXPECT_FLOAT_EQ(out[1].x, 24);
    EXPECT_EQ(out[0].u, 0.0f);
    EXPECT_EQ(out[1].v, 0.0f);
    decl->Release();
    dst->Release();
    src->Release();
}

TEST(ProcessVertices, RefusesWhatD3D9Refuses)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    const LitVertex in[4] = {};
    IDirect3DVertexBuffer9 *src = vertexBuffer(dev, sizeof in, kLitFvf, in);
    IDirect3DVertexBuffer9 *dst = vertexBuffer(dev, 2 * sizeof(ScreenVertex), kScreenFvf);
    IDirect3DVertexBuffer9 *xyzw = vertexBuffer(dev, 64, D3DFVF_XYZW);
    dev->SetFVF(kLitFvf);
    EXPECT_EQ(dev->ProcessVertices(0, 0, 2, dst, nullptr, 0), D3DERR_INVALIDCALL); // no stream
    dev->SetStreamSource(0, src, 0, sizeof(LitVertex));
    EXPECT_EQ(dev->ProcessVertices(0, 0, 2, nullptr, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->ProcessVertices(0, 1, 2, dst, nullptr, 0), D3DERR_INVALIDCALL); // past the destination's end
    EXPECT_EQ(dev->ProcessVertices(3, 0, 2, dst, nullptr, 0), D3DERR_INVALIDCALL); // past the source's end
    EXPECT_EQ(dev->ProcessVertices(0, 0, 1, xyzw, nullptr, 0), D3DERR_INVALIDCALL); // no screen position there
    EXPECT_EQ(dev->ProcessVertices(0, 0, 0, dst, nullptr, 0), D3D_OK);
    EXPECT_EQ(dev->ProcessVertices(2, 0, 2, dst, nullptr, 0), D3D_OK);
    xyzw->Release();
    dst->Release();
    src->Release();
}
