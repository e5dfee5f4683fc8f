#include "backends/vulkan/vulkan_device.h"
#include "util/log.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace d3d9emu::backend::vk {

// --- Memory ------------------------------------------------------------------------------

void MemoryAllocator::init(VkDevice device, const VkPhysicalDeviceMemoryProperties &properties)
{
    device_ = device;
    properties_ = properties;
}

void MemoryAllocator::releaseAll()
{
    for (Block &b : blocks_)
        if (b.memory) vkFreeMemory(device_, b.memory, nullptr);
    blocks_.clear();
}

bool MemoryAllocator::allocate(const VkMemoryRequirements &req, VkMemoryPropertyFlags flags, Allocation &out)
{
    uint32_t type = UINT32_MAX;
    for (uint32_t i = 0; i < properties_.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & flags) == flags) type = i;
    if (type == UINT32_MAX) return false;
    const VkDeviceSize align = std::max<VkDeviceSize>(req.alignment, 16);
    for (uint32_t bi = 0; bi < blocks_.size(); ++bi) {
        Block &b = blocks_[bi];
        if (!b.memory || b.type != type) continue;
        for (size_t r = 0; r < b.free.size(); ++r) {
            Range &range = b.free[r];
            const VkDeviceSize start = (range.offset + align - 1) / align * align;
            if (start + req.size > range.offset + range.size) continue;
            out = Allocation{b.memory, start, req.size, b.mapped ? b.mapped + start : nullptr, bi};
            const Range after{start + req.size, range.offset + range.size - (start + req.size)};
            const VkDeviceSize before = start - range.offset;
            if (before > 0) {
                range.size = before;
                if (after.size > 0) b.free.insert(b.free.begin() + long(r) + 1, after);
            } else if (after.size > 0) {
                range = after;
            } else {
                b.free.erase(b.free.begin() + long(r));
            }
            return true;
        }
    }
    Block block;
    block.type = type;
    block.size = std::max(kBlockSize, req.size);
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = block.size;
    info.memoryTypeIndex = type;
    if (vkAllocateMemory(device_, &info, nullptr, &block.memory) != VK_SUCCESS) return false;
    if (properties_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        void *p = nullptr;
        if (vkMapMemory(device_, block.memory, 0, VK_WHOLE_SIZE, 0, &p) != VK_SUCCESS) {
            vkFreeMemory(device_, block.memory, nullptr);
            return false;
        }
        block.mapped = static_cast<uint8_t *>(p);
    }
    block.free.push_back(Range{0, block.size});
    uint32_t slot = 0;
    while (slot < blocks_.size() && blocks_[slot].memory) ++slot;
    if (slot == blocks_.size()) blocks_.push_back(std::move(block));
    else blocks_[slot] = std::move(block);
    return allocate(req, flags, out);
}

void MemoryAllocator::free(const Allocation &a)
{
    if (!a.memory) return;
    Block &b = blocks_[a.block];
    auto it = std::lower_bound(b.free.begin(), b.free.end(), a.offset,
                               [](const Range &r, VkDeviceSize offset) { return r.offset < offset; });
    it = b.free.insert(it, Range{a.offset, a.size});
    if (it + 1 != b.free.end() && it->offset + it->size == (it + 1)->offset) {
        it->size += (it + 1)->size;
        b.free.erase(it + 1);
    }
    if (it != b.free.begin() && (it - 1)->offset + (it - 1)->size == it->offset) {
        (it - 1)->size += it->size;
        b.free.erase(it);
    }
    // A block made for one large resource goes back to the driver when that resource goes.
    if (b.size > kBlockSize && b.free.size() == 1 && b.free[0].size == b.size) {
        vkFreeMemory(device_, b.memory, nullptr);
        b = Block{};
    }
}

// --- Instance and device -------------------------------------------------------------------

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT *data, void *)
{
    // D3D9EMU_VK_VALIDATION=1 is for tests: a message is a bug, and the test must fail.
    std::fprintf(stderr, "d3d9emu: Vulkan validation: %s\n", data->pMessage);
    std::fflush(stderr);
    std::abort();
}

