// A window's swap chain: each Present copies (stretching, as a windowed D3D9 Present does)
// the back buffer's image into the next swap-chain image and queues it for display.
#pragma once

#include "backends/vulkan/vulkan_device.h"

#include <memory>
#include <string>
#include <vector>

struct SDL_Window;

namespace d3d9emu::backend::vk {

class Swapchain {
public:
    // Null, with `error` saying why, when this window cannot be presented to with Vulkan.
    static std::unique_ptr<Swapchain> create(VulkanDevice &device, SDL_Window *window, std::string &error);
    ~Swapchain();

    // `source` is in the GENERAL layout, `width` x `height`, and its last writes are recorded.
    bool present(VkImage source, uint32_t width, uint32_t height);
    uint64_t presents() const { return presents_; }

private:
    explicit Swapchain(VulkanDevice &device) : device_(device) {}
    bool build(std::string &error);
    void destroyChain();

    VulkanDevice &device_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_B8G8R8A8_UNORM;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<VkSemaphore> rendered_; // one per image: the copy into it is done
    VkSemaphore acquired_ = VK_NULL_HANDLE;
    uint64_t presents_ = 0;
};

} // namespace d3d9emu::backend::vk
