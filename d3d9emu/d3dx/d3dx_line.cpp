// ID3DXLine: a line strip drawn through the device as pre-transformed geometry. A plain line
// (width 1, solid, not antialiased) is a D3DPT_LINESTRIP, so it has D3D9's line pixels; any
// other is a quad per segment, `width` across, with the stipple pattern as a 32x1 texture
// repeated along the strip's length and, antialiased, a one-pixel strip each side whose alpha
// falls to 0. DrawTransform takes each point through the matrix to clip space, clips the
// segments at the near plane and maps them by the viewport. Begin captures every state in a
// state block, End applies it.
#include "d3dx/com_ref.h"
#include "d3dx/screen_vertex.h"

#include <d3dx9.h>

#include <cmath>
#include <new>
#include <vector>

namespace d3d9emu::d3dx {

namespace {

// A point of the strip on the screen: x, y in pixels, z and rhw as a pre-transformed vertex.
struct ScreenPoint {
    float x, y, z, rhw;
};

class Line final : public ComRef<ID3DXLine> {
public:
    explicit Line(IDirect3DDevice9 *device) : ComRef(IID_ID3DXLine), device_(device) { device_->AddRef(); }
    ~Line() override
    {
        if (saved_) saved_->Release();
        if (patternTexture_) patternTexture_->Release();
        device_->Release();
    }

    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9 **device) override { return handOutDevice(device_, device); }
    HRESULT STDMETHODCALLTYPE Begin() override;
    HRESULT STDMETHODCALLTYPE Draw(const D3DXVECTOR2 *points, DWORD count, D3DCOLOR color) override;
    HRESULT STDMETHODCALLTYPE DrawTransform(const D3DXVECTOR3 *points, DWORD count, const D3DXMATRIX *transform,
                                            D3DCOLOR color) override;
    HRESULT STDMETHODCALLTYPE SetPattern(DWORD pattern) override
    {
        if (pattern != pattern_ && patternTexture_) {
            patternTexture_->Release();
            patternTexture_ = nullptr;
        }
        pattern_ = pattern;
        return D3D_OK;
    }
    DWORD STDMETHODCALLTYPE GetPattern() override { return pattern_; }
    HRESULT STDMETHODCALLTYPE SetPatternScale(FLOAT scale) override
    {
        if (!(scale > 0.0f)) return D3DERR_INVALIDCALL;
        patternScale_ = scale;
        return D3D_OK;
    }
    FLOAT STDMETHODCALLTYPE GetPatternScale() override { return patternScale_; }
    HRESULT STDMETHODCALLTYPE SetWidth(FLOAT width) override
    {
        if (!(width > 0.0f)) return D3DERR_INVALIDCALL;
        width_ = width;
        return D3D_OK;
    }
    FLOAT STDMETHODCALLTYPE GetWidth() override { return width_; }
    HRESULT STDMETHODCALLTYPE SetAntialias(BOOL antialias) override
    {
        antialias_ = antialias != FALSE;
        return D3D_OK;
    }
    BOOL STDMETHODCALLTYPE GetAntialias() override { return antialias_; }
    // OpenGL-style lines are told apart by Windows' D3DX in ways it does not document; both
    // styles draw alike here.
    HRESULT STDMETHODCALLTYPE SetGLLines(BOOL glLines) override
    {
        glLines_ = glLines != FALSE;
        return D3D_OK;
    }
    BOOL STDMETHODCALLTYPE GetGLLines() override { return glLines_; }
    HRESULT STDMETHODCALLTYPE End() override;
    // Nothing of the line's lives in D3DPOOL_DEFAULT (the pattern texture is managed); a lost
    // device ends a Begin, so that Reset finds no state block of ours.
    HRESULT STDMETHODCALLTYPE OnLostDevice() override { return saved_ ? End() : D3D_OK; }
    HRESULT STDMETHODCALLTYPE OnResetDevice() override { return D3D_OK; }

private:
    // One strip of screen points; between Begin and End.
    void drawStrip(const std::vector<ScreenPoint> &strip, D3DCOLOR color);
    // `draw` between Begin and End: the application's, else a Begin and End of its own.
    template <class Draw>
    HRESULT begunFor(Draw draw)
    {
        const bool own = !saved_;
        if (own && FAILED(Begin())) return D3DERR_INVALIDCALL;
        const HRESULT hr = draw();
        if (own) End();
        return hr;
    }
    IDirect3DTexture9 *patternTexture();

