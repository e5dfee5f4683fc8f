// D3DX's DDS and PFM files and its volume functions: textures saved whole as DDS files in
// their own format and read back, volumes loaded from memory, volumes and files.
#include "support/test_device.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace {

std::string tempFile(const std::string &name)
{
    return testing::TempDir() + "d3dx_volume_" + std::to_string(getpid()) + "_" + name;
}

std::vector<uint8_t> fileBytes(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

uint32_t word(const std::vector<uint8_t> &b, size_t at)
{
    uint32_t v = 0;
    if (at + 4 <= b.size()) std::memcpy(&v, &b[at], 4);
    return v;
}

// DDS_HEADER's fields by their byte offsets in the file (after "DDS ").
enum : size_t {
    kFlags = 8, kHeight = 12, kWidth = 16, kPitch = 20, kDepth = 24, kMips = 28, kPfFlags = 80, kFourCc = 84,
    kBits = 88, kRMask = 92, kAMask = 104, kCaps = 108, kCaps2 = 112, kHeaderEnd = 128
};

// A volume texture's level 0 as A8R8G8B8 texels (the texture is A8R8G8B8 and locks).
std::vector<uint32_t> volumeTexels(IDirect3DVolumeTexture9 *v, UINT level = 0)
{
    D3DVOLUME_DESC d;
    v->GetLevelDesc(level, &d);
    std::vector<uint32_t> out(size_t(d.Width) * d.Height * d.Depth);
    D3DLOCKED_BOX box;
    if (FAILED(v->LockBox(level, &box, nullptr, D3DLOCK_READONLY))) return {};
    for (UINT z = 0; z < d.Depth; ++z)
        for (UINT y = 0; y < d.Height; ++y)
            std::memcpy(&out[(size_t(z) * d.Height + y) * d.Width],
                        static_cast<uint8_t *>(box.pBits) + z * box.SlicePitch + y * box.RowPitch, d.Width * 4);
    v->UnlockBox(level);
    return out;
}

// A 4x4x4 A8R8G8B8 volume texture whose texel (x, y, z) is 0xff000000 | z << 16 | y << 8 | x.
IDirect3DVolumeTexture9 *gradientVolume(IDirect3DDevice9 *dev, UINT levels = 1)
{
    IDirect3DVolumeTexture9 *v = nullptr;
    if (FAILED(dev->CreateVolumeTexture(4, 4, 4, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &v, nullptr))) return nullptr;
    D3DLOCKED_BOX box;
    v->LockBox(0, &box, nullptr, 0);
    for (UINT z = 0; z < 4; ++z)
        for (UINT y = 0; y < 4; ++y)
            for (UINT x = 0; x < 4; ++x)
                reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(box.pBits) + z * box.SlicePitch +
                                             y * box.RowPitch)[x] = 0xff000000u | z << 16 | y << 8 | x;
    v->UnlockBox(0);
    return v;
}

} // namespace

// A DDS file holds a texture whole in its own format: every level, the header naming the
// format by its masks, and D3DX's loaders read it back texel for texel.
TEST(D3DXFiles, TexturesSaveAsDdsWithEveryLevelAndReadBack)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *t = nullptr;
    ASSERT_EQ(dev->CreateTexture(8, 4, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
    for (UINT l = 0; l < 3; ++l) {
        D3DLOCKED_RECT r;
        ASSERT_EQ(t->LockRect(l, &r, nullptr, 0), D3D_OK);
        for (int y = 0; y < (4 >> l); ++y)
            for (int x = 0; x < (8 >> l); ++x)
                reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(r.pBits) + y * r.Pitch)[x] =
                    0x80000000u | l << 16 | y << 8 | x;
        t->UnlockRect(l);
    }
    const std::string path = tempFile("levels.dds");
    ASSERT_EQ(D3DXSaveTextureToFileA(path.c_str(), D3DXIFF_DDS, t, nullptr), D3D_OK);
    const std::vector<uint8_t> file = fileBytes(path);
    ASSERT_EQ(file.size(), kHeaderEnd + 4 * (8 * 4 + 4 * 2 + 2 * 1));
    EXPECT_EQ(std::memcmp(file.data(), "DDS ", 4), 0);
    EXPECT_EQ(word(file, 4), 124u);
    EXPECT_EQ(word(file, kWidth), 8u);
    EXPECT_EQ(word(file, kHeight), 4u);
    EXPECT_EQ(word(file, kPitch), 32u);
    EXPECT_EQ(word(file, kMips), 3u);
    EXPECT_EQ(word(file, kFlags) & 0x20000, 0x20000u); // DDSD_MIPMAPCOUNT
    EXPECT_EQ(word(file, kPfFlags), 0x41u);             // RGB | ALPHAPIXELS
    EXPECT_EQ(word(file, kBits), 32u);
    EXPECT_EQ(word(file, kRMask), 0xff0000u);
    EXPECT_EQ(word(file, kAMask), 0xff000000u);
    EXPECT_EQ(word(file, kCaps), 0x401008u); // TEXTURE | COMPLEX | MIPMAP
    EXPECT_EQ(word(file, kHeaderEnd + 4 * (8 * 4) + 4 * 5), 0x80010101u); // level 1, (1, 1)

    IDirect3DTexture9 *back = nullptr;
    D3DXIMAGE_INFO info;
    ASSERT_EQ(D3DXCreateTextureFromFileExA(dev.device, path.c_str(), D3DX_DEFAULT, D3DX_DEFAULT, 1, 0,
                                           D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DX_FILTER_NONE, D3DX_FILTER_NONE, 0,
                                           &info, nullptr, &back),
              D3D_OK);
    EXPECT_EQ(info.Width, 8u);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_DDS);
    D3DLOCKED_RECT r;
    ASSERT_EQ(back->LockRect(0, &r, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(r.pBits) + 3 * r.Pitch)[7], 0x80000307u);
    back->UnlockRect(0);
    back->Release();
    t->Release();
    std::remove(path.c_str());
}

