// State blocks: recording exactly the states set, leaving the device as it was until Apply;
// the predefined types' sets; Capture; the objects a block keeps; and applying an unchanged
// block reducing nothing.
#include "support/test_device.h"

namespace {

DWORD renderState(IDirect3DDevice9 *d, D3DRENDERSTATETYPE state)
{
    DWORD v = 0xdeadbeef;
    d->GetRenderState(state, &v);
    return v;
}

DWORD stageState(IDirect3DDevice9 *d, DWORD stage, D3DTEXTURESTAGESTATETYPE type)
{
    DWORD v = 0xdeadbeef;
    d->GetTextureStageState(stage, type, &v);
    return v;
}

D3DMATRIX translation(float x)
{
    D3DMATRIX m = {};
    m._11 = m._22 = m._33 = m._44 = 1.0f;
    m._41 = x;
    return m;
}

float worldX(IDirect3DDevice9 *d, D3DTRANSFORMSTATETYPE type = D3DTS_WORLD)
{
    D3DMATRIX m = {};
    d->GetTransform(type, &m);
    return m._41;
}

ULONG refs(IUnknown *o)
{
    o->AddRef();
    return o->Release();
}

D3DLIGHT9 pointLight(float range)
{
    D3DLIGHT9 l = {};
    l.Type = D3DLIGHT_POINT;
    l.Diffuse = {1, 1, 1, 1};
    l.Range = range;
    l.Attenuation0 = 1.0f;
    return l;
}

} // namespace

TEST(StateBlock, RecordingHoldsWhatIsSetAndLeavesTheDeviceAlone)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    IDirect3DTexture9 *texture = nullptr;
    ASSERT_EQ(dev->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture, nullptr), D3D_OK);
    ASSERT_EQ(dev->BeginStateBlock(), D3D_OK);
    EXPECT_EQ(dev->BeginStateBlock(), D3DERR_INVALIDCALL);
    IDirect3DStateBlock9 *other = nullptr;
    EXPECT_EQ(dev->CreateStateBlock(D3DSBT_ALL, &other), D3DERR_INVALIDCALL);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    const D3DMATRIX world = translation(5.0f);
    dev->SetTransform(D3DTS_WORLD, &world);
    dev->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_ADD);
    dev->SetTexture(0, texture);
    const D3DLIGHT9 light = pointLight(7.0f);
    dev->SetLight(3, &light);
    dev->LightEnable(3, TRUE);
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    // MultiplyTransform is never recorded: it changes the device (as Windows does).
    const D3DMATRIX view = translation(2.0f);
    dev->MultiplyTransform(D3DTS_VIEW, &view);
    // The device still has what it had.
    EXPECT_EQ(renderState(dev.device, D3DRS_LIGHTING), DWORD(TRUE));
    EXPECT_EQ(worldX(dev.device), 0.0f);
    EXPECT_EQ(stageState(dev.device, 1, D3DTSS_COLOROP), DWORD(D3DTOP_DISABLE));
    IDirect3DBaseTexture9 *bound = nullptr;
    dev->GetTexture(0, &bound);
    EXPECT_EQ(bound, nullptr);
    D3DLIGHT9 got;
    EXPECT_EQ(dev->GetLight(3, &got), D3DERR_INVALIDCALL);
    DWORD fvf = 1;
    dev->GetFVF(&fvf);
    EXPECT_EQ(fvf, 0u);
    EXPECT_EQ(worldX(dev.device, D3DTS_VIEW), 2.0f);

    IDirect3DStateBlock9 *block = nullptr;
    ASSERT_EQ(dev->EndStateBlock(&block), D3D_OK);
    ASSERT_TRUE(block);
    EXPECT_EQ(dev->EndStateBlock(&other), D3DERR_INVALIDCALL);
    // The block keeps the texture: released by the program, it lives on in the block.
    const ULONG textureRefs = refs(texture);
    EXPECT_EQ(texture->Release(), textureRefs - 1);

    dev->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE); // not in the block: stays
    const D3DMATRIX reset = translation(0.0f);
    dev->SetTransform(D3DTS_VIEW, &reset);
    ASSERT_EQ(block->Apply(), D3D_OK);
    EXPECT_EQ(renderState(dev.device, D3DRS_LIGHTING), DWORD(FALSE));
    EXPECT_EQ(renderState(dev.device, D3DRS_ZENABLE), DWORD(D3DZB_FALSE));
    EXPECT_EQ(worldX(dev.device), 5.0f);
    EXPECT_EQ(worldX(dev.device, D3DTS_VIEW), 0.0f);
    EXPECT_EQ(stageState(dev.device, 1, D3DTSS_COLOROP), DWORD(D3DTOP_ADD));
    dev->GetTexture(0, &bound);
    EXPECT_TRUE(bound);
    if (bound) bound->Release();
    ASSERT_EQ(dev->GetLight(3, &got), D3D_OK);
    EXPECT_EQ(got.Range, 7.0f);
    BOOL enabled = FALSE;
    dev->GetLightEnable(3, &enabled);
    EXPECT_TRUE(enabled);
    dev->GetFVF(&fvf);
    EXPECT_EQ(fvf, DWORD(D3DFVF_XYZ | D3DFVF_DIFFUSE));

    // Capture takes the device's values of the held states only.
    dev->SetRenderState(D3DRS_LIGHTING, TRUE);
    dev->SetRenderState(D3DRS_AMBIENT, 0xff102030);
    ASSERT_EQ(block->Capture(), D3D_OK);
    dev->SetRenderState(D3DRS_LIGHTING, FALSE);
    dev->SetRenderState(D3DRS_AMBIENT, 0);
    block->Apply();
    EXPECT_EQ(renderState(dev.device, D3DRS_LIGHTING), DWORD(TRUE));
    EXPECT_EQ(renderState(dev.device, D3DRS_AMBIENT), 0u);
    dev->SetTexture(0, nullptr);
    EXPECT_EQ(block->Release(), 0u); // the texture goes with it
}

