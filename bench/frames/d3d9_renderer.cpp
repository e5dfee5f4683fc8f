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
    float u, v, u2, v2; // the second set only with a light map (TEX2)
};

struct SpriteVertex {
    float x, y, z, rhw;
    DWORD color;
    float u, v;
};

DWORD asDword(float f)
{
    DWORD d;
    std::memcpy(&d, &f, 4);
    return d;
}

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
        else if (s.kind == Kind::Sprites) setUpSprites();
        else setUpQuads(s.kind == Kind::Fill ? fillQuads(s) : drawCallQuads(s));
    }

    ~D3D9Renderer() override
    {
        for (IUnknown *o : std::initializer_list<IUnknown *>{texture_, lightMap_, vb_, ib_, copy_, d_, d3d_})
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
        } else if (s_.kind == Kind::Sprites) {
            d_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, UINT(s_.sprites.size()), 0, UINT(s_.indices.size() / 3));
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
    // The scene's vertices as the stream, `count` of `stride` bytes in this FVF, and its indices.
    void setUpVertices(const void *data, size_t count, UINT stride, DWORD fvf)
    {
        d_->CreateVertexBuffer(UINT(count * stride), D3DUSAGE_WRITEONLY, fvf, D3DPOOL_MANAGED, &vb_, nullptr);
        void *p = nullptr;
        vb_->Lock(0, 0, &p, 0);
        std::memcpy(p, data, count * stride);
        vb_->Unlock();
        d_->SetStreamSource(0, vb_, 0, stride);
        d_->SetFVF(fvf);
        setUpIndices();
    }

    // Pre-transformed layers: no depth, no culling, blended over what is there.
    void setUpOverlay()
    {
        d_->SetRenderState(D3DRS_ZENABLE, FALSE);
        d_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        d_->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
        d_->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
        d_->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    }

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

    // A texture of the scene's, all its levels filled.
    IDirect3DTexture9 *makeTexture(const Texture &t)
    {
        IDirect3DTexture9 *out = nullptr;
        const UINT levels = UINT(t.levels.size());
        if (FAILED(d_->CreateTexture(UINT(t.size), UINT(t.size), levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &out, nullptr)))
            throw std::runtime_error("no texture");
        for (UINT l = 0; l < levels; ++l) {
            D3DLOCKED_RECT lr;
            out->LockRect(l, &lr, nullptr, 0);
            const UINT w = std::max(1u, UINT(t.size) >> l);
            for (UINT y = 0; y < w; ++y)
                std::memcpy(static_cast<uint8_t *>(lr.pBits) + size_t(y) * lr.Pitch, &t.levels[l][size_t(y) * w], w * 4);
            out->UnlockRect(l);
        }
        return out;
    }

    void setUpTextured()
    {
        const bool twoStages = !s_.lightMap.levels.empty();
        const DWORD fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE | (twoStages ? D3DFVF_TEX2 : D3DFVF_TEX1);
        const UINT stride = twoStages ? sizeof(TexturedVertex) : sizeof(TexturedVertex) - 8;
        std::vector<uint8_t> bytes(s_.vertices.size() * stride);
        for (size_t i = 0; i < s_.vertices.size(); ++i) {
            const Vertex &v = s_.vertices[i];
            const TexturedVertex t = {v.x, v.y, v.z, v.color, v.u, v.v, v.u2, v.v2};
            std::memcpy(&bytes[i * stride], &t, stride);
        }
        setUpVertices(bytes.data(), s_.vertices.size(), stride, fvf);
        setUpCamera();
        texture_ = makeTexture(s_.texture);
        d_->SetTexture(0, texture_);
        d_->SetRenderState(D3DRS_LIGHTING, FALSE);
        d_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        d_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        d_->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        d_->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_DISABLE);
        d_->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
        d_->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        d_->SetSamplerState(0, D3DSAMP_MIPFILTER, s_.trilinear ? D3DTEXF_LINEAR : D3DTEXF_NONE);
        if (twoStages) {
            lightMap_ = makeTexture(s_.lightMap);
            d_->SetTexture(1, lightMap_);
            d_->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_MODULATE);
            d_->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
            d_->SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_CURRENT);
            d_->SetTextureStageState(1, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
            d_->SetTextureStageState(1, D3DTSS_ALPHAARG1, D3DTA_CURRENT);
            d_->SetTextureStageState(1, D3DTSS_TEXCOORDINDEX, 1);
            d_->SetSamplerState(1, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
            d_->SetSamplerState(1, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        }
        if (s_.fog != Fog::None) {
            d_->SetRenderState(D3DRS_FOGENABLE, TRUE);
            d_->SetRenderState(D3DRS_FOGCOLOR, s_.fogColor);
            const bool vertex = s_.fog == Fog::VertexLinear;
            d_->SetRenderState(D3DRS_FOGVERTEXMODE, vertex ? D3DFOG_LINEAR : D3DFOG_NONE);
            d_->SetRenderState(D3DRS_FOGTABLEMODE, vertex ? D3DFOG_NONE : D3DFOG_EXP2);
            d_->SetRenderState(D3DRS_FOGSTART, asDword(s_.fogStart));
            d_->SetRenderState(D3DRS_FOGEND, asDword(s_.fogEnd));
            d_->SetRenderState(D3DRS_FOGDENSITY, asDword(s_.fogDensity));
        }
    }

    void setUpSprites()
    {
        std::vector<SpriteVertex> v;
        for (const SpriteCorner &c : s_.sprites) v.push_back({c.x, c.y, 0.5f, 1.0f, c.color, c.u, c.v});
        setUpVertices(v.data(), v.size(), sizeof(SpriteVertex), D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1);
        setUpOverlay();
        texture_ = makeTexture(s_.texture);
        d_->SetTexture(0, texture_);
        d_->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
        d_->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        d_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        d_->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_MODULATE); // both take TEXTURE and DIFFUSE by default
        d_->SetRenderState(D3DRS_ALPHATESTENABLE, TRUE);
        d_->SetRenderState(D3DRS_ALPHAREF, 32);
        d_->SetRenderState(D3DRS_ALPHAFUNC, D3DCMP_GREATER);
    }

    void setUpLit()
    {
        std::vector<uint8_t> bytes(s_.vertices.size() * 24); // position and normal
        for (size_t i = 0; i < s_.vertices.size(); ++i) std::memcpy(&bytes[i * 24], &s_.vertices[i].x, 24);
        setUpVertices(bytes.data(), s_.vertices.size(), 24, D3DFVF_XYZ | D3DFVF_NORMAL);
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
        for (const Corner &c : corners) corners_.push_back({c.x, c.y, 0.5f, 1.0f, c.color});
        setUpVertices(corners_.data(), corners_.size(), sizeof(TlVertex), D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
        setUpOverlay();
    }

    const Scene &s_;
    IDirect3D9 *d3d_ = nullptr;
    IDirect3DDevice9 *d_ = nullptr;
    IDirect3DVertexBuffer9 *vb_ = nullptr;
    IDirect3DIndexBuffer9 *ib_ = nullptr;
    IDirect3DSurface9 *copy_ = nullptr;
    IDirect3DTexture9 *texture_ = nullptr, *lightMap_ = nullptr;
    std::vector<TlVertex> corners_; // the quads' vertices, for DrawPrimitiveUP
};

} // namespace

std::unique_ptr<Renderer> makeD3D9Renderer(const Scene &scene) { return std::make_unique<D3D9Renderer>(scene); }

} // namespace bench
