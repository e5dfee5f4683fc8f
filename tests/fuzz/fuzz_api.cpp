// A libFuzzer target: the input bytes are decoded into a sequence of D3D9 calls with
// hostile arguments and vertex data (NaN, Inf, denormals, huge values, random FVFs,
// strides and locks) on a headless device. The library must answer every call with one
// of D3D9's HRESULTs and never crash; at the end every object is released and the
// device must go away with its count at zero.
//
// Built with clang's -fsanitize=fuzzer in the asan preset; in any build, fuzz_replay runs
// the committed corpus and regressions through the same function.
#include <d3d9.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace {

// Reads the input front to back; past its end every read is zero.
class Input {
public:
    Input(const uint8_t *data, size_t size) : p_(data), end_(data + size) {}
    bool empty() const { return p_ >= end_; }
    uint8_t u8() { return p_ < end_ ? *p_++ : 0; }
    // Reads happen one per statement: the order of operands within an expression is not
    // fixed in C++, and the same input must mean the same calls for every compiler.
    uint16_t u16()
    {
        const uint16_t low = u8();
        return uint16_t(low | u8() << 8);
    }
    uint32_t u32()
    {
        const uint32_t low = u16();
        return low | uint32_t(u16()) << 16;
    }
    // A float: one byte picks an awkward value, or 0xFF takes the next four bytes as bits.
    float f32()
    {
        static const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 1e-6f, 1e6f, 1e30f, -1e30f,
                                        std::numeric_limits<float>::quiet_NaN(),
                                        std::numeric_limits<float>::infinity(),
                                        -std::numeric_limits<float>::infinity(),
                                        std::numeric_limits<float>::denorm_min(),
                                        std::numeric_limits<float>::max(), 0.999999f};
        const uint8_t selector = u8();
        if (selector == 0xFF) {
            const uint32_t bits = u32();
            float f;
            std::memcpy(&f, &bits, sizeof f);
            return f;
        }
        if (selector < sizeof special / sizeof *special) return special[selector];
        return float(selector) - 128.0f; // small integers, the common case in real scenes
    }
    // Bytes for caller memory: taken from the input, then a repeating pattern.
    void fill(uint8_t *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i) out[i] = p_ < end_ ? *p_++ : uint8_t(i * 37);
    }
    // Vertex-like data: mostly floats from f32(), so NaN and Inf appear in positions and normals.
    void fillFloats(uint8_t *out, size_t n)
    {
        size_t i = 0;
        for (; i + 4 <= n; i += 4) {
            const float f = f32();
            std::memcpy(out + i, &f, 4);
        }
        fill(out + i, n - i);
    }

private:
    const uint8_t *p_;
    const uint8_t *end_;
};

bool knownResult(HRESULT hr)
{
    switch (hr) {
    case D3D_OK: case S_FALSE: case D3DERR_INVALIDCALL: case D3DERR_NOTAVAILABLE: case D3DERR_OUTOFVIDEOMEMORY:
    case E_OUTOFMEMORY: case D3DERR_DEVICELOST: case D3DERR_DEVICENOTRESET: case D3DERR_NOTFOUND:
    case D3DERR_MOREDATA: case E_NOINTERFACE: case E_FAIL: // E_FAIL: CreateVertexDeclaration's refusals
        return true;
    default:
        return false;
    }
}

#define CHECK(hr)                                                                                                     \
    do {                                                                                                              \
        if (!knownResult(hr)) __builtin_trap();                                                                       \
    } while (0)

const DWORD kFvfs[] = {D3DFVF_XYZ | D3DFVF_NORMAL, D3DFVF_XYZ | D3DFVF_DIFFUSE, D3DFVF_XYZRHW | D3DFVF_DIFFUSE,
                       D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX1,
                       D3DFVF_XYZB2 | D3DFVF_NORMAL, D3DFVF_XYZW | D3DFVF_DIFFUSE, D3DFVF_XYZ};

DWORD fvfFrom(Input &in)
{
    const uint8_t pick = in.u8();
    return pick < 200 ? kFvfs[pick % (sizeof kFvfs / sizeof *kFvfs)] : in.u32();
}

// Vertices a primitive count reads: the caller's side of the contract the UP draws trust.
uint64_t verticesFor(D3DPRIMITIVETYPE type, uint64_t n)
{
    if (type == D3DPT_POINTLIST) return n;
    if (type == D3DPT_LINELIST) return 2 * n;
    if (type == D3DPT_LINESTRIP) return n + 1;
    if (type == D3DPT_TRIANGLELIST) return 3 * n;
    return type == D3DPT_TRIANGLESTRIP || type == D3DPT_TRIANGLEFAN ? n + 2 : 0;
}

