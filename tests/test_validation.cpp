// Invalid calls get the HRESULT the D3D9 runtime gives them, and change nothing.
//
// Each row of the table names one call, what D3D9 answers (from the method's reference
// page; where the page is silent, D3DERR_INVALIDCALL, marked "silent"), and the state it
// runs in. A row that must fail is checked to leave every piece of state the device
// reports, and the pixels of the back buffer, exactly as they were.
#include "support/test_device.h"

#include <cctype>
#include <cmath>
#include <functional>
#include <limits>

namespace {

// Objects and settings every row starts from: non-default state, so that a call that
// wrongly resets something shows up.
struct Fixture {
    explicit Fixture(D3DFORMAT depth) : dev(32, 32, depth)
    {
        TlVertex t[4] = {{0, 0, 0.5f, 1, 0xff2040ffu}, {32, 0, 0.5f, 1, 0xff2040ffu},
                         {0, 32, 0.5f, 1, 0xff2040ffu}, {32, 32, 0.5f, 1, 0xff2040ffu}};
        dev->CreateVertexBuffer(sizeof t, 0, kTlFvf, D3DPOOL_MANAGED, &vb, nullptr);
        void *p = nullptr;
        vb->Lock(0, 0, &p, 0);
        std::memcpy(p, t, sizeof t);
        vb->Unlock();
        dev->CreateIndexBuffer(6 * sizeof(WORD), 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib, nullptr);
        const WORD idx[6] = {0, 1, 2, 2, 1, 3};
        ib->Lock(0, 0, &p, 0);
        std::memcpy(p, idx, sizeof idx);
        ib->Unlock();
        dev->CreateOffscreenPlainSurface(32, 32, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &sysmem, nullptr);
        dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &backBuffer);
        dev->SetStreamSource(0, vb, 0, sizeof(TlVertex));
        dev->SetIndices(ib);
        dev->SetFVF(kTlFvf);
        dev->SetRenderState(D3DRS_LIGHTING, FALSE);
        dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        dev->SetRenderState(D3DRS_AMBIENT, 0x00102030);
        D3DLIGHT9 light = {};
        light.Type = D3DLIGHT_POINT;
        light.Diffuse = {1, 0.5f, 0.25f, 1};
        light.Position = {1, 2, 3};
        light.Range = 10;
        light.Attenuation0 = 1;
        dev->SetLight(2, &light);
        dev->LightEnable(2, TRUE);
        D3DMATERIAL9 m = {};
        m.Diffuse = {0.5f, 0.5f, 0.5f, 1};
        dev->SetMaterial(&m);
        D3DXMATRIX world;
        D3DXMatrixTranslation(&world, 1, 2, 3);
        dev->SetTransform(D3DTS_WORLD, &world);
        D3DVIEWPORT9 vp = {2, 2, 28, 28, 0.0f, 1.0f};
        dev->SetViewport(&vp);
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff336699, 1.0f, 0);
    }
    ~Fixture()
    {
        for (IUnknown *o : std::initializer_list<IUnknown *>{vb, ib, sysmem, backBuffer})
            if (o) o->Release();
    }

    TestDevice dev;
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DIndexBuffer9 *ib = nullptr;
    IDirect3DSurface9 *sysmem = nullptr;
    IDirect3DSurface9 *backBuffer = nullptr;
};

