// The DirectX SDK's Tutorial 03 "Matrices", headless: an XYZ|DIFFUSE triangle spinning
// about the y axis with lighting off, through world, view and projection matrices.
// timeGetTime() is replaced by a clock that advances per frame. Writes matrices.png.
#include "../common/headless_app.h"

struct CUSTOMVERTEX {
    FLOAT x, y, z; // The untransformed, 3D position for the vertex
    DWORD color;   // The vertex color
};
#define D3DFVF_CUSTOMVERTEX (D3DFVF_XYZ | D3DFVF_DIFFUSE)

static IDirect3DVertexBuffer9 *g_pVB = NULL;
static DWORD g_time = 0;

static HRESULT InitGeometry(IDirect3DDevice9 *device)
{
    CUSTOMVERTEX g_Vertices[] = {
        {-1.0f, -1.0f, 0.0f, 0xffff0000},
        {1.0f, -1.0f, 0.0f, 0xff0000ff},
        {0.0f, 1.0f, 0.0f, 0xffffffff},
    };
    if (FAILED(device->CreateVertexBuffer(3 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, &g_pVB,
                                          NULL)))
        return E_FAIL;
    VOID *pVertices;
    if (FAILED(g_pVB->Lock(0, sizeof(g_Vertices), (void **)&pVertices, 0))) return E_FAIL;
    memcpy(pVertices, g_Vertices, sizeof(g_Vertices));
    g_pVB->Unlock();
    return S_OK;
}

static void SetupMatrices(IDirect3DDevice9 *device)
{
    D3DXMATRIXA16 matWorld;
    UINT iTime = g_time % 1000;
    FLOAT fAngle = iTime * (2.0f * D3DX_PI) / 1000.0f;
    D3DXMatrixRotationY(&matWorld, fAngle);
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

static void Render(IDirect3DDevice9 *device)
{
    device->Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 0), 1.0f, 0);
    if (SUCCEEDED(device->BeginScene())) {
        SetupMatrices(device);
        device->SetStreamSource(0, g_pVB, 0, sizeof(CUSTOMVERTEX));
        device->SetFVF(D3DFVF_CUSTOMVERTEX);
        device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
        device->EndScene();
    }
    device->Present(NULL, NULL, NULL, NULL);
}

static HRESULT Init(IDirect3DDevice9 *device)
{
    device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE); // as InitD3D in the tutorial
    device->SetRenderState(D3DRS_LIGHTING, FALSE);
    return InitGeometry(device);
}

static void Cleanup()
{
    if (g_pVB) g_pVB->Release();
    g_pVB = NULL;
}

int main(int argc, char **argv)
{
    const SampleHooks hooks = {"matrices", Init, Render, Cleanup, &g_time, false};
    return runHeadlessSample(argc, argv, hooks);
}