bool hasInstanceExtension(const char *name)
{
    uint32_t n = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> extensions(n);
    vkEnumerateInstanceExtensionProperties(nullptr, &n, extensions.data());
    for (const auto &e : extensions)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

bool hasLayer(const char *name)
{
    uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    for (const auto &l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

// A feature structure of the device (`type` its sType) as the device reports it.
template <class Features>
Features queriedFeatures(VkPhysicalDevice device, VkStructureType type)
{
    Features query{type};
    VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &query};
    vkGetPhysicalDeviceFeatures2(device, &features2);
    query.pNext = nullptr;
    return query;
}

bool hasDeviceExtension(VkPhysicalDevice device, const char *name)
{
    uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> extensions(n);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &n, extensions.data());
    for (const auto &e : extensions)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

// D3D9EMU_VK_DEVICE: a number picks by index, other text by part of the device name;
// by default the first discrete GPU, else the first device (lavapipe on a machine without one).
VkPhysicalDevice choosePhysicalDevice(const std::vector<VkPhysicalDevice> &devices, const std::string &select,
                                      std::string &error)
{
    if (!select.empty()) {
        const bool index = std::all_of(select.begin(), select.end(), [](char c) { return std::isdigit(uint8_t(c)); });
        for (size_t i = 0; i < devices.size(); ++i) {
            VkPhysicalDeviceProperties p;
            vkGetPhysicalDeviceProperties(devices[i], &p);
            if (index ? std::strtoul(select.c_str(), nullptr, 10) == i : std::strstr(p.deviceName, select.c_str()) != nullptr)
                return devices[i];
        }
        error = "D3D9EMU_VK_DEVICE=" + select + " matches no Vulkan device";
        return VK_NULL_HANDLE;
    }
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) return d;
    }
    return devices[0];
}

} // namespace

