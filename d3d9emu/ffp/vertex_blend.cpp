#include "ffp/vertex_blend.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace d3d9emu {

namespace {

bool has(const GatherElement &g) { return g.type != 0xFF; }

float floatState(DWORD bits)
{
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

// The normal matrix of a world matrix (row vectors: n' = n * N), by the rule of the unblended
// one (ffp_reduce.cpp): the upper 3 x 3 of the 4 x 4 inverse's transpose, or of the matrix's
// own transpose when it is singular.
void normalMatrixOf(const D3DMATRIX &m, float out[3][3])
{
    glm::dmat4 g; // column-vector form: the transpose of the row-vector matrix
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) g[r][c] = m.m[r][c];
    const double det = glm::determinant(g);
    const glm::dmat4 n = glm::transpose(det != 0.0 && std::isfinite(det) ? glm::inverse(g) : g);
    // n in column-vector terms; its memory is the row-vector matrix's.
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[r][c] = float(n[r][c]);
}

// The vertex's blend indices as matrix numbers: UBYTE4's bytes, D3DCOLOR's in (R, G, B, A)
// order (its decoded floats times 255), other types' values rounded.
void indicesOf(const GatherElement &g, const uint8_t *p, unsigned out[4])
{
    float v[4];
    decodeElement(g.type, p, v);
    const float scale = g.type == D3DDECLTYPE_D3DCOLOR ? 255.0f : 1.0f;
    for (int k = 0; k < 4; ++k) {
        const float x = std::isfinite(v[k]) ? v[k] * scale : 0.0f;
        out[k] = unsigned(std::lround(std::clamp(x, 0.0f, float(kMaxWorldMatrices - 1))));
    }
}

} // namespace

BlendSetup blendSetupFor(const DWORD *rs, const VertexInputs &in)
{
    BlendSetup b;
    if (in.layout.transformed) return b;
    const DWORD mode = rs[D3DRS_VERTEXBLEND];
    b.indexed = rs[D3DRS_INDEXEDVERTEXBLENDENABLE] != 0 && has(in.blend.indices);
    if (mode >= D3DVBF_1WEIGHTS && mode <= D3DVBF_3WEIGHTS) b.matrices = mode + 1;
    else if (mode == D3DVBF_0WEIGHTS && b.indexed) b.matrices = 1; // WORLDMATRIX(the first index)
    else if (mode == D3DVBF_TWEENING && has(in.blend.position1)) {
        b.matrices = 1;
        b.indexed = false;
        b.tween = true;
        const float f = floatState(rs[D3DRS_TWEENFACTOR]);
        b.tweenFactor = std::isfinite(f) ? f : 0.0f;
    }
    return b;
}

void blendVertices(const VertexInputs &in, const StreamRead streams[kDeclarationStreams], uint32_t first,
                   uint32_t count, const BlendSetup &setup, const std::array<D3DMATRIX, kMaxWorldMatrices> &world,
                   uint8_t *gathered)
{
    const FvfLayout &layout = in.layout;
    const BlendInputs &bi = in.blend;
    bool normalReady[kMaxWorldMatrices] = {};
    float normalMatrices[kMaxWorldMatrices][3][3];
    auto elementAt = [&](const GatherElement &g, uint32_t v) {
        const StreamRead &s = streams[g.stream];
        const uint64_t vertex = s.fixedVertex >= 0 ? uint64_t(s.fixedVertex) : uint64_t(first) + v;
        return s.data + vertex * s.stride + g.offset;
    };
    for (uint32_t v = 0; v < count; ++v) {
        uint8_t *out = gathered + size_t(v) * layout.stride;
        float p[3], n[3] = {};
        std::memcpy(p, out, sizeof p);
        if (layout.normal >= 0) std::memcpy(n, out + layout.normal, sizeof n);
        if (setup.tween) { // D3D9: (1 - factor) * the first position (normal) + factor * the second
            float p1[4], n1[4] = {n[0], n[1], n[2], 0.0f};
            decodeElement(bi.position1.type, elementAt(bi.position1, v), p1);
            if (has(bi.normal1)) decodeElement(bi.normal1.type, elementAt(bi.normal1, v), n1);
            for (int k = 0; k < 3; ++k) {
                p[k] += (p1[k] - p[k]) * setup.tweenFactor;
                n[k] += (n1[k] - n[k]) * setup.tweenFactor;
            }
        }
        float weights[4] = {1.0f, 0.0f, 0.0f, 0.0f};
        if (!setup.tween) {
            float w[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            if (has(bi.weights)) decodeElement(bi.weights.type, elementAt(bi.weights, v), w);
            float sum = 0.0f;
            for (unsigned k = 0; k + 1 < setup.matrices; ++k) sum += weights[k] = w[k];
            weights[setup.matrices - 1] = 1.0f - sum; // the last weight makes them add up to 1
        }
        unsigned index[4] = {0, 1, 2, 3};
        if (setup.indexed) indicesOf(bi.indices, elementAt(bi.indices, v), index);
        float bp[3] = {}, bn[3] = {};
        for (unsigned k = 0; k < setup.matrices; ++k) {
            const D3DMATRIX &m = world[index[k]];
            const float w = weights[k];
            for (int c = 0; c < 3; ++c) bp[c] += w * (p[0] * m.m[0][c] + p[1] * m.m[1][c] + p[2] * m.m[2][c] + m.m[3][c]);
            if (layout.normal < 0) continue;
            if (!normalReady[index[k]]) {
                normalMatrixOf(m, normalMatrices[index[k]]);
                normalReady[index[k]] = true;
            }
            const float (&nm)[3][3] = normalMatrices[index[k]];
            for (int c = 0; c < 3; ++c) bn[c] += w * (n[0] * nm[0][c] + n[1] * nm[1][c] + n[2] * nm[2][c]);
        }
        std::memcpy(out, bp, sizeof bp);
        if (layout.normal >= 0) std::memcpy(out + layout.normal, bn, sizeof bn);
    }
}

} // namespace d3d9emu
