// Points: D3DRS_POINTSIZE and each vertex's PSIZE, the POINTSIZE_MIN/MAX clamp (at most the
// caps' 64), POINTSCALEENABLE's distance scale, and POINTSPRITEENABLE's texture coordinates
// across the square. Point centres are placed off pixel edges, so the squares' pixels are
// the same by any rounding; the Vulkan run of these tests holds that backend to them.
#include "support/test_device.h"

#include <cmath>

namespace {

struct SizedPoint { // D3DFVF_XYZRHW | D3DFVF_PSIZE | D3DFVF_DIFFUSE
    float x, y, z, rhw, size;
    DWORD color;
};
const DWORD kSizedFvf = D3DFVF_XYZRHW | D3DFVF_PSIZE | D3DFVF_DIFFUSE;

// The bounding box of the lit pixels: x0, y0, x1, y1 (inclusive); all -1 when none.
struct Box {
    int x0 = -1, y0 = -1, x1 = -1, y1 = -1, count = 0;
};
Box litBox(const std::vector<uint32_t> &px, int w, int fromX = 0, int toX = 1 << 20)
{
    Box b;
    for (size_t i = 0; i < px.size(); ++i) {
        const int x = int(i) % w, y = int(i) / w;
        if (!(px[i] & 0xffffff) || x < fromX || x >= toX) continue;
        if (b.count++ == 0) b = {x, y, x, y, 1};
        b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
    }
    return b;
}

std::vector<uint32_t> drawPoints(TestDevice &dev, const void *v, UINT count, UINT stride)
{
    dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    dev->BeginScene();
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_POINTLIST, count, v, stride), D3D_OK);
    dev->EndScene();
    return dev.readBack();
}

} // namespace

TEST(Points, RenderStateSizeAndEachVertexsOwn)
{
    TestDevice dev(64, 32);
    ASSERT_TRUE(dev);
    D3DCAPS9 caps;
    dev->GetDeviceCaps(&caps);
    EXPECT_EQ(caps.MaxPointSize, 64.0f);
    // POINTSIZE 5 about (10.25, 10.25): pixels 8..12 each way.
    dev->SetRenderState(D3DRS_POINTSIZE, floatBits(5.0f));
    const TlVertex one = {10.25f, 10.25f, 0.5f, 1.0f, 0xffffffff};
    dev->SetFVF(kTlFvf);
    Box b = litBox(drawPoints(dev, &one, 1, sizeof one), 64);
    EXPECT_EQ(b.x0, 8);
    EXPECT_EQ(b.x1, 12);
    EXPECT_EQ(b.count, 25);
    // PSIZE wins over POINTSIZE: 3 and 7 pixels.
    const SizedPoint two[2] = {{10.25f, 10.25f, 0.5f, 1.0f, 3.0f, 0xffffffff}, {40.25f, 15.25f, 0.5f, 1.0f, 7.0f, 0xffffffff}};
    dev->SetFVF(kSizedFvf);
    std::vector<uint32_t> px = drawPoints(dev, two, 2, sizeof(SizedPoint));
    EXPECT_EQ(litBox(px, 64, 0, 32).count, 9);
    EXPECT_EQ(litBox(px, 64, 32).count, 49);
    // The clamp: MIN 5 raises the 3, MAX 6 lowers the 7.
    dev->SetRenderState(D3DRS_POINTSIZE_MIN, floatBits(5.0f));
    dev->SetRenderState(D3DRS_POINTSIZE_MAX, floatBits(6.0f));
    px = drawPoints(dev, two, 2, sizeof(SizedPoint));
    EXPECT_EQ(litBox(px, 64, 0, 32).count, 25);
    EXPECT_EQ(litBox(px, 64, 32).count, 36);
    // A MAX above the caps' 64 is 64.
    dev->SetRenderState(D3DRS_POINTSIZE_MIN, floatBits(1.0f));
    dev->SetRenderState(D3DRS_POINTSIZE_MAX, floatBits(1000.0f));
    const SizedPoint huge = {31.75f, 16.25f, 0.5f, 1.0f, 200.0f, 0xffffffff};
    EXPECT_EQ(litBox(drawPoints(dev, &huge, 1, sizeof huge), 64).count, 64 * 32); // 64 wide: the whole target
}

