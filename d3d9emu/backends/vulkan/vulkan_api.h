// The Vulkan entry points the backend calls, loaded at run time from the loader
// (libvulkan.so.1), so that the library starts, and CreateDevice can say what is missing,
// on a machine without Vulkan.
#pragma once

#define VK_NO_PROTOTYPES
#include <vulkan/vulkan.h>

#include <string>

namespace d3d9emu::backend::vk {

#define D3D9EMU_VK_GLOBAL_FUNCTIONS(X) \
    X(vkCreateInstance) X(vkEnumerateInstanceLayerProperties) X(vkEnumerateInstanceExtensionProperties)

#define D3D9EMU_VK_INSTANCE_FUNCTIONS(X)                                                                        \
    X(vkDestroyInstance) X(vkEnumeratePhysicalDevices) X(vkGetPhysicalDeviceProperties)                         \
    X(vkGetPhysicalDeviceProperties2) X(vkGetPhysicalDeviceQueueFamilyProperties)                               \
    X(vkGetPhysicalDeviceMemoryProperties) X(vkGetPhysicalDeviceFormatProperties) X(vkGetPhysicalDeviceFeatures) \
    X(vkGetPhysicalDeviceFeatures2) X(vkEnumerateDeviceExtensionProperties) X(vkCreateDevice)                   \
    X(vkGetDeviceProcAddr)

#define D3D9EMU_VK_DEBUG_FUNCTIONS(X) X(vkCreateDebugUtilsMessengerEXT) X(vkDestroyDebugUtilsMessengerEXT)

// Window-system functions (VK_KHR_surface, VK_KHR_swapchain): null where the loader or
// driver lacks them. (vkCreateXlibSurfaceKHR is looked up where X11's headers are included.)
#define D3D9EMU_VK_WSI_FUNCTIONS(X)                                                                              \
    X(vkDestroySurfaceKHR) X(vkGetPhysicalDeviceSurfaceSupportKHR) X(vkGetPhysicalDeviceSurfaceCapabilitiesKHR) \
    X(vkGetPhysicalDeviceSurfaceFormatsKHR) X(vkCreateSwapchainKHR)                   \
    X(vkDestroySwapchainKHR) X(vkGetSwapchainImagesKHR) X(vkAcquireNextImageKHR) X(vkQueuePresentKHR)          \
    X(vkCreateSemaphore) X(vkDestroySemaphore) X(vkCmdBlitImage)

// Device extension functions: null where the driver lacks the extension.
#define D3D9EMU_VK_EXTENSION_FUNCTIONS(X) X(vkCmdPushDescriptorSetKHR)

#define D3D9EMU_VK_DEVICE_FUNCTIONS(X)                                                                           \
    X(vkDestroyDevice) X(vkGetDeviceQueue) X(vkQueueSubmit) X(vkDeviceWaitIdle) X(vkAllocateMemory)             \
    X(vkFreeMemory) X(vkMapMemory) X(vkCreateBuffer) X(vkDestroyBuffer) X(vkGetBufferMemoryRequirements)        \
    X(vkBindBufferMemory) X(vkCreateImage) X(vkDestroyImage) X(vkGetImageMemoryRequirements)                    \
    X(vkBindImageMemory) X(vkCreateImageView) X(vkDestroyImageView) X(vkCreateShaderModule)                    \
    X(vkDestroyShaderModule) X(vkCreatePipelineCache) X(vkDestroyPipelineCache) X(vkGetPipelineCacheData)      \
    X(vkCreateGraphicsPipelines) X(vkDestroyPipeline) X(vkCreatePipelineLayout) X(vkDestroyPipelineLayout)     \
    X(vkCreateDescriptorSetLayout) X(vkDestroyDescriptorSetLayout) X(vkCreateDescriptorPool)                   \
    X(vkDestroyDescriptorPool) X(vkAllocateDescriptorSets) X(vkUpdateDescriptorSets) X(vkCreateCommandPool)    \
    X(vkDestroyCommandPool) X(vkAllocateCommandBuffers) X(vkBeginCommandBuffer) X(vkEndCommandBuffer)          \
    X(vkResetCommandBuffer) X(vkCreateFence) X(vkDestroyFence) X(vkWaitForFences) X(vkResetFences)             \
    X(vkCreateQueryPool) X(vkDestroyQueryPool) X(vkGetQueryPoolResults) X(vkCmdBeginQuery) X(vkCmdEndQuery)    \
    X(vkCmdResetQueryPool) X(vkCmdBeginRendering) X(vkCmdEndRendering) X(vkCmdBindPipeline)                    \
    X(vkCmdBindVertexBuffers) X(vkCmdBindIndexBuffer) X(vkCmdBindDescriptorSets) X(vkCmdSetViewport)           \
    X(vkCmdSetScissor) X(vkCmdSetBlendConstants) X(vkCmdDraw) X(vkCmdDrawIndexed) X(vkCmdClearAttachments)     \
    X(vkCmdClearColorImage) X(vkCmdClearDepthStencilImage) X(vkCmdPipelineBarrier) X(vkCmdCopyImageToBuffer)   \
    X(vkCmdCopyBufferToImage) X(vkCmdCopyImage) X(vkCreateSampler) X(vkDestroySampler) \
    X(vkCmdSetStencilReference) X(vkCmdSetDepthBias)

#define D3D9EMU_VK_DECLARE(name) extern PFN_##name name;
D3D9EMU_VK_GLOBAL_FUNCTIONS(D3D9EMU_VK_DECLARE)
D3D9EMU_VK_WSI_FUNCTIONS(D3D9EMU_VK_DECLARE)
D3D9EMU_VK_EXTENSION_FUNCTIONS(D3D9EMU_VK_DECLARE)
D3D9EMU_VK_INSTANCE_FUNCTIONS(D3D9EMU_VK_DECLARE)
D3D9EMU_VK_DEBUG_FUNCTIONS(D3D9EMU_VK_DECLARE)
D3D9EMU_VK_DEVICE_FUNCTIONS(D3D9EMU_VK_DECLARE)
#undef D3D9EMU_VK_DECLARE

// Opens the loader once per process; false with `error` set when it is not installed.
bool loadGlobalFunctions(std::string &error);
// The instance and device functions, loaded once through the first instance: the
// loader's entry points, which find each call's driver (and layers) from its handle, so
// they serve every instance and device of the process.
void loadInstanceFunctions(VkInstance instance);
PFN_vkVoidFunction instanceFunction(VkInstance instance, const char *name);

} // namespace d3d9emu::backend::vk
