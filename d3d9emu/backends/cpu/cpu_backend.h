// The CPU software renderer: vertex routine per FfpKey -> clip -> setup -> tiled,
// multi-threaded rasterisation -> depth test and blending -> surface memory.
// Work happens inside draw(), so wait() has nothing to wait for.
#pragma once

#include "backends/backend.h"
#include "backends/cpu/clipper.h"
#include "backends/cpu/rasterizer.h"
#include "backends/cpu/vertex_processor.h"
#include "util/thread_pool.h"

#include <vector>

namespace d3d9emu::backend::cpu {

class CpuBackend final : public Backend {
public:
    // perPixelLighting: D3D9EMU_LIGHTING=per-pixel, an extension beyond D3D9 (see README).
    CpuBackend(unsigned threads, bool perPixelLighting);

    const char *name() const override { return "cpu"; }
    std::unique_ptr<Buffer> createBuffer(uint32_t size) override;
    std::unique_ptr<Surface> createSurface(const SurfaceDesc &desc) override;
    std::unique_ptr<Texture> createTexture(const TextureDesc &desc) override;
    void clear(const ClearCall &call) override;
    void draw(const DrawCall &call) override;
    void copy(Surface &src, const RECT *srcRect, Surface &dst, const RECT *dstRect, CopyFilter filter) override;
    void copyToTexture(Surface &src, Texture &dst, unsigned image, unsigned level) override;
    void wait() override {}
    Statistics statistics() const override;

private:
    bool toScreen(const ClipVertex &v, ScreenVertex &out) const;
    bool pretransformedToScreen(const ClipVertex &v, ScreenVertex &out) const;
    // Outcodes and screen vertices of processed_ (see screen_).
    void projectVertices(const DrawCall &call);
    // Triangle i of the draw's triangle list, strip or fan (ix: its vertex numbers), set
    // up into rasteriser part `part`. Threads may set up different parts at once.
    void triangleOf(const DrawCall &call, const uint32_t *ix, uint32_t i, unsigned part);
    void triangle(const DrawCall &call, uint32_t i0, uint32_t i1, uint32_t i2, unsigned part);
    void line(const DrawCall &call, uint32_t i0, uint32_t i1);
    void point(const DrawCall &call, uint32_t i0);
    void sizePoints(const DrawCall &call, const uint8_t *vertices);
    // draw() of a run of the draw's primitives, through every step.
    void drawPrimitives(const DrawCall &call);
    // Projects a clipped polygon and hands it on to emitPolygon.
    void emitClipped(const DrawCall &call, const ClipVertex *polygon, unsigned count, bool flat, unsigned part = 0);
    // A convex screen-space polygon as a fan of triangles, or, in wireframe and point
    // fill, the outline or corners of the triangles that survive culling.
    void emitPolygon(const DrawCall &call, const ScreenVertex *screen, unsigned count, bool flat, unsigned part = 0);

    static constexpr uint32_t kTrianglesForWorkers = 2048;
    // A longer non-indexed draw is drawn this many primitives at a time (even: a strip's
    // windings stay), so that its working set stays bounded: about 460 bytes a vertex.
    static constexpr uint32_t kPrimitivesPerChunk = 16384;
    static constexpr uint32_t kParallelIndices = 65536; // below, one thread copies them sooner
    const bool perPixelLighting_;
    ThreadPool pool_;
    VertexProcessor vertices_;
    Clipper clipper_;
    Rasterizer rasterizer_;
    std::vector<ClipVertex> processed_;
    // Per processed vertex, worked out once per draw: its outcode (kNotFinite when its
    // position is not finite), and its screen vertex when it needs no clipping.
    std::vector<uint16_t> outcodes_;
    std::vector<ScreenVertex> screen_;
    std::vector<float> pointSizes_; // a point list's, by processed_ vertex
    std::vector<uint32_t> indices_;
    D3DVIEWPORT9 viewport_{};
    bool texCoords_ = false; // the draw's vertices carry texture coordinates to the pixels
    bool surfaces_ = false;  // ... and per-pixel lighting's surfaces
    Statistics stats_;
};

} // namespace d3d9emu::backend::cpu
