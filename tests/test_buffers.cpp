// Vertex and index buffers: Lock/Unlock semantics, bounds and descriptions.
#include "api/index_range.h"
#include "support/test_device.h"

#include <algorithm>
#include <vector>

#include <hwy/targets.h>

TEST(Buffers, LockedBytesPersistAndBoundsAreChecked)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DVertexBuffer9 *vb = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(64, D3DUSAGE_WRITEONLY, D3DFVF_XYZ, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    uint8_t *p = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, (void **)&p, 0), D3D_OK); // size 0: the whole buffer
    for (int i = 0; i < 64; ++i) p[i] = uint8_t(i);
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(vb->Lock(16, 8, (void **)&p, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(p[0], 16); // the pointer is at the offset
    EXPECT_EQ(p[7], 23);
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(vb->Lock(60, 0, (void **)&p, 0), D3D_OK); // offset with size 0: to the end
    EXPECT_EQ(p[3], 63);
    vb->Unlock();

    EXPECT_EQ(vb->Lock(60, 8, (void **)&p, 0), D3DERR_INVALIDCALL); // past the end
    EXPECT_EQ(vb->Lock(65, 0, (void **)&p, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(vb->Lock(0, 4, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(vb->Unlock(), D3D_OK); // an Unlock without a Lock is harmless, as in D3D9

    // Nested locks: each needs its own Unlock; DISCARD and NOOVERWRITE are accepted.
    ASSERT_EQ(vb->Lock(0, 0, (void **)&p, D3DLOCK_DISCARD), D3D_OK);
    ASSERT_EQ(vb->Lock(0, 4, (void **)&p, D3DLOCK_NOOVERWRITE), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);

    D3DVERTEXBUFFER_DESC desc;
    ASSERT_EQ(vb->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Size, 64u);
    EXPECT_EQ(desc.FVF, DWORD(D3DFVF_XYZ));
    EXPECT_EQ(desc.Pool, D3DPOOL_DEFAULT);
    EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_WRITEONLY));
    EXPECT_EQ(desc.Type, D3DRTYPE_VERTEXBUFFER);
    EXPECT_EQ(desc.Format, D3DFMT_VERTEXDATA);
    EXPECT_EQ(vb->GetType(), D3DRTYPE_VERTEXBUFFER);
    EXPECT_EQ(vb->Release(), 0u);
}

TEST(Buffers, IndexBuffersOf16And32Bits)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DIndexBuffer9 *ib16 = nullptr, *ib32 = nullptr, *bad = nullptr;
    ASSERT_EQ(dev->CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib16, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateIndexBuffer(24, 0, D3DFMT_INDEX32, D3DPOOL_SYSTEMMEM, &ib32, nullptr), D3D_OK);
    EXPECT_EQ(dev->CreateIndexBuffer(24, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &bad, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(bad, nullptr);
    D3DINDEXBUFFER_DESC desc;
    ib32->GetDesc(&desc);
    EXPECT_EQ(desc.Format, D3DFMT_INDEX32);
    EXPECT_EQ(desc.Size, 24u);
    EXPECT_EQ(desc.Pool, D3DPOOL_SYSTEMMEM);
    ib16->Release();
    ib32->Release();
}

TEST(Buffers, IndexedDrawReadsTheIndicesAndBaseVertex)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(8 * sizeof(TlVertex), 0, kTlFvf, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateIndexBuffer(6 * 2, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib, nullptr), D3D_OK);
    TlVertex *v;
    vb->Lock(0, 0, (void **)&v, 0);
    for (int i = 0; i < 4; ++i) v[i] = TlVertex{0, 0, 0.5f, 1, 0xffff0000}; // decoys
    v[4] = {0, 0, 0.5f, 1, 0xff00ff00};
    v[5] = {16, 0, 0.5f, 1, 0xff00ff00};
    v[6] = {0, 16, 0.5f, 1, 0xff00ff00};
    v[7] = {16, 16, 0.5f, 1, 0xff00ff00};
    vb->Unlock();
    uint16_t *idx;
    ib->Lock(0, 0, (void **)&idx, 0);
    const uint16_t quad[6] = {0, 1, 2, 2, 1, 3};
    std::memcpy(idx, quad, sizeof quad);
    ib->Unlock();
    dev->SetStreamSource(0, vb, 0, sizeof(TlVertex));
    dev->SetIndices(ib);
    dev->SetFVF(kTlFvf);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    ASSERT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 4, 0, 4, 0, 2), D3D_OK);
    // An index that reaches past the vertex buffer is refused.
    EXPECT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 5, 0, 4, 0, 2), D3DERR_INVALIDCALL);
    // So is reading past the index buffer.
    EXPECT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 4, 0, 4, 3, 2), D3DERR_INVALIDCALL);
    dev->EndScene();
    const std::vector<uint32_t> px = dev.readBack();
    for (uint32_t p : px) EXPECT_EQ(p & 0xffffff, 0x00ff00u);
    vb->Release();
    ib->Release();
}

