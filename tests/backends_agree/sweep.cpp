// The backends-agree sweep: random fixed-function draws — render states, texture stages,
// lights, material, FVF layouts, primitive types, from fixed seeds — each drawn by the CPU
// backend and by the Vulkan backend, which must give the same pixels. The conformance
// scenes test each backend against the reference on chosen scenes; this walks the state
// space between them, so that a state one backend mishandles cannot hide because neither
// backend's tests happened to set it.
//
// A case that differs is printed as its seed and its states. D3D9EMU_SWEEP_CASES=n sets how
// many are drawn; D3D9EMU_SWEEP_SEED=n runs case n alone and prints its vertices, lights and
// differing pixels, D3D9EMU_SWEEP_SET=NAME=value,... then replaces some of its render states
// and D3D9EMU_SWEEP_IMAGES=DIR writes both backends' images there (cpu.ppm, vulkan.ppm).
#include "backends/backend.h"
#include "support/test_device.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

namespace {

using namespace d3d9emu;

constexpr UINT kSize = 48;

// Uniform choices from mt19937's standard-defined output (the distributions of <random>
// are not the same on every standard library; the seeds must give the same cases).
struct Random {
    explicit Random(uint32_t seed) : engine(seed) {}
    uint32_t below(uint32_t n) { return uint32_t(engine() % n); }
    float between(float lo, float hi) { return lo + (hi - lo) * float(engine() >> 8) / float(1u << 24); }
    bool chance(int percent) { return below(100) < uint32_t(percent); }
    template <class T, size_t N> T of(const T (&items)[N]) { return items[below(N)]; }
    std::mt19937 engine;
};

// What a case sets, each state with its name for the report, in the order it sets them.
struct Case {
    std::vector<std::tuple<std::string, D3DRENDERSTATETYPE, DWORD>> renderStates;
    std::vector<std::tuple<DWORD, std::string, DWORD, DWORD>> stageStates; // stage, name, state, value
    std::vector<std::tuple<DWORD, std::string, DWORD, DWORD>> samplerStates;
    std::vector<D3DLIGHT9> lights;
    D3DMATERIAL9 material = {};
    D3DMATRIX world = {}, texture = {};
    DWORD fvf = 0;
    D3DPRIMITIVETYPE primitive = D3DPT_TRIANGLELIST;
    UINT primitives = 0;
    std::vector<uint8_t> vertices;
    UINT stride = 0;
    int textures = 0;   // stages 0..textures-1 have a texture
    bool mipmapped = false;
    D3DCOLOR clearColor = 0;
    float clearZ = 1;
    std::string describe() const;
};

std::string Case::describe() const
{
    std::ostringstream s;
    s << std::hex << "fvf 0x" << fvf << std::dec << ", primitive " << primitive << " x" << primitives << ", "
      << textures << " textures" << (mipmapped ? " (mipmapped)" : "") << ", " << lights.size() << " lights;";
    for (auto &[name, state, value] : renderStates) s << " " << name << "=" << value;
    for (auto &[stage, name, state, value] : stageStates) s << " stage" << stage << "." << name << "=" << value;
    for (auto &[stage, name, state, value] : samplerStates) s << " sampler" << stage << "." << name << "=" << value;
    return s.str();
}

D3DCOLORVALUE randomColor(Random &r, float hi = 1.0f)
{
    return {r.between(0, hi), r.between(0, hi), r.between(0, hi), r.between(0, 1)};
}

D3DVECTOR randomDirection(Random &r)
{
    return {r.between(-1, 1), r.between(-1, 1), r.between(-1, 1)};
}

D3DMATRIX rotation(float a, float b)
{
    const float ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
    // About y by a, then about x by b.
    return {{{ca, sa * sb, -sa * cb, 0, 0, cb, sb, 0, sa, -ca * sb, ca * cb, 0, 0, 0, 2.5f, 1}}};
}

#define STATE(s) #s, D3DRS_##s
#define STAGE(s) #s, D3DTSS_##s
#define SAMPLER(s) #s, D3DSAMP_##s

Case makeCase(uint32_t seed)
{
    Random r(seed * 2654435761u + 1);
    Case c;
    auto rs = [&](const char *name, D3DRENDERSTATETYPE state, DWORD value) {
        c.renderStates.emplace_back(name, state, value);
    };

    // The vertex layout and the primitive.
    const bool transformed = r.chance(25);
    c.fvf = transformed ? D3DFVF_XYZRHW : D3DFVF_XYZ;
    const bool normal = !transformed && r.chance(60);
    if (normal) c.fvf |= D3DFVF_NORMAL;
    const bool diffuse = r.chance(60), specular = r.chance(40);
    if (diffuse) c.fvf |= D3DFVF_DIFFUSE;
    if (specular) c.fvf |= D3DFVF_SPECULAR;
    const int texSets = int(r.below(3));
    c.fvf |= DWORD(texSets) << D3DFVF_TEXCOUNT_SHIFT;
    const D3DPRIMITIVETYPE primitives[] = {D3DPT_POINTLIST, D3DPT_LINELIST, D3DPT_LINESTRIP, D3DPT_TRIANGLELIST,
                                           D3DPT_TRIANGLELIST, D3DPT_TRIANGLESTRIP, D3DPT_TRIANGLESTRIP,
                                           D3DPT_TRIANGLEFAN};
    c.primitive = r.of(primitives);
    c.primitives = 1 + r.below(4);
    const UINT count = UINT(backend::verticesFor(c.primitive, c.primitives));
    c.stride = (transformed ? 16 : 12) + (normal ? 12 : 0) + (diffuse ? 4 : 0) + (specular ? 4 : 0) + 8 * texSets;
    c.vertices.resize(size_t(count) * c.stride);
    uint8_t *out = c.vertices.data();
    auto put = [&](auto v) { // a float or a D3DCOLOR
        std::memcpy(out, &v, 4);
        out += 4;
    };
    for (UINT i = 0; i < count; ++i) {
        if (transformed) {
            put(r.between(-8, kSize + 8)); put(r.between(-8, kSize + 8)); put(r.between(0, 1)); put(r.between(0.2f, 2));
        } else {
            put(r.between(-1.6f, 1.6f)); put(r.between(-1.6f, 1.6f)); put(r.between(-1.2f, 1.2f));
        }
        if (normal) { const D3DVECTOR n = randomDirection(r); put(n.x); put(n.y); put(n.z); }
        if (diffuse) put(DWORD(r.engine()));
        if (specular) put(DWORD(r.engine()));
        for (int t = 0; t < texSets; ++t) { put(r.between(-0.5f, 1.5f)); put(r.between(-0.5f, 1.5f)); }
    }
    c.world = rotation(r.between(0, 6.3f), r.between(0, 6.3f));

    // Lighting.
    const bool lighting = !transformed && r.chance(65);
    rs(STATE(LIGHTING), lighting);
    if (lighting) {
        rs(STATE(SPECULARENABLE), r.chance(50));
        rs(STATE(LOCALVIEWER), r.chance(50));
        rs(STATE(COLORVERTEX), r.chance(70));
        rs(STATE(NORMALIZENORMALS), r.chance(50));
        rs(STATE(DIFFUSEMATERIALSOURCE), r.below(3));
        rs(STATE(SPECULARMATERIALSOURCE), r.below(3));
        rs(STATE(AMBIENTMATERIALSOURCE), r.below(3));
        rs(STATE(EMISSIVEMATERIALSOURCE), r.below(3));
        rs(STATE(AMBIENT), r.engine() & 0xFF3F3F3F);
        c.material = {randomColor(r), randomColor(r, 0.4f), randomColor(r), randomColor(r, 0.3f), r.between(0, 40)};
        const int lights = int(r.below(4));
        for (int i = 0; i < lights; ++i) {
            D3DLIGHT9 l = {};
            const D3DLIGHTTYPE types[] = {D3DLIGHT_POINT, D3DLIGHT_SPOT, D3DLIGHT_DIRECTIONAL};
            l.Type = r.of(types);
            l.Diffuse = randomColor(r);
            l.Specular = randomColor(r);
            l.Ambient = randomColor(r, 0.3f);
            l.Position = {r.between(-3, 3), r.between(-3, 3), r.between(-1, 3)};
            l.Direction = randomDirection(r);
            if (l.Direction.x == 0 && l.Direction.y == 0 && l.Direction.z == 0) l.Direction.z = 1;
            l.Range = r.between(1, 10);
            l.Attenuation0 = r.between(0, 1);
            l.Attenuation1 = r.between(0, 0.5f);
            l.Attenuation2 = r.between(0, 0.2f);
            if (l.Attenuation0 + l.Attenuation1 + l.Attenuation2 == 0) l.Attenuation0 = 1;
            l.Phi = r.between(0.2f, 3.0f);
            l.Theta = r.between(0, l.Phi);
            l.Falloff = r.between(0, 3);
            c.lights.push_back(l);
        }
    }

    // Rasteriser, depth, fog and the output merger.
    rs(STATE(SHADEMODE), r.chance(25) ? D3DSHADE_FLAT : D3DSHADE_GOURAUD);
    rs(STATE(CULLMODE), 1 + r.below(3));
    rs(STATE(FILLMODE), r.chance(80) ? D3DFILL_SOLID : 1 + r.below(2));
    rs(STATE(ZENABLE), r.chance(50));
    rs(STATE(ZFUNC), 1 + r.below(8));
    rs(STATE(ZWRITEENABLE), r.chance(70));
    c.clearZ = r.between(0, 1);
    if (r.chance(40)) {
        rs(STATE(FOGENABLE), TRUE);
        rs(STATE(FOGCOLOR), r.engine());
        rs(STATE(FOGVERTEXMODE), r.below(4));
        rs(STATE(FOGTABLEMODE), r.chance(50) ? 0 : r.below(4));
        const float start = r.between(-0.5f, 3.0f);
        rs(STATE(FOGSTART), floatBits(start));
        rs(STATE(FOGEND), floatBits(start + r.between(0.1f, 4.0f)));
        rs(STATE(FOGDENSITY), floatBits(r.between(0, 2)));
        rs(STATE(RANGEFOGENABLE), r.chance(30));
    }
    if (r.chance(30)) {
        rs(STATE(ALPHATESTENABLE), TRUE);
        rs(STATE(ALPHAREF), r.below(256));
        rs(STATE(ALPHAFUNC), 1 + r.below(8));
    }
    if (r.chance(35)) {
        const DWORD blends[] = {D3DBLEND_ZERO, D3DBLEND_ONE, D3DBLEND_SRCCOLOR, D3DBLEND_INVSRCCOLOR,
                                D3DBLEND_SRCALPHA, D3DBLEND_INVSRCALPHA, D3DBLEND_DESTALPHA, D3DBLEND_INVDESTALPHA,
                                D3DBLEND_DESTCOLOR, D3DBLEND_INVDESTCOLOR, D3DBLEND_SRCALPHASAT, D3DBLEND_BLENDFACTOR};
        rs(STATE(ALPHABLENDENABLE), TRUE);
        rs(STATE(SRCBLEND), r.of(blends));
        rs(STATE(DESTBLEND), r.of(blends));
        rs(STATE(BLENDOP), 1 + r.below(5));
        rs(STATE(BLENDFACTOR), r.engine());
    }
    rs(STATE(TEXTUREFACTOR), r.engine());
    rs(STATE(DITHERENABLE), r.chance(30));
    c.clearColor = r.engine();

    // Texture stages: up to three, each with a texture or none.
    const DWORD ops[] = {D3DTOP_SELECTARG1, D3DTOP_SELECTARG2, D3DTOP_MODULATE, D3DTOP_MODULATE2X,
                         D3DTOP_MODULATE4X, D3DTOP_ADD, D3DTOP_ADDSIGNED, D3DTOP_ADDSIGNED2X, D3DTOP_SUBTRACT,
                         D3DTOP_ADDSMOOTH, D3DTOP_BLENDDIFFUSEALPHA, D3DTOP_BLENDTEXTUREALPHA,
                         D3DTOP_BLENDFACTORALPHA, D3DTOP_BLENDCURRENTALPHA, D3DTOP_MODULATEALPHA_ADDCOLOR,
                         D3DTOP_MODULATECOLOR_ADDALPHA, D3DTOP_MODULATEINVALPHA_ADDCOLOR,
                         D3DTOP_MODULATEINVCOLOR_ADDALPHA, D3DTOP_DOTPRODUCT3, D3DTOP_MULTIPLYADD, D3DTOP_LERP};
    const DWORD args[] = {D3DTA_DIFFUSE, D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_TFACTOR, D3DTA_SPECULAR, D3DTA_TEMP};
    const int stages = int(r.below(4));
    c.textures = std::min(stages, 1 + int(r.below(2)));
    c.mipmapped = r.chance(50);
    auto arg = [&]() {
        DWORD a = r.of(args);
        if (r.chance(15)) a |= D3DTA_COMPLEMENT;
        if (r.chance(15)) a |= D3DTA_ALPHAREPLICATE;
        return a;
    };
    for (int s = 0; s < stages; ++s) {
        const DWORD stage = DWORD(s);
        c.stageStates.emplace_back(stage, STAGE(COLOROP), r.of(ops));
        c.stageStates.emplace_back(stage, STAGE(COLORARG1), arg());
        c.stageStates.emplace_back(stage, STAGE(COLORARG2), arg());
        c.stageStates.emplace_back(stage, STAGE(COLORARG0), arg());
        c.stageStates.emplace_back(stage, STAGE(ALPHAOP), r.of(ops));
        c.stageStates.emplace_back(stage, STAGE(ALPHAARG1), arg());
        c.stageStates.emplace_back(stage, STAGE(ALPHAARG2), arg());
        if (r.chance(20)) c.stageStates.emplace_back(stage, STAGE(RESULTARG), D3DTA_TEMP);
        DWORD index = texSets ? r.below(DWORD(texSets)) : 0;
        if (!transformed && r.chance(25)) {
            const DWORD gens[] = {D3DTSS_TCI_CAMERASPACENORMAL, D3DTSS_TCI_CAMERASPACEPOSITION,
                                  D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR, D3DTSS_TCI_SPHEREMAP};
            index |= r.of(gens);
        }
        c.stageStates.emplace_back(stage, STAGE(TEXCOORDINDEX), index);
        if (!transformed && r.chance(25))
            c.stageStates.emplace_back(stage, STAGE(TEXTURETRANSFORMFLAGS), D3DTTFF_COUNT2);
        const DWORD filters[] = {D3DTEXF_POINT, D3DTEXF_LINEAR};
        const DWORD addresses[] = {D3DTADDRESS_WRAP, D3DTADDRESS_MIRROR, D3DTADDRESS_CLAMP, D3DTADDRESS_BORDER};
        const DWORD filter = r.of(filters); // (one filter: which one a pixel gets depends on its level)
        c.samplerStates.emplace_back(stage, SAMPLER(MAGFILTER), filter);
        c.samplerStates.emplace_back(stage, SAMPLER(MINFILTER), filter);
        c.samplerStates.emplace_back(stage, SAMPLER(MIPFILTER), r.below(3));
        c.samplerStates.emplace_back(stage, SAMPLER(ADDRESSU), r.of(addresses));
        c.samplerStates.emplace_back(stage, SAMPLER(ADDRESSV), r.of(addresses));
        c.samplerStates.emplace_back(stage, SAMPLER(BORDERCOLOR), r.engine());
    }
    const float a = r.between(-1.5f, 1.5f), b = r.between(-1.5f, 1.5f);
    c.texture = {{{a, b, 0, 0, -b, a, 0, 0, r.between(-1, 1), r.between(-1, 1), 1, 0, 0, 0, 0, 1}}};
    return c;
}

// A smooth texture (a gradient per channel, each level the same gradient), so that where the
// backends place a sample or choose a level a little apart the colour moves a little: the
// sweep is about states, and sampling and level selection have tests of their own.
IDirect3DTexture9 *makeTexture(IDirect3DDevice9 *device, int which, bool mipmapped)
{
    IDirect3DTexture9 *texture = nullptr;
    const UINT size = 64;
    if (FAILED(device->CreateTexture(size, size, mipmapped ? 0 : 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture,
                                     nullptr)))
        return nullptr;
    for (DWORD level = 0; level < texture->GetLevelCount(); ++level) {
        D3DLOCKED_RECT locked;
        texture->LockRect(level, &locked, nullptr, 0);
        const UINT side = std::max(1u, size >> level);
        for (UINT y = 0; y < side; ++y)
            for (UINT x = 0; x < side; ++x) {
                const float u = (x + 0.5f) / side, v = (y + 0.5f) / side;
                auto byte = [](float f) { return DWORD(std::clamp(f, 0.0f, 1.0f) * 255.0f + 0.5f); };
                const DWORD texel = byte(which ? 1.0f - u : u) << 16 | byte(which ? u * 0.5f + v * 0.5f : v) << 8 |
                                    byte(1.0f - 0.5f * u - 0.3f * v) |
                                    byte(0.4f + 0.6f * u * (which ? 1 - v : v)) << 24;
                reinterpret_cast<DWORD *>(static_cast<uint8_t *>(locked.pBits) + y * locked.Pitch)[x] = texel;
            }
        texture->UnlockRect(level);
    }
    return texture;
}

class Backend {
public:
    explicit Backend(const char *name) : env_("D3D9EMU_BACKEND", name), device_(kSize, kSize)
    {
        if (device_) {
            device_->CreateStateBlock(D3DSBT_ALL, &defaults_);
            for (int i = 0; i < 2; ++i)
                for (int mip = 0; mip < 2; ++mip) textures_[i][mip] = makeTexture(device_.device, i, mip);
        }
    }
    ~Backend()
    {
        for (auto &pair : textures_)
            for (IDirect3DTexture9 *t : pair)
                if (t) t->Release();
        if (defaults_) defaults_->Release();
    }
    explicit operator bool() const { return bool(device_); }

