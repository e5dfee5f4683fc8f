// bench_frames: each scene on our CPU backend, our Vulkan backend (lavapipe without a GPU)
// and GL-on-llvmpipe (OSMesa), in alternating rounds, medians and the ratios printed and
// written to JSON; the images compared with GL's; this machine's write bandwidth and the
// floor it sets for a 1080p frame; the Vulkan backend's first frame with a cold and a
// warm shader cache; and each scene's peak resident memory on each implementation, each
// drawn in a process of its own (bench_profile, bench_gl_profile).
//
//   bench_frames [--rounds N] [--frames N] [--out results.json] [--filter TEXT] [--images DIR]
#include "frames/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

using namespace bench;
using Clock = std::chrono::steady_clock;

namespace {

// A renderer on one of our backends (the backend is read when its device is made).
std::unique_ptr<Renderer> makeOurs(const Scene &s, const char *backend)
{
    setenv("D3D9EMU_BACKEND", backend, 1);
    return makeD3D9Renderer(s);
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

// Milliseconds of each of `frames` frames.
std::vector<double> timeFrames(Renderer &r, int first, int frames)
{
    std::vector<double> out;
    for (int f = 0; f < frames; ++f) {
        const auto t0 = Clock::now();
        r.frame(first + f);
        out.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    return out;
}

// Write bandwidth of this machine, GB/s: the median of several memsets of 256 MiB.
double writeBandwidth()
{
    const size_t bytes = size_t(256) << 20;
    std::vector<uint8_t> buffer(bytes, 1);
    std::vector<double> rates;
    for (int i = 0; i < 7; ++i) {
        const auto t0 = Clock::now();
        std::memset(buffer.data(), i, bytes);
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        rates.push_back(double(bytes) / s / 1e9);
    }
    volatile uint8_t sink = buffer[bytes / 2];
    (void)sink;
    return median(rates);
}

// Peak resident memory, in MB, of a scene drawn 10 frames by one implementation in a
// process of its own: bench_profile (ours) or bench_gl_profile (GL), beside this program,
// each linked only with its own implementation; -1 if that failed.
double peakResidentMb(const std::string &scene, const std::string &implementation)
{
    const std::filesystem::path dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    const std::string command = implementation == "gl"
                                    ? "'" + (dir / "bench_gl_profile").string() + "' '" + scene + "' 10"
                                    : "'" + (dir / "bench_profile").string() + "' '" + scene + "' 10 " + implementation;
    FILE *child = popen(command.c_str(), "r");
    if (!child) return -1;
    double mb = -1;
    char line[512];
    while (std::fgets(line, sizeof line, child))
        if (const char *p = std::strstr(line, "peak resident ")) mb = std::atof(p + 14);
    return pclose(child) == 0 ? mb : -1;
}

struct Agreement {
    int maxDiff = 0;
    double percentOver2 = 0;
};

Agreement compare(const std::vector<uint32_t> &a, const std::vector<uint32_t> &b)
{
    Agreement g;
    size_t over = 0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
        int d = 0;
        for (int s = 0; s < 24; s += 8) d = std::max(d, std::abs(int((a[i] >> s) & 0xFF) - int((b[i] >> s) & 0xFF)));
        g.maxDiff = std::max(g.maxDiff, d);
        over += d > 2;
    }
    g.percentOver2 = a.empty() ? 0 : 100.0 * double(over) / double(a.size());
    return g;
}

// Writes a picture as binary PPM (for looking at a disagreement).
void writePpm(const std::vector<uint32_t> &px, int w, int h, const std::string &path)
{
    std::ofstream f(path, std::ios::binary);
    f << "P6\n" << w << " " << h << "\n255\n";
    for (uint32_t p : px) {
        const char rgb[3] = {char(p >> 16), char(p >> 8), char(p)};
        f.write(rgb, 3);
    }
}

} // namespace

int main(int argc, char **argv)
{
    int rounds = 5, frames = 20;
    std::string out = "bench/results.json", filter, images;
    for (int i = 1; i < argc; i += 2) {
        const std::string a = argv[i];
        const bool known = a == "--rounds" || a == "--frames" || a == "--out" || a == "--filter" || a == "--images";
        if (!known || i + 1 >= argc) { // anything else is a mistake, not a run that overwrites the results
            std::fprintf(stderr, "usage: bench_frames [--rounds N] [--frames N] [--out results.json] [--filter TEXT] "
                                 "[--images DIR]\n");
            return 2;
        }
        if (a == "--rounds") rounds = std::atoi(argv[i + 1]);
        else if (a == "--frames") frames = std::atoi(argv[i + 1]);
        else if (a == "--out") out = argv[i + 1];
        else if (a == "--filter") filter = argv[i + 1];
        else images = argv[i + 1];
    }
    setenv("D3D9EMU_HEADLESS", "1", 1);
    const double bandwidth = writeBandwidth();
    std::printf("write bandwidth: %.2f GB/s (median of 7 memsets of 256 MiB)\n", bandwidth);
    std::printf("%-30s %9s %9s %9s %7s %7s %6s %6s %7s %7s %7s\n", "scene", "cpu ms", "vulkan ms", "GL ms", "GL/cpu",
                "GL/vk", "cpu~GL", "vk~GL", "cpu MB", "vk MB", "GL MB");
    std::string json = "{\n  \"write_bandwidth_gb_s\": " + std::to_string(bandwidth) + ",\n  \"scenes\": [\n";
    bool firstScene = true;
    for (const SceneMaker &maker : allScenes()) {
        if (maker.name.find(filter) == std::string::npos) continue;
        const Scene s = makeScene(maker);
        if (s.kind == Kind::KeyChanges) {
            // Frame-time stability: every frame timed once, from a fresh device, so that each
            // new key costs what it costs the first time. Vulkan: each key's shaders compiled
            // before its first draw (the default), and compiled on a thread while the
            // uber-shader draws (D3D9EMU_VK_SHADERS=async); each from an empty shader cache
            // (every key new to the machine: ours and Mesa's), then again with the caches the
            // first run left (a program's second start).
            struct Run {
                const char *name, *backend;
                bool async, warm;
            };
            const Run runs[] = {{"cpu", "cpu", false, false},
                                {"vulkan", "vulkan", false, false},
                                {"vulkan, warm cache", "vulkan", false, true},
                                {"vulkan/async", "vulkan", true, false},
                                {"vulkan/async, warm cache", "vulkan", true, true}};
            const char *userCache = std::getenv("XDG_CACHE_HOME");
            const std::string kept = userCache ? userCache : "";
            std::string cache;
            for (const Run &run : runs) {
                if (!run.warm) {
                    if (!cache.empty()) std::filesystem::remove_all(cache);
                    cache = "/tmp/d3d9emu-bench-keys-" + std::to_string(getpid()) + "-" + std::to_string(&run - runs);
                    std::filesystem::remove_all(cache);
                }
                setenv("XDG_CACHE_HOME", cache.c_str(), 1);
                if (run.async) setenv("D3D9EMU_VK_SHADERS", "async", 1);
                auto fresh = makeOurs(s, run.backend);
                unsetenv("D3D9EMU_VK_SHADERS");
                const std::vector<double> t = timeFrames(*fresh, 0, 400);
                fresh.reset();
                const double med = median(t);
                // Frame 0 also pays for the device's first frame (pages of the targets, the
                // workers starting). A key's cost shows in the frame it appears in (0, 50,
                // 100, ...) or, with async compiles, in one of the next ten, where its own
                // pipeline is first drawn with. Each frame is measured against the median of
                // its key's 50 frames (eight lights take longer than one, every frame); the
                // other frames' worst is this machine's noise, printed beside it.
                std::vector<double> keyMedian;
                for (size_t k = 0; k * 50 < t.size(); ++k)
                    keyMedian.push_back(median(std::vector<double>(t.begin() + k * 50,
                                                                   t.begin() + std::min(t.size(), k * 50 + 50))));
                auto over = [&](size_t f) { return t[f] / keyMedian[f / 50]; };
                size_t worstKey = 1, worstOther = 10;
                for (size_t f = 1; f < t.size(); ++f) {
                    size_t &worst = f % 50 < 10 ? worstKey : worstOther;
                    if (over(f) > over(worst)) worst = f;
                }
                const std::string name = s.name + " (" + run.name + ")";
                std::printf("%-28s %10.3f  first frame %.3f ms; worst frame of a new key: %zu, %.3f ms = %.2fx its key's "
                            "median; of the others: %.2fx\n",
                            name.c_str(), med, t[0], worstKey, t[worstKey], over(worstKey), over(worstOther));
                char line[512];
                std::snprintf(line, sizeof line,
                              "%s    {\"scene\": \"%s\", \"backend\": \"%s\", \"median_ms\": %.4f, "
                              "\"first_frame_ms\": %.4f, \"worst_key_ms\": %.4f, \"worst_key_frame\": %zu, "
                              "\"worst_key_over_key_median\": %.3f, \"worst_other_over_key_median\": %.3f}",
                              firstScene ? "" : ",\n", s.name.c_str(), run.name, med, t[0], t[worstKey], worstKey,
                              over(worstKey), over(worstOther));
                json += line;
                firstScene = false;
            }
            std::filesystem::remove_all(cache);
            if (userCache) setenv("XDG_CACHE_HOME", kept.c_str(), 1);
            else unsetenv("XDG_CACHE_HOME");
            continue;
        }
        auto cpu = makeOurs(s, "cpu");
        auto vulkan = makeOurs(s, "vulkan");
        auto gl = makeGlRenderer(s);
        Renderer *all[3] = {cpu.get(), vulkan.get(), gl.get()};
        for (Renderer *r : all) timeFrames(*r, 0, 3); // warm up: caches, routines, pipelines, pages
        std::vector<double> t[3];
        for (int r = 0; r < rounds; ++r) // alternate, so all see the same machine
            for (int k = 0; k < 3; ++k) {
                const std::vector<double> a = timeFrames(*all[k], r * frames, frames);
                t[k].insert(t[k].end(), a.begin(), a.end());
            }
        std::vector<uint32_t> px[3];
        for (int k = 0; k < 3; ++k) {
            all[k]->frame(7);
            px[k] = all[k]->pixels();
        }
        const Agreement gc = compare(px[0], px[2]), gv = compare(px[1], px[2]);
        if (!images.empty()) {
            writePpm(px[0], s.width, s.height, images + "/" + s.name + "_cpu.ppm");
            writePpm(px[1], s.width, s.height, images + "/" + s.name + "_vulkan.ppm");
            writePpm(px[2], s.width, s.height, images + "/" + s.name + "_gl.ppm");
        }
        const double mc = median(t[0]), mv = median(t[1]), mg = median(t[2]);
        cpu.reset(), vulkan.reset(), gl.reset();
        const double rc = peakResidentMb(s.name, "cpu"), rv = peakResidentMb(s.name, "vulkan"),
                     rg = peakResidentMb(s.name, "gl");
        std::printf("%-30s %9.3f %9.3f %9.3f %7.2f %7.2f %6d %6d %7.1f %7.1f %7.1f\n", s.name.c_str(), mc, mv, mg, mg / mc,
                    mg / mv, gc.maxDiff, gv.maxDiff, rc, rv, rg);
        char line[800];
        std::snprintf(line, sizeof line,
                      "%s    {\"scene\": \"%s\", \"width\": %d, \"height\": %d, \"cpu_ms\": %.4f, \"vulkan_ms\": %.4f, "
                      "\"gl_ms\": %.4f, \"gl_over_cpu\": %.3f, \"gl_over_vulkan\": %.3f, \"cpu_max_diff_to_gl\": %d, "
                      "\"vulkan_max_diff_to_gl\": %d, \"cpu_percent_over_2_from_gl\": %.3f, "
                      "\"vulkan_percent_over_2_from_gl\": %.3f, \"cpu_peak_rss_mb\": %.1f, \"vulkan_peak_rss_mb\": %.1f, "
                      "\"gl_peak_rss_mb\": %.1f}",
                      firstScene ? "" : ",\n", s.name.c_str(), s.width, s.height, mc, mv, mg, mg / mc, mg / mv,
                      gc.maxDiff, gv.maxDiff, gc.percentOver2, gv.percentOver2, rc, rv, rg);
        json += line;
        firstScene = false;
        if (s.name == "lights_1920x1080") {
            // The least a frame must write: colour and depth cleared once.
            const double bytes = double(s.width) * s.height * 8;
            const double floorMs = bytes / (bandwidth * 1e9) * 1e3;
            std::printf("  1080p Lights: %.1f MB of colour+depth per frame, %.3f ms at %.2f GB/s; the CPU backend is %.1fx that\n",
                        bytes / 1e6, floorMs, bandwidth, mc / floorMs);
        }
    }
    json += "\n  ],\n";
    // The Vulkan backend's first frame (device made, shaders and pipelines created, drawn,
    // presented): with an empty shader cache, then with the cache the first run left.
    const std::string cache = "/tmp/d3d9emu-bench-cache-" + std::to_string(getpid());
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    double firstFrame[2];
    const Scene lights = lightsScene(640, 480);
    for (int run = 0; run < 2; ++run) {
        const auto t0 = Clock::now();
        auto r = makeOurs(lights, "vulkan");
        r->frame(0);
        firstFrame[run] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }
    std::filesystem::remove_all(cache);
    std::printf("Vulkan first frame of the Lights scene (device creation included): cold shader cache %.1f ms, "
                "warm %.1f ms\n", firstFrame[0], firstFrame[1]);
    json += "  \"vulkan_first_frame_ms\": {\"cold_cache\": " + std::to_string(firstFrame[0]) +
            ", \"warm_cache\": " + std::to_string(firstFrame[1]) + "}\n}\n";
    std::ofstream(out) << json;
    std::printf("wrote %s\n", out.c_str());
    std::fflush(stdout);
    // The chart beside the results, by bench/chart.py (Debian's python3-matplotlib).
    std::string chart = out;
    const size_t dot = chart.rfind(".json");
    chart = (dot == std::string::npos ? chart : chart.substr(0, dot)) + ".png";
    const std::string draw = "/usr/bin/python3 " BENCH_SOURCE_DIR "/chart.py '" + out + "' '" + chart + "'";
    if (std::system(draw.c_str()) != 0) std::printf("no chart: %s failed\n", draw.c_str());
    return 0;
}
