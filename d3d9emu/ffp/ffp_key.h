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
};

// Which lights are active for a draw: the enabled ones of a defined type, lowest index
// first, at most 8.
unsigned activeLights(const DeviceState &state, const LightSlot *out[kMaxActiveLights]);

void reduceFfp(const DeviceState &state, const FvfLayout &layout, FfpKey &key, FfpConstants &constants);

} // namespace d3d9emu