// Compressed surfaces keep their blocks; a cube texture's six faces are named in the caps.
TEST(D3DXFiles, CompressedSurfacesAndCubeTexturesAsDds)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *dxt = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM, &dxt, nullptr), D3D_OK);
    D3DLOCKED_RECT r;
    ASSERT_EQ(dxt->LockRect(&r, nullptr, 0), D3D_OK);
    for (int i = 0; i < 2 * r.Pitch; ++i) static_cast<uint8_t *>(r.pBits)[i] = uint8_t(i * 7 + 1);
    std::vector<uint8_t> blocks(static_cast<uint8_t *>(r.pBits), static_cast<uint8_t *>(r.pBits) + 2 * r.Pitch);
    dxt->UnlockRect();
    const std::string path = tempFile("blocks.dds");
    const RECT unaligned = {1, 0, 8, 8}, lower = {0, 4, 8, 8};
    EXPECT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_DDS, dxt, nullptr, &unaligned), D3DERR_INVALIDCALL);
    ASSERT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_DDS, dxt, nullptr, nullptr), D3D_OK);
    std::vector<uint8_t> file = fileBytes(path);
    ASSERT_EQ(file.size(), kHeaderEnd + 32);
    EXPECT_EQ(word(file, kPfFlags), 0x4u); // FOURCC
    EXPECT_EQ(word(file, kFourCc), uint32_t(D3DFMT_DXT1));
    EXPECT_EQ(word(file, kPitch), 32u); // the linear size
    EXPECT_EQ(std::vector<uint8_t>(file.begin() + kHeaderEnd, file.end()), blocks);
    ASSERT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_DDS, dxt, nullptr, &lower), D3D_OK);
    file = fileBytes(path);
    EXPECT_EQ(word(file, kHeight), 4u);
    EXPECT_EQ(std::vector<uint8_t>(file.begin() + kHeaderEnd, file.end()),
              std::vector<uint8_t>(blocks.begin() + 16, blocks.end()));
    dxt->Release();

    IDirect3DCubeTexture9 *cube = nullptr;
    ASSERT_EQ(dev->CreateCubeTexture(4, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr), D3D_OK);
    for (UINT f = 0; f < 6; ++f) {
        ASSERT_EQ(cube->LockRect(D3DCUBEMAP_FACES(f), 0, &r, nullptr, 0), D3D_OK);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(r.pBits) + y * r.Pitch)[x] = 0xff000000u | f * 40;
        cube->UnlockRect(D3DCUBEMAP_FACES(f), 0);
    }
    ASSERT_EQ(D3DXSaveTextureToFileA(path.c_str(), D3DXIFF_DDS, cube, nullptr), D3D_OK);
    file = fileBytes(path);
    ASSERT_EQ(file.size(), kHeaderEnd + 6 * 64);
    EXPECT_EQ(word(file, kCaps2), 0xfe00u); // CUBEMAP and its six faces
    EXPECT_EQ(word(file, kPfFlags), 0x40u); // RGB, no alpha
    IDirect3DCubeTexture9 *back = nullptr;
    ASSERT_EQ(D3DXCreateCubeTextureFromFileA(dev.device, path.c_str(), &back), D3D_OK);
    ASSERT_EQ(back->LockRect(D3DCUBEMAP_FACE_NEGATIVE_Y, 0, &r, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint32_t *>(r.pBits)[5] & 0xffffff, 3u * 40);
    back->UnlockRect(D3DCUBEMAP_FACE_NEGATIVE_Y, 0);
    back->Release();
    cube->Release();
    std::remove(path.c_str());
}

