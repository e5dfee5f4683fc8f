// shadeSpan for every instruction set Highway targets, picked at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "backends/cpu/pixel_span.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "backends/cpu/pixel_span.h"

HWY_BEFORE_NAMESPACE();
namespace d3d9emu::backend::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Lane-wise saturate to [0, 1] with NaN as 0, then *255 rounded: the scalar toByte().
template <class D, class V>
HWY_INLINE V byteLanes(D d, V v)
{
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
    v = hn::IfThenElseZero(hn::Gt(v, zero), v); // NaN and negatives to 0
    v = hn::IfThenElse(hn::Lt(v, one), v, one);
    return hn::Floor(hn::Add(hn::Mul(v, hn::Set(d, 255.0)), hn::Set(d, 0.5)));
}

// The depth comparison on lanes, in double precision like everything else here.
template <class D, class V = hn::Vec<D>>
HWY_INLINE hn::Mask<D> depthLanes(D dd, D3DCMPFUNC func, V incoming, V stored)
{
    switch (func) {
    case D3DCMP_NEVER: return hn::FirstN(dd, 0);
    case D3DCMP_LESS: return hn::Lt(incoming, stored);
    case D3DCMP_EQUAL: return hn::Eq(incoming, stored);
    case D3DCMP_LESSEQUAL: return hn::Le(incoming, stored);
    case D3DCMP_GREATER: return hn::Gt(incoming, stored);
    case D3DCMP_NOTEQUAL: return hn::Ne(incoming, stored);
    case D3DCMP_GREATEREQUAL: return hn::Ge(incoming, stored);
    default: return hn::Eq(incoming, incoming);
    }
}

// A mask of double lanes as the mask of the 32-bit lanes of the same pixels.
template <class DU, class DD>
HWY_INLINE hn::Mask<DU> narrowMask(DU du, DD dd, hn::Mask<DD> m)
{
    const hn::RebindToUnsigned<DD> du64;
    return hn::MaskFromVec(hn::TruncateTo(du, hn::BitCast(du64, hn::VecFromMask(dd, m))));
}

// Lane-wise saturate to [0, 1] with NaN as 0: the scalar saturate().
template <class D, class V>
HWY_INLINE V saturateLanes(D d, V v)
{
    v = hn::IfThenElseZero(hn::Gt(v, hn::Zero(d)), v);
    return hn::IfThenElse(hn::Lt(v, hn::Set(d, 1.0)), v, hn::Set(d, 1.0));
}

