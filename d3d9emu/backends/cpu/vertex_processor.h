// VertexProcessor: runs the fixed-function vertex program of an FfpKey over a vertex range.
// Each key gets a routine composed of stages instantiated for exactly what the key needs
// (fetch for the layout, one lighting stage per active light of its type, the material
// combine for the resolved sources), so no stage branches per vertex on a disabled feature.
// Routines are cached by key.
#pragma once

#include "ffp/ffp_key.h"

#include "util/thread_pool.h"

#include <cstdint>
#include <unordered_map>

namespace d3d9emu::backend::cpu {

// What per-pixel lighting (D3D9EMU_LIGHTING=per-pixel) interpolates: the camera-space
// position and normal, and the vertex's own diffuse and specular colours.
constexpr int kSurfaceFloats = 14;

// A processed vertex: clip-space position (or, for XYZRHW input, screen x, y, z and 1/w),
// then the diffuse and specular colours, RGBA each; with per-pixel lighting also the
// lighting inputs, or with texture stages their coordinates. A draw has one or the other
// (per-pixel lighting is for draws without stages), so they share their floats. Each
// vertex starts a cache line: the position and colours, which every draw writes and
// reads, are then one line, not two for most vertices.
struct alignas(64) ClipVertex {
    float x, y, z, w;
    float color[8];
    union {
        float surface[kSurfaceFloats];
        float tex[kMaxTextureStages][4]; // each sampled stage's coordinates, after texgen and transform
    };
};
static_assert(kSurfaceFloats <= kMaxTextureStages * 4, "the surface lies within the texture coordinates' floats");

constexpr unsigned kVertexBatch = 64;

// Structure-of-arrays working set of one batch of vertices.
struct VertexBatch {
    unsigned count;
    float px[kVertexBatch], py[kVertexBatch], pz[kVertexBatch]; // camera space
    float nx[kVertexBatch], ny[kVertexBatch], nz[kVertexBatch]; // camera space
    float diffuse[4][kVertexBatch];  // vertex colours, RGBA
    float specular[4][kVertexBatch];
    float ambientSum[3][kVertexBatch];
    float diffuseSum[3][kVertexBatch];
    float specularSum[4][kVertexBatch];
};

struct VertexInput {
    const uint8_t *base; // first vertex
    uint32_t stride;
    uint32_t count;
};

using FetchStage = void (*)(const FfpConstants &, const FvfLayout &, const VertexInput &, uint32_t first,
                            VertexBatch &, ClipVertex *out);
using LightStage = void (*)(const LightConstants &, float power, VertexBatch &);
struct VertexRoutine {
    FetchStage fetch = nullptr;
    bool lit = false; // the lights and the material combine run; else fetch writes the colours
    unsigned lightCount = 0;
    LightStage lights[kMaxActiveLights] = {};
    // The material combine's colour sources (diffuse, ambient, specular, emissive) and
    // whether it computes specular.
    ColorSource sources[4] = {};
    bool specular = false;
};

// Builds the routine of a key (exposed for tests that look at the composition).
VertexRoutine buildVertexRoutine(const FfpKey &key);

// Runs a lit routine's light and combine stages over a batch whose positions, normals and
// vertex colours are filled in: per vertex, or per pixel.
void lightBatch(const VertexRoutine &routine, const FfpConstants &constants, VertexBatch &batch, ClipVertex *out);

class VertexProcessor {
public:
    // keepSurface: also store each lit vertex's lighting inputs, for per-pixel lighting.
    // With a pool, large draws are split into runs of batches over its threads (each
    // vertex is computed alone, so the bits do not depend on the split).
    // Returns the key's routine, which per-pixel lighting runs again at the pixels.
    const VertexRoutine &run(const FfpKey &key, const FfpConstants &constants, const FvfLayout &layout,
                             const VertexInput &input, ClipVertex *out, bool keepSurface = false,
                             ThreadPool *pool = nullptr);

    uint64_t keysSeen() const { return routines_.size(); }
    uint64_t cacheHits() const { return hits_; }

private:
    const VertexRoutine &routineFor(const FfpKey &key);
    std::unordered_map<FfpKey, VertexRoutine, FfpKeyHash> routines_;
    const VertexRoutine *last_ = nullptr;
    FfpKey lastKey_;
    uint64_t hits_ = 0;
};

} // namespace d3d9emu::backend::cpu
