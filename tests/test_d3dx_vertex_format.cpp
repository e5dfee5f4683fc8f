// D3DX's FVF and declaration helpers, both ways, as Windows answers them (recorded in Wine's
// d3dx9 tests): the element order and types of every position type, blend weights with
// either LASTBETA flag, colours, point size and texture coordinates of every size; and the
// codes and declarations that have no counterpart.
#include <d3dx9.h>

#include <gtest/gtest.h>

#include <vector>

namespace {

struct Case {
    DWORD fvf;
    std::vector<D3DVERTEXELEMENT9> elements; // without the end marker
};

D3DVERTEXELEMENT9 el(WORD offset, BYTE type, BYTE usage, BYTE index = 0)
{
    return D3DVERTEXELEMENT9{0, offset, type, D3DDECLMETHOD_DEFAULT, usage, index};
}

std::vector<D3DVERTEXELEMENT9> ended(std::vector<D3DVERTEXELEMENT9> e)
{
    e.push_back(D3DVERTEXELEMENT9 D3DDECL_END());
    return e;
}

const BYTE F1 = D3DDECLTYPE_FLOAT1, F2 = D3DDECLTYPE_FLOAT2, F3 = D3DDECLTYPE_FLOAT3, F4 = D3DDECLTYPE_FLOAT4,
           COL = D3DDECLTYPE_D3DCOLOR, UB4 = D3DDECLTYPE_UBYTE4;
const BYTE POS = D3DDECLUSAGE_POSITION, POST = D3DDECLUSAGE_POSITIONT, BW = D3DDECLUSAGE_BLENDWEIGHT,
           BI = D3DDECLUSAGE_BLENDINDICES, NRM = D3DDECLUSAGE_NORMAL, PSZ = D3DDECLUSAGE_PSIZE,
           CLR = D3DDECLUSAGE_COLOR, TEX = D3DDECLUSAGE_TEXCOORD;

const std::vector<Case> &cases()
{
    static const std::vector<Case> all = {
        {0, {}},
        {D3DFVF_XYZ, {el(0, F3, POS)}},
        {D3DFVF_XYZRHW, {el(0, F4, POST)}},
        {D3DFVF_XYZB1, {el(0, F3, POS), el(12, F1, BW)}},
        {D3DFVF_XYZB1 | D3DFVF_LASTBETA_UBYTE4, {el(0, F3, POS), el(12, UB4, BI)}},
        {D3DFVF_XYZB1 | D3DFVF_LASTBETA_D3DCOLOR, {el(0, F3, POS), el(12, COL, BI)}},
        {D3DFVF_XYZB2, {el(0, F3, POS), el(12, F2, BW)}},
        {D3DFVF_XYZB2 | D3DFVF_LASTBETA_UBYTE4, {el(0, F3, POS), el(12, F1, BW), el(16, UB4, BI)}},
        {D3DFVF_XYZB3 | D3DFVF_LASTBETA_D3DCOLOR, {el(0, F3, POS), el(12, F2, BW), el(20, COL, BI)}},
        {D3DFVF_XYZB4, {el(0, F3, POS), el(12, F4, BW)}},
        {D3DFVF_XYZB4 | D3DFVF_LASTBETA_UBYTE4, {el(0, F3, POS), el(12, F3, BW), el(24, UB4, BI)}},
        {D3DFVF_XYZB5 | D3DFVF_LASTBETA_UBYTE4, {el(0, F3, POS), el(12, F4, BW), el(28, UB4, BI)}},
        {D3DFVF_XYZB5 | D3DFVF_LASTBETA_D3DCOLOR, {el(0, F3, POS), el(12, F4, BW), el(28, COL, BI)}},
        {D3DFVF_NORMAL, {el(0, F3, NRM)}},
        {D3DFVF_NORMAL | D3DFVF_DIFFUSE, {el(0, F3, NRM), el(12, COL, CLR)}},
        {D3DFVF_PSIZE, {el(0, F1, PSZ)}},
        {D3DFVF_DIFFUSE, {el(0, COL, CLR)}},
        {D3DFVF_SPECULAR, {el(0, COL, CLR, 1)}},
        {D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE1(0), {el(0, F1, TEX)}},
        {D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE2(0), {el(0, F2, TEX)}},
        {D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0), {el(0, F3, TEX)}},
        {D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE4(0), {el(0, F4, TEX)}},
        {D3DFVF_TEX4 | D3DFVF_TEXCOORDSIZE1(0) | D3DFVF_TEXCOORDSIZE3(1) | D3DFVF_TEXCOORDSIZE2(2) |
             D3DFVF_TEXCOORDSIZE4(3),
         {el(0, F1, TEX, 0), el(4, F3, TEX, 1), el(16, F2, TEX, 2), el(24, F4, TEX, 3)}},
        {D3DFVF_XYZB4 | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE2(0) |
             D3DFVF_TEXCOORDSIZE3(1),
         {el(0, F3, POS), el(12, F4, BW), el(28, COL, CLR, 0), el(32, COL, CLR, 1), el(36, F2, TEX, 0),
          el(44, F3, TEX, 1)}},
        {D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_PSIZE | D3DFVF_SPECULAR | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE1(0) |
             D3DFVF_TEXCOORDSIZE4(1),
         {el(0, F3, POS), el(12, F3, NRM), el(24, F1, PSZ), el(28, COL, CLR, 1), el(32, F1, TEX, 0),
          el(36, F4, TEX, 1)}},
    };
    return all;
}

