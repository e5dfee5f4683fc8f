// Cube textures: six faces of levels, locked and described per face; sampled by the
// direction (u, v, w) as D3D9's face table has it, point and linear (within the face, by
// the address modes, as D3D9's cube maps are not seamless), by level; fed by texgen for environment mapping (the
// reflection vector, the camera-space normal, through a texture transform); D3DX's cube
// map loaders read DDS cube maps; and what D3D9 refuses.
#include "support/test_device.h"

#include <cstdio>
#include <fstream>
#include <iterator>

namespace {

// One colour per face, in D3DCUBEMAP_FACES order.
constexpr uint32_t kFaceColor[6] = {0xffff0000, 0xff00ff00, 0xff0000ff, 0xffffff00, 0xffff00ff, 0xff00ffff};

void fillFace(IDirect3DCubeTexture9 *cube, UINT face, UINT level, uint32_t color)
{
    D3DSURFACE_DESC desc;
    ASSERT_EQ(cube->GetLevelDesc(level, &desc), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(cube->LockRect(D3DCUBEMAP_FACES(face), level, &lr, nullptr, 0), D3D_OK);
    for (UINT y = 0; y < desc.Height; ++y)
        for (UINT x = 0; x < desc.Width; ++x)
            reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch)[x] = color;
    ASSERT_EQ(cube->UnlockRect(D3DCUBEMAP_FACES(face), level), D3D_OK);
}

// A managed cube whose every level of face f is kFaceColor[f] (level l > 0: scaled by 1/2^l
// in green's place, so a level shows which it is).
IDirect3DCubeTexture9 *faceColoredCube(TestDevice &dev, UINT edge, UINT levels)
{
    IDirect3DCubeTexture9 *cube = nullptr;
    EXPECT_EQ(dev->CreateCubeTexture(edge, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr), D3D_OK);
    if (!cube) return nullptr;
    for (UINT f = 0; f < 6; ++f)
        for (UINT l = 0; l < cube->GetLevelCount(); ++l)
            fillFace(cube, f, l, l == 0 ? kFaceColor[f] : (0xff000000u | (0x80u >> (l - 1)) << 8));
    return cube;
}

// A DDS file of a 4 x 4 A8R8G8B8 cube map, one level, face f filled with kFaceColor[f].
std::vector<uint8_t> ddsCubeMap()
{
    std::vector<uint8_t> file(128, 0);
    auto put = [&](size_t at, uint32_t v) { std::memcpy(&file[at], &v, 4); };
    std::memcpy(file.data(), "DDS ", 4);
    put(4, 124);                          // header size
    put(8, 0x1 | 0x2 | 0x4 | 0x1000);     // CAPS | HEIGHT | WIDTH | PIXELFORMAT
    put(12, 4), put(16, 4), put(20, 16);  // height, width, pitch
    put(28, 1);                           // mip levels
    put(76, 32), put(80, 0x41), put(88, 32); // pixel format: RGB | ALPHAPIXELS, 32 bits
    put(92, 0xff0000), put(96, 0xff00), put(100, 0xff), put(104, 0xff000000);
    put(108, 0x1000 | 0x8);               // TEXTURE | COMPLEX
    put(112, 0x200 | 0xFC00);             // CUBEMAP and its six faces
    for (uint32_t c : kFaceColor)
        for (int i = 0; i < 16; ++i) file.insert(file.end(), reinterpret_cast<const uint8_t *>(&c),
                                                  reinterpret_cast<const uint8_t *>(&c) + 4);
    return file;
}

} // namespace

