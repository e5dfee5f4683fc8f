// fog_pillars: rows of pillars fading into fog. F steps through linear vertex fog, EXP and
// EXP2 table fog and no fog; Space stops the camera. Written with <tchar.h>: _tWinMain,
// _T("...") and the _t string functions, so it builds as ANSI or, as here, Unicode.
#include <windows.h>
#include <tchar.h>
#include <d3d9.h>
#include <d3dx9.h>

static LPDIRECT3D9 gD3D;
static LPDIRECT3DDEVICE9 gDev;
static int gFogMode = 0; // 0 linear vertex, 1 exp table, 2 exp2 table, 3 off
static bool gMoving = true;
static float gTravel = 0.0f;
static DWORD gLastTime = 0;
static const D3DCOLOR kFogColor = D3DCOLOR_XRGB(150, 160, 175);

struct PillarVertex { D3DXVECTOR3 p, n; };
static PillarVertex gPillar[24];

static void BuildPillar()
{
    // Four sides of a square pillar, each two triangles with the side's normal.
    const float w = 0.4f, h = 3.0f;
    D3DXVECTOR3 corners[4] = { D3DXVECTOR3(-w, 0, -w), D3DXVECTOR3(w, 0, -w), D3DXVECTOR3(w, 0, w), D3DXVECTOR3(-w, 0, w) };
    int k = 0;
    for (int side = 0; side < 4; ++side)
    {
        D3DXVECTOR3 a = corners[side], b = corners[(side + 1) % 4];
        D3DXVECTOR3 n;
        D3DXVec3Normalize(&n, &((a + b) * 0.5f));
        D3DXVECTOR3 up(0, h, 0);
        D3DXVECTOR3 tri[6] = { a, a + up, b + up, a, b + up, b };
        for (int i = 0; i < 6; ++i, ++k)
        {
            gPillar[k].p = tri[i];
            gPillar[k].n = n;
        }
    }
}

static void ApplyFog()
{
    float start = 4.0f, end = 22.0f, density = 0.09f;
    gDev->SetRenderState(D3DRS_FOGENABLE, gFogMode != 3);
    gDev->SetRenderState(D3DRS_FOGCOLOR, kFogColor);
    gDev->SetRenderState(D3DRS_FOGSTART, *(DWORD*)&start);
    gDev->SetRenderState(D3DRS_FOGEND, *(DWORD*)&end);
    gDev->SetRenderState(D3DRS_FOGDENSITY, *(DWORD*)&density);
    gDev->SetRenderState(D3DRS_FOGVERTEXMODE, gFogMode == 0 ? D3DFOG_LINEAR : D3DFOG_NONE);
    gDev->SetRenderState(D3DRS_FOGTABLEMODE, gFogMode == 1 ? D3DFOG_EXP : gFogMode == 2 ? D3DFOG_EXP2 : D3DFOG_NONE);
}

static void Render()
{
    DWORD now = timeGetTime();
    if (gMoving)
        gTravel += (now - gLastTime) * 0.004f;
    gLastTime = now;

    gDev->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kFogColor, 1.0f, 0);
    gDev->BeginScene();
    ApplyFog();
    D3DXMATRIX view, proj;
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0.0f, 1.6f, gTravel), &D3DXVECTOR3(0.5f, 1.2f, gTravel + 5.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 3, 4.0f / 3.0f, 0.3f, 60.0f);
    gDev->SetTransform(D3DTS_VIEW, &view);
    gDev->SetTransform(D3DTS_PROJECTION, &proj);
    gDev->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
    D3DMATERIAL9 m;
    ZeroMemory(&m, sizeof(m));
    m.Diffuse = m.Ambient = D3DXCOLOR(0.75f, 0.45f, 0.3f, 1.0f);
    gDev->SetMaterial(&m);
    int first = (int)(gTravel / 3.0f);
    for (int row = first; row < first + 10; ++row)
        for (int side = -1; side <= 1; side += 2)
        {
            D3DXMATRIX world;
            D3DXMatrixTranslation(&world, side * 2.5f, 0.0f, row * 3.0f + 2.0f);
            gDev->SetTransform(D3DTS_WORLD, &world);
            gDev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 8, gPillar, sizeof(PillarVertex));
        }
    gDev->EndScene();
    gDev->Present(NULL, NULL, NULL, NULL);
}

static LRESULT CALLBACK FogProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_CHAR:
        if (wParam == _T('f') || wParam == _T('F'))
            gFogMode = (gFogMode + 1) % 4;
        else if (wParam == _T(' '))
            gMoving = !gMoving;
        return 0;
    case WM_CLOSE:
        DestroyWindow(hWnd);
        return 0;
    case WM_DESTROY:
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

int WINAPI _tWinMain(HINSTANCE hInstance, HINSTANCE, LPTSTR lpCmdLine, int nCmdShow)
{
    TCHAR title[64];
    _tcscpy(title, _T("Fog pillars"));
    if (_tcslen(lpCmdLine) > 0)
        _tcscat(title, _T(" (arguments ignored)"));

    WNDCLASSEX wc = { sizeof(wc), CS_HREDRAW | CS_VREDRAW, FogProc, 0, 0, hInstance, NULL, NULL,
                      (HBRUSH)GetStockObject(GRAY_BRUSH), NULL, _T("FogPillars"), NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindowEx(0, _T("FogPillars"), title, WS_OVERLAPPEDWINDOW | WS_VISIBLE, 0, 0, 320, 240,
                               NULL, NULL, hInstance, NULL);
    gD3D = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp;
    ZeroMemory(&pp, sizeof(pp));
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D16;
    if (FAILED(gD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp,
                                  &gDev)))
        return -1;
    D3DLIGHT9 l;
    ZeroMemory(&l, sizeof(l));
    l.Type = D3DLIGHT_DIRECTIONAL;
    l.Diffuse = D3DXCOLOR(1.0f, 1.0f, 1.0f, 1.0f);
    l.Direction = D3DXVECTOR3(-0.3f, -0.5f, 1.0f);
    gDev->SetLight(0, &l);
    gDev->LightEnable(0, TRUE);
    gDev->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(70, 70, 70));
    BuildPillar();
    ShowWindow(hWnd, nCmdShow);
    gLastTime = timeGetTime();

    MSG msg = { 0 };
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
    gDev->Release();
    gD3D->Release();
    return 0;
}
