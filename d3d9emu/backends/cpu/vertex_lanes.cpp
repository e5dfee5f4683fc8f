#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "backends/cpu/vertex_lanes.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "backends/cpu/lanes-inl.h"

#include "backends/cpu/vertex_lanes.h"

#include <cfloat>
#include <cmath>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace d3d9emu::backend::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

unsigned FetchLitLanes(const FfpConstants &c, const FvfLayout &layout, const VertexInput &in, uint32_t first,
                       VertexBatch &b, ClipVertex *out, bool hasNormal, bool normalize)
{
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    using V = hn::Vec<decltype(df)>;
    const unsigned lanes = unsigned(hn::Lanes(df));
    if (lanes < 2 || in.stride % 4 != 0) return 0;
    const float *base = reinterpret_cast<const float *>(in.base + size_t(first) * in.stride);
    const int32_t step = int32_t(in.stride / 4);
    const float(*m)[4] = c.worldViewProj;
    const float(*wv)[4] = c.worldView;
    const float(*nm)[3] = c.normalMatrix;
    // x * a + y * b + z * c + d in the scalar fetch's order (its w is 1, and 1 * d is d).
    auto row = [&](V x, V y, V z, float a, float bb, float cc, float d) {
        return hn::Add(hn::Add(hn::Add(hn::Mul(x, hn::Set(df, a)), hn::Mul(y, hn::Set(df, bb))), hn::Mul(z, hn::Set(df, cc))),
                       hn::Set(df, d));
    };
    auto dot3 = [&](V x, V y, V z, float a, float bb, float cc) {
        return hn::Add(hn::Add(hn::Mul(x, hn::Set(df, a)), hn::Mul(y, hn::Set(df, bb))), hn::Mul(z, hn::Set(df, cc)));
    };
    HWY_ALIGN float clip[4][HWY_MAX_BYTES / sizeof(float)];
    unsigned i = 0;
    for (; i + lanes <= b.count; i += lanes) {
        const auto index = hn::Mul(hn::Iota(di, int32_t(i)), hn::Set(di, step));
        const V x = hn::GatherIndex(df, base, index);
        const V y = hn::GatherIndex(df, base + 1, index);
        const V z = hn::GatherIndex(df, base + 2, index);
        V tx, ty, tz;
        if (hasNormal) {
            const float *n = base + layout.normal / 4;
            const V nx = hn::GatherIndex(df, n, index), ny = hn::GatherIndex(df, n + 1, index);
            const V nz = hn::GatherIndex(df, n + 2, index);
            tx = dot3(nx, ny, nz, nm[0][0], nm[1][0], nm[2][0]);
            ty = dot3(nx, ny, nz, nm[0][1], nm[1][1], nm[2][1]);
            tz = dot3(nx, ny, nz, nm[0][2], nm[1][2], nm[2][2]);
            if (normalize) {
                const V len2 = hn::Add(hn::Add(hn::Mul(tx, tx), hn::Mul(ty, ty)), hn::Mul(tz, tz));
                if (!hn::AllFalse(df, hn::Gt(len2, hn::Set(df, FLT_MAX)))) break; // the scalar fetch scales these
                const V inv = hn::IfThenElseZero(hn::Gt(len2, hn::Zero(df)), hn::Div(hn::Set(df, 1.0f), hn::Sqrt(len2)));
                tx = hn::Mul(tx, inv);
                ty = hn::Mul(ty, inv);
                tz = hn::Mul(tz, inv);
            }
            hn::StoreU(tx, df, b.nx + i);
            hn::StoreU(ty, df, b.ny + i);
            hn::StoreU(tz, df, b.nz + i);
        }
        hn::StoreU(row(x, y, z, wv[0][0], wv[1][0], wv[2][0], wv[3][0]), df, b.px + i);
        hn::StoreU(row(x, y, z, wv[0][1], wv[1][1], wv[2][1], wv[3][1]), df, b.py + i);
        hn::StoreU(row(x, y, z, wv[0][2], wv[1][2], wv[2][2], wv[3][2]), df, b.pz + i);
        for (int k = 0; k < 4; ++k) hn::Store(row(x, y, z, m[0][k], m[1][k], m[2][k], m[3][k]), df, clip[k]);
        for (unsigned l = 0; l < lanes; ++l) {
            ClipVertex &o = out[i + l];
            o.x = clip[0][l], o.y = clip[1][l], o.z = clip[2][l], o.w = clip[3][l];
        }
    }
    return i;
}

