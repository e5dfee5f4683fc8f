// d3d9emu_conformance: renders every scene on every backend asked for, compares each
// frame with the reference, and writes results.json and results.md. Exits 1 when a
// backend is outside a scene's tolerance (the scene's note says why if it may be).
//
//   d3d9emu_conformance --scenes DIR --out DIR [--backends cpu] [--variants cpu/per-pixel] [--filter TEXT]
//                       [--skip A,B] [--time]
//                       [--images]   (every scene's expected and actual image as PNG, under DIR/images)
//                       [--progress] (a line "done SCENE FAILURES" on stdout as each scene ends, for conformance/run)
#include "reference/reference.h"
#include "runner/render_d3d9.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace conformance;

namespace {

struct Comparison {
    int maxError = 0;       // largest channel difference on pixels both cover, 1/255
    double meanError = 0;   // mean channel difference on pixels both cover
    size_t beyond = 0;      // pixels both cover with a channel beyond the tolerance
    size_t coverage = 0;    // pixels covered by one and not the other
    size_t covered = 0;     // pixels the reference covers
};

int channelDiff(uint32_t a, uint32_t b, int shift) { return std::abs(int((a >> shift) & 0xFF) - int((b >> shift) & 0xFF)); }

int pixelDiff(uint32_t a, uint32_t b)
{
    return std::max({channelDiff(a, b, 16), channelDiff(a, b, 8), channelDiff(a, b, 0)});
}

double meanChannelDiff(uint32_t a, uint32_t b)
{
    return (channelDiff(a, b, 16) + channelDiff(a, b, 8) + channelDiff(a, b, 0)) / 3.0;
}

// The Windows probes an image misses (a pixel off Windows' colour by more than the probe's
// tolerance in a channel; alpha is not read, as Wine's tests do not), into a result row with
// the case's source; the count is returned.
int recordProbes(const Scene &scene, const Image &image, json &r)
{
    json misses = json::array();
    for (const Probe &p : scene.probes) {
        const uint32_t got = image.pixels[size_t(p.y) * image.width + p.x] & (scene.probeAlpha ? 0xFFFFFFFF : 0xFFFFFF);
        const int alphaDiff = scene.probeAlpha ? channelDiff(got, p.color, 24) : 0;
        if (std::max(pixelDiff(got, p.color), alphaDiff) <= p.tolerance) continue;
        char text[96];
        std::snprintf(text, sizeof text, scene.probeAlpha ? "(%d, %d): 0x%08x, Windows 0x%08x" : "(%d, %d): 0x%06x, Windows 0x%06x",
                      p.x, p.y, got, p.color);
        misses.push_back(text);
    }
    r["source"] = scene.source;
    r["probes"] = scene.probes.size();
    r["probes_missed"] = misses.size();
    if (!misses.empty()) r["misses"] = misses;
    return int(misses.size());
}

Comparison compare(const Image &expected, const Image &actual, double tolerance)
{
    Comparison c;
    double sum = 0;
    size_t both = 0;
    for (size_t i = 0; i < expected.pixels.size(); ++i) {
        c.covered += expected.covered[i];
        if (expected.covered[i] != actual.covered[i]) {
            ++c.coverage;
            continue;
        }
        if (!expected.covered[i]) continue;
        ++both;
        const uint32_t e = expected.pixels[i], a = actual.pixels[i];
        const int d = pixelDiff(e, a);
        c.maxError = std::max(c.maxError, d);
        sum += meanChannelDiff(e, a);
        if (d > tolerance) ++c.beyond;
    }
    c.meanError = both ? sum / double(both) : 0;
    return c;
}

// Against an ideal image every pixel either covers counts, an uncovered one as the clear
// colour: the error of covering too much or too little is part of the approximation.
Comparison compareWithIdeal(const Image &ideal, const Image &actual)
{
    Comparison c;
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < ideal.pixels.size(); ++i) {
        if (!ideal.covered[i] && !actual.covered[i]) continue;
        sum += meanChannelDiff(ideal.pixels[i], actual.pixels[i]);
        c.maxError = std::max(c.maxError, pixelDiff(ideal.pixels[i], actual.pixels[i]));
        ++n;
    }
    c.meanError = n ? sum / double(n) : 0;
    return c;
}

