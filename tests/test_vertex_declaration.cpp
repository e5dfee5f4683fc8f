// Vertex declarations and streams: CreateVertexDeclaration's answers, SetFVF and
// SetVertexDeclaration replacing each other as Windows does (Wine's d3d9 tests record it),
// and drawing from declarations: every type fixed function reads, several streams with their
// own offsets and strides, instancing. Each drawing is held to the same picture drawn from
// an FVF vertex; the Vulkan run of these tests holds that backend to it too.
#include "support/test_device.h"

#include <cmath>
#include <vector>

namespace {

IDirect3DVertexDeclaration9 *createDeclaration(IDirect3DDevice9 *device, const D3DVERTEXELEMENT9 *elements)
{
    IDirect3DVertexDeclaration9 *d = nullptr;
    EXPECT_EQ(device->CreateVertexDeclaration(elements, &d), D3D_OK);
    return d;
}

std::vector<D3DVERTEXELEMENT9> elementsOf(IDirect3DVertexDeclaration9 *d)
{
    UINT count = 0;
    EXPECT_EQ(d->GetDeclaration(nullptr, &count), D3D_OK);
    std::vector<D3DVERTEXELEMENT9> e(count);
    EXPECT_EQ(d->GetDeclaration(e.data(), &count), D3D_OK);
    return e;
}

bool sameElements(const std::vector<D3DVERTEXELEMENT9> &a, const std::vector<D3DVERTEXELEMENT9> &b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(D3DVERTEXELEMENT9)) == 0;
}

ULONG refs(IUnknown *o)
{
    o->AddRef();
    return o->Release();
}

const D3DVERTEXELEMENT9 kEnd = D3DDECL_END();

} // namespace

TEST(VertexDeclaration, CreateAndGetDeclaration)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITION, 0},
                                          {1, 4, D3DDECLTYPE_SHORT2N, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_TEXCOORD, 3},
                                          D3DDECL_END()};
    IDirect3DVertexDeclaration9 *d = createDeclaration(dev.device, elements);
    ASSERT_TRUE(d);
    UINT count = 0x1337;
    EXPECT_EQ(d->GetDeclaration(nullptr, &count), D3D_OK);
    EXPECT_EQ(count, 3u); // with D3DDECL_END
    EXPECT_TRUE(sameElements(elementsOf(d), {elements[0], elements[1], elements[2]}));
    EXPECT_EQ(d->GetDeclaration(nullptr, nullptr), D3DERR_INVALIDCALL);
    IDirect3DDevice9 *owner = nullptr;
    EXPECT_EQ(d->GetDevice(&owner), D3D_OK);
    EXPECT_EQ(owner, dev.device);
    owner->Release();

    // Setting it keeps the count the application sees; getting it adds one.
    const ULONG before = refs(d);
    EXPECT_EQ(dev->SetVertexDeclaration(d), D3D_OK);
    EXPECT_EQ(refs(d), before);
    IDirect3DVertexDeclaration9 *current = nullptr;
    EXPECT_EQ(dev->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, d);
    EXPECT_EQ(refs(d), before + 1);
    current->Release();
    // Released while set, it lives on until it is unset.
    EXPECT_EQ(d->Release(), 0u);
    EXPECT_EQ(dev->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_TRUE(sameElements(elementsOf(current), {elements[0], elements[1], elements[2]}));
    current->Release();
    EXPECT_EQ(dev->SetVertexDeclaration(nullptr), D3D_OK);
    EXPECT_EQ(dev->GetVertexDeclaration(&current), D3D_OK);
    EXPECT_EQ(current, nullptr);
}

