/* winmm's timer: timeGetTime, declared with the Win32 base types. */
#ifndef D3D9EMU_MMSYSTEM_H
#define D3D9EMU_MMSYSTEM_H

#include "d3d9emu/win32_types.h"

#endif /* D3D9EMU_MMSYSTEM_H */