void expectElements(const D3DVERTEXELEMENT9 *got, const std::vector<D3DVERTEXELEMENT9> &want, DWORD fvf)
{
    for (size_t i = 0; i <= want.size(); ++i) {
        const D3DVERTEXELEMENT9 w = i < want.size() ? want[i] : D3DVERTEXELEMENT9 D3DDECL_END();
        EXPECT_EQ(got[i].Stream, w.Stream) << "fvf " << std::hex << fvf << " element " << i;
        EXPECT_EQ(got[i].Offset, w.Offset) << "fvf " << std::hex << fvf << " element " << i;
        EXPECT_EQ(got[i].Type, w.Type) << "fvf " << std::hex << fvf << " element " << i;
        EXPECT_EQ(got[i].Method, w.Method) << "fvf " << std::hex << fvf << " element " << i;
        EXPECT_EQ(got[i].Usage, w.Usage) << "fvf " << std::hex << fvf << " element " << i;
        EXPECT_EQ(got[i].UsageIndex, w.UsageIndex) << "fvf " << std::hex << fvf << " element " << i;
    }
}

} // namespace

TEST(D3DXVertexFormat, EveryFvfBecomesItsDeclarationAndBack)
{
    for (const Case &c : cases()) {
        D3DVERTEXELEMENT9 decl[MAX_FVF_DECL_SIZE];
        ASSERT_EQ(D3DXDeclaratorFromFVF(c.fvf, decl), D3D_OK) << std::hex << c.fvf;
        expectElements(decl, c.elements, c.fvf);
        const std::vector<D3DVERTEXELEMENT9> e = ended(c.elements);
        DWORD fvf = 0xdeadbeef;
        EXPECT_EQ(D3DXFVFFromDeclarator(e.data(), &fvf), D3D_OK) << std::hex << c.fvf;
        EXPECT_EQ(fvf, c.fvf);
        EXPECT_EQ(D3DXGetDeclVertexSize(e.data(), 0), D3DXGetFVFVertexSize(c.fvf)) << std::hex << c.fvf;
        EXPECT_EQ(D3DXGetDeclLength(e.data()), c.elements.size());
    }
}

