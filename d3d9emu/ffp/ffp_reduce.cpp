#include "ffp/ffp_key.h"
#include "api/texture_images.h"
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

float floatState(DWORD bits)
{
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

bool isBump(DWORD op) { return op == D3DTOP_BUMPENVMAP || op == D3DTOP_BUMPENVMAPLUMINANCE; }

// Which of ARG1, ARG2, ARG0 an operation reads (the bump-mapping ones read their texture only).
unsigned argsRead(DWORD op)
{
    switch (op) {
    case D3DTOP_BUMPENVMAP: case D3DTOP_BUMPENVMAPLUMINANCE: return 0;
    case D3DTOP_SELECTARG1: return 1;
    case D3DTOP_SELECTARG2: return 2;
    case D3DTOP_MULTIPLYADD: case D3DTOP_LERP: return 7;
    default: return 3;
    }
}

// The operation's arguments, or its blend factor (BLENDTEXTUREALPHA(PM): the texture's alpha).
bool readsTexture(DWORD op, const uint8_t args[3])
{
    if (op == D3DTOP_BLENDTEXTUREALPHA || op == D3DTOP_BLENDTEXTUREALPHAPM) return true;
    const unsigned used = argsRead(op);
    for (int i = 0; i < 3; ++i)
        if ((used >> i & 1) && (args[i] & D3DTA_SELECTMASK) == D3DTA_TEXTURE) return true;
    return false;
}

// D3D9 ops this build runs; the rest (PREMODULATE) pass CURRENT on.
bool knownOp(DWORD op) { return op >= D3DTOP_SELECTARG1 && op <= D3DTOP_LERP && op != D3DTOP_PREMODULATE; }

// The stages before the first colour DISABLE, each reduced to what it reads. A stage
// reading TEXTURE with no texture bound selects CURRENT instead (as wined3d does, after
// what D3D9 drivers do). When every stage only passes CURRENT on, the key has none.
void reduceStages(const DeviceState &state, const FvfLayout &layout, FfpKey &key, FfpConstants &c)
{
    const DWORD *rs = state.renderStates.data();
    c.textureFactor = colorFromD3DColor(rs[D3DRS_TEXTUREFACTOR]);
    unsigned i = 0; // the stage, and at the end their number
    bool any = false;
    for (; i < kMaxTextureStages; ++i) {
        const auto &ts = state.textureStageStates[i];
        if (ts[D3DTSS_COLOROP] == D3DTOP_DISABLE || ts[D3DTSS_COLOROP] > D3DTOP_LERP) break;
        StageKey st{};
        DWORD colorOp = ts[D3DTSS_COLOROP], alphaOp = ts[D3DTSS_ALPHAOP];
        if (alphaOp == D3DTOP_DISABLE || alphaOp > D3DTOP_LERP) alphaOp = D3DTOP_SELECTARG1; // alpha passes on
        uint8_t colorArgs[3] = {uint8_t(ts[D3DTSS_COLORARG1]), uint8_t(ts[D3DTSS_COLORARG2]), uint8_t(ts[D3DTSS_COLORARG0])};
        uint8_t alphaArgs[3] = {uint8_t(ts[D3DTSS_ALPHAARG1]), uint8_t(ts[D3DTSS_ALPHAARG2]), uint8_t(ts[D3DTSS_ALPHAARG0])};
        if (alphaOp != ts[D3DTSS_ALPHAOP]) alphaArgs[0] = D3DTA_CURRENT;
        const bool bound = state.textures[i] != nullptr;
        auto settle = [&](DWORD &op, uint8_t args[3], bool alpha) {
            // Bump mapping is a colour operation on a stage with a texture.
            const bool badBump = isBump(op) && (alpha || !bound);
            if (!knownOp(op) || badBump || (!bound && readsTexture(op, args))) {
                op = D3DTOP_SELECTARG1;
                args[0] = D3DTA_CURRENT;
            }
            const unsigned used = argsRead(op);
            for (int a = 0; a < 3; ++a)
                if (!(used >> a & 1)) args[a] = 0;
        };
        settle(colorOp, colorArgs, false);
        settle(alphaOp, alphaArgs, true);
        st.colorOp = uint8_t(colorOp);
        st.alphaOp = uint8_t(alphaOp);
        std::memcpy(st.colorArg, colorArgs, 3);
        std::memcpy(st.alphaArg, alphaArgs, 3);
        st.resultTemp = ts[D3DTSS_RESULTARG] == D3DTA_TEMP;
        const bool passes = colorOp == D3DTOP_SELECTARG1 && colorArgs[0] == D3DTA_CURRENT &&
                            alphaOp == D3DTOP_SELECTARG1 && alphaArgs[0] == D3DTA_CURRENT;
        any |= !passes || st.resultTemp;
        st.sampled = readsTexture(colorOp, colorArgs) || readsTexture(alphaOp, alphaArgs) || isBump(colorOp);
        if (isBump(colorOp)) { // the matrix (and luminance) that move the next stage's coordinates
            const DWORD m[4] = {ts[D3DTSS_BUMPENVMAT00], ts[D3DTSS_BUMPENVMAT01], ts[D3DTSS_BUMPENVMAT10],
                                ts[D3DTSS_BUMPENVMAT11]};
            for (int k = 0; k < 4; ++k) c.bumpMatrix[i][k] = floatState(m[k]);
            c.bumpLuminance[i][0] = floatState(ts[D3DTSS_BUMPENVLSCALE]);
            c.bumpLuminance[i][1] = floatState(ts[D3DTSS_BUMPENVLOFFSET]);
        }
        if (st.sampled) {
            const DWORD tci = ts[D3DTSS_TEXCOORDINDEX];
            st.texGen = uint8_t(tci >> 16 <= 4 ? tci >> 16 : 0);
            st.coordSet = uint8_t(tci & 7);
            st.coordSize = st.coordSet < layout.texCoordCount ? layout.texCoordSize[st.coordSet] : 0;
            const DWORD flags = ts[D3DTSS_TEXTURETRANSFORMFLAGS];
            DWORD count = flags & 0xFF;
            // PROJECTED without a count of 1 to 4 counts the vertex's own coordinates, as on
            // Windows (texture_transform_flags_test: 0xffffffff and PROJECTED alone).
            if ((flags & D3DTTFF_PROJECTED) && (count < 1 || count > 4) && st.texGen == 0) count = st.coordSize;
            // XYZRHW vertices have no transform or texgen: their coordinates are used as they are.
            if (layout.transformed) st.texGen = 0;
            // COUNT1 alone is no transform, as on Windows (Nvidia's drivers; Wine's visual.c
            // texture_transform_flags_test).
            st.transformCount = uint8_t(!layout.transformed && count >= 1 && count <= 4 && flags != D3DTTFF_COUNT1 ? count : 0);
            st.projected = (flags & D3DTTFF_PROJECTED) != 0;
            st.textureKind = uint8_t(state.textures[i]->kind());
            std::memcpy(c.textureMatrix[i], &state.textureTransform[i]._11, sizeof c.textureMatrix[i]);
        }
        c.stageConstant[i] = colorFromD3DColor(ts[D3DTSS_CONSTANT]);
        key.stages[i] = st;
    }
    if (!any) {
        std::memset(key.stages, 0, sizeof key.stages);
        i = 0;
    }
    key.stageCount = uint8_t(i);
}


// Fog as D3DRS_FOG* ask for it: per pixel when a table mode is set (from w when the
// projection is a perspective one: its fourth column is not (0, 0, 0, 1)), else per vertex.
void reduceFog(const DeviceState &state, const FvfLayout &layout, FfpKey &key, FfpConstants &c)
{
    const DWORD *rs = state.renderStates.data();
    if (!rs[D3DRS_FOGENABLE]) return;
    key.fog = 1;
    c.fogColor = colorFromD3DColor(rs[D3DRS_FOGCOLOR]);
    c.fogStart = floatState(rs[D3DRS_FOGSTART]);
    c.fogEnd = floatState(rs[D3DRS_FOGEND]);
    c.fogDensity = floatState(rs[D3DRS_FOGDENSITY]);
    const DWORD table = rs[D3DRS_FOGTABLEMODE], vertex = rs[D3DRS_FOGVERTEXMODE];
    if (table >= D3DFOG_EXP && table <= D3DFOG_LINEAR) {
        key.tableFog = uint8_t(table);
        const D3DMATRIX &p = state.projection;
        key.wFog = !(p._14 == 0.0f && p._24 == 0.0f && p._34 == 0.0f && p._44 == 1.0f);
    } else if (!layout.transformed && vertex >= D3DFOG_EXP && vertex <= D3DFOG_LINEAR) {
        key.vertexFog = uint8_t(vertex);
        key.rangeFog = rs[D3DRS_RANGEFOGENABLE] != 0;
    }
    // Neither: the factor is the vertex's specular alpha, as the application wrote it.
}

} // namespace

