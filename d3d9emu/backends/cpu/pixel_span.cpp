// shadeSpan for every instruction set Highway targets, picked at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "backends/cpu/pixel_span.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "backends/cpu/lanes-inl.h"

#include "backends/cpu/pixel_span.h"

HWY_BEFORE_NAMESPACE();
namespace d3d9emu::backend::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// What the output merger reads, chosen once per run rather than per vector: nothing
// (plain writes), the pixels under for the common SRCALPHA/INVSRCALPHA blend, or the
// pixels under for any blend and write mask.
enum class Merge { Write, AlphaOver, Any };

inline Merge mergeOf(const OutputMerge &m)
{
    if (m.plain()) return Merge::Write;
    return m.alphaOver() ? Merge::AlphaOver : Merge::Any;
}

// Saturated, times 255, rounded: the scalar toByte() in single precision, as an integer lane.
template <class DF, class DI = hn::RebindToSigned<DF>>
HWY_INLINE hn::Vec<DI> byteLanes(DF df, hn::Vec<DF> v)
{
    return hn::ConvertTo(DI(), hn::Floor(hn::Add(hn::Mul(saturateLanes(df, v), hn::Set(df, 255.0f)), hn::Set(df, 0.5f))));
}

// The depth comparison on integer lanes (depths below 2^24: signed compares are exact).
template <class D, class V = hn::Vec<D>>
HWY_INLINE hn::Mask<D> depthLanes(D d, D3DCMPFUNC func, V incoming, V stored)
{
    switch (func) {
    case D3DCMP_NEVER: return hn::FirstN(d, 0);
    case D3DCMP_LESS: return hn::Lt(incoming, stored);
    case D3DCMP_EQUAL: return hn::Eq(incoming, stored);
    case D3DCMP_LESSEQUAL: return hn::Not(hn::Gt(incoming, stored));
    case D3DCMP_GREATER: return hn::Gt(incoming, stored);
    case D3DCMP_NOTEQUAL: return hn::Not(hn::Eq(incoming, stored));
    case D3DCMP_GREATEREQUAL: return hn::Not(hn::Lt(incoming, stored));
    default: return hn::Eq(incoming, incoming);
    }
}

// quantizeDepth(interpolateDepth()) for the half of the lanes from pixel `first`, in
// double precision, operation for operation.
template <class DD, class VD = hn::Vec<DD>>
HWY_INLINE hn::Vec<hn::Rebind<int32_t, DD>> depthHalf(DD dd, const SpanJob &job, int first)
{
    const VD i = hn::Add(hn::Iota(dd, 0.0), hn::Set(dd, double(first)));
    const VD one = hn::Set(dd, 1.0), invArea = hn::Set(dd, job.invArea);
    // Edge values are exact integers in a double: e + i * step is exact, as the scalar path's.
    const VD l0 = hn::Mul(hn::Add(hn::Set(dd, job.e[0]), hn::Mul(i, hn::Set(dd, job.step[0]))), invArea);
    const VD l1 = hn::Mul(hn::Add(hn::Set(dd, job.e[1]), hn::Mul(i, hn::Set(dd, job.step[1]))), invArea);
    const VD l2 = hn::Sub(hn::Sub(one, l0), l1);
    VD z = hn::Add(hn::Add(hn::Mul(hn::Set(dd, job.z[0]), l0), hn::Mul(hn::Set(dd, job.z[1]), l1)),
                   hn::Mul(hn::Set(dd, job.z[2]), l2));
    z = saturateLanes(dd, z);
    const VD q = hn::Floor(hn::Add(hn::Mul(z, hn::Set(dd, double(job.depthMax))), hn::Set(dd, 0.5)));
    return hn::DemoteTo(hn::Rebind<int32_t, DD>(), q);
}

// mergePixel()'s blend on lanes: `c` (RGBA, saturated, specular added) becomes the
// blended colour over the pixels `old`.
// The byte at `shift` of each pixel in `old`, in [0, 1]: unpack()'s channel on lanes.
template <class DF, class VU>
HWY_INLINE hn::Vec<DF> channelLanes(DF df, VU old, int shift)
{
    const auto b = hn::And(hn::ShiftRightSame(old, shift), hn::Set(hn::RebindToUnsigned<DF>(), 0xFFu));
    return hn::Mul(hn::ConvertTo(df, hn::BitCast(hn::RebindToSigned<DF>(), b)), hn::Set(df, 1.0f / 255.0f));
}

