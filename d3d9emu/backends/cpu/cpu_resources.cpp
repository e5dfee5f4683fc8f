#include "backends/cpu/cpu_resources.h"

#include <algorithm>
#include <cstring>
#include <new>

#include <sys/mman.h>

namespace d3d9emu::backend::cpu {

CpuSurface::CpuSurface(const SurfaceDesc &desc) : Surface(desc)
{
    const unsigned bpp = desc.depthStencil ? 4 : bytesPerPixel(desc.format);
    pitch_ = desc.width * bpp;
    // A tile's rows are a whole target row apart, so each row is on a page of its own:
    // with 4 KiB pages the shading loops wait on page walks (dear ones in a virtual
    // machine). Large targets go on 2 MiB pages where the kernel has them.
    const size_t bytes = std::max<size_t>(size_t(pitch_) * desc.height, 1);
    constexpr size_t kHugePage = size_t(2) << 20;
    const bool huge = bytes >= kHugePage;
    const size_t allocated = huge ? (bytes + kHugePage - 1) / kHugePage * kHugePage : bytes;
    bytes_.reset(static_cast<uint8_t *>(huge ? std::aligned_alloc(kHugePage, allocated) : std::malloc(allocated)));
    if (!bytes_) throw std::bad_alloc();
    if (huge) madvise(bytes_.get(), allocated, MADV_HUGEPAGE);
    std::memset(bytes_.get(), 0, bytes);
    if (desc.depthStencil) depthMax_ = desc.format == D3DFMT_D16 ? 0xFFFFu : 0xFFFFFFu;
}

uint8_t *CpuSurface::lock(const RECT *rect, DWORD, INT *pitch)
{
    if (desc_.depthStencil) return nullptr;
    *pitch = INT(pitch_);
    if (!rect) return bytes_.get();
    return bytes_.get() + size_t(rect->top) * pitch_ + size_t(rect->left) * bytesPerPixel(desc_.format);
}

} // namespace d3d9emu::backend::cpu
