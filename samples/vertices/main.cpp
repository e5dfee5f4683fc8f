// The DirectX SDK's Tutorial 02 "Vertices", headless: one pre-transformed (XYZRHW),
// vertex-coloured triangle on blue. Writes vertices.png.
#include "../common/headless_app.h"

struct CUSTOMVERTEX {
    FLOAT x, y, z, rhw; // The transformed position for the vertex
    DWORD color;        // The vertex color
};
#define D3DFVF_CUSTOMVERTEX (D3DFVF_XYZRHW | D3DFVF_DIFFUSE)

static IDirect3DVertexBuffer9 *g_pVB = NULL;

static HRESULT InitVB(IDirect3DDevice9 *device)
{
    CUSTOMVERTEX vertices[] = {
        {150.0f, 50.0f, 0.5f, 1.0f, 0xffff0000},
        {250.0f, 250.0f, 0.5f, 1.0f, 0xff00ff00},
        {50.0f, 250.0f, 0.5f, 1.0f, 0xff00ffff},
    };
    if (FAILED(device->CreateVertexBuffer(3 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, &g_pVB,
                                          NULL)))
        return E_FAIL;
    VOID *pVertices;
    if (FAILED(g_pVB->Lock(0, sizeof(vertices), (void **)&pVertices, 0))) return E_FAIL;
    memcpy(pVertices, vertices, sizeof(vertices));
    g_pVB->Unlock();
    return S_OK;
}

static void Render(IDirect3DDevice9 *device)
{
    device->Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 255), 1.0f, 0);
    if (SUCCEEDED(device->BeginScene())) {
        device->SetStreamSource(0, g_pVB, 0, sizeof(CUSTOMVERTEX));
        device->SetFVF(D3DFVF_CUSTOMVERTEX);
        device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
        device->EndScene();
    }
    device->Present(NULL, NULL, NULL, NULL);
}

static HRESULT Init(IDirect3DDevice9 *device)
{
    return InitVB(device);
}

static void Cleanup()
{
    if (g_pVB) g_pVB->Release();
    g_pVB = NULL;
}

int main(int argc, char **argv)
{
    const SampleHooks hooks = {"vertices", Init, Render, Cleanup, NULL, false};
    return runHeadlessSample(argc, argv, hooks);
}
