// Rasterizer: turns screen-space triangles, lines and points into pixels, following
// D3D9's rules: pixel centres at integer coordinates, the top-left fill convention on
// 8-bit sub-pixel fixed-point edges (so a shared edge is drawn exactly once),
// perspective-correct colours, flat shading from the first vertex.
//
// Triangles are binned into 64x64 tiles and the tiles are shaded in parallel; within a
// tile triangles keep their submission order, so the picture is the same bits for any
// number of threads.
#pragma once

#include "backends/backend.h"
#include "backends/cpu/cpu_resources.h"
#include "backends/cpu/pixel_span.h"
#include "backends/cpu/texture_stages.h"
#include "backends/cpu/triangle.h"
#include "backends/cpu/vertex_processor.h"
#include "util/thread_pool.h"

#include <cstdint>
#include <vector>

namespace d3d9emu::backend::cpu {

// A vertex after the viewport transform: x and y in pixels, z in [MinZ, MaxZ], 1/w.
// Laid out as ClipVertex, for the same reasons.
struct alignas(64) ScreenVertex {
    float x, y, z, rhw;
    float color[8]; // diffuse RGBA, specular RGBA
    union { // one or the other, as in ClipVertex
        float surface[kSurfaceFloats]; // per-pixel lighting's inputs
        float tex[kMaxTextureStages][4]; // texture coordinates by stage
    };
};

constexpr int kSubpixelBits = 8;

class Rasterizer {
public:
    explicit Rasterizer(ThreadPool &pool) : pool_(pool) {}

    // Starts a draw into these targets. Returns false if nothing can be drawn (empty clip).
    // With `perPixel`, filled triangles (not flat ones) are lit at every pixel by that
    // routine from their interpolated surfaces, instead of taking the vertex colours.
    // With `staged`, every pixel runs that draw's texture stages and alpha test.
    bool begin(const OutputState &output, CpuSurface *renderTarget, CpuSurface *depthStencil, uint64_t *occlusion,
               const VertexRoutine *perPixel = nullptr, const FfpConstants *constants = nullptr,
               const DrawCall *staged = nullptr);
    // Triangles may be set up by several threads at once, each into a part of its own:
    // the draw's triangles cut in submission order, part 0 first. A tile draws part 0's
    // triangles, then part 1's, ..., so the picture is the same bits as from one part.
    void setParts(unsigned count);
    // Room for this many triangles in a part, so that a frame that sets up more than any
    // before does not grow the list while drawing (a copy, and fresh pages to fault in:
    // 10 ms in the key-change scene's 40th frame).
    void reserve(unsigned part, size_t triangles) { parts_[part].triangles.reserve(triangles); }
    // Queues a triangle; `flat` means every pixel takes v0's colours. Culling happens here.
    void addTriangle(const ScreenVertex &v0, const ScreenVertex &v1, const ScreenVertex &v2, bool flat,
                     unsigned part = 0);
    void addLine(const ScreenVertex &v0, const ScreenVertex &v1);
    // A square of `size` pixels (negative: the output's POINTSIZE, clamped); with `sprite`,
    // the texture coordinates run across it from (0, 0) to (1, 1).
    void addPoint(const ScreenVertex &v, float size = -1.0f, bool sprite = false);
    // Draws everything queued since begin().
    void end();

    // Whether the triangle (clockwise on screen is front-facing) survives this cull mode.
    static bool passesCull(D3DCULL cull, int64_t doubleArea);

    using Triangle = cpu::Triangle;
    struct Surface {
        double s[3][kSurfaceFloats]; // the vertices' surfaces times rhw
    };
    struct Coords {
        double t[3][kMaxTextureStages][4]; // the vertices' texture coordinates times rhw
    };

private:
    struct Part {
        std::vector<Triangle> triangles;
        std::vector<Surface> surfaces;
        std::vector<Coords> coords;
        std::vector<std::vector<uint32_t>> bins; // per tile: indices into triangles
        std::vector<unsigned> busyTiles;         // tiles with triangles, in the order each got its first
        uint64_t boundsArea = 0;                 // the triangles' bounding boxes' pixels, summed
    };

    void rasterizeTile(unsigned tile);
    void shadeTriangleInTile(const Part &part, const Triangle &t, int x0, int y0, int x1, int y1, uint64_t &samples);
    void shadePixel(int x, int y, double z, const double *color, uint64_t &samples, bool ccw = false);
    void shadeLitTriangle(const Surface &surface, const Triangle &t, int x0, int y0, int x1, int y1,
                          uint64_t &samples);
    void shadeStagedTriangle(const Coords *coords, const Triangle &t, int x0, int y0, int x1, int y1,
                             uint64_t &samples);
    // Runs the stages over a batch of pixels of row y and writes those passing the alpha test.
    void finishStaged(PixelBatch &batch, const int *x, int y, const double *z, uint64_t &samples);
    // A line's or point's pixel through the stages (level of detail 0).
    void shadeStagedPixel(int x, int y, double z, double rhw, const double *color, const float tex[][4],
                          uint64_t &samples);

    ThreadPool &pool_;
    OutputState out_;
    CpuSurface *rt_ = nullptr;
    CpuSurface *ds_ = nullptr;
    uint64_t *occlusion_ = nullptr;
    OutputMerge merge_; // blend and write mask, for shadeSpan() and shadePixel() alike
    int clipLeft_ = 0, clipTop_ = 0, clipRight_ = 0, clipBottom_ = 0; // [left, right) x [top, bottom)
    int tilesX_ = 0, tilesY_ = 0;
    const VertexRoutine *perPixel_ = nullptr;
    const FfpConstants *constants_ = nullptr;
    const DrawCall *staged_ = nullptr;
    // What a staged draw's pixels read, worked out in begin(): each sampled stage's texture
    // size, whether its sampling reads the level of detail and how many of its coordinates
    // it reads (u and v of a plain 2D texture, else all four); whether anything reads the
    // specular colour (added at the end, vertex fog's alpha, a stage's argument).
    struct StagedReads {
        float sizes[kMaxTextureStages][3];
        bool lod[kMaxTextureStages];
        int coords[kMaxTextureStages];
        bool specular;
    };
    StagedReads reads_{};
    std::vector<Part> parts_;
    unsigned partCount_ = 1;
    std::vector<unsigned> busyTiles_; // every part's, each tile once
    std::vector<uint8_t> tileListed_;
    static constexpr uint64_t kPixelsForWorkers = 8192;
    int colorChannels_ = 8; // of Triangle::attr, set up for this draw
    std::vector<uint64_t> tileSamples_;
    struct Line { ScreenVertex v0, v1; };
    std::vector<Line> lines_;
    struct Point {
        ScreenVertex v;
        float size;
        bool sprite;
    };
    std::vector<Point> points_;
};

} // namespace d3d9emu::backend::cpu