    IDirect3DDevice9 *device_;
    IDirect3DStateBlock9 *saved_ = nullptr; // between Begin and End
    IDirect3DTexture9 *patternTexture_ = nullptr;
    DWORD pattern_ = 0xFFFFFFFF;
    float patternScale_ = 1.0f, width_ = 1.0f;
    bool antialias_ = false, glLines_ = false;
};

HRESULT Line::Begin()
{
    if (saved_) return D3DERR_INVALIDCALL;
    if (FAILED(device_->CreateStateBlock(D3DSBT_ALL, &saved_))) return D3DERR_INVALIDCALL;
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    device_->SetTransform(D3DTS_WORLD, &identity);
    device_->SetTransform(D3DTS_VIEW, &identity);
    device_->SetTransform(D3DTS_PROJECTION, &identity);
    device_->SetRenderState(D3DRS_LIGHTING, FALSE);
    device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    device_->SetRenderState(D3DRS_FILLMODE, D3DFILL_SOLID);
    device_->SetRenderState(D3DRS_FOGENABLE, FALSE);
    device_->SetRenderState(D3DRS_ALPHATESTENABLE, FALSE);
    device_->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    device_->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    device_->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    device_->SetRenderState(D3DRS_BLENDOP, D3DBLENDOP_ADD);
    device_->SetRenderState(D3DRS_SEPARATEALPHABLENDENABLE, FALSE);
    device_->SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_DISABLE);
    setTextureTimesDiffuse(device_);
    device_->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_WRAP);
    device_->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP);
    device_->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
    device_->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
    device_->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_NONE);
    device_->SetFVF(kScreenVertexFvf);
    return D3D_OK;
}

HRESULT Line::End()
{
    if (!saved_) return D3DERR_INVALIDCALL;
    saved_->Apply();
    saved_->Release();
    saved_ = nullptr;
    return D3D_OK;
}

// The pattern's 32 bits as texels, bit 0 first: opaque white or transparent.
IDirect3DTexture9 *Line::patternTexture()
{
    if (patternTexture_) return patternTexture_;
    if (FAILED(device_->CreateTexture(32, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &patternTexture_, nullptr)))
        return nullptr;
    D3DLOCKED_RECT r;
    if (SUCCEEDED(patternTexture_->LockRect(0, &r, nullptr, 0))) {
        auto *texels = static_cast<uint32_t *>(r.pBits);
        for (int i = 0; i < 32; ++i) texels[i] = (pattern_ >> i & 1) ? 0xFFFFFFFFu : 0x00FFFFFFu;
        patternTexture_->UnlockRect(0);
    }
    return patternTexture_;
}

void Line::drawStrip(const std::vector<ScreenPoint> &strip, D3DCOLOR color)
{
    if (strip.size() < 2) return;
    const bool plain = width_ == 1.0f && pattern_ == 0xFFFFFFFF && !antialias_;
    std::vector<ScreenVertex> v;
    // The pattern's texture modulates the colour; without one the colour is the diffuse alone.
    IDirect3DTexture9 *texture = pattern_ == 0xFFFFFFFF ? nullptr : patternTexture();
    const DWORD op = texture ? D3DTOP_MODULATE : D3DTOP_SELECTARG2;
    device_->SetTexture(0, texture);
    device_->SetTextureStageState(0, D3DTSS_COLOROP, op);
    device_->SetTextureStageState(0, D3DTSS_ALPHAOP, op);
    if (plain) {
        for (const ScreenPoint &p : strip) v.push_back({p.x, p.y, p.z, p.rhw, color, 0, 0});
        device_->DrawPrimitiveUP(D3DPT_LINESTRIP, UINT(v.size() - 1), v.data(), sizeof(ScreenVertex));
    } else {
        const float half = width_ / 2, period = 32.0f * patternScale_;
        const D3DCOLOR clear = color & 0x00FFFFFFu;
        // Rows across each segment: offset from the centre line and colour (antialiased: a
        // transparent row a pixel beyond each edge).
        struct Row {
            float offset;
            D3DCOLOR color;
        };
        const Row solid[] = {{-half, color}, {half, color}};
        const Row ramped[] = {{-half - 1, clear}, {-half, color}, {half, color}, {half + 1, clear}};
        const Row *rows = antialias_ ? ramped : solid;
        const size_t rowCount = antialias_ ? 4 : 2;
        float along = 0; // the pattern's position: pixels from the strip's start
        for (size_t i = 0; i + 1 < strip.size(); ++i) {
            const ScreenPoint &a = strip[i], &b = strip[i + 1];
            const float dx = b.x - a.x, dy = b.y - a.y, length = std::sqrt(dx * dx + dy * dy);
            if (!(length > 0)) continue;
            const float nx = -dy / length, ny = dx / length; // across the segment
            const float u0 = along / period, u1 = (along + length) / period;
            along += length;
            auto at = [&](const ScreenPoint &p, const Row &row, float u) {
                return ScreenVertex{p.x + nx * row.offset, p.y + ny * row.offset, p.z, p.rhw, row.color, u, 0.5f};
            };
            for (size_t k = 0; k + 1 < rowCount; ++k) {
                const ScreenVertex q[4] = {at(a, rows[k], u0), at(b, rows[k], u1), at(a, rows[k + 1], u0),
                                           at(b, rows[k + 1], u1)};
                v.insert(v.end(), {q[0], q[1], q[2], q[2], q[1], q[3]});
            }
        }
        if (!v.empty()) device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(v.size() / 3), v.data(), sizeof(ScreenVertex));
    }
}

