#include "frames/scenes.h"

#include <cmath>

namespace bench {

namespace {

const float kPi = 3.14159265358979f;

void identity(float m[16])
{
    for (int i = 0; i < 16; ++i) m[i] = i % 5 == 0 ? 1.0f : 0.0f;
}

// The Lights tutorial's camera: eye (0, 3, -5) looking at the origin, y up, 45 degrees.
void tutorialCamera(Scene &s)
{
    const float e[3] = {0, 3, -5};
    float z[3] = {0 - e[0], 0 - e[1], 0 - e[2]};
    const float zl = std::sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
    for (float &c : z) c /= zl;
    float x[3] = {z[2], 0, -z[0]}; // cross((0,1,0), z)
    const float xl = std::sqrt(x[0] * x[0] + x[2] * x[2]);
    x[0] /= xl, x[2] /= xl;
    const float y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
    const float v[16] = {x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0,
                         -(x[0] * e[0] + x[1] * e[1] + x[2] * e[2]), -(y[0] * e[0] + y[1] * e[1] + y[2] * e[2]),
                         -(z[0] * e[0] + z[1] * e[1] + z[2] * e[2]), 1};
    for (int i = 0; i < 16; ++i) s.view[i] = v[i];
    const float h = 1.0f / std::tan(kPi / 8), w = h / (float(s.width) / float(s.height)), zn = 1, zf = 100;
    const float p[16] = {w, 0, 0, 0, 0, h, 0, 0, 0, 0, zf / (zf - zn), 1, 0, 0, -zn * zf / (zf - zn), 0};
    for (int i = 0; i < 16; ++i) s.projection[i] = p[i];
}

Light directional(float x, float y, float z, float r, float g, float b)
{
    Light l{};
    l.type = 3;
    l.diffuse[0] = r, l.diffuse[1] = g, l.diffuse[2] = b, l.diffuse[3] = 1;
    l.specular[0] = l.specular[1] = l.specular[2] = l.specular[3] = 1;
    l.direction[0] = x, l.direction[1] = y, l.direction[2] = z;
    l.range = 1000;
    return l;
}

// A lat-long sphere of radius 1.5, indexed, clockwise from outside.
void sphere(Scene &s, int stacks, int slices)
{
    for (int i = 0; i <= stacks; ++i)
        for (int j = 0; j <= slices; ++j) {
            const float phi = kPi * float(i) / stacks, th = 2 * kPi * float(j) / slices;
            const float nx = std::sin(phi) * std::cos(th), ny = std::cos(phi), nz = std::sin(phi) * std::sin(th);
            s.vertices.push_back({1.5f * nx, 1.5f * ny, 1.5f * nz, nx, ny, nz, 0xFFFFFFFFu, 4.0f * float(j) / slices,
                                  2.0f * float(i) / stacks});
        }
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const uint32_t a = uint32_t(i * (slices + 1) + j), b = uint32_t((i + 1) * (slices + 1) + j);
            s.indices.insert(s.indices.end(), {a, a + 1, b, b, a + 1, b + 1});
        }
}

} // namespace

void worldOf(const Scene &scene, int frame, float out[16])
{
    if (!scene.turning) {
        identity(out);
        return;
    }
    const float a = float(frame) * 0.02f, c = std::cos(a), s = std::sin(a);
    const float m[16] = {1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1};
    for (int i = 0; i < 16; ++i) out[i] = m[i];
}

Scene lightsScene(int width, int height)
{
    Scene s;
    s.width = width, s.height = height;
    for (int i = 0; i < 50; ++i) { // the tutorial's cylinder
        const float t = 2 * kPi * float(i) / 49, x = std::sin(t), z = std::cos(t);
        s.vertices.push_back({x, -1, z, x, 0, z, 0xFFFFFFFFu, float(i) / 49, 1});
        s.vertices.push_back({x, 1, z, x, 0, z, 0xFFFFFFFFu, float(i) / 49, 0});
    }
    tutorialCamera(s);
    s.lights.push_back(directional(std::cos(0.6f), 1, std::sin(0.6f), 1, 1, 1));
    s.material = {{1, 1, 0, 1}, {1, 1, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 0}, 0};
    return s;
}