// The scalar lighting stage's std::pow, on the lanes of `active` (others 0): the same
// function of the same floats, so the same bits.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V powLanes(D d, hn::Mask<D> active, V x, V e)
{
    HWY_ALIGN float xs[HWY_MAX_BYTES / sizeof(float)], es[HWY_MAX_BYTES / sizeof(float)];
    HWY_ALIGN int32_t on[HWY_MAX_BYTES / sizeof(float)];
    const hn::RebindToSigned<D> di;
    hn::Store(x, d, xs);
    hn::Store(e, d, es);
    hn::Store(hn::VecFromMask(di, hn::RebindMask(di, active)), di, on);
    for (size_t i = 0; i < hn::Lanes(d); ++i) xs[i] = on[i] ? std::pow(xs[i], es[i]) : 0.0f;
    return hn::Load(d, xs);
}

template <LightKind Kind, bool HasNormal, bool Specular, bool LocalViewer>
unsigned lightOnLanes(const LightConstants &l, float power, VertexBatch &b)
{
    const hn::ScalableTag<float> df;
    using V = hn::Vec<decltype(df)>;
    const unsigned lanes = unsigned(hn::Lanes(df));
    const V zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    auto dot = [](V ax, V ay, V az, V bx, V by, V bz) {
        return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
    };
    // sum += v * c on the active lanes.
    auto accumulate = [&](float *sum, hn::Mask<decltype(df)> active, V v, float c) {
        const V s = hn::LoadU(df, sum);
        hn::StoreU(hn::IfThenElse(active, hn::Add(s, hn::Mul(v, hn::Set(df, c))), s), df, sum);
    };
    unsigned i = 0;
    for (; i + lanes <= b.count; i += lanes) {
        V lx, ly, lz, atten = one;
        if (Kind == LightKind::Directional) {
            lx = hn::Set(df, -l.direction[0]);
            ly = hn::Set(df, -l.direction[1]);
            lz = hn::Set(df, -l.direction[2]);
        } else {
            const V dx = hn::Sub(hn::Set(df, l.position[0]), hn::LoadU(df, b.px + i));
            const V dy = hn::Sub(hn::Set(df, l.position[1]), hn::LoadU(df, b.py + i));
            const V dz = hn::Sub(hn::Set(df, l.position[2]), hn::LoadU(df, b.pz + i));
            const V d2 = dot(dx, dy, dz, dx, dy, dz);
            const V d = hn::Sqrt(d2);
            const V inv = hn::IfThenElseZero(hn::Gt(d, zero), hn::Div(one, d));
            lx = hn::Mul(dx, inv);
            ly = hn::Mul(dy, inv);
            lz = hn::Mul(dz, inv);
            const V q = hn::Add(hn::Add(hn::Set(df, l.attenuation[0]), hn::Mul(hn::Set(df, l.attenuation[1]), d)),
                                hn::Mul(hn::Set(df, l.attenuation[2]), d2));
            atten = hn::Div(one, q);
            const V big = hn::Set(df, FLT_MAX);
            atten = hn::IfThenElse(hn::Lt(big, atten), big, atten); // std::min(atten, FLT_MAX)
            atten = hn::IfThenElseZero(hn::Le(d, hn::Set(df, l.range)), atten);
            if (Kind == LightKind::Spot) {
                const V rho = hn::Neg(dot(lx, ly, lz, hn::Set(df, l.direction[0]), hn::Set(df, l.direction[1]),
                                          hn::Set(df, l.direction[2])));
                const auto inner = hn::Gt(rho, hn::Set(df, l.cosHalfTheta));
                const auto outer = hn::Le(rho, hn::Set(df, l.cosHalfPhi));
                const auto cone = hn::AndNot(outer, hn::Not(inner)); // neither: between the cones
                const V t = hn::Div(hn::Sub(rho, hn::Set(df, l.cosHalfPhi)), hn::Set(df, l.cosHalfTheta - l.cosHalfPhi));
                V spot = hn::IfThenElseZero(inner, one);
                if (!hn::AllFalse(df, cone)) spot = hn::IfThenElse(cone, powLanes(df, cone, t, hn::Set(df, l.falloff)), spot);
                atten = hn::Mul(atten, spot);
            }
        }
        const auto all = hn::Eq(zero, zero);
        accumulate(b.ambientSum[0] + i, all, atten, l.ambient.r);
        accumulate(b.ambientSum[1] + i, all, atten, l.ambient.g);
        accumulate(b.ambientSum[2] + i, all, atten, l.ambient.b);
        if (!HasNormal) continue; // no normal: lit as if N.L = 0, so ambient only
        const V nx = hn::LoadU(df, b.nx + i), ny = hn::LoadU(df, b.ny + i), nz = hn::LoadU(df, b.nz + i);
        const V ndotl = dot(nx, ny, nz, lx, ly, lz);
        const auto lit = hn::Gt(ndotl, zero);
        if (hn::AllFalse(df, lit)) continue;
        const V d = hn::Mul(ndotl, atten);
        accumulate(b.diffuseSum[0] + i, lit, d, l.diffuse.r);
        accumulate(b.diffuseSum[1] + i, lit, d, l.diffuse.g);
        accumulate(b.diffuseSum[2] + i, lit, d, l.diffuse.b);
        if (Specular) {
            V vx = zero, vy = zero, vz = hn::Set(df, -1.0f); // orthogonal viewer: towards -z in camera space
            if (LocalViewer) {
                const V px = hn::LoadU(df, b.px + i), py = hn::LoadU(df, b.py + i), pz = hn::LoadU(df, b.pz + i);
                const V len2 = dot(px, py, pz, px, py, pz);
                const V inv = hn::IfThenElseZero(hn::Gt(len2, zero), hn::Div(one, hn::Sqrt(len2)));
                vx = hn::Mul(hn::Neg(px), inv);
                vy = hn::Mul(hn::Neg(py), inv);
                vz = hn::Mul(hn::Neg(pz), inv);
            }
            const V hx = hn::Add(lx, vx), hy = hn::Add(ly, vy), hz = hn::Add(lz, vz);
            const V h2 = dot(hx, hy, hz, hx, hy, hz);
            // Light and viewer (nearly) opposite: no specular (see the scalar stage).
            const auto half = hn::And(lit, hn::Ge(h2, hn::Set(df, 1e-6f)));
            const V invH = hn::Div(one, hn::Sqrt(h2));
            const V ndoth = hn::Mul(dot(nx, ny, nz, hx, hy, hz), invH);
            const auto shiny = hn::And(half, hn::Gt(ndoth, zero));
            if (hn::AllFalse(df, shiny)) continue;
            const V sp = hn::Mul(powLanes(df, shiny, ndoth, hn::Set(df, power)), atten);
            accumulate(b.specularSum[0] + i, shiny, sp, l.specular.r);
            accumulate(b.specularSum[1] + i, shiny, sp, l.specular.g);
            accumulate(b.specularSum[2] + i, shiny, sp, l.specular.b);
            accumulate(b.specularSum[3] + i, shiny, sp, l.specular.a);
        }
    }
    return i;
}