TEST(D3DXVertexFormat, WhatHasNoCounterpartIsRefused)
{
    D3DVERTEXELEMENT9 decl[MAX_FVF_DECL_SIZE];
    // LASTBETA without blend matrices is ignored; UBYTE4 wins over D3DCOLOR.
    ASSERT_EQ(D3DXDeclaratorFromFVF(D3DFVF_XYZ | D3DFVF_LASTBETA_UBYTE4, decl), D3D_OK);
    expectElements(decl, {el(0, F3, POS)}, D3DFVF_XYZ);
    ASSERT_EQ(D3DXDeclaratorFromFVF(D3DFVF_XYZB5 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR, decl), D3D_OK);
    expectElements(decl, {el(0, F3, POS), el(12, F4, BW), el(28, UB4, BI)}, D3DFVF_XYZB5);
    EXPECT_EQ(D3DXDeclaratorFromFVF(D3DFVF_XYZW, decl), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXDeclaratorFromFVF(D3DFVF_XYZW | D3DFVF_NORMAL, decl), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXDeclaratorFromFVF(D3DFVF_XYZB5, decl), D3DERR_INVALIDCALL); // five floats of weights
    EXPECT_EQ(D3DXDeclaratorFromFVF(0xdeadbeef, decl), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXDeclaratorFromFVF(D3DFVF_XYZ, nullptr), D3DERR_INVALIDCALL);

    // Usage indices of position and normal are ignored.
    DWORD fvf = 0;
    std::vector<D3DVERTEXELEMENT9> d = ended({el(0, F3, POS, 1)});
    EXPECT_EQ(D3DXFVFFromDeclarator(d.data(), &fvf), D3D_OK);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZ));
    d = ended({el(0, F3, NRM, 1)});
    EXPECT_EQ(D3DXFVFFromDeclarator(d.data(), &fvf), D3D_OK);
    EXPECT_EQ(fvf, DWORD(D3DFVF_NORMAL));

    const std::vector<std::vector<D3DVERTEXELEMENT9>> refused = {
        {el(0, F4, POS)},                                             // XYZW
        {el(0, F4, POS), el(16, F3, NRM)},
        {el(0, F3, POS), el(12, F4, BW), el(28, F1, BI)},             // float blend indices
        {el(0, F3, POS), el(12, F3, NRM), el(24, F1, PSZ), el(28, COL, CLR, 1), el(32, F1, TEX, 0),
         el(44, F4, TEX, 1)},                                         // 8 bytes of padding
        {el(12, COL, CLR), el(0, F3, POS)},                           // not ordered by offset
        {el(0, F3, POS), el(12, COL, CLR), el(16, F3, NRM)},          // colour before normal
        {el(0, COL, CLR), el(4, F3, POS)},
        {el(0, F3, NRM), el(12, F3, POS)},
        {el(0, F1, TEX, 0), el(4, F3, TEX, 2), el(16, F2, TEX, 1), el(24, F4, TEX, 3)}, // sets out of order
        {el(0, F3, POS), el(12, COL, CLR), el(16, COL, CLR)},         // the same element twice
    };
    for (size_t i = 0; i < refused.size(); ++i) {
        const std::vector<D3DVERTEXELEMENT9> e = ended(refused[i]);
        fvf = 0xdeadbeef;
        EXPECT_EQ(D3DXFVFFromDeclarator(e.data(), &fvf), D3DERR_INVALIDCALL) << "declaration " << i;
        EXPECT_EQ(fvf, 0u) << "declaration " << i;
    }
    D3DVERTEXELEMENT9 second[] = {{1, 0, F3, D3DDECLMETHOD_DEFAULT, POS, 0}, D3DDECL_END()};
    EXPECT_EQ(D3DXFVFFromDeclarator(second, &fvf), D3DERR_INVALIDCALL); // a second stream
    EXPECT_EQ(D3DXFVFFromDeclarator(nullptr, &fvf), D3DERR_INVALIDCALL);
}

TEST(D3DXVertexFormat, VertexSizes)
{
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ), 12u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZB3), 24u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZB5), 32u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_NORMAL), 24u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_DIFFUSE), 16u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE1(0) | D3DFVF_TEXCOORDSIZE1(1)), 20u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX8), 76u); // eight sets of two floats
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE4(0) | D3DFVF_TEXCOORDSIZE4(1)), 44u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR), 24u);
    // A declaration's size per stream: where its last element ends, gaps included.
    const D3DVERTEXELEMENT9 decl[] = {{0, 0, F3, D3DDECLMETHOD_DEFAULT, POS, 0},
                                      {0, 44, F4, D3DDECLMETHOD_DEFAULT, TEX, 1},
                                      {1, 0, F2, D3DDECLMETHOD_DEFAULT, TEX, 0},
                                      D3DDECL_END()};
    EXPECT_EQ(D3DXGetDeclVertexSize(decl, 0), 60u);
    EXPECT_EQ(D3DXGetDeclVertexSize(decl, 1), 8u);
    EXPECT_EQ(D3DXGetDeclVertexSize(decl, 2), 0u);
    EXPECT_EQ(D3DXGetDeclLength(decl), 3u);
}
