// D3DX's surface functions: D3DXLoadSurfaceFromMemory / FromSurface / FromFile(InMemory),
// D3DXGetImageInfoFromFile and D3DXFilterTexture, with the answers Wine's d3dx9 tests record
// for Windows on bad input.
#include "support/test_device.h"

#include <d3dx9.h>

#include <cstdio>
#include <string>
#include <unistd.h>

namespace {

// A surface's pixels through a lock (offscreen plain surfaces lock in every pool).
std::vector<uint32_t> lockedPixels(IDirect3DSurface9 *s)
{
    D3DSURFACE_DESC desc;
    s->GetDesc(&desc);
    D3DLOCKED_RECT r;
    std::vector<uint32_t> out;
    if (FAILED(s->LockRect(&r, nullptr, D3DLOCK_READONLY))) return out;
    for (UINT y = 0; y < desc.Height; ++y)
        for (UINT x = 0; x < desc.Width; ++x)
            out.push_back(reinterpret_cast<const uint32_t *>(static_cast<const uint8_t *>(r.pBits) + y * r.Pitch)[x]);
    s->UnlockRect();
    return out;
}

IDirect3DSurface9 *plainSurface(IDirect3DDevice9 *d, UINT w, UINT h, D3DFORMAT format = D3DFMT_A8R8G8B8,
                                D3DPOOL pool = D3DPOOL_SYSTEMMEM)
{
    IDirect3DSurface9 *s = nullptr;
    d->CreateOffscreenPlainSurface(w, h, format, pool, &s, nullptr);
    return s;
}

std::vector<uint32_t> levelPixels(IDirect3DTexture9 *t, UINT level)
{
    IDirect3DSurface9 *s = nullptr;
    t->GetSurfaceLevel(level, &s);
    std::vector<uint32_t> p = lockedPixels(s);
    s->Release();
    return p;
}

const uint32_t kQuad[4] = {0xff102030, 0x80405060, 0x00708090, 0xffa0b0c0}; // 2x2, A8R8G8B8

} // namespace

TEST(D3DXSurfaces, LoadFromMemoryConvertsScalesAndKeys)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *s = plainSurface(dev.device, 4, 4, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    ASSERT_NE(s, nullptr);
    const RECT src = {0, 0, 2, 2};
    const RECT middle = {1, 1, 3, 3};
    ASSERT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_FILTER_NONE, 0),
              D3D_OK);
    // NONE: no scaling, the pixels past the source transparent black.
    std::vector<uint32_t> p = lockedPixels(s);
    EXPECT_EQ(p[0], kQuad[0]);
    EXPECT_EQ(p[5], kQuad[3]);
    EXPECT_EQ(p[2], 0u);
    // POINT into a rectangle of the same size, with a colour key: the rest is untouched.
    ASSERT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, &middle, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_FILTER_POINT, kQuad[3]),
              D3D_OK);
    p = lockedPixels(s);
    EXPECT_EQ(p[0], kQuad[0]);
    EXPECT_EQ(p[5], kQuad[0]);
    EXPECT_EQ(p[6], kQuad[1]);
    EXPECT_EQ(p[10], 0u); // the key
    // 2x2 to 4x4 by POINT: each source pixel a 2x2 block.
    ASSERT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_FILTER_POINT, 0),
              D3D_OK);
    p = lockedPixels(s);
    EXPECT_EQ(p[0], kQuad[0]);
    EXPECT_EQ(p[5], kQuad[0]);
    EXPECT_EQ(p[3], kQuad[1]);
    EXPECT_EQ(p[15], kQuad[3]);
    // Another format in: R5G6B5 white and pure red, opaque.
    const uint16_t rgb565[2] = {0xffff, 0xf800};
    const RECT two = {0, 0, 2, 1};
    ASSERT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, &two, rgb565, D3DFMT_R5G6B5, 4, nullptr, &two,
                                        D3DX_DEFAULT, 0),
              D3D_OK);
    p = lockedPixels(s);
    EXPECT_EQ(p[0], 0xffffffffu);
    EXPECT_EQ(p[1], 0xffff0000u);

    // Bad input, as Windows answers it.
    EXPECT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, nullptr, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_DEFAULT, 0),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadSurfaceFromMemory(nullptr, nullptr, nullptr, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_DEFAULT, 0),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, nullptr,
                                        D3DX_DEFAULT, 0),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, kQuad, D3DFMT_UNKNOWN, 8, nullptr, &src, D3DX_DEFAULT, 0),
              E_FAIL);
    EXPECT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_FILTER_BOX + 1, 0),
              D3DERR_INVALIDCALL);
    for (const RECT bad : {RECT{-1, -1, 1, 1}, RECT{3, 3, 5, 5}, RECT{1, 1, 0, 0}, RECT{5, 5, 5, 5}})
        EXPECT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, &bad, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                            D3DX_FILTER_NONE, 0),
                  D3DERR_INVALIDCALL);
    const RECT empty = {1, 2, 1, 2};
    EXPECT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, &empty, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_FILTER_NONE, 0),
              D3D_OK);
    s->Release();
}