// mergePixel()'s blend on lanes, with its arithmetic in its order: `c` (RGBA, specular
// added) becomes the blended colour over the pixels `old`.
template <class DD, class DI, class DU, class VU, class VD = hn::Vec<DD>>
HWY_INLINE void blendLanes(DD dd, DI di, DU, const OutputMerge &m, VU old, VD c[4])
{
    const VD one = hn::Set(dd, 1.0), k255 = hn::Set(dd, 255.0);
    VD s[4], d[4], k[4];
    for (int ch = 0; ch < 4; ++ch) {
        s[ch] = saturateLanes(dd, c[ch]);
        k[ch] = hn::Set(dd, m.constant[ch]);
    }
    auto byteOf = [&](int shift) {
        const VU b = hn::And(hn::ShiftRightSame(old, shift), hn::Set(DU(), 0xFFu));
        return hn::Div(hn::PromoteTo(dd, hn::BitCast(di, b)), k255);
    };
    d[0] = byteOf(16);
    d[1] = byteOf(8);
    d[2] = byteOf(0);
    d[3] = m.alpha ? byteOf(24) : one;
    auto factor = [&](D3DBLEND f, int ch) -> VD {
        switch (f) {
        case D3DBLEND_ZERO: return hn::Zero(dd);
        case D3DBLEND_ONE: return one;
        case D3DBLEND_SRCCOLOR: return s[ch];
        case D3DBLEND_INVSRCCOLOR: return hn::Sub(one, s[ch]);
        case D3DBLEND_SRCALPHA: return s[3];
        case D3DBLEND_INVSRCALPHA: return hn::Sub(one, s[3]);
        case D3DBLEND_DESTALPHA: return d[3];
        case D3DBLEND_INVDESTALPHA: return hn::Sub(one, d[3]);
        case D3DBLEND_DESTCOLOR: return d[ch];
        case D3DBLEND_INVDESTCOLOR: return hn::Sub(one, d[ch]);
        case D3DBLEND_SRCALPHASAT: {
            const VD inv = hn::Sub(one, d[3]); // std::min(a, b): b only when b < a
            return ch == 3 ? one : hn::IfThenElse(hn::Lt(inv, s[3]), inv, s[3]);
        }
        case D3DBLEND_BLENDFACTOR: return k[ch];
        case D3DBLEND_INVBLENDFACTOR: return hn::Sub(one, k[ch]);
        default: return hn::Zero(dd);
        }
    };
    for (int ch = 0; ch < 4; ++ch) {
        // The alpha channel blends by its own factors and operation (the colour's unless separate).
        const D3DBLEND sf = ch == 3 ? m.srcBlendAlpha : m.srcBlend, df = ch == 3 ? m.destBlendAlpha : m.destBlend;
        const bool both = sf == D3DBLEND_BOTHSRCALPHA || sf == D3DBLEND_BOTHINVSRCALPHA;
        const VD bothA = sf == D3DBLEND_BOTHSRCALPHA ? s[3] : hn::Sub(one, s[3]);
        const VD fs = both ? bothA : factor(sf, ch);
        const VD fd = both ? hn::Sub(one, bothA) : factor(df, ch);
        switch (ch == 3 ? m.blendOpAlpha : m.blendOp) {
        case D3DBLENDOP_SUBTRACT: c[ch] = hn::Sub(hn::Mul(s[ch], fs), hn::Mul(d[ch], fd)); break;
        case D3DBLENDOP_REVSUBTRACT: c[ch] = hn::Sub(hn::Mul(d[ch], fd), hn::Mul(s[ch], fs)); break;
        case D3DBLENDOP_MIN: c[ch] = hn::IfThenElse(hn::Lt(d[ch], s[ch]), d[ch], s[ch]); break;
        case D3DBLENDOP_MAX: c[ch] = hn::IfThenElse(hn::Lt(s[ch], d[ch]), d[ch], s[ch]); break;
        default: c[ch] = hn::Add(hn::Mul(s[ch], fs), hn::Mul(d[ch], fd)); break;
        }
    }
}

