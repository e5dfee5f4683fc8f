// Ours: the benchmark scenes through the public D3D9 API, as an application would draw them.
#include "frames/renderer.h"

#include <d3d9.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace bench {

namespace {

struct TlVertex {
    float x, y, z, rhw;
    DWORD color;
};

struct TexturedVertex {
    float x, y, z;
    DWORD color;
    float u, v;
};
const DWORD kTexturedFvf = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1;

D3DCOLORVALUE value(const float c[4]) { return {c[0], c[1], c[2], c[3]}; }

D3DMATRIX matrix(const float m[16])
{
    D3DMATRIX out;
    std::memcpy(&out, m, sizeof out);
    return out;
}

class D3D9Renderer final : public Renderer {
public:
    explicit D3D9Renderer(const Scene &s) : s_(s)
    {
        d3d_ = Direct3DCreate9(D3D_SDK_VERSION);
        D3DPRESENT_PARAMETERS pp = {};
        pp.Windowed = TRUE;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.BackBufferWidth = UINT(s.width);
        pp.BackBufferHeight = UINT(s.height);
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.EnableAutoDepthStencil = TRUE;
        pp.AutoDepthStencilFormat = D3DFMT_D24S8;
        if (!d3d_ || FAILED(d3d_->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &d_)))
            throw std::runtime_error("no D3D9 device");
        d_->CreateOffscreenPlainSurface(UINT(s.width), UINT(s.height), D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &copy_,
                                        nullptr);
        if (s.kind == Kind::Lit || s.kind == Kind::KeyChanges) setUpLit();
        else if (s.kind == Kind::Textured) setUpTextured();
        else setUpQuads(s.kind == Kind::Fill ? fillQuads(s) : drawCallQuads(s));
    }

    ~D3D9Renderer() override
    {
        for (IUnknown *o : std::initializer_list<IUnknown *>{texture_, vb_, ib_, copy_, d_, d3d_})
            if (o) o->Release();
    }

    void frame(int f) override
    {
        d_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000u, 1.0f, 0);
        d_->BeginScene();
        if (s_.kind == Kind::KeyChanges && f % 50 == 0) changeKey(f / 50);
        if (s_.kind == Kind::Lit || s_.kind == Kind::KeyChanges || s_.kind == Kind::Textured) {
            float w[16];
            worldOf(s_, f, w);
            const D3DMATRIX world = matrix(w);
            d_->SetTransform(D3DTS_WORLD, &world);
            if (ib_) d_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, UINT(s_.vertices.size()), 0,
                                              UINT(s_.indices.size() / 3));
            else d_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, UINT(s_.vertices.size() - 2));
        } else if (s_.kind == Kind::Fill && s_.userPointers) {
            for (int k = 0; k < s_.quads; ++k)
                d_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, &corners_[size_t(4 * k)], sizeof(TlVertex));
        } else if (s_.kind == Kind::Fill) {
            for (int k = 0; k < s_.quads; ++k) d_->DrawPrimitive(D3DPT_TRIANGLESTRIP, UINT(4 * k), 2);
        } else {
            for (int i = 0; i < s_.quads; ++i) { // a state change before every draw
                d_->SetRenderState(D3DRS_ALPHABLENDENABLE, i & 1);
                d_->DrawPrimitive(D3DPT_TRIANGLESTRIP, UINT(4 * i), 2);
            }
        }
        d_->EndScene();
        d_->Present(nullptr, nullptr, nullptr, nullptr);
    }

    std::vector<uint32_t> pixels() override
    {
        std::vector<uint32_t> out(size_t(s_.width) * s_.height);
        IDirect3DSurface9 *back = nullptr;
        d_->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
        D3DLOCKED_RECT lr;
        if (SUCCEEDED(d_->GetRenderTargetData(back, copy_)) && SUCCEEDED(copy_->LockRect(&lr, nullptr, D3DLOCK_READONLY))) {
            for (int y = 0; y < s_.height; ++y)
                std::memcpy(&out[size_t(y) * s_.width], static_cast<uint8_t *>(lr.pBits) + size_t(y) * lr.Pitch,
                            size_t(s_.width) * 4);
            copy_->UnlockRect();
        }
        back->Release();
        return out;
    }