// Everything the device reports through its Get* calls, and the back buffer's pixels.
std::vector<uint8_t> snapshot(const TestDevice &dev)
{
    std::vector<uint8_t> out;
    auto add = [&](const void *p, size_t n) {
        const uint8_t *b = static_cast<const uint8_t *>(p);
        out.insert(out.end(), b, b + n);
    };
    auto addHr = [&](HRESULT hr) { add(&hr, sizeof hr); };
    IDirect3DDevice9 *d = dev.device;
    for (DWORD rs = 0; rs < 256; ++rs) {
        DWORD v = 0;
        addHr(d->GetRenderState(D3DRENDERSTATETYPE(rs), &v));
        add(&v, sizeof v);
    }
    for (DWORD ts = 0; ts < 512; ++ts) {
        D3DMATRIX m = {};
        if (SUCCEEDED(d->GetTransform(D3DTRANSFORMSTATETYPE(ts), &m))) add(&m, sizeof m);
    }
    for (DWORD stage = 0; stage < 8; ++stage)
        for (DWORD type = 0; type < 34; ++type) {
            DWORD v = 0;
            addHr(d->GetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(type), &v));
            add(&v, sizeof v);
        }
    for (DWORD sampler = 0; sampler < 16; ++sampler)
        for (DWORD type = 0; type < 15; ++type) {
            DWORD v = 0;
            addHr(d->GetSamplerState(sampler, D3DSAMPLERSTATETYPE(type), &v));
            add(&v, sizeof v);
        }
    for (DWORD index : {0u, 1u, 2u, 3u, 7u, 8u, 100u, 0xFFFFFFFFu}) {
        D3DLIGHT9 l = {};
        BOOL on = FALSE;
        addHr(d->GetLight(index, &l));
        add(&l, sizeof l);
        addHr(d->GetLightEnable(index, &on));
        add(&on, sizeof on);
    }
    D3DMATERIAL9 m = {};
    d->GetMaterial(&m);
    add(&m, sizeof m);
    D3DVIEWPORT9 vp = {};
    d->GetViewport(&vp);
    add(&vp, sizeof vp);
    RECT scissor = {};
    d->GetScissorRect(&scissor);
    add(&scissor, sizeof scissor);
    DWORD fvf = 0;
    d->GetFVF(&fvf);
    add(&fvf, sizeof fvf);
    for (DWORD i = 0; i < 6; ++i) {
        float plane[4] = {};
        d->GetClipPlane(i, plane);
        add(plane, sizeof plane);
    }
    for (UINT s = 0; s < 16; ++s) {
        IDirect3DVertexBuffer9 *b = nullptr;
        UINT offset = 0, stride = 0, freq = 0;
        d->GetStreamSource(s, &b, &offset, &stride);
        d->GetStreamSourceFreq(s, &freq);
        add(&b, sizeof b);
        add(&offset, sizeof offset);
        add(&stride, sizeof stride);
        add(&freq, sizeof freq);
        if (b) b->Release();
    }
    IDirect3DIndexBuffer9 *ib = nullptr;
    d->GetIndices(&ib);
    add(&ib, sizeof ib);
    if (ib) ib->Release();
    IDirect3DSurface9 *rt = nullptr, *ds = nullptr;
    d->GetRenderTarget(0, &rt);
    d->GetDepthStencilSurface(&ds);
    add(&rt, sizeof rt);
    add(&ds, sizeof ds);
    if (rt) rt->Release();
    if (ds) ds->Release();
    addHr(d->TestCooperativeLevel());
    const std::vector<uint32_t> pixels = dev.readBack();
    add(pixels.data(), pixels.size() * sizeof(uint32_t));
    return out;
}

enum Scene { Outside, Inside };

struct Row {
    const char *name;
    HRESULT expected;
    Scene scene;
    std::function<HRESULT(Fixture &)> call;
    D3DFORMAT depth = D3DFMT_D24S8;
};

