// User clip planes: SetClipPlane in world space for fixed function, D3DRS_CLIPPLANEENABLE,
// triangles, lines and points cut by them (on each backend: the Vulkan run of these tests
// holds its clip distances and per-pixel tests to the same pixels), and what does not clip.
#include "support/test_device.h"

#include <vector>

namespace {

struct Vertex { // D3DFVF_XYZ | D3DFVF_DIFFUSE
    float x, y, z;
    DWORD color;
};
const DWORD kFvf = D3DFVF_XYZ | D3DFVF_DIFFUSE;

D3DMATRIX translation(float x, float y)
{
    D3DMATRIX m = {};
    m._11 = m._22 = m._33 = m._44 = 1.0f;
    m._41 = x;
    m._42 = y;
    return m;
}

class ClipScene {
public:
    ClipScene() : dev(32, 32)
    {
        if (!dev) return;
        dev->SetRenderState(D3DRS_LIGHTING, FALSE);
        dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        dev->SetFVF(kFvf);
    }
    // A quad over the whole target, or `e` of it (clip space is world space: identity matrices).
    std::vector<uint32_t> quad(D3DFILLMODE fill = D3DFILL_SOLID, float e = 1.0f)
    {
        const Vertex v[4] = {{-e, e, 0.5f, 0xffffffff}, {e, e, 0.5f, 0xffffffff}, {-e, -e, 0.5f, 0xffffffff},
                             {e, -e, 0.5f, 0xffffffff}};
        dev->SetRenderState(D3DRS_FILLMODE, fill);
        return draw(D3DPT_TRIANGLESTRIP, 2, v);
    }
    std::vector<uint32_t> draw(D3DPRIMITIVETYPE type, UINT count, const Vertex *v)
    {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
        dev->BeginScene();
        EXPECT_EQ(dev->DrawPrimitiveUP(type, count, v, sizeof(Vertex)), D3D_OK);
        dev->EndScene();
        return dev.readBack();
    }
    void plane(DWORD index, float a, float b, float c, float d)
    {
        const float p[4] = {a, b, c, d};
        EXPECT_EQ(dev->SetClipPlane(index, p), D3D_OK);
    }
    TestDevice dev;
};

bool drawn(const std::vector<uint32_t> &px, int x, int y) { return (px[size_t(y) * 32 + x] & 0xffffff) != 0; }

// The columns drawn in row y.
std::string row(const std::vector<uint32_t> &px, int y)
{
    std::string s;
    for (int x = 0; x < 32; ++x) s += drawn(px, x, y) ? '#' : '.';
    return s;
}

} // namespace

TEST(ClipPlanes, CapsAndStorage)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    D3DCAPS9 caps;
    dev->GetDeviceCaps(&caps);
    EXPECT_EQ(caps.MaxUserClipPlanes, 6u);
    const float p[4] = {1, 2, 3, 4};
    EXPECT_EQ(dev->SetClipPlane(5, p), D3D_OK);
    EXPECT_EQ(dev->SetClipPlane(6, p), D3DERR_INVALIDCALL);
    float got[4] = {};
    EXPECT_EQ(dev->GetClipPlane(5, got), D3D_OK);
    EXPECT_EQ(got[3], 4.0f);
    EXPECT_EQ(dev->GetClipPlane(6, got), D3DERR_INVALIDCALL);
}

TEST(ClipPlanes, TrianglesAreCutWhereThePlaneCrossesThem)
{
    ClipScene s;
    ASSERT_TRUE(s.dev);
    s.plane(0, 1, 0, 0, 0); // keep x >= 0
    EXPECT_EQ(row(s.quad(), 16), std::string(32, '#')) << "not enabled: nothing clipped";
    s.dev->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE1); // another plane, all zero: keeps all
    EXPECT_EQ(row(s.quad(), 16), std::string(32, '#'));
    s.dev->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    EXPECT_EQ(row(s.quad(), 16), std::string(16, '.') + std::string(16, '#'));
    // Two planes, x >= 0 and y >= 0.5: the right half of the top quarter.
    s.plane(1, 0, 1, 0, -0.5f);
    s.dev->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0 | D3DCLIPPLANE1);
    const std::vector<uint32_t> quarter = s.quad();
    EXPECT_EQ(row(quarter, 4), std::string(16, '.') + std::string(16, '#'));
    EXPECT_EQ(row(quarter, 12), std::string(32, '.'));
    // D3DRS_CLIPPING FALSE: nothing is clipped.
    s.dev->SetRenderState(D3DRS_CLIPPING, FALSE);
    EXPECT_EQ(row(s.quad(), 12), std::string(32, '#'));
}