Scene manyLightsScene()
{
    Scene s;
    s.width = 1280, s.height = 720;
    sphere(s, 300, 664); // 301 x 665 = 200,165 vertices
    tutorialCamera(s);
    for (int k = 0; k < 8; ++k) { // directional and point lights around the sphere, specular on
        const float a = 2 * kPi * float(k) / 8;
        Light l = directional(-std::cos(a), -0.7f, -std::sin(a), 0.25f + 0.05f * (k % 3), 0.2f, 0.15f + 0.04f * k);
        if (k % 2) {
            l.type = 1;
            l.position[0] = 3 * std::cos(a), l.position[1] = 2, l.position[2] = 3 * std::sin(a) - 1;
            l.attenuation[0] = 1, l.attenuation[1] = 0.1f;
            l.range = 100;
        }
        s.lights.push_back(l);
    }
    s.material = {{0.8f, 0.7f, 0.4f, 1}, {0.3f, 0.3f, 0.3f, 1}, {0.9f, 0.9f, 0.9f, 1}, {0, 0, 0, 0}, 16};
    s.specular = true;
    return s;
}

namespace {

// A scene of pre-transformed quads: no camera, no lights.
Scene quadScene(Kind kind, int width, int height, int quads)
{
    Scene s;
    s.kind = kind;
    s.width = width, s.height = height;
    s.quads = quads;
    identity(s.view);
    identity(s.projection);
    return s;
}

} // namespace

// A 20k-vertex sphere under the 8 lights of the many-lights scene, of which a different
// number, with different lighting states, is on every 50 frames: each change is a new key.
Scene keyChangeScene()
{
    Scene s = manyLightsScene();
    s.kind = Kind::KeyChanges;
    s.width = 640, s.height = 480;
    s.vertices.clear();
    s.indices.clear();
    sphere(s, 100, 198);
    return s;
}

Scene fillScene() { return quadScene(Kind::Fill, 1920, 1080, 8); }

// The fill scene as HUDs, fades and particle systems draw it: a DrawPrimitiveUP a quad.
Scene fillUpScene()
{
    Scene s = quadScene(Kind::Fill, 1920, 1080, 8);
    s.userPointers = true;
    return s;
}

namespace {

// Level 0's mip levels by a 2x2 box filter, down to 1x1.
void addMipLevels(Texture &t)
{
    for (int size = t.size / 2; size >= 1; size /= 2) {
        const std::vector<uint32_t> &up = t.levels.back();
        std::vector<uint32_t> down(size_t(size) * size);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                uint32_t out = 0;
                for (int shift = 0; shift < 32; shift += 8) {
                    uint32_t sum = 0;
                    for (int k = 0; k < 4; ++k)
                        sum += up[size_t(2 * y + k / 2) * (2 * size) + 2 * x + k % 2] >> shift & 0xFF;
                    out |= (sum + 2) / 4 << shift;
                }
                down[size_t(y) * size + x] = out;
            }
        t.levels.push_back(down);
    }
}

// A 256x256 texture (and its mip levels, for a trilinear filter): soft rings over a fine
// grid, so that both level selection and filtering show in the picture.
void ringTexture(Scene &s, bool trilinear)
{
    const int n = 256;
    std::vector<uint32_t> level(size_t(n) * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float dx = float(x) - 127.5f, dy = float(y) - 127.5f;
            const float ring = 0.5f + 0.5f * std::cos(std::sqrt(dx * dx + dy * dy) * 0.2f);
            const bool grid = x % 16 == 0 || y % 16 == 0;
            const uint32_t r = uint32_t(60 + 180 * ring), g = grid ? 240u : uint32_t(40 + 120 * (1 - ring)),
                           b = uint32_t(x) * 255 / (n - 1);
            level[size_t(y) * n + x] = 0xFF000000u | r << 16 | g << 8 | b;
        }
    s.texture = {{level}, n};
    s.trilinear = trilinear;
    if (trilinear) addMipLevels(s.texture);
}

} // namespace

