/* winmm's timer: timeGetTime (declared with the Win32 base types), and the timer-resolution
 * calls programs make around their loop, which change nothing here. */
#ifndef D3D9EMU_MMSYSTEM_H
#define D3D9EMU_MMSYSTEM_H

#include "d3d9emu/win32_types.h"

typedef UINT MMRESULT;
#define TIMERR_NOERROR 0
#define TIMERR_NOCANDO 97

inline MMRESULT WINAPI timeBeginPeriod(UINT period) { return period ? TIMERR_NOERROR : TIMERR_NOCANDO; }
inline MMRESULT WINAPI timeEndPeriod(UINT period) { return period ? TIMERR_NOERROR : TIMERR_NOCANDO; }

#endif /* D3D9EMU_MMSYSTEM_H */
