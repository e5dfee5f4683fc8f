#include "backends/vulkan/vulkan_backend.h"
#include "util/hash.h"
#include "util/log.h"

#include <algorithm>
#include <type_traits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <new>

namespace d3d9emu::backend::vk {

namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_B8G8R8A8_UNORM; // D3DFMT_A8R8G8B8's bytes in memory
constexpr VkDeviceSize kUploadChunkSize = 4ull << 20;
constexpr uint32_t kSetsPerPool = 64;

bool hasStencil(VkFormat f) { return f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D32_SFLOAT_S8_UINT; }

bool makeBuffer(VulkanDevice &device, VkDeviceSize size, VkBufferUsageFlags usage, VkBuffer &buffer, Allocation &memory)
{
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = std::max<VkDeviceSize>(size, 4);
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (vkCreateBuffer(device.device(), &info, nullptr, &buffer) != VK_SUCCESS) return false;
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device.device(), buffer, &req);
    if (!device.memory().allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                  memory)) {
        vkDestroyBuffer(device.device(), buffer, nullptr);
        buffer = VK_NULL_HANDLE;
        return false;
    }
    vkBindBufferMemory(device.device(), buffer, memory.memory, memory.offset);
    return true;
}

void destroyBufferLater(VulkanDevice &device, VkBuffer buffer, const Allocation &memory)
{
    if (!buffer) return;
    device.releaseLater([&device, buffer, memory] {
        vkDestroyBuffer(device.device(), buffer, nullptr);
        device.memory().free(memory);
    });
}

void destroyImageLater(VulkanDevice &device, VkImage image, VkImageView view, const Allocation &memory)
{
    if (!image) return;
    device.releaseLater([&device, image, view, memory] {
        vkDestroyImageView(device.device(), view, nullptr);
        vkDestroyImage(device.device(), image, nullptr);
        device.memory().free(memory);
    });
}

VkBlendFactor blendFactor(D3DBLEND f, bool targetHasAlpha)
{
    switch (f) {
    case D3DBLEND_ZERO: return VK_BLEND_FACTOR_ZERO;
    case D3DBLEND_ONE: return VK_BLEND_FACTOR_ONE;
    case D3DBLEND_SRCCOLOR: return VK_BLEND_FACTOR_SRC_COLOR;
    case D3DBLEND_INVSRCCOLOR: return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
    case D3DBLEND_SRCALPHA: return VK_BLEND_FACTOR_SRC_ALPHA;
    case D3DBLEND_INVSRCALPHA: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    // X8R8G8B8 has no alpha: its destination alpha reads as 1.
    case D3DBLEND_DESTALPHA: return targetHasAlpha ? VK_BLEND_FACTOR_DST_ALPHA : VK_BLEND_FACTOR_ONE;
    case D3DBLEND_INVDESTALPHA: return targetHasAlpha ? VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA : VK_BLEND_FACTOR_ZERO;
    case D3DBLEND_DESTCOLOR: return VK_BLEND_FACTOR_DST_COLOR;
    case D3DBLEND_INVDESTCOLOR: return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
    case D3DBLEND_SRCALPHASAT: return targetHasAlpha ? VK_BLEND_FACTOR_SRC_ALPHA_SATURATE : VK_BLEND_FACTOR_ZERO;
    case D3DBLEND_BLENDFACTOR: return VK_BLEND_FACTOR_CONSTANT_COLOR;
    case D3DBLEND_INVBLENDFACTOR: return VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR;
    default: return VK_BLEND_FACTOR_ZERO; // dual-source factors: not in fixed function
    }
}

VkBlendOp blendOp(D3DBLENDOP op)
{
    switch (op) {
    case D3DBLENDOP_SUBTRACT: return VK_BLEND_OP_SUBTRACT;
    case D3DBLENDOP_REVSUBTRACT: return VK_BLEND_OP_REVERSE_SUBTRACT;
    case D3DBLENDOP_MIN: return VK_BLEND_OP_MIN;
    case D3DBLENDOP_MAX: return VK_BLEND_OP_MAX;
    default: return VK_BLEND_OP_ADD;
    }
}

VkPrimitiveTopology topology(D3DPRIMITIVETYPE p)
{
    switch (p) {
    case D3DPT_POINTLIST: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    case D3DPT_LINELIST: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case D3DPT_LINESTRIP: return VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
    case D3DPT_TRIANGLESTRIP: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    case D3DPT_TRIANGLEFAN: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN;
    default: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    }
}

} // namespace

// --- Buffers ------------------------------------------------------------------------------

bool VulkanBuffer::makeVersion(Version &out)
{
    out = Version{};
    return makeBuffer(owner_.device(), size_,
                      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT, out.buffer, out.memory);
}

bool VulkanBuffer::init()
{
    if (!makeVersion(current_)) return false;
    std::memset(current_.memory.mapped, 0, size_);
    return true;
}

VulkanBuffer::~VulkanBuffer()
{
    destroyBufferLater(owner_.device(), current_.buffer, current_.memory);
    for (const Version &v : retired_) destroyBufferLater(owner_.device(), v.buffer, v.memory);
}

uint8_t *VulkanBuffer::lock(uint32_t offset, uint32_t, DWORD flags)
{
    VulkanDevice &device = owner_.device();
    const bool inFlight = !device.completed(current_.lastUse);
    if (locks_++ > 0 || !inFlight || (flags & (D3DLOCK_NOOVERWRITE | D3DLOCK_READONLY))) {
        // NOOVERWRITE promises not to touch what the GPU reads; the GPU never writes buffers.
    } else if (flags & D3DLOCK_DISCARD) {
        // New memory, so that the draws in flight still read the old contents.
        retired_.push_back(current_);
        auto done = std::find_if(retired_.begin(), retired_.end() - 1,
                                 [&](const Version &v) { return device.completed(v.lastUse); });
        if (done != retired_.end() - 1) {
            current_ = *done;
            retired_.erase(done);
        } else if (!makeVersion(current_)) {
            current_ = retired_.back(); // out of memory: wait instead of renaming
            retired_.pop_back();
            device.waitFor(current_.lastUse);
        }
    } else {
        device.waitFor(current_.lastUse); // only the batches up to the last that read it
    }
    return current_.memory.mapped + offset;
}

void VulkanBuffer::unlock()
{
    if (locks_ > 0) --locks_;
}

VkBuffer VulkanBuffer::use()
{
    current_.lastUse = owner_.device().recordingSerial();
    return current_.buffer;
}

// --- Surfaces -----------------------------------------------------------------------------

VulkanSurface::VulkanSurface(VulkanBackend &owner, const SurfaceDesc &desc) : Surface(desc), owner_(owner)
{
    if (!desc.depthStencil) {
        pitch_ = desc.width * bytesPerPixel(desc.format);
        memory_.assign(size_t(pitch_) * desc.height, 0);
    }
}

VulkanSurface::~VulkanSurface()
{
    if (owner_.renderTarget_ == this || owner_.depthStencil_ == this) owner_.endRendering();
    if (owner_.renderTarget_ == this) owner_.renderTarget_ = nullptr;
    if (owner_.depthStencil_ == this) owner_.depthStencil_ = nullptr;
    VulkanDevice &device = owner_.device();
    destroyImageLater(device, image_, view_, imageMemory_);
    destroyBufferLater(device, readback_, readbackMemory_);
}

uint8_t *VulkanSurface::lock(const RECT *rect, DWORD flags, INT *pitch)
{
    if (desc_.depthStencil) return nullptr;
    if (newer_ == Newer::Image) owner_.readBack(*this);
    lockFlags_ = flags;
    *pitch = INT(pitch_);
    const size_t offset = rect ? size_t(rect->top) * pitch_ + size_t(rect->left) * bytesPerPixel(desc_.format) : 0;
    return memory_.data() + offset;
}

void VulkanSurface::unlock()
{
    if (!(lockFlags_ & D3DLOCK_READONLY)) newer_ = Newer::Memory;
}

// --- Textures -----------------------------------------------------------------------------

