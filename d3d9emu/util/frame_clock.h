// The frame clock behind the Win32 clocks' fixed-timestep mode (D3D9EMU_FIXED_TIMESTEP_MS):
// timeGetTime, GetTickCount(64), QueryPerformanceCounter and the system time.
#pragma once

#include <cstdint>

namespace d3d9emu {

// Called once per presented frame.
void advanceFrameClock();
// Frames presented so far, by every device of the process.
uint64_t presentedFrames();
// D3D9EMU_FIXED_TIMESTEP_MS, or -1 when the clocks run in real time.
long fixedTimestepMs();

} // namespace d3d9emu
