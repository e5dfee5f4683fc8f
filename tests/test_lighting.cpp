// The fixed-function vertex pipeline against values computed by hand from the lighting
// equations (docs "Mathematics of Lighting", ../shared/facts.md). The view and world
// matrices are identity, so camera space is the space the vertices are written in.
#include "backends/cpu/vertex_processor.h"
#include "ffp/ffp_key.h"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <vector>

using namespace d3d9emu;
using backend::cpu::ClipVertex;
using backend::cpu::VertexInput;
using backend::cpu::VertexProcessor;

namespace {

struct Vertex {
    float x, y, z;
    float nx, ny, nz;
    DWORD diffuse;
    DWORD specular;
};

class Lighting : public ::testing::Test {
protected:
    void SetUp() override
    {
        state.setDefaults(true);
        fvf = D3DFVF_XYZ | D3DFVF_NORMAL;
    }

    D3DLIGHT9 &light(DWORD index, D3DLIGHTTYPE type)
    {
        LightSlot &slot = state.lights[index];
        std::memset(&slot.light, 0, sizeof slot.light);
        slot.light.Type = type;
        slot.light.Range = 1000.0f;
        slot.light.Attenuation0 = 1.0f;
        slot.enabled = true;
        return slot.light;
    }

    // Lights one vertex; returns its diffuse (0..3) and specular (4..7) colours.
    ClipVertex run(const Vertex &v)
    {
        // Pack the vertex as the FVF lays it out.
        FvfLayout layout;
        EXPECT_TRUE(parseFvf(fvf, layout));
        std::vector<uint8_t> bytes(layout.stride);
        std::memcpy(bytes.data(), &v.x, 12);
        if (layout.normal >= 0) std::memcpy(bytes.data() + layout.normal, &v.nx, 12);
        if (layout.diffuse >= 0) std::memcpy(bytes.data() + layout.diffuse, &v.diffuse, 4);
        if (layout.specular >= 0) std::memcpy(bytes.data() + layout.specular, &v.specular, 4);
        FfpKey key;
        FfpConstants constants;
        reduceFfp(state, layout, key, constants);
        ClipVertex out;
        processor.run(key, constants, layout, VertexInput{bytes.data(), layout.stride, 1}, &out);
        return out;
    }

    void material(float dr, float dg, float db, float da = 1.0f)
    {
        state.material.Diffuse = {dr, dg, db, da};
    }

    DeviceState state;
    DWORD fvf;
    VertexProcessor processor;
};

const float kEps = 1e-5f;

#define EXPECT_RGB(c, off, r, g, b)        \
    do {                                   \
        EXPECT_NEAR((c).color[off], r, kEps);     \
        EXPECT_NEAR((c).color[off + 1], g, kEps); \
        EXPECT_NEAR((c).color[off + 2], b, kEps); \
    } while (0)

} // namespace

TEST_F(Lighting, DirectionalDiffuseIsMaterialTimesLightTimesNDotL)
{
    material(0.5f, 0.25f, 1.0f);
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1.0f, 0.8f, 0.6f, 1.0f};
    l.Direction = {0, 0, 2}; // need not be unit length
    // Normal facing the light: N.L = 1.
    ClipVertex c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 0, 0.5f, 0.2f, 0.6f);
    EXPECT_NEAR(c.color[3], 1.0f, kEps); // alpha is the diffuse material's
    // Normal 60 degrees away from the light: N.L = cos 60 = 0.5.
    c = run({0, 0, 5, std::sin(1.0471976f), 0, -std::cos(1.0471976f)});
    EXPECT_RGB(c, 0, 0.25f, 0.1f, 0.3f);
    // Facing away: nothing.
    c = run({0, 0, 5, 0, 0, 1});
    EXPECT_RGB(c, 0, 0.0f, 0.0f, 0.0f);
}

