/* <D3D9.h>, as Windows programs sometimes spell it. */
#include "d3d9.h"
