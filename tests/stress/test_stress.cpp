// Load: 10,000 draw calls a frame with state changes between them, a 4-million-vertex
// buffer drawn into a 4096x4096 render target, and 1,000 create/release cycles of every
// resource type. Frames must stay correct, and the heap must come back to where it was
// (measured with mallinfo2; the figures are printed for the record).
#include "support/test_device.h"

#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <fstream>

namespace {

// Bytes the C heap holds for the program (small blocks and mmapped ones).
size_t heapInUse()
{
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

size_t residentKiB()
{
    malloc_trim(0);
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::stoul(line.substr(6));
    return 0;
}

struct Vertex { // D3DFVF_XYZRHW | D3DFVF_DIFFUSE
    float x, y, z, rhw;
    DWORD color;
};

// 10,000 small quads a frame, each its own draw, with render and transform state changed
// before every one; each quad's centre pixel is checked.
void drawCallFrames(IDirect3DDevice9 *d)
{
    constexpr int kCols = 100, kRows = 100, kCell = 8;
    d->SetRenderState(D3DRS_LIGHTING, FALSE);
    d->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
    d->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    for (int frame = 0; frame < 3; ++frame) {
        d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
        ASSERT_EQ(d->BeginScene(), D3D_OK);
        for (int i = 0; i < kCols * kRows; ++i) {
            const float x = float(i % kCols * kCell), y = float(i / kCols * kCell);
            const DWORD color = 0xff000000u | DWORD(i * 2654435761u & 0x00ffffffu) | 0x00010101u;
            const Vertex quad[4] = {{x + 1, y + 1, 0.5f, 1, color}, {x + kCell - 1, y + 1, 0.5f, 1, color},
                                    {x + 1, y + kCell - 1, 0.5f, 1, color}, {x + kCell - 1, y + kCell - 1, 0.5f, 1, color}};
            d->SetRenderState(D3DRS_CULLMODE, i % 2 ? D3DCULL_NONE : D3DCULL_CCW);
            d->SetRenderState(D3DRS_ZFUNC, i % 3 ? D3DCMP_LESSEQUAL : D3DCMP_ALWAYS);
            d->SetRenderState(D3DRS_AMBIENT, DWORD(i));
            D3DXMATRIX world;
            D3DXMatrixTranslation(&world, float(i), 0, 0);
            d->SetTransform(D3DTS_WORLD, &world);
            ASSERT_EQ(d->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(Vertex)), D3D_OK);
        }
        ASSERT_EQ(d->EndScene(), D3D_OK);
        ASSERT_EQ(d->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    }
    IDirect3DSurface9 *bb = nullptr;
    d->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
    const std::vector<uint32_t> px = readSurface(d, bb);
    bb->Release();
    int wrong = 0;
    for (int i = 0; i < kCols * kRows; ++i) {
        const int cx = i % kCols * kCell + kCell / 2, cy = i / kCols * kCell + kCell / 2;
        const DWORD color = 0xff000000u | DWORD(i * 2654435761u & 0x00ffffffu) | 0x00010101u;
        wrong += px[size_t(cy) * 800 + cx] != color;
    }
    EXPECT_EQ(wrong, 0);
}

// A 4,000,000-vertex buffer of small triangles that tile a 4096x4096 render target. With
// additive blending of grey, a pixel covered once is grey, twice white, never black.
void hugeBufferIntoHugeTarget(IDirect3DDevice9 *d)
{
    constexpr UINT kVertices = 4000000, kSize = 4096, kGrid = 816;
    IDirect3DVertexBuffer9 *vb = nullptr;
    ASSERT_EQ(d->CreateVertexBuffer(kVertices * sizeof(Vertex), D3DUSAGE_WRITEONLY, D3DFVF_XYZRHW | D3DFVF_DIFFUSE,
                                    D3DPOOL_DEFAULT, &vb, nullptr),
              D3D_OK);
    Vertex *v = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, reinterpret_cast<void **>(&v), D3DLOCK_DISCARD), D3D_OK);
    UINT n = 0;
    auto at = [&](UINT gx, UINT gy) {
        // Grid lines at fractional positions, so triangles share edges that cross pixel centres.
        return Vertex{float(gx) * kSize / kGrid, float(gy) * kSize / kGrid, 0.5f, 1.0f, 0xff808080u};
    };
    for (UINT gy = 0; gy < kGrid; ++gy)
        for (UINT gx = 0; gx < kGrid; ++gx) {
            const Vertex a = at(gx, gy), b = at(gx + 1, gy), c = at(gx, gy + 1), e = at(gx + 1, gy + 1);
            v[n++] = a, v[n++] = b, v[n++] = c;
            v[n++] = c, v[n++] = b, v[n++] = e;
        }
    while (n < kVertices) v[n++] = Vertex{0, 0, 0.5f, 1.0f, 0xffff0000u}; // degenerate: draws nothing
    vb->Unlock();

