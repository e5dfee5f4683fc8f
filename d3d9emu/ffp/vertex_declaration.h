// Vertex declarations: CreateVertexDeclaration's rules, the FVF codes they stand for, and
// what fixed-function vertex processing reads from them.
//
// The backends read one vertex layout, FvfLayout's: floats at offsets of one stream,
// colours as D3DCOLOR. A declaration that is that already (one stream, FVF types, position
// first) is drawn from its stream as it is. Any other (several streams, SHORT4N normals,
// FLOAT16 texture coordinates, instance data...) is gathered at draw time into packed
// vertices of the FVF it stands for, so both backends read the same numbers.
#pragma once

#include "ffp/fvf.h"

#include <d3d9.h>

#include <cstdint>
#include <vector>

namespace d3d9emu {

constexpr unsigned kDeclarationStreams = 16;

// Bytes of a D3DDECLTYPE; 0 for UNUSED and undefined types.
unsigned declTypeSize(BYTE type);

// CreateVertexDeclaration's checks, as Windows answers them: the elements up to D3DDECL_END
// (at most MAXD3DDECLLENGTH) into `out`, or E_FAIL for an UNUSED or undefined type, an offset
// that is not a multiple of 4, a stream past 15, an undefined usage or method.
HRESULT readDeclaration(const D3DVERTEXELEMENT9 *elements, std::vector<D3DVERTEXELEMENT9> &out);

// The elements SetFVF makes of an FVF code: FVF order, packed in stream 0. Unlike D3DX's
// converter it takes XYZW (a FLOAT4 position) and five betas (the fifth as FLOAT1 blend
// indices). False for codes D3D9 refuses. `asReported`: with the quirk Windows' answer to
// GetDeclaration has (XYZB2 | LASTBETA_D3DCOLOR as a D3DCOLOR weight and UBYTE4 indices);
// without it, the elements the vertex really holds, which a draw reads.
bool declarationFromFvf(DWORD fvf, std::vector<D3DVERTEXELEMENT9> &out, bool asReported = true);

// The FVF code of a declaration that is one: FVF order, FVF types, packed from offset 0 of
// stream 0, default method. False when no code describes it.
bool fvfFromDeclaration(const D3DVERTEXELEMENT9 *elements, DWORD &fvf);

// One element fixed function reads, and where it goes in a gathered vertex.
struct GatherElement {
    uint8_t stream = 0;
    uint16_t offset = 0;
    BYTE type = D3DDECLTYPE_FLOAT1;
    uint16_t to = 0;    // byte offset in the gathered vertex
    uint8_t floats = 0; // floats written there; 0: one D3DCOLOR
};

// What vertex blending reads besides: BLENDWEIGHT 0, BLENDINDICES 0, and for tweening
// POSITION 1 and NORMAL 1 (`floats` unused; type 0xFF where the declaration has none).
struct BlendInputs {
    GatherElement weights, indices, position1, normal1;
    BlendInputs() { weights.type = indices.type = position1.type = normal1.type = 0xFF; }
};

// What fixed-function processing reads of a declaration.
struct VertexInputs {
    FvfLayout layout;          // the gathered vertex: packed in FVF order
    std::vector<GatherElement> gather; // what to copy into each gathered vertex
    int directStream = -1;     // >= 0: that stream can be drawn as it is, with...
    FvfLayout directLayout;    // ...its own offsets and the extent as the vertex size
    uint16_t streams = 0;      // bit s: stream s is read
    uint16_t extent[kDeclarationStreams] = {}; // bytes of one vertex each stream must hold
    // Vertex blending's elements, read only when blending is on: their streams and extents.
    BlendInputs blend;
    uint16_t blendStreams = 0;
    uint16_t blendExtent[kDeclarationStreams] = {};
};

// POSITION (or POSITIONT) 0, NORMAL 0, PSIZE 0, COLOR 0 and 1, TEXCOORD 0-7 are read, and
// for vertex blending BLENDWEIGHT, BLENDINDICES, POSITION 1 and NORMAL 1; the other usages
// (tangents, fog, ...) are not.
VertexInputs fixedFunctionInputs(const std::vector<D3DVERTEXELEMENT9> &elements);

// One stream as a draw reads it: vertex v is at data + v * stride, or every vertex is vertex
// `fixedVertex` when it is not negative (a stream of instance data).
struct StreamRead {
    const uint8_t *data = nullptr;
    uint32_t stride = 0;
    int64_t fixedVertex = -1;
};

// An element's value as D3D9 expands it to four floats; what the type lacks is (0, 0, 0, 1).
void decodeElement(BYTE type, const uint8_t *p, float v[4]);

// Writes `count` vertices of inputs.layout, from vertex `first` on, to `out`.
void gatherVertices(const VertexInputs &inputs, const StreamRead streams[kDeclarationStreams], uint32_t first,
                    uint32_t count, uint8_t *out);

} // namespace d3d9emu
