#include "backends/cpu/texture_stages.h"
#include "formats/texture_formats.h"

#include <algorithm>

namespace d3d9emu::backend::cpu {

namespace {

using Lanes = float[kPixelBatch];

struct Registers {
    float current[4][kPixelBatch];
    float temp[4][kPixelBatch];
    float texture[4][kPixelBatch];
    float constant[2][4][kPixelBatch]; // TFACTOR and the stage's CONSTANT, spread over the batch
    float scratch[3][4][kPixelBatch];  // arguments with modifiers
};

// The four channels an argument reads, modifiers applied into scratch when it has any.
void argument(uint8_t arg, unsigned n, PixelBatch &b, Registers &r, int slot, const float *out[4])
{
    float(*src)[kPixelBatch] = nullptr;
    switch (arg & D3DTA_SELECTMASK) {
    case D3DTA_DIFFUSE: src = b.diffuse; break;
    case D3DTA_CURRENT: src = r.current; break;
    case D3DTA_TEXTURE: src = r.texture; break;
    case D3DTA_TFACTOR: src = r.constant[0]; break;
    case D3DTA_SPECULAR: src = b.specular; break;
    case D3DTA_TEMP: src = r.temp; break;
    default: src = r.constant[1]; break; // D3DTA_CONSTANT
    }
    const bool replicate = arg & D3DTA_ALPHAREPLICATE, complement = arg & D3DTA_COMPLEMENT;
    if (!complement) {
        for (int ch = 0; ch < 4; ++ch) out[ch] = replicate ? src[3] : src[ch];
        return;
    }
    for (int ch = 0; ch < 4; ++ch) {
        const float *in = replicate ? src[3] : src[ch];
        float *o = r.scratch[slot][ch];
        for (unsigned i = 0; i < n; ++i) o[i] = 1.0f - in[i];
        out[ch] = o;
    }
}

inline float sat(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; } // NaN -> 0

// One operation over channels [first, last) of the batch. a1, a2, a0 are ARG1, ARG2, ARG0;
// the blend-alpha operations read `alpha`.
void operate(uint8_t op, int first, int last, unsigned n, const float *const a1[4], const float *const a2[4],
             const float *const a0[4], const float *alpha, float out[4][kPixelBatch])
{
    for (int ch = first; ch < last; ++ch) {
        const float *x = a1[ch], *y = a2[ch], *z = a0[ch];
        float *o = out[ch];
        switch (op) {
        case D3DTOP_SELECTARG1: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i]); break;
        case D3DTOP_SELECTARG2: for (unsigned i = 0; i < n; ++i) o[i] = sat(y[i]); break;
        case D3DTOP_MODULATE: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] * y[i]); break;
        case D3DTOP_MODULATE2X: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] * y[i] * 2.0f); break;
        case D3DTOP_MODULATE4X: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] * y[i] * 4.0f); break;
        case D3DTOP_ADD: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] + y[i]); break;
        case D3DTOP_ADDSIGNED: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] + y[i] - 0.5f); break;
        case D3DTOP_ADDSIGNED2X: for (unsigned i = 0; i < n; ++i) o[i] = sat((x[i] + y[i] - 0.5f) * 2.0f); break;
        case D3DTOP_SUBTRACT: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] - y[i]); break;
        case D3DTOP_ADDSMOOTH: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] + y[i] - x[i] * y[i]); break;
        case D3DTOP_BLENDDIFFUSEALPHA: case D3DTOP_BLENDTEXTUREALPHA: case D3DTOP_BLENDFACTORALPHA:
        case D3DTOP_BLENDCURRENTALPHA:
            for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] * alpha[i] + y[i] * (1.0f - alpha[i]));
            break;
        case D3DTOP_BLENDTEXTUREALPHAPM:
            for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] + y[i] * (1.0f - alpha[i]));
            break;
        case D3DTOP_MODULATEALPHA_ADDCOLOR: // colour only: ARG1 + ARG1.a * ARG2
            for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] + a1[3][i] * y[i]);
            break;
        case D3DTOP_MODULATECOLOR_ADDALPHA: // ARG1 * ARG2 + ARG1.a
            for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i] * y[i] + a1[3][i]);
            break;
        case D3DTOP_MODULATEINVALPHA_ADDCOLOR: // (1 - ARG1.a) * ARG2 + ARG1
            for (unsigned i = 0; i < n; ++i) o[i] = sat((1.0f - a1[3][i]) * y[i] + x[i]);
            break;
        case D3DTOP_MODULATEINVCOLOR_ADDALPHA: // (1 - ARG1) * ARG2 + ARG1.a
            for (unsigned i = 0; i < n; ++i) o[i] = sat((1.0f - x[i]) * y[i] + a1[3][i]);
            break;
        case D3DTOP_MULTIPLYADD: for (unsigned i = 0; i < n; ++i) o[i] = sat(z[i] + x[i] * y[i]); break;
        case D3DTOP_LERP: for (unsigned i = 0; i < n; ++i) o[i] = sat(z[i] * x[i] + (1.0f - z[i]) * y[i]); break;
        default: for (unsigned i = 0; i < n; ++i) o[i] = sat(x[i]); break;
        }
    }
}

// DOTPRODUCT3: 4 * the dot product of the arguments' (rgb - 0.5), into every channel.
void dot3(unsigned n, const float *const a1[4], const float *const a2[4], float out[4][kPixelBatch])
{
    for (unsigned i = 0; i < n; ++i) {
        const float d = ((a1[0][i] - 0.5f) * (a2[0][i] - 0.5f) + (a1[1][i] - 0.5f) * (a2[1][i] - 0.5f) +
                         (a1[2][i] - 0.5f) * (a2[2][i] - 0.5f)) * 4.0f;
        const float v = sat(d);
        for (int ch = 0; ch < 4; ++ch) out[ch][i] = v;
    }
}

