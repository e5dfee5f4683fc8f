// The benchmark scenes, as data both implementations draw: ours through D3D9, the peer
// through Mesa's legacy OpenGL fixed-function pipeline (OSMesa, llvmpipe). Matrices are in
// D3D's row-vector, left-handed form; the peer converts them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct Vertex {
    float x, y, z;
    float nx, ny, nz;
    uint32_t color; // D3DCOLOR, used by the unlit scenes
    float u, v;     // texture coordinates, used by the textured scenes
    float u2, v2;   // the light map's coordinates, used by the multitexture scene
};

struct Light {
    int type; // 1 point, 2 spot, 3 directional (D3DLIGHTTYPE)
    float diffuse[4], specular[4], ambient[4];
    float position[3], direction[3];
    float range, attenuation[3], theta, phi, falloff;
};

struct Material {
    float diffuse[4], ambient[4], specular[4], emissive[4];
    float power;
};

enum class Kind {
    Lit,       // one indexed or strip mesh, lit, depth-tested, the world rotating with the frame
    Fill,      // full-screen pre-transformed quads, blended
    DrawCalls, // many small unlit quads, each its own draw with state changes between
    KeyChanges, // Lit, but every 50 frames the light count and lighting states change (ours only)
    Textured,   // one mesh, unlit, its texture MODULATE its white diffuse colour, depth-tested
    Sprites,    // pre-transformed textured quads, alpha-tested and blended, one indexed draw
};

// A texture: its levels (ARGB, square, level 0 first).
struct Texture {
    std::vector<std::vector<uint32_t>> levels;
    int size = 0;
};

enum class Fog { None, VertexLinear, TableExp2 };

// A sprite's corner: x, y in D3D screen coordinates, its colour and texture coordinates.
struct SpriteCorner {
    float x, y;
    uint32_t color;
    float u, v;
};

struct Scene {
    std::string name;
    Kind kind = Kind::Lit;
    int width = 640, height = 480;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // empty: a triangle strip of the vertices
    float view[16], projection[16];
    std::vector<Light> lights;
    Material material{};
    bool specular = false;
    uint32_t ambient = 0x00202020;
    int quads = 0; // Fill: full-screen layers; DrawCalls: draws per frame
    bool userPointers = false; // Fill: each quad its own DrawPrimitiveUP (ours; GL draws from client arrays anyway)
    // Textured and Sprites: the texture (all its levels with a trilinear filter, else level 0
    // bilinear), and whether the world turns with the frame.
    Texture texture;
    bool trilinear = false;
    bool turning = true;
    // Textured: a light map on a second stage, bilinear, MODULATE what the first stage gave,
    // from the second coordinate set (none when it has no levels); and fog, coloured
    // fogColor: linear per vertex from fogStart to fogEnd, or exp2 per pixel of fogDensity.
    Texture lightMap;
    Fog fog = Fog::None;
    uint32_t fogColor = 0xFF8090A0u;
    float fogStart = 0, fogEnd = 1, fogDensity = 0;
    // Sprites: the quads' corners, four a sprite, drawn as two triangles each of `indices`.
    std::vector<SpriteCorner> sprites;
};

// The world matrix of frame f of a scene: a rotation about x (as the Lights tutorial) if
// the scene turns, else the identity.
void worldOf(const Scene &scene, int frame, float out[16]);

Scene lightsScene(int width, int height);
Scene manyLightsScene();
Scene fillScene();
Scene drawCallScene();
Scene keyChangeScene();
Scene fillUpScene();
Scene texturesScene();
Scene texturedQuadScene();
Scene texturedMeshScene();
Scene multitextureScene();
Scene fogScene(Fog fog);
Scene spritesScene();

// Every scene by name, in the order bench_frames runs them, each made only when asked for
// (a process measuring one scene's memory holds no other).
struct SceneMaker {
    std::string name;
    Scene (*make)();
};
std::vector<SceneMaker> allScenes();
// The scene a maker makes, under its name.
Scene makeScene(const SceneMaker &maker);

} // namespace bench
