// Helpers for tests that drive the public D3D9 API: a headless device, readback of the
// back buffer, and small vertex types.
#pragma once

#include <d3d9.h>
#include <d3dx9.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

struct TlVertex { // D3DFVF_XYZRHW | D3DFVF_DIFFUSE
    float x, y, z, rhw;
    DWORD color;
};
constexpr DWORD kTlFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;

// Presentation parameters of a windowed device with a back buffer of the given size.
inline D3DPRESENT_PARAMETERS windowedParams(UINT width, UINT height)
{
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = width;
    pp.BackBufferHeight = height;
    return pp;
}

// A device with no window, or null; `flags` are added to hardware vertex processing,
// and `depth` (when not D3DFMT_UNKNOWN) is its automatic depth-stencil format.
inline IDirect3DDevice9 *createDevice(IDirect3D9 *d3d, UINT width, UINT height, DWORD flags = 0,
                                      D3DFORMAT depth = D3DFMT_UNKNOWN)
{
    D3DPRESENT_PARAMETERS pp = windowedParams(width, height);
    pp.EnableAutoDepthStencil = depth != D3DFMT_UNKNOWN;
    pp.AutoDepthStencilFormat = depth;
    IDirect3DDevice9 *device = nullptr;
    d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING | flags, &pp, &device);
    return device;
}

// A render target's pixels (D3DCOLOR, row-major) through GetRenderTargetData; empty on failure.
inline std::vector<uint32_t> readSurface(IDirect3DDevice9 *device, IDirect3DSurface9 *target)
{
    std::vector<uint32_t> pixels;
    D3DSURFACE_DESC desc;
    IDirect3DSurface9 *copy = nullptr;
    target->GetDesc(&desc);
    if (SUCCEEDED(device->CreateOffscreenPlainSurface(desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM, &copy,
                                                      nullptr)) &&
        SUCCEEDED(device->GetRenderTargetData(target, copy))) {
        D3DLOCKED_RECT locked;
        if (SUCCEEDED(copy->LockRect(&locked, nullptr, D3DLOCK_READONLY))) {
            pixels.resize(size_t(desc.Width) * desc.Height);
            for (UINT y = 0; y < desc.Height; ++y)
                std::memcpy(&pixels[size_t(y) * desc.Width], static_cast<uint8_t *>(locked.pBits) + y * locked.Pitch,
                            desc.Width * 4);
            copy->UnlockRect();
        }
    }
    if (copy) copy->Release();
    return pixels;
}

// The back buffer's pixels.
inline std::vector<uint32_t> readBackBuffer(IDirect3DDevice9 *device)
{
    IDirect3DSurface9 *back = nullptr;
    if (FAILED(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back))) return {};
    std::vector<uint32_t> pixels = readSurface(device, back);
    back->Release();
    return pixels;
}

// A device with no window; releases everything in its destructor.
class TestDevice {
public:
    explicit TestDevice(UINT width = 64, UINT height = 64, D3DFORMAT depth = D3DFMT_D24S8,
                        D3DFORMAT backBuffer = D3DFMT_X8R8G8B8)
    {
        d3d = Direct3DCreate9(D3D_SDK_VERSION);
        D3DPRESENT_PARAMETERS pp = windowedParams(width, height);
        pp.BackBufferFormat = backBuffer;
        pp.EnableAutoDepthStencil = depth != D3DFMT_UNKNOWN;
        pp.AutoDepthStencilFormat = depth;
        if (d3d) d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &device);
        this->width = width;
        this->height = height;
    }
    ~TestDevice()
    {
        if (device) device->Release();
        if (d3d) d3d->Release();
    }
    TestDevice(const TestDevice &) = delete;
    TestDevice &operator=(const TestDevice &) = delete;

    IDirect3DDevice9 *operator->() const { return device; }
    explicit operator bool() const { return device != nullptr; }

    // The back buffer's pixels (D3DCOLOR, row-major) through GetRenderTargetData.
    std::vector<uint32_t> readBack() const { return readBackBuffer(device); }

    // Draws pre-transformed, unlit triangles (lighting does not apply to XYZRHW).
    HRESULT drawTl(D3DPRIMITIVETYPE type, UINT count, const TlVertex *v) const
    {
        device->SetFVF(kTlFvf);
        return device->DrawPrimitiveUP(type, count, v, sizeof(TlVertex));
    }

    IDirect3D9 *d3d = nullptr;
    IDirect3DDevice9 *device = nullptr;
    UINT width = 0, height = 0;
};

