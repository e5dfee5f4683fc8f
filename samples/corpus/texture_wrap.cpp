// texture_wrap: a picture loaded with D3DXCreateTextureFromFile from a path put together with
// StringCchCopy/StringCchCat (falling back to a checkerboard the program makes itself with
// LockRect), tiled on three quads with the WRAP, MIRROR and CLAMP address modes, and a
// translucent checkerboard over them blended with SRCALPHA. Keys 1, 2 and 3 switch the
// filter (point, linear, anisotropic). The SDK tutorials' pragmas and includes, ANSI build.
#include <d3dx9.h>
#pragma warning( disable : 4996 ) // disable deprecated warning
#include <strsafe.h>
#pragma warning( default : 4996 )

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")

LPDIRECT3D9 g_pD3D = NULL;
LPDIRECT3DDEVICE9 g_pd3dDevice = NULL;
LPDIRECT3DTEXTURE9 g_pPicture = NULL;
LPDIRECT3DTEXTURE9 g_pChecker = NULL;
DWORD g_dwFilter = D3DTEXF_LINEAR;

struct QUADVERTEX
{
    FLOAT x, y, z;
    FLOAT tu, tv;
};
#define D3DFVF_QUADVERTEX (D3DFVF_XYZ | D3DFVF_TEX1)

HRESULT MakeChecker(UINT size, BYTE alpha, LPDIRECT3DTEXTURE9* ppTexture)
{
    if (FAILED(g_pd3dDevice->CreateTexture(size, size, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, ppTexture, NULL)))
        return E_FAIL;
    D3DLOCKED_RECT lr;
    if (FAILED((*ppTexture)->LockRect(0, &lr, NULL, 0)))
        return E_FAIL;
    for (UINT y = 0; y < size; y++)
    {
        DWORD* row = (DWORD*)((BYTE*)lr.pBits + y * lr.Pitch);
        for (UINT x = 0; x < size; x++)
            row[x] = (((x / 8) + (y / 8)) & 1) ? D3DCOLOR_ARGB(alpha, 250, 250, 250) : D3DCOLOR_ARGB(alpha, 200, 30, 60);
    }
    (*ppTexture)->UnlockRect(0);
    return S_OK;
}

HRESULT InitD3D(HWND hWnd)
{
    if (NULL == (g_pD3D = Direct3DCreate9(D3D_SDK_VERSION)))
        return E_FAIL;
    D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(&d3dpp, sizeof(d3dpp));
    d3dpp.Windowed = TRUE;
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pd3dDevice)))
        return E_FAIL;

    CHAR szPath[MAX_PATH];
    StringCchCopy(szPath, MAX_PATH, "media\\");
    StringCchCat(szPath, MAX_PATH, "banana.bmp");
    if (FAILED(D3DXCreateTextureFromFile(g_pd3dDevice, szPath, &g_pPicture)))
    {
        // Not in a media folder: look beside the program, then make one.
        StringCchCopy(szPath, MAX_PATH, "banana.bmp");
        if (FAILED(D3DXCreateTextureFromFile(g_pd3dDevice, szPath, &g_pPicture)) &&
            FAILED(MakeChecker(64, 255, &g_pPicture)))
            return E_FAIL;
    }
    if (FAILED(MakeChecker(32, 110, &g_pChecker)))
        return E_FAIL;

    g_pd3dDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    g_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    return S_OK;
}

VOID DrawQuad(float x0, float y0, float size, float repeat)
{
    QUADVERTEX v[4] = {
        { x0, y0, 0.0f, -0.5f * repeat, repeat },
        { x0, y0 + size, 0.0f, -0.5f * repeat, -0.5f * repeat },
        { x0 + size, y0, 0.0f, repeat, repeat },
        { x0 + size, y0 + size, 0.0f, repeat, -0.5f * repeat },
    };
    g_pd3dDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof(QUADVERTEX));
}

VOID Render()
{
    g_pd3dDevice->Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 64), 1.0f, 0);
    if (SUCCEEDED(g_pd3dDevice->BeginScene()))
    {
        D3DXMATRIXA16 matView, matProj, matWorld;
        D3DXMatrixIdentity(&matWorld);
        D3DXMatrixRotationZ(&matWorld, timeGetTime() / 4000.0f);
        D3DXMatrixLookAtLH(&matView, &D3DXVECTOR3(0.0f, 0.0f, -5.0f), &D3DXVECTOR3(0.0f, 0.0f, 0.0f),
                           &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
        D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, 4.0f / 3.0f, 1.0f, 100.0f);
        g_pd3dDevice->SetTransform(D3DTS_VIEW, &matView);
        g_pd3dDevice->SetTransform(D3DTS_PROJECTION, &matProj);
        g_pd3dDevice->SetFVF(D3DFVF_QUADVERTEX);

        g_pd3dDevice->SetTexture(0, g_pPicture);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MINFILTER, g_dwFilter);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, g_dwFilter == D3DTEXF_ANISOTROPIC ? D3DTEXF_LINEAR
                                                                                               : g_dwFilter);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MAXANISOTROPY, 4);
        const DWORD modes[3] = { D3DTADDRESS_WRAP, D3DTADDRESS_MIRROR, D3DTADDRESS_CLAMP };
        for (int i = 0; i < 3; i++)
        {
            g_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
            g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSU, modes[i]);
            g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSV, modes[i]);
            DrawQuad(-2.6f + i * 1.8f, -0.8f, 1.6f, 2.0f);
        }

        // The translucent checkerboard over all three.
        g_pd3dDevice->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
        g_pd3dDevice->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
        g_pd3dDevice->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
        g_pd3dDevice->SetTexture(0, g_pChecker);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_WRAP);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_WRAP);
        D3DXMatrixIdentity(&matWorld);
        g_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
        DrawQuad(-1.45f, -1.2f, 3.0f, 1.0f);
        g_pd3dDevice->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);

        g_pd3dDevice->EndScene();
    }
    g_pd3dDevice->Present(NULL, NULL, NULL, NULL);
}

VOID Cleanup()
{
    if (g_pChecker != NULL) g_pChecker->Release();
    if (g_pPicture != NULL) g_pPicture->Release();
    if (g_pd3dDevice != NULL) g_pd3dDevice->Release();
    if (g_pD3D != NULL) g_pD3D->Release();
}

LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYUP:
        if (wParam == '1') g_dwFilter = D3DTEXF_POINT;
        if (wParam == '2') g_dwFilter = D3DTEXF_LINEAR;
        if (wParam == '3') g_dwFilter = D3DTEXF_ANISOTROPIC;
        return 0;
    case WM_DESTROY:
        Cleanup();
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR, INT)
{
    UNREFERENCED_PARAMETER(hInst);
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, GetModuleHandle(NULL), NULL, NULL, NULL, NULL,
                      "TextureWrap", NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow("TextureWrap", "Texture address modes", WS_OVERLAPPEDWINDOW, 100, 100, 320, 240, NULL,
                             NULL, wc.hInstance, NULL);
    if (SUCCEEDED(InitD3D(hWnd)))
    {
        ShowWindow(hWnd, SW_SHOWDEFAULT);
        UpdateWindow(hWnd);
        MSG msg;
        ZeroMemory(&msg, sizeof(msg));
        while (msg.message != WM_QUIT)
        {
            if (PeekMessage(&msg, NULL, 0U, 0U, PM_REMOVE))
            {
                TranslateMessage(&msg);
                DispatchMessage(&msg);
            }
            else
                Render();
        }
    }
    UnregisterClass("TextureWrap", wc.hInstance);
    return 0;
}
