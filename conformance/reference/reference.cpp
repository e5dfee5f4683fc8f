// The reference: D3D9's fixed-function equations and rasterisation rules, written out
// once more, simply and in double precision, from the documentation (Microsoft's
// "Mathematics of Lighting", "Rasterization Rules", the render-state pages) and the
// project's stated choices where the documentation is silent (README.md, "Behaviour where
// the documentation is silent"). It includes nothing of the library.
//
// Choices of the library that the reference follows because D3D9 leaves them open:
//  - 8-bit sub-pixel precision: screen positions are rounded to 1/256 pixel before the
//    edge tests;
//  - colours are interpolated perspective-correctly; depth linearly in screen space;
//  - strip triangle i is (i, i+2, i+1) for odd i and fan triangle i is (i+1, i+2, 0), so
//    the first vertex of each (the flat-shading one) is the one D3D9 names;
//  - primitives with a non-finite position are not drawn;
//  - LOCALVIEWER FALSE views along (0, 0, -1); specular needs N.L > 0 and N.H > 0 and a
//    half vector (|L + V|^2 >= 1e-6: a light exactly opposite the viewer gives none);
//    all-zero attenuation gives FLT_MAX;
//  - a triangle of zero area on screen is not drawn in any fill mode;
//  - the pixel pipeline: the level of detail is log2 of the larger screen-space
//    derivative length of the texel coordinates, exact at the pixel centre; it is
//    clamped to [max(MAXMIPLEVEL, the texture's LOD), levels - 1] (without mip filtering
//    to the LOD alone plus a quarter, which decides magnification, as a Vulkan sampler
//    would: Windows ignores MAXMIPLEVEL there, Wine's visual.c maxmip_test); point mip
//    filtering takes level ceil(lod + 0.5) - 1; every stage result is clamped to [0, 1];
//    MODULATEALPHA_ADDCOLOR and its three siblings, being colour operations, select ARG1
//    as alpha operations; a stage reading TEXTURE with no texture passes CURRENT on;
//    a bump-mapping stage writes no result (CURRENT and TEMP pass on as they came, its
//    alpha operation and RESULTARG unused: Windows, Wine's test_texture_blending); the
//    stage after a bump-mapping one keeps its level of detail;
//    texture coordinates are padded (u, 1, 0, 0), (u, v, 1, 0), (u, v, w, 1).
#include "reference/reference.h"
#include "reference/text.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace conformance {

namespace {

struct V3 {
    double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 normalized(V3 a)
{
    const double l = std::sqrt(dot(a, a));
    return l > 0 ? a * (1.0 / l) : V3{};
}

// Row vectors, as D3D: p' = p M.
void multiply(const double a[16], const double b[16], double out[16])
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a[r * 4 + k] * b[k * 4 + c];
            out[r * 4 + c] = s;
        }
}

void transform(const double p[4], const double m[16], double out[4])
{
    for (int c = 0; c < 4; ++c) out[c] = p[0] * m[c] + p[1] * m[4 + c] + p[2] * m[8 + c] + p[3] * m[12 + c];
}

bool invert(const double m[16], double out[16]);

// The normal matrix of m (row vectors: n' = n * N): the upper 3x3 of the transpose of m's 4x4
// inverse; a singular m stands for its own inverse, as on Windows (Wine's visual.c
// lighting_test: a singular world matrix still lights, a non-affine one can zero the normal).
void normalMatrix(const double m[16], double out[9])
{
    double inv[16];
    const double *use = invert(m, inv) ? inv : m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[r * 3 + c] = use[c * 4 + r];
}

// TEXTURETRANSFORMFLAGS' count; PROJECTED without a count of 1 to 4 counts the vertex's own
// coordinates, as on Windows (Wine's texture_transform_flags_test).
uint32_t transformCount(const Scene &s, int stage)
{
    const uint32_t flags = s.stageState(size_t(stage), "TEXTURETRANSFORMFLAGS", 0), count = flags & 0xFF;
    const bool generated = (s.stageState(size_t(stage), "TEXCOORDINDEX", uint32_t(stage)) >> 16) != 0;
    return (flags & 256) && (count < 1 || count > 4) && !generated ? uint32_t(s.texCoords) : count;
}

Rgba unpack(uint32_t c)
{
    return {((c >> 16) & 0xFF) / 255.0, ((c >> 8) & 0xFF) / 255.0, (c & 0xFF) / 255.0, (c >> 24) / 255.0};
}

double clamp01(double v) { return v > 0 ? (v < 1 ? v : 1) : 0; } // NaN -> 0

double bitsToFloat(uint32_t b)
{
    float f;
    std::memcpy(&f, &b, 4);
    return f;
}

constexpr int kStages = 8;

double fogFactor(const Scene &s, uint32_t mode, double d)
{
    const double start = bitsToFloat(s.state("FOGSTART", 0)), end = bitsToFloat(s.state("FOGEND", 0x3F800000));
    const double density = bitsToFloat(s.state("FOGDENSITY", 0x3F800000));
    double f = 1;
    if (mode == 3) f = end != start ? (end - d) / (end - start) : 0; // start == end: all fog (Windows)
    else if (mode == 1) f = std::exp(-density * d);
    else if (mode == 2) f = std::exp(-(density * d) * (density * d));
    return clamp01(f);
}

// A vertex after the vertex pipeline: clip-space position, its two colours (the vertex
// fog factor in the specular alpha) and each stage's texture coordinates.
struct Lit {
    double clip[4];
    double color[8]; // diffuse rgba, specular rgba
    double tex[kStages][4];
    double planeDistance[6]; // to each user clip plane, in world space (>= 0: kept)
    double pointSize;        // a point's side in pixels
};

// A point size clamped to [POINTSIZE_MIN, POINTSIZE_MAX] and the caps' 64; NaN: the minimum.
double clampedPointSize(const Scene &s, double size)
{
    const double lo = bitsToFloat(s.state("POINTSIZE_MIN", 0x3F800000));
    const double hi = std::min(64.0, bitsToFloat(s.state("POINTSIZE_MAX", 0x42800000)));
    if (!(size >= lo)) size = lo;
    return size > hi ? hi : size;
}

struct Pipeline {
    const Scene &s;
    double wv[16], wvp[16], nm[9];
    std::vector<const Light *> active;

    Pipeline(const Scene &scene, const std::vector<Light> &lights) : s(scene)
    {
        multiply(s.world, s.view, wv);
        multiply(wv, s.projection, wvp);
        normalMatrix(wv, nm);
        // The lowest 8 enabled indices; a light of an undefined type takes a place and lights nothing.
        std::vector<const Light *> enabled;
        for (const Light &l : lights)
            if (l.enabled) enabled.push_back(&l);
        std::sort(enabled.begin(), enabled.end(), [](const Light *a, const Light *b) { return a->index < b->index; });
        for (size_t i = 0; i < enabled.size() && i < 8; ++i) active.push_back(enabled[i]);
    }

    Rgba source(uint32_t which, const Rgba &material, const Vertex &v) const
    {
        if (!s.state("COLORVERTEX", 1)) return material;
        if (which == 1 && s.hasDiffuse) return unpack(v.diffuse);
        if (which == 2 && s.hasSpecular) return unpack(v.specular);
        return material;
    }

