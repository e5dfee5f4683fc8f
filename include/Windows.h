/* <Windows.h>, as Windows programs often spell it. */
#include "windows.h"
