// The lit vertex fetch on SIMD lanes: positions to clip and camera space and normals to
// camera space for whole groups of vertices, with Highway's instruction set chosen at run
// time. The arithmetic is the scalar fetch's, operation for operation (no fused
// multiply-adds: this file is built with -ffp-contract=off), so the bits are the same.
#pragma once

#include "backends/cpu/vertex_processor.h"

namespace d3d9emu::backend::cpu {

// Fetches vertices [0, n) of the batch (n a multiple of the lane count, at most
// batch.count) and returns n; stops early at a group whose normal's square overflows
// (the scalar fetch scales those first). Positions must be XYZ (no W), the stride a
// multiple of 4.
unsigned fetchLitLanes(const FfpConstants &c, const FvfLayout &layout, const VertexInput &in, uint32_t first,
                       VertexBatch &b, ClipVertex *out, bool hasNormal, bool normalize);

// One light's stage (see vertex_processor.cpp) for vertices [0, n) of the batch on lanes,
// n a multiple of the lane count; returns n. The same arithmetic as the scalar stage, in
// its order, and std::pow itself on each lane that needs it.
unsigned lightLanes(LightKind kind, bool hasNormal, bool specular, bool localViewer, const LightConstants &l,
                    float power, VertexBatch &b);

// The material combine (finishLit in vertex_processor.cpp) for vertices [0, n) of the
// batch on four lanes, n the largest multiple of four; returns n (0 where the target has
// no four-lane vectors). Its arithmetic in its order: the same bits.
unsigned finishLitLanes(const VertexRoutine &r, const FfpConstants &c, const VertexBatch &b, ClipVertex *out);

} // namespace d3d9emu::backend::cpu
