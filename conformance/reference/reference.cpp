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
//  - a triangle of zero area on screen is not drawn in any fill mode.
#include "reference/reference.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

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

// The inverse transpose of the upper 3x3 of m; zero when m is singular.
void normalMatrix(const double m[16], double out[9])
{
    const double a = m[0], b = m[1], c = m[2], d = m[4], e = m[5], f = m[6], g = m[8], h = m[9], i = m[10];
    const double det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    std::fill(out, out + 9, 0.0);
    if (det == 0 || !std::isfinite(det)) return;
    // inverse(m)^T = cofactor(m) / det
    out[0] = (e * i - f * h) / det, out[1] = -(d * i - f * g) / det, out[2] = (d * h - e * g) / det;
    out[3] = -(b * i - c * h) / det, out[4] = (a * i - c * g) / det, out[5] = -(a * h - b * g) / det;
    out[6] = (b * f - c * e) / det, out[7] = -(a * f - c * d) / det, out[8] = (a * e - b * d) / det;
}

Rgba unpack(uint32_t c)
{
    return {((c >> 16) & 0xFF) / 255.0, ((c >> 8) & 0xFF) / 255.0, (c & 0xFF) / 255.0, (c >> 24) / 255.0};
}

double clamp01(double v) { return v > 0 ? (v < 1 ? v : 1) : 0; } // NaN -> 0

// A vertex after the vertex pipeline: clip-space position and its two colours.
struct Lit {
    double clip[4];
    double color[8]; // diffuse rgba, specular rgba
};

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
        double cam4[4];
        transform(p, wv, cam4);
        const V3 cam{cam4[0], cam4[1], cam4[2]};
        V3 n{v.normal[0] * nm[0] + v.normal[1] * nm[3] + v.normal[2] * nm[6],
             v.normal[0] * nm[1] + v.normal[1] * nm[4] + v.normal[2] * nm[7],
             v.normal[0] * nm[2] + v.normal[1] * nm[5] + v.normal[2] * nm[8]};
        if (s.state("NORMALIZENORMALS", 0)) n = normalized(n);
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

// A vertex on the screen: position snapped to 1/256 pixel, depth, 1/w, colours.
struct Screen {
    int64_t x, y; // in 1/256 pixel
    double fx, fy, z, rhw;
    double color[8];
};

// The colour written to an X8R8G8B8 target: diffuse plus specular when enabled, saturated,
// rounded to 8 bits.
uint32_t pixelOf(const double color[8], bool specular)
{
    auto byte = [](double v) { return uint32_t(std::floor(clamp01(v) * 255.0 + 0.5)); };
    return 0xFF000000u | byte(color[0] + (specular ? color[4] : 0)) << 16 |
           byte(color[1] + (specular ? color[5] : 0)) << 8 | byte(color[2] + (specular ? color[6] : 0));
}

struct Target {
    const Scene &s;
    Image &image;
    std::vector<uint32_t> depth; // D24
    Target(const Scene &scene, Image &img) : s(scene), image(img), depth(size_t(img.width) * img.height, 0xFFFFFF) {}

    bool depthPasses(uint32_t z, uint32_t stored) const
    {
        switch (s.state("ZFUNC", 4)) {
        case 1: return false;
        case 2: return z < stored;
        case 3: return z == stored;
        case 4: return z <= stored;
        case 5: return z > stored;
        case 6: return z != stored;
        case 7: return z >= stored;
        default: return true;
        }
    }

    void write(int x, int y, double z, const double color[8])
    {
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
        const size_t i = size_t(y) * image.width + x;
        if (s.state("ZENABLE", 1)) {
            const uint32_t q = uint32_t(std::floor(clamp01(z) * 16777215.0 + 0.5));
            if (!depthPasses(q, depth[i])) return;
            if (s.state("ZWRITEENABLE", 1)) depth[i] = q;
        }
        image.pixels[i] = pixelOf(color, s.state("SPECULARENABLE", 0) != 0);
        image.covered[i] = 1;
    }
};

bool toScreen(const Scene &s, const Lit &v, Screen &out)
{
    if (s.transformed) {
        out.fx = v.clip[0], out.fy = v.clip[1], out.z = v.clip[2], out.rhw = v.clip[3];
    } else {
        if (!(v.clip[3] > 0)) return false;
        const double inv = 1.0 / v.clip[3];
        out.fx = (1.0 + v.clip[0] * inv) * s.width * 0.5;
        out.fy = (1.0 - v.clip[1] * inv) * s.height * 0.5;
        out.z = v.clip[2] * inv;
        out.rhw = inv;
    }
    if (!(std::fabs(out.fx) < 1e7 && std::fabs(out.fy) < 1e7 && std::isfinite(out.z) && std::isfinite(out.rhw)))
        return false;
    out.x = std::llround(out.fx * 256.0);
    out.y = std::llround(out.fy * 256.0);
    std::copy(v.color, v.color + 8, out.color);
    return true;
}