TEST(StateBlock, PredefinedTypesHoldTheirStates)
{
    TestDevice dev;
    ASSERT_TRUE(dev);
    const D3DLIGHT9 light = pointLight(3.0f);
    dev->SetLight(0, &light);
    IDirect3DStateBlock9 *all = nullptr, *pixel = nullptr, *vertex = nullptr;
    EXPECT_EQ(dev->CreateStateBlock(D3DSTATEBLOCKTYPE(0), &all), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateStateBlock(D3DSTATEBLOCKTYPE(4), &all), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev->CreateStateBlock(D3DSBT_ALL, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev->CreateStateBlock(D3DSBT_ALL, &all), D3D_OK);
    ASSERT_EQ(dev->CreateStateBlock(D3DSBT_PIXELSTATE, &pixel), D3D_OK);
    ASSERT_EQ(dev->CreateStateBlock(D3DSBT_VERTEXSTATE, &vertex), D3D_OK);

    auto changeEverything = [&] {
        dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE); // pixel
        dev->SetRenderState(D3DRS_LIGHTING, FALSE);        // vertex
        dev->SetRenderState(D3DRS_FOGSTART, 0x3f000000);   // both
        dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_ADD);        // pixel
        dev->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 1);           // both
        dev->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);      // pixel
        const D3DMATRIX world = translation(4.0f);
        dev->SetTransform(D3DTS_WORLD, &world); // only ALL
        D3DMATERIAL9 material = {};
        material.Power = 9.0f;
        dev->SetMaterial(&material); // only ALL
        const D3DLIGHT9 other = pointLight(11.0f);
        dev->SetLight(0, &other); // vertex
        dev->SetFVF(D3DFVF_XYZRHW);   // vertex
    };
    auto check = [&](bool pixelStates, bool vertexStates, bool allStates) {
        EXPECT_EQ(renderState(dev.device, D3DRS_ALPHABLENDENABLE), DWORD(!pixelStates));
        EXPECT_EQ(renderState(dev.device, D3DRS_LIGHTING), DWORD(vertexStates));
        EXPECT_EQ(renderState(dev.device, D3DRS_FOGSTART), pixelStates || vertexStates ? 0u : 0x3f000000u);
        EXPECT_EQ(stageState(dev.device, 0, D3DTSS_COLOROP), DWORD(pixelStates ? D3DTOP_MODULATE : D3DTOP_ADD));
        EXPECT_EQ(stageState(dev.device, 0, D3DTSS_TEXCOORDINDEX), pixelStates || vertexStates ? 0u : 1u);
        DWORD filter = 0;
        dev->GetSamplerState(0, D3DSAMP_MAGFILTER, &filter);
        EXPECT_EQ(filter, DWORD(pixelStates ? D3DTEXF_POINT : D3DTEXF_LINEAR));
        EXPECT_EQ(worldX(dev.device), allStates ? 0.0f : 4.0f);
        D3DMATERIAL9 material;
        dev->GetMaterial(&material);
        EXPECT_EQ(material.Power, allStates ? 0.0f : 9.0f);
        D3DLIGHT9 l;
        dev->GetLight(0, &l);
        EXPECT_EQ(l.Range, vertexStates ? 3.0f : 11.0f);
        DWORD fvf = 0;
        dev->GetFVF(&fvf);
        EXPECT_EQ(fvf, vertexStates ? 0u : DWORD(D3DFVF_XYZRHW));
    };
    {
        SCOPED_TRACE("PIXELSTATE");
        changeEverything();
        pixel->Apply();
        check(true, false, false);
        all->Apply();
    }
    {
        SCOPED_TRACE("VERTEXSTATE");
        changeEverything();
        vertex->Apply();
        check(false, true, false);
        all->Apply();
    }
    {
        SCOPED_TRACE("ALL");
        changeEverything();
        all->Apply();
        check(true, true, true);
    }
    all->Release();
    pixel->Release();
    vertex->Release();
}

