// D3DXLoadMeshFromX on text .x files, held to what Windows' D3DX returns as Wine's d3dx9 tests
// record it: the vertices a box of quads with face normals becomes (kept where first used,
// copied at the end for each further normal), fan triangulation, the materials with their
// alphas and texture names, vertex colours and texture coordinates, meshes in frames merged
// through the transforms met so far, a file with no mesh; and malformed files refused with
// a line naming where.
#include "support/test_device.h"

#include <d3dx9.h>

#include <cstdio>
#include <string>

namespace {

const char kSimple[] = "xof 0303txt 0032"
                       "Mesh {"
                       "3;"
                       "0.0; 0.0; 0.0;,"
                       "0.0; 1.0; 0.0;,"
                       "1.0; 1.0; 0.0;;"
                       "1;"
                       "3; 0, 1, 2;;"
                       "}";

// A unit cube of six quads, a normal a side, two materials, colours and coordinates per vertex.
const char kBox[] = "xof 0303txt 0032\n"
                    "// a comment\n"
                    "Mesh {\n"
                    "8;\n"
                    "0.0; 0.0; 0.0;, 0.0; 0.0; 1.0;, 0.0; 1.0; 0.0;, 0.0; 1.0; 1.0;,\n"
                    "1.0; 0.0; 0.0;, 1.0; 0.0; 1.0;, 1.0; 1.0; 0.0;, 1.0; 1.0; 1.0;;\n"
                    "6;\n"
                    "4; 0, 1, 3, 2;, 4; 2, 3, 7, 6;, 4; 6, 7, 5, 4;,\n"
                    "4; 1, 0, 4, 5;, 4; 1, 5, 7, 3;, 4; 0, 2, 6, 4;;\n"
                    "MeshNormals {\n"
                    "6; -1.0; 0.0; 0.0;, 0.0; 1.0; 0.0;, 1.0; 0.0; 0.0;,\n"
                    "0.0; -1.0; 0.0;, 0.0; 0.0; 1.0;, 0.0; 0.0; -1.0;;\n"
                    "6; 4; 0, 0, 0, 0;, 4; 1, 1, 1, 1;, 4; 2, 2, 2, 2;,\n"
                    "4; 3, 3, 3, 3;, 4; 4, 4, 4, 4;, 4; 5, 5, 5, 5;;\n"
                    "}\n"
                    "MeshMaterialList materials {\n"
                    "2; 6; 0, 0, 0, 1, 1, 1;;\n"
                    "Material { 0.0; 0.0; 1.0; 1.0;; 0.5; 1.0; 1.0; 1.0;; 0.0; 0.0; 0.0;; }\n"
                    "Material { 1.0; 1.0; 1.0; 1.0;; 1.0; 1.0; 1.0; 1.0;; 0.0; 0.0; 0.0;;\n"
                    "  TextureFilename { \"texture.jpg\"; } }\n"
                    "}\n"
                    "MeshVertexColors {\n"
                    "8; 0; 0.0; 0.0; 0.0; 0.0;;, 1; 0.0; 0.0; 1.0; 0.1;;, 2; 0.0; 1.0; 0.0; 0.2;;,\n"
                    "3; 0.0; 1.0; 1.0; 0.3;;, 4; 1.0; 0.0; 0.0; 0.4;;, 5; 1.0; 0.0; 1.0; 0.5;;,\n"
                    "6; 1.0; 1.0; 0.0; 0.6;;, 7; 1.0; 1.0; 1.0; 0.7;;;\n"
                    "}\n"
                    "MeshTextureCoords {\n"
                    "8; 0.0; 1.0;, 1.0; 1.0;, 0.0; 0.0;, 1.0; 0.0;, 1.0; 1.0;, 0.0; 1.0;, 1.0; 0.0;, 0.0; 0.0;;\n"
                    "}\n"
                    "}\n";

// Three triangles in a frame, with transforms between them (each one met accumulates).
const char kFramed[] = "xof 0303txt 0032"
                       "Frame {"
                       "Mesh { 3; 0.0; 0.0; 0.0;, 0.0; 1.0; 0.0;, 1.0; 1.0; 0.0;; 1; 3; 0, 1, 2;; }"
                       "FrameTransformMatrix { 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0,"
                       " 0.0, 0.0, 2.0, 1.0;; }"
                       "Mesh { 3; 0.0; 0.0; 0.0;, 0.0; 1.0; 0.0;, 2.0; 1.0; 0.0;; 1; 3; 0, 1, 2;; }"
                       "FrameTransformMatrix { 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0,"
                       " 0.0, 0.0, 3.0, 1.0;; }"
                       "Mesh { 3; 0.0; 0.0; 0.0;, 0.0; 1.0; 0.0;, 3.0; 1.0; 0.0;; 1; 3; 0, 1, 2;; }"
                       "}";

struct BoxVertex {
    D3DXVECTOR3 position, normal;
    D3DCOLOR diffuse;
    D3DXVECTOR2 tex;
};

HRESULT load(const char *text, size_t size, IDirect3DDevice9 *device, ID3DXMesh **mesh, ID3DXBuffer **materials = nullptr,
             DWORD *count = nullptr, ID3DXBuffer **adjacency = nullptr, ID3DXBuffer **effects = nullptr)
{
    return D3DXLoadMeshFromXInMemory(text, DWORD(size), D3DXMESH_MANAGED, device, adjacency, materials, effects, count,
                                     mesh);
}

bool sameMaterial(const D3DMATERIAL9 &a, const float d[4], const float amb[4], const float s[4], const float e[4],
                  float power)
{
    auto eq = [](const D3DCOLORVALUE &c, const float v[4]) { return c.r == v[0] && c.g == v[1] && c.b == v[2] && c.a == v[3]; };
    return eq(a.Diffuse, d) && eq(a.Ambient, amb) && eq(a.Specular, s) && eq(a.Emissive, e) && a.Power == power;
}

} // namespace

