#include "backends/cpu/rasterizer.h"
#include "backends/cpu/pixel_span.h"

#include <algorithm>
#include <cmath>

namespace d3d9emu::backend::cpu {

namespace {

// Rounded to the nearest sub-pixel step, halves away from zero: std::lround's result
// without its library call (a float plus 0.5 is exact in double, so truncating rounds).
inline int32_t toFixed(float v)
{
    const double f = double(v * float(1 << kSubpixelBits));
    return int32_t(f >= 0.0 ? f + 0.5 : f - 0.5);
}

// Floor division by 2^kSubpixelBits of a fixed-point value, rounding up or down.
inline int32_t ceilPixel(int64_t f) { return int32_t((f + (1 << kSubpixelBits) - 1) >> kSubpixelBits); }
inline int32_t floorPixel(int64_t f) { return int32_t(f >> kSubpixelBits); }

// Calls pixel(x, y, e) for each pixel of [x0, x1] x [y0, y1] inside the triangle, with the
// pixel's edge values, and endRow(y) after each row. Always inlined: as a call, the
// blended fill path ran 20% slower (bench_micro FillBlended, 26.6 -> 32.4 ms).
template <class Pixel, class EndRow>
[[gnu::always_inline]] inline void forEachCoveredPixel(const Rasterizer::Triangle &t, int x0, int y0, int x1,
                                                       int y1, Pixel pixel, EndRow endRow)
{
    for (int y = y0; y <= y1; ++y) {
        int from = x0, to = x1;
        if (coveredRun(t, y, from, to)) {
            double e[3];
            for (int k = 0; k < 3; ++k) e[k] = double(t.a[k] * from + t.b[k] * y + t.c[k]);
            for (int x = from; x <= to; ++x, e[0] += double(t.a[0]), e[1] += double(t.a[1]), e[2] += double(t.a[2]))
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
                       uint64_t *occlusion, const VertexRoutine *perPixel, const FfpConstants *constants,
                       const DrawCall *staged)
{
    out_ = output;
    staged_ = staged;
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
    merge_.srcBlendAlpha = output.separateAlphaBlend ? output.srcBlendAlpha : output.srcBlend;
    merge_.destBlendAlpha = output.separateAlphaBlend ? output.destBlendAlpha : output.destBlend;
    merge_.blendOpAlpha = output.separateAlphaBlend ? output.blendOpAlpha : output.blendOp;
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
    lines_.clear();
    points_.clear();
    tilesX_ = int((d.width + kTileSize - 1) / kTileSize);
    tilesY_ = int((d.height + kTileSize - 1) / kTileSize);
    const size_t tiles = size_t(tilesX_) * tilesY_;
    tileSamples_.resize(tiles);
    tileListed_.resize(tiles);
    if (parts_.empty()) parts_.resize(1);
    for (Part &p : parts_) p.bins.resize(tiles); // end() left the parts empty
    partCount_ = 1;
    // The colour channels the pixels read: the span path reads specular only to add it, and
    // its alpha (the fog factor) not at all.
    colorChannels_ = staged_ ? 8 : (merge_.specular ? 7 : 4);
    if (staged_) {
        const FfpKey &key = staged_->key;
        reads_ = StagedReads{};
        for (unsigned s = 0; s < key.stageCount; ++s) {
            const StageKey &st = key.stages[s];
            for (int k = 0; k < 3; ++k)
                reads_.specular |= (st.colorArg[k] & D3DTA_SELECTMASK) == D3DTA_SPECULAR ||
                                   (st.alphaArg[k] & D3DTA_SELECTMASK) == D3DTA_SPECULAR;
            if (!st.sampled) continue;
            const TextureBinding &b = staged_->textures[s];
            const TextureDesc &t = b.texture->desc();
            reads_.sizes[s][0] = float(t.width), reads_.sizes[s][1] = float(t.height), reads_.sizes[s][2] = float(t.depth);
            reads_.lod[s] = readsLevelOfDetail(static_cast<const CpuTexture &>(*b.texture), b.sampler);
            reads_.coords[s] = t.kind == TextureKind::Flat && !(st.projected && st.transformCount >= 2) ? 2 : 4;
        }
        reads_.specular |= merge_.specular || (key.fog && !key.tableFog);
    }
    return clipLeft_ < clipRight_ && clipTop_ < clipBottom_;
}

void Rasterizer::setParts(unsigned count)
{
    if (parts_.size() < count) {
        const size_t first = parts_.size();
        parts_.resize(count);
        for (size_t i = first; i < count; ++i) parts_[i].bins.resize(tileSamples_.size());
    }
    partCount_ = std::max(1u, count);
}

void Rasterizer::addTriangle(const ScreenVertex &v0, const ScreenVertex &v1, const ScreenVertex &v2, bool flat,
                             unsigned partIndex)
{
    Part &part = parts_[partIndex];
    int64_t x[3] = {toFixed(v0.x), toFixed(v1.x), toFixed(v2.x)};
    int64_t y[3] = {toFixed(v0.y), toFixed(v1.y), toFixed(v2.y)};
    // Twice the signed area; positive for clockwise on screen (y grows downwards).
    int64_t area = (x[2] - x[1]) * (y[0] - y[1]) - (y[2] - y[1]) * (x[0] - x[1]);
    if (!passesCull(out_.cull, area)) return;

    const ScreenVertex *v[3] = {&v0, &v1, &v2};
    const bool ccw = area < 0;
    if (area < 0) { // make it clockwise; v0 stays first, so flat shading keeps its colour
        std::swap(v[1], v[2]);
        std::swap(x[1], x[2]);
        std::swap(y[1], y[2]);
        area = -area;
    }

    const int32_t minX = std::max<int32_t>(clipLeft_, ceilPixel(std::min({x[0], x[1], x[2]})));
    const int32_t maxX = std::min<int32_t>(clipRight_ - 1, floorPixel(std::max({x[0], x[1], x[2]})));
    const int32_t minY = std::max<int32_t>(clipTop_, ceilPixel(std::min({y[0], y[1], y[2]})));
    const int32_t maxY = std::min<int32_t>(clipBottom_ - 1, floorPixel(std::max({y[0], y[1], y[2]})));
    if (minX > maxX || minY > maxY) return;

    int64_t a[3], b[3], c[3], bias[3];
    for (int k = 0; k < 3; ++k) {
        // Edge k runs from vertex k+1 to k+2; E is zero on it and `area` at vertex k.
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const int64_t dx = x[j] - x[i], dy = y[j] - y[i];
        a[k] = -dy * (1 << kSubpixelBits);
        b[k] = dx * (1 << kSubpixelBits);
        c[k] = dy * x[i] - dx * y[i];
        const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
        bias[k] = topLeft ? 0 : -1;
    }
    // A triangle whose bounds hold a few pixel centres may cover none of them (the
    // many-lights scene's sphere has 200,000 triangles of under a pixel each): the
    // coverage test of those few now saves setting it up, binning and shading it.
    if (int64_t(maxX - minX + 1) * (maxY - minY + 1) <= 4) {
        bool covers = false;
        for (int py = minY; py <= maxY && !covers; ++py)
            for (int px = minX; px <= maxX && !covers; ++px) {
                covers = true;
                for (int k = 0; k < 3; ++k) covers = covers && a[k] * px + b[k] * py + c[k] + bias[k] >= 0;
            }
        if (!covers) return;
    }

    // Set up in place: copying the finished record into the list was a third of this
    // function's samples (a rep movsq of 376 bytes per triangle).
    const uint32_t index = uint32_t(part.triangles.size());
    Triangle &t = part.triangles.emplace_back();
    t.minX = minX, t.maxX = maxX, t.minY = minY, t.maxY = maxY;
    std::copy(a, a + 3, t.a);
    std::copy(b, b + 3, t.b);
    std::copy(c, c + 3, t.c);
    std::copy(bias, bias + 3, t.bias);
    t.invArea = 1.0 / double(area);
    // Flat shading keeps the first vertex's colours but not its fog: a factor from the
    // specular alpha is still interpolated, as Windows does (Wine's test_fog_interpolation),
    // so such a triangle is set up smooth with the first vertex's other channels.
    const bool smoothFog = flat && staged_ && staged_->key.fog && !staged_->key.tableFog;
    t.flat = flat && !smoothFog;
    t.ccw = ccw;
    for (int k = 0; k < 3; ++k) {
        t.z[k] = v[k]->z;
        t.rhw[k] = v[k]->rhw;
        const ScreenVertex &src = flat ? v0 : *v[k];
        for (int ch = 0; ch < colorChannels_; ++ch) {
            const float value = smoothFog && ch == 7 ? v[k]->color[7] : src.color[ch];
            t.attr[k][ch] = t.flat ? double(value) : double(value) * double(v[k]->rhw);
        }
    }
    if (out_.depthBias != 0.0f || out_.slopeScaleDepthBias != 0.0f) {
        // D3D9's depth bias: the constant plus the scale times the larger of |dz/dx| and |dz/dy|.
        const double zx = ((t.z[0] - t.z[2]) * double(t.a[0]) + (t.z[1] - t.z[2]) * double(t.a[1])) * t.invArea;
        const double zy = ((t.z[0] - t.z[2]) * double(t.b[0]) + (t.z[1] - t.z[2]) * double(t.b[1])) * t.invArea;
        const double bias = double(out_.depthBias) + double(out_.slopeScaleDepthBias) * std::max(std::fabs(zx), std::fabs(zy));
        for (double &z : t.z) z += bias;
    }
    if (perPixel_ && !flat) {
        Surface s;
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < kSurfaceFloats; ++i) s.s[k][i] = double(v[k]->surface[i]) * double(v[k]->rhw);
        t.surface = int32_t(part.surfaces.size());
        part.surfaces.push_back(s);
    }
    if (staged_ && staged_->key.stageCount) {
        Coords c;
        for (int k = 0; k < 3; ++k)
            for (unsigned st = 0; st < kMaxTextureStages; ++st)
                for (int i = 0; i < 4; ++i) c.t[k][st][i] = double(v[k]->tex[st][i]) * double(v[k]->rhw);
        t.coords = int32_t(part.coords.size());
        part.coords.push_back(c);
    }
    for (int ty = t.minY / kTileSize; ty <= t.maxY / kTileSize; ++ty)
        for (int tx = t.minX / kTileSize; tx <= t.maxX / kTileSize; ++tx) {
            std::vector<uint32_t> &bin = part.bins[size_t(ty) * tilesX_ + tx];
            if (bin.empty()) part.busyTiles.push_back(unsigned(ty * tilesX_ + tx));
            bin.push_back(index);
        }
    part.boundsArea += uint64_t(t.maxX - t.minX + 1) * uint64_t(t.maxY - t.minY + 1);
}

void Rasterizer::addLine(const ScreenVertex &v0, const ScreenVertex &v1) { lines_.push_back({v0, v1}); }

void Rasterizer::addPoint(const ScreenVertex &v, float size, bool sprite)
{
    if (size < 0.0f) size = clampPointSize(out_, out_.pointSize); // point fill's corners
    points_.push_back({v, size, sprite});
}

namespace {

uint32_t stencilOp(D3DSTENCILOP op, uint32_t s, uint32_t ref)
{
    switch (op) {
    case D3DSTENCILOP_ZERO: return 0;
    case D3DSTENCILOP_REPLACE: return ref;
    case D3DSTENCILOP_INCRSAT: return s < 255 ? s + 1 : 255;
    case D3DSTENCILOP_DECRSAT: return s > 0 ? s - 1 : 0;
    case D3DSTENCILOP_INVERT: return ~s & 0xFF;
    case D3DSTENCILOP_INCR: return (s + 1) & 0xFF;
    case D3DSTENCILOP_DECR: return (s - 1) & 0xFF;
    default: return s; // KEEP
    }
}

} // namespace

void Rasterizer::shadePixel(int x, int y, double z, const double *color, uint64_t &samples, bool ccw)
{
    if (ds_ && (out_.zEnable || out_.stencilEnable)) {
        uint32_t &stored = ds_->pixels32()[size_t(y) * ds_->desc().width + x];
        const uint32_t max = ds_->depthMax();
        const uint32_t q = quantizeDepth(z, max);
        const bool depthOk = !out_.zEnable || depthPasses(out_.zFunc, q, stored & max);
        if (out_.stencilEnable) {
            // (ref & mask) func (stencil & mask); the operation for the outcome, through the write mask.
            const StencilFace &f = ccw ? out_.ccwStencil : out_.stencil;
            const uint32_t s = stored >> 24, mask = out_.stencilMask;
            const bool stencilOk = depthPasses(f.func, out_.stencilRef & mask, s & mask);
            const D3DSTENCILOP op = !stencilOk ? f.fail : (!depthOk ? f.depthFail : f.pass);
            const uint32_t w = out_.stencilWriteMask;
            const uint32_t next = (stencilOp(op, s, out_.stencilRef) & w) | (s & ~w & 0xFF);
            stored = (stored & 0x00FFFFFFu) | next << 24;
            if (!stencilOk) return;
        }
        if (!depthOk) return;
        if (out_.zEnable && out_.zWriteEnable) stored = (stored & ~max) | q;
    }
    ++samples;

    uint32_t *pixel = reinterpret_cast<uint32_t *>(rt_->row(UINT(y))) + x;
    *pixel = mergePixel(*pixel, color, merge_);
}

// Per-pixel lighting: the surface interpolated perspective-correctly at each covered
// pixel (the normal renormalised, as interpolation shortens it), gathered into batches,
// lit by the draw's vertex routine, then written as any pixel is.
void Rasterizer::shadeLitTriangle(const Surface &surface, const Triangle &t, int x0, int y0, int x1, int y1,
                                  uint64_t &samples)
{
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

namespace {

bool alphaPasses(D3DCMPFUNC func, uint32_t alpha, uint32_t ref) { return depthPasses(func, alpha, ref); }

// A stage's sampling coordinates from its four interpolated ones: divided by the last
// counted one when projected.
// A sampled stage's texel coordinates at pixel i of the batch, from its interpolated
// coordinates c and their screen-space derivatives cx, cy (null for points and lines: level
// of detail 0). D3DTTFF_PROJECTED divides by the last counted coordinate; `size` is the
// texture's level 0 in texels.
void texelCoordsAt(const StageKey &st, const double c[4], const double *cx, const double *cy, const float size[3],
                   PixelBatch &b, unsigned s, unsigned i)
{
    const int q = st.projected && st.transformCount >= 2 ? st.transformCount - 1 : -1;
    const double div = q >= 0 ? c[q] : 1.0;
    const double inv = div != 0.0 ? 1.0 / div : 0.0;
    double p[3], px[3], py[3]; // the projected coordinates and their derivatives
    for (int k = 0; k < 3; ++k) {
        p[k] = c[k] * inv;
        if (cx) {
            px[k] = q >= 0 && div != 0.0 ? (cx[k] - p[k] * cx[q]) * inv : cx[k];
            py[k] = q >= 0 && div != 0.0 ? (cy[k] - p[k] * cy[q]) * inv : cy[k];
        }
    }
    double dux = 0, dvx = 0, duy = 0, dvy = 0, dwx = 0, dwy = 0;
    if (st.textureKind == uint8_t(TextureKind::Cube)) {
        const CubeCoords cube = cubeCoords(p, cx ? px : nullptr, cy ? py : nullptr);
        b.face[s][i] = uint8_t(cube.face);
        b.u[s][i] = float(cube.u), b.v[s][i] = float(cube.v), b.w[s][i] = 0.0f;
        dux = cube.dudx, dvx = cube.dvdx, duy = cube.dudy, dvy = cube.dvdy;
    } else {
        b.face[s][i] = 0;
        b.u[s][i] = float(p[0]), b.v[s][i] = float(p[1]), b.w[s][i] = float(p[2]);
        if (cx) {
            dux = px[0], dvx = px[1], duy = py[0], dvy = py[1];
            if (st.textureKind == uint8_t(TextureKind::Volume)) dwx = px[2] * size[2], dwy = py[2] * size[2];
        }
    }
    if (!cx) {
        b.lod[s][i] = 0.0f;
        return;
    }
    dux *= size[0], duy *= size[0], dvx *= size[1], dvy *= size[1];
    const double rho2 = std::max(dux * dux + dvx * dvx + dwx * dwx, duy * duy + dvy * dvy + dwy * dwy);
    b.lod[s][i] = rho2 > 0.0 ? float(0.5 * std::log2(rho2)) : -100.0f;
}

} // namespace

void Rasterizer::finishStaged(PixelBatch &batch, const int *x, int y, const double *z, uint64_t &samples)
{
    const FfpKey &key = staged_->key;
    const FfpConstants &c = *staged_->constants;
    if (key.stageCount) runStages(key, c, staged_->textures, batch);
    else
        for (int ch = 0; ch < 4; ++ch) std::copy(batch.diffuse[ch], batch.diffuse[ch] + batch.count, batch.out[ch]);
    const double fogColor[3] = {c.fogColor.r, c.fogColor.g, c.fogColor.b};
    for (unsigned i = 0; i < batch.count; ++i) {
        if (out_.alphaTest && !alphaPasses(out_.alphaFunc, toByte(batch.out[3][i]), out_.alphaRef)) continue;
        double color[8];
        for (int ch = 0; ch < 4; ++ch) {
            color[ch] = batch.out[ch][i];
            color[4 + ch] = batch.specular[ch][i];
        }
        if (key.fog) { // after specular: added here, then the fog colour blended in
            const double f = key.tableFog ? fogFactor(key.tableFog, batch.fogDepth[i], c) : saturate(color[7]);
            for (int ch = 0; ch < 3; ++ch) {
                const double lit = saturate(color[ch] + (merge_.specular ? color[4 + ch] : 0.0));
                color[ch] = f * lit + (1.0 - f) * fogColor[ch];
                color[4 + ch] = 0.0;
            }
        }
        shadePixel(x[i], y, z[i], color, samples, batch.ccw);
    }
    batch.count = 0;
}

void Rasterizer::shadeStagedPixel(int x, int y, double z, double rhw, const double *color, const float tex[][4],
                                  uint64_t &samples)
{
    PixelBatch batch;
    batch.count = 1;
    batch.fogDepth[0] = float(staged_->key.wFog ? (rhw != 0.0 ? 1.0 / rhw : 0.0) : z);
    for (int ch = 0; ch < 4; ++ch) {
        batch.diffuse[ch][0] = float(color[ch]);
        batch.specular[ch][0] = float(color[4 + ch]);
    }
    const FfpKey &key = staged_->key;
    const float size[3] = {1, 1, 1};
    for (unsigned s = 0; s < key.stageCount; ++s) {
        const double c[4] = {tex[s][0], tex[s][1], tex[s][2], tex[s][3]};
        texelCoordsAt(key.stages[s], c, nullptr, nullptr, size, batch, s, 0);
    }
    finishStaged(batch, &x, y, &z, samples);
}

// Texture stages: colours and coordinates interpolated perspective-correctly at each
// covered pixel, with each coordinate's exact screen-space derivatives for the level of
// detail; gathered by row into batches for the stage cascade.
void Rasterizer::shadeStagedTriangle(const Coords *co, const Triangle &t, int x0, int y0, int x1, int y1,
                                     uint64_t &samples)
{
    const FfpKey &key = staged_->key;
    PixelBatch batch;
    batch.ccw = t.ccw;
    int px[kPixelBatch];
    double pz[kPixelBatch];
    // Barycentric weights change by these per pixel step in x and in y.
    const double l0x = double(t.a[0]) * t.invArea, l1x = double(t.a[1]) * t.invArea;
    const double l0y = double(t.b[0]) * t.invArea, l1y = double(t.b[1]) * t.invArea;
    const double rx = (t.rhw[0] - t.rhw[2]) * l0x + (t.rhw[1] - t.rhw[2]) * l1x;
    const double ry = (t.rhw[0] - t.rhw[2]) * l0y + (t.rhw[1] - t.rhw[2]) * l1y;
    const auto &sizes = reads_.sizes;
    const auto &lod = reads_.lod;
    const bool specular = reads_.specular;
    auto flush = [&](int y) {
        if (batch.count) finishStaged(batch, px, y, pz, samples);
    };
    auto pixel = [&](int x, int y, const double e[3]) {
        const double l0 = e[0] * t.invArea, l1 = e[1] * t.invArea, l2 = (1.0 - l0) - l1;
        const double w = (t.rhw[0] * l0 + t.rhw[1] * l1) + t.rhw[2] * l2;
        const double inv = w != 0.0 ? 1.0 / w : 0.0;
        const unsigned i = batch.count++;
        for (int ch = 0; ch < 4; ++ch) {
            if (t.flat) {
                batch.diffuse[ch][i] = float(t.attr[0][ch]);
                batch.specular[ch][i] = float(t.attr[0][4 + ch]);
            } else {
                batch.diffuse[ch][i] = float(((t.attr[0][ch] * l0 + t.attr[1][ch] * l1) + t.attr[2][ch] * l2) * inv);
                batch.specular[ch][i] =
                    specular ? float(((t.attr[0][4 + ch] * l0 + t.attr[1][4 + ch] * l1) + t.attr[2][4 + ch] * l2) * inv)
                             : 0.0f;
            }
        }
        for (unsigned s = 0; co && s < key.stageCount; ++s) {
            if (!key.stages[s].sampled) continue;
            double c[4] = {0, 0, 0, 1}, cx[4] = {}, cy[4] = {};
            for (int k = 0; k < reads_.coords[s]; ++k) {
                const double a = co->t[0][s][k], b = co->t[1][s][k], d = co->t[2][s][k];
                c[k] = ((a * l0 + b * l1) + d * l2) * inv;
                if (!lod[s]) continue;
                // d(N/W) = (dN - (N/W) dW) / W
                cx[k] = ((a - d) * l0x + (b - d) * l1x - c[k] * rx) * inv;
                cy[k] = ((a - d) * l0y + (b - d) * l1y - c[k] * ry) * inv;
            }
            texelCoordsAt(key.stages[s], c, lod[s] ? cx : nullptr, lod[s] ? cy : nullptr, sizes[s], batch, s, i);
        }
        px[i] = x;
        pz[i] = interpolateDepth(e, t.invArea, t.z);
        batch.fogDepth[i] = float(key.wFog ? inv : pz[i]);
        if (batch.count == kPixelBatch) flush(y);
    };
    forEachCoveredPixel(t, x0, y0, x1, y1, pixel, flush);
}

void Rasterizer::shadeTriangleInTile(const Part &part, const Triangle &t, int x0, int y0, int x1, int y1,
                                     uint64_t &samples)
{
    if (staged_) {
        shadeStagedTriangle(t.coords >= 0 ? &part.coords[size_t(t.coords)] : nullptr, t, x0, y0, x1, y1, samples);
        return;
    }
    if (t.surface >= 0) {
        shadeLitTriangle(part.surfaces[size_t(t.surface)], t, x0, y0, x1, y1, samples);
        return;
    }
    SpanJob job{};
    for (int k = 0; k < 2; ++k) job.step[k] = double(t.a[k]);
    job.invArea = t.invArea;
    std::copy(t.z, t.z + 3, job.z);
    const bool depth = ds_ && out_.zEnable;
    job.depthMax = depth ? ds_->depthMax() : 0;
    job.depthFunc = out_.zFunc;
    job.depthWrite = out_.zWriteEnable;
    job.merge = merge_;
    // Colours along a row: the numerators (colour times 1/w) and 1/w are linear in screen
    // space. A flat triangle's colours, and the colours of one whose vertices share w
    // (pre-transformed or orthographic), are linear themselves: no division per pixel.
    job.perspective = !t.flat && !(t.rhw[0] == t.rhw[1] && t.rhw[1] == t.rhw[2]);
    const double unit = t.flat || job.perspective ? 1.0 : (t.rhw[0] != 0.0 ? 1.0 / t.rhw[0] : 0.0);
    const double l0x = double(t.a[0]) * t.invArea, l1x = double(t.a[1]) * t.invArea;
    for (int ch = 0; ch < colorChannels_; ++ch) {
        const double a0 = t.attr[0][ch], a1 = t.attr[1][ch], a2 = t.attr[2][ch];
        job.colorStep[ch] = t.flat ? 0.0f : float(((a0 - a2) * l0x + (a1 - a2) * l1x) * unit);
        if (t.flat) job.colorBase[ch] = float(a0);
    }
    job.wStep = float((t.rhw[0] - t.rhw[2]) * l0x + (t.rhw[1] - t.rhw[2]) * l1x);
    TriangleRows rows{x0, y0, x1, y1, rt_->row(0), size_t(rt_->pitch()), nullptr, 0, colorChannels_, unit};
    if (depth) rows.depth = ds_->pixels32(), rows.depthPitch = ds_->desc().width;
    samples += shadeTriangle(job, t, rows);
}

void Rasterizer::rasterizeTile(unsigned tile)
{
    const int tx = int(tile) % tilesX_, ty = int(tile) / tilesX_;
    const int tileX0 = tx * kTileSize, tileY0 = ty * kTileSize;
    rt_->writeTile(unsigned(tx), unsigned(ty));
    if (ds_) ds_->writeTile(unsigned(tx), unsigned(ty));
    uint64_t samples = 0;
    for (unsigned p = 0; p < partCount_; ++p) {
        Part &part = parts_[p];
        for (uint32_t index : part.bins[tile]) {
            const Triangle &t = part.triangles[index];
            const int x0 = std::max(t.minX, tileX0), x1 = std::min(t.maxX, tileX0 + kTileSize - 1);
            const int y0 = std::max(t.minY, tileY0), y1 = std::min(t.maxY, tileY0 + kTileSize - 1);
            shadeTriangleInTile(part, t, x0, y0, x1, y1, samples);
        }
        part.bins[tile].clear();
    }
    tileSamples_[tile] = samples;
}

void Rasterizer::end()
{
    uint64_t samples = 0;
    busyTiles_.clear();
    uint64_t boundsArea = 0;
    for (unsigned p = 0; p < partCount_; ++p) {
        Part &part = parts_[p];
        for (unsigned tile : part.busyTiles)
            if (!tileListed_[tile]) {
                tileListed_[tile] = 1;
                busyTiles_.push_back(tile);
            }
        boundsArea += part.boundsArea;
        part.busyTiles.clear();
        part.boundsArea = 0;
    }
    if (!busyTiles_.empty()) {
        // A small draw is over before the workers would have woken up: the draw-call scene's
        // 10,000 quads of 80 pixels spent a third of their time in futex calls.
        if (boundsArea < kPixelsForWorkers)
            for (unsigned tile : busyTiles_) rasterizeTile(tile);
        else pool_.forEach(unsigned(busyTiles_.size()), [this](unsigned i) { rasterizeTile(busyTiles_[i]); });
        for (unsigned tile : busyTiles_) {
            samples += tileSamples_[tile];
            tileListed_[tile] = 0;
        }
    }
    for (unsigned p = 0; p < partCount_; ++p) {
        parts_[p].triangles.clear();
        parts_[p].surfaces.clear();
        parts_[p].coords.clear();
    }

    // Lines and points are not binned into tiles: their pixels need the whole surface.
    if (!lines_.empty() || !points_.empty()) {
        rt_->settle();
        if (ds_) ds_->settle();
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
                const double z = a.z + (b.z - a.z) * double(t);
                if (staged_) {
                    float tex[kMaxTextureStages][4];
                    for (unsigned s = 0; s < kMaxTextureStages; ++s)
                        for (int k = 0; k < 4; ++k)
                            tex[s][k] = float((a.tex[s][k] * double(a.rhw) +
                                               (b.tex[s][k] * double(b.rhw) - a.tex[s][k] * double(a.rhw)) * double(t)) *
                                              inv);
                    shadeStagedPixel(px, py, z, r, color, tex, samples);
                } else {
                    shadePixel(px, py, z, color, samples);
                }
            }
            if (m == last) break;
        }
    }
    lines_.clear();

    // Points: a screen-aligned square of POINTSIZE pixels under the same fill convention.
    for (const Point &point : points_) {
        const ScreenVertex &p = point.v;
        const float half = point.size * 0.5f;
        const int x0 = std::max(clipLeft_, int(std::ceil(p.x - half))), x1 = std::min(clipRight_, int(std::ceil(p.x + half)));
        const int y0 = std::max(clipTop_, int(std::ceil(p.y - half))), y1 = std::min(clipBottom_, int(std::ceil(p.y + half)));
        double color[8];
        std::copy(p.color, p.color + 8, color);
        float sprite[kMaxTextureStages][4];
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                if (staged_ && point.sprite) {
                    // Across the square, from its top-left corner: what Vulkan's gl_PointCoord gives.
                    const float u = (float(x) - (p.x - half)) / point.size, v = (float(y) - (p.y - half)) / point.size;
                    for (auto &t : sprite) t[0] = u, t[1] = v, t[2] = 0.0f, t[3] = 1.0f;
                    shadeStagedPixel(x, y, p.z, p.rhw, color, sprite, samples);
                } else if (staged_) {
                    shadeStagedPixel(x, y, p.z, p.rhw, color, p.tex, samples);
                } else {
                    shadePixel(x, y, p.z, color, samples);
                }
            }
    }
    points_.clear();

    if (occlusion_) *occlusion_ += samples;
}

} // namespace d3d9emu::backend::cpu