TEST(VertexDeclaration, RefusesWhatWindowsRefuses)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DVertexDeclaration9 *d = reinterpret_cast<IDirect3DVertexDeclaration9 *>(1);
    EXPECT_EQ(dev->CreateVertexDeclaration(nullptr, &d), D3DERR_INVALIDCALL);
    EXPECT_EQ(d, nullptr);
    const D3DVERTEXELEMENT9 position = {0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0};
    EXPECT_EQ(dev->CreateVertexDeclaration(&position, nullptr), D3DERR_INVALIDCALL);
    // Offsets not a multiple of 4, and UNUSED types (Wine's tests record E_FAIL for both).
    for (WORD offset : {17, 18, 19}) {
        const D3DVERTEXELEMENT9 e[] = {position, {0, offset, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, kEnd};
        EXPECT_EQ(dev->CreateVertexDeclaration(e, &d), E_FAIL) << offset;
    }
    const D3DVERTEXELEMENT9 aligned[] = {position, {0, 20, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, kEnd};
    ASSERT_EQ(dev->CreateVertexDeclaration(aligned, &d), D3D_OK);
    d->Release();
    const D3DVERTEXELEMENT9 unused[] = {position, {0, 16, D3DDECLTYPE_UNUSED, 0, D3DDECLUSAGE_TEXCOORD, 0}, kEnd};
    EXPECT_EQ(dev->CreateVertexDeclaration(unused, &d), E_FAIL);
    const D3DVERTEXELEMENT9 stream16[] = {{16, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, kEnd};
    EXPECT_EQ(dev->CreateVertexDeclaration(stream16, &d), E_FAIL);
    const D3DVERTEXELEMENT9 badType[] = {{0, 0, 18, 0, D3DDECLUSAGE_POSITION, 0}, kEnd};
    EXPECT_EQ(dev->CreateVertexDeclaration(badType, &d), E_FAIL);
    const D3DVERTEXELEMENT9 badUsage[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, 14, 0}, kEnd};
    EXPECT_EQ(dev->CreateVertexDeclaration(badUsage, &d), E_FAIL);
    // No D3DDECL_END within MAXD3DDECLLENGTH elements.
    std::vector<D3DVERTEXELEMENT9> endless(MAXD3DDECLLENGTH + 1, position);
    EXPECT_EQ(dev->CreateVertexDeclaration(endless.data(), &d), E_FAIL);
    // An empty declaration is one.
    ASSERT_EQ(dev->CreateVertexDeclaration(&kEnd, &d), D3D_OK);
    EXPECT_EQ(elementsOf(d).size(), 1u);
    d->Release();
}

// What GetVertexDeclaration gives after SetFVF, and GetFVF after SetVertexDeclaration: the
// answers Wine's vertexdeclaration tests record for Windows.
TEST(VertexDeclaration, SetFvfAndSetVertexDeclarationReplaceEachOther)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    auto afterFvf = [&](DWORD fvf) {
        EXPECT_EQ(dev->SetFVF(fvf), D3D_OK);
        IDirect3DVertexDeclaration9 *d = nullptr;
        EXPECT_EQ(dev->GetVertexDeclaration(&d), D3D_OK);
        if (!d) return std::vector<D3DVERTEXELEMENT9>{};
        std::vector<D3DVERTEXELEMENT9> e = elementsOf(d);
        d->Release();
        return e;
    };
    using E = D3DVERTEXELEMENT9;
    EXPECT_TRUE(sameElements(afterFvf(D3DFVF_XYZW), {E{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITION, 0}, kEnd}));
    EXPECT_TRUE(sameElements(afterFvf(D3DFVF_XYZB5),
                             {E{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                              E{0, 12, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_BLENDWEIGHT, 0},
                              E{0, 28, D3DDECLTYPE_FLOAT1, 0, D3DDECLUSAGE_BLENDINDICES, 0}, kEnd}));
    EXPECT_TRUE(sameElements(afterFvf(D3DFVF_XYZB2 | D3DFVF_LASTBETA_D3DCOLOR),
                             {E{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                              E{0, 12, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_BLENDWEIGHT, 0},
                              E{0, 16, D3DDECLTYPE_UBYTE4, 0, D3DDECLUSAGE_BLENDINDICES, 0}, kEnd}));
    EXPECT_TRUE(sameElements(afterFvf(D3DFVF_XYZB4 | D3DFVF_SPECULAR | D3DFVF_DIFFUSE | D3DFVF_TEXCOORDSIZE2(0) |
                                      D3DFVF_TEXCOORDSIZE3(1) | D3DFVF_TEX2),
                             {E{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                              E{0, 12, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_BLENDWEIGHT, 0},
                              E{0, 28, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                              E{0, 32, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 1},
                              E{0, 36, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0},
                              E{0, 44, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_TEXCOORD, 1}, kEnd}));

    // One declaration per code, shared: three references of the application's to the first.
    dev->SetFVF(D3DFVF_XYZRHW);
    IDirect3DVertexDeclaration9 *d1 = nullptr, *d2 = nullptr, *d3 = nullptr, *d4 = nullptr;
    dev->GetVertexDeclaration(&d1);
    dev->GetVertexDeclaration(&d2);
    dev->SetFVF(D3DFVF_NORMAL);
    dev->GetVertexDeclaration(&d3);
    dev->SetFVF(D3DFVF_XYZRHW);
    dev->GetVertexDeclaration(&d4);
    EXPECT_EQ(d1, d2);
    EXPECT_NE(d1, d3);
    EXPECT_EQ(d1, d4);
    EXPECT_EQ(refs(d1), 3u);
    EXPECT_EQ(refs(d3), 1u);
    // SetFVF(0) changes nothing.
    EXPECT_EQ(dev->SetFVF(0), D3D_OK);
    IDirect3DVertexDeclaration9 *still = nullptr;
    dev->GetVertexDeclaration(&still);
    EXPECT_EQ(still, d1);
    DWORD fvf = 0;
    dev->GetFVF(&fvf);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZRHW));
    for (IDirect3DVertexDeclaration9 *d : {d1, d2, d3, d4, still}) d->Release();

    // GetFVF after SetVertexDeclaration: the code for a position-only declaration, 0 otherwise.
    auto fvfAfter = [&](std::vector<D3DVERTEXELEMENT9> e) {
        e.push_back(kEnd);
        dev->SetFVF(D3DFVF_DIFFUSE | D3DFVF_SPECULAR);
        IDirect3DVertexDeclaration9 *d = createDeclaration(dev.device, e.data());
        dev->SetVertexDeclaration(d);
        DWORD code = 0xdeadbeef;
        EXPECT_EQ(dev->GetFVF(&code), D3D_OK);
        dev->SetVertexDeclaration(nullptr);
        d->Release();
        return code;
    };
    EXPECT_EQ(fvfAfter({E{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}}), DWORD(D3DFVF_XYZ));
    EXPECT_EQ(fvfAfter({E{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0}}), DWORD(D3DFVF_XYZRHW));
    EXPECT_EQ(fvfAfter({E{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0}}), 0u);
    EXPECT_EQ(fvfAfter({E{0, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 1}}), 0u);
    EXPECT_EQ(fvfAfter({E{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 1}}), 0u);
    EXPECT_EQ(fvfAfter({}), 0u);
    EXPECT_EQ(fvfAfter({E{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITIONT, 0},
                        E{0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0}}),
              0u);
}

namespace {

// The scene every drawing test draws: a lit, textured, vertex-coloured quad.
struct Corner {
    float x, y, z;
    float nx, ny, nz;
    D3DCOLOR color;
    float u, v;
};
const DWORD kCornerFvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_TEX1;
// Corners at multiples of 0.1 (shorts of 8 scaled by a world matrix of 0.1), normals leaning
// four ways, colours of whole steps, texture coordinates of 0 and 1.
const Corner kCorners[4] = {
    {-0.8f, 0.8f, 0.5f, 0.0f, 0.0f, -1.0f, D3DCOLOR_ARGB(255, 255, 51, 102), 0.0f, 0.0f},
    {0.8f, 0.8f, 0.5f, 0.6f, 0.0f, -0.8f, D3DCOLOR_ARGB(255, 204, 255, 0), 1.0f, 0.0f},
    {-0.8f, -0.8f, 0.5f, 0.0f, 0.6f, -0.8f, D3DCOLOR_ARGB(255, 0, 153, 255), 0.0f, 1.0f},
    {0.8f, -0.8f, 0.5f, -0.6f, 0.0f, -0.8f, D3DCOLOR_ARGB(255, 255, 255, 255), 1.0f, 1.0f},
};
const uint16_t kQuad[6] = {0, 1, 2, 2, 1, 3};

class DeclarationScene {
public:
    DeclarationScene() : dev(32, 32)
    {
        if (!dev) return;
        dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        D3DLIGHT9 light = {};
        light.Type = D3DLIGHT_DIRECTIONAL;
        light.Diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
        light.Direction = {0.3f, -0.2f, 1.0f};
        dev->SetLight(0, &light);
        dev->LightEnable(0, TRUE);
        D3DMATERIAL9 material = {};
        material.Diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
        dev->SetMaterial(&material);
        // A 2 x 2 texture, point-sampled: four quarters of the quad.
        dev->CreateTexture(2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture, nullptr);
        D3DLOCKED_RECT r;
        texture->LockRect(0, &r, nullptr, 0);
        const DWORD texels[4] = {0xffffffff, 0xff8080ff, 0xffff8080, 0xff80ff80};
        for (int y = 0; y < 2; ++y) std::memcpy(static_cast<uint8_t *>(r.pBits) + y * r.Pitch, texels + 2 * y, 8);
        texture->UnlockRect(0);
        dev->SetTexture(0, texture);
        dev->CreateIndexBuffer(sizeof kQuad, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &indices, nullptr);
        void *p;
        indices->Lock(0, 0, &p, 0);
        std::memcpy(p, kQuad, sizeof kQuad);
        indices->Unlock();
    }
    ~DeclarationScene()
    {
        for (IDirect3DVertexBuffer9 *b : buffers) b->Release();
        if (indices) indices->Release();
        if (texture) texture->Release();
    }

    // A vertex buffer holding `bytes`.
    IDirect3DVertexBuffer9 *buffer(const void *bytes, UINT size)
    {
        IDirect3DVertexBuffer9 *b = nullptr;
        EXPECT_EQ(dev->CreateVertexBuffer(size, 0, 0, D3DPOOL_MANAGED, &b, nullptr), D3D_OK);
        void *p;
        b->Lock(0, 0, &p, 0);
        std::memcpy(p, bytes, size);
        b->Unlock();
        buffers.push_back(b);
        return b;
    }

    // The quad drawn from whatever streams and declaration are set.
    std::vector<uint32_t> draw(float scale = 1.0f)
    {
        D3DMATRIX world = {};
        world._11 = world._22 = world._33 = scale;
        world._44 = 1.0f;
        dev->SetTransform(D3DTS_WORLD, &world);
        dev->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);
        dev->SetIndices(indices);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2), D3D_OK);
        dev->EndScene();
        return dev.readBack();
    }

    // The quad from one FVF vertex buffer: what every declaration must draw.
    std::vector<uint32_t> drawFvf()
    {
        dev->SetStreamSource(0, buffer(kCorners, sizeof kCorners), 0, sizeof(Corner));
        dev->SetFVF(kCornerFvf);
        return draw();
    }

    TestDevice dev;
    IDirect3DTexture9 *texture = nullptr;
    IDirect3DIndexBuffer9 *indices = nullptr;
    std::vector<IDirect3DVertexBuffer9 *> buffers;
};