    std::vector<uint32_t> draw(const Case &c, HRESULT *drawResult)
    {
        IDirect3DDevice9 *d = device_.device;
        defaults_->Apply();
        for (auto &[name, state, value] : c.renderStates) d->SetRenderState(state, value);
        for (auto &[stage, name, state, value] : c.stageStates)
            d->SetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(state), value);
        for (auto &[stage, name, state, value] : c.samplerStates)
            d->SetSamplerState(stage, D3DSAMPLERSTATETYPE(state), value);
        for (int s = 0; s < c.textures; ++s) d->SetTexture(DWORD(s), textures_[s][c.mipmapped]);
        for (size_t i = 0; i < c.lights.size(); ++i) {
            d->SetLight(DWORD(i), &c.lights[i]);
            d->LightEnable(DWORD(i), TRUE);
        }
        d->SetMaterial(&c.material);
        D3DMATRIX view = {{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}};
        // A 60-degree perspective, near 0.5, far 6 (D3DXMatrixPerspectiveFovLH).
        const float h = 1.0f / std::tan(0.5236f), zf = 6, zn = 0.5f;
        D3DMATRIX projection = {{{h, 0, 0, 0, 0, h, 0, 0, 0, 0, zf / (zf - zn), 1, 0, 0, -zn * zf / (zf - zn), 0}}};
        d->SetTransform(D3DTS_WORLD, &c.world);
        d->SetTransform(D3DTS_VIEW, &view);
        d->SetTransform(D3DTS_PROJECTION, &projection);
        for (DWORD s = 0; s < 3; ++s) d->SetTransform(D3DTRANSFORMSTATETYPE(D3DTS_TEXTURE0 + s), &c.texture);
        d->SetFVF(c.fvf);
        d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, c.clearColor, c.clearZ, 0);
        d->BeginScene();
        *drawResult = d->DrawPrimitiveUP(c.primitive, c.primitives, c.vertices.data(), c.stride);
        d->EndScene();
        for (size_t i = 0; i < c.lights.size(); ++i) d->LightEnable(DWORD(i), FALSE);
        return device_.readBack();
    }

