// The frame clock behind timeGetTime's fixed-timestep mode (D3D9EMU_FIXED_TIMESTEP_MS).
#pragma once

namespace d3d9emu {

// Called once per presented frame.
void advanceFrameClock();

} // namespace d3d9emu