VulkanTexture::~VulkanTexture() { destroyImageLater(owner_.device(), image_, view_, memory_); }

bool VulkanTexture::init()
{
    VulkanDevice &device = owner_.device();
    VkDevice dev = device.device();
    const bool cube = desc_.kind == TextureKind::Cube, volume = desc_.kind == TextureKind::Volume;
    const bool depth = desc_.kind == TextureKind::Depth;
    const VkFormat format = depth ? owner_.depthFormatFor(desc_.depthFormat) : kColorFormat;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.flags = cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
    info.imageType = volume ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {desc_.width, desc_.height, volume ? desc_.depth : 1};
    info.mipLevels = desc_.levels;
    info.arrayLayers = imagesOf(desc_.kind);
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    // (A source too: AUTOGENMIPMAP render targets blit their levels from level 0.)
    info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (vkCreateImage(dev, &info, nullptr, &image_) != VK_SUCCESS) return false;
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, image_, &req);
    if (!device.memory().allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, memory_) &&
        !device.memory().allocate(req, 0, memory_)) {
        vkDestroyImage(dev, image_, nullptr);
        image_ = VK_NULL_HANDLE;
        return false;
    }
    vkBindImageMemory(dev, image_, memory_.memory, memory_.offset);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image_;
    view.viewType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : volume ? VK_IMAGE_VIEW_TYPE_3D : VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    if (desc_.opaque) view.components.a = VK_COMPONENT_SWIZZLE_ONE; // an X8 render target's
    const VkImageAspectFlags aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    view.subresourceRange = {aspect, 0, desc_.levels, 0, info.arrayLayers};
    vkCreateImageView(dev, &view, nullptr, &view_);
    // GENERAL, like every image here, and opaque black until the first upload (as the CPU backend).
    owner_.endRendering();
    VkCommandBuffer cmd = device.commands();
    VkImageMemoryBarrier toGeneral{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    toGeneral.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
    toGeneral.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    toGeneral.newLayout = VK_IMAGE_LAYOUT_GENERAL;
    toGeneral.srcQueueFamilyIndex = toGeneral.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toGeneral.image = image_;
    toGeneral.subresourceRange = view.subresourceRange;
    if (depth && hasStencil(format)) toGeneral.subresourceRange.aspectMask |= VK_IMAGE_ASPECT_STENCIL_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                         nullptr, 1, &toGeneral);
    if (depth) { // depth 0, as a new depth-stencil surface
        const VkClearDepthStencilValue zero{0.0f, 0};
        vkCmdClearDepthStencilImage(cmd, image_, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &toGeneral.subresourceRange);
    } else {
        const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
        vkCmdClearColorImage(cmd, image_, VK_IMAGE_LAYOUT_GENERAL, &black, 1, &view.subresourceRange);
    }
    owner_.barrier();
    lastUse_ = device.recordingSerial();
    return true;
}

void VulkanTexture::update(unsigned image, unsigned level, const uint32_t *argb)
{
    if (level >= desc_.levels || image >= imagesOf(desc_.kind) || desc_.kind == TextureKind::Depth) return;
    const uint32_t w = std::max(1u, desc_.width >> level), h = std::max(1u, desc_.height >> level);
    const uint32_t d = std::max(1u, desc_.depth >> level);
    const VkDeviceSize bytes = VkDeviceSize(w) * h * d * 4;
    owner_.endRendering();
    const VulkanBackend::Upload staging = owner_.upload(bytes, 16);
    if (!staging.data) return;
    std::memcpy(staging.data, argb, bytes);
    VkCommandBuffer cmd = owner_.device().commands();
    owner_.barrier();
    VkBufferImageCopy region{};
    region.bufferOffset = staging.offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, image, 1};
    region.imageExtent = {w, h, d};
    vkCmdCopyBufferToImage(cmd, staging.chunk->buffer, image_, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    owner_.barrier();
    lastUse_ = owner_.device().recordingSerial();
}

void VulkanTexture::generateSublevels(unsigned image)
{
    if (image >= imagesOf(desc_.kind) || desc_.kind == TextureKind::Volume || desc_.kind == TextureKind::Depth) return;
    owner_.endRendering();
    VkCommandBuffer cmd = owner_.device().commands();
    for (unsigned l = 1; l < desc_.levels; ++l) {
        owner_.barrier(); // the level above is written
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l - 1, image, 1};
        blit.srcOffsets[1] = {int32_t(std::max(1u, desc_.width >> (l - 1))), int32_t(std::max(1u, desc_.height >> (l - 1))), 1};
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, image, 1};
        blit.dstOffsets[1] = {int32_t(std::max(1u, desc_.width >> l)), int32_t(std::max(1u, desc_.height >> l)), 1};
        // Halving with a linear filter samples between each 2x2 block's texels: their average.
        vkCmdBlitImage(cmd, image_, VK_IMAGE_LAYOUT_GENERAL, image_, VK_IMAGE_LAYOUT_GENERAL, 1, &blit,
                       VK_FILTER_LINEAR);
    }
    owner_.barrier();
    lastUse_ = owner_.device().recordingSerial();
}

// --- The backend --------------------------------------------------------------------------

size_t VulkanBackend::PipelineKeyHash::operator()(const PipelineKey &k) const
{
    // Hashed and compared as bytes: every byte is a field's (no padding to differ in).
    static_assert(std::has_unique_object_representations_v<PipelineKey>, "a PipelineKey has padding bytes");
    return size_t(fnv1a(&k, sizeof k));
}

std::unique_ptr<Backend> VulkanBackend::create(const Config &config)
{
    if (config.vkShaders != "specialized" && config.vkShaders != "async" && config.vkShaders != "uber") {
        logError("D3D9EMU_VK_SHADERS=%s is not a shader mode (choose: specialized, async, uber)", config.vkShaders.c_str());
        return nullptr;
    }
    std::string error;
    std::unique_ptr<VulkanDevice> device = VulkanDevice::create(DeviceOptions{config.vkDevice, config.vkValidation}, error);
    if (!device) {
        logError("D3D9EMU_BACKEND=vulkan: %s", error.c_str());
        return nullptr;
    }
    std::unique_ptr<VulkanBackend> backend(new VulkanBackend(config, std::move(device)));
    if (!backend->init()) {
        logError("D3D9EMU_BACKEND=vulkan: the device could not make its pipeline layout");
        return nullptr;
    }
    return backend;
}

VulkanBackend::VulkanBackend(const Config &config, std::unique_ptr<VulkanDevice> device)
    : config_(config), device_(std::move(device)),
      mode_(config.vkShaders == "uber"    ? ShaderMode::Uber
            : config.vkShaders == "async" ? ShaderMode::Async
                                          : ShaderMode::Specialized)
{
    stats_.compilesShaders = true;
}

bool VulkanBackend::init()
{
    VkDevice dev = device_->device();
    cacheDir_ = cacheDirectory();
    shaders_ = std::make_unique<ShaderCache>(dev, cacheDir_);
    loadPipelineCache();
    VkDescriptorSetLayoutBinding binding{};
    binding.binding = 0;
    binding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    binding.descriptorCount = 1;
    binding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = 1;
    setInfo.pBindings = &binding;
    if (vkCreateDescriptorSetLayout(dev, &setInfo, nullptr, &setLayout_) != VK_SUCCESS) return false;
    // Set 1: the stages' textures, pushed with each draw that samples.
    VkDescriptorSetLayoutBinding textures[kMaxTextureStages];
    for (uint32_t i = 0; i < kMaxTextureStages; ++i)
        textures[i] = {i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo textureInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    textureInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    textureInfo.bindingCount = kMaxTextureStages;
    textureInfo.pBindings = textures;
    if (device_->pushDescriptors() &&
        vkCreateDescriptorSetLayout(dev, &textureInfo, nullptr, &textureLayout_) != VK_SUCCESS)
        return false;
    const VkDescriptorSetLayout layouts[2] = {setLayout_, textureLayout_};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = textureLayout_ ? 2 : 1;
    layoutInfo.pSetLayouts = layouts;
    return vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &pipelineLayout_) == VK_SUCCESS;
}