// PFM: the surface's RGB as floats in [0, 1], rows from the bottom, little-endian.
TEST(D3DXFiles, SurfacesSaveAsPfm)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *s = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(2, 2, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &s, nullptr), D3D_OK);
    D3DLOCKED_RECT r;
    ASSERT_EQ(s->LockRect(&r, nullptr, 0), D3D_OK);
    const uint32_t texels[4] = {0xffff0000, 0xff00ff00, 0xff0000ff, 0xff336699};
    for (int i = 0; i < 4; ++i)
        reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(r.pBits) + (i / 2) * r.Pitch)[i % 2] = texels[i];
    s->UnlockRect();
    const std::string path = tempFile("float.pfm");
    ASSERT_EQ(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_PFM, s, nullptr, nullptr), D3D_OK);
    const std::vector<uint8_t> file = fileBytes(path);
    const std::string header = "PF\n2 2\n-1.0\n";
    ASSERT_EQ(file.size(), header.size() + 4 * 3 * 4);
    EXPECT_EQ(std::string(file.begin(), file.begin() + header.size()), header);
    auto channel = [&](int pixel, int c) {
        float v;
        std::memcpy(&v, &file[header.size() + (pixel * 3 + c) * 4], 4);
        return v;
    };
    EXPECT_EQ(channel(0, 2), 1.0f); // the bottom row first: blue, then 0x336699
    EXPECT_FLOAT_EQ(channel(1, 0), 0x33 / 255.0f);
    EXPECT_FLOAT_EQ(channel(1, 2), 0x99 / 255.0f);
    EXPECT_EQ(channel(2, 0), 1.0f); // then red
    s->Release();
    std::remove(path.c_str());
}

// A volume texture saved as a DDS file and made again from it, by file and from memory:
// the same texels, in a managed or a default-pool texture; D3DXGetImageInfoFromFile tells a
// volume.
TEST(D3DXVolumes, VolumeTexturesFromDdsFiles)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DVolumeTexture9 *v = gradientVolume(dev.device);
    ASSERT_TRUE(v);
    const std::string path = tempFile("volume.dds");
    ASSERT_EQ(D3DXSaveTextureToFileA(path.c_str(), D3DXIFF_DDS, v, nullptr), D3D_OK);
    const std::vector<uint8_t> file = fileBytes(path);
    ASSERT_EQ(file.size(), kHeaderEnd + 4 * 64);
    EXPECT_EQ(word(file, kDepth), 4u);
    EXPECT_EQ(word(file, kCaps2), 0x200000u); // VOLUME
    D3DXIMAGE_INFO info;
    ASSERT_EQ(D3DXGetImageInfoFromFileA(path.c_str(), &info), D3D_OK);
    EXPECT_EQ(info.Depth, 4u);
    EXPECT_EQ(info.ResourceType, D3DRTYPE_VOLUMETEXTURE);

    const std::vector<uint32_t> expected = volumeTexels(v);
    IDirect3DVolumeTexture9 *back = nullptr;
    ASSERT_EQ(D3DXCreateVolumeTextureFromFileA(dev.device, path.c_str(), &back), D3D_OK);
    EXPECT_EQ(back->GetLevelCount(), 3u); // the whole chain, by default
    EXPECT_EQ(volumeTexels(back), expected);
    EXPECT_EQ(volumeTexels(back, 2), std::vector<uint32_t>{0xff020202u}); // boxes of boxes: texel (1.5, 1.5, 1.5)
    back->Release();
    ASSERT_EQ(D3DXCreateVolumeTextureFromFileInMemoryEx(dev.device, file.data(), UINT(file.size()), D3DX_DEFAULT,
                                                        D3DX_DEFAULT, D3DX_DEFAULT, 1, 0, D3DFMT_UNKNOWN,
                                                        D3DPOOL_DEFAULT, D3DX_FILTER_NONE, D3DX_DEFAULT, 0, &info,
                                                        nullptr, &back),
              D3D_OK);
    D3DVOLUME_DESC desc;
    back->GetLevelDesc(0, &desc);
    EXPECT_EQ(desc.Pool, D3DPOOL_DEFAULT);
    EXPECT_EQ(desc.Depth, 4u);
    back->Release();
    EXPECT_EQ(D3DXCreateVolumeTextureFromFileA(dev.device, tempFile("missing.dds").c_str(), &back), D3DXERR_INVALIDDATA);
    EXPECT_EQ(back, nullptr);
    v->Release();
    std::remove(path.c_str());
}

