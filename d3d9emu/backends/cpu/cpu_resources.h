// Buffer and surface memory of the CPU backend: plain heap memory, so every lock is immediate.
#pragma once

#include "backends/backend.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

namespace d3d9emu::backend::cpu {

// The rasteriser's tiles, and the unit in which surfaces write deferred clears.
constexpr int kTileSize = 64;

class CpuBuffer final : public Buffer {
public:
    explicit CpuBuffer(uint32_t size) : bytes_(size) {}
    uint32_t size() const override { return uint32_t(bytes_.size()); }
    uint8_t *lock(uint32_t offset, uint32_t, DWORD) override { return bytes_.data() + offset; }
    void unlock() override {}
    const uint8_t *data() const { return bytes_.data(); }

private:
    std::vector<uint8_t> bytes_;
};

// Colour surfaces keep their D3D9 memory layout (pitch = width * bytes per pixel).
// Depth-stencil surfaces keep one 32-bit word per pixel: the depth quantised to the
// format's bits in the low 24 (or 16) bits, stencil in the top 8.
//
// A clear of the whole surface is written later, a tile at a time: a tile when the
// rasteriser first draws into it (on the thread that draws it, which then finds the
// tile in its cache), every other one when the memory is next used (lock(), copies,
// clears of part of the surface, lines and points). D3D9 programs clear every frame
// and draw into part of the target.
class CpuSurface final : public Surface {
public:
    explicit CpuSurface(const SurfaceDesc &desc);
    uint8_t *lock(const RECT *rect, DWORD flags, INT *pitch) override;
    void unlock() override {}

    // The memory as it is: with clears still pending (settle() first, or writeTile()).
    uint32_t pitch() const { return pitch_; }
    uint8_t *row(UINT y) { return bytes_.get() + size_t(y) * pitch_; }
    uint32_t *pixels32() { return reinterpret_cast<uint32_t *>(bytes_.get()); }
    // Largest depth value of the format: 0xFFFF for D16, 0xFFFFFF for D24.
    uint32_t depthMax() const { return depthMax_; }

    // Every 32-bit pixel becomes (pixel & keep) | value, deferred.
    void clear(uint32_t value, uint32_t keep);
    // Writes the pending clear of tile (tx, ty) of kTileSize pixels, if any. Different
    // tiles may be written by different threads at once.
    void writeTile(unsigned tx, unsigned ty)
    {
        if (clears_.empty() || tx >= tilesX_ || ty >= tilesY_) return;
        uint8_t &state = tiles_[size_t(ty) * tilesX_ + tx];
        if (state == 0) return;
        fillTile(tx, ty, clears_[state - 1]);
        state = 0;
    }
    bool clearPending() const { return !clears_.empty(); }
    // Writes every pending tile.
    void settle();
    // Every 32-bit pixel of [x0, x1) x [y0, y1) becomes (pixel & keep) | value, now.
    void fill(unsigned x0, unsigned y0, unsigned x1, unsigned y1, uint32_t value, uint32_t keep);

private:
    struct Clear {
        uint32_t value, keep;
        bool operator==(const Clear &o) const { return value == o.value && keep == o.keep; }
    };
    void fillTile(unsigned tx, unsigned ty, const Clear &c)
    {
        fill(tx * kTileSize, ty * kTileSize, std::min(desc_.width, (tx + 1) * kTileSize),
             std::min(desc_.height, (ty + 1) * kTileSize), c.value, c.keep);
    }

    struct Free {
        void operator()(uint8_t *p) const { std::free(p); }
    };
    std::unique_ptr<uint8_t[], Free> bytes_;
    uint32_t pitch_ = 0;
    uint32_t depthMax_ = 0;
    // Per tile: 0 when its memory is up to date, else 1 + its pending clear in clears_.
    // Tiles cleared before and not drawn since compose a later clear with their own.
    std::vector<uint8_t> tiles_;
    std::vector<Clear> clears_;
    unsigned tilesX_ = 0, tilesY_ = 0;
};

} // namespace d3d9emu::backend::cpu