// The Textures sample's scene: its cylinder, wrapped once by a mip-mapped texture,
// trilinear, MODULATE with the white diffuse colour.
Scene texturesScene()
{
    Scene s = lightsScene(640, 480);
    s.kind = Kind::Textured;
    s.lights.clear();
    ringTexture(s, true);
    return s;
}

// Fill rate: one bilinear textured quad over the whole 1080p target, the camera none.
Scene texturedQuadScene()
{
    Scene s;
    s.kind = Kind::Textured;
    s.width = 1920, s.height = 1080;
    identity(s.view);
    identity(s.projection);
    s.turning = false;
    for (int k = 0; k < 4; ++k) { // a strip of the corners, in clip space at depth 0.5, edges
        // two pixels beyond the target's (on an edge through pixel centres, D3D's top-left
        // rule and GL's would break the tie differently)
        const float x = k % 2 ? 1.002f : -1.002f, y = k / 2 ? -1.004f : 1.004f;
        s.vertices.push_back({x, y, 0.5f, 0, 0, 0, 0xFFFFFFFFu, k % 2 ? 3.0f : 0.0f, k / 2 ? 2.0f : 0.0f});
    }
    ringTexture(s, false);
    return s;
}

// A textured mesh of ~100k triangles (a sphere, 158 x 316 quads), trilinear.
Scene texturedMeshScene()
{
    Scene s = lightsScene(1280, 720);
    s.kind = Kind::Textured;
    s.lights.clear();
    s.vertices.clear();
    sphere(s, 158, 316);
    ringTexture(s, true);
    return s;
}

Scene drawCallScene() { return quadScene(Kind::DrawCalls, 1280, 720, 10000); }

// A light map's kind of texture: 64x64 grey, soft bright patches on a dim ground.
Texture lightMapTexture()
{
    const int n = 64;
    Texture t{{std::vector<uint32_t>(size_t(n) * n)}, n};
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float a = std::sin(float(x) * 2 * kPi / n), b = std::cos(float(y) * 4 * kPi / n);
            const uint32_t l = uint32_t(70 + 92 * (1 + a * b));
            t.levels[0][size_t(y) * n + x] = 0xFF000000u | l << 16 | l << 8 | l;
        }
    return t;
}

// The Textures scene with a light map on the second stage, as level geometry has it: its
// own coordinates, twice round the cylinder and once up it.
Scene multitextureScene()
{
    Scene s = texturesScene();
    s.lightMap = lightMapTexture();
    for (Vertex &v : s.vertices) v.u2 = 2 * v.u, v.v2 = v.v;
    return s;
}

// The Textures scene in fog: linear vertex fog from 3 to 8 units of camera depth, or
// exponential-squared table (pixel) fog of density 0.15.
Scene fogScene(Fog fog)
{
    Scene s = texturesScene();
    s.fog = fog;
    s.fogStart = 3, s.fogEnd = 8, s.fogDensity = 0.15f;
    return s;
}