const float *blendAlpha(uint8_t op, PixelBatch &b, Registers &r)
{
    switch (op) {
    case D3DTOP_BLENDDIFFUSEALPHA: return b.diffuse[3];
    case D3DTOP_BLENDTEXTUREALPHA: case D3DTOP_BLENDTEXTUREALPHAPM: return r.texture[3];
    case D3DTOP_BLENDFACTORALPHA: return r.constant[0][3];
    case D3DTOP_BLENDCURRENTALPHA: return r.current[3];
    default: return nullptr;
    }
}

} // namespace

void runStages(const FfpKey &key, const FfpConstants &c, const TextureBinding *textures, PixelBatch &b)
{
    const unsigned n = b.count;
    Registers r;
    for (int ch = 0; ch < 4; ++ch) {
        std::copy(b.diffuse[ch], b.diffuse[ch] + n, r.current[ch]);
        std::fill(r.temp[ch], r.temp[ch] + n, 0.0f);
    }
    const float factor[4] = {c.textureFactor.r, c.textureFactor.g, c.textureFactor.b, c.textureFactor.a};
    for (int ch = 0; ch < 4; ++ch) std::fill(r.constant[0][ch], r.constant[0][ch] + n, factor[ch]);
    float result[4][kPixelBatch];
    float luminance[kPixelBatch];
    bool scaleByLuminance = false; // the previous stage was BUMPENVMAPLUMINANCE
    for (unsigned s = 0; s < key.stageCount; ++s) {
        const StageKey &st = key.stages[s];
        if (st.sampled)
            sampleTexture(static_cast<const CpuTexture &>(*textures[s].texture), textures[s].sampler,
                          TexelCoords{b.u[s], b.v[s], b.w[s], b.face[s], b.lod[s]}, n, r.texture);
        if (scaleByLuminance)
            for (int ch = 0; ch < 3; ++ch)
                for (unsigned i = 0; i < n; ++i) r.texture[ch][i] *= luminance[i];
        scaleByLuminance = false;
        if (st.colorOp == D3DTOP_BUMPENVMAP || st.colorOp == D3DTOP_BUMPENVMAPLUMINANCE) {
            // The texel's (du, dv) through the stage's matrix moves the next stage's coordinates
            // (its level of detail stays the unmoved one's). The stage writes no result: CURRENT
            // and TEMP pass on as they came, whatever its alpha operation and RESULTARG say
            // (Windows, Wine's visual.c test_texture_blending).
            const float *m = c.bumpMatrix[s];
            if (s + 1 < key.stageCount && key.stages[s + 1].sampled &&
                key.stages[s + 1].textureKind == uint8_t(TextureKind::Flat)) // a 2D texture's only
                for (unsigned i = 0; i < n; ++i) {
                    const float du = signedFromBiased(r.texture[0][i]), dv = signedFromBiased(r.texture[1][i]);
                    b.u[s + 1][i] += du * m[0] + dv * m[2];
                    b.v[s + 1][i] += du * m[1] + dv * m[3];
                }
            if (st.colorOp == D3DTOP_BUMPENVMAPLUMINANCE) {
                for (unsigned i = 0; i < n; ++i)
                    luminance[i] = sat(r.texture[2][i] * c.bumpLuminance[s][0] + c.bumpLuminance[s][1]);
                scaleByLuminance = true;
            }
            continue;
        }
        const Color4 &k = c.stageConstant[s];
        const float constant[4] = {k.r, k.g, k.b, k.a};
        for (int ch = 0; ch < 4; ++ch) std::fill(r.constant[1][ch], r.constant[1][ch] + n, constant[ch]);

        const float *a[3][4];
        for (int i = 0; i < 3; ++i) argument(st.colorArg[i], n, b, r, i, a[i]);
        if (st.colorOp == D3DTOP_DOTPRODUCT3) dot3(n, a[0], a[1], result);
        else operate(st.colorOp, 0, 3, n, a[0], a[1], a[2], blendAlpha(st.colorOp, b, r), result);
        if (st.colorOp != D3DTOP_DOTPRODUCT3) { // DOTPRODUCT3 fills alpha too, as D3D9 does
            for (int i = 0; i < 3; ++i) argument(st.alphaArg[i], n, b, r, i, a[i]);
            // The colour-only operations read ARG1's colour as alpha would: select ARG1 instead.
            uint8_t alphaOp = st.alphaOp;
            if (alphaOp >= D3DTOP_MODULATEALPHA_ADDCOLOR && alphaOp <= D3DTOP_MODULATEINVCOLOR_ADDALPHA)
                alphaOp = D3DTOP_SELECTARG1;
            if (alphaOp == D3DTOP_DOTPRODUCT3) {
                float d[4][kPixelBatch];
                dot3(n, a[0], a[1], d);
                std::copy(d[3], d[3] + n, result[3]);
            } else {
                operate(alphaOp, 3, 4, n, a[0], a[1], a[2], blendAlpha(alphaOp, b, r), result);
            }
        }
        float(*dst)[kPixelBatch] = st.resultTemp ? r.temp : r.current;
        for (int ch = 0; ch < 4; ++ch) std::copy(result[ch], result[ch] + n, dst[ch]);
    }
    for (int ch = 0; ch < 4; ++ch) std::copy(r.current[ch], r.current[ch] + n, b.out[ch]);
}

} // namespace d3d9emu::backend::cpu