template <class T, size_t N>
T *&slot(T *(&objects)[N], Input &in)
{
    return objects[in.u8() % N];
}

template <class T>
void release(T *&object)
{
    if (object) object->Release();
    object = nullptr;
}

struct Session {
    IDirect3D9 *d3d = nullptr;
    IDirect3DDevice9 *device = nullptr;
    IDirect3DVertexBuffer9 *vbs[4] = {};
    IDirect3DIndexBuffer9 *ibs[3] = {};
    IDirect3DSurface9 *surfaces[4] = {};
    IDirect3DQuery9 *queries[2] = {};
    IDirect3DVertexDeclaration9 *declarations[3] = {};
    IDirect3DStateBlock9 *blocks[3] = {};
    IDirect3DTexture9 *textures[3] = {};

    void releaseAll()
    {
        for (auto &o : textures) release(o);
        for (auto &o : blocks) release(o);
        for (auto &o : declarations) release(o);
        for (auto &o : vbs) release(o);
        for (auto &o : ibs) release(o);
        for (auto &o : surfaces) release(o);
        for (auto &o : queries) release(o);
    }
};

D3DPRESENT_PARAMETERS presentParams(Input &in)
{
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = in.u8() % 97;  // 0 is invalid without a window
    pp.BackBufferHeight = in.u8() % 97;
    pp.BackBufferFormat = (in.u8() & 1) ? D3DFMT_X8R8G8B8 : D3DFMT_A8R8G8B8;
    pp.EnableAutoDepthStencil = in.u8() & 1;
    const D3DFORMAT depths[] = {D3DFMT_D24S8, D3DFMT_D16, D3DFMT_D24X8, D3DFMT_X8R8G8B8};
    pp.AutoDepthStencilFormat = depths[in.u8() % 4];
    return pp;
}

