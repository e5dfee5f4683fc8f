// Threads. With D3DCREATE_MULTITHREADED every call on a device and its objects is
// serialised by the device; without it one device belongs to one thread at a time, and
// separate devices may be used from separate threads. The tsan preset runs these.
#include "support/test_device.h"

#include <atomic>
#include <thread>

namespace {

// A full-target quad of one colour, drawn from a vertex buffer.
void fillQuad(IDirect3DVertexBuffer9 *vb, float size, D3DCOLOR color)
{
    const TlVertex quad[4] = {{0, 0, 0.5f, 1, color}, {size, 0, 0.5f, 1, color}, {0, size, 0.5f, 1, color},
                              {size, size, 0.5f, 1, color}};
    void *p = nullptr;
    if (SUCCEEDED(vb->Lock(0, 0, &p, D3DLOCK_DISCARD))) {
        std::memcpy(p, quad, sizeof quad);
        vb->Unlock();
    }
}

} // namespace

TEST(Threads, MultithreadedDeviceFillsBuffersOnWorkersWhileOneThreadDraws)
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    IDirect3DDevice9 *d = createDevice(d3d, 32, 32, D3DCREATE_MULTITHREADED);
    ASSERT_NE(d, nullptr);
    constexpr int kWorkers = 3, kRounds = 200, kFrames = 40;
    IDirect3DVertexBuffer9 *own[kWorkers] = {};
    for (auto &vb : own)
        ASSERT_EQ(d->CreateVertexBuffer(4 * sizeof(TlVertex), D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, kTlFvf,
                                        D3DPOOL_DEFAULT, &vb, nullptr),
                  D3D_OK);
    IDirect3DVertexBuffer9 *drawn = nullptr;
    ASSERT_EQ(d->CreateVertexBuffer(4 * sizeof(TlVertex), 0, kTlFvf, D3DPOOL_MANAGED, &drawn, nullptr), D3D_OK);
    fillQuad(drawn, 32, 0xff00ff00);

    std::atomic<bool> go{false};
    std::vector<std::thread> workers;
    for (int w = 0; w < kWorkers; ++w)
        workers.emplace_back([&, w] {
            while (!go) std::this_thread::yield();
            for (int round = 0; round < kRounds; ++round) {
                fillQuad(own[w], 32, 0xff000000u | DWORD(w * 64 + round % 64));
                d->SetRenderState(D3DRS_AMBIENT, DWORD(round)); // state calls from several threads too
            }
        });
    go = true;
    d->SetRenderState(D3DRS_LIGHTING, FALSE);
    d->SetFVF(kTlFvf);
    int correct = 0;
    for (int frame = 0; frame < kFrames; ++frame) {
        d->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0);
        d->BeginScene();
        d->SetStreamSource(0, drawn, 0, sizeof(TlVertex));
        EXPECT_EQ(d->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
        d->EndScene();
        EXPECT_EQ(d->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
        const std::vector<uint32_t> px = readBackBuffer(d);
        correct += px.size() == 32 * 32 && px[16 * 32 + 16] == 0xff00ff00u;
    }
    for (auto &t : workers) t.join();
    EXPECT_EQ(correct, kFrames);
    // Each worker's last fill is what its buffer holds.
    for (int w = 0; w < kWorkers; ++w) {
        void *p = nullptr;
        ASSERT_EQ(own[w]->Lock(0, 0, &p, D3DLOCK_READONLY), D3D_OK);
        EXPECT_EQ(static_cast<const TlVertex *>(p)[3].color, 0xff000000u | DWORD(w * 64 + (kRounds - 1) % 64));
        own[w]->Unlock();
        own[w]->Release();
    }
    drawn->Release();
    EXPECT_EQ(d->Release(), 0u);
    d3d->Release();
}

TEST(Threads, SeparateDevicesOnSeparateThreads)
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    constexpr int kThreads = 3;
    std::atomic<int> correct{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            IDirect3DDevice9 *d = createDevice(d3d, 24, 24);
            if (!d) return;
            IDirect3DVertexBuffer9 *vb = nullptr;
            d->CreateVertexBuffer(4 * sizeof(TlVertex), 0, kTlFvf, D3DPOOL_MANAGED, &vb, nullptr);
            const D3DCOLOR color = 0xff000000u | DWORD(0x40 << (8 * t));
            d->SetRenderState(D3DRS_LIGHTING, FALSE);
            d->SetFVF(kTlFvf);
            d->SetStreamSource(0, vb, 0, sizeof(TlVertex));
            bool ok = true;
            for (int frame = 0; frame < 20; ++frame) {
                fillQuad(vb, 24, color);
                d->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
                d->BeginScene();
                d->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2);
                d->EndScene();
                d->Present(nullptr, nullptr, nullptr, nullptr);
                const std::vector<uint32_t> px = readBackBuffer(d);
                ok = ok && px.size() == 24 * 24 && px[12 * 24 + 12] == color;
            }
            correct += ok;
            vb->Release();
            d->Release();
        });
    for (auto &t : threads) t.join();
    EXPECT_EQ(correct, kThreads);
    d3d->Release();
}