TEST(CubeTexture, FacesAndLevelsAsD3D9DescribesThem)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DCubeTexture9 *cube = nullptr;
    ASSERT_EQ(dev->CreateCubeTexture(8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr), D3D_OK);
    EXPECT_EQ(cube->GetType(), D3DRTYPE_CUBETEXTURE);
    EXPECT_EQ(cube->GetLevelCount(), 4u);
    D3DSURFACE_DESC desc;
    ASSERT_EQ(cube->GetLevelDesc(1, &desc), D3D_OK);
    EXPECT_EQ(desc.Width, 4u);
    EXPECT_EQ(desc.Height, 4u);
    EXPECT_EQ(desc.Type, D3DRTYPE_SURFACE);
    EXPECT_EQ(cube->GetLevelDesc(4, &desc), D3DERR_INVALIDCALL);

    IDirect3DSurface9 *face = nullptr;
    EXPECT_EQ(cube->GetCubeMapSurface(D3DCUBEMAP_FACES(6), 0, &face), D3DERR_INVALIDCALL);
    EXPECT_EQ(cube->GetCubeMapSurface(D3DCUBEMAP_FACE_NEGATIVE_Y, 4, &face), D3DERR_INVALIDCALL);
    ASSERT_EQ(cube->GetCubeMapSurface(D3DCUBEMAP_FACE_NEGATIVE_Y, 2, &face), D3D_OK);
    ASSERT_EQ(face->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Width, 2u);
    void *container = nullptr;
    ASSERT_EQ(face->GetContainer(IID_IDirect3DCubeTexture9, &container), D3D_OK);
    EXPECT_EQ(container, cube);
    static_cast<IUnknown *>(container)->Release();
    EXPECT_EQ(face->GetContainer(IID_IDirect3DTexture9, &container), E_NOINTERFACE);
    IDirect3DBaseTexture9 *base = nullptr;
    ASSERT_EQ(cube->QueryInterface(IID_IDirect3DBaseTexture9, reinterpret_cast<void **>(&base)), D3D_OK);
    base->Release();
    // The face's lock is the cube's lock of that face and level.
    D3DLOCKED_RECT lr;
    ASSERT_EQ(face->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(cube->LockRect(D3DCUBEMAP_FACE_NEGATIVE_Y, 2, &lr, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 2, &lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(cube->UnlockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 2), D3D_OK);
    EXPECT_EQ(cube->UnlockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 2), D3DERR_INVALIDCALL);
    face->UnlockRect();
    EXPECT_EQ(cube->AddDirtyRect(D3DCUBEMAP_FACE_POSITIVE_Z, nullptr), D3D_OK);
    EXPECT_EQ(cube->AddDirtyRect(D3DCUBEMAP_FACES(7), nullptr), D3DERR_INVALIDCALL);
    face->Release();
    EXPECT_EQ(cube->Release(), 0u);

    // What D3D9 refuses: more levels than the chain, a missing pointer, a lock of the default pool.
    EXPECT_EQ(dev->CreateCubeTexture(8, 5, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(cube, nullptr);
    EXPECT_EQ(dev->CreateCubeTexture(0, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateCubeTexture(8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, nullptr, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->CreateCubeTexture(8, 1, 0, D3DFMT_DXT1, D3DPOOL_DEFAULT, &cube, nullptr), D3D_OK);
    EXPECT_EQ(cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_X, 0, &lr, nullptr, 0), D3DERR_INVALIDCALL);
    // A system-memory cube is no texture to draw with.
    EXPECT_EQ(cube->Release(), 0u);
    ASSERT_EQ(dev->CreateCubeTexture(8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &cube, nullptr), D3D_OK);
    EXPECT_EQ(dev->SetTexture(0, cube), D3DERR_INVALIDCALL);
    EXPECT_EQ(cube->Release(), 0u);
}

TEST(CubeTexture, TheDirectionPicksTheFace)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DCubeTexture9 *cube = faceColoredCube(dev, 4, 1);
    ASSERT_NE(cube, nullptr);
    // A 2D texture first: switching to the cube on the same stage makes the stage read three
    // coordinates from the cube's faces.
    IDirect3DTexture9 *flat = nullptr;
    ASSERT_EQ(dev->CreateTexture(1, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &flat, nullptr), D3D_OK);
    D3DLOCKED_RECT lr;
    flat->LockRect(0, &lr, nullptr, 0);
    *static_cast<uint32_t *>(lr.pBits) = 0xff808080;
    flat->UnlockRect(0);
    dev->SetTexture(0, flat);
    EXPECT_EQ(sampleUvw(dev, 0.2f, 0.3f, 1.0f), 0xff808080u);
    dev->SetTexture(0, cube);
    const float dirs[6][3] = {{1, 0.2f, -0.3f}, {-1, 0.3f, 0.2f}, {0.2f, 1, -0.3f},
                              {-0.3f, -1, 0.2f}, {0.3f, -0.2f, 1}, {-0.2f, 0.3f, -1}};
    for (int f = 0; f < 6; ++f)
        EXPECT_EQ(sampleUvw(dev, dirs[f][0], dirs[f][1], dirs[f][2]), kFaceColor[f]) << "face " << f;
    // The length does not matter, only the direction.
    EXPECT_EQ(sampleUvw(dev, 40.0f, 8.0f, -12.0f), kFaceColor[0]);

    // Within a face, as D3D9's table lays it: +X runs u along -z and v along -y; +Y runs u
    // along +x and v along +z. Quadrants of four colours tell them apart.
    const uint32_t quadrant[4] = {0xff100000, 0xff200000, 0xff300000, 0xff400000}; // TL, TR, BL, BR
    for (D3DCUBEMAP_FACES f : {D3DCUBEMAP_FACE_POSITIVE_X, D3DCUBEMAP_FACE_POSITIVE_Y}) {
        ASSERT_EQ(cube->LockRect(f, 0, &lr, nullptr, 0), D3D_OK);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch)[x] =
                    quadrant[(y / 2) * 2 + x / 2];
        cube->UnlockRect(f, 0);
    }
    EXPECT_EQ(sampleUvw(dev, 1, 0.5f, 0.5f), quadrant[0]);   // u, v < 1/2
    EXPECT_EQ(sampleUvw(dev, 1, 0.5f, -0.5f), quadrant[1]);  // -z: u > 1/2
    EXPECT_EQ(sampleUvw(dev, 1, -0.5f, 0.5f), quadrant[2]);  // -y: v > 1/2
    EXPECT_EQ(sampleUvw(dev, 0.5f, 1, 0.5f), quadrant[3]);   // +x, +z: u, v > 1/2
    EXPECT_EQ(sampleUvw(dev, -0.5f, 1, -0.5f), quadrant[0]);
    dev->SetTexture(0, nullptr);
    flat->Release();
    EXPECT_EQ(cube->Release(), 0u);
}

TEST(CubeTexture, LinearFilteringStaysOnTheFace)
{
    // D3D9's cube maps are not seamless: next to a face's edge the filter reads that face
    // only, by the address modes.
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DCubeTexture9 *cube = faceColoredCube(dev, 2, 1);
    ASSERT_NE(cube, nullptr);
    D3DLOCKED_RECT lr; // +X: a red left column (towards +z) and a blue right one
    ASSERT_EQ(cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_X, 0, &lr, nullptr, 0), D3D_OK);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch)[x] = x ? 0xff0000ff : 0xffff0000;
    cube->UnlockRect(D3DCUBEMAP_FACE_POSITIVE_X, 0);
    dev->SetTexture(0, cube);
    dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    dev->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
    // At +X's edge with +Z (u = 0.005), clamped as cube maps are: the near column, never
    // +Z's magenta. (WRAP here reads half the far column on the CPU backend, as D3D9's
    // address modes say; lavapipe clamps every cube map: README's "Known differences".)
    dev->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
    dev->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP);
    EXPECT_TRUE(nearColor(sampleUvw(dev, 1, 0.1f, 0.99f), 0xffff0000, 1));
    EXPECT_TRUE(nearColor(sampleUvw(dev, 1, 0.1f, 0), 0xff800080, 2)); // the face's middle: both columns
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(cube->Release(), 0u);
}

