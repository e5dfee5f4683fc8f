#include "ffp/ffp_key.h"
#include "util/hash.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <functional>

namespace d3d9emu {

size_t FfpKey::hash() const { return size_t(fnv1a(this, sizeof *this)); }

namespace {

// D3D's row-major, row-vector matrix as GLM's column-major matrix holding the same memory:
// GLM's column i is D3D's row i, so GLM(A) * GLM(B) == GLM(B x A in D3D's order).
glm::mat4 toGlm(const D3DMATRIX &m) { return glm::make_mat4(&m._11); }

void store(const glm::mat4 &g, float out[4][4]) { std::memcpy(out, glm::value_ptr(g), sizeof(float) * 16); }

Color4 color(const D3DCOLORVALUE &c) { return Color4{c.r, c.g, c.b, c.a}; }

Color4 colorFromD3DColor(DWORD c)
{
    return Color4{((c >> 16) & 0xff) / 255.0f, ((c >> 8) & 0xff) / 255.0f, (c & 0xff) / 255.0f,
                  ((c >> 24) & 0xff) / 255.0f};
}

ColorSource resolveSource(DWORD renderState, bool colorVertex, const FvfLayout &layout)
{
    if (!colorVertex) return ColorSource::Material;
    if (renderState == D3DMCS_COLOR1 && layout.diffuse >= 0) return ColorSource::VertexDiffuse;
    if (renderState == D3DMCS_COLOR2 && layout.specular >= 0) return ColorSource::VertexSpecular;
    return ColorSource::Material;
}

} // namespace

unsigned activeLights(const DeviceState &state, const LightSlot *out[kMaxActiveLights])
{
    unsigned n = 0;
    for (const auto &entry : state.lights) {
        const D3DLIGHTTYPE type = entry.second.light.Type;
        if (!entry.second.enabled || type < D3DLIGHT_POINT || type > D3DLIGHT_DIRECTIONAL) continue;
        out[n++] = &entry.second;
        if (n == kMaxActiveLights) break;
    }
    return n;
}

void reduceFfp(const DeviceState &state, const FvfLayout &layout, FfpKey &key, FfpConstants &c)
{
    const DWORD *rs = state.renderStates.data();
    key = FfpKey();
    key.transformed = layout.transformed;
    key.hasNormal = layout.normal >= 0;
    key.hasDiffuse = layout.diffuse >= 0;
    key.hasSpecular = layout.specular >= 0;
    key.specular = rs[D3DRS_SPECULARENABLE] != 0;
    key.lighting = !layout.transformed && layout.hasPosition && rs[D3DRS_LIGHTING] != 0;

    const glm::mat4 world = toGlm(state.world[0]);
    const glm::mat4 view = toGlm(state.view);
    const glm::mat4 proj = toGlm(state.projection);
    const glm::mat4 worldView = view * world;
    store(worldView, c.worldView);
    store(proj * worldView, c.worldViewProj);

    if (!key.lighting) return;

    key.localViewer = rs[D3DRS_LOCALVIEWER] != 0;
    key.normalize = rs[D3DRS_NORMALIZENORMALS] != 0;
    const bool colorVertex = rs[D3DRS_COLORVERTEX] != 0;
    key.diffuseSource = resolveSource(rs[D3DRS_DIFFUSEMATERIALSOURCE], colorVertex, layout);
    key.ambientSource = resolveSource(rs[D3DRS_AMBIENTMATERIALSOURCE], colorVertex, layout);
    key.specularSource = resolveSource(rs[D3DRS_SPECULARMATERIALSOURCE], colorVertex, layout);
    key.emissiveSource = resolveSource(rs[D3DRS_EMISSIVEMATERIALSOURCE], colorVertex, layout);

    // Normals go to camera space by the inverse transpose of world*view; in GLM's
    // column-vector terms that is transpose(inverse(m3)).
    // A singular world*view (scale 0) has no inverse: its normals become zero, so such
    // vertices get no diffuse or specular light (documented in docs/architecture.md).
    const glm::mat3 m3(worldView);
    const float det = glm::determinant(m3);
    glm::mat3 normal(0.0f);
    if (det != 0.0f && std::isfinite(det)) normal = glm::transpose(glm::inverse(m3));
    // GLM's column-major memory of the column-vector matrix is the row-major memory of the
    // row-vector matrix, so it is stored as it is.
    std::memcpy(c.normalMatrix, glm::value_ptr(normal), sizeof(float) * 9);

    const LightSlot *lights[kMaxActiveLights];
    const unsigned count = activeLights(state, lights);
    key.lightCount = uint8_t(count);
    const glm::mat3 view3(view);
    for (unsigned i = 0; i < count; ++i) {
        const D3DLIGHT9 &l = lights[i]->light;
        LightConstants &lc = c.lights[i];
        key.lightKinds[i] = LightKind(l.Type);
        lc.diffuse = color(l.Diffuse);
        lc.specular = color(l.Specular);
        lc.ambient = color(l.Ambient);
        const glm::vec4 pos = view * glm::vec4(l.Position.x, l.Position.y, l.Position.z, 1.0f);
        lc.position[0] = pos.x;
        lc.position[1] = pos.y;
        lc.position[2] = pos.z;
        glm::vec3 dir = view3 * glm::vec3(l.Direction.x, l.Direction.y, l.Direction.z);
        const float len = glm::length(dir);
        dir = len > 0.0f ? dir / len : glm::vec3(0.0f);
        lc.direction[0] = dir.x;
        lc.direction[1] = dir.y;
        lc.direction[2] = dir.z;
        lc.range = l.Range;
        lc.falloff = l.Falloff;
        lc.attenuation[0] = l.Attenuation0;
        lc.attenuation[1] = l.Attenuation1;
        lc.attenuation[2] = l.Attenuation2;
        lc.cosHalfTheta = std::cos(l.Theta * 0.5f);
        lc.cosHalfPhi = std::cos(l.Phi * 0.5f);
    }
    c.materialDiffuse = color(state.material.Diffuse);
    c.materialAmbient = color(state.material.Ambient);
    c.materialSpecular = color(state.material.Specular);
    c.materialEmissive = color(state.material.Emissive);
    c.materialPower = state.material.Power;
    c.globalAmbient = colorFromD3DColor(rs[D3DRS_AMBIENT]);
}

} // namespace d3d9emu