    Lit run(const Vertex &v) const
    {
        Lit out = light(v);
        clipDistances(v, out.planeDistance);
        out.pointSize = pointSize(v);
        for (int st = 0; st < kStages; ++st) coordinates(v, st, out.tex[st]);
        const uint32_t vertexFog = s.state("FOGVERTEXMODE", 0), tableFog = s.state("FOGTABLEMODE", 0);
        if (!s.transformed && s.state("FOGENABLE", 0) && tableFog == 0 && vertexFog >= 1 && vertexFog <= 3) {
            const double p[4] = {v.position[0], v.position[1], v.position[2], 1.0};
            double c[4];
            transform(p, wv, c);
            // The depth's absolute value, as Windows takes it (Wine's test_negative_fixedfunction_fog).
            const double d = s.state("RANGEFOGENABLE", 0) ? std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) : std::fabs(c[2]);
            out.color[7] = fogFactor(s, vertexFog, d);
        }
        return out;
    }

    // D3D9's point size: the vertex's PSIZE or D3DRS_POINTSIZE; with POINTSCALEENABLE (not for
    // pre-transformed vertices) times the viewport height and sqrt(1 / (A + B d + C d^2)), d the
    // eye distance; clamped to [POINTSIZE_MIN, POINTSIZE_MAX] and the caps' 64, NaN to the minimum.
    double pointSize(const Vertex &v) const
    {
        double size = s.hasPointSize ? v.pointSize : bitsToFloat(s.state("POINTSIZE", 0x3F800000));
        if (s.state("POINTSCALEENABLE", 0) && !s.transformed) {
            const V3 c = cameraPosition(v);
            const double d = std::sqrt(dot(c, c));
            const double a = bitsToFloat(s.state("POINTSCALE_A", 0x3F800000)), b = bitsToFloat(s.state("POINTSCALE_B", 0)),
                         cc = bitsToFloat(s.state("POINTSCALE_C", 0));
            size = s.height * size * std::sqrt(1 / (a + b * d + cc * d * d));
        }
        return clampedPointSize(s, size);
    }

    V3 cameraPosition(const Vertex &v) const
    {
        const double p[4] = {v.position[0], v.position[1], v.position[2], 1.0};
        double c[4];
        transform(p, wv, c);
        return {c[0], c[1], c[2]};
    }

    // The vertex's normal in camera space (normalised with NORMALIZENORMALS).
    V3 cameraNormal(const Vertex &v) const
    {
        const V3 n{v.normal[0] * nm[0] + v.normal[1] * nm[3] + v.normal[2] * nm[6],
                   v.normal[0] * nm[1] + v.normal[1] * nm[4] + v.normal[2] * nm[7],
                   v.normal[0] * nm[2] + v.normal[1] * nm[5] + v.normal[2] * nm[8]};
        return s.state("NORMALIZENORMALS", 0) ? normalized(n) : n;
    }

    // A stage's coordinates: the vertex's set 0, padded as D3D9 pads it, or generated in
    // camera space; then through D3DTS_TEXTURE0 (stage 0's matrix) when TEXTURETRANSFORMFLAGS counts.
    void coordinates(const Vertex &v, int stage, double out[4]) const
    {
        const uint32_t tci = s.stageState(size_t(stage), "TEXCOORDINDEX", uint32_t(stage));
        const uint32_t gen = s.transformed ? 0 : tci >> 16;
        double t[4] = {0, 0, 0, 0};
        if (gen == 0) {
            if ((tci & 0xFFFF) == 0 && s.texCoords > 0) {
                for (int i = 0; i < s.texCoords; ++i) t[i] = v.tex[i];
                if (s.texCoords < 4) t[s.texCoords] = 1;
            }
        } else {
            const V3 cam = cameraPosition(v);
            const V3 n = s.hasNormal ? cameraNormal(v) : V3{};
            const V3 e = s.state("LOCALVIEWER", 1) ? normalized(cam) : V3{0, 0, 1};
            const V3 r = e - n * (2 * dot(e, n));
            if (gen == 1) t[0] = n.x, t[1] = n.y, t[2] = n.z, t[3] = 1;
            else if (gen == 2) t[0] = cam.x, t[1] = cam.y, t[2] = cam.z, t[3] = 1;
            else if (gen == 3) t[0] = r.x, t[1] = r.y, t[2] = r.z, t[3] = 1;
            else {
                const double m = 2 * std::sqrt(r.x * r.x + r.y * r.y + (1 - r.z) * (1 - r.z));
                t[0] = m > 0 ? r.x / m + 0.5 : 0.5, t[1] = m > 0 ? r.y / m + 0.5 : 0.5, t[2] = 0, t[3] = 1;
            }
        }
        // COUNT1 alone is no transform, and COUNTn leaves the output's components from n on
        // 0, as Windows' drivers (Nvidia's; Wine's texture_transform_flags_test) do.
        const uint32_t flags = s.stageState(size_t(stage), "TEXTURETRANSFORMFLAGS", 0), count = transformCount(s, stage);
        if (!s.transformed && count >= 1 && count <= 4 && flags != 1) {
            transform(t, s.textureMatrix, out);
            for (uint32_t k = count; k < 4; ++k) out[k] = 0;
        } else {
            std::copy(t, t + 4, out);
        }
    }

    // D3D9's fixed-function clip planes are in world space: the distance of the vertex's
    // world position to each enabled one (with CLIPPING on, for vertices not pre-transformed).
    void clipDistances(const Vertex &v, double out[6]) const
    {
        const uint32_t enabled = s.transformed || !s.state("CLIPPING", 1) ? 0 : s.state("CLIPPLANEENABLE", 0);
        const double p[4] = {v.position[0], v.position[1], v.position[2], 1.0};
        double w[4];
        transform(p, s.world, w);
        for (size_t i = 0; i < 6; ++i) {
            out[i] = 1.0;
            if (!(enabled & (1u << i)) || i >= s.clipPlanes.size()) continue;
            const std::array<double, 4> &q = s.clipPlanes[i];
            out[i] = q[0] * w[0] + q[1] * w[1] + q[2] * w[2] + q[3] * w[3];
        }
    }

    Lit light(const Vertex &v) const
    {
        Lit out{};
        const Rgba vd = s.hasDiffuse ? unpack(v.diffuse) : Rgba{1, 1, 1, 1};
        const Rgba vs = s.hasSpecular ? unpack(v.specular) : Rgba{0, 0, 0, 0};
        if (s.transformed) {
            std::copy(v.position, v.position + 4, out.clip); // screen x, y, z and rhw
            const double c[8] = {vd.r, vd.g, vd.b, vd.a, vs.r, vs.g, vs.b, vs.a};
            std::copy(c, c + 8, out.color);
            return out;
        }
        const double p[4] = {v.position[0], v.position[1], v.position[2], 1.0};
        transform(p, wvp, out.clip);
        if (!s.state("LIGHTING", 1)) {
            const double c[8] = {vd.r, vd.g, vd.b, vd.a, vs.r, vs.g, vs.b, vs.a};
            std::copy(c, c + 8, out.color);
            return out;
        }
        const V3 cam = cameraPosition(v);
        const V3 n = cameraNormal(v);
        const bool specularOn = s.state("SPECULARENABLE", 0) != 0;
        const bool localViewer = s.state("LOCALVIEWER", 1) != 0;
        double ambient[3] = {0, 0, 0}, diffuse[3] = {0, 0, 0}, specular[4] = {0, 0, 0, 0};
        for (const Light *l : active) {
            if (l->type < 1 || l->type > 3) continue;
            V3 toLight;
            double atten = 1;
            if (l->type == 3) {
                toLight = normalized(toCamera(V3{-l->direction[0], -l->direction[1], -l->direction[2]}));
            } else {
                // Light positions and directions are given in world space; lighting is in camera space.
                const double lp4[4] = {l->position[0], l->position[1], l->position[2], 1.0};
                double lc[4];
                transform(lp4, s.view, lc);
                const V3 d = V3{lc[0], lc[1], lc[2]} - cam;
                const double dist = std::sqrt(dot(d, d));
                toLight = normalized(d);
                const double denominator = l->attenuation[0] + l->attenuation[1] * dist + l->attenuation[2] * dist * dist;
                atten = std::min(1.0 / denominator, double(FLT_MAX));
                if (!(dist <= l->range)) atten = 0;
                if (l->type == 2) {
                    const V3 axis = normalized(toCamera(V3{l->direction[0], l->direction[1], l->direction[2]}));
                    const double rho = dot(toLight * -1.0, axis);
                    const double ct = std::cos(l->theta / 2), cp = std::cos(l->phi / 2);
                    double spot;
                    if (rho > ct) spot = 1;
                    else if (rho <= cp) spot = 0;
                    else spot = std::pow((rho - cp) / (ct - cp), l->falloff);
                    atten *= spot;
                }
            }
            ambient[0] += atten * l->ambient.r, ambient[1] += atten * l->ambient.g, ambient[2] += atten * l->ambient.b;
            if (!s.hasNormal) continue;
            const double ndotl = dot(n, toLight);
            if (!(ndotl > 0)) continue;
            diffuse[0] += ndotl * atten * l->diffuse.r;
            diffuse[1] += ndotl * atten * l->diffuse.g;
            diffuse[2] += ndotl * atten * l->diffuse.b;
            if (!specularOn) continue;
            const V3 toViewer = localViewer ? normalized(cam * -1.0) : V3{0, 0, -1};
            const V3 h = toLight + toViewer;
            if (!(dot(h, h) >= 1e-6)) continue;
            const double ndoth = dot(n, normalized(h));
            if (!(ndoth > 0)) continue;
            const double sp = std::pow(ndoth, s.material.power) * atten;
            specular[0] += sp * l->specular.r, specular[1] += sp * l->specular.g;
            specular[2] += sp * l->specular.b, specular[3] += sp * l->specular.a;
        }
        const Rgba cd = source(s.state("DIFFUSEMATERIALSOURCE", 1), s.material.diffuse, v);
        const Rgba ca = source(s.state("AMBIENTMATERIALSOURCE", 0), s.material.ambient, v);
        const Rgba cs = source(s.state("SPECULARMATERIALSOURCE", 2), s.material.specular, v);
        const Rgba ce = source(s.state("EMISSIVEMATERIALSOURCE", 0), s.material.emissive, v);
        const Rgba ga = unpack(s.state("AMBIENT", 0));
        const double cdv[3] = {cd.r, cd.g, cd.b}, cav[3] = {ca.r, ca.g, ca.b}, cev[3] = {ce.r, ce.g, ce.b};
        const double csv[4] = {cs.r, cs.g, cs.b, cs.a}, gav[3] = {ga.r, ga.g, ga.b};
        for (int c = 0; c < 3; ++c) out.color[c] = clamp01(cev[c] + cav[c] * (gav[c] + ambient[c]) + cdv[c] * diffuse[c]);
        out.color[3] = clamp01(cd.a);
        for (int c = 0; c < 4; ++c) out.color[4 + c] = specularOn ? clamp01(csv[c] * specular[c]) : 0;
        return out;
    }

    // A world-space direction in camera space: the view matrix without its translation.
    V3 toCamera(V3 d) const
    {
        return {d.x * s.view[0] + d.y * s.view[4] + d.z * s.view[8], d.x * s.view[1] + d.y * s.view[5] + d.z * s.view[9],
                d.x * s.view[2] + d.y * s.view[6] + d.z * s.view[10]};
    }
};