D3DLIGHT9 lightOf(D3DLIGHTTYPE type, D3DVECTOR direction, float range)
{
    D3DLIGHT9 l = {};
    l.Type = type;
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = direction;
    l.Range = range;
    l.Attenuation0 = 1;
    l.Phi = 1.0f;
    l.Theta = 0.5f;
    l.Falloff = 1.0f;
    return l;
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const TlVertex kTri[3] = {{4, 4, 0.5f, 1, ~0u}, {20, 4, 0.5f, 1, ~0u}, {4, 20, 0.5f, 1, ~0u}};
const WORD kTriIndices[3] = {0, 1, 2};

const std::vector<Row> &rows()
{
    static const std::vector<Row> table = {
        // Null out-pointers.
        {"CreateVertexBuffer(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, nullptr, nullptr); }},
        {"CreateIndexBuffer(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, nullptr, nullptr); }},
        {"CreateRenderTarget(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             return f.dev->CreateRenderTarget(8, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, nullptr, nullptr);
         }},
        {"CreateDepthStencilSurface(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             return f.dev->CreateDepthStencilSurface(8, 8, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, nullptr, nullptr);
         }},
        {"CreateOffscreenPlainSurface(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             return f.dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, nullptr, nullptr);
         }},
        // CreateQuery with a NULL out-pointer asks whether the type is supported.
        {"CreateQuery(OCCLUSION, out=NULL) asks for support", D3D_OK, Outside,
         [](Fixture &f) { return f.dev->CreateQuery(D3DQUERYTYPE_OCCLUSION, nullptr); }},
        {"GetBackBuffer(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, nullptr); }},
        {"GetRenderState(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetRenderState(D3DRS_LIGHTING, nullptr); }},
        {"GetTransform(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetTransform(D3DTS_VIEW, nullptr); }},
        {"GetMaterial(out=NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->GetMaterial(nullptr); }},
        {"GetLight(out=NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->GetLight(2, nullptr); }},
        {"GetLightEnable(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetLightEnable(2, nullptr); }},
        {"GetViewport(out=NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->GetViewport(nullptr); }},
        {"GetFVF(out=NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->GetFVF(nullptr); }},
        {"GetStreamSource(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetStreamSource(0, nullptr, nullptr, nullptr); }},
        {"GetIndices(out=NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->GetIndices(nullptr); }},
        {"GetRenderTarget(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetRenderTarget(0, nullptr); }},
        {"GetDepthStencilSurface(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetDepthStencilSurface(nullptr); }},
        {"GetDeviceCaps(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetDeviceCaps(nullptr); }},
        {"GetDirect3D(out=NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->GetDirect3D(nullptr); }},
        {"GetCreationParameters(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetCreationParameters(nullptr); }},
        {"GetDisplayMode(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetDisplayMode(0, nullptr); }},
        {"GetRasterStatus(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetRasterStatus(0, nullptr); }},
        {"GetScissorRect(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetScissorRect(nullptr); }},
        {"GetClipPlane(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetClipPlane(0, nullptr); }},
        {"SetTransform(NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetTransform(D3DTS_WORLD, nullptr); }},
        {"MultiplyTransform(NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->MultiplyTransform(D3DTS_WORLD, nullptr); }},
        {"SetMaterial(NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->SetMaterial(nullptr); }},
        {"SetLight(NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->SetLight(2, nullptr); }},
        {"SetViewport(NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->SetViewport(nullptr); }},
        {"SetScissorRect(NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetScissorRect(nullptr); }},
        {"SetClipPlane(NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->SetClipPlane(0, nullptr); }},
        {"GetRenderTargetData(NULL, NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetRenderTargetData(nullptr, nullptr); }},
        {"VertexBuffer Lock(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.vb->Lock(0, 0, nullptr, 0); }},
        {"VertexBuffer GetDesc(NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.vb->GetDesc(nullptr); }},
        {"Surface LockRect(out=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.sysmem->LockRect(nullptr, nullptr, 0); }},
        {"Surface GetDesc(NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.sysmem->GetDesc(nullptr); }},
        {"GetPrivateData(size=NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.vb->GetPrivateData(IID_IUnknown, nullptr, nullptr); }},

        // Lock ranges and lock pairing.
        {"VertexBuffer Lock offset past the end", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             void *p;
             return f.vb->Lock(4 * sizeof(TlVertex) + 4, 0, &p, 0);
         }},
        {"VertexBuffer Lock offset+size past the end", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             void *p;
             return f.vb->Lock(8, 4 * sizeof(TlVertex), &p, 0);
         }},
        {"IndexBuffer Lock offset+size past the end", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             void *p;
             return f.ib->Lock(2, 12, &p, 0);
         }},
        {"VertexBuffer Lock size 0xFFFFFFFF", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             void *p;
             return f.vb->Lock(4, 0xFFFFFFFFu, &p, 0);
         }},
        // Buffers may be locked again while locked (each Lock needs its Unlock).
        {"VertexBuffer Lock twice (nested)", D3D_OK, Outside,
         [](Fixture &f) {
             void *p, *q;
             f.vb->Lock(0, 0, &p, 0);
             const HRESULT hr = f.vb->Lock(0, 0, &q, D3DLOCK_READONLY);
             f.vb->Unlock();
             f.vb->Unlock();
             return hr;
         }},
        // Unlock of a buffer that is not locked is accepted (D3D9 returns D3D_OK).
        {"VertexBuffer Unlock without Lock", D3D_OK, Outside, [](Fixture &f) { return f.vb->Unlock(); }},
        {"Surface LockRect twice", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DLOCKED_RECT a, b;
             f.sysmem->LockRect(&a, nullptr, 0);
             const HRESULT hr = f.sysmem->LockRect(&b, nullptr, 0);
             f.sysmem->UnlockRect();
             return hr;
         }},
        {"Surface UnlockRect without LockRect", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.sysmem->UnlockRect(); }},
        {"Surface LockRect outside the surface", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DLOCKED_RECT lr;
             const RECT r = {16, 16, 40, 40};
             return f.sysmem->LockRect(&lr, &r, 0);
         }},
        {"Surface LockRect inverted rectangle", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DLOCKED_RECT lr;
             const RECT r = {8, 8, 4, 4};
             return f.sysmem->LockRect(&lr, &r, 0);
         }},
        {"Back buffer LockRect without LOCKABLE_BACKBUFFER", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DLOCKED_RECT lr;
             return f.backBuffer->LockRect(&lr, nullptr, 0);
         }},

        // Draws. D3D9's BeginScene page: "Applications must call BeginScene before
        // performing any rendering"; the runtime fails draws outside a scene.
        {"DrawPrimitive outside BeginScene/EndScene", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1); }},
        {"DrawPrimitiveUP outside BeginScene/EndScene", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, kTri, sizeof(TlVertex)); }},
        {"DrawIndexedPrimitive outside BeginScene/EndScene", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2); }},
        {"BeginScene twice", D3DERR_INVALIDCALL, Inside, [](Fixture &f) { return f.dev->BeginScene(); }},
        {"EndScene without BeginScene", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->EndScene(); }},
        // SetFVF(0) keeps the declaration set (Wine's tests record it); unsetting the
        // declaration leaves nothing to draw with.
        {"DrawPrimitive with no FVF or declaration", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) {
             f.dev->SetVertexDeclaration(nullptr);
             const HRESULT hr = f.dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
             f.dev->SetFVF(kTlFvf);
             return hr;
         }},
        {"DrawPrimitive with an invalid FVF", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) {
             f.dev->SetFVF(D3DFVF_XYZ | D3DFVF_RESERVED0);
             const HRESULT hr = f.dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
             f.dev->SetFVF(kTlFvf);
             return hr;
         }},
        {"DrawPrimitive with no stream", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) {
             f.dev->SetStreamSource(0, nullptr, 0, 0);
             const HRESULT hr = f.dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
             f.dev->SetStreamSource(0, f.vb, 0, sizeof(TlVertex));
             return hr;
         }},
        {"DrawPrimitive with a stride smaller than the FVF", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) {
             f.dev->SetStreamSource(0, f.vb, 0, 8);
             const HRESULT hr = f.dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
             f.dev->SetStreamSource(0, f.vb, 0, sizeof(TlVertex));
             return hr;
         }},
        {"DrawPrimitive count reading past the buffer", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 2); }},
        {"DrawPrimitive start vertex past the buffer", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitive(D3DPT_TRIANGLESTRIP, 3, 1); }},
        {"DrawPrimitive count 0x7FFFFFFF", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 0x7FFFFFFF); }},
        {"DrawPrimitive start 0xFFFFFFF0", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitive(D3DPT_POINTLIST, 0xFFFFFFF0u, 4); }},
        {"DrawPrimitive primitive type 0", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitive(D3DPRIMITIVETYPE(0), 0, 1); }},
        {"DrawPrimitive primitive type 7", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitive(D3DPRIMITIVETYPE(7), 0, 1); }},
        {"DrawIndexedPrimitive with no index buffer", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) {
             f.dev->SetIndices(nullptr);
             const HRESULT hr = f.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2);
             f.dev->SetIndices(f.ib);
             return hr;
         }},
        {"DrawIndexedPrimitive indices past the index buffer", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 4, 2, 2); }},
        {"DrawIndexedPrimitive base vertex past the vertex buffer", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 2, 0, 4, 0, 2); }},
        {"DrawIndexedPrimitive negative base vertex", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, -1, 0, 4, 0, 2); }},
        {"DrawPrimitiveUP data NULL", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, nullptr, sizeof(TlVertex)); }},
        {"DrawPrimitiveUP stride 0", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, kTri, 0); }},
        {"DrawPrimitiveUP stride smaller than the FVF", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) { return f.dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, kTri, 12); }},
        {"DrawIndexedPrimitiveUP index beyond NumVertices", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) {
             return f.dev->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 2, 1, kTriIndices, D3DFMT_INDEX16, kTri,
                                                  sizeof(TlVertex));
         }},
        {"DrawIndexedPrimitiveUP index format X8R8G8B8", D3DERR_INVALIDCALL, Inside,
         [](Fixture &f) {
             return f.dev->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, kTriIndices, D3DFMT_X8R8G8B8, kTri,
                                                  sizeof(TlVertex));
         }},

        // Invalid enumeration values.
        {"SetRenderState(0)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetRenderState(D3DRENDERSTATETYPE(0), 1); }},
        {"SetRenderState(256)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetRenderState(D3DRENDERSTATETYPE(256), 1); }},
        {"SetRenderState(D3DRS_FORCE_DWORD)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetRenderState(D3DRS_FORCE_DWORD, 1); }},
        {"GetRenderState(0)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             DWORD v;
             return f.dev->GetRenderState(D3DRENDERSTATETYPE(0), &v);
         }},
        {"SetTransform(1)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DXMATRIX m;
             D3DXMatrixIdentity(&m);
             return f.dev->SetTransform(D3DTRANSFORMSTATETYPE(1), &m);
         }},
        {"SetTransform(WORLDMATRIX(256))", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DXMATRIX m;
             D3DXMatrixIdentity(&m);
             return f.dev->SetTransform(D3DTRANSFORMSTATETYPE(512), &m);
         }},
        {"MultiplyTransform(D3DTS_FORCE_DWORD)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DXMATRIX m;
             D3DXMatrixIdentity(&m);
             return f.dev->MultiplyTransform(D3DTS_FORCE_DWORD, &m);
         }},
        {"SetTextureStageState(stage 8)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetTextureStageState(8, D3DTSS_COLOROP, D3DTOP_DISABLE); }},
        {"SetTextureStageState(type 12)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetTextureStageState(0, D3DTEXTURESTAGESTATETYPE(12), 1); }},
        {"SetSamplerState(sampler 16)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetSamplerState(16, D3DSAMP_MAGFILTER, D3DTEXF_POINT); }},
        {"SetSamplerState(type 14)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetSamplerState(0, D3DSAMPLERSTATETYPE(14), 1); }},
        {"CreateVertexBuffer(pool 7)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DVertexBuffer9 *b = nullptr;
             return f.dev->CreateVertexBuffer(64, 0, 0, D3DPOOL(7), &b, nullptr);
         }},
        {"CreateVertexBuffer(D3DPOOL_SCRATCH)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DVertexBuffer9 *b = nullptr;
             return f.dev->CreateVertexBuffer(64, 0, 0, D3DPOOL_SCRATCH, &b, nullptr);
         }},
        {"CreateVertexBuffer(length 0)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DVertexBuffer9 *b = nullptr;
             return f.dev->CreateVertexBuffer(0, 0, 0, D3DPOOL_DEFAULT, &b, nullptr);
         }},
        {"CreateVertexBuffer(FVF with reserved bit)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DVertexBuffer9 *b = nullptr;
             return f.dev->CreateVertexBuffer(64, 0, D3DFVF_RESERVED0 | D3DFVF_XYZ, D3DPOOL_DEFAULT, &b, nullptr);
         }},
        {"CreateVertexBuffer(length smaller than one FVF vertex)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DVertexBuffer9 *b = nullptr;
             return f.dev->CreateVertexBuffer(8, 0, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_DEFAULT, &b, nullptr);
         }},
        // Larger than the device's memory: D3D9 reports running out of video memory.
        {"CreateVertexBuffer(0xFFFFFFFF bytes)", D3DERR_OUTOFVIDEOMEMORY, Outside,
         [](Fixture &f) {
             IDirect3DVertexBuffer9 *b = nullptr;
             return f.dev->CreateVertexBuffer(0xFFFFFFFFu, 0, 0, D3DPOOL_DEFAULT, &b, nullptr);
         }},
        {"CreateIndexBuffer(format X8R8G8B8)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DIndexBuffer9 *b = nullptr;
             return f.dev->CreateIndexBuffer(64, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &b, nullptr);
         }},
        {"CreateOffscreenPlainSurface(format 12345)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->CreateOffscreenPlainSurface(8, 8, D3DFORMAT(12345), D3DPOOL_SYSTEMMEM, &s, nullptr);
         }},
        {"CreateOffscreenPlainSurface(D3DPOOL_MANAGED)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &s, nullptr);
         }},
        {"CreateRenderTarget(width 0)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->CreateRenderTarget(0, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &s, nullptr);
         }},
        {"CreateRenderTarget(format D16)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->CreateRenderTarget(8, 8, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &s, nullptr);
         }},
        {"CreateDepthStencilSurface(format X8R8G8B8)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->CreateDepthStencilSurface(8, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &s,
                                                     nullptr);
         }},
        {"CreateQuery(D3DQUERYTYPE_VCACHE)", D3DERR_NOTAVAILABLE, Outside,
         [](Fixture &f) {
             IDirect3DQuery9 *q = nullptr;
             return f.dev->CreateQuery(D3DQUERYTYPE_VCACHE, &q);
         }},

        // Lights.
        {"SetLight directional with zero direction", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DLIGHT9 l = lightOf(D3DLIGHT_DIRECTIONAL, {0, 0, 0}, 0);
             return f.dev->SetLight(2, &l);
         }},
        {"SetLight spot with zero direction", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DLIGHT9 l = lightOf(D3DLIGHT_SPOT, {0, 0, 0}, 10);
             return f.dev->SetLight(2, &l);
         }},
        {"SetLight point with negative Range", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DLIGHT9 l = lightOf(D3DLIGHT_POINT, {0, 0, 1}, -1);
             return f.dev->SetLight(2, &l);
         }},
        {"SetLight point with NaN Range", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DLIGHT9 l = lightOf(D3DLIGHT_POINT, {0, 0, 1}, kNaN);
             return f.dev->SetLight(2, &l);
         }},
        {"SetLight directional with NaN direction", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DLIGHT9 l = lightOf(D3DLIGHT_DIRECTIONAL, {kNaN, 0, 1}, 0);
             return f.dev->SetLight(3, &l);
         }},
        // Any DWORD is a light index, 0xFFFFFFFF too.
        {"SetLight(0xFFFFFFFF)", D3D_OK, Outside,
         [](Fixture &f) {
             const D3DLIGHT9 l = lightOf(D3DLIGHT_POINT, {0, 0, 1}, 5);
             return f.dev->SetLight(0xFFFFFFFF, &l);
         }},
        {"GetLight of an index never set", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DLIGHT9 l;
             return f.dev->GetLight(7, &l);
         }},
        {"GetLightEnable of an index never set", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             BOOL on;
             return f.dev->GetLightEnable(7, &on);
         }},
        // D3D9 does not inspect matrices: a NaN matrix is stored (its draws are tested below).
        {"SetTransform with a NaN matrix", D3D_OK, Outside,
         [](Fixture &f) {
             D3DMATRIX m;
             for (int i = 0; i < 16; ++i) (&m._11)[i] = kNaN;
             return f.dev->SetTransform(D3DTS_WORLD, &m);
         }},

        // Clear.
        {"Clear unknown flag", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->Clear(0, nullptr, D3DCLEAR_TARGET | 0x80, 0, 1.0f, 0); }},
        {"Clear TARGET|ZBUFFER without a depth buffer", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0); },
         D3DFMT_UNKNOWN},
        {"Clear STENCIL on D16", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_STENCIL, 0, 1.0f, 0); },
         D3DFMT_D16},
        {"Clear z = 2", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 2.0f, 0); }},
        {"Clear z = NaN", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, kNaN, 0); }},
        {"Clear with every rectangle outside the target", D3D_OK, Outside,
         [](Fixture &f) {
             const D3DRECT r[2] = {{-100, -100, -50, -50}, {40, 40, 1000, 1000}};
             return f.dev->Clear(2, r, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0);
         }},

        // Viewports, scissor, clip planes.
        {"SetViewport width 0", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DVIEWPORT9 vp = {0, 0, 0, 10, 0, 1};
             return f.dev->SetViewport(&vp);
         }},
        {"SetViewport past the render target", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DVIEWPORT9 vp = {30, 0, 10, 10, 0, 1};
             return f.dev->SetViewport(&vp);
         }},
        {"SetViewport X + Width overflowing 32 bits", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DVIEWPORT9 vp = {0xFFFFFFF0u, 0, 0x20, 10, 0, 1};
             return f.dev->SetViewport(&vp);
         }},
        {"SetViewport MaxZ = 2", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const D3DVIEWPORT9 vp = {0, 0, 8, 8, 0, 2};
             return f.dev->SetViewport(&vp);
         }},
        {"SetClipPlane(6)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             const float plane[4] = {0, 0, 1, 0};
             return f.dev->SetClipPlane(6, plane);
         }},

        // Streams, targets, surfaces.
        {"SetStreamSource(stream 16)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetStreamSource(16, f.vb, 0, sizeof(TlVertex)); }},
        {"SetStreamSource unaligned offset", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetStreamSource(0, f.vb, 2, sizeof(TlVertex)); }},
        {"SetStreamSourceFreq(0)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetStreamSourceFreq(0, 0); }},
        {"SetRenderTarget(0, NULL)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetRenderTarget(0, nullptr); }},
        {"SetRenderTarget(1, back buffer) past NumSimultaneousRTs", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetRenderTarget(1, f.backBuffer); }},
        {"SetRenderTarget(0, system-memory surface)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetRenderTarget(0, f.sysmem); }},
        {"SetDepthStencilSurface(colour surface)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->SetDepthStencilSurface(f.sysmem); }},
        {"GetRenderTarget(4)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->GetRenderTarget(4, &s);
         }},
        {"GetBackBuffer(index 1 of a one-buffer chain)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->GetBackBuffer(0, 1, D3DBACKBUFFER_TYPE_MONO, &s);
         }},
        {"GetBackBuffer(swap chain 1)", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *s = nullptr;
             return f.dev->GetBackBuffer(1, 0, D3DBACKBUFFER_TYPE_MONO, &s);
         }},
        {"GetRenderTargetData into a locked surface", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             D3DLOCKED_RECT lr;
             f.sysmem->LockRect(&lr, nullptr, 0);
             const HRESULT hr = f.dev->GetRenderTargetData(f.backBuffer, f.sysmem);
             f.sysmem->UnlockRect();
             return hr;
         }},
        {"GetRenderTargetData from a surface that is not a render target", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) { return f.dev->GetRenderTargetData(f.sysmem, f.backBuffer); }},
        {"GetRenderTargetData into a smaller surface", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DSurface9 *small = nullptr;
             f.dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &small, nullptr);
             const HRESULT hr = f.dev->GetRenderTargetData(f.backBuffer, small);
             small->Release();
             return hr;
         }},
        {"Reset(NULL)", D3DERR_INVALIDCALL, Outside, [](Fixture &f) { return f.dev->Reset(nullptr); }},
        {"Query Issue(BEGIN) on an event query", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DQuery9 *q = nullptr;
             f.dev->CreateQuery(D3DQUERYTYPE_EVENT, &q);
             const HRESULT hr = q->Issue(D3DISSUE_BEGIN);
             q->Release();
             return hr;
         }},
        {"Query GetData into too small a buffer", D3DERR_INVALIDCALL, Outside,
         [](Fixture &f) {
             IDirect3DQuery9 *q = nullptr;
             f.dev->CreateQuery(D3DQUERYTYPE_EVENT, &q);
             q->Issue(D3DISSUE_END);
             char byte;
             const HRESULT hr = q->GetData(&byte, 1, 0);
             q->Release();
             return hr;
         }},
    };
    return table;
}