// Texels into a box from memory in another format, from another volume (scaled), and a
// volume's box saved as a DDS volume.
TEST(D3DXVolumes, LoadFromMemoryAndVolumesAndSaveABox)
{
    TestDevice dev(4, 4);
    ASSERT_TRUE(dev);
    IDirect3DVolumeTexture9 *v = nullptr;
    ASSERT_EQ(dev->CreateVolumeTexture(4, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &v, nullptr), D3D_OK);
    IDirect3DVolume9 *level = nullptr;
    ASSERT_EQ(v->GetVolumeLevel(0, &level), D3D_OK);

    // A 2x2x2 R5G6B5 block: red, green, blue, white in the first slice, black in the second.
    const uint16_t rgb565[8] = {0xf800, 0x07e0, 0x001f, 0xffff, 0, 0, 0, 0};
    const D3DBOX all = {0, 0, 2, 2, 0, 2}, corner = {2, 2, 4, 4, 2, 4};
    EXPECT_EQ(D3DXLoadVolumeFromMemory(level, nullptr, nullptr, rgb565, D3DFMT_R5G6B5, 4, 8, nullptr, nullptr,
                                       D3DX_FILTER_NONE, 0),
              D3DERR_INVALIDCALL); // the source box is required
    ASSERT_EQ(D3DXLoadVolumeFromMemory(level, nullptr, &corner, rgb565, D3DFMT_R5G6B5, 4, 8, nullptr, &all,
                                       D3DX_FILTER_NONE, 0),
              D3D_OK);
    std::vector<uint32_t> t = volumeTexels(v);
    auto at = [&](int x, int y, int z) { return t[size_t(z) * 16 + y * 4 + x]; };
    EXPECT_EQ(at(2, 2, 2), 0xffff0000u);
    EXPECT_EQ(at(3, 2, 2), 0xff00ff00u);
    EXPECT_EQ(at(3, 3, 2), 0xffffffffu);
    EXPECT_EQ(at(3, 3, 3), 0xff000000u);
    EXPECT_EQ(at(0, 0, 0), 0u); // outside the box: untouched

    // The 2x2x2 corner scaled by POINT over the whole volume: each texel twice each way.
    IDirect3DVolumeTexture9 *other = nullptr;
    ASSERT_EQ(dev->CreateVolumeTexture(4, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &other, nullptr), D3D_OK);
    IDirect3DVolume9 *otherLevel = nullptr;
    other->GetVolumeLevel(0, &otherLevel);
    ASSERT_EQ(D3DXLoadVolumeFromVolume(otherLevel, nullptr, nullptr, level, nullptr, &corner, D3DX_FILTER_POINT, 0),
              D3D_OK);
    t = volumeTexels(other);
    EXPECT_EQ(at(0, 0, 0), 0xffff0000u);
    EXPECT_EQ(at(1, 1, 1), 0xffff0000u);
    EXPECT_EQ(at(3, 0, 1), 0xff00ff00u);
    EXPECT_EQ(at(3, 3, 2), 0xff000000u);

    const std::string path = tempFile("box.dds");
    EXPECT_EQ(D3DXSaveVolumeToFileA(path.c_str(), D3DXIFF_PNG, level, nullptr, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(D3DXSaveVolumeToFileA(path.c_str(), D3DXIFF_DDS, level, nullptr, &corner), D3D_OK);
    const std::vector<uint8_t> file = fileBytes(path);
    ASSERT_EQ(file.size(), kHeaderEnd + 4 * 8);
    EXPECT_EQ(word(file, kWidth), 2u);
    EXPECT_EQ(word(file, kDepth), 2u);
    EXPECT_EQ(word(file, kHeaderEnd + 12), 0xffffffffu); // (1, 1, 0) of the box
    // And back into the first corner, from the file.
    const D3DBOX first = {0, 0, 2, 2, 0, 2};
    ASSERT_EQ(D3DXLoadVolumeFromFileA(otherLevel, nullptr, &first, path.c_str(), nullptr, D3DX_FILTER_NONE, 0, nullptr),
              D3D_OK);
    t = volumeTexels(other);
    EXPECT_EQ(at(1, 0, 0), 0xff00ff00u);
    EXPECT_EQ(at(1, 1, 1), 0xff000000u);
    EXPECT_EQ(at(3, 3, 3), 0xff000000u);

    otherLevel->Release();
    other->Release();
    level->Release();
    v->Release();
    std::remove(path.c_str());
}