TEST_F(Lighting, AmbientIsMaterialAmbientTimesGlobalPlusLightAmbient)
{
    state.material.Ambient = {1.0f, 0.5f, 0.0f, 1.0f};
    state.renderStates[D3DRS_AMBIENT] = 0x00404040; // 64/255
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Direction = {0, 0, 1};
    l.Ambient = {0.2f, 0.2f, 0.2f, 1.0f};
    const float ga = 64.0f / 255.0f;
    ClipVertex c = run({0, 0, 5, 0, 0, 1}); // facing away: ambient only
    EXPECT_RGB(c, 0, 1.0f * (ga + 0.2f), 0.5f * (ga + 0.2f), 0.0f);
}

TEST_F(Lighting, EmissiveIsAddedAsIs)
{
    state.material.Emissive = {0.1f, 0.2f, 0.3f, 0.0f};
    ClipVertex c = run({0, 0, 5, 0, 0, -1}); // no light at all
    EXPECT_RGB(c, 0, 0.1f, 0.2f, 0.3f);
}

TEST_F(Lighting, SumsAreClampedToOne)
{
    state.material.Emissive = {0.9f, 0.9f, 0.9f, 0.0f};
    material(1, 1, 1);
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0, 0, 1};
    ClipVertex c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 0, 1.0f, 1.0f, 1.0f);
}

TEST_F(Lighting, PointLightAttenuationAndRange)
{
    material(1, 1, 1);
    D3DLIGHT9 &l = light(0, D3DLIGHT_POINT);
    l.Diffuse = {1, 1, 1, 1};
    l.Position = {0, 0, 0};
    l.Attenuation0 = 1.0f;
    l.Attenuation1 = 0.5f;
    l.Attenuation2 = 0.25f;
    // d = 2: 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3.
    ClipVertex c = run({0, 0, 2, 0, 0, -1});
    EXPECT_RGB(c, 0, 1.0f / 3, 1.0f / 3, 1.0f / 3);
    // A vertex exactly at Range is lit; beyond it is not.
    l.Range = 2.0f;
    c = run({0, 0, 2, 0, 0, -1});
    EXPECT_NEAR(c.color[0], 1.0f / 3, kEps);
    l.Range = 1.99f;
    c = run({0, 0, 2, 0, 0, -1});
    EXPECT_NEAR(c.color[0], 0.0f, kEps);
}

TEST_F(Lighting, AllZeroAttenuationSaturatesWithoutNaN)
{
    material(1, 1, 1);
    D3DLIGHT9 &l = light(0, D3DLIGHT_POINT);
    l.Diffuse = {1, 0, 0.5f, 1};
    l.Attenuation0 = 0.0f;
    ClipVertex c = run({0, 0, 2, 0, 0, -1});
    EXPECT_RGB(c, 0, 1.0f, 0.0f, 1.0f); // 1/0 clamps to FLT_MAX; 0 * FLT_MAX stays 0
}

TEST_F(Lighting, SpotConeInnerEdgeOuterAndFalloff)
{
    material(1, 1, 1);
    D3DLIGHT9 &l = light(0, D3DLIGHT_SPOT);
    l.Diffuse = {1, 1, 1, 1};
    l.Position = {0, 0, 0};
    l.Direction = {0, 0, 1};
    l.Theta = 0.5f; // inner cone half angle 0.25
    l.Phi = 1.0f;   // outer cone half angle 0.5
    l.Falloff = 1.0f;
    auto at = [&](float angle) {
        const float s = std::sin(angle), c = std::cos(angle);
        return run({2 * s, 0, 2 * c, -s, 0, -c}); // normal towards the light: N.L = 1
    };
    EXPECT_NEAR(at(0.0f).color[0], 1.0f, kEps);  // inside the inner cone
    EXPECT_NEAR(at(0.2f).color[0], 1.0f, kEps);
    EXPECT_NEAR(at(0.6f).color[0], 0.0f, kEps);  // outside the outer cone
    const float rho = std::cos(0.375f), cosTheta = std::cos(0.25f), cosPhi = std::cos(0.5f);
    const float t = (rho - cosPhi) / (cosTheta - cosPhi);
    EXPECT_NEAR(at(0.375f).color[0], t, 1e-4);
    l.Falloff = 2.0f;
    EXPECT_NEAR(at(0.375f).color[0], t * t, 1e-4);
    l.Falloff = 0.0f; // x^0 = 1: the cone is a hard edge at Phi
    EXPECT_NEAR(at(0.375f).color[0], 1.0f, 1e-4);
}