private:
    ScopedEnv env_;
    TestDevice device_;
    IDirect3DStateBlock9 *defaults_ = nullptr;
    IDirect3DTexture9 *textures_[2][2] = {};
};

// Pixels where the backends differ by more than `tolerance` in a colour channel (alpha is
// not compared: the back buffer is X8R8G8B8).
struct Difference {
    int pixels = 0, largest = 0;
};

Difference differ(const std::vector<uint32_t> &a, const std::vector<uint32_t> &b, int tolerance)
{
    Difference d;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
        const int worst = colourDifference(a[i], b[i]);
        if (worst > tolerance) ++d.pixels;
        d.largest = std::max(d.largest, worst);
    }
    return d;
}

// One case in full, for a look: its vertices' positions, clear colour and world matrix,
// lights and material, and the pixels the backends give apart.
void printInDetail(const Case &c, const std::vector<uint32_t> &a, const std::vector<uint32_t> &b)
{
    for (size_t v = 0; v < c.vertices.size() / c.stride; ++v) {
        float p[4] = {};
        std::memcpy(p, &c.vertices[v * c.stride], (c.fvf & D3DFVF_XYZRHW) ? 16 : 12);
        std::printf("vertex %zu: %g %g %g %g\n", v, p[0], p[1], p[2], p[3]);
    }
    std::printf("clear 0x%08x world", c.clearColor);
    for (int i = 0; i < 16; ++i) std::printf(" %g", c.world.m[i / 4][i % 4]);
    std::printf("\n");
    for (const D3DLIGHT9 &l : c.lights)
        std::printf("light type %d diffuse %g %g %g specular %g %g %g position %g %g %g direction %g %g %g "
                    "range %g attenuation %g %g %g theta %g phi %g falloff %g\n", l.Type, l.Diffuse.r, l.Diffuse.g,
                    l.Diffuse.b, l.Specular.r, l.Specular.g, l.Specular.b, l.Position.x, l.Position.y, l.Position.z,
                    l.Direction.x, l.Direction.y, l.Direction.z, l.Range, l.Attenuation0, l.Attenuation1,
                    l.Attenuation2, l.Theta, l.Phi, l.Falloff);
    std::printf("material power %g specular %g %g %g\n", c.material.Power, c.material.Specular.r,
                c.material.Specular.g, c.material.Specular.b);
    for (size_t i = 0; i < a.size() && i < b.size(); ++i)
        if (colourDifference(a[i], b[i]) > 1)
            std::printf("(%zu, %zu): cpu 0x%06x, vulkan 0x%06x\n", i % kSize, i / kSize, a[i] & 0xFFFFFF,
                        b[i] & 0xFFFFFF);
}