// Edge functions of snapped positions: products of two 1/256-pixel differences need more than
// 64 bits once a vertex lies a few million pixels away.
using Wide = __int128;

// A vertex on the screen: position snapped to 1/256 pixel, depth, 1/w, colours.
struct Screen {
    int64_t x, y; // in 1/256 pixel
    double fx, fy, z, rhw;
    double color[8];
    double tex[kStages][4];
};

// What the pixel pipeline takes at one pixel.
struct Fragment {
    double z = 0, w = 1;   // depth, and the eye distance 1/rhw (table fog)
    double color[8] = {0}; // interpolated diffuse and specular
    double u[kStages] = {0}, v[kStages] = {0}, lod[kStages] = {0};
    int face[kStages] = {0}; // a cube texture's face, (u, v) on it
    double r[kStages] = {0}; // a volume's third coordinate
    bool ccw = false;      // of a counter-clockwise triangle
};

// --- Textures: D3D9's texel addressing and filters ----------------------------------------

int64_t addressTexel(uint32_t mode, int64_t i, int64_t n)
{
    switch (mode) {
    case 2: { const int64_t m = ((i % (2 * n)) + 2 * n) % (2 * n); return m < n ? m : 2 * n - 1 - m; } // MIRROR
    case 3: return std::clamp<int64_t>(i, 0, n - 1);                                                // CLAMP
    case 4: return i < 0 || i >= n ? -1 : i;                                                         // BORDER
    case 5: return std::clamp<int64_t>(i < 0 ? -i - 1 : i, 0, n - 1);                                // MIRRORONCE
    default: return ((i % n) + n) % n;                                                               // WRAP
    }
}

// A cube map's face and coordinates in [0, 1] for a direction, by D3D9's face table: the
// largest component picks the face (x, then y, then z on ties).
struct CubeAt {
    int face;
    double u, v;
};

CubeAt cubeAt(double x, double y, double z)
{
    const double ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
    if (!(std::max({ax, ay, az}) > 0) || !std::isfinite(ax + ay + az)) return {ax >= ay && ax >= az ? 0 : ay >= az ? 2 : 4, 0.5, 0.5};
    auto at = [](int face, double sc, double tc, double ma) { return CubeAt{face, (sc / ma + 1) / 2, (tc / ma + 1) / 2}; };
    if (ax >= ay && ax >= az) return x >= 0 ? at(0, -z, -y, ax) : at(1, z, -y, ax);
    if (ay >= az) return y >= 0 ? at(2, x, z, ay) : at(3, x, -z, ay);
    return z >= 0 ? at(4, x, -y, az) : at(5, -x, -y, az);
}

// `ref`: a depth texture's reference depth, which each texel answers (1 where it is at most
// the texel's depth: D3D9's drivers' fixed-function shadow test, before filtering).
Rgba texelAt(const Scene &s, const Texture &t, int level, int64_t x, int64_t y, int face = 0, int64_t z = 0,
             double ref = 0)
{
    const int64_t w = std::max(1, t.width >> level), h = std::max(1, t.height >> level);
    // (A cube's face is addressed as a 2D texture: D3D9 filters within the face.)
    const int64_t ax = addressTexel(s.samplerState(size_t(t.stage), "ADDRESSU", 1), x, w);
    const int64_t ay = addressTexel(s.samplerState(size_t(t.stage), "ADDRESSV", 1), y, h);
    const int64_t az = t.depth ? addressTexel(s.samplerState(size_t(t.stage), "ADDRESSW", 1), z, std::max(1, t.depth >> level)) : 0;
    const bool depth = t.depthFormat();
    const double r = ref >= 0 ? std::min(ref, 1.0) : 0.0; // NaN as 0
    auto compared = [&](double texelDepth) {
        const double pass = r <= texelDepth ? 1.0 : 0.0;
        return Rgba{pass, pass, pass, pass};
    };
    if (ax < 0 || ay < 0 || az < 0) {
        const Rgba border = unpack(s.samplerState(size_t(t.stage), "BORDERCOLOR", 0));
        return depth ? compared(border.r) : border;
    }
    const uint32_t v = t.levels[size_t(face) * t.levelCount() + size_t(level)][size_t((az * h + ay) * w + ax)];
    if (depth) return compared(double(v) / 16777215.0);
    if (t.format == "V8U8" || t.format == "X8L8V8U8") { // signed du, dv (-128 reads as -1) and luminance
        auto snorm = [](uint32_t byte) { return std::max(-1.0, double(int8_t(uint8_t(byte))) / 127.0); };
        return {snorm(v & 0xFF), snorm((v >> 8) & 0xFF), t.format == "V8U8" ? 1.0 : ((v >> 16) & 0xFF) / 255.0, 1.0};
    }
    if (t.format == "L8") return {(v & 0xFF) / 255.0, (v & 0xFF) / 255.0, (v & 0xFF) / 255.0, 1.0};
    return unpack(v);
}

int64_t floorIndex(double x) { return std::isfinite(x) ? int64_t(std::floor(std::clamp(x, -1e9, 1e9))) : 0; }

Rgba filterLevel(const Scene &s, const Texture &t, int level, bool linear, double u, double v, int face, double r)
{
    const int64_t w = std::max(1, t.width >> level), h = std::max(1, t.height >> level);
    const double x = u * w, y = v * h;
    if (t.depth) { // a volume: the nearest texel, or the eight around the point
        const double z = r * std::max(1, t.depth >> level);
        if (!linear) return texelAt(s, t, level, floorIndex(x), floorIndex(y), 0, floorIndex(z));
        const double f[3] = {x - 0.5, y - 0.5, z - 0.5};
        int64_t i0[3];
        double a[3];
        for (int k = 0; k < 3; ++k) i0[k] = floorIndex(f[k]), a[k] = std::isfinite(f[k]) ? f[k] - std::floor(f[k]) : 0;
        Rgba sum;
        for (int corner = 0; corner < 8; ++corner) {
            double weight = 1;
            int64_t at[3];
            for (int k = 0; k < 3; ++k) {
                const bool up = (corner >> k) & 1;
                at[k] = i0[k] + up;
                weight *= up ? a[k] : 1 - a[k];
            }
            const Rgba c = texelAt(s, t, level, at[0], at[1], 0, at[2]);
            sum = {sum.r + c.r * weight, sum.g + c.g * weight, sum.b + c.b * weight, sum.a + c.a * weight};
        }
        return sum;
    }
    if (!linear) return texelAt(s, t, level, floorIndex(x), floorIndex(y), face, 0, r);
    const double fx = x - 0.5, fy = y - 0.5;
    const int64_t x0 = floorIndex(fx), y0 = floorIndex(fy);
    const double ax = std::isfinite(fx) ? fx - std::floor(fx) : 0, ay = std::isfinite(fy) ? fy - std::floor(fy) : 0;
    const Rgba a = texelAt(s, t, level, x0, y0, face, 0, r), b = texelAt(s, t, level, x0 + 1, y0, face, 0, r);
    const Rgba c = texelAt(s, t, level, x0, y0 + 1, face, 0, r), d = texelAt(s, t, level, x0 + 1, y0 + 1, face, 0, r);
    auto mix = [&](double p, double q, double r, double z) { return (p * (1 - ax) + q * ax) * (1 - ay) + (r * (1 - ax) + z * ax) * ay; };
    return {mix(a.r, b.r, c.r, d.r), mix(a.g, b.g, c.g, d.g), mix(a.b, b.b, c.b, d.b), mix(a.a, b.a, c.a, d.a)};
}