TEST_F(Lighting, SpecularWithLocalViewerUsesTheVertexToEyeVector)
{
    state.renderStates[D3DRS_SPECULARENABLE] = TRUE;
    state.material.Specular = {1, 1, 1, 1};
    state.material.Power = 10.0f;
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Specular = {1, 0.5f, 0.25f, 1};
    l.Direction = {0, 0, 1};
    // Vertex at (3, 0, 4): V = (-0.6, 0, -0.8), L = (0, 0, -1), H = norm(L + V).
    const float hz = 1.8f / std::sqrt(0.36f + 3.24f);
    const float s = std::pow(hz, 10.0f);
    ClipVertex c = run({3, 0, 4, 0, 0, -1});
    EXPECT_RGB(c, 4, s, 0.5f * s, 0.25f * s);
    // With an orthogonal viewer V = (0, 0, -1), so H = N and (N.H)^P = 1.
    state.renderStates[D3DRS_LOCALVIEWER] = FALSE;
    c = run({3, 0, 4, 0, 0, -1});
    EXPECT_RGB(c, 4, 1.0f, 0.5f, 0.25f);
}

TEST_F(Lighting, SpecularNeedsSpecularEnableAndALitSide)
{
    state.material.Specular = {1, 1, 1, 1};
    state.material.Power = 0.0f; // (N.H)^0 = 1
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Specular = {1, 1, 1, 1};
    l.Direction = {0, 0, 1};
    ClipVertex c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 4, 0.0f, 0.0f, 0.0f); // SPECULARENABLE is FALSE by default
    state.renderStates[D3DRS_SPECULARENABLE] = TRUE;
    c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 4, 1.0f, 1.0f, 1.0f);
    c = run({0, 0, 5, 0, 0, 1}); // N.L < 0: no highlight, even with Power 0
    EXPECT_RGB(c, 4, 0.0f, 0.0f, 0.0f);
}

TEST_F(Lighting, SeveralLightsAddUp)
{
    material(1, 1, 1);
    D3DLIGHT9 &a = light(0, D3DLIGHT_DIRECTIONAL);
    a.Diffuse = {0.25f, 0, 0, 1};
    a.Direction = {0, 0, 1};
    D3DLIGHT9 &b = light(7, D3DLIGHT_DIRECTIONAL);
    b.Diffuse = {0.5f, 0.5f, 0, 1};
    b.Direction = {0, 0, 1};
    ClipVertex c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 0, 0.75f, 0.5f, 0.0f);
    state.lights[7].enabled = false;
    c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 0, 0.25f, 0.0f, 0.0f);
}

TEST_F(Lighting, AtMostEightLightsAreActive)
{
    material(1, 1, 1);
    for (DWORD i = 0; i < 10; ++i) {
        D3DLIGHT9 &l = light(i, D3DLIGHT_DIRECTIONAL);
        l.Diffuse = {0.1f, 0.1f, 0.1f, 1};
        l.Direction = {0, 0, 1};
    }
    ClipVertex c = run({0, 0, 5, 0, 0, -1});
    EXPECT_NEAR(c.color[0], 0.8f, kEps);
}