VulkanBackend::~VulkanBackend()
{
    if (compiler_.joinable()) {
        {
            const std::lock_guard<std::mutex> guard(compileMutex_);
            stopping_ = true;
        }
        compileWake_.notify_one();
        compiler_.join();
    }
    for (auto &entry : compiled_)
        if (entry.second) vkDestroyPipeline(device_->device(), entry.second, nullptr);
    swapchains_.clear();
    endRendering();
    device_->waitIdle();
    savePipelineCache();
    VkDevice dev = device_->device();
    for (auto &entry : pipelines_) vkDestroyPipeline(dev, entry.second, nullptr);
    if (pipelineCache_) vkDestroyPipelineCache(dev, pipelineCache_, nullptr);
    if (occlusion_) vkDestroyQueryPool(dev, occlusion_, nullptr);
    for (auto &chunk : chunks_) {
        vkDestroyBuffer(dev, chunk->buffer, nullptr);
        device_->memory().free(chunk->memory);
    }
    for (VkDescriptorPool pool : descriptorPools_) vkDestroyDescriptorPool(dev, pool, nullptr);
    if (pipelineLayout_) vkDestroyPipelineLayout(dev, pipelineLayout_, nullptr);
    if (setLayout_) vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
    if (textureLayout_) vkDestroyDescriptorSetLayout(dev, textureLayout_, nullptr);
    for (auto &samplers : samplers_)
        for (auto &entry : samplers) vkDestroySampler(dev, entry.second, nullptr);
    shaders_.reset();
    device_.reset();
}

namespace {

std::string pipelineCachePath(const std::string &dir, const VkPhysicalDeviceProperties &p)
{
    char name[64];
    std::snprintf(name, sizeof name, "/pipelines-%04x-%04x.bin", p.vendorID, p.deviceID);
    return dir + name;
}

} // namespace

void VulkanBackend::loadPipelineCache()
{
    std::vector<char> data;
    if (!cacheDir_.empty()) {
        std::ifstream in(pipelineCachePath(cacheDir_, device_->properties()), std::ios::binary);
        data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    // The driver checks the header (vendor, device, cache UUID) and ignores data not its own.
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = data.size();
    info.pInitialData = data.empty() ? nullptr : data.data();
    if (vkCreatePipelineCache(device_->device(), &info, nullptr, &pipelineCache_) != VK_SUCCESS) {
        info.initialDataSize = 0;
        info.pInitialData = nullptr;
        vkCreatePipelineCache(device_->device(), &info, nullptr, &pipelineCache_);
    }
}

void VulkanBackend::savePipelineCache()
{
    if (cacheDir_.empty() || !pipelineCache_) return;
    size_t size = 0;
    if (vkGetPipelineCacheData(device_->device(), pipelineCache_, &size, nullptr) != VK_SUCCESS || size == 0) return;
    std::vector<char> data(size);
    if (vkGetPipelineCacheData(device_->device(), pipelineCache_, &size, data.data()) != VK_SUCCESS) return;
    const std::string path = pipelineCachePath(cacheDir_, device_->properties());
    const std::string temporary = temporaryPathFor(path);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(data.data(), std::streamsize(size));
    }
    std::rename(temporary.c_str(), path.c_str());
}

Statistics VulkanBackend::statistics() const
{
    Statistics s = stats_;
    const ShaderCacheStats c = shaders_->stats();
    s.shaderCompiles = c.compiles;
    s.compileMicros = c.compileMicros;
    s.shaderCacheHits = c.memoryHits;
    s.shaderDiskHits = c.diskHits;
    s.pipelines = pipelines_.size();
    {
        const std::lock_guard<std::mutex> guard(compileMutex_);
        s.pipelineCacheHits = pipelineCacheHits_;
    }
    s.swapchainPresents = 0;
    for (const auto &[window, chain] : swapchains_) s.swapchainPresents += chain->presents();
    return s;
}

std::unique_ptr<Buffer> VulkanBackend::createBuffer(uint32_t size)
{
    auto buffer = std::make_unique<VulkanBuffer>(*this, size);
    if (!buffer->init()) throw std::bad_alloc(); // the device answers as out of memory
    return buffer;
}

std::unique_ptr<Surface> VulkanBackend::createSurface(const SurfaceDesc &desc)
{
    return std::make_unique<VulkanSurface>(*this, desc);
}

std::unique_ptr<Texture> VulkanBackend::createTexture(const TextureDesc &desc)
{
    auto texture = std::make_unique<VulkanTexture>(*this, desc);
    if (!texture->init()) throw std::bad_alloc(); // the device answers as out of memory
    return texture;
}

VulkanBackend::Upload VulkanBackend::upload(VkDeviceSize size, VkDeviceSize alignment)
{
    if (chunk_) {
        const VkDeviceSize start = (chunk_->used + alignment - 1) / alignment * alignment;
        if (start + size <= chunk_->size) {
            chunk_->used = start + size;
            chunk_->lastUse = device_->recordingSerial();
            return Upload{chunk_, start, chunk_->memory.mapped + start};
        }
    }
    // The next chunk: one the GPU has finished with, or a new one.
    chunk_ = nullptr;
    for (auto &c : chunks_)
        if (c->size >= size && device_->completed(c->lastUse)) {
            chunk_ = c.get();
            break;
        }
    if (!chunk_) {
        auto c = std::make_unique<UploadChunk>();
        c->size = std::max(kUploadChunkSize, size);
        if (!makeBuffer(*device_, c->size,
                        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                            VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        c->buffer, c->memory)) {
            // Out of memory: the chunks in flight are waited for and one large enough reused;
            // with none, the caller gets no memory and drops what it was uploading.
            endRendering();
            device_->waitIdle();
            for (auto &reused : chunks_)
                if (reused->size >= size) {
                    chunk_ = reused.get();
                    chunk_->used = 0;
                    return upload(size, alignment);
                }
            logOnce("the Vulkan device is out of memory for uploads: draws and updates are dropped");
            return Upload{nullptr, 0, nullptr};
        }
        if (setsLeft_ == 0) {
            VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, kSetsPerPool};
            VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
            info.maxSets = kSetsPerPool;
            info.poolSizeCount = 1;
            info.pPoolSizes = &poolSize;
            VkDescriptorPool pool;
            vkCreateDescriptorPool(device_->device(), &info, nullptr, &pool);
            descriptorPools_.push_back(pool);
            setsLeft_ = kSetsPerPool;
        }
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = descriptorPools_.back();
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &setLayout_;
        vkAllocateDescriptorSets(device_->device(), &alloc, &c->uniforms);
        --setsLeft_;
        VkDescriptorBufferInfo bufferInfo{c->buffer, 0, sizeof(FfpUniforms)};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = c->uniforms;
        write.dstBinding = 0;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
        write.pBufferInfo = &bufferInfo;
        vkUpdateDescriptorSets(device_->device(), 1, &write, 0, nullptr);
        chunks_.push_back(std::move(c));
        chunk_ = chunks_.back().get();
    }
    chunk_->used = size;
    chunk_->lastUse = device_->recordingSerial();
    return Upload{chunk_, 0, chunk_->memory.mapped};
}

void VulkanBackend::barrier()
{
    // One full barrier between copies and rendering: simple, and these switches are rare.
    VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT | VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(device_->commands(), VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_ALL_COMMANDS_BIT | VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b, 0, nullptr, 0,
                         nullptr);
}

void VulkanBackend::endRendering()
{
    if (!rendering_) return;
    vkCmdEndRendering(device_->commands());
    rendering_ = false;
}

VkFormat VulkanBackend::depthFormatFor(D3DFORMAT format) const
{
    const VkFormat wanted = format == D3DFMT_D16 ? VK_FORMAT_D16_UNORM : VK_FORMAT_D24_UNORM_S8_UINT;
    const VkFormatFeatureFlags features =
        VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    return device_->formatSupports(wanted, features) ? wanted : VK_FORMAT_D32_SFLOAT_S8_UINT;
}