unsigned LightLanes(LightKind kind, bool hasNormal, bool specular, bool localViewer, const LightConstants &l,
                    float power, VertexBatch &b)
{
    if (hn::Lanes(hn::ScalableTag<float>()) < 2) return 0;
    auto pick = [&](auto kindTag) -> unsigned {
        constexpr LightKind K = decltype(kindTag)::value;
        if (!hasNormal) return lightOnLanes<K, false, false, false>(l, power, b);
        if (!specular) return lightOnLanes<K, true, false, false>(l, power, b);
        return localViewer ? lightOnLanes<K, true, true, true>(l, power, b) : lightOnLanes<K, true, true, false>(l, power, b);
    };
    switch (kind) {
    case LightKind::Point: return pick(std::integral_constant<LightKind, LightKind::Point>());
    case LightKind::Spot: return pick(std::integral_constant<LightKind, LightKind::Spot>());
    default: return pick(std::integral_constant<LightKind, LightKind::Directional>());
    }
}

unsigned FinishLitLanes(const VertexRoutine &r, const FfpConstants &c, const VertexBatch &b, ClipVertex *out)
{
#if HWY_TARGET == HWY_SCALAR
    (void)r, (void)c, (void)b, (void)out;
    return 0; // the scalar combine takes them all
#else
    // Four vertices at a time: their eight colour channels are then two 4x4 transposes
    // from one vector per channel to one per vertex, stored into the vertices' colours.
    const hn::FixedTag<float, 4> d;
    using V = hn::Vec<decltype(d)>;
    const Color4 *material[4] = {&c.materialDiffuse, &c.materialAmbient, &c.materialSpecular, &c.materialEmissive};
    auto source = [&](int which, int ch, unsigned i) -> V {
        switch (r.sources[which]) {
        case ColorSource::VertexDiffuse: return hn::LoadU(d, b.diffuse[ch] + i);
        case ColorSource::VertexSpecular: return hn::LoadU(d, b.specular[ch] + i);
        default: return hn::Set(d, (&material[which]->r)[ch]);
        }
    };
    const float ga[3] = {c.globalAmbient.r, c.globalAmbient.g, c.globalAmbient.b};
    const unsigned n = b.count / 4 * 4;
    for (unsigned i = 0; i < n; i += 4) {
        V color[8];
        for (int ch = 0; ch < 3; ++ch) { // emissive + ambient * (global + lights') + diffuse * lights'
            const V ambient = hn::Mul(source(1, ch, i), hn::Add(hn::Set(d, ga[ch]), hn::LoadU(d, b.ambientSum[ch] + i)));
            const V v = hn::Add(hn::Add(source(3, ch, i), ambient), hn::Mul(source(0, ch, i), hn::LoadU(d, b.diffuseSum[ch] + i)));
            color[ch] = saturateLanes(d, v);
        }
        color[3] = saturateLanes(d, source(0, 3, i));
        for (int ch = 0; ch < 4; ++ch)
            color[4 + ch] = r.specular ? saturateLanes(d, hn::Mul(source(2, ch, i), hn::LoadU(d, b.specularSum[ch] + i)))
                                       : hn::Zero(d);
        for (int half = 0; half < 2; ++half) {
            const V *q = color + 4 * half; // R, G, B, A of four vertices
            const V rg01 = hn::InterleaveLower(d, q[0], q[1]), ba01 = hn::InterleaveLower(d, q[2], q[3]);
            const V rg23 = hn::InterleaveUpper(d, q[0], q[1]), ba23 = hn::InterleaveUpper(d, q[2], q[3]);
            hn::StoreU(hn::ConcatLowerLower(d, ba01, rg01), d, out[i].color + 4 * half);
            hn::StoreU(hn::ConcatUpperUpper(d, ba01, rg01), d, out[i + 1].color + 4 * half);
            hn::StoreU(hn::ConcatLowerLower(d, ba23, rg23), d, out[i + 2].color + 4 * half);
            hn::StoreU(hn::ConcatUpperUpper(d, ba23, rg23), d, out[i + 3].color + 4 * half);
        }
    }
    return n;
#endif
}

} // namespace d3d9emu::backend::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace d3d9emu::backend::cpu {
HWY_EXPORT(FetchLitLanes);
HWY_EXPORT(LightLanes);
HWY_EXPORT(FinishLitLanes);
unsigned finishLitLanes(const VertexRoutine &r, const FfpConstants &c, const VertexBatch &b, ClipVertex *out)
{
    return HWY_DYNAMIC_DISPATCH(FinishLitLanes)(r, c, b, out);
}
unsigned lightLanes(LightKind kind, bool hasNormal, bool specular, bool localViewer, const LightConstants &l,
                    float power, VertexBatch &b)
{
    return HWY_DYNAMIC_DISPATCH(LightLanes)(kind, hasNormal, specular, localViewer, l, power, b);
}
unsigned fetchLitLanes(const FfpConstants &c, const FvfLayout &layout, const VertexInput &in, uint32_t first,
                       VertexBatch &b, ClipVertex *out, bool hasNormal, bool normalize)
{
    return HWY_DYNAMIC_DISPATCH(FetchLitLanes)(c, layout, in, first, b, out, hasNormal, normalize);
}
} // namespace d3d9emu::backend::cpu
#endif
