// ID3DXSprite: textured quads queued between Begin and End and drawn in batches through the
// device. In screen space (the default) a sprite's corners go through the sprite's transform
// and are drawn pre-transformed, half a pixel up and left so that texels meet pixels; with
// D3DXSPRITE_OBJECTSPACE they go through the device's own world, view and projection, and with
// D3DXSPRITE_BILLBOARD too, each turned about its centre to face the viewer of the world and
// view given to SetWorldView. The states Begin changes are put back by End unless
// D3DXSPRITE_DONOTSAVESTATE.
#include "d3dx/com_ref.h"
#include "d3dx/screen_vertex.h"

#include <d3dx9.h>

#include <algorithm>
#include <new>
#include <vector>

namespace d3d9emu::d3dx {

namespace {

struct ObjectVertex {
    float x, y, z;
    D3DCOLOR color;
    float u, v;
};
const DWORD kObjectFvf = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1;

struct Quad {
    IDirect3DTexture9 *texture;
    ScreenVertex corners[4]; // top-left, top-right, bottom-left, bottom-right
};

// The states a sprite sets, saved at Begin and restored at End.
const D3DRENDERSTATETYPE kRenderStates[] = {
    D3DRS_ALPHABLENDENABLE, D3DRS_SRCBLEND,      D3DRS_DESTBLEND,  D3DRS_BLENDOP,     D3DRS_SEPARATEALPHABLENDENABLE,
    D3DRS_ALPHATESTENABLE,  D3DRS_ALPHAFUNC,     D3DRS_ALPHAREF,   D3DRS_CULLMODE,    D3DRS_LIGHTING,
    D3DRS_ZENABLE,          D3DRS_ZWRITEENABLE,  D3DRS_FOGENABLE,  D3DRS_FILLMODE,    D3DRS_SHADEMODE,
    D3DRS_STENCILENABLE,    D3DRS_CLIPPING,      D3DRS_COLORWRITEENABLE, D3DRS_SPECULARENABLE,
    D3DRS_SCISSORTESTENABLE, D3DRS_VERTEXBLEND};
const D3DTEXTURESTAGESTATETYPE kStage0States[] = {D3DTSS_COLOROP, D3DTSS_COLORARG1, D3DTSS_COLORARG2,
                                                  D3DTSS_ALPHAOP, D3DTSS_ALPHAARG1, D3DTSS_ALPHAARG2,
                                                  D3DTSS_TEXCOORDINDEX, D3DTSS_TEXTURETRANSFORMFLAGS};
const D3DSAMPLERSTATETYPE kSamplerStates[] = {D3DSAMP_ADDRESSU, D3DSAMP_ADDRESSV, D3DSAMP_MAGFILTER,
                                              D3DSAMP_MINFILTER, D3DSAMP_MIPFILTER};
const size_t kRenderCount = sizeof(kRenderStates) / sizeof(kRenderStates[0]);
const size_t kStageCount = sizeof(kStage0States) / sizeof(kStage0States[0]);
const size_t kSamplerCount = sizeof(kSamplerStates) / sizeof(kSamplerStates[0]);

class Sprite final : public ComRef<ID3DXSprite> {
public:
    explicit Sprite(IDirect3DDevice9 *device) : ComRef(IID_ID3DXSprite), device_(device)
    {
        device_->AddRef();
        D3DXMatrixIdentity(&transform_);
        D3DXMatrixIdentity(&world_);
        D3DXMatrixIdentity(&view_);
        D3DXMatrixIdentity(&toObject_);
    }
    ~Sprite() override
    {
        for (Quad &q : queue_) release(q.texture);
        device_->Release();
    }

    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override { return handOutDevice(device_, device); }
    HRESULT STDMETHODCALLTYPE GetTransform(D3DXMATRIX *m) override
    {
        if (!m) return D3DERR_INVALIDCALL;
        *m = transform_;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE SetTransform(const D3DXMATRIX *m) override
    {
        if (!m) return D3DERR_INVALIDCALL;
        transform_ = *m;
        return D3D_OK;
    }
    // For BILLBOARD sprites: which way the viewer looks. Left- and right-handed views turn a
    // quad to face the viewer the same way.
    HRESULT STDMETHODCALLTYPE SetWorldViewRH(const D3DXMATRIX *world, const D3DXMATRIX *view) override
    {
        return setWorldView(world, view);
    }
    HRESULT STDMETHODCALLTYPE SetWorldViewLH(const D3DXMATRIX *world, const D3DXMATRIX *view) override
    {
        return setWorldView(world, view);
    }
    HRESULT STDMETHODCALLTYPE Begin(DWORD flags) override;
    HRESULT STDMETHODCALLTYPE Draw(IDirect3DTexture9 *texture, const RECT *rect, const D3DXVECTOR3 *center,
                                   const D3DXVECTOR3 *position, D3DCOLOR color) override;
    HRESULT STDMETHODCALLTYPE Flush() override;
    HRESULT STDMETHODCALLTYPE End() override;
    HRESULT STDMETHODCALLTYPE OnLostDevice() override { return D3D_OK; }
    HRESULT STDMETHODCALLTYPE OnResetDevice() override { return D3D_OK; }

private:
    HRESULT setWorldView(const D3DXMATRIX *world, const D3DXMATRIX *view)
    {
        if (world) world_ = *world;
        if (view) view_ = *view;
        // From view space back to object space, for directions: the billboard's corners lie
        // in the view's x-y plane.
        D3DXMATRIX worldView = world_ * view_;
        if (!D3DXMatrixInverse(&toObject_, nullptr, &worldView)) D3DXMatrixIdentity(&toObject_);
        return D3D_OK;
    }
    void release(IDirect3DTexture9 *t)
    {
        if (t && !(flags_ & D3DXSPRITE_DO_NOT_ADDREF_TEXTURE)) t->Release();
    }
    void setStates();

    IDirect3DDevice9 *device_;
    D3DXMATRIX transform_, world_, view_, toObject_;
    bool begun_ = false;
    DWORD flags_ = 0;
    std::vector<Quad> queue_;
    DWORD savedRender_[kRenderCount] = {}, savedStage_[kStageCount] = {}, savedSampler_[kSamplerCount] = {};
    DWORD savedStage1Color_ = 0, savedFvf_ = 0;
    IDirect3DBaseTexture9 *savedTexture_ = nullptr;
};

HRESULT Sprite::Begin(DWORD flags)
{
    if (begun_ || (flags & ~0x1FFu)) return D3DERR_INVALIDCALL;
    flags_ = flags;
    if (!(flags & D3DXSPRITE_DONOTSAVESTATE)) {
        for (size_t i = 0; i < kRenderCount; ++i) device_->GetRenderState(kRenderStates[i], &savedRender_[i]);
        for (size_t i = 0; i < kStageCount; ++i) device_->GetTextureStageState(0, kStage0States[i], &savedStage_[i]);
        for (size_t i = 0; i < kSamplerCount; ++i) device_->GetSamplerState(0, kSamplerStates[i], &savedSampler_[i]);
        device_->GetTextureStageState(1, D3DTSS_COLOROP, &savedStage1Color_);
        device_->GetFVF(&savedFvf_);
        device_->GetTexture(0, &savedTexture_);
    }
    begun_ = true;
    return D3D_OK;
}

void Sprite::setStates()
{
    if (flags_ & D3DXSPRITE_DONOTMODIFY_RENDERSTATE) return;
    const bool blend = (flags_ & D3DXSPRITE_ALPHABLEND) != 0;
    device_->SetRenderState(D3DRS_ALPHABLENDENABLE, blend);
    device_->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    device_->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    device_->SetRenderState(D3DRS_BLENDOP, D3DBLENDOP_ADD);
    device_->SetRenderState(D3DRS_SEPARATEALPHABLENDENABLE, FALSE);
    device_->SetRenderState(D3DRS_ALPHATESTENABLE, blend);
    device_->SetRenderState(D3DRS_ALPHAFUNC, D3DCMP_GREATER);
    device_->SetRenderState(D3DRS_ALPHAREF, 0);
    device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    device_->SetRenderState(D3DRS_LIGHTING, FALSE);
    device_->SetRenderState(D3DRS_ZENABLE,
                            (flags_ & (D3DXSPRITE_OBJECTSPACE | D3DXSPRITE_BILLBOARD)) ? D3DZB_TRUE : D3DZB_FALSE);
    device_->SetRenderState(D3DRS_ZWRITEENABLE, FALSE);
    device_->SetRenderState(D3DRS_FOGENABLE, FALSE);
    device_->SetRenderState(D3DRS_FILLMODE, D3DFILL_SOLID);
    device_->SetRenderState(D3DRS_SHADEMODE, D3DSHADE_GOURAUD);
    device_->SetRenderState(D3DRS_STENCILENABLE, FALSE);
    device_->SetRenderState(D3DRS_CLIPPING, TRUE);
    device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0xF);
    device_->SetRenderState(D3DRS_SPECULARENABLE, FALSE);
    device_->SetRenderState(D3DRS_SCISSORTESTENABLE, FALSE);
    device_->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_DISABLE);
    setTextureTimesDiffuse(device_);
    device_->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
    device_->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP);
    device_->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    device_->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
    device_->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR);
}

