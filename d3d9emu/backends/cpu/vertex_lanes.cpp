#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "backends/cpu/vertex_lanes.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "backends/cpu/vertex_lanes.h"

#include <cfloat>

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

} // namespace d3d9emu::backend::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace d3d9emu::backend::cpu {
HWY_EXPORT(FetchLitLanes);
unsigned fetchLitLanes(const FfpConstants &c, const FvfLayout &layout, const VertexInput &in, uint32_t first,
                       VertexBatch &b, ClipVertex *out, bool hasNormal, bool normalize)
{
    return HWY_DYNAMIC_DISPATCH(FetchLitLanes)(c, layout, in, first, b, out, hasNormal, normalize);
}
} // namespace d3d9emu::backend::cpu
#endif
