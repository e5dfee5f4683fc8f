#include "ffp/fvf.h"

namespace d3d9emu {

bool parseFvf(DWORD fvf, FvfLayout &out)
{
    out = FvfLayout{};
    out.fvf = fvf;
    if (fvf & D3DFVF_RESERVED0) return false;

    uint32_t offset = 0;
    const DWORD position = fvf & D3DFVF_POSITION_MASK;
    switch (position) {
    case 0: break;
    case D3DFVF_XYZ: out.positionFloats = 3; break;
    case D3DFVF_XYZRHW: out.positionFloats = 4; out.transformed = true; break;
    case D3DFVF_XYZW: out.positionFloats = 4; break;
    case D3DFVF_XYZB1: case D3DFVF_XYZB2: case D3DFVF_XYZB3: case D3DFVF_XYZB4: case D3DFVF_XYZB5:
        out.positionFloats = 3;
        out.blendWeights = uint8_t((position - D3DFVF_XYZRHW) / 2); // XYZB1 = 6 ... XYZB5 = 14
        break;
    default: return false;
    }
    const DWORD lastBeta = fvf & (D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR);
    if (lastBeta == (D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR)) return false;
    if (lastBeta && out.blendWeights == 0) return false;
    out.hasPosition = position != 0;
    offset += 4u * (out.positionFloats + out.blendWeights);

    if (fvf & D3DFVF_NORMAL) {
        out.normal = int16_t(offset);
        offset += 12;
    }
    if (fvf & D3DFVF_PSIZE) { out.pointSize = int16_t(offset); offset += 4; }
    if (fvf & D3DFVF_DIFFUSE) { out.diffuse = int16_t(offset); offset += 4; }
    if (fvf & D3DFVF_SPECULAR) { out.specular = int16_t(offset); offset += 4; }

    const DWORD texCount = (fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT;
    if (texCount > 8) return false;
    out.texCoordCount = uint8_t(texCount);
    for (DWORD i = 0; i < texCount; ++i) {
        static const uint8_t kFloats[4] = {2, 3, 4, 1}; // D3DFVF_TEXTUREFORMAT2, 3, 4, 1
        const uint8_t floats = kFloats[(fvf >> (16 + 2 * i)) & 3];
        out.texCoord[i] = int16_t(offset);
        out.texCoordSize[i] = floats;
        offset += 4u * floats;
    }
    out.stride = offset;
    return true;
}

} // namespace d3d9emu