Rgba sample(const Scene &s, const Texture &t, double u, double v, double lod, int face, double r)
{
    const size_t st = size_t(t.stage);
    const int last = int(t.levelCount()) - 1;
    const uint32_t mip = s.samplerState(st, "MIPFILTER", 0);
    // SetLOD's level and MAXMIPLEVEL, the larger; without mip filtering the LOD alone.
    const double maxMip = mip != 0 ? s.samplerState(st, "MAXMIPLEVEL", 0) : 0;
    const double base = std::min<double>(std::max<double>(maxMip, t.lod), last);
    const bool mips = mip != 0 && last > 0;
    double l = lod + bitsToFloat(s.samplerState(st, "MIPMAPLODBIAS", 0));
    if (std::isnan(l)) l = 0;
    l = std::clamp(l, base, mips ? double(last) : base + 0.25);
    const uint32_t filter = s.samplerState(st, l <= 0 ? "MAGFILTER" : "MINFILTER", 1);
    const bool linear = filter >= 2; // LINEAR and ANISOTROPIC (and the rest) filter linearly
    if (!mips) return filterLevel(s, t, int(base), linear, u, v, face, r);
    if (mip == 1) return filterLevel(s, t, std::min(last, int(std::max(0.0, std::ceil(l + 0.5) - 1))), linear, u, v, face, r);
    const int d = std::min(last, int(std::floor(l)));
    const double f = l - d;
    Rgba a = filterLevel(s, t, d, linear, u, v, face, r);
    if (d < last && f > 0) {
        const Rgba b = filterLevel(s, t, d + 1, linear, u, v, face, r);
        a = {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, a.a + (b.a - a.a) * f};
    }
    return a;
}

// The texture bound to a stage, or null.
const Texture *stageTexture(const Scene &s, int stage)
{
    const Texture *texture = nullptr;
    for (const Texture &t : s.textures)
        if (t.stage == stage) texture = &t;
    return texture;
}

// --- The texture stages ---------------------------------------------------------------------

struct Color4d {
    double c[4] = {0, 0, 0, 0};
};

// One stage's operation on the four channels (the caller keeps the ones it needs).
Color4d operate(uint32_t op, const Color4d &a1, const Color4d &a2, const Color4d &a0, double blendAlpha)
{
    Color4d r;
    for (int ch = 0; ch < 4; ++ch) {
        const double x = a1.c[ch], y = a2.c[ch], z = a0.c[ch];
        double v;
        switch (op) {
        case 3: v = y; break;                                    // SELECTARG2
        case 4: v = x * y; break;                                // MODULATE
        case 5: v = 2 * x * y; break;                            // MODULATE2X
        case 6: v = 4 * x * y; break;                            // MODULATE4X
        case 7: v = x + y; break;                                // ADD
        case 8: v = x + y - 0.5; break;                          // ADDSIGNED
        case 9: v = 2 * (x + y - 0.5); break;                    // ADDSIGNED2X
        case 10: v = x - y; break;                               // SUBTRACT
        case 11: v = x + y - x * y; break;                       // ADDSMOOTH
        case 12: case 13: case 14: case 16: v = x * blendAlpha + y * (1 - blendAlpha); break; // BLEND*ALPHA
        case 15: v = x + y * (1 - blendAlpha); break;            // BLENDTEXTUREALPHAPM
        case 18: v = x + a1.c[3] * y; break;                     // MODULATEALPHA_ADDCOLOR
        case 19: v = x * y + a1.c[3]; break;                     // MODULATECOLOR_ADDALPHA
        case 20: v = (1 - a1.c[3]) * y + x; break;               // MODULATEINVALPHA_ADDCOLOR
        case 21: v = (1 - x) * y + a1.c[3]; break;               // MODULATEINVCOLOR_ADDALPHA
        case 24: v = 4 * ((a1.c[0] - 0.5) * (a2.c[0] - 0.5) + (a1.c[1] - 0.5) * (a2.c[1] - 0.5) +
                          (a1.c[2] - 0.5) * (a2.c[2] - 0.5));
            break;                                               // DOTPRODUCT3
        case 25: v = z + x * y; break;                           // MULTIPLYADD
        case 26: v = z * x + (1 - z) * y; break;                 // LERP
        default: v = x; break;                                   // SELECTARG1
        }
        r.c[ch] = clamp01(v);
    }
    return r;
}

Color4d toColor(const Rgba &c) { return {{c.r, c.g, c.b, c.a}}; }

// The cascade, from the interpolated colours to the colour before specular and fog.
Color4d runStages(const Scene &s, Fragment f)
{
    double luminance = 1; // of a BUMPENVMAPLUMINANCE stage, for the next stage's texel
    bool scaleNext = false;
    const Color4d diffuse{{f.color[0], f.color[1], f.color[2], f.color[3]}};
    const Color4d specular{{f.color[4], f.color[5], f.color[6], f.color[7]}};
    const Color4d factor = toColor(unpack(s.state("TEXTUREFACTOR", 0xFFFFFFFF)));
    Color4d current = diffuse, temp;
    for (int st = 0; st < kStages; ++st) {
        const Texture *texture = stageTexture(s, st);
        uint32_t colorOp = s.stageState(size_t(st), "COLOROP", st == 0 ? 4 : 1);
        uint32_t alphaOp = s.stageState(size_t(st), "ALPHAOP", st == 0 ? 2 : 1);
        if (colorOp == 1 || colorOp > 26) break; // DISABLE ends the cascade
        uint32_t ca[3] = {s.stageState(size_t(st), "COLORARG1", 2), s.stageState(size_t(st), "COLORARG2", 1),
                          s.stageState(size_t(st), "COLORARG0", 1)};
        uint32_t aa[3] = {s.stageState(size_t(st), "ALPHAARG1", 2), s.stageState(size_t(st), "ALPHAARG2", 1),
                          s.stageState(size_t(st), "ALPHAARG0", 1)};
        if (alphaOp == 1 || alphaOp > 26) alphaOp = 2, aa[0] = 1; // alpha passes CURRENT on
        auto reads = [](uint32_t op, const uint32_t *args, uint32_t what) {
            const bool one = op != 3, two = op != 2, zero = op == 25 || op == 26;
            return (one && (args[0] & 15) == what) || (two && (args[1] & 15) == what) || (zero && (args[2] & 15) == what);
        };
        for (uint32_t *op : {&colorOp, &alphaOp}) {
            uint32_t *args = op == &colorOp ? ca : aa;
            const bool bump = *op == 22 || *op == 23, alpha = op == &alphaOp;
            if (*op == 17 || (bump && (alpha || !texture)) || (!texture && reads(*op, args, 2))) *op = 2, args[0] = 1;
        }
        Color4d texel;
        if (texture) texel = toColor(sample(s, *texture, f.u[st], f.v[st], f.lod[st], f.face[st], f.r[st]));
        if (scaleNext)
            for (int ch = 0; ch < 3; ++ch) texel.c[ch] *= luminance;
        scaleNext = false;
        if (colorOp == 22 || colorOp == 23) {
            // Bump mapping: (du, dv) through BUMPENVMAT moves the next stage's coordinates
            // (not its level of detail); the colour passes CURRENT on.
            auto m = [&](const char *name) { return bitsToFloat(s.stageState(size_t(st), name, 0)); };
            if (st + 1 < kStages) {
                f.u[st + 1] += texel.c[0] * m("BUMPENVMAT00") + texel.c[1] * m("BUMPENVMAT10");
                f.v[st + 1] += texel.c[0] * m("BUMPENVMAT01") + texel.c[1] * m("BUMPENVMAT11");
            }
            if (colorOp == 23) {
                luminance = clamp01(texel.c[2] * m("BUMPENVLSCALE") + m("BUMPENVLOFFSET"));
                scaleNext = true;
            }
            continue; // no result: CURRENT and TEMP pass on (Wine's test_texture_blending)
        }
        const Color4d constant = toColor(unpack(s.stageState(size_t(st), "CONSTANT", 0)));
        auto argument = [&](uint32_t a) {
            Color4d v;
            switch (a & 15) {
            case 0: v = diffuse; break;
            case 1: v = current; break;
            case 2: v = texel; break;
            case 3: v = factor; break;
            case 4: v = specular; break;
            case 5: v = temp; break;
            default: v = constant; break;
            }
            if (a & 0x20) v = Color4d{{v.c[3], v.c[3], v.c[3], v.c[3]}}; // ALPHAREPLICATE
            if (a & 0x10)                                                 // COMPLEMENT
                for (double &x : v.c) x = 1 - x;
            return v;
        };
        auto alphaFor = [&](uint32_t op) {
            return op == 12 ? diffuse.c[3] : op == 13 || op == 15 ? texel.c[3] : op == 14 ? factor.c[3] : current.c[3];
        };
        const Color4d colour = operate(colorOp, argument(ca[0]), argument(ca[1]), argument(ca[2]), alphaFor(colorOp));
        if (alphaOp >= 18 && alphaOp <= 21) alphaOp = 2; // colour-only operations select ARG1
        const Color4d alpha = operate(alphaOp, argument(aa[0]), argument(aa[1]), argument(aa[2]), alphaFor(alphaOp));
        Color4d result{{colour.c[0], colour.c[1], colour.c[2], colorOp == 24 ? colour.c[0] : alpha.c[3]}};
        if (s.stageState(size_t(st), "RESULTARG", 1) == 5) temp = result;
        else current = result;
    }
    return current;
}