TEST(CubeTexture, LevelsAreSampledByMaxMipLevel)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DCubeTexture9 *cube = faceColoredCube(dev, 8, 0);
    ASSERT_NE(cube, nullptr);
    dev->SetTexture(0, cube);
    dev->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
    EXPECT_EQ(sampleUvw(dev, 0, 0, 1), kFaceColor[4]); // magnified: level 0
    dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 2);
    EXPECT_EQ(sampleUvw(dev, 0, 0, 1), 0xff004000u);
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(cube->Release(), 0u);
}

TEST(CubeTexture, EnvironmentMappingByTexgen)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DCubeTexture9 *cube = faceColoredCube(dev, 4, 1);
    ASSERT_NE(cube, nullptr);
    dev->SetTexture(0, cube);
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    dev->SetTransform(D3DTS_WORLD, &identity);
    dev->SetTransform(D3DTS_VIEW, &identity);
    dev->SetTransform(D3DTS_PROJECTION, &identity);
    struct V {
        float x, y, z, nx, ny, nz;
    };
    auto draw = [&](float nx, float ny, float nz) {
        const V quad[4] = {{-1, 1, 0.5f, nx, ny, nz}, {1, 1, 0.5f, nx, ny, nz}, {-1, -1, 0.5f, nx, ny, nz},
                           {1, -1, 0.5f, nx, ny, nz}};
        dev->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(V)), D3D_OK);
        dev->EndScene();
        return dev.readBack()[8 * 16 + 8] | 0xff000000u;
    };
    // Facing the viewer (the eye looks along +z): the reflection goes back along -z.
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR);
    EXPECT_EQ(draw(0, 0, -1), kFaceColor[5]);
    // A normal tilted up by 60 degrees reflects the eye's ray upwards: +Y.
    EXPECT_EQ(draw(0, 0.866f, -0.5f), kFaceColor[2]);
    // Through a texture transform: turned 90 degrees about y, -z becomes -x.
    D3DXMATRIX turn;
    D3DXMatrixRotationY(&turn, D3DX_PI / 2);
    dev->SetTransform(D3DTS_TEXTURE0, &turn);
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3);
    EXPECT_EQ(draw(0, 0, -1), kFaceColor[1]);
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    // The camera-space normal itself.
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACENORMAL);
    EXPECT_EQ(draw(0, -1, 0), kFaceColor[3]);
    EXPECT_EQ(draw(1, 0, 0), kFaceColor[0]);
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(cube->Release(), 0u);
}