// The largest change of any covered pixel from one frame to the next.
int largestFrameChange(const std::vector<Image> &frames)
{
    int largest = 0;
    for (size_t f = 1; f < frames.size(); ++f)
        for (size_t i = 0; i < frames[f].pixels.size(); ++i)
            if (frames[f].covered[i] && frames[f - 1].covered[i])
                largest = std::max(largest, pixelDiff(frames[f].pixels[i], frames[f - 1].pixels[i]));
    return largest;
}

// Writes an image as PNG, for looking at a failure.
void writePng(const Image &image, const fs::path &path)
{
    std::vector<uint8_t> rgb;
    for (uint32_t p : image.pixels) rgb.insert(rgb.end(), {uint8_t(p >> 16), uint8_t(p >> 8), uint8_t(p)});
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out || !out->open(path.string(), OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::UINT8))) {
        std::fprintf(stderr, "d3d9emu_conformance: cannot write %s\n", path.c_str());
        return;
    }
    out->write_image(OIIO::TypeDesc::UINT8, rgb.data());
    out->close();
}

std::vector<std::string> split(const std::string &s, char sep)
{
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, sep);)
        if (!item.empty()) out.push_back(item);
    return out;
}

} // namespace

int main(int argc, char **argv)
{
    std::string scenesDir, outDir = ".", filter;
    std::vector<std::string> backends = {"cpu"}, skip, variants;
    bool timing = false, images = false, progress = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
            return argv[++i];
        };
        if (a == "--scenes") scenesDir = next();
        else if (a == "--out") outDir = next();
        else if (a == "--backends") backends = split(next(), ',');
        else if (a == "--filter") filter = next();
        else if (a == "--skip") skip = split(next(), ',');
        else if (a == "--variants") variants = split(next(), ',');
        else if (a == "--time") timing = true;
        else if (a == "--images") images = true;
        else if (a == "--progress") progress = true;
        else {
            std::cerr << "usage: d3d9emu_conformance --scenes DIR --out DIR [--backends cpu] [--filter TEXT] [--time]\n";
            return 2;
        }
    }
    setenv("D3D9EMU_HEADLESS", "1", 1);
    std::vector<fs::path> files;
    for (const auto &e : fs::directory_iterator(scenesDir)) {
        const std::string name = e.path().filename().string();
        const bool skipped = std::any_of(skip.begin(), skip.end(), [&](auto &s) { return name.find(s) != name.npos; });
        if (e.path().extension() == ".json" && name.find(filter) != std::string::npos && !skipped)
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::cerr << "d3d9emu_conformance: no scenes in " << scenesDir << "\n";
        return 2;
    }

    json results = json::array();
    int failures = 0;
    for (const fs::path &file : files) {
        const int failuresBefore = failures;
        Scene scene = loadScene(file.string());
        if (!scene.d3dxShape.empty()) fillD3dxShape(scene);
        std::vector<Image> expected;
        for (size_t f = 0; f < scene.frameCount(); ++f) expected.push_back(renderReference(scene, f));
        if (!scene.probes.empty()) { // the reference against Windows, a row of its own
            json r;
            r["scene"] = scene.name;
            r["category"] = scene.category;
            r["backend"] = "reference";
            const int missed = recordProbes(scene, expected[0], r);
            r["pass"] = missed == 0;
            if (missed) {
                ++failures;
                std::fprintf(stderr, "FAIL %s on reference: %d of %zu Windows probes missed\n", scene.name.c_str(),
                             missed, scene.probes.size());
            }
            results.push_back(r);
        }
        // Variants (methods beyond D3D9, such as per-pixel lighting) are charted, not judged.
        std::vector<std::string> methods = backends;
        if (scene.category == "chart" || scene.category == "tessellation")
            methods.insert(methods.end(), variants.begin(), variants.end());
        for (const std::string &backend : methods) {
            const bool variant = std::find(backends.begin(), backends.end(), backend) == backends.end();
            std::string file = backend; // for file names: "cpu/per-pixel" -> "cpu-per-pixel"
            std::replace(file.begin(), file.end(), '/', '-');
            json r;
            r["scene"] = scene.name;
            r["category"] = scene.category;
            r["backend"] = backend;
            try {
                D3D9Renderer renderer(backend, scene);
                std::vector<Image> actual;
                Comparison worst;
                double meanSum = 0;
                for (size_t f = 0; f < scene.frameCount(); ++f) {
                    actual.push_back(renderer.render(f));
                    const Comparison c = compare(expected[f], actual.back(), scene.tolerance);
                    worst.maxError = std::max(worst.maxError, c.maxError);
                    worst.beyond = std::max(worst.beyond, c.beyond);
                    worst.coverage = std::max(worst.coverage, c.coverage);
                    worst.covered = std::max(worst.covered, c.covered);
                    meanSum += c.meanError;
                }
                worst.meanError = meanSum / double(scene.frameCount());
                if (images) {
                    fs::create_directories(fs::path(outDir) / "images");
                    writePng(expected[0], fs::path(outDir) / "images" / (scene.name + "_expected.png"));
                    writePng(actual[0], fs::path(outDir) / "images" / (scene.name + "_" + file + ".png"));
                }
                const bool later = renderer.laterDrawsUnaffected();
                const int missed = scene.probes.empty() ? 0 : recordProbes(scene, actual[0], r);
                const bool pass = variant || (worst.beyond == 0 && (!scene.exactCoverage || worst.coverage == 0) && later &&
                                              missed == 0);
                if (variant) r["variant"] = true;
                r["max_error"] = worst.maxError;
                r["mean_error"] = std::round(worst.meanError * 1000) / 1000;
                r["beyond_tolerance"] = worst.beyond;
                r["coverage_mismatch"] = worst.coverage;
                r["covered"] = worst.covered;
                r["later_draws_ok"] = later;
                r["tolerance"] = scene.tolerance;
                r["frames"] = scene.frameCount();
                if (scene.frameCount() > 1) {
                    r["frame_change_max"] = largestFrameChange(actual);
                    r["reference_frame_change_max"] = largestFrameChange(expected);
                }
                if (timing) r["ms_per_frame"] = renderer.millisecondsPerFrame(0, 5);
                if (scene.idealRadius > 0) {
                    const Image ideal = renderIdealCylinder(scene, 0);
                    if (images) writePng(ideal, fs::path(outDir) / "images" / (scene.name + "_ideal.png"));
                    const Comparison c = compareWithIdeal(ideal, actual[0]);
                    r["ideal_mean_error"] = std::round(c.meanError * 1000) / 1000;
                    r["ideal_max_error"] = c.maxError;
                }
                r["pass"] = pass;
                if (!scene.note.empty()) r["note"] = scene.note;
                if (!pass) {
                    ++failures;
                    fs::create_directories(fs::path(outDir) / "failures");
                    writePng(expected[0], fs::path(outDir) / "failures" / (scene.name + "_expected.png"));
                    writePng(actual[0], fs::path(outDir) / "failures" / (scene.name + "_" + file + ".png"));
                    std::fprintf(stderr, "FAIL %s on %s: max %d/255, %zu beyond, %zu coverage, later draws %s, %d Windows probes missed\n",
                                 scene.name.c_str(), backend.c_str(), worst.maxError, worst.beyond, worst.coverage,
                                 later ? "ok" : "WRONG", missed);
                }
            } catch (const std::exception &e) {
                r["pass"] = false;
                r["error"] = e.what();
                ++failures;
                std::fprintf(stderr, "FAIL %s on %s: %s\n", scene.name.c_str(), backend.c_str(), e.what());
            }
            results.push_back(r);
        }
        if (progress) std::printf("done %s %d\n", scene.name.c_str(), failures - failuresBefore), std::fflush(stdout);
    }

    fs::create_directories(outDir);
    std::ofstream(fs::path(outDir) / "results.json") << results.dump(1) << "\n";
    std::ofstream md(fs::path(outDir) / "results.md");
    md << "| scene | backend | max | mean | beyond | coverage | later draws | ms/frame | result |\n";
    md << "| --- | --- | ---: | ---: | ---: | ---: | --- | ---: | --- |\n";
    for (const json &r : results) {
        char ms[32] = "";
        if (r.contains("ms_per_frame")) std::snprintf(ms, sizeof ms, "%.3f", r["ms_per_frame"].get<double>());
        md << "| " << r["scene"].get<std::string>() << " | " << r["backend"].get<std::string>() << " | "
           << r.value("max_error", -1) << " | " << r.value("mean_error", -1.0) << " | " << r.value("beyond_tolerance", 0)
           << " | " << r.value("coverage_mismatch", 0) << " | " << (r.value("later_draws_ok", false) ? "ok" : "WRONG")
           << " | " << ms << " | " << (r["pass"].get<bool>() ? "pass" : "**FAIL**") << " |\n";
    }
    std::printf("d3d9emu_conformance: %zu scenes x %zu backends, %d outside tolerance\n", files.size(),
                backends.size(), failures);
    return failures ? 1 : 0;
}
