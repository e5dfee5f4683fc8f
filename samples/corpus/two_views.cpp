// two_views: a level editor's two viewports in two windows, drawn by one device. The main
// window has the device's own swap chain; the second window gets one from
// CreateAdditionalSwapChain (its size taken from the window: BackBufferWidth/Height 0) and
// a depth surface of its own. Each frame the scene is drawn from the perspective camera into
// the device's back buffer and from above into the second chain's (GetBackBuffer, then
// SetRenderTarget and SetDepthStencilSurface), and each chain presents its window. The
// perspective view's objects are blue, the top view's yellow. Tab swaps which window shows
// the top view (Present's window override). ANSI, SAFE_RELEASE.
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")

#define SAFE_RELEASE(p) { if (p) { (p)->Release(); (p) = NULL; } }

LPDIRECT3D9 g_pD3D = NULL;
LPDIRECT3DDEVICE9 g_pDevice = NULL;
LPDIRECT3DSWAPCHAIN9 g_pTopChain = NULL;
LPDIRECT3DSURFACE9 g_pTopDepth = NULL;
LPD3DXMESH g_pTeapot = NULL, g_pBox = NULL;
HWND g_hMain = NULL, g_hTop = NULL;
BOOL g_bSwapped = FALSE;
DWORD g_dwFrame = 0;

HRESULT InitD3D()
{
    if (NULL == (g_pD3D = Direct3DCreate9(D3D_SDK_VERSION)))
        return E_FAIL;
    D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(&d3dpp, sizeof(d3dpp));
    d3dpp.Windowed = TRUE;
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN;
    d3dpp.EnableAutoDepthStencil = TRUE;
    d3dpp.AutoDepthStencilFormat = D3DFMT_D24S8;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, g_hMain, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pDevice)))
        return E_FAIL;

    // The second window's chain: as large as its client area.
    D3DPRESENT_PARAMETERS topp;
    ZeroMemory(&topp, sizeof(topp));
    topp.Windowed = TRUE;
    topp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    topp.BackBufferFormat = D3DFMT_UNKNOWN;
    topp.hDeviceWindow = g_hTop;
    if (FAILED(g_pDevice->CreateAdditionalSwapChain(&topp, &g_pTopChain)))
        return E_FAIL;
    if (FAILED(g_pTopChain->GetPresentParameters(&topp)))
        return E_FAIL;
    if (FAILED(g_pDevice->CreateDepthStencilSurface(topp.BackBufferWidth, topp.BackBufferHeight, D3DFMT_D24S8,
                                                    D3DMULTISAMPLE_NONE, 0, TRUE, &g_pTopDepth, NULL)))
        return E_FAIL;
    if (FAILED(D3DXCreateTeapot(g_pDevice, &g_pTeapot, NULL)) ||
        FAILED(D3DXCreateBox(g_pDevice, 4.0f, 0.2f, 4.0f, &g_pBox, NULL)))
        return E_FAIL;

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    light.Direction = D3DXVECTOR3(0.3f, -1.0f, 0.5f);
    g_pDevice->SetLight(0, &light);
    g_pDevice->LightEnable(0, TRUE);
    g_pDevice->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(50, 50, 50));
    g_pDevice->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);
    return S_OK;
}

void SetColor(float r, float g, float b)
{
    D3DMATERIAL9 m;
    ZeroMemory(&m, sizeof(m));
    m.Diffuse.r = m.Ambient.r = r;
    m.Diffuse.g = m.Ambient.g = g;
    m.Diffuse.b = m.Ambient.b = b;
    m.Diffuse.a = 1.0f;
    g_pDevice->SetMaterial(&m);
}

// The scene: a floor and a teapot turning on it, in the view's colours.
void DrawScene(const D3DXMATRIX &view, const D3DXMATRIX &proj, BOOL top)
{
    g_pDevice->SetTransform(D3DTS_VIEW, &view);
    g_pDevice->SetTransform(D3DTS_PROJECTION, &proj);
    D3DXMATRIXA16 world;
    D3DXMatrixTranslation(&world, 0.0f, -1.0f, 0.0f);
    g_pDevice->SetTransform(D3DTS_WORLD, &world);
    if (top) SetColor(0.5f, 0.5f, 0.5f); else SetColor(0.2f, 0.3f, 0.6f);
    g_pBox->DrawSubset(0);
    D3DXMatrixRotationY(&world, g_dwFrame * 0.05f);
    g_pDevice->SetTransform(D3DTS_WORLD, &world);
    if (top) SetColor(1.0f, 0.9f, 0.2f); else SetColor(0.3f, 0.6f, 1.0f);
    g_pTeapot->DrawSubset(0);
}

