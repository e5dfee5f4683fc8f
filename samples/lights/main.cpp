// The DirectX SDK's Tutorial 04 "Lights", headless: a cylinder of 50 segments drawn as a
// triangle strip, a yellow material, a white directional light whose direction rotates,
// and 0x00202020 ambient light. The rendering code is the tutorial's; only the window is
// replaced by a headless device, and timeGetTime() by a clock that advances per frame so
// that the picture is reproducible. Writes the last frame to lights.png.
#include "../common/headless_app.h"

#include <cmath>

struct CUSTOMVERTEX {
    D3DXVECTOR3 position; // The 3D position for the vertex.
    D3DXVECTOR3 normal;   // The surface normal for the vertex.
};
#define D3DFVF_CUSTOMVERTEX (D3DFVF_XYZ | D3DFVF_NORMAL)

static IDirect3DVertexBuffer9 *g_pVB = NULL;
static DWORD g_time = 0; // the sample's clock, in milliseconds

static HRESULT InitGeometry(IDirect3DDevice9 *device)
{
    if (FAILED(device->CreateVertexBuffer(50 * 2 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT,
                                          &g_pVB, NULL)))
        return E_FAIL;
    CUSTOMVERTEX *pVertices;
    if (FAILED(g_pVB->Lock(0, 0, (void **)&pVertices, 0))) return E_FAIL;
    for (DWORD i = 0; i < 50; i++) {
        FLOAT theta = (2 * D3DX_PI * i) / (50 - 1);
        pVertices[2 * i + 0].position = D3DXVECTOR3(sinf(theta), -1.0f, cosf(theta));
        pVertices[2 * i + 0].normal = D3DXVECTOR3(sinf(theta), 0.0f, cosf(theta));
        pVertices[2 * i + 1].position = D3DXVECTOR3(sinf(theta), 1.0f, cosf(theta));
        pVertices[2 * i + 1].normal = D3DXVECTOR3(sinf(theta), 0.0f, cosf(theta));
    }
    g_pVB->Unlock();
    return S_OK;
}

static void SetupMatrices(IDirect3DDevice9 *device)
{
    D3DXMATRIXA16 matWorld;
    D3DXMatrixIdentity(&matWorld);
    D3DXMatrixRotationX(&matWorld, g_time / 500.0f);
    device->SetTransform(D3DTS_WORLD, &matWorld);

    D3DXVECTOR3 vEyePt(0.0f, 3.0f, -5.0f);
    D3DXVECTOR3 vLookatPt(0.0f, 0.0f, 0.0f);
    D3DXVECTOR3 vUpVec(0.0f, 1.0f, 0.0f);
    D3DXMATRIXA16 matView;
    D3DXMatrixLookAtLH(&matView, &vEyePt, &vLookatPt, &vUpVec);
    device->SetTransform(D3DTS_VIEW, &matView);

    D3DXMATRIXA16 matProj;
    D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, 1.0f, 1.0f, 100.0f);
    device->SetTransform(D3DTS_PROJECTION, &matProj);
}

static void SetupLights(IDirect3DDevice9 *device)
{
    D3DMATERIAL9 mtrl;
    ZeroMemory(&mtrl, sizeof(D3DMATERIAL9));
    mtrl.Diffuse.r = mtrl.Ambient.r = 1.0f;
    mtrl.Diffuse.g = mtrl.Ambient.g = 1.0f;
    mtrl.Diffuse.b = mtrl.Ambient.b = 0.0f;
    mtrl.Diffuse.a = mtrl.Ambient.a = 1.0f;
    device->SetMaterial(&mtrl);

    D3DXVECTOR3 vecDir;
    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(D3DLIGHT9));
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = 1.0f;
    light.Diffuse.g = 1.0f;
    light.Diffuse.b = 1.0f;
    vecDir = D3DXVECTOR3(cosf(g_time / 350.0f), 1.0f, sinf(g_time / 350.0f));
    D3DXVec3Normalize((D3DXVECTOR3 *)&light.Direction, &vecDir);
    light.Range = 1000.0f;
    device->SetLight(0, &light);
    device->LightEnable(0, TRUE);
    device->SetRenderState(D3DRS_LIGHTING, TRUE);

    device->SetRenderState(D3DRS_AMBIENT, 0x00202020);
}

static void Render(IDirect3DDevice9 *device)
{
    device->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 255), 1.0f, 0);
    if (SUCCEEDED(device->BeginScene())) {
        SetupLights(device);
        SetupMatrices(device);
        device->SetStreamSource(0, g_pVB, 0, sizeof(CUSTOMVERTEX));
        device->SetFVF(D3DFVF_CUSTOMVERTEX);
        device->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2 * 50 - 2);
        device->EndScene();
    }
    device->Present(NULL, NULL, NULL, NULL);
}

static HRESULT Init(IDirect3DDevice9 *device)
{
    device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE); // as InitD3D in the tutorial
    device->SetRenderState(D3DRS_ZENABLE, TRUE);
    return InitGeometry(device);
}

static void Cleanup()
{
    if (g_pVB) g_pVB->Release();
    g_pVB = NULL;
}

int main(int argc, char **argv)
{
    const SampleHooks hooks = {"lights", Init, Render, Cleanup, &g_time, true};
    return runHeadlessSample(argc, argv, hooks);
}
