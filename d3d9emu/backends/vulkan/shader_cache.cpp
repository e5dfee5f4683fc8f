#include "backends/vulkan/shader_cache.h"
#include "util/hash.h"
#include "util/log.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace d3d9emu::backend::vk {

std::string temporaryPathFor(const std::string &path)
{
    static std::atomic<uint64_t> counter{0};
    return path + ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

std::string cacheDirectory()
{
    std::filesystem::path base;
    if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) base = xdg;
    else if (const char *home = std::getenv("HOME"); home && *home) base = std::filesystem::path(home) / ".cache";
    else return "";
    // v1: the layout of this folder; the shader writer's changes show in the source hashes.
    const std::filesystem::path dir = base / "d3d9emu" / "v1";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return ec ? "" : dir.string();
}

bool compileGlsl(const std::string &glsl, VkShaderStageFlagBits stage, std::vector<uint32_t> &spirv, std::string &log)
{
    static const bool initialised = glslang::InitializeProcess();
    (void)initialised;
    const EShLanguage language = stage == VK_SHADER_STAGE_VERTEX_BIT     ? EShLangVertex
                                 : stage == VK_SHADER_STAGE_GEOMETRY_BIT ? EShLangGeometry
                                                                         : EShLangFragment;
    glslang::TShader shader(language);
    const char *text = glsl.c_str();
    shader.setStrings(&text, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
        log = shader.getInfoLog();
        return false;
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
        log = program.getInfoLog();
        return false;
    }
    spirv.clear();
    glslang::GlslangToSpv(*program.getIntermediate(language), spirv);
    return !spirv.empty();
}

ShaderCache::ShaderCache(VkDevice device, std::string directory) : device_(device), directory_(std::move(directory)) {}

ShaderCache::~ShaderCache()
{
    for (auto &entry : modules_) vkDestroyShaderModule(device_, entry.second, nullptr);
}

ShaderCacheStats ShaderCache::stats() const
{
    const std::lock_guard<std::mutex> guard(mutex_);
    return stats_;
}

bool ShaderCache::load(const std::string &path, std::vector<uint32_t> &spirv) const
{
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return false;
    const std::streamsize size = in.tellg();
    if (size <= 0 || size % 4 != 0) return false;
    spirv.resize(size_t(size) / 4);
    in.seekg(0);
    in.read(reinterpret_cast<char *>(spirv.data()), size);
    return bool(in) && spirv[0] == 0x07230203u; // SPIR-V's magic number
}

void ShaderCache::store(const std::string &path, const std::vector<uint32_t> &spirv) const
{
    // Written beside, then renamed: a reader never sees half a file, and two processes
    // sharing the folder never write the same file.
    const std::string temporary = temporaryPathFor(path);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) return;
        out.write(reinterpret_cast<const char *>(spirv.data()), std::streamsize(spirv.size() * 4));
        if (!out) return;
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) std::filesystem::remove(temporary, ec);
}

VkShaderModule ShaderCache::module(const std::string &glsl, VkShaderStageFlagBits stage)
{
    const uint64_t hash = fnv1a(glsl.data(), glsl.size(), kFnv1aOffset ^ uint32_t(stage));
    {
        const std::lock_guard<std::mutex> guard(mutex_);
        if (auto it = modules_.find(hash); it != modules_.end()) {
            ++stats_.memoryHits;
            return it->second;
        }
    }
    // Loaded or compiled without the lock, so that a compile on the compiler thread
    // (D3D9EMU_VK_SHADERS=async) never holds up a draw that finds its shader in memory.
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.spv", (unsigned long long)hash);
    const std::string path = directory_.empty() ? "" : directory_ + "/" + name;
    std::vector<uint32_t> spirv;
    const bool fromDisk = !path.empty() && load(path, spirv);
    uint64_t compileMicros = 0;
    if (!fromDisk) {
        const auto start = std::chrono::steady_clock::now();
        std::string log;
        if (!compileGlsl(glsl, stage, spirv, log)) {
            logError("a generated shader does not compile: %s\n%s", log.c_str(), glsl.c_str());
            return VK_NULL_HANDLE;
        }
        compileMicros = uint64_t(
            std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count());
        if (!path.empty()) store(path, spirv);
    }
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size() * 4;
    info.pCode = spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    if (vkCreateShaderModule(device_, &info, nullptr, &module) != VK_SUCCESS) return VK_NULL_HANDLE;
    const std::lock_guard<std::mutex> guard(mutex_);
    if (fromDisk) ++stats_.diskHits;
    else ++stats_.compiles, stats_.compileMicros += compileMicros;
    const auto inserted = modules_.emplace(hash, module);
    if (!inserted.second) vkDestroyShaderModule(device_, module, nullptr); // the other thread made it first
    return inserted.first->second;
}

} // namespace d3d9emu::backend::vk