TEST(Buffers, ThirtyTwoBitIndicesAndIndexedUserPointerDraws)
{
    TestDevice dev(8, 8);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    const TlVertex v[4] = {{0, 0, 0.5f, 1, 0xff0000ff}, {8, 0, 0.5f, 1, 0xff0000ff}, {0, 8, 0.5f, 1, 0xff0000ff},
                           {8, 8, 0.5f, 1, 0xff0000ff}};
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(sizeof v, 0, kTlFvf, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    ASSERT_EQ(dev->CreateIndexBuffer(6 * 4, 0, D3DFMT_INDEX32, D3DPOOL_DEFAULT, &ib, nullptr), D3D_OK);
    void *p;
    vb->Lock(0, 0, &p, 0);
    std::memcpy(p, v, sizeof v);
    vb->Unlock();
    const uint32_t idx[6] = {0, 1, 2, 2, 1, 3};
    ib->Lock(0, 0, &p, 0);
    std::memcpy(p, idx, sizeof idx);
    ib->Unlock();
    dev->SetFVF(kTlFvf);
    dev->SetStreamSource(0, vb, 0, sizeof(TlVertex));
    dev->SetIndices(ib);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    dev->BeginScene();
    ASSERT_EQ(dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2), D3D_OK);
    dev->EndScene();
    for (uint32_t px : dev.readBack()) EXPECT_EQ(px & 0xffffff, 0x0000ffu);

    // The user-pointer form, with 16-bit indices; afterwards stream 0 and the indices are unset.
    const uint16_t idx16[6] = {0, 1, 2, 2, 1, 3};
    const TlVertex green[4] = {{0, 0, 0.5f, 1, 0xff00ff00}, {8, 0, 0.5f, 1, 0xff00ff00}, {0, 8, 0.5f, 1, 0xff00ff00},
                               {8, 8, 0.5f, 1, 0xff00ff00}};
    dev->BeginScene();
    ASSERT_EQ(dev->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, idx16, D3DFMT_INDEX16, green, sizeof(TlVertex)),
              D3D_OK);
    // An index beyond MinVertexIndex + NumVertices would read memory the caller did not give.
    EXPECT_EQ(dev->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 2, idx16, D3DFMT_INDEX16, green, sizeof(TlVertex)),
              D3DERR_INVALIDCALL);
    dev->EndScene();
    for (uint32_t px : dev.readBack()) EXPECT_EQ(px & 0xffffff, 0x00ff00u);
    IDirect3DVertexBuffer9 *s0 = reinterpret_cast<IDirect3DVertexBuffer9 *>(1);
    IDirect3DIndexBuffer9 *i0 = reinterpret_cast<IDirect3DIndexBuffer9 *>(1);
    UINT offset, stride;
    dev->GetStreamSource(0, &s0, &offset, &stride);
    dev->GetIndices(&i0);
    EXPECT_EQ(s0, nullptr);
    EXPECT_EQ(i0, nullptr);
    vb->Release();
    ib->Release();
}

// D3DLOCK_DISCARD while a draw that reads the buffer has not run yet (the Vulkan backend
// records draws and runs them at Present or readback): the lock returns other memory and
// the earlier draw still draws the old vertices.
TEST(Buffers, DiscardWhileADrawIsInFlightRenamesTheBuffer)
{
    TestDevice t(64, 32);
    IDirect3DDevice9 *d = t.device;
    IDirect3DVertexBuffer9 *vb = nullptr;
    ASSERT_EQ(d->CreateVertexBuffer(3 * sizeof(TlVertex), D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, kTlFvf,
                                    D3DPOOL_DEFAULT, &vb, nullptr),
              D3D_OK);
    auto triangle = [](float x0, DWORD color, TlVertex *v) {
        v[0] = {x0, 0, 0.5f, 1, color};
        v[1] = {x0 + 32, 0, 0.5f, 1, color};
        v[2] = {x0, 32, 0.5f, 1, color};
    };
    d->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    d->BeginScene();
    d->SetFVF(kTlFvf);
    d->SetStreamSource(0, vb, 0, sizeof(TlVertex));
    TlVertex *first = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, reinterpret_cast<void **>(&first), D3DLOCK_DISCARD), D3D_OK);
    triangle(0, 0xFFFF0000, first);
    vb->Unlock();
    d->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
    TlVertex *second = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, reinterpret_cast<void **>(&second), D3DLOCK_DISCARD), D3D_OK);
    const char *backend = std::getenv("D3D9EMU_BACKEND");
    if (backend && std::string(backend) == "vulkan") EXPECT_NE(second, first) << "DISCARD did not rename";
    triangle(32, 0xFF00FF00, second);
    vb->Unlock();
    d->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
    d->EndScene();
    const std::vector<uint32_t> px = readBackBuffer(d);
    ASSERT_EQ(px.size(), 64u * 32u);
    EXPECT_EQ(px[4 * 64 + 4] & 0xFFFFFF, 0xFF0000u);  // the first draw kept the first contents
    EXPECT_EQ(px[4 * 64 + 36] & 0xFFFFFF, 0x00FF00u); // the second draw read the new ones
    vb->Release();
}