template <class DF, class VU, class VF = hn::Vec<DF>>
HWY_INLINE void blendLanes(DF df, const OutputMerge &m, VU old, VF c[4])
{
    const VF one = hn::Set(df, 1.0f);
    VF d[4], k[4];
    for (int ch = 0; ch < 4; ++ch) k[ch] = hn::Set(df, float(m.constant[ch]));
    d[0] = channelLanes(df, old, 16);
    d[1] = channelLanes(df, old, 8);
    d[2] = channelLanes(df, old, 0);
    d[3] = m.alpha ? channelLanes(df, old, 24) : one;
    const VF *s = c;
    auto factor = [&](D3DBLEND f, int ch) -> VF {
        switch (f) {
        case D3DBLEND_ZERO: return hn::Zero(df);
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
            const VF inv = hn::Sub(one, d[3]); // std::min(a, b): b only when b < a
            return ch == 3 ? one : hn::IfThenElse(hn::Lt(inv, s[3]), inv, s[3]);
        }
        case D3DBLEND_BLENDFACTOR: return k[ch];
        case D3DBLEND_INVBLENDFACTOR: return hn::Sub(one, k[ch]);
        default: return hn::Zero(df);
        }
    };
    VF out[4];
    for (int ch = 0; ch < 4; ++ch) {
        // The alpha channel blends by its own factors and operation (the colour's unless separate).
        const D3DBLEND sf = ch == 3 ? m.srcBlendAlpha : m.srcBlend, df2 = ch == 3 ? m.destBlendAlpha : m.destBlend;
        const bool both = sf == D3DBLEND_BOTHSRCALPHA || sf == D3DBLEND_BOTHINVSRCALPHA;
        const VF bothA = sf == D3DBLEND_BOTHSRCALPHA ? s[3] : hn::Sub(one, s[3]);
        const VF fs = both ? bothA : factor(sf, ch);
        const VF fd = both ? hn::Sub(one, bothA) : factor(df2, ch);
        switch (ch == 3 ? m.blendOpAlpha : m.blendOp) {
        case D3DBLENDOP_SUBTRACT: out[ch] = hn::Sub(hn::Mul(s[ch], fs), hn::Mul(d[ch], fd)); break;
        case D3DBLENDOP_REVSUBTRACT: out[ch] = hn::Sub(hn::Mul(d[ch], fd), hn::Mul(s[ch], fs)); break;
        case D3DBLENDOP_MIN: out[ch] = hn::IfThenElse(hn::Lt(d[ch], s[ch]), d[ch], s[ch]); break;
        case D3DBLENDOP_MAX: out[ch] = hn::IfThenElse(hn::Lt(s[ch], d[ch]), d[ch], s[ch]); break;
        default: out[ch] = hn::Add(hn::Mul(s[ch], fs), hn::Mul(d[ch], fd)); break;
        }
    }
    for (int ch = 0; ch < 4; ++ch) c[ch] = out[ch];
}

