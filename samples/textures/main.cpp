// The DirectX SDK's Tutorial 05 "Textures", headless: the cylinder with banana.bmp
// modulated by its vertex colours. Unlike the tutorial it reads the file itself and
// creates the texture from memory with a full mip chain, and samples it with linear
// filters between mip levels. `--tci` selects the tutorial's other variant: coordinates
// generated from the camera-space position and projected through a texture transform.
// Writes the last frame to textures.png.
#include "../common/headless_app.h"

#include <cmath>
#include <fstream>
#include <iterator>

struct CUSTOMVERTEX {
    D3DXVECTOR3 position;
    D3DCOLOR color;
    FLOAT tu, tv;
};
#define D3DFVF_CUSTOMVERTEX (D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1)

static IDirect3DVertexBuffer9 *g_pVB = NULL;
static IDirect3DTexture9 *g_pTexture = NULL;
static DWORD g_time = 0;
static bool g_tci = false;
static std::string g_image = D3D9EMU_SAMPLE_IMAGE; // the build copies banana.bmp here

static HRESULT Init(IDirect3DDevice9 *device)
{
    device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    device->SetRenderState(D3DRS_LIGHTING, FALSE);
    device->SetRenderState(D3DRS_ZENABLE, TRUE);

    std::ifstream file(g_image.c_str(), std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (bytes.empty()) {
        std::fprintf(stderr, "textures: cannot read %s\n", g_image.c_str());
        return E_FAIL;
    }
    if (FAILED(D3DXCreateTextureFromFileInMemoryEx(device, &bytes[0], UINT(bytes.size()), D3DX_DEFAULT, D3DX_DEFAULT,
                                                   D3DX_DEFAULT, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_DEFAULT,
                                                   D3DX_DEFAULT, 0, NULL, NULL, &g_pTexture)))
        return E_FAIL;

    if (FAILED(device->CreateVertexBuffer(50 * 2 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT,
                                          &g_pVB, NULL)))
        return E_FAIL;
    CUSTOMVERTEX *v;
    if (FAILED(g_pVB->Lock(0, 0, (void **)&v, 0))) return E_FAIL;
    for (DWORD i = 0; i < 50; i++) {
        FLOAT theta = (2 * D3DX_PI * i) / (50 - 1);
        v[2 * i + 0].position = D3DXVECTOR3(sinf(theta), -1.0f, cosf(theta));
        v[2 * i + 0].color = 0xffffffff;
        v[2 * i + 0].tu = ((FLOAT)i) / (50 - 1);
        v[2 * i + 0].tv = 1.0f;
        v[2 * i + 1].position = D3DXVECTOR3(sinf(theta), 1.0f, cosf(theta));
        v[2 * i + 1].color = 0xff808080;
        v[2 * i + 1].tu = ((FLOAT)i) / (50 - 1);
        v[2 * i + 1].tv = 0.0f;
    }
    g_pVB->Unlock();
    return S_OK;
}

static void SetupMatrices(IDirect3DDevice9 *device)
{
    D3DXMATRIXA16 matWorld;
    D3DXMatrixRotationX(&matWorld, g_time / 1000.0f);
    device->SetTransform(D3DTS_WORLD, &matWorld);
    D3DXVECTOR3 vEyePt(0.0f, 3.0f, -5.0f), vLookatPt(0.0f, 0.0f, 0.0f), vUpVec(0.0f, 1.0f, 0.0f);
    D3DXMATRIXA16 matView;
    D3DXMatrixLookAtLH(&matView, &vEyePt, &vLookatPt, &vUpVec);
    device->SetTransform(D3DTS_VIEW, &matView);
    D3DXMATRIXA16 matProj;
    D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, 1.0f, 1.0f, 100.0f);
    device->SetTransform(D3DTS_PROJECTION, &matProj);
}

static void Render(IDirect3DDevice9 *device)
{
    device->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 255), 1.0f, 0);
    if (SUCCEEDED(device->BeginScene())) {
        SetupMatrices(device);
        device->SetTexture(0, g_pTexture);
        device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        device->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        device->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_DISABLE);
        device->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
        device->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        device->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR);
        if (g_tci) {
            D3DXMATRIXA16 mProj, mTrans, mScale;
            device->GetTransform(D3DTS_PROJECTION, &mProj);
            D3DXMatrixTranslation(&mTrans, 0.5f, 0.5f, 0.0f);
            D3DXMatrixScaling(&mScale, 0.5f, -0.5f, 1.0f);
            D3DXMATRIXA16 mTextureTransform = mProj * mScale * mTrans;
            device->SetTransform(D3DTS_TEXTURE0, &mTextureTransform);
            device->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
            device->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
        }
        device->SetStreamSource(0, g_pVB, 0, sizeof(CUSTOMVERTEX));
        device->SetFVF(D3DFVF_CUSTOMVERTEX);
        device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2 * 50 - 2);
        device->EndScene();
    }
    device->Present(NULL, NULL, NULL, NULL);
}

static void Cleanup()
{
    if (g_pTexture) g_pTexture->Release();
    if (g_pVB) g_pVB->Release();
    g_pTexture = NULL;
    g_pVB = NULL;
}

int main(int argc, char **argv)
{
    // Our own options first; the rest are the headless samples' common ones.
    std::vector<char *> rest(argv, argv + argc);
    for (size_t i = 1; i < rest.size();) {
        if (!std::strcmp(rest[i], "--tci")) {
            g_tci = true;
            rest.erase(rest.begin() + long(i));
        } else if (!std::strcmp(rest[i], "--image") && i + 1 < rest.size()) {
            g_image = rest[i + 1];
            rest.erase(rest.begin() + long(i), rest.begin() + long(i) + 2);
        } else {
            ++i;
        }
    }
    const SampleHooks hooks = {g_tci ? "textures_tci" : "textures", Init, Render, Cleanup, &g_time, true};
    return runHeadlessSample(int(rest.size()), rest.data(), hooks);
}
