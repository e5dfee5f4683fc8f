// A conformance scene: everything one draw needs, as plain numbers read from JSON. Both
// the reference and the runner read scenes through this; neither shares any other code.
#pragma once

#include <cstdint>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace conformance {

struct Rgba {
    double r = 0, g = 0, b = 0, a = 0;
};

enum class LightType { Point = 1, Spot = 2, Directional = 3 };

struct Light {
    uint32_t index = 0;
    int type = 3; // D3DLIGHTTYPE; other values are kept as given (D3D9 accepts them)
    Rgba diffuse, specular, ambient;
    double position[3] = {0, 0, 0};
    double direction[3] = {0, 0, 1};
    double range = 0, falloff = 0, attenuation[3] = {0, 0, 0}, theta = 0, phi = 0;
    bool enabled = true;
};

struct Material {
    Rgba diffuse, ambient, specular, emissive;
    double power = 0;
};

struct Vertex {
    double position[4] = {0, 0, 0, 1}; // x y z (and rhw for pre-transformed vertices)
    double normal[3] = {0, 0, 0};
    uint32_t diffuse = 0xFFFFFFFFu, specular = 0; // D3DCOLOR
    double tex[4] = {0, 0, 0, 0}; // texture coordinate set 0
    double weights[3] = {0, 0, 0}; // vertex blending: one fewer than Scene::blendMatrices
    double pointSize = 1;          // D3DFVF_PSIZE, when the scene's vertices have it
};

// A texture bound to a stage: its levels, largest first, rows top to bottom, one word a
// texel in `format` (A8R8G8B8, or the bump formats V8U8 and X8L8V8U8 in their low bytes).
// A cube texture ("cube": true) has six faces of levels, the faces in D3DCUBEMAP_FACES order
// one after another in `levels` (each face's chain largest first), and is square. A volume
// ("size" [w, h, depth]) has levels of max(1, depth >> l) slices one after another.
struct Scene;

struct Texture {
    int stage = 0;
    // Also "L8", "V8U8" and "X8L8V8U8" (texels in the word's low bytes); a drawn texture is
    // "X8R8G8B8", or "D24S8" for a depth texture (texels: D24 depths).
    std::string format = "A8R8G8B8";
    int width = 0, height = 0, depth = 0; // depth 0: no volume
    bool cube = false;
    int lod = 0; // SetLOD's most detailed level (managed textures)
    std::vector<std::vector<uint32_t>> levels;
    // A texture drawn into: its one level is what this scene (of the texture's size) draws,
    // which the runner draws through SetRenderTarget into a D3DUSAGE_RENDERTARGET texture
    // (a depth format: SetDepthStencilSurface, D3DUSAGE_DEPTHSTENCIL), and the reference
    // renders (its depths, for a depth format). Null: the texels are given.
    std::shared_ptr<Scene> drawn;
    size_t levelCount() const { return cube ? levels.size() / 6 : levels.size(); }
    bool depthFormat() const { return format == "D24S8"; }
};

// A line of text drawn with ID3DXFont::DrawText (DT_LEFT | DT_TOP | DT_SINGLELINE | DT_NOCLIP)
// at (x, y), in a face made by D3DXCreateFont from its LOGFONT height, weight and italic.
struct Text {
    std::string face, text;
    int height = 0, weight = 400;
    bool italic = false;
    int x = 0, y = 0;
    uint32_t color = 0xFFFFFFFFu; // D3DCOLOR
};

// A pixel Windows' drivers were seen to draw (Wine's Direct3D 9 visual tests record them):
// its colour (0x00RRGGBB: the tests read no alpha) within `tolerance` per channel.
struct Probe {
    int x = 0, y = 0;
    uint32_t color = 0;
    int tolerance = 0;
};

// One frame: what changes between the frames of a multi-frame scene.
struct Frame {
    std::vector<Light> lights;
};

