// The Vulkan backend: each draw's FfpKey becomes a pair of generated shaders, and each
// (shaders, vertex layout, topology, output state) a pipeline; D3D9's pixel rules are
// mapped in the vertex shader and the pipeline state, so that it covers and colours the
// same pixels as the CPU backend. Work is recorded into batches and submitted when a
// result is needed: a lock of what the GPU wrote, a copy, Present (through wait()).
#pragma once

#include "backends/backend.h"
#include "backends/vulkan/ffp_shaders.h"
#include "backends/vulkan/shader_cache.h"
#include "backends/vulkan/vulkan_device.h"
#include "backends/vulkan/vulkan_swapchain.h"
#include "util/config.h"

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace d3d9emu::backend::vk {

class VulkanBackend;

class VulkanBuffer final : public Buffer {
public:
    VulkanBuffer(VulkanBackend &owner, uint32_t size) : owner_(owner), size_(size) {}
    ~VulkanBuffer() override;
    bool init();
    uint32_t size() const override { return size_; }
    uint8_t *lock(uint32_t offset, uint32_t size, DWORD flags) override;
    void unlock() override;
    // The current memory, marked as read by the batch being recorded.
    VkBuffer use();

private:
    struct Version {
        VkBuffer buffer = VK_NULL_HANDLE;
        Allocation memory;
        uint64_t lastUse = 0; // the batch that last read it
    };
    bool makeVersion(Version &out);

    VulkanBackend &owner_;
    uint32_t size_;
    Version current_;
    std::vector<Version> retired_; // earlier memory of DISCARD locks, reused once the GPU is done
    unsigned locks_ = 0;
};

class VulkanSurface final : public Surface {
public:
    VulkanSurface(VulkanBackend &owner, const SurfaceDesc &desc);
    ~VulkanSurface() override;
    uint8_t *lock(const RECT *rect, DWORD flags, INT *pitch) override;
    void unlock() override;

private:
    friend class VulkanBackend;
    // Which copy is newer: the memory Lock returns, or the image the GPU draws into.
    enum class Newer { Neither, Memory, Image };

    VulkanBackend &owner_;
    std::vector<uint8_t> memory_; // colour surfaces: D3D9's layout, pitch = width * bytes per pixel
    uint32_t pitch_ = 0;
    VkImage image_ = VK_NULL_HANDLE; // made when first drawn into or cleared
    VkImageView view_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    Allocation imageMemory_;
    VkBuffer readback_ = VK_NULL_HANDLE;
    Allocation readbackMemory_;
    Newer newer_ = Newer::Neither;
    DWORD lockFlags_ = 0;
};

// A sampled image with its levels; update() copies a level through the upload ring in
// the batch being recorded, so earlier draws keep the pixels they were recorded with.
class VulkanTexture final : public Texture {
public:
    VulkanTexture(VulkanBackend &owner, const TextureDesc &desc) : Texture(desc), owner_(owner) {}
    ~VulkanTexture() override;
    bool init();
    void update(unsigned image, unsigned level, const uint32_t *argb) override;
    void generateSublevels(unsigned image) override;

private:
    friend class VulkanBackend;
    VulkanBackend &owner_;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    Allocation memory_;
    uint64_t lastUse_ = 0;
};

class VulkanBackend final : public Backend {
public:
    // Null with one line on stderr when there is no usable Vulkan device.
    static std::unique_ptr<Backend> create(const Config &config);
    ~VulkanBackend() override;

    const char *name() const override { return "vulkan"; }
    std::unique_ptr<Buffer> createBuffer(uint32_t size) override;
    std::unique_ptr<Surface> createSurface(const SurfaceDesc &desc) override;
    std::unique_ptr<Texture> createTexture(const TextureDesc &desc) override;
    void clear(const ClearCall &call) override;
    void draw(const DrawCall &call) override;
    void copy(Surface &src, const RECT *srcRect, Surface &dst, const RECT *dstRect, CopyFilter filter) override;
    void copyToTexture(Surface &src, Texture &dst, unsigned image, unsigned level) override;
    void wait() override;
    uint64_t fence() override;
    bool done(uint64_t fence, bool flush) override;
    bool present(Surface &backBuffer, HWND window) override;
    Statistics statistics() const override;

    VulkanDevice &device() { return *device_; }
    // Ends dynamic rendering so that copies and barriers can be recorded.
    void endRendering();
    // Brings the surface's memory up to date with its image (submits and waits).
    void readBack(VulkanSurface &surface);

private:
    friend class VulkanSurface;
    friend class VulkanTexture;

    struct UploadChunk {
        VkBuffer buffer = VK_NULL_HANDLE;
        Allocation memory;
        VkDeviceSize size = 0, used = 0;
        uint64_t lastUse = 0;
        VkDescriptorSet uniforms = VK_NULL_HANDLE;
    };
    struct Upload {
        UploadChunk *chunk;
        VkDeviceSize offset;
        uint8_t *data;
    };
    struct PipelineKey {
        ShaderKey shader;
        int16_t normal, diffuse, specular, pointSize;
        int16_t texCoord[kMaxTextureStages];     // the sets the stages read: byte offset...
        uint8_t texCoordSize[kMaxTextureStages]; // ...and floats (0: not read)
        uint8_t positionFloats, topology, cull, fill, zEnable, zWrite, zFunc, blendEnable, srcBlend, destBlend,
            blendOp, writeMask, targetHasAlpha;
        uint8_t separateAlpha, srcBlendAlpha, destBlendAlpha, blendOpAlpha;
        uint8_t stencilEnable, stencilMask, stencilWriteMask, depthBias;
        uint8_t stencil[2][4]; // clockwise, counter-clockwise: func, fail, depth fail, pass
        uint8_t unused = 0;    // (no byte of the key is padding: it is hashed and compared as bytes)
        uint32_t stride;
        uint32_t depthFormat;

        PipelineKey() { std::memset(static_cast<void *>(this), 0, sizeof *this); }
        bool operator==(const PipelineKey &o) const { return std::memcmp(this, &o, sizeof *this) == 0; }
    };
    struct PipelineKeyHash {
        size_t operator()(const PipelineKey &k) const;
    };
    struct SamplerHash {
        size_t operator()(const SamplerState &s) const;
    };

    VulkanBackend(const Config &config, std::unique_ptr<VulkanDevice> device);
    bool init();
    Upload upload(VkDeviceSize size, VkDeviceSize alignment);
    bool ensureImage(VulkanSurface &surface);
    // The image holds the newest pixels: uploads the memory's if they are newer.
    void syncImage(VulkanSurface &surface);
    void beginRendering(VulkanSurface *target, VulkanSurface *depth);
    void barrier();
    // The pipeline for `key`; null while the compiler thread makes it (async mode) or when
    // it cannot be made.
    VkPipeline pipelineFor(const PipelineKey &key);
    VkPipeline createPipeline(const PipelineKey &key, bool &cacheHit);
    // compare: a Depth texture's sampler (ref <= depth, before filtering).
    VkSampler samplerFor(const SamplerState &state, bool compare);
    // The image format of a D3D9 depth-stencil format: of its surfaces and its depth textures
    // alike (depth copies between them need one format), drawable and sampled.
    VkFormat depthFormatFor(D3DFORMAT format) const;
    void compileLoop();
    void loadPipelineCache();
    void savePipelineCache();

    const Config config_;
    std::unique_ptr<VulkanDevice> device_;
    std::unique_ptr<ShaderCache> shaders_;
    std::string cacheDir_;
    VkPipelineCache pipelineCache_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout textureLayout_ = VK_NULL_HANDLE; // set 1, pushed (null without push descriptors)
    std::unordered_map<SamplerState, VkSampler, SamplerHash> samplers_[2]; // by sampling: colour, depth compare
    std::vector<VkDescriptorPool> descriptorPools_;
    uint32_t setsLeft_ = 0;
    std::vector<std::unique_ptr<UploadChunk>> chunks_;
    UploadChunk *chunk_ = nullptr; // the one being filled
    std::unordered_map<PipelineKey, VkPipeline, PipelineKeyHash> pipelines_;

    // The attachments of the rendering in progress, if one is.
    bool rendering_ = false;
    VulkanSurface *renderTarget_ = nullptr;
    VulkanSurface *depthStencil_ = nullptr;
    // D3D9EMU_VK_SHADERS: specialized (a key's shaders compiled before its first draw),
    // async (compiled on a thread while the uber-shader draws), uber (the uber-shader only).
    enum class ShaderMode { Specialized, Async, Uber } mode_;
    mutable std::mutex compileMutex_;
    std::condition_variable compileWake_;
    std::deque<PipelineKey> compileQueue_;
    std::unordered_set<PipelineKey, PipelineKeyHash> compiling_;
    std::unordered_map<PipelineKey, VkPipeline, PipelineKeyHash> compiled_; // made, not yet taken
    std::thread compiler_;
    bool stopping_ = false;
    uint64_t pipelineCacheHits_ = 0; // guarded by compileMutex_: both threads make pipelines
    VkQueryPool occlusion_ = VK_NULL_HANDLE;
    std::map<HWND, std::unique_ptr<Swapchain>> swapchains_; // one a window presented to
    bool swapchainFailed_ = false; // said once why, then the device presents through SDL

    std::unordered_set<FfpKey, FfpKeyHash> keys_;
    Statistics stats_;
};

} // namespace d3d9emu::backend::vk
