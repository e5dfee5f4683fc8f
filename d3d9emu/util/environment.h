// Facts about the process's surroundings that more than one layer needs.
#pragma once

namespace d3d9emu {

// No display to show windows on (neither DISPLAY nor WAYLAND_DISPLAY), or
// D3D9EMU_HEADLESS=1: windows exist but show nothing, and frames can only be captured.
bool runHeadless();

} // namespace d3d9emu