// Clips a polygon in clip space against 0 <= z and z <= w (D3D9's near and far planes).
std::vector<Lit> clipNearFar(std::vector<Lit> poly)
{
    for (int plane = 0; plane < 2; ++plane) {
        auto dist = [plane](const Lit &v) { return plane == 0 ? v.clip[2] : v.clip[3] - v.clip[2]; };
        std::vector<Lit> out;
        for (size_t i = 0; i < poly.size(); ++i) {
            const Lit &a = poly[i], &b = poly[(i + 1) % poly.size()];
            const double da = dist(a), db = dist(b);
            if (da >= 0) out.push_back(a);
            if ((da >= 0) != (db >= 0)) {
                const double t = da / (da - db);
                Lit m;
                for (int k = 0; k < 4; ++k) m.clip[k] = a.clip[k] + (b.clip[k] - a.clip[k]) * t;
                for (int k = 0; k < 8; ++k) m.color[k] = a.color[k] + (b.color[k] - a.color[k]) * t;
                out.push_back(m);
            }
        }
        poly = out;
    }
    return poly;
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
    const int64_t area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0) return;
    const Screen *v[3] = {&a, &b, &c};
    if (area < 0) std::swap(v[1], v[2]); // interior on the positive side of every edge
    const int64_t twice = std::llabs(area);
    const int64_t minX = std::min({a.x, b.x, c.x}) / 256 - 1, maxX = std::max({a.x, b.x, c.x}) / 256 + 1;
    const int64_t minY = std::min({a.y, b.y, c.y}) / 256 - 1, maxY = std::max({a.y, b.y, c.y}) / 256 + 1;
    for (int64_t py = std::max<int64_t>(minY, 0); py <= std::min<int64_t>(maxY, t.image.height - 1); ++py)
        for (int64_t px = std::max<int64_t>(minX, 0); px <= std::min<int64_t>(maxX, t.image.width - 1); ++px) {
            const int64_t cx = px * 256, cy = py * 256;
            int64_t e[3];
            bool inside = true;
            for (int k = 0; k < 3 && inside; ++k) {
                const Screen &p = *v[(k + 1) % 3], &q = *v[(k + 2) % 3]; // edge opposite vertex k
                const int64_t gx = -(q.y - p.y), gy = q.x - p.x;          // grows towards the interior
                e[k] = (cx - p.x) * gx + (cy - p.y) * gy;
                const bool topOrLeft = gx > 0 || (gx == 0 && gy > 0);
                inside = e[k] > 0 || (e[k] == 0 && topOrLeft);
            }
            if (!inside) continue;
            double l[3], w = 0, color[8] = {0};
            for (int k = 0; k < 3; ++k) l[k] = double(e[k]) / double(twice);
            for (int k = 0; k < 3; ++k) w += l[k] * v[k]->rhw;
            const double z = l[0] * v[0]->z + l[1] * v[1]->z + l[2] * v[2]->z;
            for (int ch = 0; ch < 8; ++ch) {
                double sum = 0;
                for (int k = 0; k < 3; ++k) sum += l[k] * v[k]->rhw * v[k]->color[ch];
                color[ch] = w != 0 ? sum / w : 0;
            }
            t.write(int(px), int(py), z, color);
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
    if ((last - first) * step < 0) return;
    for (double m = first;; m += step) {
        const double s = (m - m0) / len;
        const double minor = xMajor ? a.fy + dy * s : a.fx + dx * s;
        const int px = int(xMajor ? m : std::floor(minor + 0.5)), py = int(xMajor ? std::floor(minor + 0.5) : m);
        const double r = a.rhw + (b.rhw - a.rhw) * s;
        double color[8];
        for (int ch = 0; ch < 8; ++ch)
            color[ch] = r != 0 ? (a.color[ch] * a.rhw + (b.color[ch] * b.rhw - a.color[ch] * a.rhw) * s) / r : 0;
        t.write(px, py, a.z + (b.z - a.z) * s, color);
        if (m == last) break;
    }
}

void drawPoint(Target &t, const Screen &p)
{
    for (int y = int(std::ceil(p.fy - 0.5)); y < int(std::ceil(p.fy + 0.5)); ++y)
        for (int x = int(std::ceil(p.fx - 0.5)); x < int(std::ceil(p.fx + 0.5)); ++x) t.write(x, y, p.z, p.color);
}

void drawTriangle(Target &t, const Scene &s, Lit a, Lit b, Lit c)
{
    if (s.state("SHADEMODE", 2) == 1)
        for (Lit *v : {&b, &c}) std::copy(a.color, a.color + 8, v->color);
    if (!finite(a) || !finite(b) || !finite(c)) return;
    std::vector<Lit> poly = {a, b, c};
    if (!s.transformed) poly = clipNearFar(poly);
    std::vector<Screen> screen(poly.size());
    for (size_t i = 0; i < poly.size(); ++i)
        if (!toScreen(s, poly[i], screen[i])) return;
    if (screen.size() < 3) return;
    // Cull by the winding on screen (y down): D3DCULL_CCW removes counter-clockwise triangles.
    const Screen &p0 = screen[0], &p1 = screen[1], &p2 = screen[2];
    const int64_t area = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
    // A triangle of no area has no facing and is not drawn, in any fill mode.
    const uint32_t cull = s.state("CULLMODE", 3);
    if (area == 0 || (cull == 3 && area < 0) || (cull == 2 && area > 0)) return;
    const uint32_t fill = s.state("FILLMODE", 3);
    if (fill == 3) {
        for (size_t i = 1; i + 1 < screen.size(); ++i) fillTriangle(t, screen[0], screen[i], screen[i + 1]);
    } else if (fill == 2) {
        for (size_t i = 0; i < screen.size(); ++i) drawLine(t, screen[i], screen[(i + 1) % screen.size()], false);
    } else {
        for (const Screen &p : screen) drawPoint(t, p);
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

Image renderReference(const Scene &s, size_t frame)
{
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
            if (finite(la) && finite(lb) && toScreen(s, la, a) && toScreen(s, lb, b))
                drawLine(target, a, b, s.state("LASTPIXEL", 1) != 0);
        }
    } else if (s.primitive == "pointlist") {
        for (size_t i = 0; i < n; ++i) {
            Screen p;
            if (finite(at(i)) && toScreen(s, at(i), p)) drawPoint(target, p);
        }
    }
    return image;
}

} // namespace conformance
