#include "backends/cpu/cpu_resources.h"

namespace d3d9emu::backend::cpu {

CpuSurface::CpuSurface(const SurfaceDesc &desc) : Surface(desc)
{
    const unsigned bpp = desc.depthStencil ? 4 : bytesPerPixel(desc.format);
    pitch_ = desc.width * bpp;
    bytes_.assign(size_t(pitch_) * desc.height, 0);
    if (desc.depthStencil) depthMax_ = desc.format == D3DFMT_D16 ? 0xFFFFu : 0xFFFFFFu;
}

uint8_t *CpuSurface::lock(const RECT *rect, DWORD, INT *pitch)
{
    if (desc_.depthStencil) return nullptr;
    *pitch = INT(pitch_);
    if (!rect) return bytes_.data();
    return bytes_.data() + size_t(rect->top) * pitch_ + size_t(rect->left) * bytesPerPixel(desc_.format);
}

} // namespace d3d9emu::backend::cpu
