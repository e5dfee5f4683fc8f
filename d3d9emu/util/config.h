// The environment-variable configuration, read once when a device is created.
#pragma once

#include <string>

namespace d3d9emu {

struct Config {
    std::string backend = "cpu";  // D3D9EMU_BACKEND
    std::string captureDir;       // D3D9EMU_CAPTURE: write every presented frame there as PNG
    bool stats = false;           // D3D9EMU_STATS=1: print statistics at device release
    unsigned threads = 0;         // D3D9EMU_THREADS: rasteriser workers, 0 = one per core
    unsigned framesToRun = 0;     // D3D9EMU_FRAMES: close the device window after N presents
    bool headless = false;        // no display, or D3D9EMU_HEADLESS=1
    bool debug = false;           // D3D9EMU_DEBUG=1: report leaked objects at device release
    std::string lighting = "per-vertex"; // D3D9EMU_LIGHTING: per-vertex (D3D9) or per-pixel (an extension)
    std::string vkDevice;         // D3D9EMU_VK_DEVICE: index or part of the name of the Vulkan device
    std::string vkShaders = "specialized"; // D3D9EMU_VK_SHADERS: specialized or uber
    bool vkValidation = false;    // D3D9EMU_VK_VALIDATION=1: Khronos validation layer, any message aborts

    static Config fromEnvironment();
};

} // namespace d3d9emu