template <typename T>
void put(std::vector<uint8_t> &bytes, size_t at, const T &value)
{
    if (bytes.size() < at + sizeof value) bytes.resize(at + sizeof value);
    std::memcpy(bytes.data() + at, &value, sizeof value);
}

uint16_t toHalf(float f) // exact for the values used here (0, +-0.5, +-0.6..., 1)
{
    uint32_t u;
    std::memcpy(&u, &f, 4);
    const uint32_t sign = (u >> 16) & 0x8000;
    const int exponent = int((u >> 23) & 0xFF) - 127 + 15;
    if ((u & 0x7FFFFFFF) == 0) return uint16_t(sign);
    return uint16_t(sign | uint32_t(exponent) << 10 | ((u >> 13) & 0x3FF));
}

int16_t snorm16(float f) { return int16_t(std::lround(f * 32767.0f)); }

} // namespace

TEST(VertexDeclaration, OneStreamOfFvfTypesDrawsAsTheFvf)
{
    DeclarationScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<uint32_t> reference = s.drawFvf();
    ASSERT_GT(litPixels(reference), 300);
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                          {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0},
                                          {0, 24, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                          {0, 28, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0},
                                          kEnd};
    IDirect3DVertexDeclaration9 *d = createDeclaration(s.dev.device, elements);
    s.dev->SetVertexDeclaration(d);
    EXPECT_EQ(maxDifference(s.draw(), reference), 0);
    // The same elements in another order, and the vertex in a wider stride at an offset.
    const D3DVERTEXELEMENT9 shuffled[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                          {0, 16, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                          {0, 20, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0},
                                          {0, 32, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0},
                                          kEnd};
    std::vector<uint8_t> bytes(8); // 8 bytes skipped by the stream offset
    for (int i = 0; i < 4; ++i) {
        const Corner &c = kCorners[i];
        const size_t v = 8 + 48 * i;
        put(bytes, v, c.x), put(bytes, v + 4, c.y), put(bytes, v + 8, c.z);
        put(bytes, v + 16, c.color);
        put(bytes, v + 20, c.u), put(bytes, v + 24, c.v);
        put(bytes, v + 32, c.nx), put(bytes, v + 36, c.ny), put(bytes, v + 40, c.nz);
        put(bytes, v + 44, 0xdeadbeefu);
    }
    IDirect3DVertexDeclaration9 *d2 = createDeclaration(s.dev.device, shuffled);
    s.dev->SetVertexDeclaration(d2);
    s.dev->SetStreamSource(0, s.buffer(bytes.data(), UINT(bytes.size())), 8, 48);
    EXPECT_EQ(maxDifference(s.draw(), reference), 0);
    d->Release();
    d2->Release();
}

TEST(VertexDeclaration, ThreeStreamsWithTheirOwnOffsetsAndStrides)
{
    DeclarationScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<uint32_t> reference = s.drawFvf();
    // Positions alone; normals and colours interleaved behind 4 bytes of something else;
    // texture coordinates at a stream offset.
    std::vector<uint8_t> positions, normalsColors, texCoords(16, 0xAB);
    for (int i = 0; i < 4; ++i) {
        const Corner &c = kCorners[i];
        put(positions, 12 * i, c.x), put(positions, 12 * i + 4, c.y), put(positions, 12 * i + 8, c.z);
        put(normalsColors, 20 * i, 0x12345678u);
        put(normalsColors, 20 * i + 4, c.nx), put(normalsColors, 20 * i + 8, c.ny), put(normalsColors, 20 * i + 12, c.nz);
        put(normalsColors, 20 * i + 16, c.color);
        put(texCoords, 16 + 8 * i, c.u), put(texCoords, 16 + 8 * i + 4, c.v);
    }
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                          {1, 4, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0},
                                          {1, 16, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                          {2, 0, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0},
                                          kEnd};
    IDirect3DVertexDeclaration9 *d = createDeclaration(s.dev.device, elements);
    s.dev->SetVertexDeclaration(d);
    s.dev->SetStreamSource(0, s.buffer(positions.data(), UINT(positions.size())), 0, 12);
    s.dev->SetStreamSource(1, s.buffer(normalsColors.data(), UINT(normalsColors.size())), 0, 20);
    s.dev->SetStreamSource(2, s.buffer(texCoords.data(), UINT(texCoords.size())), 16, 8);
    EXPECT_EQ(maxDifference(s.draw(), reference), 0);

    // Not indexed, from a start vertex: the last two corners as a strip of... one triangle.
    s.dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
    s.dev->BeginScene();
    EXPECT_EQ(s.dev->DrawPrimitive(D3DPT_TRIANGLESTRIP, 1, 1), D3D_OK); // corners 1, 2, 3
    s.dev->EndScene();
    const std::vector<uint32_t> strip = s.dev.readBack();
    EXPECT_EQ(strip[31 * 32 + 30] & 0xffffff, 0u) << "outside the quad";
    EXPECT_LE(maxDifference({strip[28 * 32 + 28]}, {reference[28 * 32 + 28]}), 1) << "in the triangle";
    EXPECT_EQ(strip[4 * 32 + 4] & 0xffffff, 0u) << "corner 0 is not drawn";

    // A stream the declaration reads and nothing bound there; one too short for the draw.
    s.dev->SetStreamSource(2, nullptr, 0, 0);
    s.dev->BeginScene();
    EXPECT_EQ(s.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2), D3DERR_INVALIDCALL);
    s.dev->SetStreamSource(2, s.buffer(texCoords.data(), UINT(texCoords.size())), 24, 8);
    EXPECT_EQ(s.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2), D3DERR_INVALIDCALL);
    // A UP draw has stream 0 only.
    EXPECT_EQ(s.dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, positions.data(), 12), D3DERR_INVALIDCALL);
    s.dev->EndScene();
    d->Release();
}

