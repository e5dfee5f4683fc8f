// Micro-benchmarks of the CPU backend's stages (Google Benchmark): lit vertices per second
// for two keys, triangle setup, fill with and without blending, and clear bandwidth; and
// the API layer's vertex gathering and blending for declarations the backends do not read
// as they are (vertices per second, to set beside the lit vertices).
//
//   ./build/bench/bench_micro [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
#include "backends/backend.h"
#include "backends/cpu/cpu_resources.h"
#include "backends/cpu/vertex_processor.h"
#include "ffp/ffp_key.h"
#include "ffp/fvf.h"
#include "ffp/vertex_blend.h"
#include "ffp/vertex_declaration.h"
#include "state/device_state.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace d3d9emu;

namespace {

struct LitVertex {
    float x, y, z, nx, ny, nz;
};

std::vector<LitVertex> sphereVertices(size_t n)
{
    std::vector<LitVertex> v(n);
    for (size_t i = 0; i < n; ++i) {
        const float a = float(i) * 0.001f, b = float(i) * 0.0007f;
        const float nx = std::cos(a) * std::sin(b), ny = std::cos(b), nz = std::sin(a) * std::sin(b);
        v[i] = {2 * nx, 2 * ny, 2 * nz + 5, nx, ny, nz};
    }
    return v;
}

void runLit(benchmark::State &bm, DeviceState &state)
{
    FvfLayout layout;
    parseFvf(D3DFVF_XYZ | D3DFVF_NORMAL, layout);
    FfpKey key;
    FfpConstants constants;
    reduceFfp(state, layout, key, constants);
    const size_t n = 65536;
    const std::vector<LitVertex> input = sphereVertices(n);
    std::vector<backend::cpu::ClipVertex> out(n);
    backend::cpu::VertexProcessor processor;
    for (auto _ : bm) {
        processor.run(key, constants, layout,
                      backend::cpu::VertexInput{reinterpret_cast<const uint8_t *>(input.data()), 24, uint32_t(n)},
                      out.data());
        benchmark::DoNotOptimize(out.data());
    }
    bm.SetItemsProcessed(int64_t(bm.iterations()) * int64_t(n));
    bm.counters["key"] = double(key.lightCount);
}

void LitVerticesOneDirectional(benchmark::State &bm)
{
    DeviceState state;
    state.setDefaults(true);
    LightSlot &slot = state.lights[0];
    slot.light = {};
    slot.light.Type = D3DLIGHT_DIRECTIONAL;
    slot.light.Diffuse = {1, 1, 1, 1};
    slot.light.Direction = {0.3f, -0.5f, 1};
    slot.enabled = true;
    state.material.Diffuse = {0.8f, 0.6f, 0.4f, 1};
    runLit(bm, state);
}
BENCHMARK(LitVerticesOneDirectional);

void LitVerticesEightPointSpecular(benchmark::State &bm)
{
    DeviceState state;
    state.setDefaults(true);
    for (DWORD i = 0; i < 8; ++i) {
        LightSlot &slot = state.lights[i];
        slot.light = {};
        slot.light.Type = D3DLIGHT_POINT;
        slot.light.Diffuse = {0.3f, 0.3f, 0.3f, 1};
        slot.light.Specular = {1, 1, 1, 1};
        slot.light.Position = {std::cos(float(i)) * 4, 2, std::sin(float(i)) * 4};
        slot.light.Range = 100;
        slot.light.Attenuation0 = 1;
        slot.light.Attenuation1 = 0.1f;
        slot.enabled = true;
    }
    state.renderStates[D3DRS_SPECULARENABLE] = TRUE;
    state.material.Diffuse = {0.8f, 0.6f, 0.4f, 1};
    state.material.Specular = {1, 1, 1, 1};
    state.material.Power = 16;
    runLit(bm, state);
}
BENCHMARK(LitVerticesEightPointSpecular);

struct TlVertex {
    float x, y, z, rhw;
    DWORD color;
};

// A CPU backend with a 1920x1080 X8R8G8B8 target, drawing pre-transformed triangles.
struct Target {
    static constexpr UINT kWidth = 1920, kHeight = 1080;
    std::unique_ptr<backend::Backend> backend = backend::createBackend(Config{});
    std::unique_ptr<backend::Surface> color =
        backend->createSurface(backend::SurfaceDesc{kWidth, kHeight, D3DFMT_X8R8G8B8, false});
    std::unique_ptr<backend::Surface> depth =
        backend->createSurface(backend::SurfaceDesc{kWidth, kHeight, D3DFMT_D24S8, true});
    DeviceState state;
    FfpKey key;
    FfpConstants constants;
    FvfLayout layout;