TEST(CubeTexture, UpdateTextureCopiesEveryFace)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DCubeTexture9 *staging = nullptr, *cube = nullptr, *wrong = nullptr;
    ASSERT_EQ(dev->CreateCubeTexture(4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &staging, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateCubeTexture(4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &cube, nullptr), D3D_OK);
    for (UINT f = 0; f < 6; ++f) fillFace(staging, f, 0, kFaceColor[f]);
    ASSERT_EQ(dev->UpdateTexture(staging, cube), D3D_OK);
    dev->SetTexture(0, cube);
    EXPECT_EQ(sampleUvw(dev, 0, 0, -1), kFaceColor[5]);
    EXPECT_EQ(sampleUvw(dev, 0, 1, 0), kFaceColor[2]);
    // A cube into a 2D texture is refused.
    IDirect3DTexture9 *flat = nullptr;
    ASSERT_EQ(dev->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &flat, nullptr), D3D_OK);
    EXPECT_EQ(dev->UpdateTexture(staging, flat), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->CreateCubeTexture(4, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &wrong, nullptr), D3D_OK);
    EXPECT_EQ(dev->UpdateTexture(staging, wrong), D3DERR_INVALIDCALL);
    dev->SetTexture(0, nullptr);
    flat->Release();
    wrong->Release();
    staging->Release();
    EXPECT_EQ(cube->Release(), 0u);
}