HRESULT Line::Draw(const D3DXVECTOR2 *points, DWORD count, D3DCOLOR color)
{
    if (!points || count < 2) return D3DERR_INVALIDCALL;
    std::vector<ScreenPoint> strip(count);
    for (DWORD i = 0; i < count; ++i) strip[i] = {points[i].x, points[i].y, 0.0f, 1.0f};
    return begunFor([&] {
        drawStrip(strip, color);
        return D3D_OK;
    });
}

HRESULT Line::DrawTransform(const D3DXVECTOR3 *points, DWORD count, const D3DXMATRIX *transform, D3DCOLOR color)
{
    if (!points || count < 2 || !transform) return D3DERR_INVALIDCALL;
    D3DVIEWPORT9 vp;
    device_->GetViewport(&vp);
    auto toScreen = [&](const D3DXVECTOR4 &c) {
        const float w = c.w;
        return ScreenPoint{vp.X + (c.x / w + 1) * 0.5f * vp.Width, vp.Y + (1 - c.y / w) * 0.5f * vp.Height,
                           vp.MinZ + c.z / w * (vp.MaxZ - vp.MinZ), 1 / w};
    };
    std::vector<D3DXVECTOR4> clip(count);
    for (DWORD i = 0; i < count; ++i) D3DXVec3Transform(&clip[i], &points[i], transform);
    // Each run of the strip in front of the near plane (z >= 0 in clip space) is a strip.
    return begunFor([&] {
        std::vector<ScreenPoint> strip;
        for (DWORD i = 0; i < count; ++i) {
            const D3DXVECTOR4 &c = clip[i];
            const bool inside = c.z >= 0 && c.w > 0;
            if (i > 0) {
                const D3DXVECTOR4 &p = clip[i - 1];
                const bool wasInside = p.z >= 0 && p.w > 0;
                if (inside != wasInside) { // the crossing, where z reaches 0
                    const float t = p.z / (p.z - c.z);
                    const D3DXVECTOR4 cross = p + (c - p) * t;
                    if (cross.w > 0) strip.push_back(toScreen(cross));
                    if (!inside) {
                        drawStrip(strip, color);
                        strip.clear();
                    }
                }
            }
            if (inside) strip.push_back(toScreen(c));
        }
        drawStrip(strip, color);
        return D3D_OK;
    });
}

} // namespace

} // namespace d3d9emu::d3dx

extern "C" HRESULT WINAPI D3DXCreateLine(IDirect3DDevice9 *device, LPD3DXLINE *line)
{
    if (!device || !line) return D3DERR_INVALIDCALL;
    *line = new (std::nothrow) d3d9emu::d3dx::Line(device);
    return *line ? D3D_OK : E_OUTOFMEMORY;
}

const GUID IID_ID3DXLine = {0xd379ba7f, 0x9042, 0x4ac4, {0x9f, 0x5e, 0x58, 0x19, 0x2a, 0x4c, 0x6b, 0xd8}};
