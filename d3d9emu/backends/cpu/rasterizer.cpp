#include "backends/cpu/rasterizer.h"
#include "backends/cpu/pixel_span.h"

#include <algorithm>
#include <cmath>

namespace d3d9emu::backend::cpu {

namespace {

inline int32_t toFixed(float v) { return int32_t(std::lround(v * float(1 << kSubpixelBits))); }

// Floor division by 2^kSubpixelBits of a fixed-point value, rounding up or down.
inline int32_t ceilPixel(int64_t f) { return int32_t((f + (1 << kSubpixelBits) - 1) >> kSubpixelBits); }
inline int32_t floorPixel(int64_t f) { return int32_t(f >> kSubpixelBits); }

// Calls pixel(x, y, e) for each pixel of [x0, x1] x [y0, y1] inside the triangle, with the
// pixel's edge values (an edge value of 0 counts on top and left edges only), and
// endRow(y) after each row. Always inlined: as a call, the blended fill path ran 20%
// slower (bench_micro FillBlended, 26.6 -> 32.4 ms).
template <class Pixel, class EndRow>
[[gnu::always_inline]] inline void forEachCoveredPixel(const Rasterizer::Triangle &t, int x0, int y0, int x1,
                                                       int y1, Pixel pixel, EndRow endRow)
{
    for (int y = y0; y <= y1; ++y) {
        double e[3];
        for (int k = 0; k < 3; ++k) e[k] = double(t.a[k] * x0 + t.b[k] * y + t.c[k]);
        for (int x = x0; x <= x1; ++x, e[0] += double(t.a[0]), e[1] += double(t.a[1]), e[2] += double(t.a[2])) {
            if (e[0] + double(t.bias[0]) < 0 || e[1] + double(t.bias[1]) < 0 || e[2] + double(t.bias[2]) < 0) continue;
            pixel(x, y, e);
        }
        endRow(y);
    }
}

} // namespace

bool Rasterizer::passesCull(D3DCULL cull, int64_t doubleArea)
{
    if (doubleArea == 0) return false; // degenerate: covers no pixel centre
    if (cull == D3DCULL_CCW) return doubleArea > 0;
    if (cull == D3DCULL_CW) return doubleArea < 0;
    return true;
}

bool Rasterizer::begin(const OutputState &output, CpuSurface *renderTarget, CpuSurface *depthStencil,
                       uint64_t *occlusion, const VertexRoutine *perPixel, const FfpConstants *constants)
{
    out_ = output;
    perPixel_ = perPixel;
    constants_ = constants;
    rt_ = renderTarget;
    ds_ = depthStencil;
    occlusion_ = occlusion;
    const SurfaceDesc &d = rt_->desc();
    merge_ = OutputMerge{};
    merge_.alpha = d.format == D3DFMT_A8R8G8B8;
    merge_.specular = output.specularEnable;
    merge_.blend = output.blendEnable;
    merge_.srcBlend = output.srcBlend;
    merge_.destBlend = output.destBlend;
    merge_.blendOp = output.blendOp;
    const Rgba constant = unpack(output.blendFactor, true);
    merge_.constant[0] = constant.r, merge_.constant[1] = constant.g, merge_.constant[2] = constant.b,
    merge_.constant[3] = constant.a;
    const DWORD mask = output.colorWriteMask;
    if (!(mask & D3DCOLORWRITEENABLE_RED)) merge_.keep |= 0x00FF0000u;
    if (!(mask & D3DCOLORWRITEENABLE_GREEN)) merge_.keep |= 0x0000FF00u;
    if (!(mask & D3DCOLORWRITEENABLE_BLUE)) merge_.keep |= 0x000000FFu;
    if (!(mask & D3DCOLORWRITEENABLE_ALPHA) && merge_.alpha) merge_.keep |= 0xFF000000u;
    clipLeft_ = int(output.viewport.X);
    clipTop_ = int(output.viewport.Y);
    clipRight_ = int(std::min<uint64_t>(uint64_t(output.viewport.X) + output.viewport.Width, d.width));
    clipBottom_ = int(std::min<uint64_t>(uint64_t(output.viewport.Y) + output.viewport.Height, d.height));
    if (output.scissorEnable) {
        clipLeft_ = std::max(clipLeft_, int(output.scissor.left));
        clipTop_ = std::max(clipTop_, int(output.scissor.top));
        clipRight_ = std::min(clipRight_, int(output.scissor.right));
        clipBottom_ = std::min(clipBottom_, int(output.scissor.bottom));
    }
    if (ds_) {
        clipRight_ = std::min(clipRight_, int(ds_->desc().width));
        clipBottom_ = std::min(clipBottom_, int(ds_->desc().height));
    }
    triangles_.clear();
    surfaces_.clear();
    lines_.clear();
    points_.clear();
    tilesX_ = int((d.width + kTileSize - 1) / kTileSize);
    tilesY_ = int((d.height + kTileSize - 1) / kTileSize);
    bins_.resize(size_t(tilesX_) * tilesY_);
    return clipLeft_ < clipRight_ && clipTop_ < clipBottom_;
}

void Rasterizer::addTriangle(const ScreenVertex &v0, const ScreenVertex &v1, const ScreenVertex &v2, bool flat)
{
    int64_t x[3] = {toFixed(v0.x), toFixed(v1.x), toFixed(v2.x)};
    int64_t y[3] = {toFixed(v0.y), toFixed(v1.y), toFixed(v2.y)};
    // Twice the signed area; positive for clockwise on screen (y grows downwards).
    int64_t area = (x[2] - x[1]) * (y[0] - y[1]) - (y[2] - y[1]) * (x[0] - x[1]);
    if (!passesCull(out_.cull, area)) return;

    const ScreenVertex *v[3] = {&v0, &v1, &v2};
    if (area < 0) { // make it clockwise; v0 stays first, so flat shading keeps its colour
        std::swap(v[1], v[2]);
        std::swap(x[1], x[2]);
        std::swap(y[1], y[2]);
        area = -area;
    }

    Triangle t;
    t.minX = std::max<int32_t>(clipLeft_, ceilPixel(std::min({x[0], x[1], x[2]})));
    t.maxX = std::min<int32_t>(clipRight_ - 1, floorPixel(std::max({x[0], x[1], x[2]})));
    t.minY = std::max<int32_t>(clipTop_, ceilPixel(std::min({y[0], y[1], y[2]})));
    t.maxY = std::min<int32_t>(clipBottom_ - 1, floorPixel(std::max({y[0], y[1], y[2]})));
    if (t.minX > t.maxX || t.minY > t.maxY) return;

    for (int k = 0; k < 3; ++k) {
        // Edge k runs from vertex k+1 to k+2; E is zero on it and `area` at vertex k.
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const int64_t dx = x[j] - x[i], dy = y[j] - y[i];
        t.a[k] = -dy * (1 << kSubpixelBits);
        t.b[k] = dx * (1 << kSubpixelBits);
        t.c[k] = dy * x[i] - dx * y[i];
        const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
        t.bias[k] = topLeft ? 0 : -1;
    }
    t.invArea = 1.0 / double(area);
    t.flat = flat;
    for (int k = 0; k < 3; ++k) {
        t.z[k] = v[k]->z;
        t.rhw[k] = v[k]->rhw;
        const ScreenVertex &src = flat ? v0 : *v[k];
        for (int ch = 0; ch < 8; ++ch)
            t.attr[k][ch] = flat ? double(src.color[ch]) : double(src.color[ch]) * double(v[k]->rhw);
    }
    if (perPixel_ && !flat) {
        Surface s;
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < kSurfaceFloats; ++i) s.s[k][i] = double(v[k]->surface[i]) * double(v[k]->rhw);
        t.surface = int32_t(surfaces_.size());
        surfaces_.push_back(s);
    }
    const uint32_t index = uint32_t(triangles_.size());
    triangles_.push_back(t);
    for (int ty = t.minY / kTileSize; ty <= t.maxY / kTileSize; ++ty)
        for (int tx = t.minX / kTileSize; tx <= t.maxX / kTileSize; ++tx) bins_[size_t(ty) * tilesX_ + tx].push_back(index);
}