// D3DX and engines save states in a block and apply it again each frame: an unchanged
// block re-runs no reduction, a changed state in it does.
TEST(StateBlock, ApplyingUnchangedStatesReducesNothing)
{
    ScopedEnv env("D3D9EMU_STATS", "1");
    testing::internal::CaptureStderr();
    {
        TestDevice dev(8, 8);
        ASSERT_TRUE(dev);
        dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        TlVertex t[3] = {{0, 0, 0.5f, 1, ~0u}, {8, 0, 0.5f, 1, ~0u}, {0, 8, 0.5f, 1, ~0u}};
        dev->SetFVF(kTlFvf);
        IDirect3DStateBlock9 *block = nullptr;
        ASSERT_EQ(dev->CreateStateBlock(D3DSBT_ALL, &block), D3D_OK);
        dev->BeginScene();
        dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, sizeof(TlVertex));
        block->Apply();
        dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, sizeof(TlVertex));
        dev->SetRenderState(D3DRS_TEXTUREFACTOR, 0xff00ff00);
        block->Apply(); // TEXTUREFACTOR back to its default: a new reduction
        dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, t, sizeof(TlVertex));
        dev->EndScene();
        block->Release();
    }
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("ffp-reductions=2 ffp-reuses=1"), std::string::npos) << err;
}

// A block applied draws what the states set by hand draw, on every backend.
TEST(StateBlock, AppliedBlockDrawsAsTheStatesSetByHand)
{
    TestDevice dev(16, 16);
    ASSERT_TRUE(dev);
    TlVertex quad[4] = {{0, 0, 0.5f, 1, 0xff2040ff}, {16, 0, 0.5f, 1, 0xff2040ff}, {0, 16, 0.5f, 1, 0xff2040ff},
                        {16, 16, 0.5f, 1, 0xff2040ff}};
    auto draw = [&] {
        dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff808080, 1.0f, 0);
        dev->BeginScene();
        dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(TlVertex));
        dev->EndScene();
        return dev.readBack()[8 * 16 + 8];
    };
    dev->SetFVF(kTlFvf);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    IDirect3DStateBlock9 *defaults = nullptr;
    ASSERT_EQ(dev->CreateStateBlock(D3DSBT_ALL, &defaults), D3D_OK);
    dev->BeginStateBlock();
    dev->SetRenderState(D3DRS_TEXTUREFACTOR, 0xff00ff00);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_ADD);
    dev->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
    dev->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_TFACTOR);
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
    dev->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
    IDirect3DStateBlock9 *additive = nullptr;
    ASSERT_EQ(dev->EndStateBlock(&additive), D3D_OK);
    const uint32_t plain = draw();
    EXPECT_TRUE(nearColor(plain, 0x2040ff, 1));
    additive->Apply();
    const uint32_t applied = draw();
    EXPECT_TRUE(nearColor(applied, 0xa0ffff, 1)); // (0x20, 0x40+0xff, 0xff) + 0x80 grey, saturated
    defaults->Apply();
    EXPECT_EQ(draw(), plain);
    additive->Release();
    defaults->Release();
}
