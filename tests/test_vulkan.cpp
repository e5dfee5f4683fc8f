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

// An event query is done when the work before it has completed on the device, not when it
// has been recorded: with nothing handed to the device, GetData without FLUSH says S_FALSE;
// polled with FLUSH it becomes S_OK.
TEST(VulkanBackend, EventQueriesWaitForTheDevice)
{
    ScopedEnv backend("D3D9EMU_BACKEND", "vulkan");
    IDirect3DDevice9 *device = nullptr;
    ASSERT_EQ(createVulkanDevice(&device), D3D_OK);
    IDirect3DQuery9 *event = nullptr;
    ASSERT_EQ(device->CreateQuery(D3DQUERYTYPE_EVENT, &event), D3D_OK);
    device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff102030, 1.0f, 0);
    const TlVertex quad[4] = {{0, 0, 0.5f, 1, ~0u}, {32, 0, 0.5f, 1, ~0u}, {0, 32, 0.5f, 1, ~0u}, {32, 32, 0.5f, 1, ~0u}};
    device->SetFVF(kTlFvf);
    device->BeginScene();
    for (int i = 0; i < 16; ++i) device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(TlVertex));
    device->EndScene();
    ASSERT_EQ(event->Issue(D3DISSUE_END), D3D_OK);
    EXPECT_EQ(event->GetData(nullptr, 0, 0), S_FALSE); // recorded, not yet submitted
    HRESULT hr = S_FALSE;
    for (int i = 0; i < 1000000 && hr == S_FALSE; ++i) hr = event->GetData(nullptr, 0, D3DGETDATA_FLUSH);
    EXPECT_EQ(hr, S_OK);
    event->Release();
    device->Release();
}