TEST(XFile, ATriangleWithTheDefaultMaterial)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *materials = nullptr, *adjacency = nullptr, *effects = nullptr;
    DWORD count = 0;
    ASSERT_EQ(load(kSimple, sizeof(kSimple) - 1, dev.device, &mesh, &materials, &count, &adjacency, &effects), D3D_OK);
    EXPECT_EQ(mesh->GetFVF(), DWORD(D3DFVF_XYZ));
    ASSERT_EQ(mesh->GetNumVertices(), 3u);
    ASSERT_EQ(mesh->GetNumFaces(), 1u);
    D3DXVECTOR3 *v = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, reinterpret_cast<void **>(&v)), D3D_OK);
    EXPECT_EQ(v[2], D3DXVECTOR3(1.0f, 1.0f, 0.0f));
    mesh->UnlockVertexBuffer();
    // No material in the file: one of D3DX's own, grey with alpha 0.
    ASSERT_EQ(count, 1u);
    const D3DXMATERIAL *m = static_cast<const D3DXMATERIAL *>(materials->GetBufferPointer());
    const float grey[4] = {0.5f, 0.5f, 0.5f, 0.0f}, zero[4] = {0, 0, 0, 0};
    EXPECT_TRUE(sameMaterial(m[0].MatD3D, grey, zero, grey, zero, 0.0f));
    EXPECT_EQ(m[0].pTextureFilename, nullptr);
    const D3DXEFFECTINSTANCE *e = static_cast<const D3DXEFFECTINSTANCE *>(effects->GetBufferPointer());
    EXPECT_EQ(e[0].pEffectFilename, nullptr);
    EXPECT_EQ(e[0].NumDefaults, 0u);
    const DWORD *a = static_cast<const DWORD *>(adjacency->GetBufferPointer());
    EXPECT_EQ(a[0], 0xFFFFFFFFu);
    materials->Release();
    adjacency->Release();
    effects->Release();
    mesh->Release();
}

