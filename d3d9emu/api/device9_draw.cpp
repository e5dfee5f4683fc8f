// Device9: Clear and the Draw* calls. Each draw is validated as D3D9 does it (an invalid
// call draws nothing and returns D3DERR_INVALIDCALL), reduced to an FfpKey, and handed
// to the backend as one DrawCall.
#include "api/device9.h"
#include "api/index_range.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace d3d9emu::api {

using backend::verticesFor;

namespace {

float floatState(DWORD bits)
{
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

template <typename T>
T enumState(DWORD value, DWORD min, DWORD max, T fallback)
{
    return value >= min && value <= max ? T(value) : fallback;
}

D3DTEXTUREFILTERTYPE filterState(DWORD value, D3DTEXTUREFILTERTYPE none)
{
    if (value == D3DTEXF_NONE) return none;
    return value == D3DTEXF_POINT ? D3DTEXF_POINT : D3DTEXF_LINEAR; // anisotropic and the rest: linear
}

// A sampler's states as a backend reads them; `levels` bounds MAXMIPLEVEL.
backend::SamplerState samplerFor(const std::array<DWORD, kSamplerStateCount> &s, DWORD lod, UINT levels)
{
    backend::SamplerState out;
    out.addressU = enumState(s[D3DSAMP_ADDRESSU], D3DTADDRESS_WRAP, D3DTADDRESS_MIRRORONCE, D3DTADDRESS_WRAP);
    out.addressV = enumState(s[D3DSAMP_ADDRESSV], D3DTADDRESS_WRAP, D3DTADDRESS_MIRRORONCE, D3DTADDRESS_WRAP);
    out.addressW = enumState(s[D3DSAMP_ADDRESSW], D3DTADDRESS_WRAP, D3DTADDRESS_MIRRORONCE, D3DTADDRESS_WRAP);
    out.border = s[D3DSAMP_BORDERCOLOR];
    out.magFilter = filterState(s[D3DSAMP_MAGFILTER], D3DTEXF_POINT);
    out.minFilter = filterState(s[D3DSAMP_MINFILTER], D3DTEXF_POINT);
    out.mipFilter = s[D3DSAMP_MIPFILTER] == D3DTEXF_NONE ? D3DTEXF_NONE : filterState(s[D3DSAMP_MIPFILTER], D3DTEXF_NONE);
    const float bias = floatState(s[D3DSAMP_MIPMAPLODBIAS]);
    out.lodBias = std::isfinite(bias) ? std::clamp(bias, -16.0f, 16.0f) : 0.0f;
    // The most detailed level: the texture's LOD (SetLOD) and MAXMIPLEVEL, the larger; without
    // mip filtering MAXMIPLEVEL is ignored and the LOD alone picks the level (what Windows'
    // drivers draw in Wine's visual.c maxmip_test).
    const DWORD maxMip = out.mipFilter == D3DTEXF_NONE ? 0 : s[D3DSAMP_MAXMIPLEVEL];
    out.maxMipLevel = std::min<uint32_t>(std::max<DWORD>(maxMip, lod), levels - 1);
    return out;
}

} // namespace

void Device9::updateFfp(const FvfLayout &layout, bool worldInVertices)
{
    if (!ffpDirty_ && worldInVertices == ffpWorldInVertices_) {
        ++ffpReuses_;
        return;
    }
    reduceFfp(state_, layout, ffpKey_, ffpConstants_, worldInVertices);
    ffpWorldInVertices_ = worldInVertices;
    ffpDirty_ = false;
    ++ffpReductions_;
}

HRESULT Device9::prepareDraw(D3DPRIMITIVETYPE type, UINT count, backend::DrawCall &call, uint32_t &indexCount)
{
    if (!inScene_) return D3DERR_INVALIDCALL; // draws belong between BeginScene and EndScene
    const uint64_t n = verticesFor(type, count);
    if (n == 0 && count != 0) return D3DERR_INVALIDCALL;
    if (count > 0x00FFFFFF) return D3DERR_INVALIDCALL; // D3DCAPS9::MaxPrimitiveCount
    indexCount = uint32_t(n);
    const VertexDeclaration9 *declaration = state_.vertexDeclaration;
    if (!declaration || !declaration->inputs().layout.hasPosition) return D3DERR_INVALIDCALL;
    call.layout = declaration->inputs().layout;
    blend_ = blendSetupFor(state_.renderStates.data(), declaration->inputs());
    updateFfp(call.layout, blend_.active());
    call.key = ffpKey_;
    call.constants = &ffpConstants_;
    call.primitive = type;
    call.primitiveCount = count;

    const DWORD *rs = state_.renderStates.data();
    backend::OutputState &o = call.output;
    o.renderTarget = &state_.renderTargets[0]->surface();
    o.depthStencil = state_.depthStencil ? &state_.depthStencil->surface() : nullptr;
    o.viewport = state_.viewport;
    o.scissorEnable = rs[D3DRS_SCISSORTESTENABLE] != 0;
    o.scissor = state_.scissorRect;
    o.zEnable = rs[D3DRS_ZENABLE] != D3DZB_FALSE && o.depthStencil;
    o.zWriteEnable = rs[D3DRS_ZWRITEENABLE] != 0;
    o.zFunc = enumState(rs[D3DRS_ZFUNC], D3DCMP_NEVER, D3DCMP_ALWAYS, D3DCMP_ALWAYS);
    o.blendEnable = rs[D3DRS_ALPHABLENDENABLE] != 0;
    o.srcBlend = enumState(rs[D3DRS_SRCBLEND], D3DBLEND_ZERO, D3DBLEND_INVBLENDFACTOR, D3DBLEND_ONE);
    o.destBlend = enumState(rs[D3DRS_DESTBLEND], D3DBLEND_ZERO, D3DBLEND_INVBLENDFACTOR, D3DBLEND_ZERO);
    o.blendOp = enumState(rs[D3DRS_BLENDOP], D3DBLENDOP_ADD, D3DBLENDOP_MAX, D3DBLENDOP_ADD);
    o.separateAlphaBlend = rs[D3DRS_SEPARATEALPHABLENDENABLE] != 0;
    o.srcBlendAlpha = enumState(rs[D3DRS_SRCBLENDALPHA], D3DBLEND_ZERO, D3DBLEND_INVBLENDFACTOR, D3DBLEND_ONE);
    o.destBlendAlpha = enumState(rs[D3DRS_DESTBLENDALPHA], D3DBLEND_ZERO, D3DBLEND_INVBLENDFACTOR, D3DBLEND_ZERO);
    o.blendOpAlpha = enumState(rs[D3DRS_BLENDOPALPHA], D3DBLENDOP_ADD, D3DBLENDOP_MAX, D3DBLENDOP_ADD);
    o.blendFactor = rs[D3DRS_BLENDFACTOR];
    o.colorWriteMask = rs[D3DRS_COLORWRITEENABLE] & 0xF;
    o.cull = enumState(rs[D3DRS_CULLMODE], D3DCULL_NONE, D3DCULL_CCW, D3DCULL_NONE);
    o.fill = enumState(rs[D3DRS_FILLMODE], D3DFILL_POINT, D3DFILL_SOLID, D3DFILL_SOLID);
    o.shade = rs[D3DRS_SHADEMODE] == D3DSHADE_FLAT ? D3DSHADE_FLAT : D3DSHADE_GOURAUD;
    o.specularEnable = rs[D3DRS_SPECULARENABLE] != 0;
    o.lastPixel = rs[D3DRS_LASTPIXEL] != 0;
    // Point sizes: the clamp, at most the caps' MaxPointSize (64), is the backends' to apply
    // after a vertex's own size and the scale; here each value is made finite.
    auto finiteOr = [](float v, float fallback) { return std::isfinite(v) ? v : fallback; };
    o.pointSizeMax = std::clamp(finiteOr(floatState(rs[D3DRS_POINTSIZE_MAX]), 64.0f), 0.0f, 64.0f);
    o.pointSizeMin = std::clamp(finiteOr(floatState(rs[D3DRS_POINTSIZE_MIN]), 1.0f), 0.0f, o.pointSizeMax);
    o.pointSize = std::max(finiteOr(floatState(rs[D3DRS_POINTSIZE]), 1.0f), 0.0f);
    o.pointScale = rs[D3DRS_POINTSCALEENABLE] != 0 && !call.key.transformed;
    o.pointScaleA = finiteOr(floatState(rs[D3DRS_POINTSCALE_A]), 1.0f);
    o.pointScaleB = finiteOr(floatState(rs[D3DRS_POINTSCALE_B]), 0.0f);
    o.pointScaleC = finiteOr(floatState(rs[D3DRS_POINTSCALE_C]), 0.0f);
    o.pointSprite = rs[D3DRS_POINTSPRITEENABLE] != 0;
    o.alphaTest = call.key.alphaTest != 0;
    o.alphaFunc = enumState(rs[D3DRS_ALPHAFUNC], D3DCMP_NEVER, D3DCMP_ALWAYS, D3DCMP_ALWAYS);
    o.alphaRef = rs[D3DRS_ALPHAREF] & 0xFF;
    // Stencil: D24S8 is the one format here with stencil bits.
    o.stencilEnable = rs[D3DRS_STENCILENABLE] != 0 && o.depthStencil && o.depthStencil->desc().format == D3DFMT_D24S8;
    auto face = [&](DWORD func, DWORD fail, DWORD zfail, DWORD pass) {
        backend::StencilFace f;
        f.func = enumState(func, D3DCMP_NEVER, D3DCMP_ALWAYS, D3DCMP_ALWAYS);
        f.fail = enumState(fail, D3DSTENCILOP_KEEP, D3DSTENCILOP_DECR, D3DSTENCILOP_KEEP);
        f.depthFail = enumState(zfail, D3DSTENCILOP_KEEP, D3DSTENCILOP_DECR, D3DSTENCILOP_KEEP);
        f.pass = enumState(pass, D3DSTENCILOP_KEEP, D3DSTENCILOP_DECR, D3DSTENCILOP_KEEP);
        return f;
    };
    o.stencil = face(rs[D3DRS_STENCILFUNC], rs[D3DRS_STENCILFAIL], rs[D3DRS_STENCILZFAIL], rs[D3DRS_STENCILPASS]);
    o.ccwStencil = rs[D3DRS_TWOSIDEDSTENCILMODE]
                       ? face(rs[D3DRS_CCW_STENCILFUNC], rs[D3DRS_CCW_STENCILFAIL], rs[D3DRS_CCW_STENCILZFAIL],
                              rs[D3DRS_CCW_STENCILPASS])
                       : o.stencil;
    o.stencilRef = uint8_t(rs[D3DRS_STENCILREF]);
    o.stencilMask = uint8_t(rs[D3DRS_STENCILMASK]);
    o.stencilWriteMask = uint8_t(rs[D3DRS_STENCILWRITEMASK]);
    const float bias = floatState(rs[D3DRS_DEPTHBIAS]), slope = floatState(rs[D3DRS_SLOPESCALEDEPTHBIAS]);
    o.depthBias = std::isfinite(bias) ? bias : 0.0f;
    o.slopeScaleDepthBias = std::isfinite(slope) ? slope : 0.0f;

    // The textures the stages sample, with every change uploaded.
    for (unsigned i = 0; i < call.key.stageCount; ++i) {
        if (!call.key.stages[i].sampled) continue;
        TextureImages *t = state_.textures[i]; // a sampled stage has one (the reduction saw to it)
        backend::Texture &texture = t->prepare();
        call.textures[i].texture = &texture;
        call.textures[i].sampler = samplerFor(state_.samplerStates[i], t->lod(), texture.desc().levels);
    }
    return D3D_OK;
}

void Device9::unsetStreamZero()
{
    StreamSource &s = state_.streams[0];
    rebind<VertexBuffer9>(s.buffer, nullptr);
    s.offset = 0;
    s.stride = 0;
}

// Whether the streams the declaration reads are there: bound (UP draws: only stream 0,
// the caller's memory), and for SetFVF's declarations with a stride the vertex fits in.
HRESULT Device9::checkStreams(const backend::VertexStream *up) const
{
    const VertexDeclaration9 &declaration = *state_.vertexDeclaration;
    const VertexInputs &in = declaration.inputs();
    const uint16_t read = in.streams | (blend_.active() ? in.blendStreams : 0);
    for (unsigned s = 0; s < kDeclarationStreams; ++s) {
        if (!(read & (1u << s))) continue;
        if (up && s != 0) return D3DERR_INVALIDCALL; // a UP draw has stream 0 only
        const uint32_t stride = up ? up->stride : state_.streams[s].stride;
        if (!up && !state_.streams[s].buffer) return D3DERR_INVALIDCALL;
        if (declaration.fromFvf() && (stride == 0 || stride < in.extent[s])) return D3DERR_INVALIDCALL;
    }
    return D3D_OK;
}

// Points the draw at vertices [first, first + count) of the declaration's streams: the stream
// itself where the declaration is one stream the backends read as it is, else those vertices
// gathered into packed FVF ones. `up` is stream 0 in the UP draws. `instance` >= 0: the draw
// is that instance, and streams of instance data are read at its vertex. Fails where a
// stream would be read past its end.
HRESULT Device9::sourceVertices(const backend::VertexStream *up, uint32_t first, uint32_t count, int64_t instance,
                                backend::DrawCall &call)
{
    const VertexInputs &in = state_.vertexDeclaration->inputs();
    auto instanceVertex = [&](unsigned s) -> int64_t {
        const UINT frequency = state_.streams[s].frequency;
        if (instance < 0 || !(frequency & D3DSTREAMSOURCE_INSTANCEDATA)) return -1;
        return instance / std::max<UINT>(frequency & 0x3FFFFFFF, 1);
    };
    // Every stream read must hold what is read of it.
    const bool blending = blend_.active();
    const uint16_t read = in.streams | (blending ? in.blendStreams : 0);
    bool perVertex = true;
    for (unsigned s = 0; s < kDeclarationStreams && !up; ++s) {
        if (!(read & (1u << s))) continue;
        const StreamSource &src = state_.streams[s];
        const int64_t fixed = instanceVertex(s);
        perVertex = perVertex && fixed < 0;
        const uint64_t last = fixed >= 0 ? uint64_t(fixed) : uint64_t(first) + count - 1;
        const unsigned extent = std::max(in.extent[s], blending ? in.blendExtent[s] : uint16_t(0));
        if (uint64_t(src.offset) + last * src.stride + extent > src.buffer->buffer().size())
            return D3DERR_INVALIDCALL;
    }
    // Blended vertices are always gathered: blending writes their positions and normals.
    const int s0 = in.directStream;
    const uint32_t directStride = s0 < 0 ? 0 : up ? up->stride : state_.streams[s0].stride;
    if (s0 >= 0 && perVertex && !blending && directStride != 0 && directStride >= in.directLayout.stride) {
        call.layout = in.directLayout;
        if (up) call.stream = *up;
        else call.stream = backend::VertexStream{&state_.streams[s0].buffer->buffer(), nullptr, state_.streams[s0].offset,
                                                 directStride};
        call.minIndex = first;
        call.vertexCount = count;
        return D3D_OK;
    }

    StreamRead reads[kDeclarationStreams];
    std::vector<backend::Buffer *> locked;
    for (unsigned s = 0; s < kDeclarationStreams; ++s) {
        if (!(read & (1u << s))) continue;
        if (up) {
            reads[s] = StreamRead{up->data, up->stride, -1};
            continue;
        }
        const StreamSource &src = state_.streams[s];
        backend::Buffer &b = src.buffer->buffer();
        reads[s] = StreamRead{b.lock(0, b.size(), D3DLOCK_READONLY) + src.offset, src.stride, instanceVertex(s)};
        locked.push_back(&b);
    }
    // A stride of 0 lets a few bytes stand for millions of vertices; past this the draw is
    // refused rather than the memory taken.
    const uint64_t bytes = uint64_t(count) * in.layout.stride;
    if (bytes > (uint64_t(1) << 29)) {
        for (backend::Buffer *b : locked) b->unlock();
        return E_OUTOFMEMORY;
    }
    gathered_.resize(size_t(bytes));
    gatherVertices(in, reads, first, count, gathered_.data());
    if (blending) blendVertices(in, reads, first, count, blend_, state_.world, gathered_.data());
    for (backend::Buffer *b : locked) b->unlock();
    call.layout = in.layout;
    call.stream = backend::VertexStream{nullptr, gathered_.data(), 0, in.layout.stride};
    call.baseVertex -= int32_t(first); // the gathered vertices start at `first`
    call.minIndex = 0;
    call.vertexCount = count;
    return D3D_OK;
}

HRESULT Device9::submitDraw(backend::DrawCall &call)
{
    if (lost_) return D3D_OK; // a lost device draws nothing, silently
    uint64_t samples = 0;
    if (!occlusionQueries_.empty()) call.occlusionCounter = &samples;
    if (call.output.stencilEnable) state_.depthStencil->uniformStencil.reset();
    backend_->draw(call);
    state_.renderTargets[0]->touch();
    const backend::OutputState &o = call.output;
    if (o.depthStencil && ((o.zEnable && o.zWriteEnable) || o.stencilEnable)) state_.depthStencil->touch();
    for (Query9 *q : occlusionQueries_) q->samples += samples;
    return D3D_OK;
}

HRESULT Device9::DrawPrimitive(D3DPRIMITIVETYPE type, UINT startVertex, UINT count)
{
    const auto guard = lock();
    backend::DrawCall call;
    uint32_t vertices = 0;
    HRESULT hr = prepareDraw(type, count, call, vertices);
    if (FAILED(hr)) return hr;
    if (FAILED(hr = checkStreams(nullptr))) return hr;
    if (count == 0) return D3D_OK;
    // Not indexed, so not instanced: instance data is read per vertex as any other.
    if (FAILED(hr = sourceVertices(nullptr, startVertex, vertices, -1, call))) return hr;
    call.startVertex = startVertex;
    return submitDraw(call);
}

HRESULT Device9::DrawIndexedPrimitive(D3DPRIMITIVETYPE type, INT baseVertex, UINT, UINT, UINT startIndex, UINT count)
{
    const auto guard = lock();
    backend::DrawCall call;
    uint32_t indexCount = 0;
    HRESULT hr = prepareDraw(type, count, call, indexCount);
    if (FAILED(hr)) return hr;
    if (FAILED(hr = checkStreams(nullptr))) return hr;
    if (!state_.indices) return D3DERR_INVALIDCALL;
    if (count == 0) return D3D_OK;
    backend::Buffer &ib = state_.indices->buffer();
    const bool index32 = state_.indices->format() == D3DFMT_INDEX32;
    const uint64_t indexSize = index32 ? 4 : 2;
    if ((uint64_t(startIndex) + indexCount) * indexSize > ib.size()) return D3DERR_INVALIDCALL;
    // The real range of the indices decides which vertices are read (MinVertexIndex and
    // NumVertices are hints that programs often get wrong); all of them must be in the buffer.
    const IndexRange range = scanIndices(ib.lock(0, ib.size(), D3DLOCK_READONLY), index32, startIndex, indexCount);
    ib.unlock();
    const int64_t first = int64_t(baseVertex) + range.min, last = int64_t(baseVertex) + range.max;
    if (first < 0 || last > int64_t(0xFFFFFFFF)) return D3DERR_INVALIDCALL;
    call.indexed = true;
    call.indices = backend::IndexStream{&ib, nullptr, index32};
    call.startIndex = startIndex;
    // Instancing: stream 0 marked INDEXEDDATA | n draws the geometry n times, each reading
    // the streams marked INSTANCEDATA | d at vertex instance / d.
    const UINT frequency = state_.streams[0].frequency;
    const bool instanced = frequency & D3DSTREAMSOURCE_INDEXEDDATA;
    const int64_t instances = instanced ? int64_t(frequency & 0x3FFFFFFF) : 1;
    for (int64_t i = 0; i < instances; ++i) {
        call.baseVertex = baseVertex;
        if (FAILED(hr = sourceVertices(nullptr, uint32_t(first), uint32_t(last - first + 1), instanced ? i : -1, call)))
            return hr;
        if (FAILED(hr = submitDraw(call))) return hr;
    }
    return D3D_OK;
}

HRESULT Device9::DrawPrimitiveUP(D3DPRIMITIVETYPE type, UINT count, const void *data, UINT stride)
{
    const auto guard = lock();
    backend::DrawCall call;
    uint32_t vertices = 0;
    HRESULT hr = prepareDraw(type, count, call, vertices);
    if (FAILED(hr)) return hr;
    if (!data || stride == 0) return D3DERR_INVALIDCALL;
    const backend::VertexStream up{nullptr, static_cast<const uint8_t *>(data), 0, stride};
    if (FAILED(hr = checkStreams(&up))) return hr;
    unsetStreamZero(); // as documented for the UP draws
    if (count == 0) return D3D_OK;
    if (FAILED(hr = sourceVertices(&up, 0, vertices, -1, call))) return hr;
    return submitDraw(call);
}

HRESULT Device9::DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE type, UINT minIndex, UINT numVertices, UINT count,
                                        const void *indexData, D3DFORMAT indexFormat, const void *data, UINT stride)
{
    const auto guard = lock();
    backend::DrawCall call;
    uint32_t indexCount = 0;
    HRESULT hr = prepareDraw(type, count, call, indexCount);
    if (FAILED(hr)) return hr;
    if (!data || !indexData || stride == 0) return D3DERR_INVALIDCALL;
    if (indexFormat != D3DFMT_INDEX16 && indexFormat != D3DFMT_INDEX32) return D3DERR_INVALIDCALL;
    const backend::VertexStream up{nullptr, static_cast<const uint8_t *>(data), 0, stride};
    if (FAILED(hr = checkStreams(&up))) return hr;
    const bool index32 = indexFormat == D3DFMT_INDEX32;
    // Indices the caller keeps at an address their size does not divide are copied first:
    // everything after reads them as 16 or 32-bit values.
    const uint8_t *indices = static_cast<const uint8_t *>(indexData);
    const size_t indexBytes = size_t(indexCount) * (index32 ? 4 : 2);
    if (reinterpret_cast<uintptr_t>(indices) % (index32 ? 4 : 2) != 0) {
        alignedIndices_.resize((indexBytes + 3) / 4);
        std::memcpy(alignedIndices_.data(), indices, indexBytes);
        indices = reinterpret_cast<const uint8_t *>(alignedIndices_.data());
    }
    const IndexRange range = scanIndices(indices, index32, 0, indexCount);
    // The caller's vertex memory is known to hold [0, minIndex + numVertices): an index
    // beyond it would read memory that is not there.
    if (count != 0 && uint64_t(range.max) >= uint64_t(minIndex) + numVertices) return D3DERR_INVALIDCALL;
    unsetStreamZero(); // and the indices, as documented for DrawIndexedPrimitiveUP
    rebind<IndexBuffer9>(state_.indices, nullptr);
    if (count == 0) return D3D_OK;
    call.indexed = true;
    call.indices = backend::IndexStream{nullptr, indices, index32};
    if (FAILED(hr = sourceVertices(&up, range.min, range.max - range.min + 1, -1, call))) return hr;
    return submitDraw(call);
}