TEST(CubeTexture, D3dxLoadsDdsCubeMaps)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    const std::vector<uint8_t> dds = ddsCubeMap();
    IDirect3DCubeTexture9 *cube = nullptr;
    D3DXIMAGE_INFO info = {};
    ASSERT_EQ(D3DXCreateCubeTextureFromFileInMemoryEx(dev.device, dds.data(), UINT(dds.size()), D3DX_DEFAULT,
                                                      D3DX_DEFAULT, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_DEFAULT,
                                                      D3DX_DEFAULT, 0, &info, nullptr, &cube),
              D3D_OK);
    EXPECT_EQ(info.ResourceType, D3DRTYPE_CUBETEXTURE);
    EXPECT_EQ(info.Width, 4u);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_DDS);
    EXPECT_EQ(cube->GetLevelCount(), 3u); // the whole chain, as D3DX_DEFAULT asks
    for (UINT f = 0; f < 6; ++f)
        for (UINT l = 0; l < 3; ++l) {
            D3DLOCKED_RECT lr;
            ASSERT_EQ(cube->LockRect(D3DCUBEMAP_FACES(f), l, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
            EXPECT_EQ(*static_cast<uint32_t *>(lr.pBits), kFaceColor[f]) << "face " << f << " level " << l;
            cube->UnlockRect(D3DCUBEMAP_FACES(f), l);
        }
    // Drawn with: the direction's face.
    showTextureOnly(dev);
    dev->SetTexture(0, cube);
    EXPECT_EQ(sampleUvw(dev, -1, 0, 0), kFaceColor[1]);
    dev->SetTexture(0, nullptr);

    // D3DXSaveTextureToFile writes the +X face; a file path loads as memory does.
    const std::string png = testing::TempDir() + "cube_face.png", file = testing::TempDir() + "cube.dds";
    ASSERT_EQ(D3DXSaveTextureToFileA(png.c_str(), D3DXIFF_PNG, cube, nullptr), D3D_OK);
    EXPECT_EQ(cube->Release(), 0u);
    IDirect3DTexture9 *saved = nullptr;
    ASSERT_EQ(D3DXCreateTextureFromFileA(dev.device, png.c_str(), &saved), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(saved->LockRect(0, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(*static_cast<uint32_t *>(lr.pBits) | 0xff000000u, kFaceColor[0]);
    saved->UnlockRect(0);
    saved->Release();
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char *>(dds.data()), std::streamsize(dds.size()));
    ASSERT_EQ(D3DXCreateCubeTextureFromFileA(dev.device, file.c_str(), &cube), D3D_OK);
    D3DSURFACE_DESC desc;
    cube->GetLevelDesc(0, &desc);
    EXPECT_EQ(desc.Width, 4u);
    EXPECT_EQ(cube->Release(), 0u);
    // Into the default pool (through system memory), with one level.
    ASSERT_EQ(D3DXCreateCubeTextureFromFileExA(dev.device, file.c_str(), D3DX_DEFAULT, 1, 0, D3DFMT_UNKNOWN,
                                               D3DPOOL_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr,
                                               &cube),
              D3D_OK);
    EXPECT_EQ(cube->GetLevelCount(), 1u);
    dev->SetTexture(0, cube);
    EXPECT_EQ(sampleUvw(dev, 0, -1, 0), kFaceColor[3]);
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(cube->Release(), 0u);
    std::remove(png.c_str());
    std::remove(file.c_str());

    // A 2D image is no cube map; bad arguments are refused.
    std::vector<uint8_t> flat(dds.begin(), dds.begin() + 128 + 64);
    flat[108] = 0x00, flat[109] = 0x10, flat[112] = flat[113] = 0; // TEXTURE only, no CUBEMAP caps
    EXPECT_EQ(D3DXCreateCubeTextureFromFileInMemory(dev.device, flat.data(), UINT(flat.size()), &cube),
              D3DXERR_INVALIDDATA);
    EXPECT_EQ(cube, nullptr);
    EXPECT_EQ(D3DXCreateCubeTextureFromFileInMemory(dev.device, dds.data(), 0, &cube), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCubeTextureFromFileInMemory(nullptr, dds.data(), UINT(dds.size()), &cube), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCubeTextureFromFileInMemory(dev.device, dds.data(), UINT(dds.size()), nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCubeTextureFromFileA(dev.device, "no/such/sky.dds", &cube), D3DXERR_INVALIDDATA);
    ASSERT_EQ(D3DXCreateCubeTexture(dev.device, D3DX_DEFAULT, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, &cube), D3D_OK);
    cube->GetLevelDesc(0, &desc);
    EXPECT_EQ(desc.Width, 256u);
    EXPECT_EQ(desc.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(cube->Release(), 0u);
}

TEST(CubeTexture, FacesAreRenderTargets)
{
    // A dynamic environment map: each face drawn into (a clear of its own colour, a
    // triangle on +Z), then the cube sampled by direction; the faces' sublevels follow
    // with AUTOGENMIPMAP.
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DCubeTexture9 *cube = nullptr;
    ASSERT_EQ(dev->CreateCubeTexture(8, 0, D3DUSAGE_RENDERTARGET | D3DUSAGE_AUTOGENMIPMAP, D3DFMT_X8R8G8B8,
                                     D3DPOOL_DEFAULT, &cube, nullptr),
              D3D_OK);
    EXPECT_EQ(cube->GetLevelCount(), 1u);
    IDirect3DSurface9 *back = nullptr;
    dev->GetRenderTarget(0, &back);
    for (UINT f = 0; f < 6; ++f) {
        IDirect3DSurface9 *face = nullptr;
        ASSERT_EQ(cube->GetCubeMapSurface(D3DCUBEMAP_FACES(f), 0, &face), D3D_OK);
        D3DSURFACE_DESC desc;
        face->GetDesc(&desc);
        EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_RENDERTARGET));
        ASSERT_EQ(dev->SetRenderTarget(0, face), D3D_OK);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, kFaceColor[f], 1.0f, 0);
        if (f == D3DCUBEMAP_FACE_POSITIVE_Z) { // white on the left half of +Z
            const D3DRECT left = {0, 0, 4, 8};
            dev->Clear(1, &left, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0);
        }
        face->Release();
    }
    dev->SetRenderTarget(0, back);
    back->Release();
    showTextureOnly(dev);
    dev->SetTexture(0, cube);
    for (int f = 0; f < 4; ++f) {
        const float d[4][3] = {{1, 0.1f, 0.2f}, {-1, 0.2f, 0.1f}, {0.1f, 1, 0.2f}, {0.2f, -1, 0.1f}};
        EXPECT_EQ(sampleUvw(dev, d[f][0], d[f][1], d[f][2]), kFaceColor[f]) << f;
    }
    EXPECT_EQ(sampleUvw(dev, -0.5f, 0, 1), 0xffffffffu); // +Z's left half (u < 1/2: x < 0)
    EXPECT_EQ(sampleUvw(dev, 0.5f, 0, 1), kFaceColor[4]);
    // Its 1 x 1 level: +Z's average of white and magenta.
    dev->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
    dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 3);
    EXPECT_TRUE(nearColor(sampleUvw(dev, 0, 0, 1), 0xffff80ff, 1));
    EXPECT_EQ(sampleUvw(dev, 0, 0, -1), kFaceColor[5]);
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(cube->Release(), 0u);
    // Render targets are in the default pool only.
    EXPECT_EQ(dev->CreateCubeTexture(8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr),
              D3DERR_INVALIDCALL);
}