// POINTSCALEENABLE: viewport height * size * sqrt(1 / (A + B d + C d^2)), d the distance to
// the camera. With A = B = 0, C = 1 a point of size 1 at distance 8 in a 64-high viewport is 8 wide.
TEST(Points, ScaledByDistance)
{
    TestDevice dev(64, 64);
    ASSERT_TRUE(dev);
    D3DXMATRIX proj;
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 2, 1.0f, 1.0f, 100.0f);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_POINTSCALEENABLE, TRUE);
    dev->SetRenderState(D3DRS_POINTSCALE_A, floatBits(0.0f));
    dev->SetRenderState(D3DRS_POINTSCALE_B, floatBits(0.0f));
    dev->SetRenderState(D3DRS_POINTSCALE_C, floatBits(1.0f));
    dev->SetRenderState(D3DRS_POINTSIZE, floatBits(1.0f));
    struct V {
        float x, y, z;
        DWORD color;
    };
    // At (0.3, 0.2, 8): distance sqrt(64.13), on screen a little right of and above the middle.
    const V near = {0.3f, 0.2f, 8.0f, 0xffffffff};
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    const Box b = litBox(drawPoints(dev, &near, 1, sizeof near), 64);
    const float expected = 64.0f / std::sqrt(0.3f * 0.3f + 0.2f * 0.2f + 64.0f); // 7.99
    EXPECT_NEAR(b.x1 - b.x0 + 1, expected, 1.0f);
    EXPECT_EQ(b.count, (b.x1 - b.x0 + 1) * (b.y1 - b.y0 + 1));
    // Twice as far: half as wide.
    const V far = {0.6f, 0.4f, 16.0f, 0xffffffff};
    const Box f = litBox(drawPoints(dev, &far, 1, sizeof far), 64);
    EXPECT_NEAR(f.x1 - f.x0 + 1, expected / 2, 1.0f);
    // A POINTSIZE below POINTSIZE_MIN is scaled as it is, and only the result clamped:
    // 0.5 at the near point is half as wide (not the minimum's 1 scaled).
    dev->SetRenderState(D3DRS_POINTSIZE, floatBits(0.5f));
    const Box h = litBox(drawPoints(dev, &near, 1, sizeof near), 64);
    EXPECT_NEAR(h.x1 - h.x0 + 1, expected / 2, 1.0f);
    // Scale off: POINTSIZE clamped to the minimum, one pixel.
    dev->SetRenderState(D3DRS_POINTSCALEENABLE, FALSE);
    EXPECT_EQ(litBox(drawPoints(dev, &near, 1, sizeof near), 64).count, 1);
}

// POINTSPRITEENABLE: the texture runs across the square, (0, 0) at its top left; without it
// the point takes its vertex's coordinates.
TEST(Points, SpritesSpanTheTexture)
{
    TestDevice dev(32, 32);
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *texture = nullptr;
    ASSERT_EQ(dev->CreateTexture(2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture, nullptr), D3D_OK);
    D3DLOCKED_RECT r;
    texture->LockRect(0, &r, nullptr, 0);
    const DWORD texels[4] = {0xffff0000, 0xff00ff00, 0xff0000ff, 0xffffffff};
    for (int y = 0; y < 2; ++y) std::memcpy(static_cast<uint8_t *>(r.pBits) + y * r.Pitch, texels + 2 * y, 8);
    texture->UnlockRect(0);
    dev->SetTexture(0, texture);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    struct V {
        float x, y, z, rhw;
        DWORD color;
        float u, v;
    };
    const V p = {16.25f, 16.25f, 0.5f, 1.0f, 0xffffffff, 0.75f, 0.75f}; // its own coordinates: the white texel
    dev->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1);
    dev->SetRenderState(D3DRS_POINTSIZE, floatBits(8.0f)); // pixels 13..20 each way
    std::vector<uint32_t> px = drawPoints(dev, &p, 1, sizeof p);
    EXPECT_EQ(px[14 * 32 + 14] & 0xffffff, 0xffffffu);
    EXPECT_EQ(px[19 * 32 + 19] & 0xffffff, 0xffffffu);
    dev->SetRenderState(D3DRS_POINTSPRITEENABLE, TRUE);
    px = drawPoints(dev, &p, 1, sizeof p);
    EXPECT_EQ(px[14 * 32 + 14] & 0xffffff, 0xff0000u); // top left
    EXPECT_EQ(px[14 * 32 + 19] & 0xffffff, 0x00ff00u); // top right
    EXPECT_EQ(px[19 * 32 + 14] & 0xffffff, 0x0000ffu); // bottom left
    EXPECT_EQ(px[19 * 32 + 19] & 0xffffff, 0xffffffu); // bottom right
    EXPECT_EQ(litBox(px, 32).count, 64);
    dev->SetTexture(0, nullptr);
    texture->Release();
}