// Particles as ID3DXSprite or a particle system draws them: 3000 pre-transformed 40x40
// quads at 1280x720 from a soft round texture, their alpha tested (ALPHAREF 32, GREATER)
// and blended over each other, all in one indexed draw.
Scene spritesScene()
{
    Scene s = quadScene(Kind::Sprites, 1280, 720, 3000);
    const int n = 64;
    s.texture = {{std::vector<uint32_t>(size_t(n) * n)}, n};
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float dx = (float(x) + 0.5f) / n * 2 - 1, dy = (float(y) + 0.5f) / n * 2 - 1;
            const float r = std::sqrt(dx * dx + dy * dy), a = r >= 1 ? 0 : (1 - r) * (1 - r);
            const uint32_t white = uint32_t(160 + 95 * (1 - std::min(r, 1.0f)));
            s.texture.levels[0][size_t(y) * n + x] = uint32_t(255 * a) << 24 | white << 16 | white << 8 | white;
        }
    uint32_t seed = 12345;
    auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
    for (int i = 0; i < s.quads; ++i) {
        // Edges a quarter pixel off the pixel centres, where D3D's and GL's fill rules agree.
        const float x0 = float((next() >> 8) % 1240) + 0.25f, y0 = float((next() >> 8) % 680) + 0.25f;
        const float x1 = x0 + 40, y1 = y0 + 40;
        const uint32_t c = (0x60u + (next() >> 24 & 0x9F)) << 24 | (next() >> 8 & 0x00FFFFFFu) | 0x00404040u;
        const uint32_t first = uint32_t(s.sprites.size());
        s.sprites.insert(s.sprites.end(), {{x0, y0, c, 0, 0}, {x1, y0, c, 1, 0}, {x0, y1, c, 0, 1}, {x1, y1, c, 1, 1}});
        s.indices.insert(s.indices.end(), {first, first + 1, first + 2, first + 2, first + 1, first + 3});
    }
    return s;
}

std::vector<SceneMaker> allScenes()
{
    return {{"lights_640x480", [] { return lightsScene(640, 480); }},
            {"lights_1920x1080", [] { return lightsScene(1920, 1080); }},
            {"many_lights_200k", manyLightsScene},
            {"fill_8_blended_quads_1080p", fillScene},
            {"fill_8_blended_quads_1080p_up", fillUpScene},
            {"draw_calls_10000", drawCallScene},
            {"textures_640x480", texturesScene},
            {"multitexture_640x480", multitextureScene},
            {"fog_vertex_linear_640x480", [] { return fogScene(Fog::VertexLinear); }},
            {"fog_table_exp2_640x480", [] { return fogScene(Fog::TableExp2); }},
            {"sprites_alpha_test_blend_720p", spritesScene},
            {"textured_quad_1080p", texturedQuadScene},
            {"textured_mesh_100k", texturedMeshScene},
            {"key_changes_every_50_frames", keyChangeScene}};
}

Scene makeScene(const SceneMaker &maker)
{
    Scene s = maker.make();
    s.name = maker.name;
    return s;
}

} // namespace bench

#include "frames/renderer.h"

namespace bench {

std::vector<Corner> fillQuads(const Scene &s)
{
    std::vector<Corner> out;
    const float w = float(s.width), h = float(s.height);
    for (int k = 0; k < s.quads; ++k) {
        const uint32_t c = 0x4C000000u | uint32_t((40 + 25 * k) & 0xFF) << 16 | uint32_t((200 - 20 * k) & 0xFF) << 8 |
                           uint32_t((90 * k) & 0xFF);
        // Edges between pixel centres: the two fill conventions never have to break a tie.
        out.insert(out.end(), {{-0.5f, -0.5f, c}, {w - 0.5f, -0.5f, c}, {-0.5f, h - 0.5f, c}, {w - 0.5f, h - 0.5f, c}});
    }
    return out;
}

std::vector<Corner> drawCallQuads(const Scene &s)
{
    std::vector<Corner> out;
    const int cols = 125, rows = (s.quads + cols - 1) / cols;
    const float cw = float(s.width) / cols, ch = float(s.height) / rows;
    for (int i = 0; i < s.quads; ++i) {
        const float x = float(i % cols) * cw, y = float(i / cols) * ch;
        const uint32_t c = 0xFF000000u | (uint32_t(i) * 2654435761u & 0x00FFFFFFu);
        // Edges a quarter pixel off the centres: D3D's top-left rule and GL's differ on ties.
        const float x0 = std::floor(x) + 0.75f, x1 = std::floor(x + cw) - 0.75f;
        const float y0 = std::floor(y) + 0.75f, y1 = std::floor(y + ch) - 0.75f;
        out.insert(out.end(), {{x0, y0, c}, {x1, y0, c}, {x0, y1, c}, {x1, y1, c}});
    }
    return out;
}

} // namespace bench