void Rasterizer::addLine(const ScreenVertex &v0, const ScreenVertex &v1) { lines_.push_back({v0, v1}); }

void Rasterizer::addPoint(const ScreenVertex &v) { points_.push_back(v); }

void Rasterizer::shadePixel(int x, int y, double z, const double *color, uint64_t &samples)
{
    if (ds_ && out_.zEnable) {
        uint32_t &stored = ds_->pixels32()[size_t(y) * ds_->desc().width + x];
        const uint32_t max = ds_->depthMax();
        const uint32_t q = quantizeDepth(z, max);
        if (!depthPasses(out_.zFunc, q, stored & max)) return;
        if (out_.zWriteEnable) stored = (stored & ~max) | q;
    }
    ++samples;

    uint32_t *pixel = reinterpret_cast<uint32_t *>(rt_->row(UINT(y))) + x;
    *pixel = mergePixel(*pixel, color, merge_);
}

// Per-pixel lighting: the surface interpolated perspective-correctly at each covered
// pixel (the normal renormalised, as interpolation shortens it), gathered into batches,
// lit by the draw's vertex routine, then written as any pixel is.
void Rasterizer::shadeLitTriangle(const Triangle &t, int x0, int y0, int x1, int y1, uint64_t &samples)
{
    const Surface &surface = surfaces_[size_t(t.surface)];
    VertexBatch batch;
    ClipVertex lit[kVertexBatch];
    int px[kVertexBatch];
    double pz[kVertexBatch];
    batch.count = 0;
    auto flush = [&](int y) {
        if (batch.count == 0) return;
        lightBatch(*perPixel_, *constants_, batch, lit);
        for (unsigned i = 0; i < batch.count; ++i) {
            double color[8];
            for (int ch = 0; ch < 8; ++ch) color[ch] = lit[i].color[ch];
            shadePixel(px[i], y, pz[i], color, samples);
        }
        batch.count = 0;
    };
    auto litPixel = [&](int x, int y, const double e[3]) {
        const double l0 = e[0] * t.invArea, l1 = e[1] * t.invArea, l2 = (1.0 - l0) - l1;
        const double w = l0 * t.rhw[0] + l1 * t.rhw[1] + l2 * t.rhw[2];
        const double inv = w != 0.0 ? 1.0 / w : 0.0;
        float s[kSurfaceFloats];
        for (int i = 0; i < kSurfaceFloats; ++i)
            s[i] = float((l0 * surface.s[0][i] + l1 * surface.s[1][i] + l2 * surface.s[2][i]) * inv);
        const float n2 = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
        const float invN = n2 > 0.0f ? 1.0f / std::sqrt(n2) : 0.0f;
        const unsigned i = batch.count++;
        batch.px[i] = s[0], batch.py[i] = s[1], batch.pz[i] = s[2];
        batch.nx[i] = s[3] * invN, batch.ny[i] = s[4] * invN, batch.nz[i] = s[5] * invN;
        for (int ch = 0; ch < 4; ++ch) {
            batch.diffuse[ch][i] = s[6 + ch];
            batch.specular[ch][i] = s[10 + ch];
        }
        px[i] = x;
        pz[i] = interpolateDepth(e, t.invArea, t.z);
        if (batch.count == kVertexBatch) flush(y);
    };
    forEachCoveredPixel(t, x0, y0, x1, y1, litPixel, flush);
}

