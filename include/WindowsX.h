/* <WindowsX.h>, as Windows programs sometimes spell it. */
#include "windowsx.h"