inline int channel(uint32_t c, int shift) { return int((c >> shift) & 0xff); }
inline int red(uint32_t c) { return channel(c, 16); }
inline int green(uint32_t c) { return channel(c, 8); }
inline int blue(uint32_t c) { return channel(c, 0); }

// The largest difference of two colours' channels: r, g and b (and alpha, with `alpha`).
inline int colourDifference(uint32_t a, uint32_t b, bool alpha = false)
{
    int worst = 0;
    for (int s = 0; s < (alpha ? 32 : 24); s += 8) worst = std::max(worst, std::abs(channel(a, s) - channel(b, s)));
    return worst;
}

// The largest difference of any colour channel (and alpha, with `alpha`) of any pixel;
// 256 when the images differ in size or are empty.
inline int maxDifference(const std::vector<uint32_t> &a, const std::vector<uint32_t> &b, bool alpha = true)
{
    if (a.size() != b.size() || a.empty()) return 256;
    int worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, colourDifference(a[i], b[i], alpha));
    return worst;
}

// The pixels with any colour.
inline int litPixels(const std::vector<uint32_t> &px)
{
    int n = 0;
    for (uint32_t p : px) n += (p & 0xffffff) != 0;
    return n;
}

// Stage 0 shows its texture alone: unlit, no culling, no depth test.
inline void showTextureOnly(TestDevice &dev)
{
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
}

// The back buffer filled by a pre-transformed quad whose every vertex has the three texture
// coordinates (u, v, w): a cube's direction or a volume's point. Returns the centre pixel
// (opaque).
inline uint32_t sampleUvw(TestDevice &dev, float u, float v, float w)
{
    struct V {
        float x, y, z, rhw, u, v, w;
    };
    const float right = float(dev.width) - 0.5f, bottom = float(dev.height) - 0.5f;
    const V quad[4] = {{-0.5f, -0.5f, 0.5f, 1, u, v, w}, {right, -0.5f, 0.5f, 1, u, v, w},
                       {-0.5f, bottom, 0.5f, 1, u, v, w}, {right, bottom, 0.5f, 1, u, v, w}};
    dev->SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0));
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
    dev->BeginScene();
    EXPECT_EQ(dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(V)), D3D_OK);
    dev->EndScene();
    return dev.readBack()[(dev.height / 2) * dev.width + dev.width / 2] | 0xff000000u;
}

// A float render or stage state as the DWORD D3D9 takes it (its bits).
inline DWORD floatBits(float f)
{
    DWORD d;
    std::memcpy(&d, &f, sizeof d);
    return d;
}


// Sets an environment variable for one scope (device configuration is read at CreateDevice).
class ScopedEnv {
public:
    ScopedEnv(const char *name, const char *value) : name_(name)
    {
        if (const char *old = std::getenv(name)) { had_ = true; old_ = old; }
        if (value) setenv(name, value, 1);
        else unsetenv(name);
    }
    ~ScopedEnv()
    {
        if (had_) setenv(name_.c_str(), old_.c_str(), 1);
        else unsetenv(name_.c_str());
    }

private:
    std::string name_, old_;
    bool had_ = false;
};

// Whether two colours agree within `tolerance` in each of r, g and b.
inline ::testing::AssertionResult nearColor(uint32_t actual, uint32_t expected, int tolerance = 1)
{
    if (colourDifference(actual, expected) > tolerance)
        return ::testing::AssertionFailure() << std::hex << "0x" << actual << " is not 0x" << expected;
    return ::testing::AssertionSuccess();
}