    Target()
    {
        state.setDefaults(true);
        parseFvf(D3DFVF_XYZRHW | D3DFVF_DIFFUSE, layout);
        reduceFfp(state, layout, key, constants);
    }

    void draw(const std::vector<TlVertex> &v, bool blend)
    {
        backend::DrawCall call;
        call.key = key;
        call.constants = &constants;
        call.layout = layout;
        call.stream.data = reinterpret_cast<const uint8_t *>(v.data());
        call.stream.stride = sizeof(TlVertex);
        call.primitive = D3DPT_TRIANGLELIST;
        call.primitiveCount = uint32_t(v.size() / 3);
        call.vertexCount = uint32_t(v.size());
        call.output.renderTarget = color.get();
        call.output.depthStencil = depth.get();
        call.output.viewport = D3DVIEWPORT9{0, 0, kWidth, kHeight, 0, 1};
        call.output.cull = D3DCULL_NONE;
        call.output.zEnable = false;
        call.output.blendEnable = blend;
        call.output.srcBlend = D3DBLEND_SRCALPHA;
        call.output.destBlend = D3DBLEND_INVSRCALPHA;
        backend->draw(call);
    }
};

void TriangleSetup(benchmark::State &bm)
{
    Target t;
    std::vector<TlVertex> tris;
    for (int i = 0; i < 100000; ++i) { // tiny triangles spread over the target, about one pixel each
        const float x = float(i % 1900) + 0.3f, y = float((i / 1900) * 19 % 1070) + 0.3f;
        tris.insert(tris.end(), {{x, y, 0.5f, 1, 0xff808080u}, {x + 1.5f, y, 0.5f, 1, 0xff808080u},
                                 {x, y + 1.5f, 0.5f, 1, 0xff808080u}});
    }
    t.draw(tris, false); // first: the backend's vertex arrays grow to the draw's size (page faults)
    for (auto _ : bm) t.draw(tris, false);
    bm.SetItemsProcessed(int64_t(bm.iterations()) * int64_t(tris.size() / 3));
}
BENCHMARK(TriangleSetup)->Unit(benchmark::kMillisecond);

void fill(benchmark::State &bm, bool blend)
{
    Target t;
    const float w = float(Target::kWidth), h = float(Target::kHeight);
    const std::vector<TlVertex> quad = {{-0.5f, -0.5f, 0.5f, 1, 0x80336699u}, {w - 0.5f, -0.5f, 0.5f, 1, 0x80336699u},
                                        {-0.5f, h - 0.5f, 0.5f, 1, 0x80336699u}, {w - 0.5f, -0.5f, 0.5f, 1, 0x80336699u},
                                        {w - 0.5f, h - 0.5f, 0.5f, 1, 0x80336699u}, {-0.5f, h - 0.5f, 0.5f, 1, 0x80336699u}};
    for (auto _ : bm) t.draw(quad, blend);
    bm.SetItemsProcessed(int64_t(bm.iterations()) * int64_t(Target::kWidth) * Target::kHeight);
}
void FillOpaque(benchmark::State &bm) { fill(bm, false); }
void FillBlended(benchmark::State &bm) { fill(bm, true); }
BENCHMARK(FillOpaque)->Unit(benchmark::kMillisecond);
BENCHMARK(FillBlended)->Unit(benchmark::kMillisecond);

void ClearColorAndDepth(benchmark::State &bm)
{
    Target t;
    const D3DRECT all = {0, 0, LONG(Target::kWidth), LONG(Target::kHeight)};
    backend::ClearCall call;
    call.renderTarget = t.color.get();
    call.depthStencil = t.depth.get();
    call.rects = &all;
    call.rectCount = 1;
    call.flags = D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL;
    // A whole-surface clear is deferred until the memory is used (drawn into, read):
    // settling both surfaces writes every pixel, which is what is measured.
    for (auto _ : bm) {
        t.backend->clear(call);
        static_cast<backend::cpu::CpuSurface *>(t.color.get())->settle();
        static_cast<backend::cpu::CpuSurface *>(t.depth.get())->settle();
    }
    bm.SetBytesProcessed(int64_t(bm.iterations()) * int64_t(Target::kWidth) * Target::kHeight * 8);
}
BENCHMARK(ClearColorAndDepth)->Unit(benchmark::kMillisecond);

} // namespace