HRESULT Sprite::Draw(IDirect3DTexture9 *texture, const RECT *rect, const D3DXVECTOR3 *center,
                     const D3DXVECTOR3 *position, D3DCOLOR color)
{
    if (!begun_ || !texture) return D3DERR_INVALIDCALL;
    D3DSURFACE_DESC desc;
    if (FAILED(texture->GetLevelDesc(0, &desc))) return D3DERR_INVALIDCALL;
    RECT r = {0, 0, LONG(desc.Width), LONG(desc.Height)};
    if (rect) r = *rect;
    const D3DXVECTOR3 c = center ? *center : D3DXVECTOR3(0, 0, 0);
    const D3DXVECTOR3 p = position ? *position : D3DXVECTOR3(0, 0, 0);
    const float w = float(r.right - r.left), h = float(r.bottom - r.top);
    Quad q;
    q.texture = texture;
    D3DXVECTOR3 anchor; // where the texture's centre point goes
    D3DXVec3TransformCoord(&anchor, &p, &transform_);
    for (int k = 0; k < 4; ++k) {
        const float dx = (k & 1) ? w : 0.0f, dy = (k & 2) ? h : 0.0f;
        D3DXVECTOR3 corner(p.x - c.x + dx, p.y - c.y + dy, p.z - c.z), out;
        D3DXVec3TransformCoord(&out, &corner, &transform_);
        if (flags_ & D3DXSPRITE_BILLBOARD) {
            const D3DXVECTOR3 fromAnchor = out - anchor;
            D3DXVECTOR3 turned;
            D3DXVec3TransformNormal(&turned, &fromAnchor, &toObject_);
            out = anchor + turned;
        }
        ScreenVertex &v = q.corners[k];
        v.x = out.x;
        v.y = out.y;
        v.z = out.z;
        v.rhw = 1.0f;
        v.color = color;
        v.u = (float(r.left) + dx) / float(desc.Width);
        v.v = (float(r.top) + dy) / float(desc.Height);
    }
    if (!(flags_ & D3DXSPRITE_DO_NOT_ADDREF_TEXTURE)) texture->AddRef();
    queue_.push_back(q);
    return D3D_OK;
}

