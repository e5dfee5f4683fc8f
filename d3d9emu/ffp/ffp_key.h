// FfpKey: the fixed-function vertex program one draw needs, and nothing more.
// FfpConstants: the numbers that program reads. Both are made from the DeviceState and
// the vertex layout by reduceFfp(); backends see only these, never the device state.
#pragma once

#include "ffp/fvf.h"
#include "state/device_state.h"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace d3d9emu {

// Where a lighting colour comes from, after D3D9's fallback to the material when the
// vertex lacks the colour that D3DRS_*MATERIALSOURCE names.
enum class ColorSource : uint8_t { Material = 0, VertexDiffuse = 1, VertexSpecular = 2 };

enum class LightKind : uint8_t { Point = D3DLIGHT_POINT, Spot = D3DLIGHT_SPOT, Directional = D3DLIGHT_DIRECTIONAL };

// One texture stage of the pixel program, after D3D9's rules: a stage that reads TEXTURE
// with no texture bound passes CURRENT on; arguments an operation does not read are zero.
struct StageKey {
    uint8_t colorOp;     // D3DTOP
    uint8_t alphaOp;
    uint8_t colorArg[3]; // ARG1, ARG2, ARG0 (D3DTA_* with its modifiers)
    uint8_t alphaArg[3];
    uint8_t resultTemp;  // D3DTSS_RESULTARG is D3DTA_TEMP (else CURRENT)
    uint8_t sampled;     // an argument reads TEXTURE: the stage samples its texture
    // Its texture coordinates, made by the vertex program for sampled stages:
    uint8_t texGen;         // D3DTSS_TCI_* >> 16
    uint8_t coordSet;       // the vertex's set (PASSTHRU)
    uint8_t coordSize;      // floats in that set, 0 when the vertex has none
    uint8_t transformCount; // D3DTTFF_COUNTn: through D3DTS_TEXTUREn; 0: as they are
    uint8_t projected;      // D3DTTFF_PROJECTED: divided by the last counted coordinate
    uint8_t textureKind;    // backend::TextureKind of its texture: (u, v), a cube's (u, v, w) direction, a volume's (u, v, w) or a depth map's (u, v) and reference w
};

// Plain bytes, zero-initialised, compared and hashed bytewise.
struct FfpKey {
    uint8_t transformed;  // XYZRHW: no transform, no lighting
    uint8_t lighting;     // D3DRS_LIGHTING and the vertex has a position to light
    uint8_t hasNormal;
    uint8_t hasDiffuse;
    uint8_t hasSpecular;
    uint8_t specular;     // D3DRS_SPECULARENABLE (lit specular is computed only then)
    uint8_t localViewer;
    uint8_t normalize;
    ColorSource diffuseSource;
    ColorSource ambientSource;
    ColorSource specularSource;
    ColorSource emissiveSource;
    uint8_t lightCount;
    LightKind lightKinds[kMaxActiveLights];
    // Vertex fog: D3DFOGMODE of the factor computed per vertex into the specular alpha
    // (0: none), from the camera-space depth or, with RANGEFOGENABLE, the distance.
    uint8_t vertexFog;
    uint8_t rangeFog;
    // The pixel half: the texture stages before the first DISABLE, none when the
    // cascade only passes the diffuse colour on (the vertex colour is written as it is).
    uint8_t stageCount;
    uint8_t alphaTest;   // the output merger's alpha test runs (on the stage result)
    // Fog, blended in after the stages and specular: the factor is per pixel (tableFog,
    // a D3DFOGMODE, from the depth or, with wFog, the eye distance w) or the specular alpha.
    uint8_t fog;
    uint8_t tableFog;
    uint8_t wFog;
    // User clip planes: bit i, plane i of FfpConstants::clipPlanes clips (never for XYZRHW).
    uint8_t clipPlanes;
    StageKey stages[kMaxTextureStages];

    FfpKey() { std::memset(this, 0, sizeof *this); }
    bool operator==(const FfpKey &o) const { return std::memcmp(this, &o, sizeof *this) == 0; }
    bool operator!=(const FfpKey &o) const { return !(*this == o); }
    size_t hash() const;
};

struct FfpKeyHash {
    size_t operator()(const FfpKey &k) const { return k.hash(); }
};

struct Color4 {
    float r, g, b, a;
};

struct LightConstants {
    Color4 diffuse, specular, ambient;
    float position[3];   // camera space
    float direction[3];  // camera space, unit length, the way the light shines
    float range;
    float falloff;
    float attenuation[3];
    float cosHalfTheta;  // spot: inner cone
    float cosHalfPhi;    // spot: outer cone
};

struct FfpConstants {
    float worldView[4][4];      // row-vector convention: p_camera = p * worldView
    float worldViewProj[4][4];  // p_clip = p * worldViewProj
    float normalMatrix[3][3];   // n_camera = n * normalMatrix, (worldView^-1)^T
    LightConstants lights[kMaxActiveLights];
    Color4 materialDiffuse, materialAmbient, materialSpecular, materialEmissive;
    float materialPower;
    Color4 globalAmbient;
    Color4 textureFactor;                        // D3DRS_TEXTUREFACTOR
    Color4 stageConstant[kMaxTextureStages];     // D3DTSS_CONSTANT
    float textureMatrix[kMaxTextureStages][4][4]; // D3DTS_TEXTUREn, row vectors, by stage
    Color4 fogColor;
    float fogStart, fogEnd, fogDensity;
    // BUMPENVMAP stages: D3DTSS_BUMPENVMAT00, 01, 10, 11; BUMPENVLSCALE and LOFFSET.
    float bumpMatrix[kMaxTextureStages][4];
    float bumpLuminance[kMaxTextureStages][2];
    // The user clip planes in clip space: a vertex stays where dot(plane, clip position) >= 0.
    float clipPlanes[kMaxClipPlanes][4];
};

// D3D9's fog factor (1: no fog) of a distance or depth `d`: LINEAR (end - d) / (end - start),
// and 0 (all fog) where start == end whatever d, as Windows gives it (Wine's visual.c
// fog_test); EXP e^(-density d), EXP2 e^(-(density d)^2); clamped to [0, 1].
float fogFactor(uint8_t mode, float d, const FfpConstants &c);

// Which lights are active for a draw: the enabled ones of a defined type, lowest index
// first, at most 8.
unsigned activeLights(const DeviceState &state, const LightSlot *out[kMaxActiveLights]);

// `worldInVertices`: the vertices are in world space already (vertex blending did it), so
// the world matrix is taken as the identity.
void reduceFfp(const DeviceState &state, const FvfLayout &layout, FfpKey &key, FfpConstants &constants,
               bool worldInVertices = false);

} // namespace d3d9emu