struct Scene {
    std::string name;
    std::string category;       // "ffp", "raster", "stability", "tessellation", ...
    std::string note;           // why the scene is allowed outside the tolerance, if it is
    int width = 64, height = 64;
    uint32_t clearColor = 0xFF000000u;
    bool transformed = false; // D3DFVF_XYZRHW
    bool hasNormal = true, hasDiffuse = false, hasSpecular = false, hasPointSize = false;
    int texCoords = 0; // floats in texture coordinate set 0, 0 when the vertices have none
    std::string primitive = "trianglelist"; // trianglelist, trianglestrip, trianglefan, linelist, pointlist
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // empty: not indexed
    // A D3DX shape ("box", "sphere", "cylinder", "torus", "polygon", "teapot" with
    // D3DXCreate*'s numeric arguments): the runner draws it with ID3DXMesh::DrawSubset and
    // puts its vertices and faces in `vertices` and `indices` for the reference.
    std::string d3dxShape;
    // How the runner feeds the vertices to the device: "" one FVF stream; "three" a vertex
    // declaration over three streams (position; normal and diffuse; specular and texture
    // coordinates); "packed" one stream of declaration types (SHORT4N normal, UBYTE4N
    // diffuse, FLOAT4 specular). The reference reads the same vertices as doubles.
    std::string streams;
    // How the runner sets the states: "" directly; "recorded" between BeginStateBlock and
    // EndStateBlock, then Apply; "captured" directly, then CreateStateBlock(D3DSBT_ALL),
    // then states spoiled, then Apply. The reference reads the states as they are.
    std::string stateBlock;
    // User clip planes (SetClipPlane, world space), enabled by the CLIPPLANEENABLE state.
    std::vector<std::array<double, 4>> clipPlanes;
    // Vertex blending: D3DTS_WORLDMATRIX(0..n-1), n - 1 weights a vertex (D3DFVF_XYZBn,
    // D3DRS_VERTEXBLEND = n - 1); empty: none, and `world` is the world matrix.
    std::vector<std::array<double, 16>> blendMatrices;
    std::vector<double> d3dxArgs;
    std::vector<Text> texts; // drawn after the primitives
    double world[16], view[16], projection[16];
    std::vector<Light> lights;
    std::vector<Frame> frames; // empty: one frame with `lights`
    Material material;
    std::map<std::string, uint32_t> renderStates; // by D3DRS_ name without the prefix
    std::vector<Texture> textures;
    std::vector<std::map<std::string, uint32_t>> stages;   // per stage, by D3DTSS_ name without the prefix
    std::vector<std::map<std::string, uint32_t>> samplers; // per stage, by D3DSAMP_ name without the prefix
    double textureMatrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; // D3DTS_TEXTURE0
    // The ideal surface a tessellated mesh approximates (an open cylinder about the object's
    // y axis), lit exactly at every pixel; radius 0 when the scene has none.
    double idealRadius = 0, idealHalfHeight = 0;
    double tolerance = 1.0;    // per channel, in 1/255, on pixels both cover
    // Category "windows": what Windows drew at these pixels, and which Wine test and case
    // recorded it; every backend and the reference must give it.
    std::vector<Probe> probes;
    bool probeAlpha = false; // the probes hold alpha too: drawn to A8R8G8B8, alpha compared
    std::string source;
    bool exactCoverage = true; // no pixel covered by one and not the other

    uint32_t state(const std::string &name, uint32_t fallback) const
    {
        auto it = renderStates.find(name);
        return it == renderStates.end() ? fallback : it->second;
    }
    uint32_t stageState(size_t stage, const std::string &name, uint32_t fallback) const
    {
        if (stage >= stages.size()) return fallback;
        auto it = stages[stage].find(name);
        return it == stages[stage].end() ? fallback : it->second;
    }
    uint32_t samplerState(size_t stage, const std::string &name, uint32_t fallback) const
    {
        if (stage >= samplers.size()) return fallback;
        auto it = samplers[stage].find(name);
        return it == samplers[stage].end() ? fallback : it->second;
    }
    size_t frameCount() const { return frames.empty() ? 1 : frames.size(); }
    const std::vector<Light> &lightsOf(size_t frame) const { return frames.empty() ? lights : frames[frame].lights; }
};

// Reads a scene; throws std::runtime_error naming the file and the field.
Scene loadScene(const std::string &path);

// An image as 0xAARRGGBB words, row-major, with the pixels the primitives covered.
struct Image {
    int width = 0, height = 0;
    std::vector<uint32_t> pixels;
    std::vector<uint8_t> covered;
    std::vector<uint32_t> depth; // the reference's depth buffer (D24), for depth textures drawn into
};

} // namespace conformance