bool VulkanBackend::ensureImage(VulkanSurface &s)
{
    if (s.image_) return true;
    const SurfaceDesc &d = s.desc();
    VkFormat format = kColorFormat;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    if (d.depthStencil) {
        format = depthFormatFor(d.format);
        usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        aspect = VK_IMAGE_ASPECT_DEPTH_BIT | (hasStencil(format) ? VK_IMAGE_ASPECT_STENCIL_BIT : 0);
    } else {
        if (!isRenderTargetFormat(d.format)) return false;
        usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    }
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {d.width, d.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkDevice dev = device_->device();
    if (vkCreateImage(dev, &info, nullptr, &s.image_) != VK_SUCCESS) return false;
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, s.image_, &req);
    if (!device_->memory().allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, s.imageMemory_) &&
        !device_->memory().allocate(req, 0, s.imageMemory_)) {
        vkDestroyImage(dev, s.image_, nullptr);
        s.image_ = VK_NULL_HANDLE;
        return false;
    }
    vkBindImageMemory(dev, s.image_, s.imageMemory_.memory, s.imageMemory_.offset);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = s.image_;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, 1};
    vkCreateImageView(dev, &view, nullptr, &s.view_);
    s.format_ = format;

    // Every image lives in the GENERAL layout: it is drawn into, copied from and copied to.
    endRendering();
    VkCommandBuffer cmd = device_->commands();
    VkImageMemoryBarrier toGeneral{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    toGeneral.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
    toGeneral.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    toGeneral.newLayout = VK_IMAGE_LAYOUT_GENERAL;
    toGeneral.srcQueueFamilyIndex = toGeneral.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toGeneral.image = s.image_;
    toGeneral.subresourceRange = view.subresourceRange;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                         nullptr, 1, &toGeneral);
    if (d.depthStencil) {
        // The CPU backend's depth-stencil memory starts as zeros; so does this one.
        const VkClearDepthStencilValue zero{0.0f, 0};
        vkCmdClearDepthStencilImage(cmd, s.image_, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &view.subresourceRange);
        barrier();
    } else {
        s.newer_ = VulkanSurface::Newer::Memory;
    }
    return true;
}

