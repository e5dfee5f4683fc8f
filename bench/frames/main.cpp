// bench_frames: each scene on our CPU backend and on GL-on-llvmpipe (OSMesa), in
// alternating rounds, medians and the ratio printed and written to JSON; the images of
// both compared; this machine's write bandwidth and the floor it sets for a 1080p frame.
//
//   bench_frames [--rounds N] [--frames N] [--out results.json] [--filter TEXT] [--images DIR]
#include "frames/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using namespace bench;
using Clock = std::chrono::steady_clock;

namespace {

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
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--rounds") rounds = std::atoi(argv[i + 1]);
        else if (a == "--frames") frames = std::atoi(argv[i + 1]);
        else if (a == "--out") out = argv[i + 1];
        else if (a == "--filter") filter = argv[i + 1];
        else if (a == "--images") images = argv[i + 1];
    }
    setenv("D3D9EMU_HEADLESS", "1", 1);
    const std::vector<Scene> scenes = {lightsScene(640, 480), lightsScene(1920, 1080), manyLightsScene(), fillScene(),
                                       drawCallScene(), keyChangeScene()};
    const double bandwidth = writeBandwidth();
    std::printf("write bandwidth: %.2f GB/s (median of 7 memsets of 256 MiB)\n", bandwidth);
    std::printf("%-28s %12s %12s %8s %10s %8s\n", "scene", "ours ms", "GL ms", "GL/ours", "max diff", "% >2");
    std::string json = "{\n  \"write_bandwidth_gb_s\": " + std::to_string(bandwidth) + ",\n  \"scenes\": [\n";
    bool firstScene = true;
    for (const Scene &s : scenes) {
        if (s.name.find(filter) == std::string::npos) continue;
        if (s.kind == Kind::KeyChanges) {
            // Frame-time stability: every frame timed once, from a fresh device, so that each
            // new key costs what it costs the first time.
            auto fresh = makeD3D9Renderer(s);
            const std::vector<double> t = timeFrames(*fresh, 0, 400);
            const double med = median(t);
            // Frame 0 also pays for the device's first frame (pages of the targets, the
            // workers starting); the keys that follow appear at frames 50, 100, ...
            const size_t worst = size_t(std::max_element(t.begin() + 1, t.end()) - t.begin());
            std::printf("%-28s %12.3f %12s  first frame %.3f ms; worst later frame %zu: %.3f ms = %.2fx the median\n",
                        s.name.c_str(), med, "-", t[0], worst, t[worst], t[worst] / med);
            char line[512];
            std::snprintf(line, sizeof line,
                          "%s    {\"scene\": \"%s\", \"ours_median_ms\": %.4f, \"first_frame_ms\": %.4f, "
                          "\"ours_worst_ms\": %.4f, \"worst_frame\": %zu, \"worst_over_median\": %.3f}",
                          firstScene ? "" : ",\n", s.name.c_str(), med, t[0], t[worst], worst, t[worst] / med);
            json += line;
            firstScene = false;
            continue;
        }
        auto ours = makeD3D9Renderer(s);
        auto gl = makeGlRenderer(s);
        timeFrames(*ours, 0, 3); // warm up: caches, routines, pages
        timeFrames(*gl, 0, 3);
        std::vector<double> tOurs, tGl;
        for (int r = 0; r < rounds; ++r) { // alternate, so both see the same machine
            const std::vector<double> a = timeFrames(*ours, r * frames, frames);
            const std::vector<double> b = timeFrames(*gl, r * frames, frames);
            tOurs.insert(tOurs.end(), a.begin(), a.end());
            tGl.insert(tGl.end(), b.begin(), b.end());
        }
        ours->frame(7);
        gl->frame(7);
        const std::vector<uint32_t> po = ours->pixels(), pg = gl->pixels();
        const Agreement g = compare(po, pg);
        if (!images.empty()) {
            writePpm(po, s.width, s.height, images + "/" + s.name + "_ours.ppm");
            writePpm(pg, s.width, s.height, images + "/" + s.name + "_gl.ppm");
        }
        const double mo = median(tOurs), mg = median(tGl);
        std::printf("%-28s %12.3f %12.3f %8.2f %10d %8.3f\n", s.name.c_str(), mo, mg, mg / mo, g.maxDiff, g.percentOver2);
        char line[512];
        std::snprintf(line, sizeof line,
                      "%s    {\"scene\": \"%s\", \"width\": %d, \"height\": %d, \"ours_ms\": %.4f, \"gl_ms\": %.4f, "
                      "\"ratio_gl_over_ours\": %.3f, \"image_max_diff\": %d, \"image_percent_over_2\": %.3f}",
                      firstScene ? "" : ",\n", s.name.c_str(), s.width, s.height, mo, mg, mg / mo, g.maxDiff,
                      g.percentOver2);
        json += line;
        firstScene = false;
        if (s.name == "lights_1920x1080") {
            // The least a frame must write: colour and depth cleared once.
            const double bytes = double(s.width) * s.height * 8;
            const double floorMs = bytes / (bandwidth * 1e9) * 1e3;
            std::printf("  1080p Lights: %.1f MB of colour+depth per frame, %.3f ms at %.2f GB/s; ours is %.1fx that\n",
                        bytes / 1e6, floorMs, bandwidth, mo / floorMs);
        }
    }
    json += "\n  ]\n}\n";
    std::ofstream(out) << json;
    std::printf("wrote %s\n", out.c_str());
    return 0;
}
