#include "util/environment.h"

#include <cstdlib>
#include <cstring>

namespace d3d9emu {

bool runHeadless()
{
    const char *forced = std::getenv("D3D9EMU_HEADLESS");
    if (forced && *forced && std::strcmp(forced, "0") != 0) return true;
    const char *x11 = std::getenv("DISPLAY");
    const char *wayland = std::getenv("WAYLAND_DISPLAY");
    return !(x11 && *x11) && !(wayland && *wayland);
}

} // namespace d3d9emu