// The colour written to an X8R8G8B8 target: diffuse plus specular when enabled, saturated,
// rounded to 8 bits.
uint32_t pixelOf(const double color[8], bool specular)
{
    auto byte = [](double v) { return uint32_t(std::floor(clamp01(v) * 255.0 + 0.5)); };
    return 0xFF000000u | byte(color[0] + (specular ? color[4] : 0)) << 16 |
           byte(color[1] + (specular ? color[5] : 0)) << 8 | byte(color[2] + (specular ? color[6] : 0));
}

bool compare(uint32_t func, uint32_t a, uint32_t b)
{
    switch (func) {
    case 1: return false;
    case 2: return a < b;
    case 3: return a == b;
    case 4: return a <= b;
    case 5: return a > b;
    case 6: return a != b;
    case 7: return a >= b;
    default: return true;
    }
}

uint32_t stencilOperation(uint32_t op, uint32_t v, uint32_t ref)
{
    switch (op) {
    case 2: return 0;
    case 3: return ref & 0xFF;
    case 4: return std::min(v + 1, 255u);
    case 5: return v ? v - 1 : 0;
    case 6: return ~v & 0xFF;
    case 7: return (v + 1) & 0xFF;
    case 8: return (v + 255) & 0xFF;
    default: return v;
    }
}

struct Target {
    const Scene &s;
    Image &image;
    std::vector<uint32_t> depth;  // D24
    std::vector<uint8_t> stencil; // cleared to 0
    Target(const Scene &scene, Image &img)
        : s(scene), image(img), depth(size_t(img.width) * img.height, 0xFFFFFF), stencil(depth.size(), 0)
    {
    }

    // The pixel pipeline after rasterisation: the stages, specular, fog, the alpha test,
    // the stencil and depth tests, then the write.
    void write(int x, int y, const Fragment &f)
    {
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
        const size_t i = size_t(y) * image.width + x;
        const Color4d c = runStages(s, f);
        double rgb[3];
        const bool specular = s.state("SPECULARENABLE", 0) != 0;
        for (int ch = 0; ch < 3; ++ch) rgb[ch] = clamp01(c.c[ch] + (specular ? f.color[4 + ch] : 0));
        if (s.state("FOGENABLE", 0)) {
            const uint32_t table = s.state("FOGTABLEMODE", 0);
            double factor = clamp01(f.color[7]);
            if (table >= 1 && table <= 3) {
                const double *p = s.projection;
                const bool wFog = !(p[3] == 0 && p[7] == 0 && p[11] == 0 && p[15] == 1);
                factor = fogFactor(s, table, wFog ? f.w : f.z);
            }
            const Rgba fog = unpack(s.state("FOGCOLOR", 0));
            const double fc[3] = {fog.r, fog.g, fog.b};
            for (int ch = 0; ch < 3; ++ch) rgb[ch] = factor * rgb[ch] + (1 - factor) * fc[ch];
        }
        auto byte = [](double v) { return uint32_t(std::floor(clamp01(v) * 255.0 + 0.5)); };
        if (s.state("ALPHATESTENABLE", 0) && !compare(s.state("ALPHAFUNC", 8), byte(c.c[3]), s.state("ALPHAREF", 0) & 0xFF))
            return;
        const uint32_t q = uint32_t(std::floor(clamp01(f.z) * 16777215.0 + 0.5));
        const bool depthOk = !s.state("ZENABLE", 1) || compare(s.state("ZFUNC", 4), q, depth[i]);
        if (s.state("STENCILENABLE", 0)) {
            const bool ccw = f.ccw && s.state("TWOSIDEDSTENCILMODE", 0);
            const std::string pre = ccw ? "CCW_STENCIL" : "STENCIL";
            const uint32_t ref = s.state("STENCILREF", 0) & 0xFF, mask = s.state("STENCILMASK", 0xFF) & 0xFF;
            const uint32_t writeMask = s.state("STENCILWRITEMASK", 0xFF) & 0xFF;
            const bool ok = compare(s.state(pre + "FUNC", 8), ref & mask, stencil[i] & mask);
            const uint32_t op = s.state(pre + (!ok ? "FAIL" : !depthOk ? "ZFAIL" : "PASS"), 1);
            stencil[i] = uint8_t((stencilOperation(op, stencil[i], ref) & writeMask) | (stencil[i] & ~writeMask));
            if (!ok) return;
        }
        if (!depthOk) return;
        if (s.state("ZENABLE", 1) && s.state("ZWRITEENABLE", 1)) depth[i] = q;
        const uint32_t alpha = s.probeAlpha ? byte(c.c[3]) : 0xFF; // (an X8R8G8B8 target otherwise)
        image.pixels[i] = alpha << 24 | byte(rgb[0]) << 16 | byte(rgb[1]) << 8 | byte(rgb[2]);
        image.covered[i] = 1;
    }
};

// A texture's size at level 0, for the level of detail; 0 without one.
void stageSize(const Scene &s, int stage, double &w, double &h)
{
    w = h = 0;
    for (const Texture &t : s.textures)
        if (t.stage == stage) w = t.width, h = t.height;
}

// A stage's sampling coordinates from its four: divided by the last counted one when
// PROJECTED (COUNT2 and up).
void project(const Scene &s, int stage, const double c[4], double &u, double &v, int &q)
{
    const uint32_t flags = s.stageState(size_t(stage), "TEXTURETRANSFORMFLAGS", 0);
    const uint32_t count = transformCount(s, stage);
    q = !s.transformed && (flags & 256) && count >= 2 && count <= 4 ? int(count) - 1 : -1;
    const double d = q >= 0 ? c[q] : 1;
    u = d != 0 ? c[0] / d : 0;
    v = d != 0 ? c[1] / d : 0;
}

