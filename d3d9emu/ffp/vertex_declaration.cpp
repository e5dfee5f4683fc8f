#include "ffp/vertex_declaration.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace d3d9emu {

namespace {

constexpr BYTE kTypeSize[MAXD3DDECLTYPE] = {4, 8, 12, 16, 4, 4, 4, 8, 4, 4, 8, 4, 8, 4, 4, 4, 8};
constexpr BYTE kTypeComponents[MAXD3DDECLTYPE] = {1, 2, 3, 4, 4, 4, 2, 4, 4, 2, 4, 2, 4, 3, 3, 2, 4};

BYTE floatType(unsigned n) { return BYTE(D3DDECLTYPE_FLOAT1 + (n - 1)); }

unsigned components(BYTE type) { return type < MAXD3DDECLTYPE ? kTypeComponents[type] : 0; }

DWORD texCoordFormat(unsigned floats)
{
    return floats == 1 ? D3DFVF_TEXTUREFORMAT1 : floats == 3 ? D3DFVF_TEXTUREFORMAT3
                       : floats == 4 ? D3DFVF_TEXTUREFORMAT4 : D3DFVF_TEXTUREFORMAT2;
}

float halfToFloat(uint16_t h)
{
    const uint32_t sign = uint32_t(h & 0x8000) << 16, exponent = (h >> 10) & 0x1F, mantissa = h & 0x3FF;
    if (exponent == 0) { // zero and subnormals: mantissa x 2^-24, exact in float
        const float v = float(mantissa) * (1.0f / 16777216.0f);
        return sign ? -v : v;
    }
    // Normal numbers re-biased (15 to 127); infinities and NaNs keep an all-ones exponent.
    const uint32_t bits = sign | (exponent == 31 ? 0xFFu : exponent + 112) << 23 | mantissa << 13;
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

// The body of decodeElement, inlined where the type is known for a whole loop.
[[gnu::always_inline]] inline void decodeInline(BYTE type, const uint8_t *p, float v[4])
{
    // The normalised types' divisors (255, 32767, 65535, 511), as reciprocals: within an ulp.
    constexpr float kByte = 1.0f / 255.0f, kShort = 1.0f / 32767.0f, kUnsignedShort = 1.0f / 65535.0f,
                    kDec = 1.0f / 511.0f;
    v[0] = v[1] = v[2] = 0.0f;
    v[3] = 1.0f;
    auto loadU32 = [p] {
        uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
    };
    auto loadI16 = [p](int i) {
        int16_t s;
        std::memcpy(&s, p + 2 * i, 2);
        return s;
    };
    auto loadU16 = [p](int i) {
        uint16_t s;
        std::memcpy(&s, p + 2 * i, 2);
        return s;
    };
    const unsigned n = components(type);
    switch (type) {
    case D3DDECLTYPE_FLOAT1: case D3DDECLTYPE_FLOAT2: case D3DDECLTYPE_FLOAT3: case D3DDECLTYPE_FLOAT4:
        std::memcpy(v, p, 4 * n);
        break;
    case D3DDECLTYPE_D3DCOLOR: { // ARGB in a DWORD, read as (R, G, B, A)
        const uint32_t c = loadU32();
        v[0] = float((c >> 16) & 0xFF) * kByte;
        v[1] = float((c >> 8) & 0xFF) * kByte;
        v[2] = float(c & 0xFF) * kByte;
        v[3] = float(c >> 24) * kByte;
        break;
    }
    case D3DDECLTYPE_UBYTE4:
        for (int i = 0; i < 4; ++i) v[i] = float(p[i]);
        break;
    case D3DDECLTYPE_UBYTE4N:
        for (int i = 0; i < 4; ++i) v[i] = float(p[i]) * kByte;
        break;
    case D3DDECLTYPE_SHORT2: case D3DDECLTYPE_SHORT4:
        for (unsigned i = 0; i < n; ++i) v[i] = float(loadI16(i));
        break;
    case D3DDECLTYPE_SHORT2N: case D3DDECLTYPE_SHORT4N: // divided by 32767, as documented
        for (unsigned i = 0; i < n; ++i) v[i] = float(loadI16(i)) * kShort;
        break;
    case D3DDECLTYPE_USHORT2N: case D3DDECLTYPE_USHORT4N:
        for (unsigned i = 0; i < n; ++i) v[i] = float(loadU16(i)) * kUnsignedShort;
        break;
    case D3DDECLTYPE_UDEC3: {
        const uint32_t c = loadU32();
        for (int i = 0; i < 3; ++i) v[i] = float((c >> (10 * i)) & 0x3FF);
        break;
    }
    case D3DDECLTYPE_DEC3N: {
        const uint32_t c = loadU32();
        for (int i = 0; i < 3; ++i) {
            int x = int((c >> (10 * i)) & 0x3FF);
            if (x & 0x200) x -= 0x400;
            v[i] = float(x) * kDec;
        }
        break;
    }
    case D3DDECLTYPE_FLOAT16_2: case D3DDECLTYPE_FLOAT16_4:
        for (unsigned i = 0; i < n; ++i) v[i] = halfToFloat(loadU16(i));
        break;
    default: break;
    }
}

} // namespace

void decodeElement(BYTE type, const uint8_t *p, float v[4]) { decodeInline(type, p, v); }

namespace {

[[gnu::always_inline]] inline uint32_t packColor(const float v[4])
{
    // Clamped to [0, 1] (NaN to 0), then to the nearest step (halves up: the values are >= 0).
    auto byte = [](float f) { return uint32_t((f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f) * 255.0f + 0.5f); };
    return byte(v[3]) << 24 | byte(v[0]) << 16 | byte(v[1]) << 8 | byte(v[2]);
}

class ElementWriter {
public:
    explicit ElementWriter(std::vector<D3DVERTEXELEMENT9> &out) : out_(out) { out_.clear(); }
    void add(BYTE type, BYTE usage, BYTE index)
    {
        out_.push_back(D3DVERTEXELEMENT9{0, WORD(offset_), type, D3DDECLMETHOD_DEFAULT, usage, index});
        offset_ += kTypeSize[type];
    }

private:
    std::vector<D3DVERTEXELEMENT9> &out_;
    unsigned offset_ = 0;
};

// Reads a declaration element by element in FVF order: take() accepts the next element if it
// is the one expected, at the offset where the previous one ended.
class FvfOrderReader {
public:
    explicit FvfOrderReader(const D3DVERTEXELEMENT9 *decl) : e_(decl) {}
    bool take(BYTE usage, BYTE type, int index) // index -1: any
    {
        if (atEnd() || e_->Stream != 0 || e_->Usage != usage || e_->Type != type || e_->Offset != offset_ ||
            e_->Method != D3DDECLMETHOD_DEFAULT || (index >= 0 && e_->UsageIndex != index))
            return false;
        offset_ += kTypeSize[type];
        ++e_;
        return true;
    }
    // The floats of a FLOAT1..FLOAT4 element of `usage`, taken; 0 if there is none.
    unsigned takeFloats(BYTE usage, int index)
    {
        for (unsigned n = 1; n <= 4; ++n)
            if (take(usage, floatType(n), index)) return n;
        return 0;
    }
    bool atEnd() const { return e_->Stream == 0xFF; }

private:
    const D3DVERTEXELEMENT9 *e_;
    unsigned offset_ = 0;
};

} // namespace

unsigned declTypeSize(BYTE type) { return type < MAXD3DDECLTYPE ? kTypeSize[type] : 0; }

HRESULT readDeclaration(const D3DVERTEXELEMENT9 *elements, std::vector<D3DVERTEXELEMENT9> &out)
{
    out.clear();
    for (unsigned i = 0;; ++i) {
        const D3DVERTEXELEMENT9 &e = elements[i];
        if (e.Stream == 0xFF && e.Type == D3DDECLTYPE_UNUSED) return D3D_OK;
        if (i == MAXD3DDECLLENGTH) return E_FAIL; // no D3DDECL_END where it must be
        if (e.Stream >= kDeclarationStreams || e.Type >= MAXD3DDECLTYPE || (e.Offset & 3) ||
            e.Method > D3DDECLMETHOD_LOOKUPPRESAMPLED || e.Usage > MAXD3DDECLUSAGE || e.UsageIndex > MAXD3DDECLUSAGEINDEX)
            return E_FAIL;
        out.push_back(e);
    }
}

bool declarationFromFvf(DWORD fvf, std::vector<D3DVERTEXELEMENT9> &out, bool asReported)
{
    FvfLayout layout;
    if (!parseFvf(fvf, layout)) return false;
    ElementWriter w(out);
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    if (position == D3DFVF_XYZRHW) w.add(D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT, 0);
    else if (position == D3DFVF_XYZW) w.add(D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITION, 0);
    else if (position != 0) w.add(D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION, 0);
    if (layout.blendWeights) {
        const bool ubyte4 = fvf & D3DFVF_LASTBETA_UBYTE4, color = fvf & D3DFVF_LASTBETA_D3DCOLOR;
        // Five betas always end in blend indices, FLOAT1 when no LASTBETA flag says otherwise.
        const bool indices = ubyte4 || color || layout.blendWeights == 5;
        const unsigned weights = layout.blendWeights - (indices ? 1 : 0);
        // Windows' recorded quirk: XYZB2 with LASTBETA_D3DCOLOR is a D3DCOLOR weight and UBYTE4 indices.
        const bool b2Color = asReported && layout.blendWeights == 2 && color;
        if (weights) w.add(b2Color ? BYTE(D3DDECLTYPE_D3DCOLOR) : floatType(weights), D3DDECLUSAGE_BLENDWEIGHT, 0);
        if (indices) {
            const BYTE type = ubyte4 || b2Color ? D3DDECLTYPE_UBYTE4 : color ? D3DDECLTYPE_D3DCOLOR : D3DDECLTYPE_FLOAT1;
            w.add(type, D3DDECLUSAGE_BLENDINDICES, 0);
        }
    }
    if (fvf & D3DFVF_NORMAL) w.add(D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL, 0);
    if (fvf & D3DFVF_PSIZE) w.add(D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_PSIZE, 0);
    if (fvf & D3DFVF_DIFFUSE) w.add(D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 0);
    if (fvf & D3DFVF_SPECULAR) w.add(D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 1);
    for (unsigned i = 0; i < layout.texCoordCount; ++i)
        w.add(floatType(layout.texCoordSize[i]), D3DDECLUSAGE_TEXCOORD, BYTE(i));
    return true;
}

bool fvfFromDeclaration(const D3DVERTEXELEMENT9 *elements, DWORD &fvf)
{
    fvf = 0;
    FvfOrderReader r(elements);
    DWORD out = 0;
    if (r.take(D3DDECLUSAGE_POSITION, D3DDECLTYPE_FLOAT3, -1)) {
        out = D3DFVF_XYZ;
        const unsigned weights = r.takeFloats(D3DDECLUSAGE_BLENDWEIGHT, 0);
        DWORD last = 0;
        if (r.take(D3DDECLUSAGE_BLENDINDICES, D3DDECLTYPE_UBYTE4, 0)) last = D3DFVF_LASTBETA_UBYTE4;
        else if (r.take(D3DDECLUSAGE_BLENDINDICES, D3DDECLTYPE_D3DCOLOR, 0)) last = D3DFVF_LASTBETA_D3DCOLOR;
        const unsigned betas = weights + (last ? 1 : 0);
        if (betas) out = (D3DFVF_XYZB1 + 2 * (betas - 1)) | last;
    } else if (r.take(D3DDECLUSAGE_POSITIONT, D3DDECLTYPE_FLOAT4, -1)) {
        out = D3DFVF_XYZRHW;
    }
    if (r.take(D3DDECLUSAGE_NORMAL, D3DDECLTYPE_FLOAT3, -1)) out |= D3DFVF_NORMAL;
    if (r.take(D3DDECLUSAGE_PSIZE, D3DDECLTYPE_FLOAT1, 0)) out |= D3DFVF_PSIZE;
    if (r.take(D3DDECLUSAGE_COLOR, D3DDECLTYPE_D3DCOLOR, 0)) out |= D3DFVF_DIFFUSE;
    if (r.take(D3DDECLUSAGE_COLOR, D3DDECLTYPE_D3DCOLOR, 1)) out |= D3DFVF_SPECULAR;
    unsigned texCount = 0;
    for (; texCount < 8; ++texCount) {
        const unsigned n = r.takeFloats(D3DDECLUSAGE_TEXCOORD, int(texCount));
        if (!n) break;
        out |= texCoordFormat(n) << (16 + 2 * texCount);
    }
    out |= DWORD(texCount) << D3DFVF_TEXCOUNT_SHIFT;
    if (!r.atEnd()) return false; // an element no FVF holds, or one out of order
    fvf = out;
    return true;
}

VertexInputs fixedFunctionInputs(const std::vector<D3DVERTEXELEMENT9> &elements)
{
    // The element read for each input; the first of a usage and index counts.
    const D3DVERTEXELEMENT9 *position = nullptr, *positionT = nullptr, *normal = nullptr, *pointSize = nullptr;
    const D3DVERTEXELEMENT9 *color[2] = {}, *texCoord[8] = {};
    const D3DVERTEXELEMENT9 *weights = nullptr, *indices = nullptr, *position1 = nullptr, *normal1 = nullptr;
    auto pick = [](const D3DVERTEXELEMENT9 *&slot, const D3DVERTEXELEMENT9 &e) {
        if (!slot) slot = &e;
    };
    for (const D3DVERTEXELEMENT9 &e : elements) {
        if (e.Usage == D3DDECLUSAGE_TEXCOORD && e.UsageIndex < 8) pick(texCoord[e.UsageIndex], e);
        else if (e.Usage == D3DDECLUSAGE_COLOR && e.UsageIndex < 2) pick(color[e.UsageIndex], e);
        else if (e.Usage == D3DDECLUSAGE_POSITION && e.UsageIndex == 1) pick(position1, e);
        else if (e.Usage == D3DDECLUSAGE_NORMAL && e.UsageIndex == 1) pick(normal1, e);
        else if (e.UsageIndex != 0) continue;
        else if (e.Usage == D3DDECLUSAGE_POSITION) pick(position, e);
        else if (e.Usage == D3DDECLUSAGE_POSITIONT) pick(positionT, e);
        else if (e.Usage == D3DDECLUSAGE_NORMAL) pick(normal, e);
        else if (e.Usage == D3DDECLUSAGE_PSIZE) pick(pointSize, e);
        else if (e.Usage == D3DDECLUSAGE_BLENDWEIGHT) pick(weights, e);
        else if (e.Usage == D3DDECLUSAGE_BLENDINDICES) pick(indices, e);
    }
    if (positionT) position = positionT;

    // The FVF these stand for; texture coordinate sets a declaration skips are read as zeros.
    DWORD fvf = 0;
    if (position) fvf = positionT ? D3DFVF_XYZRHW : components(position->Type) == 4 ? D3DFVF_XYZW : D3DFVF_XYZ;
    if (normal) fvf |= D3DFVF_NORMAL;
    if (pointSize) fvf |= D3DFVF_PSIZE;
    if (color[0]) fvf |= D3DFVF_DIFFUSE;
    if (color[1]) fvf |= D3DFVF_SPECULAR;
    unsigned texCount = 0;
    for (unsigned i = 0; i < 8; ++i)
        if (texCoord[i]) texCount = i + 1;
    for (unsigned i = 0; i < texCount; ++i)
        fvf |= texCoordFormat(texCoord[i] ? components(texCoord[i]->Type) : 2) << (16 + 2 * i);
    fvf |= DWORD(texCount) << D3DFVF_TEXCOUNT_SHIFT;

    VertexInputs in;
    parseFvf(fvf, in.layout);
    struct Read {
        const D3DVERTEXELEMENT9 *element;
        int16_t *at;      // the layout's offset for it
        BYTE directType;  // the type the backends read there
    };
    std::vector<Read> reads;
    if (position) reads.push_back({position, nullptr, floatType(in.layout.positionFloats)});
    if (normal) reads.push_back({normal, &in.layout.normal, D3DDECLTYPE_FLOAT3});
    if (pointSize) reads.push_back({pointSize, &in.layout.pointSize, D3DDECLTYPE_FLOAT1});
    if (color[0]) reads.push_back({color[0], &in.layout.diffuse, D3DDECLTYPE_D3DCOLOR});
    if (color[1]) reads.push_back({color[1], &in.layout.specular, D3DDECLTYPE_D3DCOLOR});
    for (unsigned i = 0; i < texCount; ++i)
        if (texCoord[i]) reads.push_back({texCoord[i], &in.layout.texCoord[i], floatType(in.layout.texCoordSize[i])});

    bool direct = position && position->Offset == 0;
    for (const Read &r : reads) {
        const D3DVERTEXELEMENT9 &e = *r.element;
        in.streams |= uint16_t(1u << e.Stream);
        in.extent[e.Stream] = uint16_t(std::max<unsigned>(in.extent[e.Stream], e.Offset + kTypeSize[e.Type]));
        direct = direct && e.Stream == position->Stream && e.Type == r.directType;
    }
    for (unsigned i = 0; i < texCount; ++i) direct = direct && texCoord[i];
    auto blendInput = [&](const D3DVERTEXELEMENT9 *e, GatherElement &g) {
        if (!e) return;
        g.stream = BYTE(e->Stream);
        g.offset = e->Offset;
        g.type = e->Type;
        in.blendStreams |= uint16_t(1u << e->Stream);
        in.blendExtent[e->Stream] =
            uint16_t(std::max<unsigned>(in.blendExtent[e->Stream], e->Offset + kTypeSize[e->Type]));
    };
    blendInput(weights, in.blend.weights);
    blendInput(indices, in.blend.indices);
    blendInput(position1, in.blend.position1);
    blendInput(normal1, in.blend.normal1);
    // Always the gathering: a blended draw gathers even a declaration drawn as it is.
    for (const Read &r : reads) {
        const D3DVERTEXELEMENT9 &e = *r.element;
        GatherElement g;
        g.stream = BYTE(e.Stream);
        g.offset = e.Offset;
        g.type = e.Type;
        g.to = uint16_t(r.at ? *r.at : 0);
        g.floats = r.directType == D3DDECLTYPE_D3DCOLOR ? 0 : uint8_t(components(r.directType));
        in.gather.push_back(g);
    }
    if (direct) { // the stream's own offsets
        FvfLayout &d = in.directLayout;
        d = in.layout;
        if (normal) d.normal = int16_t(normal->Offset);
        if (pointSize) d.pointSize = int16_t(pointSize->Offset);
        if (color[0]) d.diffuse = int16_t(color[0]->Offset);
        if (color[1]) d.specular = int16_t(color[1]->Offset);
        for (unsigned i = 0; i < texCount; ++i) d.texCoord[i] = int16_t(texCoord[i]->Offset);
        d.stride = in.extent[position->Stream];
        in.directStream = position->Stream;
    }
    return in;
}

namespace {

// N bytes from each vertex to each gathered vertex: the elements that need no conversion.
template <size_t N>
void copyEach(const uint8_t *src, size_t srcStep, uint8_t *dst, size_t dstStep, uint32_t count)
{
    for (uint32_t v = 0; v < count; ++v, src += srcStep, dst += dstStep) std::memcpy(dst, src, N);
}

// Each vertex's element of type T decoded into F floats, or a D3DCOLOR when F is 0: both
// known to the compiler, so that the loop is straight-line code.
template <BYTE T, unsigned F>
void decodeEach(const uint8_t *src, size_t srcStep, uint8_t *dst, size_t dstStep, uint32_t count)
{
    for (uint32_t v = 0; v < count; ++v, src += srcStep, dst += dstStep) {
        float value[4];
        decodeInline(T, src, value);
        if constexpr (F == 0) {
            const uint32_t c = packColor(value);
            std::memcpy(dst, &c, 4);
        } else {
            std::memcpy(dst, value, 4 * F);
        }
    }
}

template <BYTE T>
void decodeEach(const uint8_t *src, size_t srcStep, uint8_t *dst, size_t dstStep, uint32_t count, uint8_t floats)
{
    switch (floats) {
    case 0: decodeEach<T, 0>(src, srcStep, dst, dstStep, count); break;
    case 1: decodeEach<T, 1>(src, srcStep, dst, dstStep, count); break;
    case 2: decodeEach<T, 2>(src, srcStep, dst, dstStep, count); break;
    case 3: decodeEach<T, 3>(src, srcStep, dst, dstStep, count); break;
    default: decodeEach<T, 4>(src, srcStep, dst, dstStep, count); break;
    }
}

} // namespace

void gatherVertices(const VertexInputs &inputs, const StreamRead streams[kDeclarationStreams], uint32_t first,
                    uint32_t count, uint8_t *out)
{
    const uint32_t stride = inputs.layout.stride;
    size_t written = 0;
    for (const GatherElement &g : inputs.gather) written += g.floats ? 4u * g.floats : 4u;
    if (written < stride) std::memset(out, 0, size_t(stride) * count); // sets a declaration skips
    for (const GatherElement &g : inputs.gather) {
        const StreamRead &s = streams[g.stream];
        const uint64_t start = s.fixedVertex >= 0 ? uint64_t(s.fixedVertex) : uint64_t(first);
        const uint8_t *src = s.data + start * s.stride + g.offset;
        const size_t srcStep = s.fixedVertex >= 0 ? 0 : s.stride;
        uint8_t *dst = out + g.to;
        // FLOATn into n floats and D3DCOLOR into a colour are copies.
        const bool same = g.floats ? g.type == floatType(g.floats) : g.type == D3DDECLTYPE_D3DCOLOR;
        if (same) {
            switch (g.floats) {
            case 0: case 1: copyEach<4>(src, srcStep, dst, stride, count); break;
            case 2: copyEach<8>(src, srcStep, dst, stride, count); break;
            case 3: copyEach<12>(src, srcStep, dst, stride, count); break;
            default: copyEach<16>(src, srcStep, dst, stride, count); break;
            }
            continue;
        }
        switch (g.type) { // a loop for each type, its decoding inlined
#define D3D9EMU_DECODE_EACH(T) \
    case T: decodeEach<T>(src, srcStep, dst, stride, count, g.floats); break;
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_FLOAT1) D3D9EMU_DECODE_EACH(D3DDECLTYPE_FLOAT2)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_FLOAT3) D3D9EMU_DECODE_EACH(D3DDECLTYPE_FLOAT4)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_D3DCOLOR) D3D9EMU_DECODE_EACH(D3DDECLTYPE_UBYTE4)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_SHORT2) D3D9EMU_DECODE_EACH(D3DDECLTYPE_SHORT4)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_UBYTE4N) D3D9EMU_DECODE_EACH(D3DDECLTYPE_SHORT2N)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_SHORT4N) D3D9EMU_DECODE_EACH(D3DDECLTYPE_USHORT2N)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_USHORT4N) D3D9EMU_DECODE_EACH(D3DDECLTYPE_UDEC3)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_DEC3N) D3D9EMU_DECODE_EACH(D3DDECLTYPE_FLOAT16_2)
            D3D9EMU_DECODE_EACH(D3DDECLTYPE_FLOAT16_4)
#undef D3D9EMU_DECODE_EACH
        default: break;
        }
    }
}

} // namespace d3d9emu
