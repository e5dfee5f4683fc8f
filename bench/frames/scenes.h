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
    // Textured: the texture's levels (ARGB, square, level 0 first: all of them with a
    // trilinear filter, else level 0 bilinear), and whether the world turns with the frame.
    std::vector<std::vector<uint32_t>> texture;
    int textureSize = 0;
    bool trilinear = false;
    bool turning = true;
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
// Every scene, in the order bench_frames runs them.
std::vector<Scene> allScenes();

} // namespace bench
