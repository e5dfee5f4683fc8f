// bench_big_draw: one DrawPrimitive of a 4,000,000-vertex buffer of small pre-transformed
// triangles tiling a 4096x4096 target (the stress test's draw), and what it costs: its time
// and how far it raises the process's peak resident memory (VmHWM) beyond what the buffer
// and the targets already hold. Checks the picture: every pixel covered exactly once.
//
//   bench_big_draw            (D3D9EMU_BACKEND picks the backend)
#include "peak_resident.h"

#include <d3d9.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace {

struct Vertex {
    float x, y, z, rhw;
    DWORD color;
};

} // namespace

int main()
{
    setenv("D3D9EMU_HEADLESS", "1", 0);
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = pp.BackBufferHeight = 64;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    IDirect3DDevice9 *d = nullptr;
    if (!d3d || FAILED(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &d))) {
        std::fprintf(stderr, "bench_big_draw: no device\n");
        return 1;
    }
    const UINT vertices = 4000000, size = 4096, grid = 816;
    IDirect3DSurface9 *rt = nullptr, *ds = nullptr, *copy = nullptr;
    d->CreateRenderTarget(size, size, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &rt, nullptr);
    d->CreateDepthStencilSurface(size, size, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0, FALSE, &ds, nullptr);
    d->CreateOffscreenPlainSurface(size, size, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &copy, nullptr);
    d->SetRenderTarget(0, rt);
    d->SetDepthStencilSurface(ds);
    IDirect3DVertexBuffer9 *vb = nullptr;
    d->CreateVertexBuffer(vertices * sizeof(Vertex), D3DUSAGE_WRITEONLY, D3DFVF_XYZRHW | D3DFVF_DIFFUSE, D3DPOOL_DEFAULT,
                          &vb, nullptr);
    Vertex *v = nullptr;
    vb->Lock(0, 0, reinterpret_cast<void **>(&v), 0);
    UINT n = 0;
    auto at = [&](UINT gx, UINT gy) { return Vertex{float(gx) * size / grid, float(gy) * size / grid, 0.5f, 1, 0xff808080u}; };
    for (UINT gy = 0; gy < grid; ++gy)
        for (UINT gx = 0; gx < grid; ++gx) {
            const Vertex a = at(gx, gy), b = at(gx + 1, gy), c = at(gx, gy + 1), e = at(gx + 1, gy + 1);
            v[n++] = a, v[n++] = b, v[n++] = c, v[n++] = c, v[n++] = b, v[n++] = e;
        }
    while (n < vertices) v[n++] = Vertex{0, 0, 0.5f, 1, 0xffff0000u}; // degenerate: nothing drawn
    vb->Unlock();
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    d->SetRenderState(D3DRS_ZFUNC, D3DCMP_ALWAYS);
    d->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE); // covered twice would show as white
    d->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
    d->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
    d->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    d->SetStreamSource(0, vb, 0, sizeof(Vertex));
    // The targets' and the copy's pages touched before the measurement starts.
    d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0);
    d->GetRenderTargetData(rt, copy);
    const long before = bench::peakResidentKb();
    const auto t0 = std::chrono::steady_clock::now();
    d->BeginScene();
    d->DrawPrimitive(D3DPT_TRIANGLELIST, 0, vertices / 3);
    d->EndScene();
    d->GetRenderTargetData(rt, copy); // waits for the draw
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const long after = bench::peakResidentKb();
    D3DLOCKED_RECT lr;
    copy->LockRect(&lr, nullptr, D3DLOCK_READONLY);
    size_t wrong = 0;
    for (UINT y = 0; y < size; ++y)
        for (UINT x = 0; x < size; ++x)
            wrong += reinterpret_cast<const DWORD *>(static_cast<const char *>(lr.pBits) + size_t(y) * lr.Pitch)[x] !=
                     0xff808080u;
    copy->UnlockRect();
    std::printf("bench_big_draw: %.1f ms; the draw raised the peak resident memory by %.1f MB (from %.1f MB; the vertex "
                "buffer is %.1f MB); %zu pixels not covered exactly once\n",
                ms, double(after - before) / 1024, double(before) / 1024, vertices * sizeof(Vertex) / 1048576.0, wrong);
    for (IUnknown *o : std::initializer_list<IUnknown *>{vb, copy, ds, rt, d, d3d}) o->Release();
    return wrong == 0 ? 0 : 1;
}