// Merge: blending or a write mask (the pixels already there are read); without, the
// lanes only write, and the loop carries none of the merge's code.
template <bool Merge>
uint64_t shadeSpanLanes(const SpanJob &job)
{
    const hn::ScalableTag<double> dd;
    const hn::Rebind<int32_t, decltype(dd)> di;
    const hn::Rebind<uint32_t, decltype(dd)> du;
    using VD = hn::Vec<decltype(dd)>;
    const int lanes = int(hn::Lanes(dd));
    uint64_t samples = 0;
    int x = 0;

    const VD iota = hn::Iota(dd, 0.0);
    VD e[3], step[3], bias[3];
    for (int k = 0; k < 3; ++k) {
        step[k] = hn::Set(dd, job.step[k] * lanes);
        e[k] = hn::Add(hn::Set(dd, job.e[k]), hn::Mul(iota, hn::Set(dd, job.step[k])));
        bias[k] = hn::Set(dd, job.bias[k]);
    }
    const OutputMerge &m = job.merge;
    const VD zero = hn::Zero(dd), one = hn::Set(dd, 1.0), invArea = hn::Set(dd, job.invArea);
    const VD depthMax = hn::Set(dd, double(job.depthMax));

    for (; x + lanes <= job.count; x += lanes) {
        auto covered = hn::Ge(hn::Add(e[0], bias[0]), zero);
        covered = hn::And(covered, hn::Ge(hn::Add(e[1], bias[1]), zero));
        covered = hn::And(covered, hn::Ge(hn::Add(e[2], bias[2]), zero));
        if (!hn::AllFalse(dd, covered)) {
            const VD l0 = hn::Mul(e[0], invArea);
            const VD l1 = hn::Mul(e[1], invArea);
            const VD l2 = hn::Sub(hn::Sub(one, l0), l1);
            auto weigh = [&](const double *v, size_t stride) {
                return hn::Add(hn::Add(hn::Mul(hn::Set(dd, v[0]), l0), hn::Mul(hn::Set(dd, v[stride]), l1)),
                               hn::Mul(hn::Set(dd, v[2 * stride]), l2));
            };
            auto pass = covered;
            VD q = zero;
            if (job.depth) {
                VD z = weigh(job.z, 1);
                z = hn::IfThenElseZero(hn::Gt(z, zero), z);
                z = hn::IfThenElse(hn::Lt(z, one), z, one);
                q = hn::Floor(hn::Add(hn::Mul(z, depthMax), hn::Set(dd, 0.5)));
                const auto stored = hn::BitCast(
                    di, hn::And(hn::LoadU(du, job.depth + x), hn::Set(du, job.depthMax))); // without stencil
                pass = hn::And(pass, depthLanes(dd, job.depthFunc, q, hn::PromoteTo(dd, stored)));
            }
            if (!hn::AllFalse(dd, pass)) {
                samples += hn::CountTrue(dd, pass);
                const auto store = narrowMask(du, dd, pass);
                if (job.depth && job.depthWrite) {
                    const auto old = hn::LoadU(du, job.depth + x);
                    const auto keep = hn::Set(du, ~job.depthMax);
                    const auto value = hn::BitCast(du, hn::DemoteTo(di, q));
                    hn::BlendedStore(hn::Or(hn::And(old, keep), value), store, du, job.depth + x);
                }
                const VD r = weigh(job.rhw, 1);
                const VD inv = hn::IfThenElseZero(hn::Ne(r, zero), hn::Div(one, r));
                VD c[4];
                for (int ch = 0; ch < 4; ++ch) c[ch] = hn::Mul(weigh(&job.attr[0][ch], 8), inv);
                if (m.specular)
                    for (int ch = 0; ch < 3; ++ch) c[ch] = hn::Add(c[ch], hn::Mul(weigh(&job.attr[0][4 + ch], 8), inv));
                const auto old = Merge ? hn::LoadU(du, job.color + x) : hn::Zero(du);
                if (Merge && m.blend) blendLanes(dd, di, du, m, old, c);
                auto channel = [&](const VD &v) { return hn::BitCast(du, hn::DemoteTo(di, byteLanes(dd, v))); };
                const auto a = m.alpha ? channel(c[3]) : hn::Set(du, 0xFFu);
                auto pixel = hn::Or(hn::Or(hn::ShiftLeft<24>(a), hn::ShiftLeft<16>(channel(c[0]))),
                                    hn::Or(hn::ShiftLeft<8>(channel(c[1])), channel(c[2])));
                if (Merge && m.keep) {
                    const auto keep = hn::Set(du, m.keep);
                    pixel = hn::Or(hn::And(old, keep), hn::AndNot(keep, pixel));
                }
                hn::BlendedStore(pixel, store, du, job.color + x);
            }
        }
        for (int k = 0; k < 3; ++k) e[k] = hn::Add(e[k], step[k]);
    }

    // The remaining pixels, one at a time, with the same arithmetic.
    double ex[3];
    for (int k = 0; k < 3; ++k) ex[k] = job.e[k] + job.step[k] * x;
    for (; x < job.count; ++x, ex[0] += job.step[0], ex[1] += job.step[1], ex[2] += job.step[2]) {
        if (ex[0] + job.bias[0] < 0 || ex[1] + job.bias[1] < 0 || ex[2] + job.bias[2] < 0) continue;
        double z, color[8];
        interpolate(ex, job.invArea, job.z, job.rhw, job.attr, z, color);
        if (job.depth) {
            const uint32_t q = quantizeDepth(z, job.depthMax);
            if (!depthPasses(job.depthFunc, q, job.depth[x] & job.depthMax)) continue;
            if (job.depthWrite) job.depth[x] = (job.depth[x] & ~job.depthMax) | q;
        }
        ++samples;
        job.color[x] = mergePixel(job.color[x], color, job.merge);
    }
    return samples;
}

uint64_t ShadeSpan(const SpanJob &job)
{
    return job.merge.plain() ? shadeSpanLanes<false>(job) : shadeSpanLanes<true>(job);
}

} // namespace d3d9emu::backend::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace d3d9emu::backend::cpu {
HWY_EXPORT(ShadeSpan);
uint64_t shadeSpan(const SpanJob &job) { return HWY_DYNAMIC_DISPATCH(ShadeSpan)(job); }
} // namespace d3d9emu::backend::cpu
#endif
