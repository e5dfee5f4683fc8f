// Buffer and surface memory of the CPU backend: plain heap memory, so every lock is immediate.
#pragma once

#include "backends/backend.h"

#include <cstdlib>
#include <memory>
#include <vector>

namespace d3d9emu::backend::cpu {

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
class CpuSurface final : public Surface {
public:
    explicit CpuSurface(const SurfaceDesc &desc);
    uint8_t *lock(const RECT *rect, DWORD flags, INT *pitch) override;
    void unlock() override {}

    uint32_t pitch() const { return pitch_; }
    uint8_t *row(UINT y) { return bytes_.get() + size_t(y) * pitch_; }
    uint32_t *pixels32() { return reinterpret_cast<uint32_t *>(bytes_.get()); }
    // Largest depth value of the format: 0xFFFF for D16, 0xFFFFFF for D24.
    uint32_t depthMax() const { return depthMax_; }

private:
    struct Free {
        void operator()(uint8_t *p) const { std::free(p); }
    };
    std::unique_ptr<uint8_t[], Free> bytes_;
    uint32_t pitch_ = 0;
    uint32_t depthMax_ = 0;
};

} // namespace d3d9emu::backend::cpu