// Between surfaces: from a render target that cannot be locked (read back first), into the
// back buffer (through a system-memory surface and UpdateSurface), and into a DXT1 surface
// by a rectangle that is not whole blocks (its blocks' other pixels kept).
TEST(D3DXSurfaces, LoadFromSurfaceReadsAndWritesWhatCannotBeLocked)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *target = nullptr;
    ASSERT_EQ(dev->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &target, nullptr), D3D_OK);
    ASSERT_EQ(dev->ColorFill(target, nullptr, 0xff20c040), D3D_OK);
    IDirect3DSurface9 *plain = plainSurface(dev.device, 4, 4);
    ASSERT_EQ(D3DXLoadSurfaceFromSurface(plain, nullptr, nullptr, target, nullptr, nullptr, D3DX_DEFAULT, 0), D3D_OK);
    for (uint32_t c : lockedPixels(plain)) EXPECT_EQ(c, 0xff20c040u);

    IDirect3DSurface9 *back = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1, 0);
    const RECT corner = {0, 0, 2, 2};
    const RECT src = {0, 0, 2, 2};
    ASSERT_EQ(D3DXLoadSurfaceFromMemory(back, nullptr, &corner, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_FILTER_NONE, 0),
              D3D_OK);
    const std::vector<uint32_t> shown = dev.readBack();
    EXPECT_EQ(shown[0], kQuad[0] | 0xff000000u); // the back buffer is X8R8G8B8
    EXPECT_EQ(shown[9], kQuad[3]);
    EXPECT_EQ(shown[2], 0xff000000u);
    back->Release();

    IDirect3DSurface9 *dxt = plainSurface(dev.device, 8, 8, D3DFMT_DXT1);
    ASSERT_NE(dxt, nullptr);
    ASSERT_EQ(D3DXLoadSurfaceFromSurface(dxt, nullptr, nullptr, target, nullptr, nullptr, D3DX_FILTER_NONE, 0), D3D_OK);
    dev->ColorFill(target, nullptr, 0xffffffff);
    const RECT inner = {2, 2, 6, 6};
    ASSERT_EQ(D3DXLoadSurfaceFromSurface(dxt, nullptr, &inner, target, nullptr, &inner, D3DX_FILTER_NONE, 0), D3D_OK);
    IDirect3DSurface9 *decoded = plainSurface(dev.device, 8, 8);
    ASSERT_EQ(D3DXLoadSurfaceFromSurface(decoded, nullptr, nullptr, dxt, nullptr, nullptr, D3DX_FILTER_NONE, 0), D3D_OK);
    const std::vector<uint32_t> p = lockedPixels(decoded);
    EXPECT_TRUE(nearColor(p[0], 0xff20c040, 8)) << std::hex << p[0]; // DXT1 keeps 5:6:5
    EXPECT_TRUE(nearColor(p[2 * 8 + 2], 0xffffffff, 0)) << std::hex << p[18];
    EXPECT_TRUE(nearColor(p[5 * 8 + 5], 0xffffffff, 0));
    EXPECT_TRUE(nearColor(p[6 * 8 + 6], 0xff20c040, 8));

    EXPECT_EQ(D3DXLoadSurfaceFromSurface(nullptr, nullptr, nullptr, plain, nullptr, nullptr, D3DX_DEFAULT, 0),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadSurfaceFromSurface(plain, nullptr, nullptr, nullptr, nullptr, nullptr, D3DX_DEFAULT, 0),
              D3DERR_INVALIDCALL);
    const RECT outside = {0, 0, 9, 9};
    EXPECT_EQ(D3DXLoadSurfaceFromSurface(plain, nullptr, nullptr, target, nullptr, &outside, D3DX_DEFAULT, 0),
              D3DERR_INVALIDCALL);
    decoded->Release();
    dxt->Release();
    plain->Release();
    target->Release();
}