// Fixed function's planes are in world space: they move with the view, not with the world.
TEST(ClipPlanes, PlanesAreInWorldSpace)
{
    ClipScene s;
    ASSERT_TRUE(s.dev);
    s.plane(0, 1, 0, 0, 0);
    s.dev->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    // The quad moved right by half the target: still cut at world x = 0, the target's middle.
    const D3DMATRIX world = translation(0.5f, 0.0f);
    s.dev->SetTransform(D3DTS_WORLD, &world);
    EXPECT_EQ(row(s.quad(), 16), std::string(16, '.') + std::string(16, '#'));
    // The camera moved: world x = 0 is now a quarter from the left (x = -0.5 on screen),
    // and the quad (world -0.5 to 1.5) is on screen from -1.
    const D3DMATRIX view = translation(-0.5f, 0.0f);
    s.dev->SetTransform(D3DTS_VIEW, &view);
    EXPECT_EQ(row(s.quad(), 16), std::string(8, '.') + std::string(24, '#'));
}

TEST(ClipPlanes, LinesAndPointsAreClippedToo)
{
    ClipScene s;
    ASSERT_TRUE(s.dev);
    s.plane(0, 1, 0, 0, 0);
    s.dev->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    // A line across row 16 (screen y 16.48), cut at the middle (the pixel there may go
    // either way).
    const Vertex line[2] = {{-0.97f, -0.03f, 0.5f, 0xffffffff}, {0.97f, -0.03f, 0.5f, 0xffffffff}};
    const std::string l = row(s.draw(D3DPT_LINELIST, 1, line), 16);
    EXPECT_EQ(l.substr(0, 15), std::string(15, '.')) << l;
    EXPECT_EQ(l.substr(17), std::string(15, '#')) << l;
    const Vertex points[2] = {{-0.5f, -0.03f, 0.5f, 0xffffffff}, {0.5f, -0.03f, 0.5f, 0xffffffff}};
    const std::vector<uint32_t> p = s.draw(D3DPT_POINTLIST, 2, points);
    EXPECT_FALSE(drawn(p, 8, 16));
    EXPECT_TRUE(drawn(p, 24, 16));
    // Wireframe and point fill of a quad with its edges in columns and rows 2 and 30: the
    // outline's and corners' parts inside.
    const std::vector<uint32_t> wire = s.quad(D3DFILL_WIREFRAME, 0.9f);
    EXPECT_TRUE(drawn(wire, 30, 16)); // the right edge
    EXPECT_FALSE(drawn(wire, 2, 16)); // the left edge
    EXPECT_TRUE(drawn(wire, 20, 2));  // the top edge, right of the plane
    EXPECT_FALSE(drawn(wire, 10, 2));
    const std::vector<uint32_t> corners = s.quad(D3DFILL_POINT, 0.9f);
    EXPECT_TRUE(drawn(corners, 30, 2));
    EXPECT_FALSE(drawn(corners, 2, 2));
}

TEST(ClipPlanes, PretransformedVerticesAreNotClipped)
{
    ClipScene s;
    ASSERT_TRUE(s.dev);
    s.plane(0, 1, 0, 0, 0);
    s.dev->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    TlVertex quad[4] = {{0, 0, 0.5f, 1, ~0u}, {32, 0, 0.5f, 1, ~0u}, {0, 32, 0.5f, 1, ~0u}, {32, 32, 0.5f, 1, ~0u}};
    s.dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0);
    s.dev->BeginScene();
    s.dev.drawTl(D3DPT_TRIANGLESTRIP, 2, quad);
    s.dev->EndScene();
    EXPECT_EQ(row(s.dev.readBack(), 16), std::string(32, '#'));
}