TEST(Buffers, IndexRangeIsTheSameOnEveryInstructionSet)
{
    // The draw's vertex range comes from a scan of its indices on SIMD lanes: every
    // length (whole vectors and a rest), offset and width against a loop over the indices.
    std::vector<uint32_t> i32(300);
    std::vector<uint16_t> i16(300);
    uint32_t seed = 12345;
    for (size_t i = 0; i < i32.size(); ++i) {
        seed = seed * 1664525u + 1013904223u;
        i32[i] = seed >> (seed & 15); // large and small values
        i16[i] = uint16_t(seed >> 16);
    }
    i32[150] = 0xFFFFFFFFu, i32[151] = 0;
    i16[170] = 0xFFFF, i16[171] = 0;
    const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
    ASSERT_FALSE(targets.empty());
    for (int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        for (uint32_t first : {0u, 1u, 7u, 149u})
            for (uint32_t count = 1; first + count <= 300; count += count < 40 ? 1 : 13) {
                uint32_t lo32 = ~0u, hi32 = 0, lo16 = ~0u, hi16 = 0;
                for (uint32_t i = first; i < first + count; ++i) {
                    lo32 = std::min(lo32, i32[i]), hi32 = std::max(hi32, i32[i]);
                    lo16 = std::min<uint32_t>(lo16, i16[i]), hi16 = std::max<uint32_t>(hi16, i16[i]);
                }
                const auto r32 = d3d9emu::api::scanIndices(reinterpret_cast<const uint8_t *>(i32.data()), true, first, count);
                const auto r16 = d3d9emu::api::scanIndices(reinterpret_cast<const uint8_t *>(i16.data()), false, first, count);
                ASSERT_EQ(r32.min, lo32) << hwy::TargetName(target) << " first " << first << " count " << count;
                ASSERT_EQ(r32.max, hi32) << hwy::TargetName(target) << " first " << first << " count " << count;
                ASSERT_EQ(r16.min, lo16) << hwy::TargetName(target) << " first " << first << " count " << count;
                ASSERT_EQ(r16.max, hi16) << hwy::TargetName(target) << " first " << first << " count " << count;
            }
    }
    hwy::SetSupportedTargetsForTest(0);
}

// DrawIndexedPrimitiveUP with indices at an odd address (a byte stream of a file format, say):
// the same picture as from aligned ones, on every backend (and no misaligned read).
TEST(Buffers, UpIndicesAtAnOddAddressDrawTheSame)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    const TlVertex v[4] = {{0, 0, 0.5f, 1, 0xffff0000}, {16, 0, 0.5f, 1, 0xff00ff00}, {0, 16, 0.5f, 1, 0xff0000ff},
                           {16, 16, 0.5f, 1, 0xffffffff}};
    const WORD indices[6] = {0, 1, 2, 2, 1, 3};
    alignas(4) uint8_t bytes[1 + sizeof indices];
    std::memcpy(bytes + 1, indices, sizeof indices);
    dev->SetFVF(kTlFvf);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    auto draw = [&](const void *at, D3DFORMAT format) {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, at, format, v, sizeof(TlVertex)), D3D_OK);
        dev->EndScene();
        return dev.readBack();
    };
    const std::vector<uint32_t> aligned = draw(indices, D3DFMT_INDEX16);
    EXPECT_EQ(litPixels(aligned), 16 * 16);
    EXPECT_EQ(maxDifference(aligned, draw(bytes + 1, D3DFMT_INDEX16)), 0);
    const DWORD wide[6] = {0, 1, 2, 2, 1, 3};
    alignas(4) uint8_t wideBytes[2 + sizeof wide];
    std::memcpy(wideBytes + 2, wide, sizeof wide);
    EXPECT_EQ(maxDifference(aligned, draw(wideBytes + 2, D3DFMT_INDEX32)), 0);
}
