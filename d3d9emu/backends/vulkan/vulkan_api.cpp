#include "backends/vulkan/vulkan_api.h"

#include <dlfcn.h>
#include <mutex>

namespace d3d9emu::backend::vk {

#define D3D9EMU_VK_DEFINE(name) PFN_##name name = nullptr;
D3D9EMU_VK_GLOBAL_FUNCTIONS(D3D9EMU_VK_DEFINE)
D3D9EMU_VK_WSI_FUNCTIONS(D3D9EMU_VK_DEFINE)
D3D9EMU_VK_EXTENSION_FUNCTIONS(D3D9EMU_VK_DEFINE)
D3D9EMU_VK_INSTANCE_FUNCTIONS(D3D9EMU_VK_DEFINE)
D3D9EMU_VK_DEBUG_FUNCTIONS(D3D9EMU_VK_DEFINE)
D3D9EMU_VK_DEVICE_FUNCTIONS(D3D9EMU_VK_DEFINE)
#undef D3D9EMU_VK_DEFINE

namespace {

PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
std::mutex loadMutex;

} // namespace

bool loadGlobalFunctions(std::string &error)
{
    const std::lock_guard<std::mutex> guard(loadMutex);
    if (getInstanceProcAddr) return true;
    void *loader = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!loader) {
        error = "the Vulkan loader libvulkan.so.1 is not installed (Debian package libvulkan1)";
        return false;
    }
    getInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(loader, "vkGetInstanceProcAddr"));
    if (!getInstanceProcAddr) {
        error = "libvulkan.so.1 has no vkGetInstanceProcAddr";
        return false;
    }
#define D3D9EMU_VK_LOAD(name) name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(nullptr, #name));
    D3D9EMU_VK_GLOBAL_FUNCTIONS(D3D9EMU_VK_LOAD)
#undef D3D9EMU_VK_LOAD
    return true;
}

void loadInstanceFunctions(VkInstance instance)
{
    static std::once_flag once;
    std::call_once(once, [instance] {
#define D3D9EMU_VK_LOAD(name) name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(instance, #name));
        D3D9EMU_VK_INSTANCE_FUNCTIONS(D3D9EMU_VK_LOAD)
        D3D9EMU_VK_DEBUG_FUNCTIONS(D3D9EMU_VK_LOAD)
        D3D9EMU_VK_DEVICE_FUNCTIONS(D3D9EMU_VK_LOAD)
        D3D9EMU_VK_WSI_FUNCTIONS(D3D9EMU_VK_LOAD)
        D3D9EMU_VK_EXTENSION_FUNCTIONS(D3D9EMU_VK_LOAD)
#undef D3D9EMU_VK_LOAD
    });
}

PFN_vkVoidFunction instanceFunction(VkInstance instance, const char *name)
{
    return getInstanceProcAddr(instance, name);
}

} // namespace d3d9emu::backend::vk