class InvalidCall : public ::testing::TestWithParam<size_t> {};

TEST_P(InvalidCall, AnswersAsD3D9AndChangesNothing)
{
    const Row &row = rows()[GetParam()];
    SCOPED_TRACE(row.name);
    Fixture f(row.depth);
    ASSERT_TRUE(f.dev);
    if (row.scene == Inside) ASSERT_EQ(f.dev->BeginScene(), D3D_OK);
    const std::vector<uint8_t> before = snapshot(f.dev);
    const HRESULT hr = row.call(f);
    EXPECT_EQ(hr, row.expected) << row.name;
    if (FAILED(row.expected)) EXPECT_TRUE(snapshot(f.dev) == before) << row.name << " changed the device's state";
    if (row.scene == Inside) EXPECT_EQ(f.dev->EndScene(), D3D_OK);
    // The device still renders correctly afterwards.
    ASSERT_EQ(f.dev->BeginScene(), D3D_OK);
    EXPECT_EQ(f.dev->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    ASSERT_EQ(f.dev->EndScene(), D3D_OK);
    const std::vector<uint32_t> px = f.dev.readBack();
    EXPECT_EQ(px[16 * 32 + 16], 0xff2040ffu) << "a later frame after " << row.name;
}

std::string rowName(const ::testing::TestParamInfo<size_t> &info)
{
    std::string name;
    for (const char *c = rows()[info.param].name; *c; ++c) name += std::isalnum(uint8_t(*c)) ? *c : '_';
    return name + "_" + std::to_string(info.param);
}

INSTANTIATE_TEST_SUITE_P(Table, InvalidCall, ::testing::Range<size_t>(0, rows().size()), rowName);

} // namespace

