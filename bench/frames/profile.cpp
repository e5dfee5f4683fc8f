// bench_profile: one bench_frames scene on one of our backends alone, for a profiler
// (perf record ./build/bench/bench_profile ...) or for alternating runs of two builds of
// the library (LD_LIBRARY_PATH=<other build>/d3d9emu). Prints the median frame time.
//
//   bench_profile SCENE FRAMES [cpu|vulkan]     SCENE: a bench_frames scene name
#include "frames/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace bench;

int main(int argc, char **argv)
{
    const std::vector<Scene> scenes = allScenes();
    const int frames = argc >= 3 ? std::atoi(argv[2]) : 0;
    const std::string backend = argc >= 4 ? argv[3] : "cpu";
    const Scene *scene = nullptr;
    for (const Scene &s : scenes)
        if (argc >= 2 && s.name == argv[1]) scene = &s;
    if (!scene || frames <= 0 || (backend != "cpu" && backend != "vulkan")) {
        std::fprintf(stderr, "usage: bench_profile SCENE FRAMES [cpu|vulkan]; scenes:");
        for (const Scene &s : scenes) std::fprintf(stderr, " %s", s.name.c_str());
        std::fprintf(stderr, "\n");
        return 2;
    }
    setenv("D3D9EMU_HEADLESS", "1", 1);
    setenv("D3D9EMU_BACKEND", backend.c_str(), 1);
    auto r = makeD3D9Renderer(*scene);
    for (int f = 0; f < 5; ++f) r->frame(f); // warm up: routines, pipelines, pages
    std::vector<double> t;
    for (int f = 0; f < frames; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        r->frame(f);
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    std::printf("%s on %s: median %.3f ms of %d frames\n", scene->name.c_str(), backend.c_str(), t[t.size() / 2], frames);
    return 0;
}