float fogFactor(uint8_t mode, float d, const FfpConstants &c)
{
    float f = 1.0f;
    if (mode == D3DFOG_LINEAR) {
        const float range = c.fogEnd - c.fogStart;
        f = range != 0.0f ? (c.fogEnd - d) / range : 0.0f; // start == end: all fog, as on Windows
    } else if (mode == D3DFOG_EXP) {
        f = std::exp(-c.fogDensity * d);
    } else if (mode == D3DFOG_EXP2) {
        const float x = c.fogDensity * d;
        f = std::exp(-x * x);
    }
    return f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f; // NaN -> 0: all fog
}

namespace {

// D3D9 gives fixed function's clip planes in world space: a vertex stays where
// dot(plane, (x, y, z, 1)) >= 0 of its world position. With clip = viewProj * world that is
// dot(inverse(viewProj)^T plane, clip): the planes go on in clip space, where the CPU
// clipper and Vulkan's clip distances work. A singular view * projection (no world space to
// go back to) clips nothing; so does a plane that is not finite there.
void reduceClipPlanes(const DeviceState &state, const FvfLayout &layout, const glm::mat4 &viewProj, FfpKey &key,
                      FfpConstants &c)
{
    // D3DRS_CLIPPING FALSE promises geometry inside the view: nothing is clipped (Wine, too).
    const DWORD enabled = state.renderStates[D3DRS_CLIPPLANEENABLE] & ((1u << kMaxClipPlanes) - 1);
    if (!enabled || layout.transformed || !state.renderStates[D3DRS_CLIPPING]) return;
    const glm::dmat4 vp(viewProj);
    const double det = glm::determinant(vp);
    if (!(det != 0.0 && std::isfinite(det))) return;
    const glm::dmat4 toClip = glm::transpose(glm::inverse(vp));
    for (unsigned i = 0; i < kMaxClipPlanes; ++i) {
        if (!(enabled & (1u << i))) continue;
        const std::array<float, 4> &p = state.clipPlanes[i];
        const glm::dvec4 q = toClip * glm::dvec4(p[0], p[1], p[2], p[3]);
        if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w))) continue;
        for (int k = 0; k < 4; ++k) c.clipPlanes[i][k] = float(q[k]);
        key.clipPlanes |= uint8_t(1u << i);
    }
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

