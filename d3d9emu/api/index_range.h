// The smallest and largest index of a run of 16- or 32-bit indices: what a draw really
// reads of its vertices (MinVertexIndex and NumVertices are hints programs get wrong).
#pragma once

#include <cstdint>
#include <limits>

namespace d3d9emu::api {

struct IndexRange {
    uint32_t min = std::numeric_limits<uint32_t>::max(); // max and 0 when count is 0
    uint32_t max = 0;
};

// On SIMD lanes chosen at run time: a 200,000-vertex mesh's indices are scanned at every
// draw, and one at a time that was 2% of the many-lights frame.
IndexRange scanIndices(const uint8_t *data, bool index32, uint32_t first, uint32_t count);

} // namespace d3d9emu::api