// Image to image in the batch being recorded: no readback, and draws after it sample the new pixels.
void VulkanBackend::copyToTexture(Surface &src, Texture &dst, unsigned image, unsigned level)
{
    auto &s = static_cast<VulkanSurface &>(src);
    auto &t = static_cast<VulkanTexture &>(dst);
    const SurfaceDesc &d = s.desc();
    const bool depth = t.desc().kind == TextureKind::Depth;
    // (A depth texture's levels are surfaces of its own D3D9 format: one image format, as a copy needs.)
    if (level >= t.desc().levels || !t.image_ || depth != d.depthStencil || !ensureImage(s)) return;
    if (!depth) syncImage(s);
    endRendering();
    barrier();
    const VkImageAspectFlags aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    VkImageCopy region{};
    region.srcSubresource = {aspect, 0, 0, 1};
    region.dstSubresource = {aspect, level, image, 1};
    region.extent = {d.width, d.height, 1};
    vkCmdCopyImage(device_->commands(), s.image_, VK_IMAGE_LAYOUT_GENERAL, t.image_, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    barrier();
    t.lastUse_ = device_->recordingSerial();
}

void VulkanBackend::syncImage(VulkanSurface &s)
{
    if (!ensureImage(s) || s.newer_ != VulkanSurface::Newer::Memory) return;
    endRendering();
    const SurfaceDesc &d = s.desc();
    const Upload staging = upload(s.memory_.size(), 16);
    if (!staging.data) return;
    std::memcpy(staging.data, s.memory_.data(), s.memory_.size());
    VkCommandBuffer cmd = device_->commands();
    barrier();
    VkBufferImageCopy region{};
    region.bufferOffset = staging.offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {d.width, d.height, 1};
    vkCmdCopyBufferToImage(cmd, staging.chunk->buffer, s.image_, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    barrier();
    s.newer_ = VulkanSurface::Newer::Neither;
}

void VulkanBackend::readBack(VulkanSurface &s)
{
    if (s.newer_ != VulkanSurface::Newer::Image) return;
    const SurfaceDesc &d = s.desc();
    if (!s.readback_ && !makeBuffer(*device_, s.memory_.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, s.readback_,
                                    s.readbackMemory_)) {
        logError("the Vulkan device is out of memory for a readback");
        return;
    }
    endRendering();
    VkCommandBuffer cmd = device_->commands();
    barrier();
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {d.width, d.height, 1};
    vkCmdCopyImageToBuffer(cmd, s.image_, VK_IMAGE_LAYOUT_GENERAL, s.readback_, 1, &region);
    barrier();
    device_->waitIdle();
    std::memcpy(s.memory_.data(), s.readbackMemory_.mapped, s.memory_.size());
    if (d.format == D3DFMT_X8R8G8B8) { // no alpha to keep: its byte reads as 0xFF, as on the CPU backend
        for (size_t i = 3; i < s.memory_.size(); i += 4) s.memory_[i] = 0xFF;
    }
    s.newer_ = VulkanSurface::Newer::Neither;
}

void VulkanBackend::beginRendering(VulkanSurface *target, VulkanSurface *depth)
{
    if (rendering_ && target == renderTarget_ && depth == depthStencil_) return;
    endRendering();
    barrier();
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    uint32_t width = UINT32_MAX, height = UINT32_MAX;
    if (target) {
        color.imageView = target->view_;
        color.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        info.colorAttachmentCount = 1;
        info.pColorAttachments = &color;
        width = target->desc().width;
        height = target->desc().height;
    }
    if (depth) {
        depthAttachment.imageView = depth->view_;
        depthAttachment.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
        depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        info.pDepthAttachment = &depthAttachment;
        if (hasStencil(depth->format_)) info.pStencilAttachment = &depthAttachment;
        width = std::min(width, depth->desc().width);
        height = std::min(height, depth->desc().height);
    }
    info.renderArea = {{0, 0}, {width, height}};
    info.layerCount = 1;
    vkCmdBeginRendering(device_->commands(), &info);
    rendering_ = true;
    renderTarget_ = target;
    depthStencil_ = depth;
}

void VulkanBackend::clear(const ClearCall &call)
{
    auto *rt = (call.flags & D3DCLEAR_TARGET) ? static_cast<VulkanSurface *>(call.renderTarget) : nullptr;
    auto *ds = (call.flags & (D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL)) ? static_cast<VulkanSurface *>(call.depthStencil)
                                                                      : nullptr;
    if (rt) syncImage(*rt);
    if (ds) syncImage(*ds);
    if ((rt && !rt->image_) || (ds && !ds->image_) || (!rt && !ds)) return;
    // Keep the rendering in progress when it has these attachments.
    VulkanSurface *target = rt, *depth = ds;
    if (rendering_ && (!rt || rt == renderTarget_) && (!ds || ds == depthStencil_)) {
        target = renderTarget_;
        depth = depthStencil_;
    }
    beginRendering(target, depth);
    uint32_t width = UINT32_MAX, height = UINT32_MAX;
    if (target) width = target->desc().width, height = target->desc().height;
    if (depth) width = std::min(width, depth->desc().width), height = std::min(height, depth->desc().height);

    VkClearAttachment attachments[2];
    uint32_t count = 0;
    if (rt) {
        const D3DCOLOR c = rt->desc().format == D3DFMT_X8R8G8B8 ? (call.color | 0xFF000000u) : call.color;
        VkClearAttachment &a = attachments[count++];
        a.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
        a.colorAttachment = 0;
        a.clearValue.color.float32[0] = float((c >> 16) & 0xFF) / 255.0f;
        a.clearValue.color.float32[1] = float((c >> 8) & 0xFF) / 255.0f;
        a.clearValue.color.float32[2] = float(c & 0xFF) / 255.0f;
        a.clearValue.color.float32[3] = float(c >> 24) / 255.0f;
        rt->newer_ = VulkanSurface::Newer::Image;
    }
    if (ds) {
        VkClearAttachment &a = attachments[count++];
        a.aspectMask = 0;
        if (call.flags & D3DCLEAR_ZBUFFER) a.aspectMask |= VK_IMAGE_ASPECT_DEPTH_BIT;
        if ((call.flags & D3DCLEAR_STENCIL) && hasStencil(ds->format_)) a.aspectMask |= VK_IMAGE_ASPECT_STENCIL_BIT;
        a.colorAttachment = 0;
        a.clearValue.depthStencil = {call.z, call.stencil & 0xFFu};
        if (a.aspectMask == 0) --count;
    }
    std::vector<VkClearRect> rects;
    for (DWORD r = 0; r < call.rectCount; ++r) {
        const D3DRECT &d = call.rects[r];
        const LONG x2 = std::min<LONG>(d.x2, LONG(width)), y2 = std::min<LONG>(d.y2, LONG(height));
        if (d.x1 >= x2 || d.y1 >= y2 || d.x1 < 0 || d.y1 < 0) continue;
        rects.push_back(VkClearRect{{{d.x1, d.y1}, {uint32_t(x2 - d.x1), uint32_t(y2 - d.y1)}}, 0, 1});
    }
    if (count && !rects.empty())
        vkCmdClearAttachments(device_->commands(), count, attachments, uint32_t(rects.size()), rects.data());
}

VkPipeline VulkanBackend::pipelineFor(const PipelineKey &key)
{
    if (auto it = pipelines_.find(key); it != pipelines_.end()) {
        ++stats_.routineCacheHits;
        return it->second;
    }
    if (mode_ == ShaderMode::Async && !key.shader.uber) {
        // Made on the compiler thread; until it is there the draw takes the uber-shader.
        const std::lock_guard<std::mutex> guard(compileMutex_);
        if (auto done = compiled_.find(key); done != compiled_.end()) {
            const VkPipeline pipeline = done->second;
            compiled_.erase(done);
            pipelines_.emplace(key, pipeline); // null too: a key that failed keeps the uber-shader
            return pipeline;
        }
        if (compiling_.insert(key).second) {
            compileQueue_.push_back(key);
            if (!compiler_.joinable()) compiler_ = std::thread([this] { compileLoop(); });
            compileWake_.notify_one();
        }
        return VK_NULL_HANDLE;
    }
    bool cacheHit = false;
    const VkPipeline pipeline = createPipeline(key, cacheHit);
    if (cacheHit) {
        const std::lock_guard<std::mutex> guard(compileMutex_);
        ++pipelineCacheHits_;
    }
    pipelines_.emplace(key, pipeline); // null too: a key that failed is not made again each draw
    return pipeline;
}

void VulkanBackend::compileLoop()
{
    std::unique_lock<std::mutex> lock(compileMutex_);
    for (;;) {
        compileWake_.wait(lock, [this] { return stopping_ || !compileQueue_.empty(); });
        // At the end the queue is finished first, so that the disk cache has every shader.
        if (compileQueue_.empty()) return;
        const PipelineKey key = compileQueue_.front();
        compileQueue_.pop_front();
        lock.unlock();
        bool cacheHit = false;
        const VkPipeline pipeline = createPipeline(key, cacheHit);
        lock.lock();
        compiling_.erase(key);
        compiled_[key] = pipeline; // null too: the key then keeps the uber-shader
        if (cacheHit) ++pipelineCacheHits_;
    }
}

namespace {

VkSamplerAddressMode addressMode(D3DTEXTUREADDRESS mode, bool mirrorOnce)
{
    switch (mode) {
    case D3DTADDRESS_MIRROR: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case D3DTADDRESS_CLAMP: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case D3DTADDRESS_BORDER: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    case D3DTADDRESS_MIRRORONCE:
        return mirrorOnce ? VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

VkFilter filterOf(D3DTEXTUREFILTERTYPE f) { return f == D3DTEXF_LINEAR ? VK_FILTER_LINEAR : VK_FILTER_NEAREST; }

} // namespace

// Field by field, as == compares them: a LOD bias of -0 is +0's sampler.
size_t VulkanBackend::SamplerHash::operator()(const SamplerState &s) const
{
    const float bias = s.lodBias == 0.0f ? 0.0f : s.lodBias;
    uint32_t fields[9] = {uint32_t(s.addressU), uint32_t(s.addressV), uint32_t(s.addressW), s.border,
                          uint32_t(s.magFilter), uint32_t(s.minFilter), uint32_t(s.mipFilter), 0, s.maxMipLevel};
    std::memcpy(&fields[7], &bias, sizeof bias);
    return size_t(fnv1a(fields, sizeof fields));
}

VkSampler VulkanBackend::samplerFor(const SamplerState &s, bool compare)
{
    auto it = samplers_[compare].find(s);
    if (it != samplers_[compare].end()) return it->second;
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.compareEnable = compare;
    info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL; // lit where the reference is at most the stored depth
    // A cube's faces are sampled apart, each by the address modes, as D3D9 does (without the
    // extension, Vulkan's seamless filter joins them at the edges).
    if (device_->nonSeamlessCubes()) info.flags = VK_SAMPLER_CREATE_NON_SEAMLESS_CUBE_MAP_BIT_EXT;
    info.magFilter = filterOf(s.magFilter);
    info.minFilter = filterOf(s.minFilter);
    info.mipmapMode = s.mipFilter == D3DTEXF_LINEAR ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = addressMode(s.addressU, device_->mirrorOnce());
    info.addressModeV = addressMode(s.addressV, device_->mirrorOnce());
    info.addressModeW = addressMode(s.addressW, device_->mirrorOnce());
    info.mipLodBias = s.lodBias;
    // MAXMIPLEVEL as the least level of detail; without mip filtering, that level only,
    // a quarter level above deciding magnification (the CPU backend does the same).
    info.minLod = float(s.maxMipLevel);
    info.maxLod = s.mipFilter == D3DTEXF_NONE ? float(s.maxMipLevel) + 0.25f : VK_LOD_CLAMP_NONE;
    VkSamplerCustomBorderColorCreateInfoEXT border{VK_STRUCTURE_TYPE_SAMPLER_CUSTOM_BORDER_COLOR_CREATE_INFO_EXT};
    const float r = float((s.border >> 16) & 0xFF) / 255.0f, g = float((s.border >> 8) & 0xFF) / 255.0f,
                b = float(s.border & 0xFF) / 255.0f, a = float(s.border >> 24) / 255.0f;
    if (device_->customBorderColors()) {
        border.customBorderColor.float32[0] = r;
        border.customBorderColor.float32[1] = g;
        border.customBorderColor.float32[2] = b;
        border.customBorderColor.float32[3] = a;
        info.borderColor = VK_BORDER_COLOR_FLOAT_CUSTOM_EXT;
        info.pNext = &border;
    } else { // the nearest of Vulkan's own three
        info.borderColor = a < 0.5f ? VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK
                           : r + g + b < 1.5f ? VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK
                                              : VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    }
    VkSampler sampler = VK_NULL_HANDLE;
    if (vkCreateSampler(device_->device(), &info, nullptr, &sampler) != VK_SUCCESS) {
        logOnce("vkCreateSampler failed: draws with that sampler state draw nothing");
        return VK_NULL_HANDLE; // not kept: asked again next time
    }
    samplers_[compare].emplace(s, sampler);
    return sampler;
}

VkPipeline VulkanBackend::createPipeline(const PipelineKey &key, bool &cacheHit)
{
    VkShaderModule vs = shaders_->module(vertexShaderGlsl(key.shader), VK_SHADER_STAGE_VERTEX_BIT);
    VkShaderModule fs = shaders_->module(fragmentShaderGlsl(key.shader), VK_SHADER_STAGE_FRAGMENT_BIT);
    const bool d3d9Raster = key.shader.raster != RasterRule::Vulkan;
    VkShaderModule gs = d3d9Raster ? shaders_->module(geometryShaderGlsl(key.shader), VK_SHADER_STAGE_GEOMETRY_BIT)
                                   : VK_NULL_HANDLE;
    if (!vs || !fs || (d3d9Raster && !gs)) return VK_NULL_HANDLE;
    VkPipelineShaderStageCreateInfo stages[3];
    const VkShaderStageFlagBits stageBits[3] = {VK_SHADER_STAGE_VERTEX_BIT, VK_SHADER_STAGE_FRAGMENT_BIT,
                                                VK_SHADER_STAGE_GEOMETRY_BIT};
    const VkShaderModule modules[3] = {vs, fs, gs};
    for (int i = 0; i < 3; ++i) {
        stages[i] = VkPipelineShaderStageCreateInfo{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        stages[i].stage = stageBits[i];
        stages[i].module = modules[i];
        stages[i].pName = "main";
    }

    const FfpKey &fk = key.shader.vertex;
    VkVertexInputBindingDescription binding{0, key.stride, VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attributes[5 + kMaxTextureStages];
    uint32_t attributeCount = 0;
    for (uint32_t set = 0; set < kMaxTextureStages; ++set)
        if (key.texCoordSize[set]) {
            static const VkFormat formats[4] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT,
                                                VK_FORMAT_R32G32B32A32_SFLOAT};
            attributes[attributeCount++] = {kTexCoordLocation + set, 0, formats[key.texCoordSize[set] - 1],
                                            uint32_t(key.texCoord[set])};
        }
    attributes[attributeCount++] = {kPositionLocation, 0,
                                    key.positionFloats == 4 ? VK_FORMAT_R32G32B32A32_SFLOAT : VK_FORMAT_R32G32B32_SFLOAT, 0};
    if (fk.hasNormal) attributes[attributeCount++] = {kNormalLocation, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(key.normal)};
    if (fk.hasDiffuse) attributes[attributeCount++] = {kDiffuseLocation, 0, VK_FORMAT_B8G8R8A8_UNORM, uint32_t(key.diffuse)};
    if (fk.hasSpecular)
        attributes[attributeCount++] = {kSpecularLocation, 0, VK_FORMAT_B8G8R8A8_UNORM, uint32_t(key.specular)};
    if (key.shader.pointSizeAttribute)
        attributes[attributeCount++] = {kPointSizeLocation, 0, VK_FORMAT_R32_SFLOAT, uint32_t(key.pointSize)};
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = 1;
    vertexInput.pVertexBindingDescriptions = &binding;
    vertexInput.vertexAttributeDescriptionCount = attributeCount;
    vertexInput.pVertexAttributeDescriptions = attributes;

    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VkPrimitiveTopology(key.topology);
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;

    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    // Pre-transformed vertices are not clipped by depth in D3D9: clamped instead.
    raster.depthClampEnable = fk.transformed ? VK_TRUE : VK_FALSE;
    // With D3D9's raster rules the geometry shader culls and outputs filled rectangles.
    raster.polygonMode = d3d9Raster || key.fill == D3DFILL_SOLID ? VK_POLYGON_MODE_FILL
                         : key.fill == D3DFILL_WIREFRAME        ? VK_POLYGON_MODE_LINE
                                                                : VK_POLYGON_MODE_POINT;
    // After the vertex shader's y flip, Vulkan's framebuffer is D3D9's screen: clockwise
    // there is D3D9's clockwise, and D3DCULL_CCW (the default) culls the other winding.
    raster.frontFace = VK_FRONT_FACE_CLOCKWISE;
    raster.cullMode = d3d9Raster                ? VK_CULL_MODE_NONE
                      : key.cull == D3DCULL_CCW ? VK_CULL_MODE_BACK_BIT
                      : key.cull == D3DCULL_CW  ? VK_CULL_MODE_FRONT_BIT
                                                : VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    VkPipelineRasterizationLineStateCreateInfoEXT lines{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT};
    if (device_->bresenhamLines()) { // D3D9 draws lines by the diamond rule, as Bresenham lines do
        lines.lineRasterizationMode = VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT;
        raster.pNext = &lines;
    }
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = key.zEnable;
    depth.depthWriteEnable = key.zEnable && key.zWrite;
    depth.depthCompareOp = VkCompareOp(std::clamp<int>(key.zFunc, D3DCMP_NEVER, D3DCMP_ALWAYS) - 1);
    // D3D9's stencil: clockwise triangles are Vulkan's front faces here (see frontFace).
    depth.stencilTestEnable = key.stencilEnable;
    VkStencilOpState *faces[2] = {&depth.front, &depth.back};
    for (int f = 0; f < 2; ++f) {
        // D3DSTENCILOP and D3DCMPFUNC count from 1, in Vulkan's order.
        faces[f]->compareOp = VkCompareOp(std::max(1, int(key.stencil[f][0])) - 1);
        faces[f]->failOp = VkStencilOp(std::max(1, int(key.stencil[f][1])) - 1);
        faces[f]->depthFailOp = VkStencilOp(std::max(1, int(key.stencil[f][2])) - 1);
        faces[f]->passOp = VkStencilOp(std::max(1, int(key.stencil[f][3])) - 1);
        faces[f]->compareMask = key.stencilMask;
        faces[f]->writeMask = key.stencilWriteMask;
    }

    VkPipelineColorBlendAttachmentState blend{};
    blend.blendEnable = key.blendEnable;
    const bool alpha = key.targetHasAlpha;
    D3DBLEND src = D3DBLEND(key.srcBlend), dst = D3DBLEND(key.destBlend);
    if (src == D3DBLEND_BOTHSRCALPHA) src = D3DBLEND_SRCALPHA, dst = D3DBLEND_INVSRCALPHA;
    else if (src == D3DBLEND_BOTHINVSRCALPHA) src = D3DBLEND_INVSRCALPHA, dst = D3DBLEND_SRCALPHA;
    blend.srcColorBlendFactor = blend.srcAlphaBlendFactor = blendFactor(src, alpha);
    blend.dstColorBlendFactor = blend.dstAlphaBlendFactor = blendFactor(dst, alpha);
    if (src == D3DBLEND_SRCALPHASAT) blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    if (dst == D3DBLEND_SRCALPHASAT) blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.colorBlendOp = blend.alphaBlendOp = blendOp(D3DBLENDOP(key.blendOp));
    if (key.separateAlpha) {
        D3DBLEND sa = D3DBLEND(key.srcBlendAlpha), da = D3DBLEND(key.destBlendAlpha);
        if (sa == D3DBLEND_BOTHSRCALPHA) sa = D3DBLEND_SRCALPHA, da = D3DBLEND_INVSRCALPHA;
        else if (sa == D3DBLEND_BOTHINVSRCALPHA) sa = D3DBLEND_INVSRCALPHA, da = D3DBLEND_SRCALPHA;
        blend.srcAlphaBlendFactor = sa == D3DBLEND_SRCALPHASAT ? VK_BLEND_FACTOR_ONE : blendFactor(sa, alpha);
        blend.dstAlphaBlendFactor = da == D3DBLEND_SRCALPHASAT ? VK_BLEND_FACTOR_ONE : blendFactor(da, alpha);
        blend.alphaBlendOp = blendOp(D3DBLENDOP(key.blendOpAlpha));
    }
    // D3DCOLORWRITEENABLE_RED/GREEN/BLUE/ALPHA are bits 0..3, as VK_COLOR_COMPONENT_R/G/B/A.
    blend.colorWriteMask = key.writeMask & 0xF;
    VkPipelineColorBlendStateCreateInfo blendState{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blendState.attachmentCount = 1;
    blendState.pAttachments = &blend;

    raster.depthBiasEnable = key.depthBias;
    // The stencil reference and depth bias are dynamic only in the pipelines that use them:
    // setting them with every draw costs lavapipe a rasterizer state each time.
    std::vector<VkDynamicState> dynamicStates = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                                 VK_DYNAMIC_STATE_BLEND_CONSTANTS};
    if (key.stencilEnable) dynamicStates.push_back(VK_DYNAMIC_STATE_STENCIL_REFERENCE);
    if (key.depthBias) dynamicStates.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = uint32_t(dynamicStates.size());
    dynamic.pDynamicStates = dynamicStates.data();

    const VkFormat colorFormat = kColorFormat;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &colorFormat;
    rendering.depthAttachmentFormat = VkFormat(key.depthFormat);
    rendering.stencilAttachmentFormat = hasStencil(VkFormat(key.depthFormat)) ? VkFormat(key.depthFormat)
                                                                               : VK_FORMAT_UNDEFINED;
    VkPipelineCreationFeedback feedback{};
    VkPipelineCreationFeedbackCreateInfo feedbackInfo{VK_STRUCTURE_TYPE_PIPELINE_CREATION_FEEDBACK_CREATE_INFO};
    feedbackInfo.pPipelineCreationFeedback = &feedback;
    rendering.pNext = &feedbackInfo;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = d3d9Raster ? 3 : 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blendState;
    info.pDynamicState = &dynamic;
    info.layout = pipelineLayout_;
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (vkCreateGraphicsPipelines(device_->device(), pipelineCache_, 1, &info, nullptr, &pipeline) != VK_SUCCESS) {
        logError("vkCreateGraphicsPipelines failed");
        return VK_NULL_HANDLE;
    }
    cacheHit = (feedback.flags & VK_PIPELINE_CREATION_FEEDBACK_APPLICATION_PIPELINE_CACHE_HIT_BIT) != 0;
    return pipeline;
}

void VulkanBackend::draw(const DrawCall &call)
{
    ++stats_.draws;
    auto *rt = static_cast<VulkanSurface *>(call.output.renderTarget);
    auto *ds = static_cast<VulkanSurface *>(call.output.depthStencil);
    const D3DVIEWPORT9 &vp = call.output.viewport;
    if (!rt || call.vertexCount == 0 || call.primitiveCount == 0 || vp.Width == 0 || vp.Height == 0) return;
    syncImage(*rt);
    if (ds) syncImage(*ds);
    if (!rt->image_ || (ds && !ds->image_)) return;

    // D3D9 draws inside the viewport (and the scissor rectangle), as the CPU backend's clip rectangle.
    const SurfaceDesc &target = rt->desc();
    int32_t left = int32_t(vp.X), top = int32_t(vp.Y);
    int32_t right = int32_t(std::min<uint64_t>(uint64_t(vp.X) + vp.Width, target.width));
    int32_t bottom = int32_t(std::min<uint64_t>(uint64_t(vp.Y) + vp.Height, target.height));
    if (call.output.scissorEnable) {
        left = std::max<int32_t>(left, call.output.scissor.left);
        top = std::max<int32_t>(top, call.output.scissor.top);
        right = std::min<int32_t>(right, call.output.scissor.right);
        bottom = std::min<int32_t>(bottom, call.output.scissor.bottom);
    }
    if (ds) {
        right = std::min<int32_t>(right, int32_t(ds->desc().width));
        bottom = std::min<int32_t>(bottom, int32_t(ds->desc().height));
    }
    if (left >= right || top >= bottom) return;
    stats_.vertices += call.vertexCount;
    stats_.primitives += call.primitiveCount;
    if (keys_.insert(call.key).second) ++stats_.keysSeen;

    PipelineKey key;
    const bool perPixel = config_.lighting == "per-pixel";
    const bool d3d9Raster = device_->geometryShaders();
    key.shader = shaderKeyFor(call, mode_ == ShaderMode::Uber, perPixel, d3d9Raster);
    key.stride = call.stream.stride; // the stream's, which may be wider than the vertex
    key.normal = call.layout.normal;
    key.diffuse = call.layout.diffuse;
    key.specular = call.layout.specular;
    key.pointSize = key.shader.pointSizeAttribute ? call.layout.pointSize : int16_t(-1);
    key.positionFloats = call.layout.positionFloats;
    key.topology = uint8_t(topology(call.primitive));
    key.cull = uint8_t(call.output.cull);
    key.fill = uint8_t(call.output.fill);
    key.zEnable = ds && call.output.zEnable;
    key.zWrite = call.output.zWriteEnable;
    key.zFunc = uint8_t(call.output.zFunc);
    key.blendEnable = call.output.blendEnable;
    key.srcBlend = uint8_t(call.output.srcBlend);
    key.destBlend = uint8_t(call.output.destBlend);
    key.blendOp = uint8_t(call.output.blendOp);
    key.writeMask = uint8_t(call.output.colorWriteMask & 0xF);
    key.targetHasAlpha = target.format == D3DFMT_A8R8G8B8;
    key.depthFormat = ds ? uint32_t(ds->format_) : uint32_t(VK_FORMAT_UNDEFINED);
    const OutputState &o = call.output;
    if (o.separateAlphaBlend) {
        key.separateAlpha = 1;
        key.srcBlendAlpha = uint8_t(o.srcBlendAlpha);
        key.destBlendAlpha = uint8_t(o.destBlendAlpha);
        key.blendOpAlpha = uint8_t(o.blendOpAlpha);
    }
    if (o.stencilEnable && ds && hasStencil(ds->format_)) {
        key.stencilEnable = 1;
        key.stencilMask = o.stencilMask;
        key.stencilWriteMask = o.stencilWriteMask;
        const StencilFace faces[2] = {o.stencil, o.ccwStencil};
        for (int f = 0; f < 2; ++f) {
            key.stencil[f][0] = uint8_t(faces[f].func);
            key.stencil[f][1] = uint8_t(faces[f].fail);
            key.stencil[f][2] = uint8_t(faces[f].depthFail);
            key.stencil[f][3] = uint8_t(faces[f].pass);
        }
    }
    key.depthBias = ds && (o.depthBias != 0.0f || o.slopeScaleDepthBias != 0.0f);
    // The vertex's texture coordinate sets that the stages read, and only those.
    for (unsigned i = 0; i < call.key.stageCount; ++i) {
        const StageKey &st = call.key.stages[i];
        if (!st.sampled || st.texGen != 0 || st.coordSize == 0) continue;
        key.texCoord[st.coordSet] = call.layout.texCoord[st.coordSet];
        key.texCoordSize[st.coordSet] = st.coordSize;
    }
    // The textures the stages sample: pushed with the draw (nothing is drawn without a way to).
    VkDescriptorImageInfo images[kMaxTextureStages];
    VkWriteDescriptorSet writes[kMaxTextureStages];
    uint32_t writeCount = 0;
    for (unsigned i = 0; i < call.key.stageCount; ++i) {
        if (!call.key.stages[i].sampled) continue;
        if (!textureLayout_) return;
        auto *texture = static_cast<VulkanTexture *>(call.textures[i].texture);
        texture->lastUse_ = device_->recordingSerial();
        const bool compare = texture->desc().kind == TextureKind::Depth;
        images[writeCount] = {samplerFor(call.textures[i].sampler, compare), texture->view_, VK_IMAGE_LAYOUT_GENERAL};
        if (!images[writeCount].sampler) return;
        VkWriteDescriptorSet &w = writes[writeCount];
        w = VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = i;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = &images[writeCount];
        ++writeCount;
    }
    VkPipeline pipeline = pipelineFor(key);
    if (!pipeline && !key.shader.uber) { // its own shaders are still being compiled
        key.shader = shaderKeyFor(call, true, perPixel, d3d9Raster);
        pipeline = pipelineFor(key);
        ++stats_.uberStandIns;
    }
    if (!pipeline) return;

    // Vertices: the range the draw reaches, from the buffer or copied from the caller.
    const uint32_t indices = uint32_t(verticesFor(call.primitive, call.primitiveCount));
    const VkDeviceSize vertexBytes = VkDeviceSize(call.vertexCount) * call.stream.stride;
    const VkDeviceSize firstByte = call.stream.offset + VkDeviceSize(call.minIndex) * call.stream.stride;
    VkBuffer vertexBuffer;
    VkDeviceSize vertexOffset;
    if (call.stream.buffer) {
        vertexBuffer = static_cast<VulkanBuffer *>(call.stream.buffer)->use();
        vertexOffset = firstByte;
    } else {
        const Upload up = upload(vertexBytes, 16);
        if (!up.data) return;
        std::memcpy(up.data, call.stream.data + firstByte, vertexBytes);
        vertexBuffer = up.chunk->buffer;
        vertexOffset = up.offset;
    }
    VkBuffer indexBuffer = VK_NULL_HANDLE;
    VkDeviceSize indexOffset = 0;
    uint32_t firstIndex = 0;
    if (call.indexed) {
        const uint32_t size = call.indices.index32 ? 4 : 2;
        if (call.indices.buffer) {
            indexBuffer = static_cast<VulkanBuffer *>(call.indices.buffer)->use();
            firstIndex = call.startIndex;
        } else {
            const Upload up = upload(VkDeviceSize(indices) * size, 4);
            if (!up.data) return;
            std::memcpy(up.data, call.indices.data + size_t(call.startIndex) * size, size_t(indices) * size);
            indexBuffer = up.chunk->buffer;
            indexOffset = up.offset;
        }
    }
    const VkDeviceSize uniformAlign = std::max<VkDeviceSize>(device_->properties().limits.minUniformBufferOffsetAlignment, 16);
    const Upload uniforms = upload(sizeof(FfpUniforms), uniformAlign);
    if (!uniforms.data) return;
    fillUniforms(call, target.width, target.height, *reinterpret_cast<FfpUniforms *>(uniforms.data));

    VkCommandBuffer cmd = device_->commands();
    if (call.occlusionCounter && !occlusion_) {
        VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        info.queryType = VK_QUERY_TYPE_OCCLUSION;
        info.queryCount = 1;
        if (vkCreateQueryPool(device_->device(), &info, nullptr, &occlusion_) != VK_SUCCESS) {
            occlusion_ = VK_NULL_HANDLE;
            logOnce("vkCreateQueryPool failed: occlusion queries count no samples");
        }
    }
    const bool counted = call.occlusionCounter && occlusion_;
    if (counted) { // counted one draw at a time: reset, draw, read
        endRendering();
        vkCmdResetQueryPool(cmd, occlusion_, 0, 1);
    }
    beginRendering(rt, ds);
    // The vertex shader does D3D9's viewport transform for x and y (see ffp_shaders.cpp); Vulkan's
    // viewport covers the target, with D3D9's depth range (pre-transformed z is already final).
    const bool transformed = call.key.transformed;
    const VkViewport whole{0.0f, 0.0f, float(target.width), float(target.height), transformed ? 0.0f : vp.MinZ,
                           transformed ? 1.0f : vp.MaxZ};
    vkCmdSetViewport(cmd, 0, 1, &whole);
    const VkRect2D scissor{{left, top}, {uint32_t(right - left), uint32_t(bottom - top)}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    const D3DCOLOR f = call.output.blendFactor;
    const float constants[4] = {float((f >> 16) & 0xFF) / 255.0f, float((f >> 8) & 0xFF) / 255.0f,
                                float(f & 0xFF) / 255.0f, float(f >> 24) / 255.0f};
    vkCmdSetBlendConstants(cmd, constants);
    if (key.stencilEnable) vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, call.output.stencilRef);
    if (key.depthBias) {
        // D3D9's bias is in depth units; Vulkan's constant is in steps of the format's
        // resolution: 2^-bits of a fixed-point depth buffer, and for the float formats (the
        // D24S8 fallback D32_SFLOAT_S8) 2^(e - 23) for the primitive's largest exponent e,
        // which is 2^-24 too for depths in [0.5, 1), where perspective puts nearly all of them.
        const double steps = (ds->format_ == VK_FORMAT_D16_UNORM ? 65536.0 : 16777216.0) * device_->depthBiasStep();
        vkCmdSetDepthBias(cmd, float(call.output.depthBias * steps), 0.0f, call.output.slopeScaleDepthBias);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const uint32_t dynamicOffset = uint32_t(uniforms.offset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &uniforms.chunk->uniforms, 1,
                            &dynamicOffset);
    if (writeCount)
        vkCmdPushDescriptorSetKHR(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, kTextureSet, writeCount, writes);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &vertexOffset);
    if (counted) vkCmdBeginQuery(cmd, occlusion_, 0, 0);
    if (call.indexed) {
        vkCmdBindIndexBuffer(cmd, indexBuffer, indexOffset, call.indices.index32 ? VK_INDEX_TYPE_UINT32 : VK_INDEX_TYPE_UINT16);
        vkCmdDrawIndexed(cmd, indices, 1, firstIndex, int32_t(int64_t(call.baseVertex) - int64_t(call.minIndex)), 0);
    } else {
        vkCmdDraw(cmd, indices, 1, 0, 0);
    }
    rt->newer_ = VulkanSurface::Newer::Image;
    if (counted) {
        vkCmdEndQuery(cmd, occlusion_, 0);
        endRendering();
        device_->waitIdle();
        uint64_t samples = 0;
        vkGetQueryPoolResults(device_->device(), occlusion_, 0, 1, sizeof samples, &samples, sizeof samples,
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        *call.occlusionCounter += samples;
    }
}

void VulkanBackend::copy(Surface &src, const RECT *srcRect, Surface &dst, const RECT *dstRect, CopyFilter filter)
{
    auto &s = static_cast<VulkanSurface &>(src);
    auto &d = static_cast<VulkanSurface &>(dst);
    if (s.desc().depthStencil || d.desc().depthStencil) { // whole into whole, one format: image to image
        if (!ensureImage(s) || !ensureImage(d) || s.format_ != d.format_) return;
        endRendering();
        barrier();
        const VkImageAspectFlags aspect =
            VK_IMAGE_ASPECT_DEPTH_BIT | (hasStencil(s.format_) ? VK_IMAGE_ASPECT_STENCIL_BIT : 0);
        VkImageCopy region{};
        region.srcSubresource = region.dstSubresource = {aspect, 0, 0, 1};
        region.extent = {d.desc().width, d.desc().height, 1};
        vkCmdCopyImage(device_->commands(), s.image_, VK_IMAGE_LAYOUT_GENERAL, d.image_, VK_IMAGE_LAYOUT_GENERAL, 1,
                       &region);
        barrier();
        return;
    }
    readBack(s);
    readBack(d);
    copyPixels(s.memory_.data(), s.pitch_, s.desc(), srcRect, d.memory_.data(), d.pitch_, d.desc(), dstRect, filter);
    d.newer_ = VulkanSurface::Newer::Memory;
}

bool VulkanBackend::present(Surface &backBuffer, HWND window)
{
    if (swapchainFailed_ || !window) return false;
    std::unique_ptr<Swapchain> &swapchain = swapchains_[window];
    if (!swapchain) {
        std::string error;
        swapchain = Swapchain::create(*device_, reinterpret_cast<SDL_Window *>(window), error);
        if (!swapchain) {
            logWarning("presenting through SDL, not a Vulkan swap chain: %s", error.c_str());
            swapchains_.erase(window);
            swapchainFailed_ = true;
            return false;
        }
    }
    auto &s = static_cast<VulkanSurface &>(backBuffer);
    syncImage(s);
    if (!s.image_) return false;
    endRendering();
    barrier();
    return swapchain->present(s.image_, s.desc().width, s.desc().height);
}

void VulkanBackend::wait()
{
    endRendering();
    device_->waitIdle();
}

uint64_t VulkanBackend::fence() { return device_->lastWorkSerial(); }

bool VulkanBackend::done(uint64_t fence, bool flush)
{
    if (device_->completed(fence)) return true;
    if (flush && fence >= device_->recordingSerial()) { // still being recorded: hand it on
        endRendering();
        device_->submit();
    }
    return device_->completed(fence);
}

} // namespace d3d9emu::backend::vk