TEST_F(Lighting, MaterialSourceFallsBackToTheMaterialWithoutAVertexColour)
{
    material(1, 1, 0); // Tutorial 04: yellow material, XYZ|NORMAL vertices
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0, 0, 1};
    ClipVertex c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 0, 1.0f, 1.0f, 0.0f);
    // With a diffuse colour in the vertex, COLOR1 (the default source) takes it.
    fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE;
    c = run({0, 0, 5, 0, 0, -1, 0xff0000ff});
    EXPECT_RGB(c, 0, 0.0f, 0.0f, 1.0f);
    // COLORVERTEX FALSE ignores vertex colours.
    state.renderStates[D3DRS_COLORVERTEX] = FALSE;
    c = run({0, 0, 5, 0, 0, -1, 0xff0000ff});
    EXPECT_RGB(c, 0, 1.0f, 1.0f, 0.0f);
    // Diffuse from COLOR2 without a specular colour in the vertex: the material again.
    state.renderStates[D3DRS_COLORVERTEX] = TRUE;
    state.renderStates[D3DRS_DIFFUSEMATERIALSOURCE] = D3DMCS_COLOR2;
    c = run({0, 0, 5, 0, 0, -1, 0xff0000ff});
    EXPECT_RGB(c, 0, 1.0f, 1.0f, 0.0f);
    fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR;
    c = run({0, 0, 5, 0, 0, -1, 0xff0000ff, 0xff00ff00});
    EXPECT_RGB(c, 0, 0.0f, 1.0f, 0.0f);
}

TEST_F(Lighting, AmbientAndEmissiveSourcesFromVertexColours)
{
    fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR;
    state.renderStates[D3DRS_AMBIENT] = 0xffffffff;
    state.renderStates[D3DRS_AMBIENTMATERIALSOURCE] = D3DMCS_COLOR1;
    ClipVertex c = run({0, 0, 5, 0, 0, -1, 0xff336699, 0});
    EXPECT_RGB(c, 0, 0x33 / 255.0f, 0x66 / 255.0f, 0x99 / 255.0f);
    state.renderStates[D3DRS_AMBIENT] = 0;
    state.renderStates[D3DRS_EMISSIVEMATERIALSOURCE] = D3DMCS_COLOR2;
    c = run({0, 0, 5, 0, 0, -1, 0xff336699, 0xff102030});
    EXPECT_RGB(c, 0, 0x10 / 255.0f, 0x20 / 255.0f, 0x30 / 255.0f);
}

TEST_F(Lighting, NoNormalMeansAmbientOnly)
{
    fvf = D3DFVF_XYZ;
    material(1, 1, 1);
    state.material.Ambient = {1, 1, 1, 1};
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1, 1, 1, 1};
    l.Ambient = {0.25f, 0.25f, 0.25f, 1};
    l.Direction = {0, 0, 1};
    ClipVertex c = run({0, 0, 5});
    EXPECT_RGB(c, 0, 0.25f, 0.25f, 0.25f);
}

TEST_F(Lighting, NormalizeNormals)
{
    material(0.25f, 0.25f, 0.25f);
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0, 0, 1};
    ClipVertex c = run({0, 0, 5, 0, 0, -2}); // length 2 and not renormalised: N.L = 2
    EXPECT_NEAR(c.color[0], 0.5f, kEps);
    state.renderStates[D3DRS_NORMALIZENORMALS] = TRUE;
    c = run({0, 0, 5, 0, 0, -2});
    EXPECT_NEAR(c.color[0], 0.25f, kEps);
}

TEST_F(Lighting, NormalsUseTheInverseTransposeOfWorldView)
{
    // A non-uniform scale: the normal of the plane x + y = 1 scaled by (2, 1, 1) is (1, 2, 0)
    // normalised, which the inverse transpose gives and the matrix itself would not.
    material(1, 1, 1);
    state.renderStates[D3DRS_NORMALIZENORMALS] = TRUE;
    state.world[0] = identityMatrix();
    state.world[0]._11 = 2.0f;
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0, -1, 0}; // L = (0, 1, 0)
    const float n = 1.0f / std::sqrt(2.0f);
    ClipVertex c = run({0, 0, 5, n, n, 0});
    EXPECT_NEAR(c.color[0], 2.0f / std::sqrt(5.0f), 1e-5);
}