void Rasterizer::shadeTriangleInTile(const Triangle &t, int x0, int y0, int x1, int y1, uint64_t &samples)
{
    if (t.surface >= 0) {
        shadeLitTriangle(t, x0, y0, x1, y1, samples);
        return;
    }
    if (!t.flat) {
        SpanJob job;
        job.count = x1 - x0 + 1;
        for (int k = 0; k < 3; ++k) {
            job.step[k] = double(t.a[k]);
            job.bias[k] = double(t.bias[k]);
        }
        job.invArea = t.invArea;
        std::copy(t.z, t.z + 3, job.z);
        std::copy(t.rhw, t.rhw + 3, job.rhw);
        std::copy(&t.attr[0][0], &t.attr[0][0] + 24, &job.attr[0][0]);
        const bool depth = ds_ && out_.zEnable;
        job.depthMax = depth ? ds_->depthMax() : 0;
        job.depthFunc = out_.zFunc;
        job.depthWrite = out_.zWriteEnable;
        job.merge = merge_;
        for (int y = y0; y <= y1; ++y) {
            for (int k = 0; k < 3; ++k) job.e[k] = double(t.a[k] * x0 + t.b[k] * y + t.c[k]);
            job.color = reinterpret_cast<uint32_t *>(rt_->row(UINT(y))) + x0;
            job.depth = depth ? ds_->pixels32() + size_t(y) * ds_->desc().width + x0 : nullptr;
            samples += shadeSpan(job);
        }
        return;
    }
    double color[8];
    if (t.flat) std::copy(t.attr[0], t.attr[0] + 8, color);
    forEachCoveredPixel(
        t, x0, y0, x1, y1,
        [&](int x, int y, const double e[3]) {
            double z;
            if (t.flat) z = interpolateDepth(e, t.invArea, t.z); // colours stay v0's
            else interpolate(e, t.invArea, t.z, t.rhw, t.attr, z, color);
            shadePixel(x, y, z, color, samples);
        },
        [](int) {});
}

