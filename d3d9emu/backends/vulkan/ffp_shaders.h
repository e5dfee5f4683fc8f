// GLSL for the fixed-function pipeline. A specialised pair is written for each ShaderKey
// and holds only the terms that key needs; the uber-shader pair holds every term and
// branches on FfpUniforms. Both read one uniform block laid out as FfpUniforms (std140).
#pragma once

#include "backends/backend.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace d3d9emu::backend::vk {

// Lines (and wireframe edges) drawn by D3D9's rule, one pixel per column or row whose
// centre the line crosses, and point fill's squares: the geometry shader makes a
// rectangle around each, the fragment shader keeps the pixels the CPU backend draws.
enum class RasterRule : uint8_t { Vulkan = 0, Lines = 1, Wireframe = 2, PointFill = 3 };

// What a draw's shaders are made from: the vertex program, and the two fragment choices.
struct ShaderKey {
    FfpKey vertex;        // uber: only transformed, the has* fields and the pixel half are kept
    uint8_t flat = 0;     // D3DSHADE_FLAT: colours from the provoking vertex
    uint8_t addSpecular = 0; // D3DRS_SPECULARENABLE: specular added after diffuse
    uint8_t uber = 0;
    uint8_t perPixel = 0;    // D3D9EMU_LIGHTING=per-pixel: lit in the fragment shader
    // D3D9's rules for what Vulkan rasterises otherwise, through a geometry shader:
    RasterRule raster = RasterRule::Vulkan;
    uint8_t alphaFunc = 0;   // D3DCMPFUNC of the alpha test, 0 without one
    // Point lists (Vulkan's own points): each vertex's PSIZE read, the distance scale, and
    // sprite texture coordinates (gl_PointCoord) for every stage.
    uint8_t pointSizeAttribute = 0, pointScale = 0, pointSprite = 0;

    ShaderKey() { std::memset(static_cast<void *>(this), 0, sizeof *this); }
    bool operator==(const ShaderKey &o) const { return std::memcmp(this, &o, sizeof *this) == 0; }
};

struct ShaderKeyHash {
    size_t operator()(const ShaderKey &k) const;
};

// d3d9Raster: the device has geometry shaders, so lines and point fill follow D3D9's rules.
ShaderKey shaderKeyFor(const DrawCall &call, bool uber, bool perPixelLighting, bool d3d9Raster);

// The uniform block, std140: every member a vec4 or mat4, so C++ and GLSL agree on offsets.
struct FfpUniforms {
    struct Light {
        float diffuse[4], specular[4], ambient[4];
        float position[4];    // w: range
        float direction[4];   // w: falloff
        float attenuation[4]; // w: cos(theta / 2)
        float cone[4];        // x: cos(phi / 2), y: LightKind (uber)
    };
    float worldView[16], worldViewProj[16], normalMatrix[16];
    float materialDiffuse[4], materialAmbient[4], materialSpecular[4], materialEmissive[4], globalAmbient[4];
    float viewport[4];  // D3D9's viewport: X, Y, Width, Height
    float target[4];    // xy: 2 / render target size, z: point size, w: material power
    float depth[4];     // x: viewport MinZ, y: MaxZ, z: D3DRS_LASTPIXEL, w: D3DRS_CULLMODE
    int32_t flags[4];   // x: position has w, y: light count, z: uber bits (kUber*), w: snap positions
    int32_t sources[4]; // uber: diffuse, ambient, specular, emissive ColorSource
    Light lights[kMaxActiveLights];
    float textureMatrix[kMaxTextureStages][16]; // D3DTS_TEXTUREn of each stage
    float textureFactor[4];
    float stageConstant[kMaxTextureStages][4];
    float alphaTest[4]; // x: D3DRS_ALPHAREF (0-255)
    float fog[4];       // start, end, density
    float fogColor[4];
    float bumpMatrix[kMaxTextureStages][4];    // BUMPENVMAT00, 01, 10, 11 of each stage
    float bumpLuminance[kMaxTextureStages][4]; // BUMPENVLSCALE, BUMPENVLOFFSET
    float clipPlanes[kMaxClipPlanes][4];       // in clip space (FfpConstants::clipPlanes)
    float pointScale[4];                       // D3DRS_POINTSCALE_A, B, C
    float pointRange[4];                       // D3DRS_POINTSIZE_MIN, MAX (at most 64), POINTSIZE
};

enum : int32_t { kUberLighting = 1, kUberSpecular = 2, kUberLocalViewer = 4, kUberNormalize = 8, kUberAddSpecular = 16 };

void fillUniforms(const DrawCall &call, uint32_t targetWidth, uint32_t targetHeight, FfpUniforms &out);

std::string vertexShaderGlsl(const ShaderKey &key);
std::string fragmentShaderGlsl(const ShaderKey &key);
// For keys whose raster rule is not Vulkan's.
std::string geometryShaderGlsl(const ShaderKey &key);

// Vertex attribute locations.
// Vertex attribute locations; texture coordinate set n is at kTexCoordLocation + n.
enum : uint32_t { kPositionLocation = 0, kNormalLocation = 1, kDiffuseLocation = 2, kSpecularLocation = 3,
                  kTexCoordLocation = 4, kPointSizeLocation = 12 };
// Each sampled stage's texture is binding n of set 1.
constexpr uint32_t kTextureSet = 1;

} // namespace d3d9emu::backend::vk