TEST_F(Lighting, LightsAreInWorldSpaceAndMoveWithTheView)
{
    // A view that turns the camera half round about y: a light shining +z in the world
    // shines -z in camera space.
    material(1, 1, 1);
    state.view = identityMatrix();
    state.view._11 = -1.0f;
    state.view._33 = -1.0f;
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0, 0, 1};
    // World normal (0, 0, -1) becomes (0, 0, 1) in camera space; lit either way.
    ClipVertex c = run({0, 0, -5, 0, 0, -1});
    EXPECT_NEAR(c.color[0], 1.0f, kEps);
}

TEST_F(Lighting, LightingOffPassesVertexColoursWithD3D9Defaults)
{
    state.renderStates[D3DRS_LIGHTING] = FALSE;
    fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_SPECULAR;
    ClipVertex c = run({0, 0, 5, 0, 0, 0, 0x80ff0000, 0x0000ff00});
    EXPECT_RGB(c, 0, 1.0f, 0.0f, 0.0f);
    EXPECT_NEAR(c.color[3], 128 / 255.0f, kEps);
    EXPECT_RGB(c, 4, 0.0f, 1.0f, 0.0f);
    fvf = D3DFVF_XYZ; // absent diffuse is opaque white, absent specular is zero
    c = run({0, 0, 5});
    EXPECT_RGB(c, 0, 1.0f, 1.0f, 1.0f);
    EXPECT_NEAR(c.color[3], 1.0f, kEps);
    EXPECT_RGB(c, 4, 0.0f, 0.0f, 0.0f);
}

TEST_F(Lighting, UndefinedLightTypesLightNothing)
{
    material(1, 1, 1);
    D3DLIGHT9 &l = light(0, D3DLIGHT_DIRECTIONAL);
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0, 0, 1};
    l.Type = D3DLIGHTTYPE(7);
    ClipVertex c = run({0, 0, 5, 0, 0, -1});
    EXPECT_RGB(c, 0, 0.0f, 0.0f, 0.0f);
}

TEST_F(Lighting, TransformToClipSpace)
{
    state.renderStates[D3DRS_LIGHTING] = FALSE;
    state.world[0] = identityMatrix();
    state.world[0]._41 = 1.0f; // translate x by 1
    state.projection = identityMatrix();
    state.projection._11 = 2.0f;
    ClipVertex c = run({1, 2, 3});
    EXPECT_NEAR(c.x, 4.0f, kEps);
    EXPECT_NEAR(c.y, 2.0f, kEps);
    EXPECT_NEAR(c.z, 3.0f, kEps);
    EXPECT_NEAR(c.w, 1.0f, kEps);
}

TEST(VertexRoutines, EachKeyGetsARoutineOnceAndOnlyTheStagesItNeeds)
{
    FfpKey unlit;
    unlit.lighting = 0;
    backend::cpu::VertexRoutine r = backend::cpu::buildVertexRoutine(unlit);
    EXPECT_FALSE(r.lit);
    EXPECT_EQ(r.lightCount, 0u);
    FfpKey lit;
    lit.lighting = 1;
    lit.hasNormal = 1;
    lit.lightCount = 2;
    lit.lightKinds[0] = LightKind::Directional;
    lit.lightKinds[1] = LightKind::Point;
    r = backend::cpu::buildVertexRoutine(lit);
    EXPECT_EQ(r.lightCount, 2u);
    EXPECT_NE(r.lights[0], r.lights[1]); // made for their types
    EXPECT_TRUE(r.lit);
    FfpKey spec = lit;
    spec.specular = 1;
    EXPECT_NE(backend::cpu::buildVertexRoutine(spec).lights[0], r.lights[0]);
}