HRESULT Sprite::Flush()
{
    if (!begun_) return D3DERR_INVALIDCALL;
    if (queue_.empty()) return D3D_OK;
    setStates();
    if (flags_ & D3DXSPRITE_SORT_TEXTURE)
        std::stable_sort(queue_.begin(), queue_.end(),
                         [](const Quad &a, const Quad &b) { return a.texture < b.texture; });
    const bool objectSpace = (flags_ & (D3DXSPRITE_OBJECTSPACE | D3DXSPRITE_BILLBOARD)) != 0;
    device_->SetFVF(objectSpace ? kObjectFvf : kScreenVertexFvf);
    HRESULT hr = D3D_OK;
    std::vector<ScreenVertex> screen;
    std::vector<ObjectVertex> object;
    for (size_t first = 0; first < queue_.size();) {
        size_t last = first;
        while (last < queue_.size() && queue_[last].texture == queue_[first].texture) ++last;
        screen.clear();
        object.clear();
        static const int order[6] = {0, 1, 2, 2, 1, 3};
        for (size_t i = first; i < last; ++i)
            for (int k : order) {
                ScreenVertex v = queue_[i].corners[k];
                if (objectSpace) {
                    object.push_back(ObjectVertex{v.x, v.y, v.z, v.color, v.u, v.v});
                } else {
                    v.x -= 0.5f; // D3D9's pixel centres are at integer coordinates
                    v.y -= 0.5f;
                    screen.push_back(v);
                }
            }
        device_->SetTexture(0, queue_[first].texture);
        const UINT triangles = UINT(last - first) * 2;
        const HRESULT r = objectSpace ? device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, triangles, object.data(),
                                                                 sizeof(ObjectVertex))
                                      : device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, triangles, screen.data(),
                                                                 sizeof(ScreenVertex));
        if (FAILED(r)) hr = r;
        first = last;
    }
    for (Quad &q : queue_) release(q.texture);
    queue_.clear();
    return hr;
}

HRESULT Sprite::End()
{
    if (!begun_) return D3DERR_INVALIDCALL;
    const HRESULT hr = Flush();
    if (!(flags_ & D3DXSPRITE_DONOTSAVESTATE)) {
        for (size_t i = 0; i < kRenderCount; ++i) device_->SetRenderState(kRenderStates[i], savedRender_[i]);
        for (size_t i = 0; i < kStageCount; ++i) device_->SetTextureStageState(0, kStage0States[i], savedStage_[i]);
        for (size_t i = 0; i < kSamplerCount; ++i) device_->SetSamplerState(0, kSamplerStates[i], savedSampler_[i]);
        device_->SetTextureStageState(1, D3DTSS_COLOROP, savedStage1Color_);
        device_->SetFVF(savedFvf_);
        device_->SetTexture(0, savedTexture_);
        if (savedTexture_) savedTexture_->Release();
        savedTexture_ = nullptr;
    }
    begun_ = false;
    return hr;
}

} // namespace

} // namespace d3d9emu::d3dx

extern "C" {

const GUID IID_ID3DXSprite = {0xba0b762d, 0x7d28, 0x43ec, {0xb9, 0xdc, 0x2f, 0x84, 0x44, 0x3b, 0x06, 0x14}};

HRESULT WINAPI D3DXCreateSprite(IDirect3DDevice9 *device, LPD3DXSPRITE *sprite)
{
    if (!device || !sprite) return D3DERR_INVALIDCALL;
    *sprite = new (std::nothrow) d3d9emu::d3dx::Sprite(device);
    return *sprite ? D3D_OK : E_OUTOFMEMORY;
}

} // extern "C"
