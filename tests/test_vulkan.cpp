// The Vulkan backend's own behaviour: clear errors where Vulkan is missing, device choice.
// (Everything else it shares with the CPU backend is tested by running the whole suite
// on it: see tests/CMakeLists.txt.)
#include "support/test_device.h"

#include <gtest/gtest.h>

namespace {

HRESULT createVulkanDevice(IDirect3DDevice9 **device)
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp = windowedParams(32, 32);
    *device = nullptr;
    const HRESULT hr = d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, device);
    d3d->Release();
    return hr;
}

// With `name=value` set, CreateDevice on Vulkan fails and stderr says `why`.
void expectNotAvailable(const char *name, const char *value, const char *why)
{
    ScopedEnv backend("D3D9EMU_BACKEND", "vulkan");
    ScopedEnv setting(name, value);
    IDirect3DDevice9 *device = nullptr;
    testing::internal::CaptureStderr();
    EXPECT_EQ(createVulkanDevice(&device), D3DERR_NOTAVAILABLE) << name << "=" << value;
    EXPECT_NE(testing::internal::GetCapturedStderr().find(why), std::string::npos) << why;
}

} // namespace

TEST(VulkanBackend, WithoutADriverCreateDeviceIsNotAvailableAndNamesThePackage)
{
    ScopedEnv backend("D3D9EMU_BACKEND", "vulkan");
    ScopedEnv noDriver("VK_ICD_FILENAMES", "/nonexistent/no_driver_icd.json");
    ScopedEnv noLayers("D3D9EMU_VK_VALIDATION", nullptr);
    IDirect3DDevice9 *device = nullptr;
    testing::internal::CaptureStderr();
    const HRESULT hr = createVulkanDevice(&device);
    const std::string message = testing::internal::GetCapturedStderr();
    EXPECT_EQ(hr, D3DERR_NOTAVAILABLE);
    EXPECT_EQ(device, nullptr);
    EXPECT_NE(message.find("mesa-vulkan-drivers"), std::string::npos) << message;
}

TEST(VulkanBackend, TheDeviceIsChosenByIndexOrName)
{
    ScopedEnv backend("D3D9EMU_BACKEND", "vulkan");
    for (const char *select : {"0", "llvmpipe"}) {
        ScopedEnv choice("D3D9EMU_VK_DEVICE", select);
        IDirect3DDevice9 *device = nullptr;
        EXPECT_EQ(createVulkanDevice(&device), D3D_OK) << select;
        if (device) device->Release();
    }
    expectNotAvailable("D3D9EMU_VK_DEVICE", "no such device", "D3D9EMU_VK_DEVICE=no such device");
}

TEST(VulkanBackend, AnUnknownShaderModeIsNotAvailable)
{
    expectNotAvailable("D3D9EMU_VK_SHADERS", "fast", "D3D9EMU_VK_SHADERS=fast");
}