// The lit fetch runs on SIMD lanes for whole groups and in scalar code for the rest of a
// batch; each instruction set has its own group size, so across them every vertex is
// computed both ways somewhere. All must give the same bits, and the vertex whose
// normal's square overflows (which the lanes leave to the scalar code) too.
namespace {

// A mesh of 1003 vertices (batches of 64, the last one 43: groups of 4, 8 and 16 leave
// different tails) along a spiral through `z`, each one's normal leaning `nz`.
std::vector<Vertex> spiralMesh(float z, float nz)
{
    std::vector<Vertex> vertices(1003);
    for (uint32_t i = 0; i < vertices.size(); ++i) {
        const float t = float(i) * 0.37f;
        vertices[i] = {std::sin(t) * 3, std::cos(t * 1.3f), t * 0.01f + z, std::cos(t), std::sin(t * 0.7f), nz, 0, 0};
    }
    return vertices;
}

// The vertices through the routine of `state` on every instruction set Highway built
// (SCALAR among them): per target, each vertex's clip position and colours.
std::vector<std::vector<float>> processOnEveryTarget(const DeviceState &state, const FvfLayout &layout,
                                                     const std::vector<Vertex> &vertices)
{
    FfpKey key;
    FfpConstants constants;
    reduceFfp(state, layout, key, constants);
    std::vector<std::vector<float>> results;
    const uint32_t count = uint32_t(vertices.size());
    for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        VertexProcessor p;
        std::vector<ClipVertex> out(count);
        p.run(key, constants, layout, VertexInput{reinterpret_cast<const uint8_t *>(vertices.data()), sizeof(Vertex), count},
              out.data());
        std::vector<float> flat;
        for (const ClipVertex &v : out) {
            flat.insert(flat.end(), {v.x, v.y, v.z, v.w});
            flat.insert(flat.end(), v.color, v.color + 8);
        }
        results.push_back(flat);
    }
    hwy::SetSupportedTargetsForTest(0);
    return results;
}

void expectSameOnEveryTarget(const std::vector<std::vector<float>> &results)
{
    ASSERT_GE(results.size(), 2u);
    for (size_t k = 1; k < results.size(); ++k)
        EXPECT_EQ(std::memcmp(results[k].data(), results[0].data(), results[0].size() * sizeof(float)), 0)
            << "target " << k;
}

} // namespace

TEST_F(Lighting, LightStagesOnLanesGiveTheScalarBits)
{
    // Every light type with specular, local and orthogonal viewer, a spot cone crossing the
    // mesh, a point light whose range cuts it, and a vertex at a light's position: the
    // light stages on each instruction set's lanes (SCALAR: the scalar stages) agree bit
    // for bit.
    D3DLIGHT9 &point = light(0, D3DLIGHT_POINT);
    point.Position = {0.5f, 0.5f, 1.0f};
    point.Diffuse = {1, 0.5f, 0.25f, 1};
    point.Specular = {0.5f, 1, 1, 1};
    point.Attenuation1 = 0.3f;
    point.Attenuation2 = 0.1f;
    point.Range = 2.5f;
    D3DLIGHT9 &spot = light(1, D3DLIGHT_SPOT);
    spot.Position = {-1, 2, -1};
    spot.Direction = {0.3f, -1, 0.4f};
    spot.Diffuse = spot.Specular = spot.Ambient = {0.7f, 0.6f, 0.5f, 1};
    spot.Theta = 0.3f;
    spot.Phi = 0.9f;
    spot.Falloff = 1.7f;
    D3DLIGHT9 &sun = light(2, D3DLIGHT_DIRECTIONAL);
    sun.Direction = {0.2f, -0.7f, 0.6f};
    sun.Diffuse = sun.Specular = {0.4f, 0.4f, 0.9f, 1};
    material(0.9f, 0.8f, 0.7f);
    state.material.Specular = {1, 1, 1, 1};
    state.material.Power = 12.5f;
    state.renderStates[D3DRS_SPECULARENABLE] = TRUE;
    state.view._43 = 3.0f;
    FvfLayout layout;
    ASSERT_TRUE(parseFvf(fvf, layout));
    std::vector<Vertex> vertices = spiralMesh(-2, -0.5f);
    vertices[300] = {0.5f, 0.5f, -2.0f, 0, 0, -1, 0, 0}; // at the point light (camera space z = 1)
    for (DWORD local : {TRUE, FALSE}) {
        state.renderStates[D3DRS_LOCALVIEWER] = local;
        const std::vector<std::vector<float>> results = processOnEveryTarget(state, layout, vertices);
        expectSameOnEveryTarget(results);
        int specular = 0;
        for (size_t i = 8; i < results[0].size(); i += 12) specular += results[0][i] > 0.05f;
        EXPECT_GT(specular, 50) << "local viewer " << local; // the highlights are there
    }
}