TEST(XFile, ABoxOfQuadsBecomesWindowsVerticesFacesAndMaterials)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *materials = nullptr, *adjacency = nullptr;
    DWORD count = 0;
    ASSERT_EQ(load(kBox, sizeof(kBox) - 1, dev.device, &mesh, &materials, &count, &adjacency), D3D_OK);
    EXPECT_EQ(mesh->GetFVF(), DWORD(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_TEX1));
    ASSERT_EQ(mesh->GetNumVertices(), 24u);
    ASSERT_EQ(mesh->GetNumFaces(), 12u);
    static const WORD indices[36] = {0,  1,  3,  0,  3,  2,  8,  9,  7,  8,  7,  6,  10, 11, 5,  10, 5,  4,
                                     12, 13, 14, 12, 14, 15, 16, 17, 18, 16, 18, 19, 20, 21, 22, 20, 22, 23};
    // Positions of the vertices, their normals' index, colour and texture coordinates, as Windows orders them.
    static const struct {
        float x, y, z;
        int normal; // -x, +y, +x, -y, +z, -z
        D3DCOLOR color;
        float u, v;
    } expected[24] = {{0, 0, 0, 0, 0x00000000, 0, 1}, {0, 0, 1, 0, 0x1a0000ff, 1, 1}, {0, 1, 0, 0, 0x3300ff00, 0, 0},
                      {0, 1, 1, 0, 0x4d00ffff, 1, 0}, {1, 0, 0, 2, 0x66ff0000, 1, 1}, {1, 0, 1, 2, 0x80ff00ff, 0, 1},
                      {1, 1, 0, 1, 0x99ffff00, 1, 0}, {1, 1, 1, 1, 0xb3ffffff, 0, 0}, {0, 1, 0, 1, 0x3300ff00, 0, 0},
                      {0, 1, 1, 1, 0x4d00ffff, 1, 0}, {1, 1, 0, 2, 0x99ffff00, 1, 0}, {1, 1, 1, 2, 0xb3ffffff, 0, 0},
                      {0, 0, 1, 3, 0x1a0000ff, 1, 1}, {0, 0, 0, 3, 0x00000000, 0, 1}, {1, 0, 0, 3, 0x66ff0000, 1, 1},
                      {1, 0, 1, 3, 0x80ff00ff, 0, 1}, {0, 0, 1, 4, 0x1a0000ff, 1, 1}, {1, 0, 1, 4, 0x80ff00ff, 0, 1},
                      {1, 1, 1, 4, 0xb3ffffff, 0, 0}, {0, 1, 1, 4, 0x4d00ffff, 1, 0}, {0, 0, 0, 5, 0x00000000, 0, 1},
                      {0, 1, 0, 5, 0x3300ff00, 0, 0}, {1, 1, 0, 5, 0x99ffff00, 1, 0}, {1, 0, 0, 5, 0x66ff0000, 1, 1}};
    static const D3DXVECTOR3 normals[6] = {D3DXVECTOR3(-1, 0, 0), D3DXVECTOR3(0, 1, 0),  D3DXVECTOR3(1, 0, 0),
                                           D3DXVECTOR3(0, -1, 0), D3DXVECTOR3(0, 0, 1), D3DXVECTOR3(0, 0, -1)};
    BoxVertex *v = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, reinterpret_cast<void **>(&v)), D3D_OK);
    for (int i = 0; i < 24; ++i) {
        EXPECT_EQ(v[i].position, D3DXVECTOR3(expected[i].x, expected[i].y, expected[i].z)) << "vertex " << i;
        EXPECT_EQ(v[i].normal, normals[expected[i].normal]) << "vertex " << i;
        EXPECT_EQ(v[i].diffuse, expected[i].color) << "vertex " << i;
        EXPECT_EQ(v[i].tex, D3DXVECTOR2(expected[i].u, expected[i].v)) << "vertex " << i;
    }
    mesh->UnlockVertexBuffer();
    WORD *idx = nullptr;
    ASSERT_EQ(mesh->LockIndexBuffer(D3DLOCK_READONLY, reinterpret_cast<void **>(&idx)), D3D_OK);
    for (int i = 0; i < 36; ++i) EXPECT_EQ(idx[i], indices[i]) << "index " << i;
    mesh->UnlockIndexBuffer();
    DWORD *attributes = nullptr;
    ASSERT_EQ(mesh->LockAttributeBuffer(D3DLOCK_READONLY, &attributes), D3D_OK);
    EXPECT_EQ(attributes[5], 0u); // the third quad's second triangle
    EXPECT_EQ(attributes[6], 1u);
    mesh->UnlockAttributeBuffer();

    ASSERT_EQ(count, 2u);
    const D3DXMATERIAL *m = static_cast<const D3DXMATERIAL *>(materials->GetBufferPointer());
    const float blue[4] = {0, 0, 1, 1}, white[4] = {1, 1, 1, 1}, ambient[4] = {0, 0, 0, 1}, emissive[4] = {0, 0, 0, 1};
    EXPECT_TRUE(sameMaterial(m[0].MatD3D, blue, ambient, white, emissive, 0.5f));
    EXPECT_EQ(m[0].pTextureFilename, nullptr);
    EXPECT_TRUE(sameMaterial(m[1].MatD3D, white, ambient, white, emissive, 1.0f));
    ASSERT_NE(m[1].pTextureFilename, nullptr);
    EXPECT_STREQ(m[1].pTextureFilename, "texture.jpg");
    // The adjacency is GenerateAdjacency's at epsilon 0.
    DWORD generated[36];
    ASSERT_EQ(mesh->GenerateAdjacency(0.0f, generated), D3D_OK);
    EXPECT_EQ(std::memcmp(generated, adjacency->GetBufferPointer(), sizeof(generated)), 0);
    materials->Release();
    adjacency->Release();
    mesh->Release();
}

