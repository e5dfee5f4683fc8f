#include "util/config.h"
#include "util/environment.h"

#include <cstdlib>

namespace d3d9emu {

Config Config::fromEnvironment()
{
    Config config;
    if (const char *v = std::getenv("D3D9EMU_BACKEND"); v && *v) config.backend = v;
    if (const char *v = std::getenv("D3D9EMU_CAPTURE"); v && *v) config.captureDir = v;
    if (const char *v = std::getenv("D3D9EMU_STATS"); v && *v && *v != '0') config.stats = true;
    if (const char *v = std::getenv("D3D9EMU_THREADS"); v && *v) {
        long n = std::strtol(v, nullptr, 10);
        if (n > 0 && n <= 256) config.threads = unsigned(n);
    }
    if (const char *v = std::getenv("D3D9EMU_FRAMES"); v && *v) {
        long n = std::strtol(v, nullptr, 10);
        if (n > 0) config.framesToRun = unsigned(n);
    }
    if (const char *v = std::getenv("D3D9EMU_DEBUG"); v && *v && *v != '0') config.debug = true;
    if (const char *v = std::getenv("D3D9EMU_LIGHTING"); v && *v) config.lighting = v;
    if (const char *v = std::getenv("D3D9EMU_VK_DEVICE"); v && *v) config.vkDevice = v;
    if (const char *v = std::getenv("D3D9EMU_VK_SHADERS"); v && *v) config.vkShaders = v;
    if (const char *v = std::getenv("D3D9EMU_VK_VALIDATION"); v && *v && *v != '0') config.vkValidation = true;
    config.headless = runHeadless();
    return config;
}

} // namespace d3d9emu
