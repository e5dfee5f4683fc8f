// What the files on Highway's lanes share (pixel_span.cpp, vertex_lanes.cpp), once for
// each target they are built for: included after <hwy/highway.h>, outside any namespace.
#if defined(D3D9EMU_BACKENDS_CPU_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef D3D9EMU_BACKENDS_CPU_LANES_INL_H_
#undef D3D9EMU_BACKENDS_CPU_LANES_INL_H_
#else
#define D3D9EMU_BACKENDS_CPU_LANES_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace d3d9emu::backend::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Lane-wise saturate to [0, 1] with NaN as 0: the scalar code's saturate().
template <class D, class V>
HWY_INLINE V saturateLanes(D d, V v)
{
    const V one = hn::Set(d, hn::TFromD<D>(1));
    v = hn::IfThenElseZero(hn::Gt(v, hn::Zero(d)), v); // NaN and negatives to 0
    return hn::IfThenElse(hn::Lt(v, one), v, one);
}

} // namespace d3d9emu::backend::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