HRESULT Device9::Clear(DWORD count, const D3DRECT *rects, DWORD flags, D3DCOLOR color, float z, DWORD stencil)
{
    const auto guard = lock();
    if (flags & ~DWORD(D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL)) return D3DERR_INVALIDCALL;
    // As Windows' drivers answer (Wine's visual.c clear_test): a count with no rectangles
    // clears the whole viewport; rectangles with a count of 0 clear nothing.
    if (!rects) count = 0;
    else if (count == 0) return D3D_OK;
    Surface9 *ds = state_.depthStencil;
    if ((flags & (D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL)) && !ds) return D3DERR_INVALIDCALL;
    if ((flags & D3DCLEAR_STENCIL) && ds->desc().format != D3DFMT_D24S8) return D3DERR_INVALIDCALL;
    // The depth to clear to must lie in [0, 1], the documented range (NaN does not).
    if ((flags & D3DCLEAR_ZBUFFER) && !(z >= 0.0f && z <= 1.0f)) return D3DERR_INVALIDCALL;
    if (flags == 0 || lost_) return D3D_OK;

    // Clear touches the viewport only (and the scissor rectangle when the test is on);
    // each rectangle is cut to that area and empty or inverted ones are skipped.
    const D3DVIEWPORT9 &vp = state_.viewport;
    LONG left = LONG(vp.X), top = LONG(vp.Y), right = LONG(vp.X + vp.Width), bottom = LONG(vp.Y + vp.Height);
    if (state_.renderStates[D3DRS_SCISSORTESTENABLE]) {
        left = std::max(left, state_.scissorRect.left);
        top = std::max(top, state_.scissorRect.top);
        right = std::min(right, state_.scissorRect.right);
        bottom = std::min(bottom, state_.scissorRect.bottom);
    }
    std::vector<D3DRECT> clipped;
    if (count == 0) {
        clipped.push_back(D3DRECT{left, top, right, bottom});
    } else {
        for (DWORD i = 0; i < count; ++i) {
            const D3DRECT &r = rects[i];
            D3DRECT c = {std::max(r.x1, left), std::max(r.y1, top), std::min(r.x2, right), std::min(r.y2, bottom)};
            if (c.x1 < c.x2 && c.y1 < c.y2) clipped.push_back(c);
        }
    }
    clipped.erase(std::remove_if(clipped.begin(), clipped.end(),
                                 [](const D3DRECT &r) { return r.x1 >= r.x2 || r.y1 >= r.y2; }),
                  clipped.end());
    if (clipped.empty()) return D3D_OK;
    backend::ClearCall call;
    call.renderTarget = &state_.renderTargets[0]->surface();
    call.depthStencil = ds ? &ds->surface() : nullptr;
    call.rects = clipped.data();
    call.rectCount = DWORD(clipped.size());
    call.flags = flags;
    call.color = color;
    call.z = z;
    call.stencil = stencil;
    if (ds && ds->desc().format == D3DFMT_D24S8) {
        const D3DRECT &r = clipped[0];
        const bool whole = clipped.size() == 1 && r.x1 <= 0 && r.y1 <= 0 && r.x2 >= LONG(ds->desc().width) &&
                           r.y2 >= LONG(ds->desc().height);
        if (flags & D3DCLEAR_STENCIL) {
            if (whole) ds->uniformStencil = uint8_t(stencil);
            else if (ds->uniformStencil != uint8_t(stencil)) ds->uniformStencil.reset();
        } else if ((flags & D3DCLEAR_ZBUFFER) && whole && ds->uniformStencil) {
            call.flags |= D3DCLEAR_STENCIL; // to the value it has: the same pixels
            call.stencil = *ds->uniformStencil;
        }
    }
    backend_->clear(call);
    if (flags & D3DCLEAR_TARGET) state_.renderTargets[0]->touch();
    if (ds && (flags & (D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL))) ds->touch();
    return D3D_OK;
}

} // namespace d3d9emu::api