// A stage's sampling coordinates (and level of detail) at a pixel from its interpolated
// four and their derivatives along x and y (null: lines and points, level 0). A cube
// texture's three, divided as `project` divides, name a direction: its face and (u, v) on
// it, the derivatives of (u, v) by a small step along each screen direction.
void stageCoords(const Scene &s, int st, const double c[4], const double *cx, const double *cy, Fragment &f)
{
    int q;
    project(s, st, c, f.u[st], f.v[st], q);
    double width, height;
    stageSize(s, st, width, height);
    const Texture *texture = stageTexture(s, st);
    double ux = 0, vx = 0, uy = 0, vy = 0, rx = 0, ry = 0;
    if (texture && texture->cube) {
        const double d = q >= 0 ? c[q] : 1;
        auto dir = [&](const double *step, double e, double out[3]) {
            for (int k = 0; k < 3; ++k) out[k] = d != 0 ? (c[k] + (step ? step[k] * e : 0)) / (d + (step && q >= 0 ? step[q] * e : 0)) : 0;
        };
        double p[3];
        dir(nullptr, 0, p);
        const CubeAt at = cubeAt(p[0], p[1], p[2]);
        f.face[st] = at.face, f.u[st] = at.u, f.v[st] = at.v;
        if (!cx) return;
        auto derivative = [&](const double *step, double &du, double &dv) {
            for (double e : {1e-4, -1e-4}) { // a step that stays on the face
                double n[3];
                dir(step, e, n);
                const CubeAt b = cubeAt(n[0], n[1], n[2]);
                if (b.face != at.face) continue;
                du = (b.u - at.u) / e, dv = (b.v - at.v) / e;
                return;
            }
        };
        derivative(cx, ux, vx);
        derivative(cy, uy, vy);
    } else {
        const double d = q >= 0 ? c[q] : 1;
        f.r[st] = d != 0 ? c[2] / d : 0;
        if (!cx) return;
        ux = cx[0], vx = cx[1], uy = cy[0], vy = cy[1], rx = cx[2], ry = cy[2];
        if (q >= 0 && c[q] != 0) {
            ux = (cx[0] - f.u[st] * cx[q]) / c[q], vx = (cx[1] - f.v[st] * cx[q]) / c[q];
            uy = (cy[0] - f.u[st] * cy[q]) / c[q], vy = (cy[1] - f.v[st] * cy[q]) / c[q];
            rx = (cx[2] - f.r[st] * cx[q]) / c[q], ry = (cy[2] - f.r[st] * cy[q]) / c[q];
        }
        if (!texture || !texture->depth) rx = ry = 0;
    }
    const double depth = texture && texture->depth ? texture->depth : 0;
    const double rho2 = std::max(ux * ux * width * width + vx * vx * height * height + rx * rx * depth * depth,
                                 uy * uy * width * width + vy * vy * height * height + ry * ry * depth * depth);
    f.lod[st] = rho2 > 0 ? 0.5 * std::log2(rho2) : -100;
}

bool toScreen(const Scene &s, const Lit &v, Screen &out)
{
    if (s.transformed) {
        // An rhw that is no positive number with a finite inverse interpolates as 1, as on
        // Windows (test_table_fog_zw draws rhw 0 with z fog).
        const double rhw = v.clip[3];
        out.fx = v.clip[0], out.fy = v.clip[1], out.z = v.clip[2], out.rhw = rhw > 0 && std::isfinite(1 / rhw) ? rhw : 1;
    } else {
        if (!(v.clip[3] > 0)) return false;
        const double inv = 1.0 / v.clip[3];
        out.fx = (1.0 + v.clip[0] * inv) * s.width * 0.5;
        out.fy = (1.0 - v.clip[1] * inv) * s.height * 0.5;
        out.z = v.clip[2] * inv;
        out.rhw = inv;
    }
    // 2^53 pixels keeps the snapped positions inside 64 bits and the edge products inside 128;
    // a vertex farther away than that is not drawn (no scene reaches it).
    constexpr double kFarthest = 9007199254740992.0;
    if (!(std::fabs(out.fx) < kFarthest && std::fabs(out.fy) < kFarthest && std::isfinite(out.z) && std::isfinite(out.rhw)))
        return false;
    out.x = std::llround(out.fx * 256.0);
    out.y = std::llround(out.fy * 256.0);
    std::copy(v.color, v.color + 8, out.color);
    std::memcpy(out.tex, v.tex, sizeof out.tex);
    return true;
}

// A point between two vertices, every value interpolated linearly in clip space.
Lit between(const Lit &a, const Lit &b, double t)
{
    Lit m;
    for (int k = 0; k < 4; ++k) m.clip[k] = a.clip[k] + (b.clip[k] - a.clip[k]) * t;
    for (int k = 0; k < 8; ++k) m.color[k] = a.color[k] + (b.color[k] - a.color[k]) * t;
    for (int st = 0; st < kStages; ++st)
        for (int k = 0; k < 4; ++k) m.tex[st][k] = a.tex[st][k] + (b.tex[st][k] - a.tex[st][k]) * t;
    for (int k = 0; k < 6; ++k) m.planeDistance[k] = a.planeDistance[k] + (b.planeDistance[k] - a.planeDistance[k]) * t;
    return m;
}

// Signed distance to clip plane k: D3D9's near (0 <= z) and far (z <= w), then the six user planes.
double planeDistance(const Lit &v, int k)
{
    return k == 0 ? v.clip[2] : k == 1 ? v.clip[3] - v.clip[2] : v.planeDistance[k - 2];
}

// Clips a polygon in clip space against the first `planes` of near, far and the user planes.
std::vector<Lit> clipPolygon(std::vector<Lit> poly, int planes)
{
    for (int plane = 0; plane < planes; ++plane) {
        auto dist = [plane](const Lit &v) { return planeDistance(v, plane); };
        std::vector<Lit> out;
        for (size_t i = 0; i < poly.size(); ++i) {
            const Lit &a = poly[i], &b = poly[(i + 1) % poly.size()];
            const double da = dist(a), db = dist(b);
            if (da >= 0) out.push_back(a);
            if ((da >= 0) != (db >= 0)) out.push_back(between(a, b, da / (da - db)));
        }
        poly = out;
    }
    return poly;
}

// A line cut to its part inside the user clip planes; false when none is left.
bool clipSegment(Lit &a, Lit &b)
{
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 6; ++k) {
        const double da = a.planeDistance[k], db = b.planeDistance[k];
        if (da < 0 && db < 0) return false;
        if (da >= 0 && db >= 0) continue;
        const double t = da / (da - db);
        if (da < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
    }
    if (!(t0 <= t1)) return false;
    const Lit a0 = a;
    if (t0 > 0) a = between(a0, b, t0);
    if (t1 < 1) b = between(a0, b, t1);
    return true;
}

bool insideUserPlanes(const Lit &v)
{
    for (double d : v.planeDistance)
        if (!(d >= 0)) return false;
    return true;
}

bool finite(const Lit &v)
{
    for (double c : v.clip)
        if (!std::isfinite(c)) return false;
    return true;
}

