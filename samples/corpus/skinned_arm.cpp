// skinned_arm: the textbook two-bone skinning demo in fixed function: a lit tube whose
// vertices carry one blend weight (D3DFVF_XYZB1), the upper arm in D3DTS_WORLDMATRIX(0) and
// the forearm in D3DTS_WORLDMATRIX(1), D3DRS_VERTEXBLEND D3DVBF_1WEIGHTS; the elbow bends
// with timeGetTime. The caps' MaxVertexBlendMatrices is checked first; S toggles skinning
// (off, the whole tube follows the upper arm), with the state in the title; ANSI.
#include <windows.h>
#include <mmsystem.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")
#pragma comment(lib, "winmm.lib")

#define RINGS 16
#define SIDES 12
#define ARM_LENGTH 4.0f

struct SKINVERTEX
{
    D3DXVECTOR3 position;
    FLOAT weight; // of the upper arm's matrix; the forearm's is 1 - weight
    D3DXVECTOR3 normal;
    D3DCOLOR color;
};
#define D3DFVF_SKINVERTEX (D3DFVF_XYZB1 | D3DFVF_NORMAL | D3DFVF_DIFFUSE)

LPDIRECT3D9 g_pD3D = NULL;
LPDIRECT3DDEVICE9 g_pDevice = NULL;
LPDIRECT3DVERTEXBUFFER9 g_pVB = NULL;
LPDIRECT3DINDEXBUFFER9 g_pIB = NULL;
BOOL g_bSkinned = TRUE;
char g_szStatus[128];

void BuildTube()
{
    g_pDevice->CreateVertexBuffer((RINGS + 1) * SIDES * sizeof(SKINVERTEX), D3DUSAGE_WRITEONLY, D3DFVF_SKINVERTEX,
                                  D3DPOOL_MANAGED, &g_pVB, NULL);
    SKINVERTEX* v;
    g_pVB->Lock(0, 0, (void**)&v, 0);
    for (int r = 0; r <= RINGS; r++)
    {
        float x = ARM_LENGTH * r / RINGS - ARM_LENGTH / 2; // the elbow at x = 0
        // Full weight on the upper arm until near the elbow, then a smooth hand-over.
        float t = (x + 0.6f) / 1.2f;
        float w = t <= 0.0f ? 1.0f : (t >= 1.0f ? 0.0f : 1.0f - t * t * (3.0f - 2.0f * t));
        for (int s = 0; s < SIDES; s++)
        {
            float a = 2.0f * D3DX_PI * s / SIDES;
            SKINVERTEX& out = v[r * SIDES + s];
            out.normal = D3DXVECTOR3(0.0f, cosf(a), sinf(a));
            out.position = D3DXVECTOR3(x, 0.45f * cosf(a), 0.45f * sinf(a));
            out.weight = w;
            out.color = r < RINGS / 2 ? D3DCOLOR_XRGB(220, 170, 120) : D3DCOLOR_XRGB(200, 120, 90);
        }
    }
    g_pVB->Unlock();

    g_pDevice->CreateIndexBuffer(RINGS * SIDES * 6 * sizeof(WORD), D3DUSAGE_WRITEONLY, D3DFMT_INDEX16,
                                 D3DPOOL_MANAGED, &g_pIB, NULL);
    WORD* idx;
    g_pIB->Lock(0, 0, (void**)&idx, 0);
    for (int r = 0; r < RINGS; r++)
        for (int s = 0; s < SIDES; s++)
        {
            WORD a = (WORD)(r * SIDES + s), b = (WORD)(r * SIDES + (s + 1) % SIDES);
            WORD c = (WORD)(a + SIDES), d = (WORD)(b + SIDES);
            *idx++ = a; *idx++ = b; *idx++ = c; // clockwise seen from outside
            *idx++ = b; *idx++ = d; *idx++ = c;
        }
    g_pIB->Unlock();
}