    IDirect3DSurface9 *rt = nullptr, *ds = nullptr, *oldRt = nullptr, *oldDs = nullptr;
    ASSERT_EQ(d->CreateRenderTarget(kSize, kSize, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &rt, nullptr), D3D_OK);
    ASSERT_EQ(d->CreateDepthStencilSurface(kSize, kSize, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, &ds, nullptr),
              D3D_OK);
    d->GetRenderTarget(0, &oldRt);
    d->GetDepthStencilSurface(&oldDs);
    d->SetRenderTarget(0, rt);
    d->SetDepthStencilSurface(ds);
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    d->SetRenderState(D3DRS_ZFUNC, D3DCMP_ALWAYS);
    d->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    d->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
    d->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
    d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
    d->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    d->SetStreamSource(0, vb, 0, sizeof(Vertex));
    ASSERT_EQ(d->BeginScene(), D3D_OK);
    EXPECT_EQ(d->DrawPrimitive(D3DPT_TRIANGLELIST, 0, kVertices / 3), D3D_OK);
    ASSERT_EQ(d->EndScene(), D3D_OK);
    d->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
    const std::vector<uint32_t> px = readSurface(d, rt);
    ASSERT_EQ(px.size(), size_t(kSize) * kSize);
    size_t missed = 0, twice = 0;
    for (uint32_t p : px) {
        missed += p == 0xff000000u;
        twice += p != 0xff000000u && p != 0xff808080u;
    }
    EXPECT_EQ(missed, 0u) << "pixels the tiling left out";
    EXPECT_EQ(twice, 0u) << "pixels drawn more than once";
    d->SetRenderTarget(0, oldRt);
    d->SetDepthStencilSurface(oldDs);
    d->SetStreamSource(0, nullptr, 0, 0);
    oldRt->Release();
    oldDs->Release();
    rt->Release();
    ds->Release();
    vb->Release();
}

// Creates, uses and releases one of every resource type, 1,000 times.
void createReleaseCycles(IDirect3DDevice9 *d)
{
    for (int cycle = 0; cycle < 1000; ++cycle) {
        IDirect3DVertexBuffer9 *vbs[3] = {};
        const D3DPOOL pools[3] = {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM};
        for (int i = 0; i < 3; ++i) {
            ASSERT_EQ(d->CreateVertexBuffer(4096, 0, 0, pools[i], &vbs[i], nullptr), D3D_OK);
            void *p = nullptr;
            vbs[i]->Lock(0, 0, &p, 0);
            std::memset(p, cycle, 4096);
            vbs[i]->Unlock();
        }
        IDirect3DIndexBuffer9 *ib16 = nullptr, *ib32 = nullptr;
        ASSERT_EQ(d->CreateIndexBuffer(2048, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib16, nullptr), D3D_OK);
        ASSERT_EQ(d->CreateIndexBuffer(2048, 0, D3DFMT_INDEX32, D3DPOOL_MANAGED, &ib32, nullptr), D3D_OK);
        IDirect3DSurface9 *rt = nullptr, *ds = nullptr, *plain = nullptr;
        ASSERT_EQ(d->CreateRenderTarget(64, 64, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, TRUE, &rt, nullptr), D3D_OK);
        ASSERT_EQ(d->CreateDepthStencilSurface(64, 64, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &ds, nullptr), D3D_OK);
        ASSERT_EQ(d->CreateOffscreenPlainSurface(64, 64, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &plain, nullptr), D3D_OK);
        d->ColorFill(rt, nullptr, 0xff00ff00);
        d->GetRenderTargetData(rt, plain);
        IDirect3DQuery9 *event = nullptr, *occlusion = nullptr;
        ASSERT_EQ(d->CreateQuery(D3DQUERYTYPE_EVENT, &event), D3D_OK);
        ASSERT_EQ(d->CreateQuery(D3DQUERYTYPE_OCCLUSION, &occlusion), D3D_OK);
        occlusion->Issue(D3DISSUE_BEGIN);
        occlusion->Issue(D3DISSUE_END);
        event->Issue(D3DISSUE_END);
        d->SetStreamSource(0, vbs[0], 0, 16); // bound when released: freed when unbound
        d->SetIndices(ib16);
        for (IUnknown *o : std::initializer_list<IUnknown *>{vbs[0], vbs[1], vbs[2], ib16, ib32, rt, ds, plain, event,
                                                             occlusion})
            ASSERT_EQ(o->Release(), 0u);
        d->SetStreamSource(0, nullptr, 0, 0);
        d->SetIndices(nullptr);
    }
}