private:
    void setUpIndices()
    {
        if (s_.indices.empty()) return;
        d_->CreateIndexBuffer(UINT(s_.indices.size() * 4), D3DUSAGE_WRITEONLY, D3DFMT_INDEX32, D3DPOOL_MANAGED, &ib_,
                              nullptr);
        void *q = nullptr;
        ib_->Lock(0, 0, &q, 0);
        std::memcpy(q, s_.indices.data(), s_.indices.size() * 4);
        ib_->Unlock();
        d_->SetIndices(ib_);
    }

    void setUpCamera()
    {
        const D3DMATRIX view = matrix(s_.view), projection = matrix(s_.projection);
        d_->SetTransform(D3DTS_VIEW, &view);
        d_->SetTransform(D3DTS_PROJECTION, &projection);
        d_->SetRenderState(D3DRS_CULLMODE, s_.indices.empty() ? D3DCULL_NONE : D3DCULL_CCW);
    }

    void setUpTextured()
    {
        const UINT bytes = UINT(s_.vertices.size() * sizeof(TexturedVertex));
        d_->CreateVertexBuffer(bytes, D3DUSAGE_WRITEONLY, kTexturedFvf, D3DPOOL_MANAGED, &vb_, nullptr);
        TexturedVertex *p = nullptr;
        vb_->Lock(0, 0, reinterpret_cast<void **>(&p), 0);
        for (const Vertex &v : s_.vertices) *p++ = {v.x, v.y, v.z, v.color, v.u, v.v};
        vb_->Unlock();
        setUpIndices();
        d_->SetStreamSource(0, vb_, 0, sizeof(TexturedVertex));
        d_->SetFVF(kTexturedFvf);
        setUpCamera();
        const UINT size = UINT(s_.textureSize), levels = UINT(s_.texture.size());
        d_->CreateTexture(size, size, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture_, nullptr);
        for (UINT l = 0; l < levels; ++l) {
            D3DLOCKED_RECT lr;
            texture_->LockRect(l, &lr, nullptr, 0);
            const UINT w = std::max(1u, size >> l);
            for (UINT y = 0; y < w; ++y)
                std::memcpy(static_cast<uint8_t *>(lr.pBits) + size_t(y) * lr.Pitch, &s_.texture[l][size_t(y) * w], w * 4);
            texture_->UnlockRect(l);
        }
        d_->SetTexture(0, texture_);
        d_->SetRenderState(D3DRS_LIGHTING, FALSE);
        d_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        d_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        d_->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        d_->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_DISABLE);
        d_->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
        d_->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        d_->SetSamplerState(0, D3DSAMP_MIPFILTER, s_.trilinear ? D3DTEXF_LINEAR : D3DTEXF_NONE);
    }

    void setUpLit()
    {
        const UINT bytes = UINT(s_.vertices.size() * 24);
        d_->CreateVertexBuffer(bytes, D3DUSAGE_WRITEONLY, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_MANAGED, &vb_, nullptr);
        uint8_t *p = nullptr;
        vb_->Lock(0, 0, reinterpret_cast<void **>(&p), 0);
        for (const Vertex &v : s_.vertices) {
            std::memcpy(p, &v.x, 24);
            p += 24;
        }
        vb_->Unlock();
        setUpIndices();
        d_->SetStreamSource(0, vb_, 0, 24);
        d_->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
        setUpCamera();
        const Material &m = s_.material;
        D3DMATERIAL9 mat = {value(m.diffuse), value(m.ambient), value(m.specular), value(m.emissive), m.power};
        d_->SetMaterial(&mat);
        for (size_t i = 0; i < s_.lights.size(); ++i) {
            const Light &l = s_.lights[i];
            D3DLIGHT9 x = {};
            x.Type = D3DLIGHTTYPE(l.type);
            x.Diffuse = value(l.diffuse);
            x.Specular = value(l.specular);
            x.Ambient = value(l.ambient);
            x.Position = {l.position[0], l.position[1], l.position[2]};
            x.Direction = {l.direction[0], l.direction[1], l.direction[2]};
            x.Range = l.range;
            x.Attenuation0 = l.attenuation[0];
            x.Attenuation1 = l.attenuation[1];
            x.Attenuation2 = l.attenuation[2];
            d_->SetLight(DWORD(i), &x);
            d_->LightEnable(DWORD(i), TRUE);
        }
        d_->SetRenderState(D3DRS_AMBIENT, s_.ambient);
        d_->SetRenderState(D3DRS_SPECULARENABLE, s_.specular);
    }

    // Phase k: 1 + k % 8 lights on, and the specular, local-viewer and normalize states
    // from k's bits: a key the device has not seen in the first 8 phases.
    void changeKey(int k)
    {
        for (DWORD i = 0; i < DWORD(s_.lights.size()); ++i) d_->LightEnable(i, int(i) <= k % 8);
        d_->SetRenderState(D3DRS_SPECULARENABLE, (k & 1) != 0);
        d_->SetRenderState(D3DRS_LOCALVIEWER, (k & 2) == 0);
        d_->SetRenderState(D3DRS_NORMALIZENORMALS, (k & 4) != 0);
    }

    void setUpQuads(const std::vector<Corner> &corners)
    {
        d_->CreateVertexBuffer(UINT(corners.size() * sizeof(TlVertex)), D3DUSAGE_WRITEONLY, D3DFVF_XYZRHW | D3DFVF_DIFFUSE,
                               D3DPOOL_MANAGED, &vb_, nullptr);
        for (const Corner &c : corners) corners_.push_back({c.x, c.y, 0.5f, 1.0f, c.color});
        TlVertex *v = nullptr;
        vb_->Lock(0, 0, reinterpret_cast<void **>(&v), 0);
        std::memcpy(v, corners_.data(), corners_.size() * sizeof(TlVertex));
        vb_->Unlock();
        d_->SetStreamSource(0, vb_, 0, sizeof(TlVertex));
        d_->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
        d_->SetRenderState(D3DRS_ZENABLE, FALSE);
        d_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        d_->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
        d_->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
        d_->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    }

    const Scene &s_;
    IDirect3D9 *d3d_ = nullptr;
    IDirect3DDevice9 *d_ = nullptr;
    IDirect3DVertexBuffer9 *vb_ = nullptr;
    IDirect3DIndexBuffer9 *ib_ = nullptr;
    IDirect3DSurface9 *copy_ = nullptr;
    IDirect3DTexture9 *texture_ = nullptr;
    std::vector<TlVertex> corners_; // the quads' vertices, for DrawPrimitiveUP
};

} // namespace

std::unique_ptr<Renderer> makeD3D9Renderer(const Scene &scene) { return std::make_unique<D3D9Renderer>(scene); }

} // namespace bench