// Pixel centres at integers; the top-left rule on the snapped positions.
void fillTriangle(Target &t, const Screen &a, const Screen &b, const Screen &c)
{
    const Wide area = Wide(b.x - a.x) * (c.y - a.y) - Wide(b.y - a.y) * (c.x - a.x);
    if (area == 0) return;
    const Screen *v[3] = {&a, &b, &c};
    const bool ccw = area < 0; // (y down) counter-clockwise on screen
    if (area < 0) std::swap(v[1], v[2]); // interior on the positive side of every edge
    const Wide twice = area < 0 ? -area : area;
    // How each barycentric weight changes per pixel in x and in y.
    double dl[3][2];
    for (int k = 0; k < 3; ++k) {
        const Screen &p = *v[(k + 1) % 3], &q = *v[(k + 2) % 3];
        dl[k][0] = 256.0 * double(-(q.y - p.y)) / double(twice);
        dl[k][1] = 256.0 * double(q.x - p.x) / double(twice);
    }
    // DEPTHBIAS plus SLOPESCALEDEPTHBIAS times the larger depth slope.
    double zx = 0, zy = 0;
    for (int k = 0; k < 3; ++k) zx += dl[k][0] * v[k]->z, zy += dl[k][1] * v[k]->z;
    const double bias = bitsToFloat(t.s.state("DEPTHBIAS", 0)) +
                        bitsToFloat(t.s.state("SLOPESCALEDEPTHBIAS", 0)) * std::max(std::fabs(zx), std::fabs(zy));
    const int64_t minX = std::min({a.x, b.x, c.x}) / 256 - 1, maxX = std::max({a.x, b.x, c.x}) / 256 + 1;
    const int64_t minY = std::min({a.y, b.y, c.y}) / 256 - 1, maxY = std::max({a.y, b.y, c.y}) / 256 + 1;
    for (int64_t py = std::max<int64_t>(minY, 0); py <= std::min<int64_t>(maxY, t.image.height - 1); ++py)
        for (int64_t px = std::max<int64_t>(minX, 0); px <= std::min<int64_t>(maxX, t.image.width - 1); ++px) {
            const int64_t cx = px * 256, cy = py * 256;
            Wide e[3];
            bool inside = true;
            for (int k = 0; k < 3 && inside; ++k) {
                const Screen &p = *v[(k + 1) % 3], &q = *v[(k + 2) % 3]; // edge opposite vertex k
                const int64_t gx = -(q.y - p.y), gy = q.x - p.x;          // grows towards the interior
                e[k] = Wide(cx - p.x) * gx + Wide(cy - p.y) * gy;
                const bool topOrLeft = gx > 0 || (gx == 0 && gy > 0);
                inside = e[k] > 0 || (e[k] == 0 && topOrLeft);
            }
            if (!inside) continue;
            Fragment f;
            double l[3], w = 0;
            for (int k = 0; k < 3; ++k) l[k] = double(e[k]) / double(twice);
            for (int k = 0; k < 3; ++k) w += l[k] * v[k]->rhw;
            f.z = l[0] * v[0]->z + l[1] * v[1]->z + l[2] * v[2]->z + bias;
            f.w = w != 0 ? 1 / w : 0;
            f.ccw = ccw;
            for (int ch = 0; ch < 8; ++ch) {
                double sum = 0;
                for (int k = 0; k < 3; ++k) sum += l[k] * v[k]->rhw * v[k]->color[ch];
                f.color[ch] = w != 0 ? sum / w : 0;
            }
            // Texture coordinates, and their exact derivatives along x and y at the centre.
            for (int st = 0; st < kStages; ++st) {
                double width, height;
                stageSize(t.s, st, width, height);
                if (width == 0) continue;
                double c[4], cx[4], cy[4], wx = 0, wy = 0;
                for (int k = 0; k < 3; ++k) wx += dl[k][0] * v[k]->rhw, wy += dl[k][1] * v[k]->rhw;
                for (int comp = 0; comp < 4; ++comp) {
                    double n = 0, nx = 0, ny = 0;
                    for (int k = 0; k < 3; ++k) {
                        const double a = v[k]->rhw * v[k]->tex[st][comp];
                        n += l[k] * a, nx += dl[k][0] * a, ny += dl[k][1] * a;
                    }
                    c[comp] = w != 0 ? n / w : 0;
                    cx[comp] = w != 0 ? (nx - c[comp] * wx) / w : 0;
                    cy[comp] = w != 0 ? (ny - c[comp] * wy) / w : 0;
                }
                stageCoords(t.s, st, c, cx, cy, f);
            }
            t.write(int(px), int(py), f);
        }
}

// One pixel per step of the major axis whose pixel cell the segment enters, from the start
// (inclusive) to the end (exclusive; inclusive with LASTPIXEL).
void drawLine(Target &t, const Screen &a, const Screen &b, bool lastPixel)
{
    const double dx = b.fx - a.fx, dy = b.fy - a.fy;
    const bool xMajor = std::fabs(dx) >= std::fabs(dy);
    const double m0 = xMajor ? a.fx : a.fy, m1 = xMajor ? b.fx : b.fy, len = m1 - m0;
    if (len == 0) return;
    const double step = len > 0 ? 1 : -1;
    double first = len > 0 ? std::ceil(m0 - 0.5) : std::floor(m0 + 0.5);
    double last = len > 0 ? std::ceil(m1 - 0.5) - 1 : std::floor(m1 + 0.5) + 1;
    if (lastPixel) last += step;
    // Only the steps over the target are walked (the pixels are the same; a far end costs nothing).
    const double lo = -1, hi = xMajor ? t.image.width : t.image.height;
    first = step > 0 ? std::max(first, lo) : std::min(first, hi);
    last = step > 0 ? std::min(last, hi) : std::max(last, lo);
    if ((last - first) * step < 0) return;
    for (double m = first;; m += step) {
        const double s = (m - m0) / len;
        const double minor = xMajor ? a.fy + dy * s : a.fx + dx * s;
        const int px = int(xMajor ? m : std::floor(minor + 0.5)), py = int(xMajor ? std::floor(minor + 0.5) : m);
        const double r = a.rhw + (b.rhw - a.rhw) * s;
        Fragment f;
        for (int ch = 0; ch < 8; ++ch)
            f.color[ch] = r != 0 ? (a.color[ch] * a.rhw + (b.color[ch] * b.rhw - a.color[ch] * a.rhw) * s) / r : 0;
        for (int st = 0; st < kStages; ++st) {
            double c[4];
            for (int k = 0; k < 4; ++k)
                c[k] = r != 0 ? (a.tex[st][k] * a.rhw + (b.tex[st][k] * b.rhw - a.tex[st][k] * a.rhw) * s) / r : 0;
            stageCoords(t.s, st, c, nullptr, nullptr, f); // level of detail 0 on lines
        }
        f.z = a.z + (b.z - a.z) * s;
        f.w = r != 0 ? 1 / r : 0;
        t.write(px, py, f);
        if (m == last) break;
    }
}

// A point: the pixels whose centres lie in the square of side `size` around it (left and
// top edges in, right and bottom out); with POINTSPRITEENABLE every stage's coordinates are
// the pixel centre's place across the square, (0, 0) at its top left to (1, 1).
void drawPoint(Target &t, const Screen &p, double size, bool sprite)
{
    Fragment f;
    std::copy(p.color, p.color + 8, f.color);
    if (!sprite)
        for (int st = 0; st < kStages; ++st) stageCoords(t.s, st, p.tex[st], nullptr, nullptr, f);
    f.z = p.z;
    f.w = p.rhw != 0 ? 1 / p.rhw : 0;
    const double half = size / 2, left = p.fx - half, top = p.fy - half;
    for (int y = int(std::ceil(top)); y < int(std::ceil(p.fy + half)); ++y)
        for (int x = int(std::ceil(left)); x < int(std::ceil(p.fx + half)); ++x) {
            if (sprite)
                for (int st = 0; st < kStages; ++st) {
                    const double c[4] = {(x - left) / size, (y - top) / size, 0, 1};
                    stageCoords(t.s, st, c, nullptr, nullptr, f);
                }
            t.write(x, y, f);
        }
}

void drawTriangle(Target &t, const Scene &s, Lit a, Lit b, Lit c)
{
    // Flat shading: the first vertex's colours, but the fog factor (the specular alpha, when fog
    // comes from it) still interpolated, as Windows does (Wine's test_fog_interpolation).
    const bool fogFromSpecular = s.state("FOGENABLE", 0) && s.state("FOGTABLEMODE", 0) == 0;
    if (s.state("SHADEMODE", 2) == 1)
        for (Lit *v : {&b, &c}) std::copy(a.color, a.color + (fogFromSpecular ? 7 : 8), v->color);
    if (!finite(a) || !finite(b) || !finite(c)) return;
    std::vector<Lit> poly = {a, b, c};
    // Outline and corners are cut by the user planes as lines and points are, after the
    // near and far planes; filled triangles by all of them.
    const uint32_t fill = s.state("FILLMODE", 3);
    if (!s.transformed) poly = clipPolygon(poly, fill == 3 ? 8 : 2);
    std::vector<Screen> screen(poly.size());
    for (size_t i = 0; i < poly.size(); ++i)
        if (!toScreen(s, poly[i], screen[i])) return;
    if (screen.size() < 3) return;
    // Cull by the winding on screen (y down): D3DCULL_CCW removes counter-clockwise triangles.
    const Screen &p0 = screen[0], &p1 = screen[1], &p2 = screen[2];
    const Wide area = Wide(p1.x - p0.x) * (p2.y - p0.y) - Wide(p1.y - p0.y) * (p2.x - p0.x);
    // A triangle of no area has no facing and is not drawn, in any fill mode.
    const uint32_t cull = s.state("CULLMODE", 3);
    if (area == 0 || (cull == 3 && area < 0) || (cull == 2 && area > 0)) return;
    if (fill == 3) {
        for (size_t i = 1; i + 1 < screen.size(); ++i) fillTriangle(t, screen[0], screen[i], screen[i + 1]);
    } else if (fill == 2) {
        for (size_t i = 0; i < poly.size(); ++i) {
            Lit from = poly[i], to = poly[(i + 1) % poly.size()];
            Screen sf, st;
            if (clipSegment(from, to) && toScreen(s, from, sf) && toScreen(s, to, st)) drawLine(t, sf, st, false);
        }
    } else {
        for (size_t i = 0; i < poly.size(); ++i)
            if (insideUserPlanes(poly[i])) // point fill: POINTSIZE clamped, unscaled, no sprite
                drawPoint(t, screen[i], clampedPointSize(s, bitsToFloat(s.state("POINTSIZE", 0x3F800000))), false);
    }
}