void Render()
{
    ++g_dwFrame;
    D3DXMATRIXA16 view, proj;

    // The perspective view, into the device's own back buffer.
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0.0f, 2.0f, -5.0f), &D3DXVECTOR3(0.0f, 0.0f, 0.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, 4.0f / 3.0f, 1.0f, 100.0f);
    g_pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(10, 10, 40), 1.0f, 0);
    if (SUCCEEDED(g_pDevice->BeginScene()))
    {
        DrawScene(view, proj, FALSE);
        g_pDevice->EndScene();
    }

    // The top view, into the second chain's back buffer with its depth surface.
    LPDIRECT3DSURFACE9 pBack = NULL, pOldBack = NULL, pOldDepth = NULL;
    g_pDevice->GetRenderTarget(0, &pOldBack);
    g_pDevice->GetDepthStencilSurface(&pOldDepth);
    g_pTopChain->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &pBack);
    g_pDevice->SetRenderTarget(0, pBack);
    g_pDevice->SetDepthStencilSurface(g_pTopDepth);
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0.0f, 8.0f, 0.0f), &D3DXVECTOR3(0.0f, 0.0f, 0.0f),
                       &D3DXVECTOR3(0.0f, 0.0f, 1.0f));
    D3DXMatrixOrthoLH(&proj, 6.0f, 4.5f, 1.0f, 20.0f);
    g_pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(40, 40, 40), 1.0f, 0);
    if (SUCCEEDED(g_pDevice->BeginScene()))
    {
        DrawScene(view, proj, TRUE);
        g_pDevice->EndScene();
    }
    g_pDevice->SetRenderTarget(0, pOldBack);
    g_pDevice->SetDepthStencilSurface(pOldDepth);
    SAFE_RELEASE(pBack);
    SAFE_RELEASE(pOldBack);
    SAFE_RELEASE(pOldDepth);

    g_pTopChain->Present(NULL, NULL, g_bSwapped ? g_hMain : NULL, NULL, 0);
    g_pDevice->Present(NULL, NULL, g_bSwapped ? g_hTop : NULL, NULL);
}

void Cleanup()
{
    SAFE_RELEASE(g_pBox);
    SAFE_RELEASE(g_pTeapot);
    SAFE_RELEASE(g_pTopDepth);
    SAFE_RELEASE(g_pTopChain);
    SAFE_RELEASE(g_pDevice);
    SAFE_RELEASE(g_pD3D);
}

LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == VK_TAB)
            g_bSwapped = !g_bSwapped;
        else if (wParam == VK_ESCAPE)
            DestroyWindow(g_hMain);
        return 0;
    case WM_DESTROY:
        if (hWnd == g_hMain)
        {
            Cleanup();
            PostQuitMessage(0);
        }
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR, INT)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, GetModuleHandle(NULL), NULL,
                      LoadCursor(NULL, IDC_ARROW), NULL, NULL, "TwoViews", NULL };
    RegisterClassEx(&wc);
    g_hMain = CreateWindow("TwoViews", "Perspective", WS_OVERLAPPEDWINDOW, 0, 0, 320, 240, NULL, NULL,
                           wc.hInstance, NULL);
    g_hTop = CreateWindow("TwoViews", "Top", WS_OVERLAPPEDWINDOW, 330, 0, 320, 240, NULL, NULL, wc.hInstance, NULL);
    if (SUCCEEDED(InitD3D()))
    {
        ShowWindow(g_hMain, SW_SHOWDEFAULT);
        ShowWindow(g_hTop, SW_SHOWDEFAULT);
        MSG msg;
        ZeroMemory(&msg, sizeof(msg));
        while (msg.message != WM_QUIT)
        {
            if (PeekMessage(&msg, NULL, 0U, 0U, PM_REMOVE))
            {
                TranslateMessage(&msg);
                DispatchMessage(&msg);
            }
            else if (g_pDevice)
                Render();
        }
    }
    else
        Cleanup();
    UnregisterClass("TwoViews", wc.hInstance);
    return 0;
}