void reduceFfp(const DeviceState &state, const FvfLayout &layout, FfpKey &key, FfpConstants &c, bool worldInVertices)
{
    const DWORD *rs = state.renderStates.data();
    key = FfpKey();
    key.transformed = layout.transformed;
    key.hasNormal = layout.normal >= 0;
    key.hasDiffuse = layout.diffuse >= 0;
    key.hasSpecular = layout.specular >= 0;
    key.specular = rs[D3DRS_SPECULARENABLE] != 0;
    key.lighting = !layout.transformed && layout.hasPosition && rs[D3DRS_LIGHTING] != 0;

    const glm::mat4 world = worldInVertices ? glm::mat4(1.0f) : toGlm(state.world[0]);
    const glm::mat4 view = toGlm(state.view);
    const glm::mat4 proj = toGlm(state.projection);
    const glm::mat4 worldView = view * world;
    store(worldView, c.worldView);
    store(proj * worldView, c.worldViewProj);
    reduceStages(state, layout, key, c);
    reduceFog(state, layout, key, c);
    key.alphaTest = rs[D3DRS_ALPHATESTENABLE] != 0 && rs[D3DRS_ALPHAFUNC] != D3DCMP_ALWAYS;
    reduceClipPlanes(state, layout, proj * view, key, c);

    // Normals go to camera space by the inverse transpose of world*view, the whole 4x4 of it
    // (its upper 3x3 is that of the 3x3 inverse when the matrix is affine; a non-affine one
    // can take a normal to zero, as Windows does). A singular world*view is used as its own
    // inverse, as Windows' drivers do (Wine's visual.c lighting_test): a flattening matrix
    // still lights. In GLM's column-vector terms: transpose(inverse(m)).
    const float det = glm::determinant(worldView);
    const bool invertible = det != 0.0f && std::isfinite(det);
    const glm::mat3 normal(glm::transpose(invertible ? glm::inverse(worldView) : worldView));
    // GLM's column-major memory of the column-vector matrix is the row-major memory of the
    // row-vector matrix, so it is stored as it is.
    std::memcpy(c.normalMatrix, glm::value_ptr(normal), sizeof(float) * 9);
    key.normalize = rs[D3DRS_NORMALIZENORMALS] != 0; // lighting and texgen read it
    if (!key.lighting) {
        bool normals = false; // texgen from normals needs the flag; else it is not part of the key
        for (unsigned i = 0; i < key.stageCount; ++i)
            normals |= key.stages[i].texGen == 1 || key.stages[i].texGen >= 3;
        if (!normals || !key.hasNormal) key.normalize = 0;
        key.localViewer = 0;
        for (unsigned i = 0; i < key.stageCount; ++i)
            if (key.stages[i].texGen >= 3) key.localViewer = rs[D3DRS_LOCALVIEWER] != 0;
        return;
    }

    key.localViewer = rs[D3DRS_LOCALVIEWER] != 0;
    const bool colorVertex = rs[D3DRS_COLORVERTEX] != 0;
    key.diffuseSource = resolveSource(rs[D3DRS_DIFFUSEMATERIALSOURCE], colorVertex, layout);
    key.ambientSource = resolveSource(rs[D3DRS_AMBIENTMATERIALSOURCE], colorVertex, layout);
    key.specularSource = resolveSource(rs[D3DRS_SPECULARMATERIALSOURCE], colorVertex, layout);
    key.emissiveSource = resolveSource(rs[D3DRS_EMISSIVEMATERIALSOURCE], colorVertex, layout);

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
