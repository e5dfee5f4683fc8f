// bench_profile: one bench_frames scene on one of our backends alone, for a profiler
// (perf record ./build/bench/bench_profile ...) or for alternating runs of two builds of
// the library (LD_LIBRARY_PATH=<other build>/d3d9emu). Prints the median frame time and
// the process's peak resident memory. Built a second time as bench_gl_profile, the same
// for the GL peer, linked with OSMesa and not with our library (bench_frames runs both for
// each scene's memory, so that neither process holds the other's libraries).
//
//   bench_profile SCENE FRAMES [cpu|vulkan]     SCENE: a bench_frames scene name
//   bench_gl_profile SCENE FRAMES
#include "frames/renderer.h"
#include "peak_resident.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace bench;

int main(int argc, char **argv)
{
    const std::vector<SceneMaker> scenes = allScenes();
    const int frames = argc >= 3 ? std::atoi(argv[2]) : 0;
#ifdef BENCH_GL_PEER
    const std::string backend = "gl";
    const bool known = argc == 3;
    const char *usage = "bench_gl_profile SCENE FRAMES";
#else
    const std::string backend = argc >= 4 ? argv[3] : "cpu";
    const bool known = backend == "cpu" || backend == "vulkan";
    const char *usage = "bench_profile SCENE FRAMES [cpu|vulkan]";
#endif
    const SceneMaker *maker = nullptr;
    for (const SceneMaker &m : scenes)
        if (argc >= 2 && m.name == argv[1]) maker = &m;
    if (!maker || frames <= 0 || !known) {
        std::fprintf(stderr, "usage: %s; scenes:", usage);
        for (const SceneMaker &m : scenes) std::fprintf(stderr, " %s", m.name.c_str());
        std::fprintf(stderr, "\n");
        return 2;
    }
    setenv("D3D9EMU_HEADLESS", "1", 1);
    setenv("D3D9EMU_BACKEND", backend.c_str(), 1);
    const Scene scene = makeScene(*maker);
#ifdef BENCH_GL_PEER
    auto r = makeGlRenderer(scene);
#else
    auto r = makeD3D9Renderer(scene);
#endif
    for (int f = 0; f < 5; ++f) r->frame(f); // warm up: routines, pipelines, pages
    std::vector<double> t;
    for (int f = 0; f < frames; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        r->frame(f);
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    if (r->pixels().empty()) return 1;
    r.reset();
    std::sort(t.begin(), t.end());
    std::printf("%s on %s: median %.3f ms of %d frames; peak resident %.1f MB\n", scene.name.c_str(), backend.c_str(),
                t[t.size() / 2], frames, double(peakResidentKb()) / 1024);
    return 0;
}
