// FVF decoding: element offsets and strides for every position type and element.
#include "ffp/fvf.h"

#include <gtest/gtest.h>

using d3d9emu::FvfLayout;
using d3d9emu::parseFvf;

TEST(Fvf, PositionTypes)
{
    FvfLayout l;
    ASSERT_TRUE(parseFvf(D3DFVF_XYZ, l));
    EXPECT_EQ(l.stride, 12u);
    ASSERT_TRUE(parseFvf(D3DFVF_XYZRHW, l));
    EXPECT_EQ(l.stride, 16u);
    EXPECT_TRUE(l.transformed);
    ASSERT_TRUE(parseFvf(D3DFVF_XYZW, l));
    EXPECT_EQ(l.stride, 16u);
    EXPECT_FALSE(l.transformed);
    const DWORD blends[] = {D3DFVF_XYZB1, D3DFVF_XYZB2, D3DFVF_XYZB3, D3DFVF_XYZB4, D3DFVF_XYZB5};
    for (int n = 1; n <= 5; ++n) {
        ASSERT_TRUE(parseFvf(blends[n - 1], l));
        EXPECT_EQ(l.blendWeights, n);
        EXPECT_EQ(l.stride, 12u + 4u * n);
    }
    ASSERT_TRUE(parseFvf(D3DFVF_XYZB5 | D3DFVF_LASTBETA_UBYTE4, l));
    EXPECT_EQ(l.stride, 32u); // the last beta is a DWORD: same size
}

TEST(Fvf, ElementOrderAndOffsets)
{
    FvfLayout l;
    ASSERT_TRUE(parseFvf(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_PSIZE | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX2, l));
    EXPECT_EQ(l.normal, 12);
    EXPECT_EQ(l.pointSize, 24);
    EXPECT_EQ(l.diffuse, 28);
    EXPECT_EQ(l.specular, 32);
    EXPECT_EQ(l.texCoord[0], 36);
    EXPECT_EQ(l.texCoord[1], 44);
    EXPECT_EQ(l.stride, 52u);
}

TEST(Fvf, TexCoordSizes)
{
    FvfLayout l;
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_TEX4 | D3DFVF_TEXCOORDSIZE1(0) | D3DFVF_TEXCOORDSIZE2(1) |
                      D3DFVF_TEXCOORDSIZE3(2) | D3DFVF_TEXCOORDSIZE4(3);
    ASSERT_TRUE(parseFvf(fvf, l));
    EXPECT_EQ(l.texCoordSize[0], 1);
    EXPECT_EQ(l.texCoordSize[1], 2);
    EXPECT_EQ(l.texCoordSize[2], 3);
    EXPECT_EQ(l.texCoordSize[3], 4);
    EXPECT_EQ(l.stride, 12u + 4u * (1 + 2 + 3 + 4));
    ASSERT_TRUE(parseFvf(D3DFVF_XYZ | D3DFVF_TEX8, l));
    EXPECT_EQ(l.stride, 12u + 8u * 8);
}

TEST(Fvf, TheTutorialLayouts)
{
    FvfLayout l;
    ASSERT_TRUE(parseFvf(D3DFVF_XYZRHW | D3DFVF_DIFFUSE, l));
    EXPECT_EQ(l.stride, 20u);
    ASSERT_TRUE(parseFvf(D3DFVF_XYZ | D3DFVF_DIFFUSE, l));
    EXPECT_EQ(l.stride, 16u);
    ASSERT_TRUE(parseFvf(D3DFVF_XYZ | D3DFVF_NORMAL, l));
    EXPECT_EQ(l.stride, 24u);
}

TEST(Fvf, InvalidCodesAreRejected)
{
    FvfLayout l;
    EXPECT_FALSE(parseFvf(D3DFVF_RESERVED0 | D3DFVF_XYZ, l));
    EXPECT_FALSE(parseFvf(0x4004, l));                              // XYZW bit with XYZRHW
    EXPECT_FALSE(parseFvf(D3DFVF_XYZ | 0x0900, l));                 // nine texture coordinate sets
    EXPECT_FALSE(parseFvf(D3DFVF_XYZ | D3DFVF_LASTBETA_UBYTE4, l)); // a last beta without betas
}