TEST_F(Lighting, FetchOnLanesGivesTheScalarBits)
{
    light(0, D3DLIGHT_DIRECTIONAL).Direction = {0.3f, -0.8f, 0.5f};
    state.lights[0].light.Diffuse = {1, 0.5f, 0.25f, 1};
    material(0.9f, 0.8f, 0.7f);
    state.renderStates[D3DRS_NORMALIZENORMALS] = TRUE;
    state.world[0]._41 = 0.25f;
    state.view._43 = 3.0f;
    FvfLayout layout;
    ASSERT_TRUE(parseFvf(fvf, layout));
    std::vector<Vertex> vertices = spiralMesh(0, 0.5f);
    vertices[200].nx = 3e30f; // its square overflows
    expectSameOnEveryTarget(processOnEveryTarget(state, layout, vertices));
}

TEST_F(Lighting, MaterialCombineOnLanesGivesTheScalarBits)
{
    // Every choice of the four colour sources (material, vertex diffuse, vertex specular),
    // with specular on and off, a material with a NaN, an infinity, a negative and a
    // large component, and sums above one: the combine on four lanes and the scalar
    // combine (the SCALAR target, and each batch's last vertices) agree bit for bit.
    D3DLIGHT9 &sun = light(0, D3DLIGHT_DIRECTIONAL);
    sun.Direction = {0.2f, -0.7f, 0.6f};
    sun.Diffuse = {3, 0.5f, 0.25f, 1};
    sun.Ambient = {0.2f, 0.1f, 0.3f, 1};
    sun.Specular = {1, 2, 0.5f, 1};
    state.material.Diffuse = {0.9f, std::nanf(""), 0.7f, 0.8f};
    state.material.Ambient = {-0.5f, 0.4f, 7, 1};
    state.material.Specular = {1, HUGE_VALF, 0.25f, 1};
    state.material.Emissive = {0.1f, 0.2f, 0.3f, 0};
    state.material.Power = 8;
    state.renderStates[D3DRS_AMBIENT] = 0xFF404040;
    state.renderStates[D3DRS_COLORVERTEX] = TRUE;
    state.view._43 = 3.0f;
    FvfLayout layout;
    ASSERT_TRUE(parseFvf(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR, layout));
    std::vector<Vertex> vertices = spiralMesh(-2, -0.5f);
    for (size_t i = 0; i < vertices.size(); ++i) {
        vertices[i].diffuse = 0x80000000u | uint32_t(i * 2654435761u & 0xFFFFFFu);
        vertices[i].specular = uint32_t(i * 40503u) * 0x01010101u;
    }
    const D3DRENDERSTATETYPE sources[4] = {D3DRS_DIFFUSEMATERIALSOURCE, D3DRS_AMBIENTMATERIALSOURCE,
                                           D3DRS_SPECULARMATERIALSOURCE, D3DRS_EMISSIVEMATERIALSOURCE};
    int lit = 0;
    for (int choice = 0; choice < 81; ++choice) {
        for (int s = 0, c = choice; s < 4; ++s, c /= 3) state.renderStates[sources[s]] = DWORD(c % 3); // D3DMCS_*
        for (DWORD specular : {FALSE, TRUE}) {
            state.renderStates[D3DRS_SPECULARENABLE] = specular;
            const std::vector<std::vector<float>> results = processOnEveryTarget(state, layout, vertices);
            expectSameOnEveryTarget(results);
            for (size_t i = 0; i < results[0].size(); i += 12) lit += results[0][i + 4] > 0.05f;
        }
    }
    EXPECT_GT(lit, 10000); // the colours are there
}
