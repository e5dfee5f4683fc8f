// scanIndices for every instruction set Highway targets, picked at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "api/index_range.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "api/index_range.h"

#include <algorithm>

HWY_BEFORE_NAMESPACE();
namespace d3d9emu::api::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
IndexRange rangeOf(const T *p, uint32_t count)
{
    const hn::ScalableTag<T> d;
    const size_t lanes = hn::Lanes(d);
    auto lo = hn::Set(d, std::numeric_limits<T>::max()), hi = hn::Zero(d);
    size_t i = 0;
    for (; i + lanes <= count; i += lanes) {
        const auto v = hn::LoadU(d, p + i);
        lo = hn::Min(lo, v);
        hi = hn::Max(hi, v);
    }
    IndexRange r;
    if (i > 0) r.min = hn::GetLane(hn::MinOfLanes(d, lo)), r.max = hn::GetLane(hn::MaxOfLanes(d, hi));
    for (; i < count; ++i) r.min = std::min<uint32_t>(r.min, p[i]), r.max = std::max<uint32_t>(r.max, p[i]);
    return r;
}

IndexRange ScanIndices(const uint8_t *data, bool index32, uint32_t first, uint32_t count)
{
    if (index32) return rangeOf(reinterpret_cast<const uint32_t *>(data) + first, count);
    return rangeOf(reinterpret_cast<const uint16_t *>(data) + first, count);
}

} // namespace d3d9emu::api::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace d3d9emu::api {
HWY_EXPORT(ScanIndices);
IndexRange scanIndices(const uint8_t *data, bool index32, uint32_t first, uint32_t count)
{
    return HWY_DYNAMIC_DISPATCH(ScanIndices)(data, index32, first, count);
}
} // namespace d3d9emu::api
#endif
