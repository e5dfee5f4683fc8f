#include "backends/cpu/vertex_processor.h"
#include "backends/cpu/vertex_lanes.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace d3d9emu::backend::cpu {

namespace {

inline float loadFloat(const uint8_t *p)
{
    float f;
    std::memcpy(&f, p, sizeof f);
    return f;
}

inline uint32_t loadU32(const uint8_t *p)
{
    uint32_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// D3DCOLOR (ARGB in a DWORD) to RGBA floats in [0, 1].
inline void unpackColor(uint32_t c, float &r, float &g, float &b, float &a)
{
    constexpr float k = 1.0f / 255.0f;
    r = float((c >> 16) & 0xff) * k;
    g = float((c >> 8) & 0xff) * k;
    b = float(c & 0xff) * k;
    a = float(c >> 24) * k;
}

// Clamps to [0, 1]; NaN becomes 0, so a NaN input never reaches the target as garbage.
inline float saturate(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// --- Fetch stages -----------------------------------------------------------------------

// Position to clip space; with Lit also to camera space, with the normal and colours
// loaded into the batch for the lighting stages.
template <bool Lit, bool HasNormal, bool Normalize, bool HasDiffuse, bool HasSpecular>
void fetchTransformed3D(const FfpConstants &c, const FvfLayout &layout, const VertexInput &in, uint32_t first,
                        VertexBatch &b, ClipVertex *out)
{
    const float(*m)[4] = c.worldViewProj;
    const float(*wv)[4] = c.worldView;
    const float(*nm)[3] = c.normalMatrix;
    const bool hasW = layout.positionFloats == 4;
    // Lit XYZ vertices: positions and normals of whole groups on SIMD lanes, the same bits.
    const unsigned onLanes = Lit && !hasW ? fetchLitLanes(c, layout, in, first, b, out, HasNormal, Normalize) : 0;
    for (unsigned i = onLanes; i < b.count; ++i) {
        const uint8_t *v = in.base + size_t(first + i) * in.stride;
        const float x = loadFloat(v), y = loadFloat(v + 4), z = loadFloat(v + 8);
        const float w = hasW ? loadFloat(v + 12) : 1.0f;
        ClipVertex &o = out[i];
        o.x = x * m[0][0] + y * m[1][0] + z * m[2][0] + w * m[3][0];
        o.y = x * m[0][1] + y * m[1][1] + z * m[2][1] + w * m[3][1];
        o.z = x * m[0][2] + y * m[1][2] + z * m[2][2] + w * m[3][2];
        o.w = x * m[0][3] + y * m[1][3] + z * m[2][3] + w * m[3][3];
        if (Lit) {
            float cx = x * wv[0][0] + y * wv[1][0] + z * wv[2][0] + w * wv[3][0];
            float cy = x * wv[0][1] + y * wv[1][1] + z * wv[2][1] + w * wv[3][1];
            float cz = x * wv[0][2] + y * wv[1][2] + z * wv[2][2] + w * wv[3][2];
            if (hasW) {
                const float cw = x * wv[0][3] + y * wv[1][3] + z * wv[2][3] + w * wv[3][3];
                if (cw != 0.0f) { cx /= cw; cy /= cw; cz /= cw; }
            }
            b.px[i] = cx;
            b.py[i] = cy;
            b.pz[i] = cz;
            if (HasNormal) {
                const uint8_t *n = v + layout.normal;
                const float nx = loadFloat(n), ny = loadFloat(n + 4), nz = loadFloat(n + 8);
                float tx = nx * nm[0][0] + ny * nm[1][0] + nz * nm[2][0];
                float ty = nx * nm[0][1] + ny * nm[1][1] + nz * nm[2][1];
                float tz = nx * nm[0][2] + ny * nm[1][2] + nz * nm[2][2];
                if (Normalize) {
                    float len2 = tx * tx + ty * ty + tz * tz;
                    if (len2 > FLT_MAX) { // a normal so long its square overflows: scale it down first
                        const float big = std::max({std::fabs(tx), std::fabs(ty), std::fabs(tz)});
                        tx /= big; ty /= big; tz /= big;
                        len2 = tx * tx + ty * ty + tz * tz;
                    }
                    const float inv = len2 > 0.0f ? 1.0f / std::sqrt(len2) : 0.0f;
                    tx *= inv; ty *= inv; tz *= inv;
                }
                b.nx[i] = tx;
                b.ny[i] = ty;
                b.nz[i] = tz;
            }
        }
    }
    for (unsigned i = 0; i < b.count; ++i) {
        const uint8_t *v = in.base + size_t(first + i) * in.stride;
        // Colours: the vertex's own, or D3D9's defaults (opaque white diffuse, zero specular).
        float dr = 1, dg = 1, db = 1, da = 1, sr = 0, sg = 0, sb = 0, sa = 0;
        if (HasDiffuse) unpackColor(loadU32(v + layout.diffuse), dr, dg, db, da);
        if (HasSpecular) unpackColor(loadU32(v + layout.specular), sr, sg, sb, sa);
        if (Lit) {
            b.diffuse[0][i] = dr; b.diffuse[1][i] = dg; b.diffuse[2][i] = db; b.diffuse[3][i] = da;
            b.specular[0][i] = sr; b.specular[1][i] = sg; b.specular[2][i] = sb; b.specular[3][i] = sa;
        } else {
            ClipVertex &o = out[i];
            o.color[0] = dr; o.color[1] = dg; o.color[2] = db; o.color[3] = da;
            o.color[4] = sr; o.color[5] = sg; o.color[6] = sb; o.color[7] = sa;
        }
    }
}

// XYZRHW: already in screen space; no transform, no lighting.
void fetchPretransformed(const FfpConstants &, const FvfLayout &layout, const VertexInput &in, uint32_t first,
                         VertexBatch &b, ClipVertex *out)
{
    for (unsigned i = 0; i < b.count; ++i) {
        const uint8_t *v = in.base + size_t(first + i) * in.stride;
        ClipVertex &o = out[i];
        o.x = loadFloat(v);
        o.y = loadFloat(v + 4);
        o.z = loadFloat(v + 8);
        o.w = loadFloat(v + 12); // 1/w
        float dr = 1, dg = 1, db = 1, da = 1, sr = 0, sg = 0, sb = 0, sa = 0;
        if (layout.diffuse >= 0) unpackColor(loadU32(v + layout.diffuse), dr, dg, db, da);
        if (layout.specular >= 0) unpackColor(loadU32(v + layout.specular), sr, sg, sb, sa);
        o.color[0] = dr; o.color[1] = dg; o.color[2] = db; o.color[3] = da;
        o.color[4] = sr; o.color[5] = sg; o.color[6] = sb; o.color[7] = sa;
    }
}

// --- Lighting stages: one per active light, made for its type --------------------------

// The scalar stage, from vertex `first` of the batch on: the lanes' reference (they are
// tested to give its bits) and their remainder.
template <LightKind Kind, bool HasNormal, bool Specular, bool LocalViewer>
void accumulateLightFrom(const LightConstants &l, float power, VertexBatch &b, unsigned first)
{
    for (unsigned i = first; i < b.count; ++i) {
        float lx, ly, lz, atten = 1.0f;
        if (Kind == LightKind::Directional) {
            lx = -l.direction[0];
            ly = -l.direction[1];
            lz = -l.direction[2];
        } else {
            const float dx = l.position[0] - b.px[i];
            const float dy = l.position[1] - b.py[i];
            const float dz = l.position[2] - b.pz[i];
            const float d2 = dx * dx + dy * dy + dz * dz;
            const float d = std::sqrt(d2);
            const float inv = d > 0.0f ? 1.0f / d : 0.0f;
            lx = dx * inv;
            ly = dy * inv;
            lz = dz * inv;
            // All-zero coefficients divide by zero: clamped to FLT_MAX (as DXVK) rather than
            // +inf, so that a zero light colour times the attenuation stays zero, not NaN.
            atten = 1.0f / (l.attenuation[0] + l.attenuation[1] * d + l.attenuation[2] * d2);
            atten = std::min(atten, FLT_MAX);
            if (!(d <= l.range)) atten = 0.0f;
            if (Kind == LightKind::Spot) {
                const float rho = -(lx * l.direction[0] + ly * l.direction[1] + lz * l.direction[2]);
                float spot;
                if (rho > l.cosHalfTheta) spot = 1.0f;
                else if (rho <= l.cosHalfPhi) spot = 0.0f;
                else spot = std::pow((rho - l.cosHalfPhi) / (l.cosHalfTheta - l.cosHalfPhi), l.falloff);
                atten *= spot;
            }
        }
        b.ambientSum[0][i] += atten * l.ambient.r;
        b.ambientSum[1][i] += atten * l.ambient.g;
        b.ambientSum[2][i] += atten * l.ambient.b;
        if (!HasNormal) continue; // no normal: lit as if N.L = 0, so ambient only
        const float ndotl = b.nx[i] * lx + b.ny[i] * ly + b.nz[i] * lz;
        if (!(ndotl > 0.0f)) continue;
        const float d = ndotl * atten;
        b.diffuseSum[0][i] += d * l.diffuse.r;
        b.diffuseSum[1][i] += d * l.diffuse.g;
        b.diffuseSum[2][i] += d * l.diffuse.b;
        if (Specular) {
            float vx = 0.0f, vy = 0.0f, vz = -1.0f; // orthogonal viewer: towards -z in camera space
            if (LocalViewer) {
                const float len2 = b.px[i] * b.px[i] + b.py[i] * b.py[i] + b.pz[i] * b.pz[i];
                const float inv = len2 > 0.0f ? 1.0f / std::sqrt(len2) : 0.0f;
                vx = -b.px[i] * inv;
                vy = -b.py[i] * inv;
                vz = -b.pz[i] * inv;
            }
            float hx = lx + vx, hy = ly + vy, hz = lz + vz;
            const float h2 = hx * hx + hy * hy + hz * hz;
            // Light and viewer (nearly) opposite: the half vector has no direction, so no
            // specular, rather than a highlight picked by rounding.
            if (!(h2 >= 1e-6f)) continue;
            const float invH = 1.0f / std::sqrt(h2);
            const float ndoth = (b.nx[i] * hx + b.ny[i] * hy + b.nz[i] * hz) * invH;
            if (!(ndoth > 0.0f)) continue;
            const float s = std::pow(ndoth, power) * atten;
            b.specularSum[0][i] += s * l.specular.r;
            b.specularSum[1][i] += s * l.specular.g;
            b.specularSum[2][i] += s * l.specular.b;
            b.specularSum[3][i] += s * l.specular.a;
        }
    }
}

template <LightKind Kind, bool HasNormal, bool Specular, bool LocalViewer>
void accumulateLight(const LightConstants &l, float power, VertexBatch &b)
{
    const unsigned done = lightLanes(Kind, HasNormal, Specular, LocalViewer, l, power, b);
    accumulateLightFrom<Kind, HasNormal, Specular, LocalViewer>(l, power, b, done);
}

template <LightKind Kind, bool HasNormal, bool Specular>
LightStage pickLightStage(bool localViewer)
{
    return localViewer ? &accumulateLight<Kind, HasNormal, Specular, true>
                       : &accumulateLight<Kind, HasNormal, Specular, false>;
}

template <LightKind Kind>
LightStage pickLightStage(bool hasNormal, bool specular, bool localViewer)
{
    if (!hasNormal) return &accumulateLight<Kind, false, false, false>;
    return specular ? pickLightStage<Kind, true, true>(localViewer) : pickLightStage<Kind, true, false>(localViewer);
}

LightStage lightStageFor(LightKind kind, bool hasNormal, bool specular, bool localViewer)
{
    switch (kind) {
    case LightKind::Point: return pickLightStage<LightKind::Point>(hasNormal, specular, localViewer);
    case LightKind::Spot: return pickLightStage<LightKind::Spot>(hasNormal, specular, localViewer);
    default: return pickLightStage<LightKind::Directional>(hasNormal, specular, localViewer);
    }
}

// --- Material combine --------------------------------------------------------------------

// One colour source of the lighting equation: a material constant (step 0) or a vertex
// colour array (step 1), chosen once per batch.
struct SourceRef {
    const float *channel[4];
    unsigned step;
};

SourceRef source(ColorSource from, const Color4 &material, const VertexBatch &b)
{
    if (from == ColorSource::VertexDiffuse) return SourceRef{{b.diffuse[0], b.diffuse[1], b.diffuse[2], b.diffuse[3]}, 1};
    if (from == ColorSource::VertexSpecular)
        return SourceRef{{b.specular[0], b.specular[1], b.specular[2], b.specular[3]}, 1};
    return SourceRef{{&material.r, &material.g, &material.b, &material.a}, 0};
}

// The material combine of the batch's vertices from `first` on: those the lanes left
// (finishLitLanes, whose arithmetic is this in this order), or all on the SCALAR target.
void finishLit(const VertexRoutine &r, const FfpConstants &c, const VertexBatch &b, ClipVertex *out, unsigned first)
{
    const SourceRef cd = source(r.sources[0], c.materialDiffuse, b);
    const SourceRef ca = source(r.sources[1], c.materialAmbient, b);
    const SourceRef cs = source(r.sources[2], c.materialSpecular, b);
    const SourceRef ce = source(r.sources[3], c.materialEmissive, b);
    const float ga[3] = {c.globalAmbient.r, c.globalAmbient.g, c.globalAmbient.b};
    for (unsigned i = first; i < b.count; ++i) {
        ClipVertex &o = out[i];
        for (int ch = 0; ch < 3; ++ch) {
            const float v = ce.channel[ch][i * ce.step] + ca.channel[ch][i * ca.step] * (ga[ch] + b.ambientSum[ch][i]) +
                            cd.channel[ch][i * cd.step] * b.diffuseSum[ch][i];
            o.color[ch] = saturate(v);
        }
        o.color[3] = saturate(cd.channel[3][i * cd.step]);
        for (int ch = 0; ch < 4; ++ch)
            o.color[4 + ch] = r.specular ? saturate(cs.channel[ch][i * cs.step] * b.specularSum[ch][i]) : 0.0f;
    }
}

template <bool Lit, bool HasNormal, bool Normalize>
FetchStage pickFetch(bool hasDiffuse, bool hasSpecular)
{
    if (hasDiffuse)
        return hasSpecular ? &fetchTransformed3D<Lit, HasNormal, Normalize, true, true>
                           : &fetchTransformed3D<Lit, HasNormal, Normalize, true, false>;
    return hasSpecular ? &fetchTransformed3D<Lit, HasNormal, Normalize, false, true>
                       : &fetchTransformed3D<Lit, HasNormal, Normalize, false, false>;
}

FetchStage fetchStageFor(const FfpKey &key)
{
    const bool d = key.hasDiffuse, s = key.hasSpecular;
    if (key.transformed) return &fetchPretransformed;
    if (!key.lighting) return pickFetch<false, false, false>(d, s);
    if (!key.hasNormal) return pickFetch<true, false, false>(d, s);
    return key.normalize ? pickFetch<true, true, true>(d, s) : pickFetch<true, true, false>(d, s);
}

// --- Texture coordinates: for each sampled stage, from the vertex or generated ------------

// The camera-space position of an XYZ vertex (its w is 1), as texgen and vertex fog read it.
inline void cameraPosition(const FfpConstants &c, const uint8_t *v, float &px, float &py, float &pz)
{
    const float(*wv)[4] = c.worldView;
    const float x = loadFloat(v), y = loadFloat(v + 4), z = loadFloat(v + 8);
    px = x * wv[0][0] + y * wv[1][0] + z * wv[2][0] + wv[3][0];
    py = x * wv[0][1] + y * wv[1][1] + z * wv[2][1] + wv[3][1];
    pz = x * wv[0][2] + y * wv[1][2] + z * wv[2][2] + wv[3][2];
}

// The stage's four coordinates before its transform: a set read from the vertex (the
// first missing coordinate 1, the others 0, as D3D9 pads them), or camera-space values.
void stageCoordinates(const StageKey &st, const FfpKey &key, const FfpConstants &c, const FvfLayout &layout,
                      const VertexInput &in, uint32_t first, unsigned count, unsigned stage, ClipVertex *out)
{
    const float(*nm)[3] = c.normalMatrix;
    for (unsigned i = 0; i < count; ++i) {
        const uint8_t *v = in.base + size_t(first + i) * in.stride;
        float t[4] = {0, 0, 0, 0};
        if (st.texGen == 0) {
            if (st.coordSize == 0) {
                t[0] = t[1] = 0.0f;
            } else {
                const uint8_t *p = v + layout.texCoord[st.coordSet];
                for (unsigned k = 0; k < st.coordSize; ++k) t[k] = loadFloat(p + 4 * k);
                if (st.coordSize < 4) t[st.coordSize] = 1.0f;
            }
        } else {
            float px, py, pz;
            cameraPosition(c, v, px, py, pz);
            float nx = 0, ny = 0, nz = 0;
            if (layout.normal >= 0) {
                const uint8_t *n = v + layout.normal;
                const float ax = loadFloat(n), ay = loadFloat(n + 4), az = loadFloat(n + 8);
                nx = ax * nm[0][0] + ay * nm[1][0] + az * nm[2][0];
                ny = ax * nm[0][1] + ay * nm[1][1] + az * nm[2][1];
                nz = ax * nm[0][2] + ay * nm[1][2] + az * nm[2][2];
                if (key.normalize) {
                    const float len2 = nx * nx + ny * ny + nz * nz;
                    const float inv = len2 > 0.0f ? 1.0f / std::sqrt(len2) : 0.0f;
                    nx *= inv, ny *= inv, nz *= inv;
                }
            }
            if (st.texGen == 1) { // D3DTSS_TCI_CAMERASPACENORMAL
                t[0] = nx, t[1] = ny, t[2] = nz, t[3] = 1.0f;
            } else if (st.texGen == 2) { // CAMERASPACEPOSITION
                t[0] = px, t[1] = py, t[2] = pz, t[3] = 1.0f;
            } else {
                // The eye's direction to the vertex: from the camera (local viewer) or along +z.
                float ex = 0, ey = 0, ez = 1;
                if (key.localViewer) {
                    const float len2 = px * px + py * py + pz * pz;
                    const float inv = len2 > 0.0f ? 1.0f / std::sqrt(len2) : 0.0f;
                    ex = px * inv, ey = py * inv, ez = pz * inv;
                }
                const float d = 2.0f * (ex * nx + ey * ny + ez * nz);
                const float rx = ex - d * nx, ry = ey - d * ny, rz = ez - d * nz; // reflected
                if (st.texGen == 3) { // CAMERASPACEREFLECTIONVECTOR
                    t[0] = rx, t[1] = ry, t[2] = rz, t[3] = 1.0f;
                } else { // SPHEREMAP, as OpenGL's sphere map of the same vector (z towards the eye)
                    const float m = 2.0f * std::sqrt(rx * rx + ry * ry + (1.0f - rz) * (1.0f - rz));
                    const float inv = m > 0.0f ? 1.0f / m : 0.0f;
                    t[0] = rx * inv + 0.5f, t[1] = ry * inv + 0.5f, t[2] = 0.0f, t[3] = 1.0f;
                }
            }
        }
        float *o = out[i].tex[stage];
        if (st.transformCount) {
            // COUNTn: the output's components from n on are 0 (a volume under COUNT2 samples w = 0).
            const float(*m)[4] = c.textureMatrix[stage];
            for (int k = 0; k < 4; ++k)
                o[k] = k < st.transformCount ? t[0] * m[0][k] + t[1] * m[1][k] + t[2] * m[2][k] + t[3] * m[3][k] : 0.0f;
        } else {
            std::copy(t, t + 4, o);
        }
    }
}

// Vertex fog: the factor from the camera-space depth (or distance) into the specular alpha.
void fogStage(const FfpKey &key, const FfpConstants &c, const VertexInput &in, uint32_t first, unsigned count,
              ClipVertex *out)
{
    for (unsigned i = 0; i < count; ++i) {
        float px, py, pz;
        cameraPosition(c, in.base + size_t(first + i) * in.stride, px, py, pz);
        // The depth's absolute value, as Windows takes it (Wine's test_negative_fixedfunction_fog).
        const float d = key.rangeFog ? std::sqrt(px * px + py * py + pz * pz) : std::fabs(pz);
        out[i].color[7] = fogFactor(key.vertexFog, d, c);
    }
}

void texCoordStage(const FfpKey &key, const FfpConstants &c, const FvfLayout &layout, const VertexInput &in,
                   uint32_t first, unsigned count, ClipVertex *out)
{
    for (unsigned s = 0; s < key.stageCount; ++s)
        if (key.stages[s].sampled) stageCoordinates(key.stages[s], key, c, layout, in, first, count, s, out);
}

} // namespace

VertexRoutine buildVertexRoutine(const FfpKey &key)
{
    VertexRoutine r;
    r.fetch = fetchStageFor(key);
    if (!key.lighting) return r;
    r.lightCount = key.lightCount;
    for (unsigned i = 0; i < key.lightCount; ++i)
        r.lights[i] = lightStageFor(key.lightKinds[i], key.hasNormal, key.specular, key.localViewer);
    r.lit = true;
    r.sources[0] = key.diffuseSource, r.sources[1] = key.ambientSource;
    r.sources[2] = key.specularSource, r.sources[3] = key.emissiveSource;
    r.specular = key.specular != 0;
    return r;
}

const VertexRoutine &VertexProcessor::routineFor(const FfpKey &key)
{
    if (last_ && key == lastKey_) {
        ++hits_;
        return *last_;
    }
    auto it = routines_.find(key);
    if (it != routines_.end()) ++hits_;
    else it = routines_.emplace(key, buildVertexRoutine(key)).first;
    last_ = &it->second;
    lastKey_ = key;
    return *last_;
}

void lightBatch(const VertexRoutine &r, const FfpConstants &constants, VertexBatch &batch, ClipVertex *out)
{
    const size_t n = batch.count * sizeof(float);
    for (int ch = 0; ch < 3; ++ch) {
        std::memset(batch.ambientSum[ch], 0, n);
        std::memset(batch.diffuseSum[ch], 0, n);
    }
    for (int ch = 0; ch < 4; ++ch) std::memset(batch.specularSum[ch], 0, n);
    for (unsigned l = 0; l < r.lightCount; ++l) r.lights[l](constants.lights[l], constants.materialPower, batch);
    finishLit(r, constants, batch, out, finishLitLanes(r, constants, batch, out));
}

namespace {

// Vertices [begin, end) through the routine, in batches.
void runRange(const VertexRoutine &r, const FfpKey &key, const FfpConstants &constants, const FvfLayout &layout,
              const VertexInput &input, ClipVertex *out, bool keepSurface, uint32_t begin, uint32_t end)
{
    VertexBatch batch;
    for (uint32_t first = begin; first < end; first += kVertexBatch) {
        batch.count = std::min<uint32_t>(kVertexBatch, end - first);
        r.fetch(constants, layout, input, first, batch, out + first);
        if (key.stageCount) texCoordStage(key, constants, layout, input, first, batch.count, out + first);
        if (r.lit) lightBatch(r, constants, batch, out + first);
        if (key.vertexFog) fogStage(key, constants, input, first, batch.count, out + first);
        if (!r.lit) continue;
        if (!keepSurface || key.stageCount) continue; // the surface shares the texture coordinates' floats
        for (unsigned i = 0; i < batch.count; ++i) {
            float *s = out[first + i].surface;
            const float in[kSurfaceFloats] = {batch.px[i], batch.py[i], batch.pz[i], batch.nx[i], batch.ny[i],
                                              batch.nz[i], batch.diffuse[0][i], batch.diffuse[1][i],
                                              batch.diffuse[2][i], batch.diffuse[3][i], batch.specular[0][i],
                                              batch.specular[1][i], batch.specular[2][i], batch.specular[3][i]};
            std::copy(in, in + kSurfaceFloats, s);
        }
    }
}

// Below this many vertices a draw is not worth waking the workers for.
constexpr uint32_t kParallelVertices = 4096;

} // namespace

const VertexRoutine &VertexProcessor::run(const FfpKey &key, const FfpConstants &constants, const FvfLayout &layout,
                                          const VertexInput &input, ClipVertex *out, bool keepSurface,
                                          ThreadPool *pool)
{
    const VertexRoutine &r = routineFor(key);
    auto range = [&](uint32_t begin, uint32_t end) {
        runRange(r, key, constants, layout, input, out, keepSurface, begin, end);
    };
    if (pool) pool->forRanges(input.count, kParallelVertices, kVertexBatch, range); // whole batches per range
    else range(0, input.count);
    return r;
}

} // namespace d3d9emu::backend::cpu