// The target before the draw: the clear colour everywhere, nothing covered.
Image blankImage(const Scene &s)
{
    Image image;
    image.width = s.width;
    image.height = s.height;
    image.pixels.assign(size_t(s.width) * s.height, s.clearColor | 0xFF000000u);
    image.covered.assign(image.pixels.size(), 0);
    return image;
}

// The inverse of a 4x4 matrix by Gauss-Jordan elimination; false when singular.
bool invert(const double m[16], double out[16])
{
    double a[4][8];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 8; ++c) a[r][c] = c < 4 ? m[r * 4 + c] : (c - 4 == r ? 1 : 0);
    for (int c = 0; c < 4; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
        if (a[pivot][c] == 0) return false;
        std::swap(a[c], a[pivot]);
        const double inv = 1.0 / a[c][c];
        for (double &x : a[c]) x *= inv;
        for (int r = 0; r < 4; ++r)
            if (r != c) {
                const double f = a[r][c];
                for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
            }
    }
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[r * 4 + c] = a[r][c + 4];
    return true;
}

} // namespace

Image renderIdealCylinder(const Scene &s, size_t frame)
{
    Image image = blankImage(s);
    const Pipeline pipeline(s, s.lightsOf(frame));
    double inv[16];
    if (!invert(pipeline.wvp, inv)) return image;
    const double r = s.idealRadius, h = s.idealHalfHeight;
    for (int py = 0; py < s.height; ++py)
        for (int px = 0; px < s.width; ++px) {
            // The pixel centre's ray, from the near plane (z = 0) to the far one (z = w), in object space.
            const double nx = 2.0 * px / s.width - 1.0, ny = 1.0 - 2.0 * py / s.height;
            double a[4], b[4];
            const double pa[4] = {nx, ny, 0, 1}, pb[4] = {nx, ny, 1, 1};
            transform(pa, inv, a);
            transform(pb, inv, b);
            const V3 o{a[0] / a[3], a[1] / a[3], a[2] / a[3]}, e{b[0] / b[3], b[1] / b[3], b[2] / b[3]};
            const V3 d = e - o;
            // |(o + t d).xz|^2 = r^2
            const double qa = d.x * d.x + d.z * d.z, qb = 2 * (o.x * d.x + o.z * d.z), qc = o.x * o.x + o.z * o.z - r * r;
            const double disc = qb * qb - 4 * qa * qc;
            if (qa == 0 || disc < 0) continue;
            for (double t : {(-qb - std::sqrt(disc)) / (2 * qa), (-qb + std::sqrt(disc)) / (2 * qa)}) {
                const V3 p = o + d * t;
                if (t < 0 || t > 1 || std::fabs(p.y) > h) continue;
                Vertex v;
                v.position[0] = p.x, v.position[1] = p.y, v.position[2] = p.z;
                v.normal[0] = p.x / r, v.normal[1] = 0, v.normal[2] = p.z / r;
                const size_t i = size_t(py) * s.width + px;
                image.pixels[i] = pixelOf(pipeline.run(v).color, s.state("SPECULARENABLE", 0) != 0);
                image.covered[i] = 1;
                break;
            }
        }
    return image;
}

// Vertex blending as D3D9 defines it for fixed function: a vertex's position and normal
// through each of its world matrices (the normal through the matrix's inverse transpose),
// weighted (the last weight 1 minus the others) and summed, in world space; the scene then
// drawn with an identity world matrix.
Scene blendedInWorld(const Scene &in)
{
    Scene s = in;
    const size_t n = in.blendMatrices.size();
    std::vector<std::array<double, 9>> normals(n);
    for (size_t k = 0; k < n; ++k) normalMatrix(in.blendMatrices[k].data(), normals[k].data());
    for (Vertex &v : s.vertices) {
        double weight[4] = {0, 0, 0, 0}, rest = 1;
        for (size_t k = 0; k + 1 < n; ++k) weight[k] = v.weights[k], rest -= v.weights[k];
        weight[n - 1] = rest;
        const double p[4] = {v.position[0], v.position[1], v.position[2], 1};
        double position[4] = {0, 0, 0, 0}, normal[3] = {0, 0, 0};
        for (size_t k = 0; k < n; ++k) {
            double q[4];
            transform(p, in.blendMatrices[k].data(), q);
            for (int c = 0; c < 4; ++c) position[c] += weight[k] * q[c];
            const double *m = normals[k].data();
            for (int c = 0; c < 3; ++c)
                normal[c] += weight[k] * (v.normal[0] * m[c] + v.normal[1] * m[3 + c] + v.normal[2] * m[6 + c]);
        }
        for (int c = 0; c < 3; ++c) v.position[c] = position[c] / position[3], v.normal[c] = normal[c];
    }
    static const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    std::copy(identity, identity + 16, s.world);
    s.blendMatrices.clear();
    return s;
}

// The scene with each texture it draws into first rendered: its one level that image's
// pixels (opaque: the runner's targets are X8R8G8B8), or its depths for a depth texture.
Scene withDrawnTextures(const Scene &in, size_t frame)
{
    Scene s = in;
    for (Texture &t : s.textures) {
        if (!t.drawn) continue;
        const Image drawn = renderReference(*t.drawn, frame);
        t.levels = {t.depthFormat() ? drawn.depth : drawn.pixels};
        t.drawn = nullptr;
    }
    return s;
}

Image renderReference(const Scene &scene, size_t frame)
{
    for (const Texture &t : scene.textures)
        if (t.drawn) return renderReference(withDrawnTextures(scene, frame), frame);
    if (!scene.blendMatrices.empty()) return renderReference(blendedInWorld(scene), frame);
    const Scene &s = scene;
    Image image = blankImage(s);
    Target target(s, image);
    const Pipeline pipeline(s, s.lightsOf(frame));
    std::vector<Lit> lit;
    for (const Vertex &v : s.vertices) lit.push_back(pipeline.run(v));
    std::vector<uint32_t> ix = s.indices;
    if (ix.empty())
        for (uint32_t i = 0; i < lit.size(); ++i) ix.push_back(i);
    auto at = [&](size_t i) { return lit[ix[i]]; };
    const size_t n = ix.size();
    if (s.primitive == "trianglelist") {
        for (size_t i = 0; i + 2 < n; i += 3) drawTriangle(target, s, at(i), at(i + 1), at(i + 2));
    } else if (s.primitive == "trianglestrip") {
        for (size_t i = 0; i + 2 < n; ++i)
            drawTriangle(target, s, at(i), at(i & 1 ? i + 2 : i + 1), at(i & 1 ? i + 1 : i + 2));
    } else if (s.primitive == "trianglefan") {
        for (size_t i = 0; i + 2 < n; ++i) drawTriangle(target, s, at(i + 1), at(i + 2), at(0));
    } else if (s.primitive == "linelist") {
        for (size_t i = 0; i + 1 < n; i += 2) {
            Screen a, b;
            Lit la = at(i), lb = at(i + 1);
            if (s.state("SHADEMODE", 2) == 1) std::copy(la.color, la.color + 8, lb.color);
            if (finite(la) && finite(lb) && clipSegment(la, lb) && toScreen(s, la, a) && toScreen(s, lb, b))
                drawLine(target, a, b, s.state("LASTPIXEL", 1) != 0);
        }
    } else if (s.primitive == "pointlist") {
        for (size_t i = 0; i < n; ++i) {
            Screen p;
            if (finite(at(i)) && insideUserPlanes(at(i)) && toScreen(s, at(i), p)) drawPoint(target, p, at(i).pointSize, s.state("POINTSPRITEENABLE", 0) != 0);
        }
    }
    drawTexts(s, image);
    image.depth = target.depth;
    return image;
}

} // namespace conformance
