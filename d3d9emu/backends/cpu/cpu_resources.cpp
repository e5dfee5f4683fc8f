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
    tilesX_ = (desc.width + kTileSize - 1) / kTileSize;
    tilesY_ = (desc.height + kTileSize - 1) / kTileSize;
    tiles_.assign(size_t(tilesX_) * tilesY_, 0);
}

void CpuSurface::clear(uint32_t value, uint32_t keep)
{
    if (keep == 0) { // every bit replaced: whatever was pending is moot
        clears_.assign(1, Clear{value, 0});
        std::fill(tiles_.begin(), tiles_.end(), uint8_t(1));
        return;
    }
    // A pending clear followed by this one is one clear; tiles up to date take this one.
    for (Clear &c : clears_) c = Clear{(c.value & keep) | value, c.keep & keep};
    clears_.push_back(Clear{value, keep});
    for (uint8_t &state : tiles_)
        if (state == 0) state = uint8_t(clears_.size());
    // The same clear twice is one entry; entries no tile uses go.
    std::vector<Clear> merged;
    std::vector<uint8_t> renumbered(clears_.size() + 1, 0);
    for (uint8_t &state : tiles_) {
        if (renumbered[state] == 0) {
            const Clear &c = clears_[state - 1];
            auto same = std::find(merged.begin(), merged.end(), c);
            if (same == merged.end()) same = merged.insert(merged.end(), c);
            renumbered[state] = uint8_t(same - merged.begin() + 1);
        }
        state = renumbered[state];
    }
    clears_ = std::move(merged);
    // Each clear that keeps bits can add an entry: past a few, write them all.
    if (clears_.size() > 8) settle();
}

void CpuSurface::fill(unsigned x0, unsigned y0, unsigned x1, unsigned y1, uint32_t value, uint32_t keep)
{
    for (unsigned y = y0; y < y1; ++y) {
        uint32_t *p = reinterpret_cast<uint32_t *>(row(y));
        if (keep == 0) std::fill(p + x0, p + x1, value);
        else
            for (unsigned x = x0; x < x1; ++x) p[x] = (p[x] & keep) | value;
    }
}

void CpuSurface::settle()
{
    if (clears_.empty()) return;
    for (unsigned ty = 0; ty < tilesY_; ++ty)
        for (unsigned tx = 0; tx < tilesX_; ++tx) writeTile(tx, ty);
    clears_.clear();
}

uint8_t *CpuSurface::lock(const RECT *rect, DWORD, INT *pitch)
{
    if (desc_.depthStencil) return nullptr;
    settle();
    *pitch = INT(pitch_);
    if (!rect) return bytes_.get();
    return bytes_.get() + size_t(rect->top) * pitch_ + size_t(rect->left) * bytesPerPixel(desc_.format);
}

} // namespace d3d9emu::backend::cpu
