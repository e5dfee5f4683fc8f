#include "backends/cpu/cpu_backend.h"
#include "backends/cpu/pixel_span.h"
#include "backends/cpu/texture_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace d3d9emu::backend::cpu {

namespace {

bool finitePosition(const ClipVertex &v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

uint32_t packClearColor(D3DCOLOR c, D3DFORMAT format)
{
    return format == D3DFMT_X8R8G8B8 ? (c | 0xFF000000u) : c;
}

} // namespace

CpuBackend::CpuBackend(unsigned threads, bool perPixelLighting)
    : perPixelLighting_(perPixelLighting), pool_(threads), rasterizer_(pool_)
{
}

std::unique_ptr<Buffer> CpuBackend::createBuffer(uint32_t size) { return std::make_unique<CpuBuffer>(size); }

std::unique_ptr<Surface> CpuBackend::createSurface(const SurfaceDesc &desc) { return std::make_unique<CpuSurface>(desc); }

std::unique_ptr<Texture> CpuBackend::createTexture(const TextureDesc &desc) { return std::make_unique<CpuTexture>(desc); }

Statistics CpuBackend::statistics() const
{
    Statistics s = stats_;
    s.keysSeen = vertices_.keysSeen();
    s.routineCacheHits = vertices_.cacheHits();
    return s;
}

void CpuBackend::clear(const ClearCall &call)
{
    auto *rt = static_cast<CpuSurface *>(call.renderTarget);
    auto *ds = static_cast<CpuSurface *>(call.depthStencil);
    // Each pixel becomes (pixel & keep) | value: deferred when the rectangle is the whole
    // surface, else written now over the surface settled first.
    auto clear = [](CpuSurface &surface, const D3DRECT &rect, uint32_t value, uint32_t keep) {
        const SurfaceDesc &d = surface.desc();
        const LONG x2 = std::min<LONG>(rect.x2, LONG(d.width)), y2 = std::min<LONG>(rect.y2, LONG(d.height));
        if (rect.x1 <= 0 && rect.y1 <= 0 && x2 == LONG(d.width) && y2 == LONG(d.height)) {
            surface.clear(value, keep);
            return;
        }
        surface.settle();
        if (rect.x1 < x2 && rect.y1 < y2) surface.fill(UINT(rect.x1), UINT(rect.y1), UINT(x2), UINT(y2), value, keep);
    };
    for (DWORD r = 0; r < call.rectCount; ++r) {
        const D3DRECT &rect = call.rects[r];
        if ((call.flags & D3DCLEAR_TARGET) && rt) clear(*rt, rect, packClearColor(call.color, rt->desc().format), 0);
        if ((call.flags & (D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL)) && ds) {
            const uint32_t max = ds->depthMax();
            uint32_t keep = 0, value = 0;
            if (call.flags & D3DCLEAR_ZBUFFER) value |= quantizeDepth(call.z, max);
            else keep |= max;
            if (call.flags & D3DCLEAR_STENCIL) value |= (call.stencil & 0xFFu) << 24;
            else keep |= 0xFF000000u;
            clear(*ds, rect, value, keep);
        }
    }
}

// A depth buffer into a Depth texture: each texel the pixel's depth in [0, 1], as the
// float's bits (CpuTexture holds 32-bit texels), whatever the format's depth bits.
void CpuBackend::copyToTexture(Surface &src, Texture &dst, unsigned image, unsigned level)
{
    if (!src.desc().depthStencil) {
        Backend::copyToTexture(src, dst, image, level);
        return;
    }
    auto &s = static_cast<CpuSurface &>(src);
    s.settle();
    const SurfaceDesc &d = s.desc();
    const uint32_t max = s.depthMax();
    std::vector<uint32_t> depth(size_t(d.width) * d.height);
    for (UINT y = 0; y < d.height; ++y) {
        const auto *row = reinterpret_cast<const uint32_t *>(s.row(y));
        for (UINT x = 0; x < d.width; ++x) {
            const float z = float(double(row[x] & max) / double(max));
            std::memcpy(&depth[size_t(y) * d.width + x], &z, 4);
        }
    }
    dst.update(image, level, depth.data());
}

void CpuBackend::copy(Surface &src, const RECT *srcRect, Surface &dst, const RECT *dstRect, CopyFilter filter)
{
    auto &s = static_cast<CpuSurface &>(src);
    auto &d = static_cast<CpuSurface &>(dst);
    s.settle();
    d.settle();
    if (s.desc().depthStencil || d.desc().depthStencil) { // whole into whole, one format: the bits as they are
        for (UINT y = 0; y < d.desc().height; ++y) std::memcpy(d.row(y), s.row(y), size_t(d.desc().width) * 4);
        return;
    }
    copyPixels(s.row(0), s.pitch(), s.desc(), srcRect, d.row(0), d.pitch(), d.desc(), dstRect, filter);
}

namespace {

// Screen positions the rasteriser takes: finite and inside the guard band. Others are
// dropped with their primitive rather than overflowing its fixed-point or int arithmetic
// (pre-transformed ones, never clipped otherwise, are cut to the target first).
constexpr float kBandLimit = kGuardBandPixels + 8192.0f;

bool rasterizable(const ScreenVertex &s)
{
    return std::fabs(s.x) <= kBandLimit && std::fabs(s.y) <= kBandLimit && std::isfinite(s.z) && std::isfinite(s.rhw);
}

bool finiteScreen(const ScreenVertex &s)
{
    return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && std::isfinite(s.rhw);
}

// The point a fraction t of the way from a to b, as the rasteriser interpolates: position,
// depth and 1/w linearly on screen, colours and texture coordinates through 1/w.
ScreenVertex between(const ScreenVertex &a, const ScreenVertex &b, double t, bool texCoords)
{
    ScreenVertex v = a;
    auto lerp = [t](double p, double q) { return float(p + (q - p) * t); };
    v.x = lerp(a.x, b.x);
    v.y = lerp(a.y, b.y);
    v.z = lerp(a.z, b.z);
    v.rhw = lerp(a.rhw, b.rhw);
    const double wa = double(a.rhw) * (1.0 - t), wb = double(b.rhw) * t, w = wa + wb;
    const bool perspective = w != 0.0 && std::isfinite(w);
    auto attribute = [&](float p, float q) {
        const float through = perspective ? float((double(p) * wa + double(q) * wb) / w) : lerp(p, q);
        return std::isfinite(through) ? through : lerp(p, q); // 1/w near 0 on the way
    };
    for (int c = 0; c < 8; ++c) v.color[c] = attribute(a.color[c], b.color[c]);
    if (texCoords)
        for (unsigned st = 0; st < kMaxTextureStages; ++st)
            for (int k = 0; k < 4; ++k) v.tex[st][k] = attribute(a.tex[st][k], b.tex[st][k]);
    return v;
}

// The rectangle a pre-transformed primitive reaching far off the target is cut to: the
// viewport and a margin, inside the rasteriser's range, so that the pieces set up and bin
// no more than what can be drawn.
struct CutBox {
    float left, top, right, bottom;
};

CutBox cutBoxOf(const D3DVIEWPORT9 &v)
{
    const float margin = 64.0f;
    return {float(v.X) - margin, float(v.Y) - margin, float(v.X + v.Width) + margin, float(v.Y + v.Height) + margin};
}

// Cuts a convex screen polygon (n vertices in `poly`, room for kMaxClippedVertices) to the
// box; returns the vertices left.
unsigned clipToBox(ScreenVertex *poly, unsigned n, const CutBox &box, bool texCoords)
{
    ScreenVertex out[kMaxClippedVertices];
    const float edges[4] = {box.right, box.left, box.bottom, box.top};
    for (int plane = 0; plane < 4 && n >= 2; ++plane) {
        // x <= right, x >= left, y <= bottom, y >= top
        auto distance = [&](const ScreenVertex &v) {
            const double c = plane < 2 ? v.x : v.y;
            return plane & 1 ? c - double(edges[plane]) : double(edges[plane]) - c;
        };
        unsigned m = 0;
        for (unsigned i = 0; i < n; ++i) {
            const ScreenVertex &a = poly[i], &b = poly[(i + 1) % n];
            const double da = distance(a), db = distance(b);
            if (da >= 0.0) out[m++] = a;
            if ((da >= 0.0) != (db >= 0.0) && m < kMaxClippedVertices) {
                ScreenVertex &cut = out[m++] = between(a, b, da / (da - db), texCoords);
                // On the edge exactly: interpolating between coordinates of 1e30 misses it by
                // far more than the rasteriser's range (the other axis is cut after, or was).
                (plane < 2 ? cut.x : cut.y) = edges[plane];
            }
        }
        n = m;
        std::copy(out, out + n, poly);
    }
    return n;
}

// Cuts a screen segment to the same box; false when none of it is inside.
bool clipSegmentToBox(ScreenVertex &a, ScreenVertex &b, const CutBox &box, bool texCoords)
{
    double t0 = 0.0, t1 = 1.0;
    const double start[2] = {a.x, a.y}, step[2] = {double(b.x) - a.x, double(b.y) - a.y};
    const double low[2] = {box.left, box.top}, high[2] = {box.right, box.bottom};
    for (int axis = 0; axis < 2; ++axis)
        for (int side = 0; side < 2; ++side) { // p t <= q: start + t step <= high, >= low
            const double p = side ? -step[axis] : step[axis];
            const double q = side ? start[axis] - low[axis] : high[axis] - start[axis];
            if (p == 0.0) {
                if (q < 0.0) return false;
            } else if (p > 0.0) {
                t1 = std::min(t1, q / p);
            } else {
                t0 = std::max(t0, q / p);
            }
        }
    if (t0 > t1) return false;
    const ScreenVertex from = a;
    if (t0 > 0.0) a = between(from, b, t0, texCoords);
    if (t1 < 1.0) b = between(from, b, t1, texCoords);
    // Within the box whatever the rounding of coordinates of 1e30 was.
    for (ScreenVertex *v : {&a, &b}) {
        v->x = std::clamp(v->x, box.left, box.right);
        v->y = std::clamp(v->y, box.top, box.bottom);
    }
    return true;
}

} // namespace

bool CpuBackend::toScreen(const ClipVertex &v, ScreenVertex &s) const
{
    // A w so small that 1/w overflows gives no position (rasterizable() says so).
    if (!(v.w > 0.0f)) return false;
    float screen[4];
    viewportTransform(viewport_, v.x, v.y, v.z, v.w, screen);
    s.x = screen[0], s.y = screen[1], s.z = screen[2], s.rhw = screen[3];
    std::memcpy(s.color, v.color, sizeof s.color);
    if (surfaces_) std::memcpy(s.surface, v.surface, sizeof s.surface);
    if (texCoords_) std::memcpy(s.tex, v.tex, sizeof s.tex);
    return rasterizable(s);
}

bool CpuBackend::pretransformedToScreen(const ClipVertex &v, ScreenVertex &s) const
{
    // XYZRHW vertices are not clipped. An rhw that is no positive number with a finite
    // inverse interpolates as 1, as on Windows (Wine's test_table_fog_zw draws rhw 0).
    s.x = v.x;
    s.y = v.y;
    s.z = v.z;
    s.rhw = v.w > 0.0f && std::isfinite(1.0f / v.w) ? v.w : 1.0f;
    std::memcpy(s.color, v.color, sizeof s.color);
    if (texCoords_) std::memcpy(s.tex, v.tex, sizeof s.tex);
    return rasterizable(s);
}

void CpuBackend::emitClipped(const DrawCall &call, const ClipVertex *polygon, unsigned count, bool flat,
                             unsigned part)
{
    ScreenVertex screen[kMaxClippedVertices];
    for (unsigned i = 0; i < count; ++i)
        if (!toScreen(polygon[i], screen[i])) return;
    emitPolygon(call, screen, count, flat, part);
}

void CpuBackend::emitPolygon(const DrawCall &call, const ScreenVertex *screen, unsigned count, bool flat,
                             unsigned part)
{
    const D3DFILLMODE fill = call.output.fill;
    for (unsigned i = 1; i + 1 < count; ++i) {
        if (fill == D3DFILL_SOLID) {
            rasterizer_.addTriangle(screen[0], screen[i], screen[i + 1], flat, part);
            continue;
        }
        // Wireframe and point modes draw the visible (not culled) triangle's outline or corners.
        const ScreenVertex &a = screen[0], &b = screen[i], &c = screen[i + 1];
        const double area = double(c.x - b.x) * (a.y - b.y) - double(c.y - b.y) * (a.x - b.x);
        const int64_t sign = area > 0 ? 1 : (area < 0 ? -1 : 0);
        if (!Rasterizer::passesCull(call.output.cull, sign)) continue;
        if (fill == D3DFILL_WIREFRAME) {
            // Only the triangle's own edges: the fan's inner diagonals are not outline.
            if (i == 1) rasterizer_.addLine(a, b);
            rasterizer_.addLine(b, c);
            if (i + 2 == count) rasterizer_.addLine(c, a);
        } else {
            if (i == 1) { rasterizer_.addPoint(a); rasterizer_.addPoint(b); }
            rasterizer_.addPoint(c);
        }
    }
}

// An outcode bit above the clipper's planes: the vertex has no position to draw with
// (not finite, not rasterizable, or 1/w overflows). Every primitive with one is dropped.
constexpr uint16_t kNotFinite = 0x8000;
// A pre-transformed vertex, finite, outside the square the rasteriser takes.
constexpr uint16_t kOutsideBand = 0x4000;
constexpr uint16_t kPlaneBits = (1u << kClipPlanes) - 1;

void CpuBackend::projectVertices(const DrawCall &call)
{
    const uint32_t n = uint32_t(processed_.size());
    outcodes_.resize(n);
    screen_.resize(n);
    pool_.forRanges(n, 8192, 1, [&](uint32_t begin, uint32_t end) {
        for (uint32_t i = begin; i < end; ++i) {
            const ClipVertex &v = processed_[i];
            if (call.key.transformed) {
                outcodes_[i] = pretransformedToScreen(v, screen_[i]) ? 0
                               : finiteScreen(screen_[i])               ? kOutsideBand
                                                                        : kNotFinite;
            } else if (!finitePosition(v)) {
                outcodes_[i] = kNotFinite;
            } else {
                const uint16_t code = uint16_t(clipper_.outcode(v));
                // A vertex inside every plane stays in any clipped polygon, so one whose
                // projection fails ends its triangle.
                outcodes_[i] = code == 0 && !toScreen(v, screen_[i]) ? kNotFinite : code;
            }
        }
    });
}

void CpuBackend::triangle(const DrawCall &call, uint32_t i0, uint32_t i1, uint32_t i2, unsigned part)
{
    const bool flat = call.output.shade == D3DSHADE_FLAT;
    const uint16_t c0 = outcodes_[i0], c1 = outcodes_[i1], c2 = outcodes_[i2];
    if ((c0 | c1 | c2) & kNotFinite) return;
    if ((c0 | c1 | c2) & kOutsideBand) { // pre-transformed and far out: its part on the target
        ScreenVertex polygon[kMaxClippedVertices] = {screen_[i0], screen_[i1], screen_[i2]};
        if (flat)
            for (int k = 1; k < 3; ++k) std::memcpy(polygon[k].color, polygon[0].color, sizeof polygon[0].color);
        const unsigned n = clipToBox(polygon, 3, cutBoxOf(viewport_), texCoords_);
        if (n >= 3) emitPolygon(call, polygon, n, flat, part);
        return;
    }
    if ((c0 | c1 | c2) == 0) { // on screen as projected: the rasteriser takes v0's colours when flat
        if (call.output.fill == D3DFILL_SOLID) {
            rasterizer_.addTriangle(screen_[i0], screen_[i1], screen_[i2], flat, part);
        } else { // outline or corners: lines and points take the first vertex's colours when flat
            ScreenVertex s[3] = {screen_[i0], screen_[i1], screen_[i2]};
            if (flat)
                for (int k = 1; k < 3; ++k) std::memcpy(s[k].color, s[0].color, sizeof s[0].color);
            emitPolygon(call, s, 3, flat);
        }
        return;
    }
    if (c0 & c1 & c2 & kPlaneBits) return; // all outside one plane
    // Clipping: the first vertex's colours for every piece when flat.
    ClipVertex v[3] = {processed_[i0], processed_[i1], processed_[i2]};
    if (flat) {
        std::memcpy(v[1].color, v[0].color, sizeof v[0].color);
        std::memcpy(v[2].color, v[0].color, sizeof v[0].color);
    }
    ClipVertex polygon[kMaxClippedVertices];
    if (call.output.fill != D3DFILL_SOLID) {
        // Outline and corners meet the planes as lines and points do: each edge is cut where
        // the planes cross it and the corners outside are left out, with no edge or corner
        // along the cut (as the Vulkan backend draws them, edge by edge). The part in front
        // decides the culling.
        const unsigned n = clipper_.clipTriangle(v[0], v[1], v[2], polygon, kFrustumPlanes);
        ScreenVertex screen[kMaxClippedVertices];
        for (unsigned k = 0; k < n; ++k)
            if (!toScreen(polygon[k], screen[k])) return;
        if (n < 3) return;
        const ScreenVertex &a = screen[0], &b = screen[1], &c = screen[2];
        const double area = double(c.x - b.x) * (a.y - b.y) - double(c.y - b.y) * (a.x - b.x);
        if (!Rasterizer::passesCull(call.output.cull, area > 0 ? 1 : (area < 0 ? -1 : 0))) return;
        const uint16_t codes[3] = {c0, c1, c2};
        for (unsigned k = 0; k < 3; ++k) {
            ScreenVertex from, to;
            if (call.output.fill == D3DFILL_POINT) {
                if (codes[k] == 0 && toScreen(v[k], from)) rasterizer_.addPoint(from);
                continue;
            }
            ClipVertex start = v[k], end = v[(k + 1) % 3];
            if (clipper_.clipLine(start, end) && toScreen(start, from) && toScreen(end, to)) rasterizer_.addLine(from, to);
        }
        return;
    }
    const unsigned n = clipper_.clipTriangle(v[0], v[1], v[2], polygon);
    if (n >= 3) emitClipped(call, polygon, n, flat, part);
}

void CpuBackend::triangleOf(const DrawCall &call, const uint32_t *ix, uint32_t i, unsigned part)
{
    switch (call.primitive) {
    case D3DPT_TRIANGLELIST: triangle(call, ix[3 * i], ix[3 * i + 1], ix[3 * i + 2], part); break;
    case D3DPT_TRIANGLESTRIP:
        // Odd triangles swap their first two vertices to keep the strip's winding; the
        // first vertex of each triangle (the flat-shading one) is strip vertex i.
        if (i & 1) triangle(call, ix[i], ix[i + 2], ix[i + 1], part);
        else triangle(call, ix[i], ix[i + 1], ix[i + 2], part);
        break;
    default: // D3DPT_TRIANGLEFAN: from vertex i+1, the one that flat-shades fan triangle i; same winding
        triangle(call, ix[i + 1], ix[i + 2], ix[0], part);
        break;
    }
}

void CpuBackend::line(const DrawCall &call, uint32_t i0, uint32_t i1)
{
    ClipVertex a = processed_[i0], b = processed_[i1];
    if (call.output.shade == D3DSHADE_FLAT) std::memcpy(b.color, a.color, sizeof a.color);
    if (call.key.transformed) {
        ScreenVertex sa, sb;
        const bool inBand = pretransformedToScreen(a, sa) & pretransformedToScreen(b, sb);
        if (inBand || (finiteScreen(sa) && finiteScreen(sb) && clipSegmentToBox(sa, sb, cutBoxOf(viewport_), texCoords_)))
            rasterizer_.addLine(sa, sb);
        return;
    }
    if (!finitePosition(a) || !finitePosition(b)) return;
    ScreenVertex sa, sb;
    if (clipper_.clipLine(a, b) && toScreen(a, sa) && toScreen(b, sb)) rasterizer_.addLine(sa, sb);
}

// Each point's size: its vertex's PSIZE or POINTSIZE, scaled by its distance from the
// camera (the vertex's position through world * view) when POINTSCALEENABLE says so.
void CpuBackend::sizePoints(const DrawCall &call, const uint8_t *vertices)
{
    const FvfLayout &layout = call.layout;
    const uint32_t n = uint32_t(processed_.size());
    pointSizes_.resize(n);
    const float(&wv)[4][4] = call.constants->worldView;
    for (uint32_t i = 0; i < n; ++i) {
        const uint8_t *v = vertices + size_t(i) * call.stream.stride;
        float size = call.output.pointSize, distance = 0.0f;
        if (layout.pointSize >= 0) std::memcpy(&size, v + layout.pointSize, sizeof size);
        if (call.output.pointScale) {
            float p[3], c[3];
            std::memcpy(p, v, sizeof p);
            for (int k = 0; k < 3; ++k) c[k] = p[0] * wv[0][k] + p[1] * wv[1][k] + p[2] * wv[2][k] + wv[3][k];
            distance = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        }
        pointSizes_[i] = pointSizeOf(call.output, size, distance);
    }
}

void CpuBackend::point(const DrawCall &call, uint32_t i0)
{
    const ClipVertex &v = processed_[i0];
    ScreenVertex s;
    const float size = pointSizes_[i0];
    if (call.key.transformed) {
        if (pretransformedToScreen(v, s)) rasterizer_.addPoint(s, size, call.output.pointSprite);
        return;
    }
    if (finitePosition(v) && clipper_.outcode(v) == 0 && toScreen(v, s))
        rasterizer_.addPoint(s, size, call.output.pointSprite);
}

void CpuBackend::draw(const DrawCall &call)
{
    ++stats_.draws;
    // A long non-indexed draw (not a fan), in chunks of primitives, each drawn to the end
    // before the next starts: the same pixels in the same order, with processed vertices,
    // screen vertices and triangle records for one chunk at a time instead of the whole draw
    // (a 4M-vertex list took 2 GB). A chunk's vertices start where its first primitive's do.
    uint32_t step = 0; // vertices from one primitive's first to the next's
    if (!call.indexed) switch (call.primitive) {
        case D3DPT_TRIANGLELIST: step = 3; break;
        case D3DPT_LINELIST: step = 2; break;
        case D3DPT_POINTLIST: case D3DPT_TRIANGLESTRIP: case D3DPT_LINESTRIP: step = 1; break;
        default: break; // a fan's every triangle has its first vertex
        }
    if (step == 0 || call.primitiveCount <= kPrimitivesPerChunk) {
        drawPrimitives(call);
        return;
    }
    DrawCall chunk = call;
    for (uint32_t first = 0; first < call.primitiveCount; first += kPrimitivesPerChunk) {
        chunk.primitiveCount = std::min(kPrimitivesPerChunk, call.primitiveCount - first);
        chunk.minIndex = call.minIndex + first * step;
        chunk.vertexCount = uint32_t(verticesFor(call.primitive, chunk.primitiveCount));
        drawPrimitives(chunk);
    }
}

void CpuBackend::drawPrimitives(const DrawCall &call)
{
    auto *rt = static_cast<CpuSurface *>(call.output.renderTarget);
    auto *ds = static_cast<CpuSurface *>(call.output.depthStencil);
    if (!rt || call.vertexCount == 0) return;

    // 1. Vertices: the range the draw reaches, through the routine of its key.
    const uint8_t *base = call.stream.data;
    if (call.stream.buffer) base = static_cast<CpuBuffer *>(call.stream.buffer)->data();
    base += call.stream.offset + size_t(call.minIndex) * call.stream.stride;
    // Per-pixel lighting applies to lit, Gouraud-shaded, filled draws; the vertex colours
    // are still computed, for what is drawn otherwise (flat triangles, lines, points).
    // (Not with texture stages, fog, the alpha or stencil test: those pixels take the vertex colours.)
    const bool perPixel = perPixelLighting_ && call.key.stageCount == 0 && !call.key.fog && !call.output.alphaTest &&
                          !call.output.stencilEnable && call.key.lighting && !call.key.transformed && call.key.hasNormal &&
                          call.output.shade != D3DSHADE_FLAT && call.output.fill == D3DFILL_SOLID;
    processed_.resize(call.vertexCount);
    const VertexRoutine &routine = vertices_.run(call.key, *call.constants, call.layout,
                                                 VertexInput{base, call.stream.stride, call.vertexCount},
                                                 processed_.data(), perPixel, &pool_);
    stats_.vertices += call.vertexCount;

    // 2. Primitive assembly in local vertex numbers (0 = minIndex).
    const uint32_t indexCount = uint32_t(verticesFor(call.primitive, call.primitiveCount));
    indices_.resize(indexCount);
    // In parallel: the many-lights scene's 1.2 million indices were a millisecond with the
    // other thread idle. The shift is added modulo 2^32 (every result is in range: the
    // device checked the draw's indices), which the compiler puts on vectors.
    uint32_t *out = indices_.data();
    if (call.indexed) {
        const uint8_t *idx = call.indices.data;
        if (call.indices.buffer) idx = static_cast<CpuBuffer *>(call.indices.buffer)->data();
        const uint32_t shift = uint32_t(call.baseVertex) - call.minIndex;
        const bool index32 = call.indices.index32;
        pool_.forRanges(indexCount, kParallelIndices, 1, [&](uint32_t begin, uint32_t end) {
            if (index32) {
                const uint32_t *p = reinterpret_cast<const uint32_t *>(idx) + call.startIndex;
                for (uint32_t i = begin; i < end; ++i) out[i] = p[i] + shift;
            } else {
                const uint16_t *p = reinterpret_cast<const uint16_t *>(idx) + call.startIndex;
                for (uint32_t i = begin; i < end; ++i) out[i] = p[i] + shift;
            }
        });
    } else {
        for (uint32_t i = 0; i < indexCount; ++i) out[i] = i;
    }

    // 3. Clip, set up and rasterise.
    viewport_ = call.output.viewport;
    clipper_.setViewport(float(viewport_.Width), float(viewport_.Height));
    clipper_.setUserPlanes(call.key.clipPlanes, call.constants->clipPlanes);
    texCoords_ = call.key.stageCount > 0;
    surfaces_ = perPixel;
    const bool triangles = call.primitive == D3DPT_TRIANGLELIST || call.primitive == D3DPT_TRIANGLESTRIP ||
                           call.primitive == D3DPT_TRIANGLEFAN;
    if (triangles) projectVertices(call);
    // The stage path writes pixels one at a time, through the stencil test too.
    const bool staged = call.key.stageCount > 0 || call.output.alphaTest || call.key.fog || call.output.stencilEnable;
    if (!rasterizer_.begin(call.output, rt, ds, call.occlusionCounter, perPixel ? &routine : nullptr, call.constants,
                           staged ? &call : nullptr))
        return;
    const uint32_t *ix = indices_.data();
    const uint32_t n = call.primitiveCount;
    stats_.primitives += n;
    // Large filled triangle draws are set up by every thread, each a run of the triangles
    // into a part of its own (the rasteriser draws the parts in order: the same picture).
    if (triangles && call.output.fill == D3DFILL_SOLID && n >= kTrianglesForWorkers && pool_.threadCount() > 1) {
        const unsigned parts = pool_.threadCount();
        rasterizer_.setParts(parts);
        pool_.forEach(parts, [&](unsigned part) {
            const uint32_t first = uint32_t(uint64_t(n) * part / parts), last = uint32_t(uint64_t(n) * (part + 1) / parts);
            rasterizer_.reserve(part, last - first);
            for (uint32_t i = first; i < last; ++i) triangleOf(call, ix, i, part);
        });
        rasterizer_.end();
        return;
    }
    switch (call.primitive) {
    case D3DPT_POINTLIST:
        sizePoints(call, base);
        for (uint32_t i = 0; i < n; ++i) point(call, ix[i]);
        break;
    case D3DPT_LINELIST:
        for (uint32_t i = 0; i < n; ++i) line(call, ix[2 * i], ix[2 * i + 1]);
        break;
    case D3DPT_LINESTRIP:
        for (uint32_t i = 0; i < n; ++i) line(call, ix[i], ix[i + 1]);
        break;
    case D3DPT_TRIANGLELIST:
    case D3DPT_TRIANGLESTRIP:
    case D3DPT_TRIANGLEFAN:
        rasterizer_.reserve(0, n);
        for (uint32_t i = 0; i < n; ++i) triangleOf(call, ix, i, 0);
        break;
    default:
        break;
    }
    rasterizer_.end();
}

} // namespace d3d9emu::backend::cpu