HRESULT InitD3D(HWND hWnd)
{
    g_pD3D = Direct3DCreate9(D3D_SDK_VERSION);
    if (!g_pD3D)
        return E_FAIL;
    D3DCAPS9 caps;
    g_pD3D->GetDeviceCaps(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, &caps);
    if (caps.MaxVertexBlendMatrices < 2)
    {
        MessageBox(hWnd, "This device cannot blend two matrices.", "skinned_arm", MB_OK);
        return E_FAIL;
    }
    D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(&d3dpp, sizeof(d3dpp));
    d3dpp.Windowed = TRUE;
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN;
    d3dpp.EnableAutoDepthStencil = TRUE;
    d3dpp.AutoDepthStencilFormat = D3DFMT_D16;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pDevice)))
        return E_FAIL;

    BuildTube();

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    light.Direction = D3DXVECTOR3(0.3f, -0.6f, 0.75f);
    g_pDevice->SetLight(0, &light);
    g_pDevice->LightEnable(0, TRUE);
    g_pDevice->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(50, 50, 60));
    g_pDevice->SetRenderState(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1);
    g_pDevice->SetRenderState(D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_COLOR1);
    g_pDevice->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);

    D3DXMATRIX view, proj;
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0.0f, 2.0f, -6.5f), &D3DXVECTOR3(0.0f, 0.4f, 0.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    g_pDevice->SetTransform(D3DTS_VIEW, &view);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, 4.0f / 3.0f, 1.0f, 50.0f);
    g_pDevice->SetTransform(D3DTS_PROJECTION, &proj);
    return S_OK;
}

void Render()
{
    // The bones: the upper arm swings a little about the shoulder, the forearm bends at the elbow.
    float time = timeGetTime() / 1000.0f;
    float bendAngle = 0.9f + 0.6f * sinf(time * 1.5f);
    D3DXMATRIX upper, bend, fore;
    D3DXMatrixRotationY(&upper, 0.35f * sinf(time * 0.7f));
    D3DXMatrixRotationZ(&bend, bendAngle); // about the elbow, at the origin of the arm's space
    fore = bend * upper;
    g_pDevice->SetTransform(D3DTS_WORLDMATRIX(0), &upper);
    g_pDevice->SetTransform(D3DTS_WORLDMATRIX(1), &fore);
    g_pDevice->SetRenderState(D3DRS_VERTEXBLEND, g_bSkinned ? D3DVBF_1WEIGHTS : D3DVBF_DISABLE);

    g_pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(30, 40, 70), 1.0f, 0);
    if (SUCCEEDED(g_pDevice->BeginScene()))
    {
        g_pDevice->SetFVF(D3DFVF_SKINVERTEX);
        g_pDevice->SetStreamSource(0, g_pVB, 0, sizeof(SKINVERTEX));
        g_pDevice->SetIndices(g_pIB);
        g_pDevice->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, (RINGS + 1) * SIDES, 0, RINGS * SIDES * 2);
        g_pDevice->EndScene();
    }
    g_pDevice->Present(NULL, NULL, NULL, NULL);
}

LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == 'S')
        {
            g_bSkinned = !g_bSkinned;
            sprintf_s(g_szStatus, sizeof(g_szStatus), "Skinned arm - %s", g_bSkinned ? "blended" : "rigid");
            SetWindowText(hWnd, g_szStatus);
        }
        else if (wParam == VK_ESCAPE)
            PostQuitMessage(0);
        return 0;
    case WM_DESTROY:
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

int WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR, int)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0, 0, hInst, NULL, LoadCursor(NULL, IDC_ARROW),
                      (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, "SkinnedArm", NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow("SkinnedArm", "Skinned arm - blended", WS_OVERLAPPEDWINDOW, 100, 100, 320, 240, NULL,
                             NULL, hInst, NULL);
    if (SUCCEEDED(InitD3D(hWnd)))
    {
        ShowWindow(hWnd, SW_SHOWDEFAULT);
        MSG msg;
        ZeroMemory(&msg, sizeof(msg));
        while (msg.message != WM_QUIT)
        {
            if (PeekMessage(&msg, NULL, 0, 0, PM_REMOVE))
            {
                TranslateMessage(&msg);
                DispatchMessage(&msg);
            }
            else
                Render();
        }
    }
    if (g_pIB) g_pIB->Release();
    if (g_pVB) g_pVB->Release();
    if (g_pDevice) g_pDevice->Release();
    if (g_pD3D) g_pD3D->Release();
    UnregisterClass("SkinnedArm", hInst);
    return 0;
}
