/* windowsx.h: the macros that read mouse positions out of a message's lParam. */
#ifndef D3D9EMU_WINDOWSX_H
#define D3D9EMU_WINDOWSX_H

#include "windows.h"

/* Signed: a captured mouse left of or above the client area gives negative coordinates. */
#define GET_X_LPARAM(lp) ((int)(short)LOWORD(lp))
#define GET_Y_LPARAM(lp) ((int)(short)HIWORD(lp))

#endif /* D3D9EMU_WINDOWSX_H */