TEST(Validation, CreateDeviceArguments)
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    IDirect3DDevice9 *out = nullptr;
    D3DPRESENT_PARAMETERS pp = windowedParams(16, 16);
    const DWORD hw = D3DCREATE_HARDWARE_VERTEXPROCESSING;
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw, nullptr, &out), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw, &pp, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDevice(1, D3DDEVTYPE_HAL, nullptr, hw, &pp, &out), D3DERR_INVALIDCALL);
    // Exactly one vertex processing flag.
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, 0, &pp, &out), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw | D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &out),
              D3DERR_INVALIDCALL);
    // A zero-sized back buffer with no window to take the size from.
    D3DPRESENT_PARAMETERS zero = pp;
    zero.BackBufferWidth = 0;
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw, &zero, &out), D3DERR_INVALIDCALL);
    D3DPRESENT_PARAMETERS huge = pp;
    huge.BackBufferWidth = 100000;
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw, &huge, &out), D3DERR_INVALIDCALL);
    D3DPRESENT_PARAMETERS depthFormat = pp;
    depthFormat.BackBufferFormat = D3DFMT_D16;
    EXPECT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw, &depthFormat, &out), D3DERR_INVALIDCALL);
    EXPECT_EQ(out, nullptr);

    // Two windowed devices at once are allowed, and independent.
    IDirect3DDevice9 *a = nullptr, *b = nullptr;
    D3DPRESENT_PARAMETERS pa = pp, pb = pp;
    ASSERT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw, &pa, &a), D3D_OK);
    ASSERT_EQ(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, hw, &pb, &b), D3D_OK);
    EXPECT_NE(a, b);
    a->SetRenderState(D3DRS_AMBIENT, 0x123456);
    DWORD ambient = 1;
    b->GetRenderState(D3DRS_AMBIENT, &ambient);
    EXPECT_EQ(ambient, 0u);
    a->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0);
    b->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
    EXPECT_EQ(a->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(b->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(a->Release(), 0u);
    EXPECT_EQ(b->Release(), 0u);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Validation, FailedResetLeavesTheDeviceLostUntilAResetSucceeds)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    dev->SetRenderState(D3DRS_AMBIENT, 0x00abcdef);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0);
    IDirect3DVertexBuffer9 *vb = nullptr;
    ASSERT_EQ(dev->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    D3DPRESENT_PARAMETERS pp = windowedParams(16, 16);
    // A D3DPOOL_DEFAULT buffer is still alive.
    EXPECT_EQ(dev->Reset(&pp), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->TestCooperativeLevel(), D3DERR_DEVICENOTRESET);
    DWORD ambient = 0;
    dev->GetRenderState(D3DRS_AMBIENT, &ambient);
    EXPECT_EQ(ambient, 0x00abcdefu); // state as it was
    // Lost: rendering silently does nothing, Present says so.
    EXPECT_EQ(dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    ASSERT_EQ(dev->BeginScene(), D3D_OK);
    dev->SetFVF(kTlFvf);
    const TlVertex t[3] = {{0, 0, 0.5f, 1, ~0u}, {16, 0, 0.5f, 1, ~0u}, {0, 16, 0.5f, 1, ~0u}};
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, sizeof(TlVertex)), D3D_OK);
    ASSERT_EQ(dev->EndScene(), D3D_OK);
    EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3DERR_DEVICELOST);
    EXPECT_EQ(dev.readBack()[0], 0xff00ff00u);
    // An invalid Reset keeps it lost; a valid one, once the buffer is gone, restores it.
    D3DPRESENT_PARAMETERS bad = pp;
    bad.BackBufferFormat = D3DFMT_D16;
    vb->Release();
    EXPECT_EQ(dev->Reset(&bad), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->TestCooperativeLevel(), D3DERR_DEVICENOTRESET);
    EXPECT_EQ(dev->Reset(&pp), D3D_OK);
    EXPECT_EQ(dev->TestCooperativeLevel(), D3D_OK);
    EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
}