// Every type fixed function reads, gathered into floats and D3DCOLORs: the same picture as
// the FVF within 1/255 (SHORT4N and DEC3N normals round the leaning ones a little).
TEST(VertexDeclaration, EveryDeclarationTypeDrawsAsTheFvf)
{
    DeclarationScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<uint32_t> reference = s.drawFvf();
    struct Variant {
        const char *name;
        BYTE position, normal, color, texCoord;
    };
    const Variant variants[] = {
        {"SHORT4 / FLOAT16_4 / UBYTE4N / SHORT2N", D3DDECLTYPE_SHORT4, D3DDECLTYPE_FLOAT16_4, D3DDECLTYPE_UBYTE4N,
         D3DDECLTYPE_SHORT2N},
        {"FLOAT3 / SHORT4N / FLOAT4 / USHORT2N", D3DDECLTYPE_FLOAT3, D3DDECLTYPE_SHORT4N, D3DDECLTYPE_FLOAT4,
         D3DDECLTYPE_USHORT2N},
        {"FLOAT4 / DEC3N / USHORT4N / FLOAT16_2", D3DDECLTYPE_FLOAT4, D3DDECLTYPE_DEC3N, D3DDECLTYPE_USHORT4N,
         D3DDECLTYPE_FLOAT16_2},
        {"FLOAT3 / FLOAT4 / SHORT4N / SHORT2", D3DDECLTYPE_FLOAT3, D3DDECLTYPE_FLOAT4, D3DDECLTYPE_SHORT4N,
         D3DDECLTYPE_SHORT2},
        {"FLOAT3 / FLOAT3 / FLOAT3 / UBYTE4", D3DDECLTYPE_FLOAT3, D3DDECLTYPE_FLOAT3, D3DDECLTYPE_FLOAT3,
         D3DDECLTYPE_UBYTE4},
        {"FLOAT3 / FLOAT3 / D3DCOLOR / D3DCOLOR", D3DDECLTYPE_FLOAT3, D3DDECLTYPE_FLOAT3, D3DDECLTYPE_D3DCOLOR,
         D3DDECLTYPE_D3DCOLOR},
        {"FLOAT3 / FLOAT3 / D3DCOLOR / UDEC3", D3DDECLTYPE_FLOAT3, D3DDECLTYPE_FLOAT3, D3DDECLTYPE_D3DCOLOR,
         D3DDECLTYPE_UDEC3},
        {"FLOAT3 / FLOAT3 / D3DCOLOR / DEC3N", D3DDECLTYPE_FLOAT3, D3DDECLTYPE_FLOAT3, D3DDECLTYPE_D3DCOLOR,
         D3DDECLTYPE_DEC3N},
    };
    for (const Variant &variant : variants) {
        SCOPED_TRACE(variant.name);
        // One stream of 64-byte vertices: position at 0, normal at 16, colour at 32, texture coordinates at 48.
        std::vector<uint8_t> bytes(4 * 64);
        const bool shortPosition = variant.position == D3DDECLTYPE_SHORT4;
        for (int i = 0; i < 4; ++i) {
            const Corner &c = kCorners[i];
            const size_t v = 64 * i;
            const float rgba[4] = {float((c.color >> 16) & 0xFF) / 255.0f, float((c.color >> 8) & 0xFF) / 255.0f,
                                   float(c.color & 0xFF) / 255.0f, float(c.color >> 24) / 255.0f};
            if (shortPosition) { // tenths: 8 is 0.8, 5 is 0.5, drawn with a world scale of 0.1
                const int16_t p[4] = {int16_t(std::lround(c.x * 10)), int16_t(std::lround(c.y * 10)), 5, 1};
                put(bytes, v, p);
            } else {
                const float p[4] = {c.x, c.y, c.z, 1.0f};
                put(bytes, v, p);
            }
            const float n[3] = {c.nx, c.ny, c.nz};
            switch (variant.normal) {
            case D3DDECLTYPE_FLOAT3: put(bytes, v + 16, n); break;
            case D3DDECLTYPE_FLOAT4: { const float n4[4] = {n[0], n[1], n[2], 7.0f}; put(bytes, v + 16, n4); break; }
            case D3DDECLTYPE_FLOAT16_4: {
                const uint16_t h[4] = {toHalf(n[0]), toHalf(n[1]), toHalf(n[2]), toHalf(1.0f)};
                put(bytes, v + 16, h);
                break;
            }
            case D3DDECLTYPE_SHORT4N: {
                const int16_t q[4] = {snorm16(n[0]), snorm16(n[1]), snorm16(n[2]), 0};
                put(bytes, v + 16, q);
                break;
            }
            case D3DDECLTYPE_DEC3N: {
                uint32_t packed = 0;
                for (int k = 0; k < 3; ++k) packed |= (uint32_t(std::lround(n[k] * 511.0f)) & 0x3FF) << (10 * k);
                put(bytes, v + 16, packed);
                break;
            }
            }
            switch (variant.color) {
            case D3DDECLTYPE_D3DCOLOR: put(bytes, v + 32, c.color); break;
            case D3DDECLTYPE_UBYTE4N: {
                const uint8_t b[4] = {uint8_t((c.color >> 16) & 0xFF), uint8_t((c.color >> 8) & 0xFF),
                                      uint8_t(c.color & 0xFF), uint8_t(c.color >> 24)};
                put(bytes, v + 32, b);
                break;
            }
            case D3DDECLTYPE_FLOAT4: put(bytes, v + 32, rgba); break;
            case D3DDECLTYPE_FLOAT3: { const float rgb[3] = {rgba[0], rgba[1], rgba[2]}; put(bytes, v + 32, rgb); break; }
            case D3DDECLTYPE_USHORT4N: {
                uint16_t q[4];
                for (int k = 0; k < 4; ++k) q[k] = uint16_t(std::lround(rgba[k] * 65535.0f));
                put(bytes, v + 32, q);
                break;
            }
            case D3DDECLTYPE_SHORT4N: {
                int16_t q[4];
                for (int k = 0; k < 4; ++k) q[k] = snorm16(rgba[k]);
                put(bytes, v + 32, q);
                break;
            }
            }
            const bool one[2] = {c.u > 0.5f, c.v > 0.5f};
            switch (variant.texCoord) {
            case D3DDECLTYPE_SHORT2N: { const int16_t t[2] = {int16_t(one[0] * 32767), int16_t(one[1] * 32767)}; put(bytes, v + 48, t); break; }
            case D3DDECLTYPE_USHORT2N: { const uint16_t t[2] = {uint16_t(one[0] * 65535), uint16_t(one[1] * 65535)}; put(bytes, v + 48, t); break; }
            case D3DDECLTYPE_FLOAT16_2: { const uint16_t t[2] = {toHalf(c.u), toHalf(c.v)}; put(bytes, v + 48, t); break; }
            case D3DDECLTYPE_SHORT2: { const int16_t t[2] = {int16_t(one[0]), int16_t(one[1])}; put(bytes, v + 48, t); break; }
            case D3DDECLTYPE_UBYTE4: { const uint8_t t[4] = {uint8_t(one[0]), uint8_t(one[1]), 0, 0}; put(bytes, v + 48, t); break; }
            case D3DDECLTYPE_D3DCOLOR: put(bytes, v + 48, D3DCOLOR_ARGB(0, one[0] ? 255 : 0, one[1] ? 255 : 0, 0)); break;
            case D3DDECLTYPE_UDEC3: put(bytes, v + 48, uint32_t(one[0]) | uint32_t(one[1]) << 10); break;
            case D3DDECLTYPE_DEC3N: put(bytes, v + 48, uint32_t(one[0] ? 511 : 0) | uint32_t(one[1] ? 511 : 0) << 10); break;
            }
        }
        const D3DVERTEXELEMENT9 elements[] = {{0, 0, variant.position, 0, D3DDECLUSAGE_POSITION, 0},
                                              {0, 16, variant.normal, 0, D3DDECLUSAGE_NORMAL, 0},
                                              {0, 32, variant.color, 0, D3DDECLUSAGE_COLOR, 0},
                                              {0, 48, variant.texCoord, 0, D3DDECLUSAGE_TEXCOORD, 0},
                                              kEnd};
        IDirect3DVertexDeclaration9 *d = createDeclaration(s.dev.device, elements);
        s.dev->SetVertexDeclaration(d);
        s.dev->SetStreamSource(0, s.buffer(bytes.data(), UINT(bytes.size())), 0, 64);
        EXPECT_LE(maxDifference(s.draw(shortPosition ? 0.1f : 1.0f), reference), 1);
        d->Release();
    }
}