void step(Session &s, Input &in)
{
    IDirect3DDevice9 *d = s.device;
    // The last twelve byte values are the calls added after the seeds were made (vertex
    // declarations, stream frequencies, state blocks; then textures), so that the seeds
    // keep their meaning.
    const uint8_t op = in.u8();
    switch (op < 244 ? op % 36 : op < 248 ? 44 + (op - 244) : 36 + (op - 248)) {
    case 0: {
        auto &vb = slot(s.vbs, in);
        release(vb);
        UINT length = in.u16();
        // Rarely a size past the device's memory, which must be refused (sizes that fit
        // would only make the fuzzer slow).
        if (in.u8() == 0xFF) length = 0xFFFFFFFFu - in.u16();
        const DWORD usage = in.u8() & 1 ? D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY : 0;
        const DWORD fvf = in.u8() & 1 ? fvfFrom(in) : 0;
        CHECK(d->CreateVertexBuffer(length, usage, fvf, D3DPOOL(in.u8() % 5), &vb, nullptr));
        break;
    }
    case 1: {
        auto &ib = slot(s.ibs, in);
        release(ib);
        const UINT length = in.u16();
        const D3DFORMAT format = in.u8() & 1 ? D3DFMT_INDEX32 : (in.u8() & 1 ? D3DFMT_INDEX16 : D3DFORMAT(in.u8()));
        CHECK(d->CreateIndexBuffer(length, 0, format, D3DPOOL(in.u8() % 5), &ib, nullptr));
        break;
    }
    case 2: { // lock a vertex buffer and write into what the lock returned
        const uint8_t i = in.u8() % 4;
        if (!s.vbs[i]) break;
        const UINT offset = in.u16(), size = in.u16();
        void *p = nullptr;
        const HRESULT hr = s.vbs[i]->Lock(offset, size, &p, in.u8() & 0x3F ? D3DLOCK_DISCARD : 0);
        CHECK(hr);
        if (SUCCEEDED(hr)) {
            D3DVERTEXBUFFER_DESC desc;
            s.vbs[i]->GetDesc(&desc);
            const UINT n = size ? size : desc.Size - offset;
            in.fillFloats(static_cast<uint8_t *>(p), n);
            if (in.u8() & 1) s.vbs[i]->Unlock(); // or leave it locked
        }
        break;
    }
    case 3: { // lock an index buffer
        IDirect3DIndexBuffer9 *ib = slot(s.ibs, in);
        if (!ib) break;
        const UINT offset = in.u16(), size = in.u16();
        void *p = nullptr;
        const HRESULT hr = ib->Lock(offset, size, &p, 0);
        CHECK(hr);
        if (SUCCEEDED(hr)) {
            D3DINDEXBUFFER_DESC desc;
            ib->GetDesc(&desc);
            in.fill(static_cast<uint8_t *>(p), size ? size : desc.Size - offset);
            ib->Unlock();
        }
        break;
    }
    case 4:
        if (IDirect3DVertexBuffer9 *vb = slot(s.vbs, in)) CHECK(vb->Unlock());
        break;
    case 5:
        switch (in.u8() % 4) {
        case 0: release(slot(s.vbs, in)); break;
        case 1: release(slot(s.ibs, in)); break;
        case 2: release(slot(s.surfaces, in)); break;
        default: release(slot(s.queries, in)); break;
        }
        break;
    case 6: {
        const UINT stream = in.u8() % 17;
        IDirect3DVertexBuffer9 *vb = in.u8() & 7 ? slot(s.vbs, in) : nullptr;
        const UINT offset = in.u8() & 1 ? in.u16() : 0;
        CHECK(d->SetStreamSource(stream, vb, offset, in.u8()));
        break;
    }
    case 7: CHECK(d->SetIndices(in.u8() & 7 ? slot(s.ibs, in) : nullptr)); break;
    case 8: CHECK(d->SetFVF(fvfFrom(in))); break;
    case 9: {
        const DWORD state = in.u8();
        DWORD value = in.u8();
        if (value == 0xFF) value = in.u32();
        else if (value == 0xFE) {
            const float f = in.f32();
            std::memcpy(&value, &f, 4);
        }
        CHECK(d->SetRenderState(D3DRENDERSTATETYPE(state), value));
        break;
    }
    case 10:
    case 31: {
        const D3DTRANSFORMSTATETYPE types[] = {D3DTS_VIEW, D3DTS_PROJECTION, D3DTS_WORLD, D3DTS_WORLD1,
                                               D3DTS_TEXTURE0, D3DTRANSFORMSTATETYPE(0x1FF)};
        const D3DTRANSFORMSTATETYPE type = types[in.u8() % 6];
        D3DMATRIX m;
        for (int i = 0; i < 16; ++i) (&m._11)[i] = in.f32();
        CHECK(in.u8() & 1 ? d->SetTransform(type, &m) : d->MultiplyTransform(type, &m));
        break;
    }
    case 11: {
        D3DLIGHT9 l;
        l.Type = D3DLIGHTTYPE(in.u8() % 5);
        float *f = &l.Diffuse.r;
        for (size_t i = 0; i < (sizeof l - sizeof l.Type) / sizeof(float); ++i) f[i] = in.f32();
        const DWORD index = in.u8() == 0xFF ? 0xFFFFFFFFu : in.u8() % 12;
        CHECK(d->SetLight(index, &l));
        break;
    }
    case 12: {
        const DWORD index = in.u8() % 12;
        CHECK(d->LightEnable(index, in.u8() & 1));
        break;
    }
    case 13: {
        D3DMATERIAL9 m;
        float *f = &m.Diffuse.r;
        for (size_t i = 0; i < sizeof m / sizeof(float); ++i) f[i] = in.f32();
        CHECK(d->SetMaterial(&m));
        break;
    }
    case 14: {
        D3DVIEWPORT9 vp = {in.u8(), in.u8(), in.u8(), in.u8(), in.f32(), in.f32()};
        CHECK(d->SetViewport(&vp));
        break;
    }
    case 15: {
        RECT r = {int16_t(in.u16()), int16_t(in.u16()), int16_t(in.u16()), int16_t(in.u16())};
        CHECK(d->SetScissorRect(&r));
        break;
    }
    case 16: CHECK(d->BeginScene()); break;
    case 17: CHECK(d->EndScene()); break;
    case 18: {
        D3DRECT rects[2];
        for (D3DRECT &r : rects) r = {int16_t(in.u16()), int16_t(in.u16()), int16_t(in.u16()), int16_t(in.u16())};
        const DWORD count = in.u8() % 3, flags = in.u8() & 0xF, color = in.u32();
        const float z = in.f32();
        const DWORD stencil = in.u8();
        CHECK(d->Clear(count, count ? rects : nullptr, flags, color, z, stencil));
        break;
    }
    case 19: {
        const D3DPRIMITIVETYPE type = D3DPRIMITIVETYPE(in.u8() % 8);
        const UINT start = in.u16();
        CHECK(d->DrawPrimitive(type, start, in.u16()));
        break;
    }
    case 20: {
        const D3DPRIMITIVETYPE type = D3DPRIMITIVETYPE(in.u8() % 8);
        const INT base = int16_t(in.u16());
        const UINT minIndex = in.u16(), numVertices = in.u16(), startIndex = in.u16();
        CHECK(d->DrawIndexedPrimitive(type, base, minIndex, numVertices, startIndex, in.u16()));
        break;
    }
    case 21: { // DrawPrimitiveUP with caller memory as large as the call says
        const D3DPRIMITIVETYPE type = D3DPRIMITIVETYPE(in.u8() % 8);
        const UINT count = in.u8(), stride = in.u8();
        std::vector<uint8_t> data(size_t(verticesFor(type, count)) * stride + 1);
        in.fillFloats(data.data(), data.size());
        CHECK(d->DrawPrimitiveUP(type, count, data.data(), stride));
        break;
    }
    case 22: { // DrawIndexedPrimitiveUP: indices for the count, vertices for minIndex + numVertices
        const D3DPRIMITIVETYPE type = D3DPRIMITIVETYPE(in.u8() % 8);
        const UINT count = in.u8(), stride = in.u8(), minIndex = in.u8(), numVertices = in.u8();
        const bool index32 = in.u8() & 1;
        std::vector<uint8_t> indices(size_t(verticesFor(type, count)) * (index32 ? 4 : 2) + 1);
        in.fill(indices.data(), indices.size());
        std::vector<uint8_t> vertices(size_t(minIndex + numVertices) * stride + 1);
        in.fillFloats(vertices.data(), vertices.size());
        CHECK(d->DrawIndexedPrimitiveUP(type, minIndex, numVertices, count, indices.data(),
                                        index32 ? D3DFMT_INDEX32 : D3DFMT_INDEX16, vertices.data(), stride));
        break;
    }
    case 23: CHECK(d->Present(nullptr, nullptr, nullptr, nullptr)); break;
    case 24: {
        D3DPRESENT_PARAMETERS pp = presentParams(in);
        CHECK(d->Reset(&pp));
        break;
    }
    case 25: {
        auto &surface = slot(s.surfaces, in);
        release(surface);
        const UINT w = in.u8() % 130, h = in.u8() % 130;
        const D3DFORMAT colors[] = {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8, D3DFMT_R5G6B5, D3DFMT_L8, D3DFMT_D16};
        const D3DFORMAT format = colors[in.u8() % 5];
        switch (in.u8() % 3) {
        case 0: CHECK(d->CreateRenderTarget(w, h, format, D3DMULTISAMPLE_NONE, 0, in.u8() & 1, &surface, nullptr)); break;
        case 1:
            CHECK(d->CreateDepthStencilSurface(w, h, in.u8() & 1 ? D3DFMT_D24S8 : D3DFMT_D16, D3DMULTISAMPLE_NONE, 0,
                                               FALSE, &surface, nullptr));
            break;
        default: CHECK(d->CreateOffscreenPlainSurface(w, h, format, D3DPOOL(in.u8() % 5), &surface, nullptr)); break;
        }
        break;
    }
    case 26:
        if (in.u8() & 1) {
            const DWORD index = in.u8() % 2;
            CHECK(d->SetRenderTarget(index, slot(s.surfaces, in)));
        } else {
            CHECK(d->SetDepthStencilSurface(in.u8() & 3 ? slot(s.surfaces, in) : nullptr));
        }
        break;
    case 27: {
        IDirect3DSurface9 *src = slot(s.surfaces, in), *dst = slot(s.surfaces, in);
        IDirect3DSurface9 *back = nullptr;
        if (in.u8() & 1) d->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
        if (back) src = back;
        if (src && dst) CHECK(d->GetRenderTargetData(src, dst));
        release(back);
        break;
    }
    case 28: { // lock a surface (or part of it) and write within the rows the lock returned
        IDirect3DSurface9 *surface = slot(s.surfaces, in);
        if (!surface) break;
        RECT r = {in.u8(), in.u8(), in.u8(), in.u8()};
        D3DLOCKED_RECT lr;
        const bool whole = in.u8() & 1;
        const HRESULT hr = surface->LockRect(&lr, whole ? nullptr : &r, 0);
        CHECK(hr);
        if (SUCCEEDED(hr)) {
            D3DSURFACE_DESC desc;
            surface->GetDesc(&desc);
            // Rows of pixels, or of 4x4 blocks (8 bytes each) for DXT1 (a texture's level).
            const bool blocks = desc.Format == D3DFMT_DXT1;
            const UINT bpp = desc.Format == D3DFMT_L8 ? 1 : desc.Format == D3DFMT_R5G6B5 ? 2 : 4;
            const UINT width = whole ? desc.Width : UINT(r.right - r.left);
            const UINT height = whole ? desc.Height : UINT(r.bottom - r.top);
            const UINT rows = blocks ? (height + 3) / 4 : height;
            const UINT bytes = blocks ? (width + 3) / 4 * 8 : width * bpp;
            for (UINT y = 0; y < rows; ++y) in.fill(static_cast<uint8_t *>(lr.pBits) + size_t(y) * lr.Pitch, bytes);
            CHECK(surface->UnlockRect());
        }
        break;
    }
    case 29: {
        auto &q = slot(s.queries, in);
        if (!q) {
            CHECK(d->CreateQuery(in.u8() & 1 ? D3DQUERYTYPE_OCCLUSION : D3DQUERYTYPE_EVENT, &q));
            break;
        }
        if (in.u8() & 1) {
            CHECK(q->Issue(in.u8() % 4));
        } else {
            DWORD data[2];
            const DWORD size = in.u8() % 9, flags = in.u8() & 1;
            CHECK(q->GetData(data, size, flags));
        }
        break;
    }
    case 30: {
        const DWORD stage = in.u8() % 10, type = in.u8() % 36, value = in.u32();
        CHECK(in.u8() & 1 ? d->SetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(type), value)
                          : d->SetSamplerState(stage, D3DSAMPLERSTATETYPE(type % 15), value));
        break;
    }
    case 32: {
        float plane[4] = {in.f32(), in.f32(), in.f32(), in.f32()};
        CHECK(d->SetClipPlane(in.u8() % 8, plane));
        break;
    }
    case 33: { // a back-buffer reference held across later calls
        auto &surface = slot(s.surfaces, in);
        release(surface);
        CHECK(d->GetBackBuffer(0, in.u8() % 2, D3DBACKBUFFER_TYPE_MONO, &surface));
        break;
    }
    case 34: {
        IDirect3DSurface9 *surface = slot(s.surfaces, in);
        if (surface) CHECK(d->ColorFill(surface, nullptr, in.u32()));
        break;
    }
    case 36: { // a declaration of up to five elements of any stream, offset, type and usage
        auto &declaration = slot(s.declarations, in);
        release(declaration);
        D3DVERTEXELEMENT9 elements[6];
        const unsigned count = in.u8() % 6;
        for (unsigned i = 0; i < count; ++i) {
            const uint8_t offset = in.u8();
            elements[i] = {WORD(in.u8() % 5), WORD(offset & 1 ? offset : offset & ~3), BYTE(in.u8() % 19), BYTE(in.u8() % 8),
                           BYTE(in.u8() % 15), BYTE(in.u8() % 10)};
        }
        elements[count] = D3DDECL_END();
        CHECK(d->CreateVertexDeclaration(elements, &declaration));
        break;
    }
    case 37: CHECK(d->SetVertexDeclaration(in.u8() & 3 ? slot(s.declarations, in) : nullptr)); break;
    case 38: {
        const UINT stream = in.u8() % 5;
        const UINT kinds[4] = {0, D3DSTREAMSOURCE_INDEXEDDATA, D3DSTREAMSOURCE_INSTANCEDATA,
                               D3DSTREAMSOURCE_INDEXEDDATA | D3DSTREAMSOURCE_INSTANCEDATA};
        CHECK(d->SetStreamSourceFreq(stream, kinds[in.u8() % 4] | (in.u8() % 6)));
        break;
    }
    case 39: { // a declaration back from the device, and its elements
        IDirect3DVertexDeclaration9 *declaration = nullptr;
        CHECK(d->GetVertexDeclaration(&declaration));
        if (declaration) {
            D3DVERTEXELEMENT9 elements[MAXD3DDECLLENGTH + 1];
            UINT count = 0;
            CHECK(declaration->GetDeclaration(nullptr, &count));
            if (count <= MAXD3DDECLLENGTH + 1) CHECK(declaration->GetDeclaration(elements, &count));
            declaration->Release();
        }
        break;
    }
    case 40: { // recording: begun, or ended into a slot (a recording never ended is left open)
        if (in.u8() & 1) {
            CHECK(d->BeginStateBlock());
        } else {
            auto &block = slot(s.blocks, in);
            release(block);
            CHECK(d->EndStateBlock(&block));
        }
        break;
    }
    case 41: {
        auto &block = slot(s.blocks, in);
        release(block);
        CHECK(d->CreateStateBlock(D3DSTATEBLOCKTYPE(in.u8() % 5), &block));
        break;
    }
    case 42: {
        IDirect3DStateBlock9 *block = slot(s.blocks, in);
        if (block) CHECK(in.u8() & 1 ? block->Apply() : block->Capture());
        break;
    }
    case 43: release(slot(s.blocks, in)); break;
    case 44: { // a texture: plain, dynamic, AUTOGENMIPMAP or a render target, of any size and levels
        auto &texture = slot(s.textures, in);
        release(texture);
        const DWORD usages[4] = {0, D3DUSAGE_DYNAMIC, D3DUSAGE_AUTOGENMIPMAP, D3DUSAGE_RENDERTARGET};
        const D3DFORMAT formats[4] = {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_DXT1};
        const D3DPOOL pools[3] = {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM};
        const UINT w = in.u8() % 40, h = in.u8() % 40, levels = in.u8() % 4;
        const DWORD usage = usages[in.u8() % 4];
        const D3DFORMAT format = formats[in.u8() % 4];
        CHECK(d->CreateTexture(w, h, levels, usage, format, pools[in.u8() % 3], &texture, nullptr));
        break;
    }
    case 45: { // a texture on a stage, or unset
        IDirect3DTexture9 *texture = in.u8() & 3 ? slot(s.textures, in) : nullptr;
        CHECK(d->SetTexture(in.u8() % 3, texture));
        break;
    }
    case 46: { // a texture's level into a surface slot (SetRenderTarget and the copies take it from there)
        IDirect3DTexture9 *texture = slot(s.textures, in);
        auto &surface = slot(s.surfaces, in);
        if (!texture) break;
        release(surface);
        CHECK(texture->GetSurfaceLevel(in.u8() % 5, &surface));
        break;
    }
    case 47: { // lock a texture level and write within the rows the lock returned
        IDirect3DTexture9 *texture = slot(s.textures, in);
        if (!texture) break;
        const UINT level = in.u8() % 4;
        D3DLOCKED_RECT lr;
        D3DSURFACE_DESC desc;
        if (FAILED(texture->GetLevelDesc(level, &desc)) || FAILED(texture->LockRect(level, &lr, nullptr, 0))) break;
        if (desc.Format != D3DFMT_DXT1 && lr.pBits) {
            const UINT bytes = desc.Format == D3DFMT_R5G6B5 ? 2 : 4;
            std::memset(lr.pBits, in.u8(), size_t(desc.Width) * bytes); // the first row
        }
        texture->UnlockRect(level);
        break;
    }
    default: { // StretchRect between any two surfaces
        IDirect3DSurface9 *src = slot(s.surfaces, in), *dst = slot(s.surfaces, in);
        RECT r = {in.u8(), in.u8(), in.u8(), in.u8()};
        if (src && dst) CHECK(d->StretchRect(src, in.u8() & 1 ? &r : nullptr, dst, nullptr, D3DTEXF_POINT));
        break;
    }
    }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    setenv("D3D9EMU_HEADLESS", "1", 1);
    setenv("D3D9EMU_THREADS", "1", 0);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    Input in(data, size);
    Session s;
    s.d3d = Direct3DCreate9(D3D_SDK_VERSION);
    if (!s.d3d) __builtin_trap();
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = 48;
    pp.BackBufferHeight = 32;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    DWORD flags = D3DCREATE_HARDWARE_VERTEXPROCESSING;
    if (in.u8() & 1) flags |= D3DCREATE_MULTITHREADED;
    if (FAILED(s.d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, flags, &pp, &s.device))) __builtin_trap();
    for (int steps = 0; !in.empty() && steps < 400; ++steps) step(s, in);
    s.releaseAll();
    // Every reference the library took on its own behalf must be gone with the objects.
    if (s.device->Release() != 0) __builtin_trap();
    if (s.d3d->Release() != 0) __builtin_trap();
    return 0;
}
