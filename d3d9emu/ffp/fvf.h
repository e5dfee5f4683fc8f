// FvfLayout: where each element of a flexible-vertex-format vertex lives, and its stride.
#pragma once

#include <d3d9.h>

#include <cstdint>

namespace d3d9emu {

struct FvfLayout {
    DWORD fvf = 0;
    uint32_t stride = 0;
    bool hasPosition = false;
    bool transformed = false;    // D3DFVF_XYZRHW: screen-space x, y, z and 1/w
    uint8_t positionFloats = 0;  // 3 for XYZ and XYZBn, 4 for XYZW and XYZRHW
    uint8_t blendWeights = 0;    // floats after the position (XYZB1..5), the last may be a DWORD
    int16_t normal = -1;         // byte offsets, -1 where absent
    int16_t pointSize = -1;
    int16_t diffuse = -1;
    int16_t specular = -1;
    uint8_t texCoordCount = 0;
    int16_t texCoord[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    uint8_t texCoordSize[8] = {};  // floats per set, from D3DFVF_TEXCOORDSIZEn
};

// Decodes an FVF code. Returns false for codes D3D9 rejects: an undefined position type,
// more than 8 texture coordinate sets, a reserved bit, a LASTBETA flag without blend weights.
bool parseFvf(DWORD fvf, FvfLayout &out);

} // namespace d3d9emu
