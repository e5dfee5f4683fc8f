#include "backends/vulkan/vulkan_swapchain.h"

#include <SDL.h>
#include <SDL_syswm.h>

#include <algorithm>

namespace d3d9emu::backend::vk {

namespace {

// VK_KHR_xlib_surface's one entry point, declared here rather than through
// <vulkan/vulkan_xlib.h>, so that X11's headers (and their macros) stay out of the backend.
struct XlibSurfaceCreateInfo {
    VkStructureType sType;
    const void *pNext;
    VkFlags flags;
    void *display; // Display *
    unsigned long window; // Window
};
using CreateXlibSurface = VkResult(VKAPI_PTR *)(VkInstance, const XlibSurfaceCreateInfo *,
                                                const VkAllocationCallbacks *, VkSurfaceKHR *);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags src,
                  VkAccessFlags dst)
{
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = src;
    b.dstAccessMask = dst;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                         nullptr, 1, &b);
}

} // namespace

std::unique_ptr<Swapchain> Swapchain::create(VulkanDevice &device, SDL_Window *window, std::string &error)
{
    if (!device.canPresentToX11()) {
        error = "the Vulkan driver has no X11 swap chain (VK_KHR_xlib_surface, VK_KHR_swapchain)";
        return nullptr;
    }
    SDL_SysWMinfo info;
    SDL_VERSION(&info.version);
    if (!SDL_GetWindowWMInfo(window, &info) || info.subsystem != SDL_SYSWM_X11) {
        error = "the window is not an X11 window";
        return nullptr;
    }
    auto create = reinterpret_cast<CreateXlibSurface>(instanceFunction(device.instance(), "vkCreateXlibSurfaceKHR"));
    std::unique_ptr<Swapchain> s(new Swapchain(device));
    const XlibSurfaceCreateInfo surfaceInfo{VkStructureType(1000004000) /* XLIB_SURFACE_CREATE_INFO_KHR */, nullptr, 0,
                                            info.info.x11.display, info.info.x11.window};
    VkBool32 supported = VK_FALSE;
    if (!create || create(device.instance(), &surfaceInfo, nullptr, &s->surface_) != VK_SUCCESS ||
        vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.queueFamily(), s->surface_, &supported) !=
            VK_SUCCESS ||
        !supported) {
        error = "the Vulkan device cannot present to this window";
        return nullptr;
    }
    VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    vkCreateSemaphore(device.device(), &semaphore, nullptr, &s->acquired_);
    if (!s->build(error)) return nullptr;
    return s;
}

Swapchain::~Swapchain()
{
    device_.waitIdle();
    // The last present's semaphores too: the fences say nothing of the presentation engine's
    // wait, and the validation layer (rightly) saw one still in use at exit, now and then.
    vkDeviceWaitIdle(device_.device());
    destroyChain();
    if (acquired_) vkDestroySemaphore(device_.device(), acquired_, nullptr);
    if (surface_) vkDestroySurfaceKHR(device_.instance(), surface_, nullptr);
}

void Swapchain::destroyChain()
{
    for (VkSemaphore s : rendered_) vkDestroySemaphore(device_.device(), s, nullptr);
    rendered_.clear();
    images_.clear();
    if (swapchain_) vkDestroySwapchainKHR(device_.device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

bool Swapchain::build(std::string &error)
{
    VkSurfaceCapabilitiesKHR caps;
    vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps);
    uint32_t n = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &n, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(n);
    vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &n, formats.data());
    if (formats.empty()) {
        error = "the window offers no surface format";
        return false;
    }
    format_ = formats[0].format;
    VkColorSpaceKHR colorSpace = formats[0].colorSpace;
    for (const auto &f : formats)
        if (f.format == VK_FORMAT_B8G8R8A8_UNORM) format_ = f.format, colorSpace = f.colorSpace;
    extent_ = caps.currentExtent;
    if (extent_.width == UINT32_MAX) extent_ = caps.minImageExtent;
    if (extent_.width == 0 || extent_.height == 0) return true; // minimised: nothing to show
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = std::max(2u, caps.minImageCount);
    if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
    info.imageFormat = format_;
    info.imageColorSpace = colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR; // D3DPRESENT_INTERVAL_DEFAULT: one frame per refresh
    info.clipped = VK_TRUE;
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) ||
        vkCreateSwapchainKHR(device_.device(), &info, nullptr, &swapchain_) != VK_SUCCESS) {
        error = "vkCreateSwapchainKHR failed";
        return false;
    }
    vkGetSwapchainImagesKHR(device_.device(), swapchain_, &n, nullptr);
    images_.resize(n);
    vkGetSwapchainImagesKHR(device_.device(), swapchain_, &n, images_.data());
    rendered_.resize(n);
    VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkSemaphore &s : rendered_) vkCreateSemaphore(device_.device(), &semaphore, nullptr, &s);
    return true;
}

bool Swapchain::present(VkImage source, uint32_t width, uint32_t height)
{
    for (int attempt = 0; attempt < 2; ++attempt) {
        std::string error;
        if (!swapchain_) {
            device_.waitIdle();
            destroyChain();
            if (!build(error)) return false;
            if (!swapchain_) return true; // minimised
        }
        uint32_t index = 0;
        const VkResult acquired =
            vkAcquireNextImageKHR(device_.device(), swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
        if (acquired == VK_ERROR_OUT_OF_DATE_KHR) { // the window changed size: a new chain
            device_.waitIdle();
            destroyChain();
            continue;
        }
        if (acquired != VK_SUCCESS && acquired != VK_SUBOPTIMAL_KHR) return false;
        VkCommandBuffer cmd = device_.commands();
        const VkImage target = images_[index];
        imageBarrier(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_ACCESS_MEMORY_WRITE_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
        VkImageBlit blit{};
        blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        blit.srcOffsets[1] = {int32_t(width), int32_t(height), 1};
        blit.dstOffsets[1] = {int32_t(extent_.width), int32_t(extent_.height), 1};
        const bool same = width == extent_.width && height == extent_.height;
        vkCmdBlitImage(cmd, source, VK_IMAGE_LAYOUT_GENERAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                       same ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
        imageBarrier(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     VK_ACCESS_TRANSFER_WRITE_BIT, 0);
        device_.submit(acquired_, rendered_[index]);
        VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        info.waitSemaphoreCount = 1;
        info.pWaitSemaphores = &rendered_[index];
        info.swapchainCount = 1;
        info.pSwapchains = &swapchain_;
        info.pImageIndices = &index;
        const VkResult shown = vkQueuePresentKHR(device_.queue(), &info);
        // The acquire semaphore is reused next frame: this frame's wait on it must be over.
        device_.waitIdle();
        if (shown == VK_ERROR_OUT_OF_DATE_KHR || shown == VK_SUBOPTIMAL_KHR) {
            destroyChain(); // rebuilt at the next Present
        } else if (shown != VK_SUCCESS) {
            return false;
        }
        ++presents_;
        return true;
    }
    return false;
}

} // namespace d3d9emu::backend::vk