TEST(D3DXSurfaces, LoadFromFilesAndTellWhatTheyHold)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *s = plainSurface(dev.device, 2, 2);
    const RECT src = {0, 0, 2, 2};
    ASSERT_EQ(D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, kQuad, D3DFMT_A8R8G8B8, 8, nullptr, &src,
                                        D3DX_FILTER_NONE, 0),
              D3D_OK);
    const std::string path = testing::TempDir() + "d3dx_surface_" + std::to_string(getpid()) + ".png";
    ASSERT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_PNG, s, nullptr, nullptr), D3D_OK);

    D3DXIMAGE_INFO info{};
    ASSERT_EQ(D3DXGetImageInfoFromFileA(path.c_str(), &info), D3D_OK);
    EXPECT_EQ(info.Width, 2u);
    EXPECT_EQ(info.Height, 2u);
    EXPECT_EQ(info.Depth, 1u);
    EXPECT_EQ(info.MipLevels, 1u);
    EXPECT_EQ(info.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(info.ResourceType, D3DRTYPE_TEXTURE);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_PNG);
    EXPECT_EQ(D3DXGetImageInfoFromFileA(path.c_str(), nullptr), D3D_OK);

    // The file's right column into a 4x4 surface's top-left 1x2, then the whole file POINT-scaled.
    IDirect3DSurface9 *big = plainSurface(dev.device, 4, 4);
    const RECT column = {1, 0, 2, 2}, to = {0, 0, 1, 2};
    D3DXIMAGE_INFO loaded{};
    ASSERT_EQ(D3DXLoadSurfaceFromFileA(big, nullptr, &to, path.c_str(), &column, D3DX_FILTER_NONE, 0, &loaded), D3D_OK);
    EXPECT_EQ(loaded.Width, 2u);
    std::vector<uint32_t> p = lockedPixels(big);
    EXPECT_EQ(p[0], kQuad[1]);
    EXPECT_EQ(p[4], kQuad[3]);
    FILE *f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    std::vector<uint8_t> bytes(4096);
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
    std::fclose(f);
    ASSERT_EQ(D3DXLoadSurfaceFromFileInMemory(big, nullptr, nullptr, bytes.data(), UINT(bytes.size()), nullptr,
                                              D3DX_FILTER_POINT, 0, nullptr),
              D3D_OK);
    p = lockedPixels(big);
    EXPECT_EQ(p[0], kQuad[0]);
    EXPECT_EQ(p[15], kQuad[3]);
    ASSERT_EQ(D3DXGetImageInfoFromFileInMemory(bytes.data(), UINT(bytes.size()), &info), D3D_OK);
    EXPECT_EQ(info.Width, 2u);

    // Missing files are invalid data; missing arguments invalid calls.
    const char garbage[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    EXPECT_EQ(D3DXGetImageInfoFromFileA("no/such/image.png", &info), D3DXERR_INVALIDDATA);
    EXPECT_EQ(D3DXGetImageInfoFromFileA(nullptr, &info), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXGetImageInfoFromFileInMemory(garbage, sizeof garbage, &info), D3DXERR_INVALIDDATA);
    EXPECT_EQ(D3DXGetImageInfoFromFileInMemory(garbage, 0, &info), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadSurfaceFromFileA(big, nullptr, nullptr, "", nullptr, D3DX_DEFAULT, 0, nullptr),
              D3DXERR_INVALIDDATA);
    EXPECT_EQ(D3DXLoadSurfaceFromFileA(big, nullptr, nullptr, nullptr, nullptr, D3DX_DEFAULT, 0, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadSurfaceFromFileA(nullptr, nullptr, nullptr, path.c_str(), nullptr, D3DX_DEFAULT, 0, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadSurfaceFromFileInMemory(big, nullptr, nullptr, garbage, sizeof garbage, nullptr, D3DX_DEFAULT, 0,
                                              nullptr),
              D3DXERR_INVALIDDATA);
    EXPECT_EQ(D3DXLoadSurfaceFromFileInMemory(big, nullptr, nullptr, bytes.data(), 0, nullptr, D3DX_DEFAULT, 0, nullptr),
              D3DERR_INVALIDCALL);
    big->Release();
    s->Release();
    std::remove(path.c_str());
}

TEST(D3DXSurfaces, FilterTextureRebuildsTheLevels)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = nullptr;
    ASSERT_EQ(dev->CreateTexture(4, 4, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    // Level 0: four 2x2 quadrants.
    IDirect3DSurface9 *top = nullptr;
    t->GetSurfaceLevel(0, &top);
    const uint32_t quadrants[16] = {0xff000000, 0xff000000, 0xffff0000, 0xffff0000, 0xff000000, 0xff000000,
                                    0xffff0000, 0xffff0000, 0xff00ff00, 0xff00ff00, 0xff0000ff, 0xff0000ff,
                                    0xff00ff00, 0xff00ff00, 0xff0000ff, 0xff0000ff};
    const RECT all = {0, 0, 4, 4};
    ASSERT_EQ(D3DXLoadSurfaceFromMemory(top, nullptr, nullptr, quadrants, D3DFMT_A8R8G8B8, 16, nullptr, &all,
                                        D3DX_FILTER_NONE, 0),
              D3D_OK);
    top->Release();
    ASSERT_EQ(D3DXFilterTexture(t, nullptr, 0, D3DX_DEFAULT), D3D_OK);
    EXPECT_EQ(levelPixels(t, 1), (std::vector<uint32_t>{0xff000000, 0xffff0000, 0xff00ff00, 0xff0000ff}));
    EXPECT_TRUE(nearColor(levelPixels(t, 2)[0], 0xff404040, 1)) << std::hex << levelPixels(t, 2)[0];
    // NONE: the top-left pixels, unscaled.
    ASSERT_EQ(D3DXFilterTexture(t, nullptr, D3DX_DEFAULT, D3DX_FILTER_NONE), D3D_OK);
    EXPECT_EQ(levelPixels(t, 1), (std::vector<uint32_t>{0xff000000, 0xff000000, 0xff000000, 0xff000000}));
    // From level 1 only: level 1 stays.
    ASSERT_EQ(D3DXFilterTexture(t, nullptr, 1, D3DX_FILTER_POINT), D3D_OK);
    EXPECT_EQ(levelPixels(t, 2)[0], 0xff000000u);
    EXPECT_EQ(D3DXFilterTexture(t, nullptr, 0, D3DX_FILTER_BOX + 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXFilterTexture(t, nullptr, 3, D3DX_FILTER_NONE), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXFilterTexture(nullptr, nullptr, 0, D3DX_FILTER_NONE), D3DERR_INVALIDCALL);
    t->Release();

    // A render-target texture (read back, written by UpdateSurface), an AUTOGENMIPMAP one.
    ASSERT_EQ(dev->CreateTexture(4, 4, 0, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t, nullptr), D3D_OK);
    t->GetSurfaceLevel(0, &top);
    dev->ColorFill(top, nullptr, 0xff8040c0);
    ASSERT_EQ(D3DXFilterTexture(t, nullptr, 0, D3DX_FILTER_BOX), D3D_OK);
    IDirect3DSurface9 *last = nullptr;
    t->GetSurfaceLevel(2, &last);
    EXPECT_EQ(readSurface(dev.device, last)[0], 0xff8040c0u);
    last->Release();
    top->Release();
    t->Release();
    ASSERT_EQ(dev->CreateTexture(4, 4, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    EXPECT_EQ(D3DXFilterTexture(t, nullptr, 0, D3DX_FILTER_NONE), D3D_OK);
    t->Release();
}

TEST(D3DXSurfaces, FilterTextureOfCubeAndVolumeTextures)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DCubeTexture9 *cube = nullptr;
    ASSERT_EQ(dev->CreateCubeTexture(2, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr), D3D_OK);
    for (UINT f = 0; f < 6; ++f) {
        const uint32_t c = 0xff000000u | (f * 40u) << 16;
        const uint32_t face[4] = {c, c, c, 0xff000000u};
        IDirect3DSurface9 *s = nullptr;
        cube->GetCubeMapSurface(D3DCUBEMAP_FACES(f), 0, &s);
        const RECT r = {0, 0, 2, 2};
        D3DXLoadSurfaceFromMemory(s, nullptr, nullptr, face, D3DFMT_A8R8G8B8, 8, nullptr, &r, D3DX_FILTER_NONE, 0);
        s->Release();
    }
    ASSERT_EQ(D3DXFilterCubeTexture(cube, nullptr, 0, D3DX_FILTER_BOX), D3D_OK);
    for (UINT f = 0; f < 6; ++f) {
        IDirect3DSurface9 *s = nullptr;
        cube->GetCubeMapSurface(D3DCUBEMAP_FACES(f), 1, &s);
        EXPECT_TRUE(nearColor(lockedPixels(s)[0], 0xff000000u | (f * 30u) << 16, 1)) << f;
        s->Release();
    }
    EXPECT_EQ(D3DXFilterTexture(cube, nullptr, 2, D3DX_FILTER_NONE), D3DERR_INVALIDCALL);
    cube->Release();

    IDirect3DVolumeTexture9 *volume = nullptr;
    ASSERT_EQ(dev->CreateVolumeTexture(2, 2, 2, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr), D3D_OK);
    D3DLOCKED_BOX box;
    ASSERT_EQ(volume->LockBox(0, &box, nullptr, 0), D3D_OK);
    for (UINT z = 0; z < 2; ++z)
        for (UINT y = 0; y < 2; ++y)
            for (UINT x = 0; x < 2; ++x)
                reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(box.pBits) + z * box.SlicePitch + y * box.RowPitch)[x] =
                    z ? 0xffffffffu : 0xff000000u;
    volume->UnlockBox(0);
    ASSERT_EQ(D3DXFilterVolumeTexture(volume, nullptr, 0, D3DX_DEFAULT), D3D_OK);
    ASSERT_EQ(volume->LockBox(1, &box, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_TRUE(nearColor(*static_cast<uint32_t *>(box.pBits), 0xff808080, 1)) << std::hex << *static_cast<uint32_t *>(box.pBits);
    volume->UnlockBox(1);
    EXPECT_EQ(D3DXFilterTexture(volume, nullptr, 1, D3DX_DEFAULT), D3D_OK); // the last level: nothing after it
    EXPECT_EQ(D3DXFilterTexture(volume, nullptr, 2, D3DX_DEFAULT), D3DERR_INVALIDCALL);
    volume->Release();
}

// D3DXCheck*Requirements and the D3DXCreate*Texture functions that create what they
// answer, with the values Wine's d3dx9 tests record for Windows.
TEST(D3DXTextureRequirements, SizesLevelsAndFormatsAsWindowsAnswers)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DDevice9 *d = dev.device;
    D3DCAPS9 caps;
    d->GetDeviceCaps(&caps);
    EXPECT_EQ(D3DXCheckTextureRequirements(d, nullptr, nullptr, nullptr, 0, nullptr, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(D3DXCheckTextureRequirements(nullptr, nullptr, nullptr, nullptr, 0, nullptr, D3DPOOL_DEFAULT),
              D3DERR_INVALIDCALL);
    struct Sizes {
        UINT width, height, wantWidth, wantHeight;
    };
    for (const Sizes s : {Sizes{D3DX_DEFAULT, D3DX_DEFAULT, 256, 256}, Sizes{62, 5, 62, 5},
                          Sizes{D3DX_DEFAULT, 63, 63, 63}, Sizes{D3DX_DEFAULT, 0, 1, 1}, Sizes{0, 0, 1, 1},
                          Sizes{0xFFFFFFFE, 1, caps.MaxTextureWidth, 1}}) {
        UINT w = s.width, h = s.height;
        ASSERT_EQ(D3DXCheckTextureRequirements(d, &w, &h, nullptr, 0, nullptr, D3DPOOL_DEFAULT), D3D_OK);
        EXPECT_EQ(w, s.wantWidth);
        EXPECT_EQ(h, s.wantHeight);
    }
    struct Levels {
        UINT width, height, levels;
        DWORD usage;
        UINT want;
    };
    for (const Levels l : {Levels{64, 63, 9, 0, 7}, Levels{284, 137, 20, 0, 9}, Levels{63, 63, 9, 0, 6},
                           Levels{256, 256, 0, 0, 9}, Levels{256, 256, 0, D3DUSAGE_AUTOGENMIPMAP, 0},
                           Levels{256, 256, 1, D3DUSAGE_AUTOGENMIPMAP, 1}, Levels{256, 256, 6, D3DUSAGE_AUTOGENMIPMAP, 0}}) {
        UINT w = l.width, h = l.height, levels = l.levels;
        ASSERT_EQ(D3DXCheckTextureRequirements(d, &w, &h, &levels, l.usage, nullptr, D3DPOOL_DEFAULT), D3D_OK);
        EXPECT_EQ(levels, l.want) << l.width << "x" << l.height;
    }
    for (DWORD usage : {DWORD(D3DUSAGE_WRITEONLY), DWORD(D3DUSAGE_DONOTCLIP), DWORD(D3DUSAGE_POINTS),
                        DWORD(D3DUSAGE_RTPATCHES), DWORD(D3DUSAGE_NPATCHES)})
        EXPECT_EQ(D3DXCheckTextureRequirements(d, nullptr, nullptr, nullptr, usage, nullptr, D3DPOOL_DEFAULT),
                  D3DERR_INVALIDCALL);
    struct Formats {
        D3DFORMAT asked, want;
    };
    for (const Formats f : {Formats{D3DFMT_UNKNOWN, D3DFMT_A8R8G8B8}, Formats{D3DFORMAT(D3DX_DEFAULT), D3DFMT_A8R8G8B8},
                            Formats{D3DFMT_R8G8B8, D3DFMT_X8R8G8B8}, Formats{D3DFMT_R3G3B2, D3DFMT_X1R5G5B5},
                            Formats{D3DFMT_A8R3G3B2, D3DFMT_A8R8G8B8}, Formats{D3DFMT_DXT1, D3DFMT_DXT1},
                            Formats{D3DFMT_L8, D3DFMT_L8}}) {
        D3DFORMAT format = f.asked;
        ASSERT_EQ(D3DXCheckTextureRequirements(d, nullptr, nullptr, nullptr, 0, &format, D3DPOOL_DEFAULT), D3D_OK);
        EXPECT_EQ(format, f.want) << f.asked;
    }

    UINT size = D3DX_DEFAULT, levels = 9;
    ASSERT_EQ(D3DXCheckCubeTextureRequirements(d, &size, nullptr, 0, nullptr, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(size, 256u);
    size = 63;
    ASSERT_EQ(D3DXCheckCubeTextureRequirements(d, &size, &levels, 0, nullptr, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(levels, 6u);
    EXPECT_EQ(D3DXCheckCubeTextureRequirements(nullptr, nullptr, nullptr, 0, nullptr, D3DPOOL_DEFAULT),
              D3DERR_INVALIDCALL);
    UINT w = D3DX_DEFAULT, h = D3DX_DEFAULT, depth = D3DX_DEFAULT;
    ASSERT_EQ(D3DXCheckVolumeTextureRequirements(d, &w, &h, &depth, nullptr, 0, nullptr, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(w, 256u);
    EXPECT_EQ(h, 256u);
    EXPECT_EQ(depth, 1u);
    w = 284, h = 143, depth = 55, levels = 20;
    ASSERT_EQ(D3DXCheckVolumeTextureRequirements(d, &w, &h, &depth, &levels, 0, nullptr, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(levels, 9u);
    w = 0xFFFFFFFE;
    ASSERT_EQ(D3DXCheckVolumeTextureRequirements(d, &w, nullptr, nullptr, nullptr, 0, nullptr, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(w, caps.MaxVolumeExtent);

    // What D3DXCreateTexture makes of the same.
    IDirect3DTexture9 *t = nullptr;
    ASSERT_EQ(D3DXCreateTexture(d, 64, 63, 9, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, &t), D3D_OK);
    EXPECT_EQ(t->GetLevelCount(), 7u);
    t->Release();
    ASSERT_EQ(D3DXCreateTexture(d, 0, 0, 20, 0, D3DFMT_R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    D3DSURFACE_DESC desc;
    t->GetLevelDesc(0, &desc);
    EXPECT_EQ(desc.Width, 1u);
    EXPECT_EQ(desc.Format, D3DFMT_X8R8G8B8);
    EXPECT_EQ(t->GetLevelCount(), 1u);
    t->Release();
    EXPECT_EQ(D3DXCreateTexture(d, 0, 0, 0, D3DUSAGE_WRITEONLY, D3DFMT_UNKNOWN, D3DPOOL_DEFAULT, &t),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(t, nullptr);
    EXPECT_EQ(D3DXCreateTexture(nullptr, 0, 0, 0, 0, D3DFMT_UNKNOWN, D3DPOOL_DEFAULT, &t), D3DERR_INVALIDCALL);
}