std::unique_ptr<VulkanDevice> VulkanDevice::create(const DeviceOptions &options, std::string &error)
{
    if (!loadGlobalFunctions(error)) return nullptr;
    std::unique_ptr<VulkanDevice> d(new VulkanDevice);

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "d3d9emu";
    app.pEngineName = "d3d9emu";
    app.apiVersion = VK_API_VERSION_1_3;
    std::vector<const char *> layers, extensions;
    if (options.validation) {
        if (!hasLayer("VK_LAYER_KHRONOS_validation")) {
            error = "D3D9EMU_VK_VALIDATION=1 but VK_LAYER_KHRONOS_validation is not installed "
                    "(Debian package vulkan-validationlayers)";
            return nullptr;
        }
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    // Windows are X11 windows under SDL here (Xvfb included); elsewhere the device shows
    // frames through SDL instead.
    if (hasInstanceExtension("VK_KHR_surface") && hasInstanceExtension("VK_KHR_xlib_surface")) {
        extensions.push_back("VK_KHR_surface");
        extensions.push_back("VK_KHR_xlib_surface");
        d->x11Surfaces_ = true;
    }
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = uint32_t(layers.size());
    instanceInfo.ppEnabledLayerNames = layers.data();
    instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
    instanceInfo.ppEnabledExtensionNames = extensions.data();
    if (vkCreateInstance(&instanceInfo, nullptr, &d->instance_) != VK_SUCCESS) {
        error = "vkCreateInstance failed: no Vulkan driver (Debian package mesa-vulkan-drivers provides lavapipe)";
        return nullptr;
    }
    loadInstanceFunctions(d->instance_);
    if (options.validation) {
        VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        // Validation only: the performance hints (GENERAL layouts) are choices, not errors.
        info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
        info.pfnUserCallback = onValidationMessage;
        vkCreateDebugUtilsMessengerEXT(d->instance_, &info, nullptr, &d->messenger_);
    }

    uint32_t count = 0;
    vkEnumeratePhysicalDevices(d->instance_, &count, nullptr);
    if (count == 0) {
        error = "no Vulkan device found (Debian package mesa-vulkan-drivers provides lavapipe)";
        return nullptr;
    }
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(d->instance_, &count, devices.data());
    d->physical_ = choosePhysicalDevice(devices, options.select, error);
    if (!d->physical_) return nullptr;
    vkGetPhysicalDeviceProperties(d->physical_, &d->properties_);
    if (d->properties_.apiVersion < VK_API_VERSION_1_3) {
        error = std::string("Vulkan device ") + d->properties_.deviceName + " lacks Vulkan 1.3 (dynamic rendering)";
        return nullptr;
    }
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(d->physical_, &properties2);
    // lavapipe (Mesa 22) offsets a 24-bit depth by twice the constant factor's steps of 2^-24
    // (measured: DepthBias.ConstantAndSlopeScaled); every other driver by the steps.
    if (driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE) d->depthBiasStep_ = 0.5;

    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d->physical_, &families, nullptr);
    std::vector<VkQueueFamilyProperties> familyProperties(families);
    vkGetPhysicalDeviceQueueFamilyProperties(d->physical_, &families, familyProperties.data());
    uint32_t family = UINT32_MAX;
    for (uint32_t i = 0; i < families && family == UINT32_MAX; ++i)
        if (familyProperties[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) family = i;
    if (family == UINT32_MAX) {
        error = std::string("Vulkan device ") + d->properties_.deviceName + " has no graphics queue";
        return nullptr;
    }

    // Features D3D9 needs where the device has them: wireframe and point fill, depth clamp
    // for pre-transformed vertices, D3D9-style (Bresenham) lines.
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(d->physical_, &supported);
    VkPhysicalDeviceFeatures enabled{};
    enabled.fillModeNonSolid = supported.fillModeNonSolid;
    enabled.depthClamp = supported.depthClamp;
    enabled.largePoints = supported.largePoints;
    enabled.geometryShader = supported.geometryShader; // D3D9's line and point-fill rules
    enabled.shaderClipDistance = supported.shaderClipDistance; // user clip planes (every desktop driver has it)
    d->geometryShaders_ = supported.geometryShader;
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    VkPhysicalDeviceLineRasterizationFeaturesEXT lines{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT};
    std::vector<const char *> deviceExtensions;
    if (hasDeviceExtension(d->physical_, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
        deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
        d->swapchains_ = true;
    }
    if (hasDeviceExtension(d->physical_, VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME)) {
        const auto query = queriedFeatures<VkPhysicalDeviceLineRasterizationFeaturesEXT>(
            d->physical_, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT);
        if (query.bresenhamLines) {
            lines.bresenhamLines = VK_TRUE;
            features13.pNext = &lines;
            deviceExtensions.push_back(VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME);
            d->bresenhamLines_ = true;
        }
    }
    // Textures: push descriptors bind them, D3DTADDRESS_MIRRORONCE is Vulkan 1.2's
    // mirror-clamp-to-edge, D3DSAMP_BORDERCOLOR a custom border colour.
    VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceCustomBorderColorFeaturesEXT border{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_FEATURES_EXT};
    features12.samplerMirrorClampToEdge =
        queriedFeatures<VkPhysicalDeviceVulkan12Features>(d->physical_, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES)
            .samplerMirrorClampToEdge;
    features12.pNext = features13.pNext;
    features13.pNext = &features12;
    if (hasDeviceExtension(d->physical_, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)) {
        deviceExtensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
        d->pushDescriptors_ = true;
    }
    if (hasDeviceExtension(d->physical_, VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME)) {
        const auto query = queriedFeatures<VkPhysicalDeviceCustomBorderColorFeaturesEXT>(
            d->physical_, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_FEATURES_EXT);
        if (query.customBorderColors && query.customBorderColorWithoutFormat) {
            border.customBorderColors = VK_TRUE;
            border.customBorderColorWithoutFormat = VK_TRUE;
            border.pNext = features12.pNext;
            features12.pNext = &border;
            deviceExtensions.push_back(VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);
            d->customBorderColors_ = true;
        }
    }
    // D3D9's cube maps filter within a face, by the sampler's address modes; Vulkan's join
    // the faces unless a sampler asks otherwise through this.
    VkPhysicalDeviceNonSeamlessCubeMapFeaturesEXT nonSeamless{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_NON_SEAMLESS_CUBE_MAP_FEATURES_EXT};
    if (hasDeviceExtension(d->physical_, VK_EXT_NON_SEAMLESS_CUBE_MAP_EXTENSION_NAME)) {
        const auto query = queriedFeatures<VkPhysicalDeviceNonSeamlessCubeMapFeaturesEXT>(
            d->physical_, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_NON_SEAMLESS_CUBE_MAP_FEATURES_EXT);
        if (query.nonSeamlessCubeMap) {
            nonSeamless.nonSeamlessCubeMap = VK_TRUE;
            nonSeamless.pNext = features12.pNext;
            features12.pNext = &nonSeamless;
            deviceExtensions.push_back(VK_EXT_NON_SEAMLESS_CUBE_MAP_EXTENSION_NAME);
            d->nonSeamlessCubes_ = true;
        }
    }
    d->mirrorOnce_ = features12.samplerMirrorClampToEdge;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = family;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.pNext = &features13;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.pEnabledFeatures = &enabled;
    deviceInfo.enabledExtensionCount = uint32_t(deviceExtensions.size());
    deviceInfo.ppEnabledExtensionNames = deviceExtensions.data();
    if (vkCreateDevice(d->physical_, &deviceInfo, nullptr, &d->device_) != VK_SUCCESS) {
        error = std::string("vkCreateDevice failed on ") + d->properties_.deviceName;
        return nullptr;
    }
    vkGetDeviceQueue(d->device_, family, 0, &d->queue_);
    d->queueFamily_ = family;
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = family;
    vkCreateCommandPool(d->device_, &poolInfo, nullptr, &d->pool_);
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(d->physical_, &memory);
    d->memory_.init(d->device_, memory);
    return d;
}

VulkanDevice::~VulkanDevice()
{
    if (device_) {
        waitIdle();
        collect(true, serial_);
        for (auto &release : recording_.releases) release();
        for (Batch &b : spare_) vkDestroyFence(device_, b.fence, nullptr);
        if (recording_.fence) vkDestroyFence(device_, recording_.fence, nullptr);
        memory_.releaseAll();
        vkDestroyCommandPool(device_, pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

bool VulkanDevice::formatSupports(VkFormat format, VkFormatFeatureFlags features) const
{
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(physical_, format, &p);
    return (p.optimalTilingFeatures & features) == features;
}

// --- Submission ---------------------------------------------------------------------------

VkCommandBuffer VulkanDevice::commands()
{
    if (recordingBegun_) return recording_.commands;
    if (!spare_.empty()) {
        recording_.commands = spare_.back().commands;
        recording_.fence = spare_.back().fence;
        spare_.pop_back();
    } else {
        VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        info.commandPool = pool_;
        info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        info.commandBufferCount = 1;
        vkAllocateCommandBuffers(device_, &info, &recording_.commands);
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        vkCreateFence(device_, &fenceInfo, nullptr, &recording_.fence);
    }
    recording_.serial = serial_;
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(recording_.commands, &begin);
    recordingBegun_ = true;
    return recording_.commands;
}

void VulkanDevice::submit(VkSemaphore wait, VkSemaphore signal)
{
    if (wait || signal) commands();
    if (!recordingBegun_) return;
    vkEndCommandBuffer(recording_.commands);
    VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    info.commandBufferCount = 1;
    info.pCommandBuffers = &recording_.commands;
    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    if (wait) {
        info.waitSemaphoreCount = 1;
        info.pWaitSemaphores = &wait;
        info.pWaitDstStageMask = &waitStage;
    }
    if (signal) {
        info.signalSemaphoreCount = 1;
        info.pSignalSemaphores = &signal;
    }
    if (vkQueueSubmit(queue_, 1, &info, recording_.fence) != VK_SUCCESS) {
        logError("vkQueueSubmit failed: the Vulkan device is lost");
        std::abort();
    }
    inFlight_.push_back(std::move(recording_));
    recording_ = Batch{};
    recordingBegun_ = false;
    ++serial_;
}

void VulkanDevice::retire(Batch &batch)
{
    for (auto &release : batch.releases) release();
    batch.releases.clear();
    completed_ = batch.serial;
    vkResetFences(device_, 1, &batch.fence);
    vkResetCommandBuffer(batch.commands, 0);
    spare_.push_back(std::move(batch));
}

void VulkanDevice::collect(bool wait, uint64_t upTo)
{
    while (!inFlight_.empty()) {
        Batch &front = inFlight_.front();
        const bool mustWait = wait && front.serial <= upTo;
        const VkResult r = vkWaitForFences(device_, 1, &front.fence, VK_TRUE, mustWait ? UINT64_MAX : 0);
        if (r != VK_SUCCESS) break;
        Batch done = std::move(front);
        inFlight_.pop_front();
        retire(done);
    }
    if (inFlight_.empty() && !recordingBegun_) completed_ = serial_ - 1;
}

void VulkanDevice::waitFor(uint64_t serial)
{
    if (serial >= serial_ && recordingBegun_) submit();
    collect(true, serial);
}

bool VulkanDevice::completed(uint64_t serial)
{
    if (serial <= completed_) return true;
    collect(false, 0);
    return serial <= completed_;
}

void VulkanDevice::releaseLater(std::function<void()> release)
{
    if (recordingBegun_) recording_.releases.push_back(std::move(release));
    else if (!inFlight_.empty()) inFlight_.back().releases.push_back(std::move(release));
    else release();
}

} // namespace d3d9emu::backend::vk