TEST(Validation, ClearCutsRectanglesToTheTarget)
{
    TestDevice d16(16, 16, D3DFMT_D16);
    ASSERT_TRUE(d16);
    D3DRECT r[2] = {{-100, -100, 4, 4}, {10, 10, 1000, 1000}};
    ASSERT_EQ(d16->Clear(2, r, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0), D3D_OK);
    const std::vector<uint32_t> px = d16.readBack();
    EXPECT_EQ(px[0], 0xffffffffu);
    EXPECT_EQ(px[15 * 16 + 15], 0xffffffffu);
    EXPECT_EQ(px[5 * 16 + 5], 0xff000000u);
}

TEST(Validation, NaNTransformsDrawNothingAndLaterFramesAreIntact)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    struct V {
        float x, y, z;
        DWORD c;
    };
    const V tri[3] = {{-1, -1, 0.5f, ~0u}, {-1, 3, 0.5f, ~0u}, {3, -1, 0.5f, ~0u}};
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    D3DMATRIX nan;
    for (int i = 0; i < 16; ++i) (&nan._11)[i] = kNaN;
    ASSERT_EQ(dev->SetTransform(D3DTS_PROJECTION, &nan), D3D_OK);
    ASSERT_EQ(dev->BeginScene(), D3D_OK);
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, tri, sizeof(V)), D3D_OK);
    ASSERT_EQ(dev->EndScene(), D3D_OK);
    for (uint32_t p : dev.readBack()) ASSERT_EQ(p, 0xff000000u);
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    dev->SetTransform(D3DTS_PROJECTION, &identity);
    ASSERT_EQ(dev->BeginScene(), D3D_OK);
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, tri, sizeof(V)), D3D_OK);
    ASSERT_EQ(dev->EndScene(), D3D_OK);
    for (uint32_t p : dev.readBack()) ASSERT_EQ(p, 0xffffffffu);
}

TEST(Validation, UnimplementedEntryPointsFailLoudlyNotSilently)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DVertexShader9 *vs = reinterpret_cast<IDirect3DVertexShader9 *>(1);
    const DWORD function[] = {0xFFFE0101, 0x0000FFFF}; // vs_1_1, end
    EXPECT_EQ(dev->CreateVertexShader(function, &vs), D3DERR_INVALIDCALL);
    EXPECT_EQ(vs, nullptr);
    // Unbinding is fine: fixed-function programs reset these.
    EXPECT_EQ(dev->SetTexture(0, nullptr), D3D_OK);
    EXPECT_EQ(dev->SetVertexShader(nullptr), D3D_OK);
    EXPECT_EQ(dev->SetPixelShader(nullptr), D3D_OK);
}