void expectOneCorrectFrame(IDirect3DDevice9 *d)
{
    const Vertex tri[3] = {{10, 10, 0.5f, 1, 0xff40c0ffu}, {200, 10, 0.5f, 1, 0xff40c0ffu},
                           {10, 200, 0.5f, 1, 0xff40c0ffu}};
    d->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
    d->BeginScene();
    d->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    EXPECT_EQ(d->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, tri, sizeof(Vertex)), D3D_OK);
    d->EndScene();
    IDirect3DSurface9 *bb = nullptr;
    d->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &bb);
    const std::vector<uint32_t> px = readSurface(d, bb);
    bb->Release();
    EXPECT_EQ(px[50 * 800 + 50], 0xff40c0ffu);
    EXPECT_EQ(px[300 * 800 + 300], 0xff000000u);
}

} // namespace

TEST(Stress, LoadLeavesFramesCorrectAndMemoryWhereItWas)
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    // One short session first, so that what lives for the process (dispatch tables, the
    // logger) is in the baseline.
    // On Vulkan the whole load once: the shader compiler keeps tables for what it has
    // compiled once (per process, not per device), and the cache folder may start empty.
    const char *backend = std::getenv("D3D9EMU_BACKEND");
    const bool vulkan = backend && std::string(backend) == "vulkan";
    IDirect3DDevice9 *warm = createDevice(d3d, 800, 800, 0, D3DFMT_D24S8);
    ASSERT_NE(warm, nullptr);
    expectOneCorrectFrame(warm);
    if (vulkan) {
        drawCallFrames(warm);
        hugeBufferIntoHugeTarget(warm);
    }
    warm->Release();

    const size_t heapBefore = heapInUse();
    const size_t rssBefore = residentKiB();
    IDirect3DDevice9 *d = createDevice(d3d, 800, 800, 0, D3DFMT_D24S8);
    ASSERT_NE(d, nullptr);
    drawCallFrames(d);
    hugeBufferIntoHugeTarget(d);
    const size_t heapPeak = heapInUse();
    const size_t rssPeak = residentKiB();
    createReleaseCycles(d);
    expectOneCorrectFrame(d);
    EXPECT_EQ(d->Release(), 0u);
    const size_t heapAfter = heapInUse();
    const size_t rssAfter = residentKiB();
    std::printf("stress memory: heap %zu KiB before, %zu KiB while the 4096x4096 target was alive, %zu KiB after; "
                "resident %zu / %zu / %zu KiB\n",
                heapBefore / 1024, heapPeak / 1024, heapAfter / 1024, rssBefore, rssPeak, rssAfter);
    // Every byte the device took comes back (64 KiB of slack for the allocator's own books).
    // Vulkan: the loader and lavapipe keep about 10 KiB more for each instance made and
    // destroyed, which valgrind shows freed at exit (not leaked): 64 KiB more slack.
    const size_t slack = (vulkan ? 128 : 64) * 1024;
    EXPECT_LE(heapAfter, heapBefore + slack);
    d3d->Release();
}