// 65536 vertices gathered from a declaration into packed FVF vertices: `packed` reads one
// stream of SHORT4N normals, UBYTE4N colours and FLOAT16 texture coordinates, else three
// streams of floats and D3DCOLORs (position; normal and colour; texture coordinates).
void gather(benchmark::State &bm, bool packed, bool blend)
{
    const uint32_t n = 65536;
    std::vector<D3DVERTEXELEMENT9> e;
    if (packed)
        e = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, {0, 12, D3DDECLTYPE_SHORT4N, 0, D3DDECLUSAGE_NORMAL, 0},
             {0, 20, D3DDECLTYPE_UBYTE4N, 0, D3DDECLUSAGE_COLOR, 0}, {0, 24, D3DDECLTYPE_FLOAT16_2, 0, D3DDECLUSAGE_TEXCOORD, 0}};
    else
        e = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, {1, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0},
             {1, 12, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0}, {2, 0, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0}};
    if (blend) e.push_back({3, 0, D3DDECLTYPE_FLOAT1, 0, D3DDECLUSAGE_BLENDWEIGHT, 0});
    const VertexInputs in = fixedFunctionInputs(e);
    const uint32_t strides[4] = {packed ? 28u : 12u, 16, 8, 4};
    std::vector<std::vector<uint8_t>> data(4);
    StreamRead reads[kDeclarationStreams];
    for (int s = 0; s < 4; ++s) {
        data[s].resize(size_t(n) * strides[s]);
        for (size_t i = 0; i < data[s].size(); ++i) data[s][i] = uint8_t(i * 37 % 61); // small finite values
        reads[s] = StreamRead{data[s].data(), strides[s], -1};
    }
    std::vector<uint8_t> out(size_t(n) * in.layout.stride);
    DeviceState state;
    state.setDefaults(true);
    DWORD *rs = state.renderStates.data();
    rs[D3DRS_VERTEXBLEND] = D3DVBF_1WEIGHTS;
    const BlendSetup setup = blendSetupFor(rs, in);
    for (auto _ : bm) {
        gatherVertices(in, reads, 0, n, out.data());
        if (blend) blendVertices(in, reads, 0, n, setup, state.world, out.data());
        benchmark::DoNotOptimize(out.data());
    }
    bm.SetItemsProcessed(int64_t(bm.iterations()) * int64_t(n));
}
void GatherThreeStreams(benchmark::State &bm) { gather(bm, false, false); }
void GatherPackedTypes(benchmark::State &bm) { gather(bm, true, false); }
void GatherAndBlendOneWeight(benchmark::State &bm) { gather(bm, false, true); }
BENCHMARK(GatherThreeStreams);
BENCHMARK(GatherPackedTypes);
BENCHMARK(GatherAndBlendOneWeight);

BENCHMARK_MAIN();