void Rasterizer::rasterizeTile(unsigned tile)
{
    const int tx = int(tile) % tilesX_, ty = int(tile) / tilesX_;
    const int tileX0 = tx * kTileSize, tileY0 = ty * kTileSize;
    uint64_t samples = 0;
    for (uint32_t index : bins_[tile]) {
        const Triangle &t = triangles_[index];
        const int x0 = std::max(t.minX, tileX0), x1 = std::min(t.maxX, tileX0 + kTileSize - 1);
        const int y0 = std::max(t.minY, tileY0), y1 = std::min(t.maxY, tileY0 + kTileSize - 1);
        shadeTriangleInTile(t, x0, y0, x1, y1, samples);
    }
    tileSamples_[tile] = samples;
    bins_[tile].clear();
}

void Rasterizer::end()
{
    uint64_t samples = 0;
    if (!triangles_.empty()) {
        busyTiles_.clear();
        for (unsigned i = 0; i < bins_.size(); ++i)
            if (!bins_[i].empty()) busyTiles_.push_back(i);
        tileSamples_.assign(bins_.size(), 0);
        pool_.forEach(unsigned(busyTiles_.size()), [this](unsigned i) { rasterizeTile(busyTiles_[i]); });
        for (uint64_t s : tileSamples_) samples += s;
        triangles_.clear();
    }

    // Lines: one pixel per column (x-major) or row (y-major) whose centre the segment
    // crosses, from the start inclusive; the last pixel too with D3DRS_LASTPIXEL.
    for (const Line &line : lines_) {
        const ScreenVertex &a = line.v0, &b = line.v1;
        const float dx = b.x - a.x, dy = b.y - a.y;
        const bool xMajor = std::fabs(dx) >= std::fabs(dy);
        const float major0 = xMajor ? a.x : a.y, major1 = xMajor ? b.x : b.y;
        const float length = major1 - major0;
        if (length == 0.0f || !std::isfinite(length)) continue;
        const float step = length > 0 ? 1.0f : -1.0f;
        // First pixel centre at or after the start along the direction of travel.
        float first = length > 0 ? std::ceil(major0 - 0.5f) : std::floor(major0 + 0.5f);
        float last = length > 0 ? std::ceil(major1 - 0.5f) - 1 : std::floor(major1 + 0.5f) + 1;
        if (out_.lastPixel) last += step;
        const float count = (last - first) * step;
        if (!(count >= 0) || count > 65536) continue;
        for (float m = first;; m += step) {
            const float t = (m - major0) / length;
            const float minor = xMajor ? a.y + dy * t : a.x + dx * t;
            const int px = int(xMajor ? m : std::floor(minor + 0.5f));
            const int py = int(xMajor ? std::floor(minor + 0.5f) : m);
            if (px >= clipLeft_ && px < clipRight_ && py >= clipTop_ && py < clipBottom_) {
                const double r = a.rhw + (b.rhw - a.rhw) * double(t);
                const double inv = r != 0.0 ? 1.0 / r : 0.0;
                double color[8];
                for (int ch = 0; ch < 8; ++ch)
                    color[ch] = (a.color[ch] * double(a.rhw) +
                                 (b.color[ch] * double(b.rhw) - a.color[ch] * double(a.rhw)) * double(t)) * inv;
                shadePixel(px, py, a.z + (b.z - a.z) * double(t), color, samples);
            }
            if (m == last) break;
        }
    }
    lines_.clear();

    // Points: a screen-aligned square of POINTSIZE pixels under the same fill convention.
    for (const ScreenVertex &p : points_) {
        const float half = out_.pointSize * 0.5f;
        const int x0 = std::max(clipLeft_, int(std::ceil(p.x - half))), x1 = std::min(clipRight_, int(std::ceil(p.x + half)));
        const int y0 = std::max(clipTop_, int(std::ceil(p.y - half))), y1 = std::min(clipBottom_, int(std::ceil(p.y + half)));
        double color[8];
        std::copy(p.color, p.color + 8, color);
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) shadePixel(x, y, p.z, color, samples);
    }
    points_.clear();

    if (occlusion_) *occlusion_ += samples;
}

} // namespace d3d9emu::backend::cpu