// For looking into one case: "NAME=value,..." replaces the case's render states of those names.
void override(Case &c, const char *changes)
{
    std::stringstream in(changes ? changes : "");
    for (std::string item; std::getline(in, item, ',');) {
        const size_t eq = item.find('=');
        for (auto &[name, state, value] : c.renderStates)
            if (eq != item.npos && name == item.substr(0, eq)) value = DWORD(std::stoul(item.substr(eq + 1)));
    }
}

void writePpm(const std::vector<uint32_t> &pixels, const std::string &path)
{
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return;
    std::fprintf(f, "P6 %u %u 255\n", kSize, kSize);
    for (uint32_t p : pixels) {
        const uint8_t rgb[3] = {uint8_t(p >> 16), uint8_t(p >> 8), uint8_t(p)};
        std::fwrite(rgb, 1, 3, f);
    }
    std::fclose(f);
}

uint32_t envNumber(const char *name, uint32_t otherwise)
{
    const char *v = std::getenv(name);
    return v ? uint32_t(std::strtoul(v, nullptr, 10)) : otherwise;
}

} // namespace

TEST(BackendsAgree, RandomFixedFunctionDraws)
{
    Backend cpu("cpu"), vulkan("vulkan");
    ASSERT_TRUE(cpu);
    ASSERT_TRUE(vulkan) << "the Vulkan backend did not start (is mesa-vulkan-drivers installed?)";
    const uint32_t only = envNumber("D3D9EMU_SWEEP_SEED", UINT32_MAX);
    const uint32_t cases = envNumber("D3D9EMU_SWEEP_CASES", 2000);
    int differing = 0;
    for (uint32_t seed = only == UINT32_MAX ? 0 : only; seed < (only == UINT32_MAX ? cases : only + 1); ++seed) {
        Case c = makeCase(seed);
        if (only != UINT32_MAX) override(c, std::getenv("D3D9EMU_SWEEP_SET"));
        HRESULT cpuResult = E_FAIL, vulkanResult = E_FAIL;
        const std::vector<uint32_t> a = cpu.draw(c, &cpuResult), b = vulkan.draw(c, &vulkanResult);
        EXPECT_EQ(cpuResult, vulkanResult) << "seed " << seed;
        if (only != UINT32_MAX && std::getenv("D3D9EMU_SWEEP_IMAGES")) {
            writePpm(a, std::string(std::getenv("D3D9EMU_SWEEP_IMAGES")) + "/cpu.ppm");
            writePpm(b, std::string(std::getenv("D3D9EMU_SWEEP_IMAGES")) + "/vulkan.ppm");
        }
        // Colours within 1/255; sampled textures within 8/255 (the backends' filter weights and
        // levels of detail differ a little: their own tests hold them to D3D9's). Up to two
        // pixels may differ more: those whose centre lies within a sub-pixel step of an edge,
        // which the two rasterisers' snapped vertices (a 1/256 step apart at most) put on
        // different sides.
        const bool textured = c.textures > 0;
        const Difference d = differ(a, b, textured ? 8 : 1);
        if (d.pixels <= 2) continue;
        ++differing;
        if (only != UINT32_MAX) printInDetail(c, a, b);
        std::printf("seed %u: %d pixels beyond the tolerance, by up to %d/255; %s\n", seed, d.pixels, d.largest,
                    c.describe().c_str());
        if (only != UINT32_MAX)
            ADD_FAILURE() << "seed " << seed << ": " << d.pixels << " pixels differ beyond the tolerance, by up to "
                          << d.largest << "/255; " << c.describe();
    }
    // One case in a thousand (at least one) may differ more: a sliver triangle narrower than
    // the snapping step is a tie along its whole length (seed 1310: a 13-pixel sliver,
    // trilinear), and the clang build's CPU backend rounds three lit, fogged, blended pixels
    // of seed 368 2/255 from lavapipe's (the asan preset runs 400 cases). A
    // state either backend mishandles differs in many (BLENDTEXTUREALPHA on a stage that
    // samples nothing, read as garbage by one backend, differs in 13 of the 2000).
    std::printf("backends agree sweep: %d of %u cases differ\n", differing, only == UINT32_MAX ? cases : 1u);
    EXPECT_LE(differing, int(std::max(1u, cases / 1000)))
        << "cases differ beyond one in a thousand (their seeds are printed above)";
}
