// FNV-1a over bytes: the hash of the plain-byte keys (FfpKey and the Vulkan backend's
// shader and pipeline keys) and of generated shader text.
#pragma once

#include <cstddef>
#include <cstdint>

namespace d3d9emu {

constexpr uint64_t kFnv1aOffset = 1469598103934665603ull;

// `h`: the offset basis, or another starting value to keep families of hashes apart.
inline uint64_t fnv1a(const void *data, size_t size, uint64_t h = kFnv1aOffset)
{
    const unsigned char *p = static_cast<const unsigned char *>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

} // namespace d3d9emu