TEST(XFile, MeshesInFramesAreMergedThroughTheTransformsMetSoFar)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    ID3DXMesh *mesh = nullptr;
    DWORD count = 0;
    ID3DXBuffer *materials = nullptr;
    ASSERT_EQ(load(kFramed, sizeof(kFramed) - 1, dev.device, &mesh, &materials, &count), D3D_OK);
    ASSERT_EQ(mesh->GetNumVertices(), 9u);
    static const D3DXVECTOR3 merged[9] = {D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0), D3DXVECTOR3(1, 1, 0),
                                          D3DXVECTOR3(0, 0, 2), D3DXVECTOR3(0, 1, 2), D3DXVECTOR3(2, 1, 2),
                                          D3DXVECTOR3(0, 0, 5), D3DXVECTOR3(0, 1, 5), D3DXVECTOR3(3, 1, 5)};
    D3DXVECTOR3 *v = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, reinterpret_cast<void **>(&v)), D3D_OK);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(v[i], merged[i]) << "vertex " << i;
    mesh->UnlockVertexBuffer();
    WORD *idx = nullptr;
    ASSERT_EQ(mesh->LockIndexBuffer(D3DLOCK_READONLY, reinterpret_cast<void **>(&idx)), D3D_OK);
    for (WORD i = 0; i < 9; ++i) EXPECT_EQ(idx[i], i);
    mesh->UnlockIndexBuffer();
    EXPECT_EQ(count, 1u); // one default material for all three
    materials->Release();
    mesh->Release();
}