TEST(VertexDeclaration, UserPointerDrawsReadTheDeclaration)
{
    DeclarationScene s;
    ASSERT_TRUE(s.dev);
    const std::vector<uint32_t> reference = s.drawFvf();
    // The corners with SHORT2N texture coordinates in place of the floats (gathered), then as
    // they are (drawn as they are).
    struct Packed {
        float x, y, z, nx, ny, nz;
        D3DCOLOR color;
        int16_t u, v;
    } packed[4];
    for (int i = 0; i < 4; ++i) {
        const Corner &c = kCorners[i];
        packed[i] = {c.x, c.y, c.z, c.nx, c.ny, c.nz, c.color, int16_t(c.u * 32767), int16_t(c.v * 32767)};
    }
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                          {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0},
                                          {0, 24, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                          {0, 28, D3DDECLTYPE_SHORT2N, 0, D3DDECLUSAGE_TEXCOORD, 0},
                                          kEnd};
    IDirect3DVertexDeclaration9 *d = createDeclaration(s.dev.device, elements);
    s.dev->SetVertexDeclaration(d);
    s.dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
    s.dev->BeginScene();
    EXPECT_EQ(s.dev->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, kQuad, D3DFMT_INDEX16, packed, sizeof(Packed)),
              D3D_OK);
    s.dev->EndScene();
    EXPECT_EQ(maxDifference(s.dev.readBack(), reference), 0);
    d->Release();

    const D3DVERTEXELEMENT9 fvfLike[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                         {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0},
                                         {0, 24, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                         {0, 28, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0},
                                         kEnd};
    d = createDeclaration(s.dev.device, fvfLike);
    s.dev->SetVertexDeclaration(d);
    const Corner strip[4] = {kCorners[0], kCorners[1], kCorners[2], kCorners[3]};
    s.dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
    s.dev->BeginScene();
    EXPECT_EQ(s.dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, strip, sizeof(Corner)), D3D_OK);
    s.dev->EndScene();
    EXPECT_LE(maxDifference(s.dev.readBack(), reference), 1); // the strip splits the quad the other way
    d->Release();
}

