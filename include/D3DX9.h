/* <D3DX9.h>, as Windows programs sometimes spell it. */
#include "d3dx9.h"
