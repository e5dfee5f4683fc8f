// Device9::ProcessVertices: software vertex processing into a vertex buffer. The set
// declaration's vertices go through the fixed-function vertex pipeline a draw would run
// (the CPU backend's, whichever backend draws: this is D3D9's software vertex processing)
// and come out as the destination's FVF holds them: screen x, y, z and 1/w, the lit (or
// copied) colours with the vertex fog factor in the specular alpha, and the other fields
// copied from the source.
//
// Where the documentation leaves it open, as Wine's d3d9 does: every vertex is mapped to
// the screen (none is left in projection space for clipping), texture coordinate sets are
// copied as the vertex holds them (texgen and texture transforms belong to the draw of the
// result, per stage), a colour the source lacks is written as D3D9's default (diffuse
// white, specular black), and the output declaration, when given, must be one an FVF code
// describes.
#include "api/device9.h"
#include "backends/cpu/vertex_processor.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace d3d9emu::api {

namespace {

uint32_t packColor(const float *rgba)
{
    auto byte = [](float v) -> uint32_t {
        if (!(v > 0.0f)) return 0; // NaN too
        return v >= 1.0f ? 255u : uint32_t(v * 255.0f + 0.5f);
    };
    return byte(rgba[3]) << 24 | byte(rgba[0]) << 16 | byte(rgba[1]) << 8 | byte(rgba[2]);
}

// Vertices processed at a time, so a large call's working set stays bounded.
constexpr uint32_t kChunk = 4096;

} // namespace

HRESULT Device9::ProcessVertices(UINT srcStart, UINT destIndex, UINT count, IDirect3DVertexBuffer9 *destBuffer,
                                 IDirect3DVertexDeclaration9 *outputDeclaration, DWORD flags)
{
    const auto guard = lock();
    VertexBuffer9 *dest = static_cast<VertexBuffer9 *>(destBuffer);
    if (!dest) return D3DERR_INVALIDCALL;
    const DWORD fvf = outputDeclaration ? static_cast<VertexDeclaration9 *>(outputDeclaration)->fvf() : dest->fvf();
    FvfLayout to;
    if (fvf == 0 || !parseFvf(fvf, to) || to.blendWeights != 0) return D3DERR_INVALIDCALL;
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    if (position != D3DFVF_XYZ && position != D3DFVF_XYZRHW) return D3DERR_INVALIDCALL;
    backend::Buffer &out = dest->buffer();
    if ((uint64_t(destIndex) + count) * to.stride > out.size()) return D3DERR_INVALIDCALL;

    const VertexDeclaration9 *declaration = state_.vertexDeclaration;
    if (!declaration || !declaration->inputs().layout.hasPosition) return D3DERR_INVALIDCALL;
    blend_ = blendSetupFor(state_.renderStates.data(), declaration->inputs());
    HRESULT hr = checkStreams(nullptr);
    if (FAILED(hr)) return hr;
    if (count == 0) return D3D_OK;
    backend::DrawCall call;
    updateFfp(declaration->inputs().layout, blend_.active());
    if (FAILED(hr = sourceVertices(nullptr, srcStart, count, -1, call))) return hr;

    // The first source vertex, in the buffer or in the gathered copy.
    const FvfLayout &from = call.layout;
    const uint8_t *base = call.stream.data;
    if (call.stream.buffer) base = call.stream.buffer->lock(0, call.stream.buffer->size(), D3DLOCK_READONLY);
    base += call.stream.offset + size_t(call.minIndex) * call.stream.stride;
    const uint32_t stride = call.stream.stride;

    const D3DVIEWPORT9 &vp = state_.viewport;
    const DWORD pointSize = state_.renderStates[D3DRS_POINTSIZE]; // a float's bits
    const bool copyData = !(flags & D3DPV_DONOTCOPYDATA);
    backend::cpu::VertexProcessor processor;
    std::vector<backend::cpu::ClipVertex> processed(std::min(count, kChunk));
    std::vector<uint8_t> written(size_t(std::min(count, kChunk)) * to.stride);
    for (uint32_t first = 0; first < count; first += kChunk) {
        const uint32_t n = std::min(count - first, kChunk);
        const backend::cpu::VertexInput input{base + size_t(first) * stride, stride, n};
        processor.run(ffpKey_, ffpConstants_, from, input, processed.data());
        // Composed in a copy of the destination's bytes (what is not written keeps them, as
        // DONOTCOPYDATA asks), so a destination overlapping the source is read before written.
        const uint32_t at = (destIndex + first) * to.stride;
        uint8_t *target = out.lock(at, n * to.stride, 0);
        std::memcpy(written.data(), target, size_t(n) * to.stride);
        for (uint32_t i = 0; i < n; ++i) {
            const backend::cpu::ClipVertex &v = processed[i];
            const uint8_t *src = input.base + size_t(i) * stride;
            uint8_t *d = written.data() + size_t(i) * to.stride;
            float xyzw[4] = {v.x, v.y, v.z, v.w}; // pre-transformed: already screen x, y, z, 1/w
            if (!from.transformed) backend::viewportTransform(vp, v.x, v.y, v.z, v.w, xyzw);
            std::memcpy(d, xyzw, position == D3DFVF_XYZRHW ? 16 : 12);
            if (to.diffuse >= 0) {
                const uint32_t c = packColor(v.color);
                std::memcpy(d + to.diffuse, &c, 4);
            }
            if (to.specular >= 0) {
                const uint32_t c = packColor(v.color + 4);
                std::memcpy(d + to.specular, &c, 4);
            }
            if (!copyData) continue;
            if (to.normal >= 0) {
                float normal[3] = {0, 0, 0};
                if (from.normal >= 0) std::memcpy(normal, src + from.normal, sizeof normal);
                std::memcpy(d + to.normal, normal, sizeof normal);
            }
            if (to.pointSize >= 0) {
                const void *size = from.pointSize >= 0 ? static_cast<const void *>(src + from.pointSize) : &pointSize;
                std::memcpy(d + to.pointSize, size, 4);
            }
            for (unsigned t = 0; t < to.texCoordCount; ++t) {
                float coords[4] = {0, 0, 0, 0};
                if (t < from.texCoordCount)
                    std::memcpy(coords, src + from.texCoord[t], 4 * std::min(from.texCoordSize[t], to.texCoordSize[t]));
                std::memcpy(d + to.texCoord[t], coords, 4 * to.texCoordSize[t]);
            }
        }
        std::memcpy(target, written.data(), size_t(n) * to.stride);
        out.unlock();
    }
    if (call.stream.buffer) call.stream.buffer->unlock();
    return D3D_OK;
}

} // namespace d3d9emu::api