// Instancing: stream 0 as INDEXEDDATA | 4 draws the quad four times, each reading stream 1,
// INSTANCEDATA | 1, at its own vertex: four colours added up by the blend.
TEST(VertexDeclaration, InstancingDrawsEachInstanceWithItsOwnData)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    const float positions[4][4] = {{0, 0, 0.5f, 1}, {16, 0, 0.5f, 1}, {0, 16, 0.5f, 1}, {16, 16, 0.5f, 1}};
    const D3DCOLOR instanceColors[4] = {0xff100000, 0xff200000, 0xff000040, 0xff000800};
    IDirect3DVertexBuffer9 *geometry = nullptr, *perInstance = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    void *p;
    ASSERT_EQ(dev->CreateVertexBuffer(sizeof positions, 0, 0, D3DPOOL_MANAGED, &geometry, nullptr), D3D_OK);
    geometry->Lock(0, 0, &p, 0), std::memcpy(p, positions, sizeof positions), geometry->Unlock();
    ASSERT_EQ(dev->CreateVertexBuffer(sizeof instanceColors, 0, 0, D3DPOOL_MANAGED, &perInstance, nullptr), D3D_OK);
    perInstance->Lock(0, 0, &p, 0), std::memcpy(p, instanceColors, sizeof instanceColors), perInstance->Unlock();
    ASSERT_EQ(dev->CreateIndexBuffer(sizeof kQuad, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib, nullptr), D3D_OK);
    ib->Lock(0, 0, &p, 0), std::memcpy(p, kQuad, sizeof kQuad), ib->Unlock();
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0},
                                          {1, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0},
                                          kEnd};
    IDirect3DVertexDeclaration9 *d = createDeclaration(dev.device, elements);
    dev->SetVertexDeclaration(d);
    dev->SetStreamSource(0, geometry, 0, 16);
    dev->SetStreamSource(1, perInstance, 0, 4);
    dev->SetIndices(ib);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
    dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
    auto drawn = [&] {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2), D3D_OK);
        dev->EndScene();
        return dev.readBack()[8 * 16 + 8] & 0xffffff;
    };
    EXPECT_EQ(dev->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INDEXEDDATA | 4), D3D_OK);
    EXPECT_EQ(dev->SetStreamSourceFreq(1, D3DSTREAMSOURCE_INSTANCEDATA | 1), D3D_OK);
    EXPECT_EQ(drawn(), 0x300840u);
    // Two instances to a colour: the first two colours, each twice.
    EXPECT_EQ(dev->SetStreamSourceFreq(1, D3DSTREAMSOURCE_INSTANCEDATA | 2), D3D_OK);
    EXPECT_EQ(drawn(), 0x600000u);
    // Not instanced: stream 1 is read per vertex, each corner its own colour.
    dev->SetStreamSourceFreq(0, 1);
    dev->SetStreamSourceFreq(1, 1);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2);
    dev->EndScene();
    const std::vector<uint32_t> px = dev.readBack();
    EXPECT_TRUE(nearColor(px[0], 0x100000, 5)); // each corner nearest its own colour
    EXPECT_TRUE(nearColor(px[15 * 16 + 15], 0x000800, 5));
    // The refusals Windows gives.
    EXPECT_EQ(dev->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INSTANCEDATA | 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetStreamSourceFreq(1, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->SetStreamSourceFreq(1, D3DSTREAMSOURCE_INSTANCEDATA | D3DSTREAMSOURCE_INDEXEDDATA | 1),
              D3DERR_INVALIDCALL);
    UINT frequency = 0;
    dev->GetStreamSourceFreq(1, &frequency);
    EXPECT_EQ(frequency, 1u);
    d->Release();
    geometry->Release();
    perInstance->Release();
    ib->Release();
}

