// Vertex blending (D3DRS_VERTEXBLEND with INDEXEDVERTEXBLENDENABLE, and tweening), done on
// a draw's gathered vertices: each position and normal goes to world space by its own blend
// of world matrices, and the draw is then reduced with an identity world matrix. That is
// exact, not an approximation: D3D9 blends p * W_i and n * W_i^-T and applies the view and
// projection after, which are the same for every matrix. Both backends draw what results.
#pragma once

#include "ffp/vertex_declaration.h"
#include "state/device_state.h"

namespace d3d9emu {

struct BlendSetup {
    unsigned matrices = 0; // blended matrices (the vertex's weights + 1); 0: no blending
    bool indexed = false;  // matrix k is WORLDMATRIX(index k of the vertex), else WORLDMATRIX(k)
    bool tween = false;    // position and normal between stream data 0 and 1 by tweenFactor
    float tweenFactor = 0.0f;
    bool active() const { return matrices != 0; }
};

// What a draw blends, from the render states and what its vertices hold. None for
// pre-transformed vertices, or where it would only apply WORLDMATRIX(0).
BlendSetup blendSetupFor(const DWORD *renderStates, const VertexInputs &inputs);

// Blends `count` gathered vertices (inputs.layout, from vertex `first` of `streams`) in
// place: their positions and normals become world-space ones.
void blendVertices(const VertexInputs &inputs, const StreamRead streams[kDeclarationStreams], uint32_t first,
                   uint32_t count, const BlendSetup &setup, const std::array<D3DMATRIX, kMaxWorldMatrices> &world,
                   uint8_t *gathered);

} // namespace d3d9emu
