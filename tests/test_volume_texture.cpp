// Volume textures: levels of slices, locked by box through the texture or its
// IDirect3DVolume9 levels; sampled with three coordinates (u, v, w), point and linear
// between slices, by ADDRESSW, from the vertex or texgen through a COUNT3 transform; and
// what D3D9 refuses.
#include "support/test_device.h"

namespace {

constexpr uint32_t kSliceColor[4] = {0xffff0000, 0xff00ff00, 0xff0000ff, 0xffffffff};

// A managed 4 x 4 x 4 volume whose slice z is kSliceColor[z].
IDirect3DVolumeTexture9 *slicedVolume(TestDevice &dev)
{
    IDirect3DVolumeTexture9 *volume = nullptr;
    EXPECT_EQ(dev->CreateVolumeTexture(4, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr), D3D_OK);
    if (!volume) return nullptr;
    D3DLOCKED_BOX box;
    EXPECT_EQ(volume->LockBox(0, &box, nullptr, 0), D3D_OK);
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(box.pBits) + z * box.SlicePitch +
                                             y * box.RowPitch)[x] = kSliceColor[z];
    volume->UnlockBox(0);
    return volume;
}

} // namespace

TEST(VolumeTexture, LevelsBoxesAndVolumes)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DVolumeTexture9 *volume = nullptr;
    ASSERT_EQ(dev->CreateVolumeTexture(8, 4, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr), D3D_OK);
    EXPECT_EQ(volume->GetType(), D3DRTYPE_VOLUMETEXTURE);
    EXPECT_EQ(volume->GetLevelCount(), 5u); // 16 slices: five levels, the sides halving to 1
    D3DVOLUME_DESC desc;
    ASSERT_EQ(volume->GetLevelDesc(1, &desc), D3D_OK);
    EXPECT_EQ(desc.Width, 4u);
    EXPECT_EQ(desc.Height, 2u);
    EXPECT_EQ(desc.Depth, 8u);
    EXPECT_EQ(desc.Type, D3DRTYPE_VOLUME);
    ASSERT_EQ(volume->GetLevelDesc(4, &desc), D3D_OK);
    EXPECT_EQ(desc.Width, 1u);
    EXPECT_EQ(desc.Depth, 1u);
    EXPECT_EQ(volume->GetLevelDesc(5, &desc), D3DERR_INVALIDCALL);

    // A box: its first texel, rows and slices at the level's pitches.
    D3DLOCKED_BOX whole, part;
    ASSERT_EQ(volume->LockBox(0, &whole, nullptr, 0), D3D_OK);
    EXPECT_EQ(whole.RowPitch, 32);
    EXPECT_EQ(whole.SlicePitch, 128);
    EXPECT_EQ(volume->LockBox(0, &part, nullptr, 0), D3DERR_INVALIDCALL); // already locked
    ASSERT_EQ(volume->UnlockBox(0), D3D_OK);
    EXPECT_EQ(volume->UnlockBox(0), D3DERR_INVALIDCALL);
    const D3DBOX box = {1, 2, 3, 4, 3, 5}; // left, top, right, bottom, front, back
    ASSERT_EQ(volume->LockBox(0, &part, &box, 0), D3D_OK);
    EXPECT_EQ(static_cast<uint8_t *>(part.pBits) - static_cast<uint8_t *>(whole.pBits), 3 * 128 + 2 * 32 + 1 * 4);
    volume->UnlockBox(0);
    const D3DBOX outside = {0, 0, 8, 4, 0, 17};
    EXPECT_EQ(volume->LockBox(0, &part, &outside, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(volume->AddDirtyBox(&outside), D3DERR_INVALIDCALL);
    EXPECT_EQ(volume->AddDirtyBox(nullptr), D3D_OK);

    // A level as an IDirect3DVolume9: the texture's references, its lock, its container.
    IDirect3DVolume9 *level = nullptr;
    ASSERT_EQ(volume->GetVolumeLevel(2, &level), D3D_OK);
    ASSERT_EQ(level->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Width, 2u);
    EXPECT_EQ(desc.Depth, 4u);
    void *container = nullptr;
    ASSERT_EQ(level->GetContainer(IID_IDirect3DVolumeTexture9, &container), D3D_OK);
    EXPECT_EQ(container, volume);
    static_cast<IUnknown *>(container)->Release();
    D3DLOCKED_BOX lb;
    ASSERT_EQ(level->LockBox(&lb, nullptr, 0), D3D_OK);
    EXPECT_EQ(volume->LockBox(2, &lb, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(level->UnlockBox(), D3D_OK);
    const DWORD tag = 7;
    EXPECT_EQ(level->SetPrivateData(IID_IDirect3DVolume9, &tag, sizeof tag, 0), D3D_OK);
    DWORD got = 0, size = sizeof got;
    EXPECT_EQ(level->GetPrivateData(IID_IDirect3DVolume9, &got, &size), D3D_OK);
    EXPECT_EQ(got, tag);
    IDirect3DDevice9 *owner = nullptr;
    ASSERT_EQ(level->GetDevice(&owner), D3D_OK);
    EXPECT_EQ(owner, dev.device);
    owner->Release();
    level->Release();
    EXPECT_EQ(volume->Release(), 0u);

    // What D3D9 refuses here: compressed volumes, mipmap generation, a side past the caps,
    // more levels than the chain, a render target.
    D3DCAPS9 caps;
    dev->GetDeviceCaps(&caps);
    EXPECT_TRUE(caps.TextureCaps & D3DPTEXTURECAPS_VOLUMEMAP);
    EXPECT_EQ(caps.MaxVolumeExtent, 256u);
    EXPECT_EQ(dev->CreateVolumeTexture(8, 8, 8, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED, &volume, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(volume, nullptr);
    EXPECT_EQ(dev->CreateVolumeTexture(8, 8, 8, 1, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume,
                                       nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateVolumeTexture(8, 8, 257, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateVolumeTexture(8, 8, 8, 5, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateVolumeTexture(8, 8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &volume,
                                       nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_VOLUMETEXTURE, D3DFMT_A8R8G8B8),
              D3D_OK);
    EXPECT_EQ(dev.d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_VOLUMETEXTURE, D3DFMT_DXT1),
              D3DERR_NOTAVAILABLE);
}

TEST(VolumeTexture, TheThirdCoordinatePicksTheSlice)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DVolumeTexture9 *volume = slicedVolume(dev);
    ASSERT_NE(volume, nullptr);
    dev->SetTexture(0, volume);
    for (int z = 0; z < 4; ++z) EXPECT_EQ(sampleUvw(dev, 0.5f, 0.5f, (z + 0.5f) / 4), kSliceColor[z]) << z;
    // Linear: halfway between slices 1 and 2's centres; w wraps by default, clamps with CLAMP.
    dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    dev->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
    EXPECT_TRUE(nearColor(sampleUvw(dev, 0.5f, 0.5f, 0.5f), 0xff008080, 1));
    EXPECT_TRUE(nearColor(sampleUvw(dev, 0.5f, 0.5f, 0.0f), 0xffff8080, 1)); // slices 3 and 0
    dev->SetSamplerState(0, D3DSAMP_ADDRESSW, D3DTADDRESS_CLAMP);
    EXPECT_TRUE(nearColor(sampleUvw(dev, 0.5f, 0.5f, 0.0f), kSliceColor[0], 1));
    // Changed through a box lock: the next draw samples the new texels.
    D3DLOCKED_BOX box;
    const D3DBOX slice0 = {0, 0, 4, 4, 0, 1};
    ASSERT_EQ(volume->LockBox(0, &box, &slice0, 0), D3D_OK);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(box.pBits) + y * box.RowPitch)[x] = 0xff404040;
    volume->UnlockBox(0);
    dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
    dev->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
    EXPECT_EQ(sampleUvw(dev, 0.5f, 0.5f, 0.1f), 0xff404040u);
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(volume->Release(), 0u);
}

TEST(VolumeTexture, TexgenThroughACount3Transform)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DVolumeTexture9 *volume = slicedVolume(dev);
    ASSERT_NE(volume, nullptr);
    dev->SetTexture(0, volume);
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    dev->SetTransform(D3DTS_WORLD, &identity);
    dev->SetTransform(D3DTS_VIEW, &identity);
    dev->SetTransform(D3DTS_PROJECTION, &identity);
    // Camera-space position z (0.3 .. 0.9) scaled into w: the depth of the quad picks the slice.
    dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    dev->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3);
    const struct { float x, y, z; } quad[4] = {{-1, 1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
    for (int z = 0; z < 4; ++z) {
        D3DXMATRIX place;
        D3DXMatrixTranslation(&place, 0, 0, (z + 0.5f) / 4);
        dev->SetTransform(D3DTS_TEXTURE0, &place);
        dev->SetFVF(D3DFVF_XYZ);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
        dev->EndScene();
        EXPECT_EQ(dev.readBack()[8 * 16 + 8] | 0xff000000u, kSliceColor[z]) << z;
    }
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(volume->Release(), 0u);
}

TEST(VolumeTexture, UpdateTextureAndMipLevels)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    showTextureOnly(dev);
    IDirect3DVolumeTexture9 *staging = nullptr, *volume = nullptr;
    ASSERT_EQ(dev->CreateVolumeTexture(4, 4, 4, 0, 0, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &staging, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateVolumeTexture(4, 4, 4, 0, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &volume, nullptr), D3D_OK);
    EXPECT_EQ(dev->SetTexture(0, staging), D3DERR_INVALIDCALL);
    D3DLOCKED_BOX box;
    EXPECT_EQ(volume->LockBox(0, &box, nullptr, 0), D3DERR_INVALIDCALL); // the default pool locks nothing
    const uint32_t levelColor[3] = {0x00ff0000, 0x0000ff00, 0x000000ff};
    for (UINT l = 0; l < 3; ++l) {
        ASSERT_EQ(staging->LockBox(l, &box, nullptr, 0), D3D_OK);
        D3DVOLUME_DESC d;
        staging->GetLevelDesc(l, &d);
        for (UINT z = 0; z < d.Depth; ++z)
            for (UINT y = 0; y < d.Height; ++y)
                for (UINT x = 0; x < d.Width; ++x)
                    reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(box.pBits) + z * box.SlicePitch +
                                                 y * box.RowPitch)[x] = levelColor[l];
        staging->UnlockBox(l);
    }
    ASSERT_EQ(dev->UpdateTexture(staging, volume), D3D_OK);
    dev->SetTexture(0, volume);
    dev->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
    for (DWORD l = 0; l < 3; ++l) {
        dev->SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, l);
        EXPECT_EQ(sampleUvw(dev, 0.5f, 0.5f, 0.5f), 0xff000000u | levelColor[l]) << l;
    }
    dev->SetTexture(0, nullptr);
    staging->Release();
    EXPECT_EQ(volume->Release(), 0u);
}

namespace {

// Colours from the coordinates: r = u, g = v, b = w (the texel size in alpha, times 4).
VOID WINAPI fillFrom2d(D3DXVECTOR4 *out, const D3DXVECTOR2 *at, const D3DXVECTOR2 *size, LPVOID data)
{
    *static_cast<int *>(data) += 1;
    *out = D3DXVECTOR4(at->x, at->y, 0.0f, size->x * 4);
}

VOID WINAPI fillFrom3d(D3DXVECTOR4 *out, const D3DXVECTOR3 *at, const D3DXVECTOR3 *, LPVOID data)
{
    *static_cast<int *>(data) += 1;
    *out = D3DXVECTOR4(at->x, at->y, at->z, 1.0f);
}

// The positive x face: 1 where the direction's largest component is +x (Wine's test's fill).
VOID WINAPI fillPositiveX(D3DXVECTOR4 *out, const D3DXVECTOR3 *at, const D3DXVECTOR3 *, LPVOID)
{
    const bool x = at->x > 0 && std::fabs(at->x) > std::fabs(at->y) && std::fabs(at->x) > std::fabs(at->z);
    *out = D3DXVECTOR4(x ? 1.0f : 0.0f, 0, 0, 1);
}

uint32_t firstTexel(const D3DLOCKED_RECT &r) { return *static_cast<const uint32_t *>(r.pBits); }

} // namespace

TEST(D3dxFill, TexturesCubesAndVolumes)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *flat = nullptr;
    ASSERT_EQ(D3DXCreateTexture(dev.device, 4, 4, D3DX_DEFAULT, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, &flat), D3D_OK);
    EXPECT_EQ(flat->GetLevelCount(), 3u);
    int calls = 0;
    ASSERT_EQ(D3DXFillTexture(flat, fillFrom2d, &calls), D3D_OK);
    EXPECT_EQ(calls, 16 + 4 + 1); // every texel of every level
    D3DLOCKED_RECT r;
    flat->LockRect(0, &r, nullptr, D3DLOCK_READONLY);
    EXPECT_EQ(firstTexel(r), 0xff202000u); // (1/8, 1/8): 32 of 255; size 1/4 x 4: alpha 1
    flat->UnlockRect(0);
    flat->LockRect(2, &r, nullptr, D3DLOCK_READONLY);
    EXPECT_EQ(firstTexel(r), 0xff808000u); // the 1 x 1 level's centre (1/2, 1/2); size 1 x 4: 1
    flat->UnlockRect(0);
    EXPECT_EQ(D3DXFillTexture(flat, nullptr, nullptr), D3DERR_INVALIDCALL);
    flat->Release();

    IDirect3DCubeTexture9 *cube = nullptr;
    ASSERT_EQ(D3DXCreateCubeTexture(dev.device, 8, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &cube), D3D_OK);
    ASSERT_EQ(D3DXFillCubeTexture(cube, fillPositiveX, nullptr), D3D_OK);
    for (UINT f = 0; f < 6; ++f) {
        cube->LockRect(D3DCUBEMAP_FACES(f), 0, &r, nullptr, D3DLOCK_READONLY);
        const uint32_t middle = reinterpret_cast<const uint32_t *>(static_cast<uint8_t *>(r.pBits) + 3 * r.Pitch)[3];
        EXPECT_EQ(middle & 0xffffff, f == 0 ? 0xff0000u : 0u) << f;
        cube->UnlockRect(D3DCUBEMAP_FACES(f), 0);
    }
    cube->Release();

    IDirect3DVolumeTexture9 *volume = nullptr;
    ASSERT_EQ(D3DXCreateVolumeTexture(dev.device, 2, 2, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume), D3D_OK);
    calls = 0;
    ASSERT_EQ(D3DXFillVolumeTexture(volume, fillFrom3d, &calls), D3D_OK);
    EXPECT_EQ(calls, 16);
    D3DLOCKED_BOX box;
    volume->LockBox(0, &box, nullptr, D3DLOCK_READONLY);
    const uint32_t last = reinterpret_cast<const uint32_t *>(static_cast<uint8_t *>(box.pBits) + 3 * box.SlicePitch +
                                                             box.RowPitch)[1];
    EXPECT_EQ(last, 0xffbfbfdfu); // (3/4, 3/4, 7/8): 191, 191, 223
    volume->UnlockBox(0);
    volume->Release();
}