// The pixels from `x` on: `covered` of them (at most a vector's worth) are real.
// Merge: blending or a write mask (the pixels already there are read); without, the
// lanes only write, and the loop carries none of the merge's code.
// Masked: only the covered lanes are read (the run's last pixels, where a whole vector
// could reach past the target's memory).
template <Merge kMerge, bool Masked, class DF, class M = hn::Mask<DF>>
HWY_INLINE uint64_t shadeLanes(DF df, const SpanJob &job, int x, M covered, uint32_t *color, uint32_t *depth)
{
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    using VF = hn::Vec<DF>;
    const OutputMerge &m = job.merge;
    M pass = covered;
    auto load = [&](const uint32_t *p) {
        if constexpr (Masked) return hn::MaskedLoad(hn::RebindMask(du, covered), du, p);
        else return hn::LoadU(du, p);
    };
    hn::Vec<decltype(du)> storedDepth = hn::Zero(du);
    hn::Vec<decltype(di)> q = hn::Zero(di);
    if (depth) {
#if HWY_TARGET == HWY_SCALAR
        q = depthHalf(hn::Rebind<double, DF>(), job, x); // one lane
#else
        if constexpr (hn::MaxLanes(df) * sizeof(double) <= HWY_MAX_BYTES) {
            q = depthHalf(hn::Rebind<double, DF>(), job, x); // every lane in one vector of doubles
        } else {
            const hn::Repartition<double, DF> dd; // half the lanes
            q = hn::Combine(di, depthHalf(dd, job, x + int(hn::Lanes(dd))), depthHalf(dd, job, x));
        }
#endif
        storedDepth = load(depth);
        const auto stored = hn::BitCast(di, hn::And(storedDepth, hn::Set(du, job.depthMax))); // no stencil
        pass = hn::And(pass, hn::RebindMask(df, depthLanes(di, job.depthFunc, q, stored)));
        if (hn::AllFalse(df, pass)) return 0;
    }
    const auto store = hn::RebindMask(du, pass);
    if (depth && job.depthWrite)
        hn::BlendedStore(hn::Or(hn::And(storedDepth, hn::Set(du, ~job.depthMax)), hn::BitCast(du, q)), store, du, depth);
    const VF i = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    VF inv = hn::Set(df, 1.0f);
    if (job.perspective) {
        const VF w = hn::Add(hn::Set(df, job.w), hn::Mul(i, hn::Set(df, job.wStep)));
        inv = hn::IfThenElseZero(hn::Ne(w, hn::Zero(df)), hn::Div(hn::Set(df, 1.0f), w));
    }
    auto channel = [&](int ch) {
        return hn::Mul(hn::Add(hn::Set(df, job.colorBase[ch]), hn::Mul(i, hn::Set(df, job.colorStep[ch]))), inv);
    };
    VF c[4];
    for (int ch = 0; ch < 4; ++ch) c[ch] = channel(ch);
    if (m.specular)
        for (int ch = 0; ch < 3; ++ch) c[ch] = hn::Add(c[ch], channel(4 + ch));
    const auto old = kMerge != Merge::Write ? load(color) : hn::Zero(du);
    if (kMerge == Merge::AlphaOver) {
        // blendLanes() for SRCALPHA, INVSRCALPHA and ADD on every channel: its operations
        // in its order, without its choices.
        for (VF &v : c) v = saturateLanes(df, v);
        const VF a = c[3], inverse = hn::Sub(hn::Set(df, 1.0f), c[3]);
        for (int ch = 0; ch < (m.alpha ? 4 : 3); ++ch) {
            const VF d = channelLanes(df, old, ch == 3 ? 24 : 16 - 8 * ch);
            c[ch] = hn::Add(hn::Mul(c[ch], a), hn::Mul(d, inverse));
        }
    } else if (kMerge == Merge::Any && m.blend) {
        for (VF &v : c) v = saturateLanes(df, v);
        blendLanes(df, m, old, c);
    }
    auto byte = [&](const VF &v) { return hn::BitCast(du, byteLanes(df, v)); };
    const auto a = m.alpha ? byte(c[3]) : hn::Set(du, 0xFFu);
    auto pixel = hn::Or(hn::Or(hn::ShiftLeft<24>(a), hn::ShiftLeft<16>(byte(c[0]))),
                        hn::Or(hn::ShiftLeft<8>(byte(c[1])), byte(c[2])));
    if (kMerge != Merge::Write && m.keep) {
        const auto keep = hn::Set(du, m.keep);
        pixel = hn::Or(hn::And(old, keep), hn::AndNot(keep, pixel));
    }
    hn::BlendedStore(pixel, store, du, color);
    return hn::CountTrue(df, pass);
}