TEST(XFile, BadCallsAndBadFilesAreRefusedWithWhere)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    ID3DXMesh *mesh = nullptr;
    EXPECT_EQ(D3DXLoadMeshFromXInMemory(nullptr, 0, D3DXMESH_MANAGED, dev.device, nullptr, nullptr, nullptr, nullptr, &mesh),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(load(kSimple, 0, dev.device, &mesh), D3DERR_INVALIDCALL);
    EXPECT_EQ(load(kSimple, sizeof(kSimple) - 1, nullptr, &mesh), D3DERR_INVALIDCALL);
    EXPECT_EQ(load(kSimple, sizeof(kSimple) - 1, dev.device, nullptr), D3DERR_INVALIDCALL);
    const char empty[] = "xof 0303txt 0032";
    EXPECT_EQ(load(empty, sizeof(empty) - 1, dev.device, &mesh), E_FAIL);

    testing::internal::CaptureStderr();
    const char binary[] = "xof 0303bin 0032\x01\x02";
    EXPECT_EQ(load(binary, sizeof(binary) - 1, dev.device, &mesh), D3DXERR_INVALIDDATA);
    const char outOfRange[] = "xof 0303txt 0032\nMesh {\n3; 0;0;0;, 0;1;0;, 1;1;0;;\n1;\n3; 0, 1, 7;;\n}";
    EXPECT_EQ(load(outOfRange, sizeof(outOfRange) - 1, dev.device, &mesh), D3DXERR_INVALIDDATA);
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_NE(said.find("(memory):5: an index is out of range"), std::string::npos) << said;
    EXPECT_NE(said.find("text format"), std::string::npos) << said;

    // Every prefix of a good file is refused or read, never read past (the asan preset checks).
    testing::internal::CaptureStderr();
    for (size_t n = 1; n < sizeof(kBox) - 1; ++n) {
        ID3DXMesh *m = nullptr;
        const HRESULT hr = load(kBox, n, dev.device, &m);
        EXPECT_TRUE(hr == D3DXERR_INVALIDDATA || hr == E_FAIL || hr == D3D_OK) << n;
        if (m) m->Release();
    }
    const char huge[] = "xof 0303txt 0032 Mesh { 4000000000; 0;0;0;; 1; 3; 0,0,0;; }";
    EXPECT_EQ(load(huge, sizeof(huge) - 1, dev.device, &mesh), D3DXERR_INVALIDDATA);
    const char unknownMaterial[] = "xof 0303txt 0032 Mesh { 3; 0;0;0;, 0;1;0;, 1;1;0;; 1; 3; 0,1,2;;"
                                   " MeshMaterialList { 1; 1; 0;; { Nowhere } } }";
    EXPECT_EQ(load(unknownMaterial, sizeof(unknownMaterial) - 1, dev.device, &mesh), D3DXERR_INVALIDDATA);
    testing::internal::GetCapturedStderr();

    // A material defined at the top and referred to by name.
    const char referenced[] = "xof 0303txt 0032 Material Red { 1.0; 0.0; 0.0; 1.0;; 2.0; 0;0;0;; 0;0;0;; }"
                              " Mesh { 3; 0;0;0;, 0;1;0;, 1;1;0;; 1; 3; 0,1,2;;"
                              " MeshMaterialList { 1; 1; 0;; { Red } } }";
    ID3DXBuffer *materials = nullptr;
    DWORD count = 0;
    ASSERT_EQ(load(referenced, sizeof(referenced) - 1, dev.device, &mesh, &materials, &count), D3D_OK);
    ASSERT_EQ(count, 1u);
    EXPECT_EQ(static_cast<const D3DXMATERIAL *>(materials->GetBufferPointer())[0].MatD3D.Diffuse.r, 1.0f);
    EXPECT_EQ(static_cast<const D3DXMATERIAL *>(materials->GetBufferPointer())[0].MatD3D.Power, 2.0f);
    materials->Release();
    mesh->Release();
}

TEST(XFile, FromAFileWithWindowsSeparators)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    const std::string dir = ::testing::TempDir();
    const std::string path = dir + "tri.x";
    FILE *f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(kSimple, 1, sizeof(kSimple) - 1, f);
    std::fclose(f);
    std::string windows = path;
    for (char &c : windows)
        if (c == '/') c = '\\';
    ID3DXMesh *mesh = nullptr;
    ASSERT_EQ(D3DXLoadMeshFromXA(windows.c_str(), D3DXMESH_SYSTEMMEM, dev.device, nullptr, nullptr, nullptr, nullptr,
                                 &mesh),
              D3D_OK);
    EXPECT_EQ(mesh->GetNumFaces(), 1u);
    mesh->Release();
    const std::wstring wide(path.begin(), path.end());
    ASSERT_EQ(D3DXLoadMeshFromXW(wide.c_str(), 0, dev.device, nullptr, nullptr, nullptr, nullptr, &mesh), D3D_OK);
    mesh->Release();
    testing::internal::CaptureStderr();
    EXPECT_EQ(D3DXLoadMeshFromXA("no such file.x", 0, dev.device, nullptr, nullptr, nullptr, nullptr, &mesh),
              D3DXERR_INVALIDDATA);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("no such file.x"), std::string::npos);
    std::remove(path.c_str());
}
