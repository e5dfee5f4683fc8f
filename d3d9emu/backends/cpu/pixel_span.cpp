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

uint64_t ShadeSpan(const SpanJob &job)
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
                if (job.specular)
                    for (int ch = 0; ch < 3; ++ch) c[ch] = hn::Add(c[ch], hn::Mul(weigh(&job.attr[0][4 + ch], 8), inv));
                auto channel = [&](const VD &v) { return hn::BitCast(du, hn::DemoteTo(di, byteLanes(dd, v))); };
                const auto a = job.alpha ? channel(c[3]) : hn::Set(du, 0xFFu);
                const auto pixel = hn::Or(hn::Or(hn::ShiftLeft<24>(a), hn::ShiftLeft<16>(channel(c[0]))),
                                          hn::Or(hn::ShiftLeft<8>(channel(c[1])), channel(c[2])));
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
        job.color[x] = packColor(color, job.specular, job.alpha);
    }
    return samples;
}

} // namespace d3d9emu::backend::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace d3d9emu::backend::cpu {
HWY_EXPORT(ShadeSpan);
uint64_t shadeSpan(const SpanJob &job) { return HWY_DYNAMIC_DISPATCH(ShadeSpan)(job); }
} // namespace d3d9emu::backend::cpu
#endif