// The run on vectors of df's lanes: whole vectors, then the covered rest.
template <Merge kMerge, class DF>
HWY_INLINE uint64_t shadeRun(DF df, const SpanJob &job)
{
    const int lanes = int(hn::Lanes(df));
    uint64_t samples = 0;
    int x = 0;
    for (; x + lanes <= job.count; x += lanes)
        samples += shadeLanes<kMerge, false>(df, job, x, hn::FirstN(df, size_t(lanes)), job.color + x,
                                            job.depth ? job.depth + x : nullptr);
    if (x == job.count) return samples;
    const auto rest = hn::FirstN(df, size_t(job.count - x));
#if HWY_TARGET <= HWY_AVX2
    // Masked loads and stores that touch only the covered lanes' memory.
    samples += shadeLanes<kMerge, true>(df, job, x, rest, job.color + x, job.depth ? job.depth + x : nullptr);
#else
    // Here a masked load reads the whole vector: the last pixels go through copies.
    constexpr size_t kMaxLanes = HWY_MAX_BYTES / sizeof(float);
    HWY_ALIGN uint32_t color[kMaxLanes] = {}, depth[kMaxLanes] = {};
    const int n = job.count - x;
    for (int i = 0; i < n; ++i) color[i] = job.color[x + i];
    for (int i = 0; job.depth && i < n; ++i) depth[i] = job.depth[x + i];
    samples += shadeLanes<kMerge, false>(df, job, x, rest, color, job.depth ? depth : nullptr);
    for (int i = 0; i < n; ++i) job.color[x + i] = color[i];
    for (int i = 0; job.depth && i < n; ++i) job.depth[x + i] = depth[i];
#endif
    return samples;
}

// Most runs are short (the Lights scene's average 4.5 pixels at 640x480): a run that
// fits a narrower vector takes it, rather than paying for the widest vectors' unused
// lanes (on AVX-512, a 4-pixel run did the work of 16).
template <Merge kMerge>
HWY_INLINE uint64_t shadeSpanLanes(const SpanJob &job)
{
    if (job.count <= 4) return shadeRun<kMerge>(hn::CappedTag<float, 4>(), job);
    if (job.count <= 8) return shadeRun<kMerge>(hn::CappedTag<float, 8>(), job);
    return shadeRun<kMerge>(hn::ScalableTag<float>(), job);
}

uint64_t ShadeSpan(const SpanJob &job)
{
    switch (mergeOf(job.merge)) {
    case Merge::Write: return shadeSpanLanes<Merge::Write>(job);
    case Merge::AlphaOver: return shadeSpanLanes<Merge::AlphaOver>(job);
    default: return shadeSpanLanes<Merge::Any>(job);
    }
}

template <Merge kMerge>
uint64_t shadeRows(SpanJob &job, const Triangle &t, const TriangleRows &r)
{
    uint64_t samples = 0;
    for (int y = r.y0; y <= r.y1; ++y) {
        int from = r.x0, to = r.x1;
        if (!coveredRun(t, y, from, to)) continue;
        job.count = to - from + 1;
        for (int k = 0; k < 2; ++k) job.e[k] = double(t.a[k] * from + t.b[k] * y + t.c[k]);
        const double l0 = job.e[0] * t.invArea, l1 = job.e[1] * t.invArea, l2 = (1.0 - l0) - l1;
        for (int ch = 0; !t.flat && ch < r.channels; ++ch)
            job.colorBase[ch] = float(((t.attr[0][ch] * l0 + t.attr[1][ch] * l1) + t.attr[2][ch] * l2) * r.unit);
        job.w = float((t.rhw[0] * l0 + t.rhw[1] * l1) + t.rhw[2] * l2);
        job.color = reinterpret_cast<uint32_t *>(r.color + size_t(y) * r.colorPitch) + from;
        job.depth = r.depth ? r.depth + size_t(y) * r.depthPitch + from : nullptr;
        samples += shadeSpanLanes<kMerge>(job);
    }
    return samples;
}

uint64_t ShadeTriangle(SpanJob job, const Triangle &t, const TriangleRows &rows)
{
    switch (mergeOf(job.merge)) {
    case Merge::Write: return shadeRows<Merge::Write>(job, t, rows);
    case Merge::AlphaOver: return shadeRows<Merge::AlphaOver>(job, t, rows);
    default: return shadeRows<Merge::Any>(job, t, rows);
    }
}

} // namespace d3d9emu::backend::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace d3d9emu::backend::cpu {
HWY_EXPORT(ShadeSpan);
HWY_EXPORT(ShadeTriangle);
uint64_t shadeSpan(const SpanJob &job) { return HWY_DYNAMIC_DISPATCH(ShadeSpan)(job); }
uint64_t shadeTriangle(SpanJob job, const Triangle &t, const TriangleRows &rows)
{
    return HWY_DYNAMIC_DISPATCH(ShadeTriangle)(job, t, rows);
}
} // namespace d3d9emu::backend::cpu
#endif
