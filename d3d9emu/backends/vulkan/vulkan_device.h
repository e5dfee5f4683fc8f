// One Vulkan device for one D3D9 device: instance and driver choice, memory
// suballocated from large blocks, and submission in numbered batches so that a resource
// can wait for exactly the work that used it.
#pragma once

#include "backends/vulkan/vulkan_api.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace d3d9emu::backend::vk {

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    uint8_t *mapped = nullptr; // host-visible allocations only
    uint32_t block = 0;
};

// First-fit suballocation from blocks of kBlockSize (larger requests get a block of their
// own size), one list of blocks per memory type.
class MemoryAllocator {
public:
    static constexpr VkDeviceSize kBlockSize = 64ull << 20;

    void init(VkDevice device, const VkPhysicalDeviceMemoryProperties &properties);
    ~MemoryAllocator() { releaseAll(); }
    void releaseAll();
    // false when the device is out of memory.
    bool allocate(const VkMemoryRequirements &requirements, VkMemoryPropertyFlags flags, Allocation &out);
    void free(const Allocation &allocation);
    uint32_t blockCount() const { return uint32_t(blocks_.size()); }

private:
    struct Range {
        VkDeviceSize offset, size;
    };
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        uint32_t type = 0;
        VkDeviceSize size = 0;
        uint8_t *mapped = nullptr;
        std::vector<Range> free; // sorted by offset, neighbours merged
    };

    VkDevice device_ = VK_NULL_HANDLE;
    VkPhysicalDeviceMemoryProperties properties_{};
    std::vector<Block> blocks_;
};

struct DeviceOptions {
    std::string select;   // D3D9EMU_VK_DEVICE: index or part of the name; "" = first discrete GPU, else any
    bool validation = false; // D3D9EMU_VK_VALIDATION=1: Khronos validation, any message aborts
};

class VulkanDevice {
public:
    // Null, with `error` naming what is missing, when there is no usable Vulkan device.
    static std::unique_ptr<VulkanDevice> create(const DeviceOptions &options, std::string &error);
    ~VulkanDevice();

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical() const { return physical_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    // VK_KHR_xlib_surface on the instance and VK_KHR_swapchain on the device.
    bool canPresentToX11() const { return x11Surfaces_ && swapchains_; }
    VkDevice device() const { return device_; }
    const VkPhysicalDeviceProperties &properties() const { return properties_; }
    bool bresenhamLines() const { return bresenhamLines_; }
    bool geometryShaders() const { return geometryShaders_; }
    // VK_KHR_push_descriptor: how draws bind their textures (none without it).
    bool pushDescriptors() const { return pushDescriptors_; }
    // VK_EXT_custom_border_color: D3DSAMP_BORDERCOLOR as it is (else the nearest of Vulkan's three).
    bool customBorderColors() const { return customBorderColors_; }
    bool mirrorOnce() const { return mirrorOnce_; } // samplerMirrorClampToEdge
    bool nonSeamlessCubes() const { return nonSeamlessCubes_; } // VK_EXT_non_seamless_cube_map
    // What vkCmdSetDepthBias's constant factor is multiplied by to be in steps of a
    // fixed-point depth format's resolution (1 but on a driver that offsets by more).
    double depthBiasStep() const { return depthBiasStep_; }
    MemoryAllocator &memory() { return memory_; }
    bool formatSupports(VkFormat format, VkFormatFeatureFlags features) const;

    // The command buffer being recorded, begun on first use.
    VkCommandBuffer commands();
    // The number of the batch being recorded; work recorded now completes with it.
    uint64_t recordingSerial() const { return serial_; }
    // The batch the work recorded so far completes with: the recording one, or with nothing
    // recorded yet, the last submitted.
    uint64_t lastWorkSerial() const { return recordingBegun_ ? serial_ : serial_ - 1; }
    // Submits the recorded batch, if anything was recorded (always, when it must wait for
    // or signal a semaphore).
    void submit(VkSemaphore wait = VK_NULL_HANDLE, VkSemaphore signal = VK_NULL_HANDLE);
    // Waits until batch `serial` has completed, submitting it first if it is the current one.
    void waitFor(uint64_t serial);
    void waitIdle() { waitFor(serial_); }
    bool completed(uint64_t serial);
    // Runs `release` once the work recorded so far has completed.
    void releaseLater(std::function<void()> release);

private:
    struct Batch {
        VkCommandBuffer commands = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        uint64_t serial = 0;
        std::vector<std::function<void()>> releases;
    };

    VulkanDevice() = default;
    void retire(Batch &batch);
    void collect(bool wait, uint64_t upTo);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    bool x11Surfaces_ = false;
    bool swapchains_ = false;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    bool bresenhamLines_ = false;
    bool geometryShaders_ = false;
    bool pushDescriptors_ = false;
    bool customBorderColors_ = false;
    bool mirrorOnce_ = false;
    bool nonSeamlessCubes_ = false;
    double depthBiasStep_ = 1.0;
    MemoryAllocator memory_;

    Batch recording_;
    bool recordingBegun_ = false;
    uint64_t serial_ = 1;    // the recording batch's number
    uint64_t completed_ = 0; // every batch up to this one has completed
    std::deque<Batch> inFlight_;
    std::vector<Batch> spare_;
};

} // namespace d3d9emu::backend::vk
