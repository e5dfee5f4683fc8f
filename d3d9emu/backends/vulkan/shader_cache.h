// GLSL to SPIR-V through the glslang library, remembered in memory by source and on disk
// as SPIR-V named by the source's hash, so that a second run compiles nothing.
#pragma once

#include "backends/vulkan/vulkan_api.h"

#include <cstdint>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace d3d9emu::backend::vk {

// $XDG_CACHE_HOME/d3d9emu/v1 (else ~/.cache/d3d9emu/v1), made if missing; "" if it cannot be.
std::string cacheDirectory();
// A name beside `path` that no other writer, in this process or another, uses.
std::string temporaryPathFor(const std::string &path);

struct ShaderCacheStats {
    uint64_t compiles = 0;
    uint64_t compileMicros = 0;
    uint64_t memoryHits = 0;
    uint64_t diskHits = 0;
};

class ShaderCache {
public:
    ShaderCache(VkDevice device, std::string directory);
    ~ShaderCache();
    ShaderCache(const ShaderCache &) = delete;
    ShaderCache &operator=(const ShaderCache &) = delete;

    // The module for this source; VK_NULL_HANDLE (with the compiler's log on stderr) when
    // it does not compile, which only a bug in the shader writer can cause.
    VkShaderModule module(const std::string &glsl, VkShaderStageFlagBits stage);
    ShaderCacheStats stats() const;

private:
    bool load(const std::string &path, std::vector<uint32_t> &spirv) const;
    void store(const std::string &path, const std::vector<uint32_t> &spirv) const;

    VkDevice device_;
    std::string directory_;
    mutable std::mutex mutex_;
    std::unordered_map<uint64_t, VkShaderModule> modules_;
    ShaderCacheStats stats_;
};

bool compileGlsl(const std::string &glsl, VkShaderStageFlagBits stage, std::vector<uint32_t> &spirv, std::string &log);

} // namespace d3d9emu::backend::vk