// A stream wider than the FVF's vertex: every backend steps by the stream's stride.
TEST(VertexDeclaration, FvfVerticesInAWiderStride)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    struct Padded {
        TlVertex v;
        DWORD padding[3];
    } quad[4] = {{{0, 0, 0.5f, 1, 0xff00ff00}, {}}, {{16, 0, 0.5f, 1, 0xff00ff00}, {}},
                 {{0, 16, 0.5f, 1, 0xff00ff00}, {}}, {{16, 16, 0.5f, 1, 0xff00ff00}, {}}};
    IDirect3DVertexBuffer9 *vb = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(sizeof quad, 0, kTlFvf, D3DPOOL_MANAGED, &vb, nullptr), D3D_OK);
    void *p;
    vb->Lock(0, 0, &p, 0), std::memcpy(p, quad, sizeof quad), vb->Unlock();
    dev->SetStreamSource(0, vb, 0, sizeof(Padded));
    dev->SetFVF(kTlFvf);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    EXPECT_EQ(dev->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    dev->EndScene();
    for (uint32_t px : dev.readBack()) ASSERT_EQ(px & 0xffffff, 0x00ff00u);
    vb->Release();
}

TEST(VertexDeclaration, DeclarationsWithoutAPositionDrawNothing)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    const D3DVERTEXELEMENT9 elements[] = {{0, 0, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, kEnd};
    IDirect3DVertexDeclaration9 *d = createDeclaration(dev.device, elements);
    dev->SetVertexDeclaration(d);
    const DWORD colors[3] = {};
    dev->BeginScene();
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, colors, 4), D3DERR_INVALIDCALL);
    dev->EndScene();
    d->Release();
}
