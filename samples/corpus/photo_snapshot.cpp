// photo_snapshot: the surface lesson of the D3D9 books. A photo is sized with
// D3DXGetImageInfoFromFile, loaded into an offscreen plain surface with D3DXLoadSurfaceFromFile
// and stretched over the back buffer with StretchRect as the background; a floor checkerboard
// is written into level 0 with LockRect and its mip levels made with D3DXFilterTexture, then
// drawn trilinear in perspective; S takes a snapshot of the back buffer into a small texture
// with D3DXLoadSurfaceFromSurface (the back buffer cannot be locked) and shows it in a corner.
// A colour-keyed sign is loaded from memory with D3DXLoadSurfaceFromMemory, and the snapshot
// gets a frame drawn with ID3DXLine. ANSI build.
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")
#pragma comment(lib, "winmm.lib")

#define SAFE_RELEASE(p) { if (p) { (p)->Release(); (p) = NULL; } }

LPDIRECT3D9 g_pD3D = NULL;
LPDIRECT3DDEVICE9 g_pd3dDevice = NULL;
LPDIRECT3DSURFACE9 g_pPhoto = NULL;    // the background, D3DPOOL_DEFAULT
LPDIRECT3DTEXTURE9 g_pFloor = NULL;    // checkerboard with a full mip chain
LPDIRECT3DTEXTURE9 g_pSnapshot = NULL; // the back buffer, shrunk
LPDIRECT3DTEXTURE9 g_pSign = NULL;     // a colour-keyed arrow from memory
LPD3DXLINE g_pLine = NULL;             // the snapshot's frame
BOOL g_bTakeSnapshot = FALSE;
BOOL g_bHaveSnapshot = FALSE;

struct FLOORVERTEX
{
    FLOAT x, y, z;
    FLOAT tu, tv;
};
#define D3DFVF_FLOORVERTEX (D3DFVF_XYZ | D3DFVF_TEX1)

struct SCREENVERTEX
{
    FLOAT x, y, z, rhw;
    FLOAT tu, tv;
};
#define D3DFVF_SCREENVERTEX (D3DFVF_XYZRHW | D3DFVF_TEX1)

HRESULT LoadPhoto()
{
    const char* paths[] = { "media\\banana.bmp", "banana.bmp" };
    D3DXIMAGE_INFO info;
    for (int i = 0; i < 2; i++)
    {
        if (FAILED(D3DXGetImageInfoFromFile(paths[i], &info)))
            continue;
        char msg[128];
        sprintf_s(msg, sizeof(msg), "photo %s: %ux%u\n", paths[i], info.Width, info.Height);
        OutputDebugStringA(msg);
        if (FAILED(g_pd3dDevice->CreateOffscreenPlainSurface(info.Width, info.Height, D3DFMT_X8R8G8B8,
                                                             D3DPOOL_DEFAULT, &g_pPhoto, NULL)))
            return E_FAIL;
        return D3DXLoadSurfaceFromFile(g_pPhoto, NULL, NULL, paths[i], NULL, D3DX_DEFAULT, 0, NULL);
    }
    return E_FAIL;
}

HRESULT MakeFloor()
{
    if (FAILED(D3DXCreateTexture(g_pd3dDevice, 128, 128, 0, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &g_pFloor)))
        return E_FAIL;
    D3DLOCKED_RECT lr;
    if (FAILED(g_pFloor->LockRect(0, &lr, NULL, 0)))
        return E_FAIL;
    for (UINT y = 0; y < 128; y++)
    {
        DWORD* row = (DWORD*)((BYTE*)lr.pBits + y * lr.Pitch);
        for (UINT x = 0; x < 128; x++)
            row[x] = (((x / 16) + (y / 16)) & 1) ? D3DCOLOR_XRGB(240, 240, 220) : D3DCOLOR_XRGB(40, 90, 160);
    }
    g_pFloor->UnlockRect(0);
    // Only level 0 was written: the rest come from it.
    return D3DXFilterTexture(g_pFloor, NULL, 0, D3DX_FILTER_BOX);
}

HRESULT MakeSign()
{
    // An 8x8 arrow in R5G6B5; magenta (0xF81F) is the transparent colour.
    WORD pixels[64];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
        {
            int d = y < 4 ? y : 7 - y;
            pixels[y * 8 + x] = (x <= d + 3) ? 0xFFE0 : 0xF81F;
        }
    if (FAILED(D3DXCreateTexture(g_pd3dDevice, 32, 32, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &g_pSign)))
        return E_FAIL;
    LPDIRECT3DSURFACE9 pSurface = NULL;
    g_pSign->GetSurfaceLevel(0, &pSurface);
    RECT rcSrc = { 0, 0, 8, 8 };
    HRESULT hr = D3DXLoadSurfaceFromMemory(pSurface, NULL, NULL, pixels, D3DFMT_R5G6B5, 8 * sizeof(WORD), NULL,
                                           &rcSrc, D3DX_FILTER_POINT, D3DCOLOR_XRGB(255, 0, 255));
    pSurface->Release();
    return hr;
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
    d3dpp.EnableAutoDepthStencil = TRUE;
    d3dpp.AutoDepthStencilFormat = D3DFMT_D16;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pd3dDevice)))
        return E_FAIL;
    if (FAILED(LoadPhoto()))
        MessageBox(hWnd, "Could not find banana.bmp", "photo_snapshot", MB_OK);
    if (FAILED(MakeFloor()) || FAILED(MakeSign()))
        return E_FAIL;
    if (FAILED(D3DXCreateTexture(g_pd3dDevice, 96, 72, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &g_pSnapshot)))
        return E_FAIL;
    if (FAILED(D3DXCreateLine(g_pd3dDevice, &g_pLine)))
        return E_FAIL;
    g_pLine->SetWidth(2.0f);
    g_pd3dDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    g_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    return S_OK;
}

VOID DrawScreenQuad(LPDIRECT3DTEXTURE9 pTexture, float x, float y, float w, float h)
{
    SCREENVERTEX v[4] = {
        { x - 0.5f, y - 0.5f, 0.0f, 1.0f, 0.0f, 0.0f },
        { x + w - 0.5f, y - 0.5f, 0.0f, 1.0f, 1.0f, 0.0f },
        { x - 0.5f, y + h - 0.5f, 0.0f, 1.0f, 0.0f, 1.0f },
        { x + w - 0.5f, y + h - 0.5f, 0.0f, 1.0f, 1.0f, 1.0f },
    };
    g_pd3dDevice->SetTexture(0, pTexture);
    g_pd3dDevice->SetFVF(D3DFVF_SCREENVERTEX);
    g_pd3dDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof(SCREENVERTEX));
}

VOID TakeSnapshot()
{
    LPDIRECT3DSURFACE9 pBack = NULL, pSnap = NULL;
    if (FAILED(g_pd3dDevice->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &pBack)))
        return;
    g_pSnapshot->GetSurfaceLevel(0, &pSnap);
    if (SUCCEEDED(D3DXLoadSurfaceFromSurface(pSnap, NULL, NULL, pBack, NULL, NULL, D3DX_FILTER_LINEAR, 0)))
        g_bHaveSnapshot = TRUE;
    SAFE_RELEASE(pSnap);
    SAFE_RELEASE(pBack);
}

VOID Render()
{
    g_pd3dDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 0), 1.0f, 0);
    if (g_pPhoto)
    {
        LPDIRECT3DSURFACE9 pBack = NULL;
        g_pd3dDevice->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &pBack);
        RECT rcTop = { 0, 0, 320, 120 };
        g_pd3dDevice->StretchRect(g_pPhoto, NULL, pBack, &rcTop, D3DTEXF_NONE);
        pBack->Release();
    }
    if (SUCCEEDED(g_pd3dDevice->BeginScene()))
    {
        D3DXMATRIXA16 matWorld, matView, matProj;
        D3DXMatrixRotationY(&matWorld, timeGetTime() / 3000.0f);
        D3DXMatrixLookAtLH(&matView, &D3DXVECTOR3(0.0f, 2.0f, -6.0f), &D3DXVECTOR3(0.0f, 0.0f, 2.0f),
                           &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
        D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, 4.0f / 3.0f, 1.0f, 100.0f);
        g_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
        g_pd3dDevice->SetTransform(D3DTS_VIEW, &matView);
        g_pd3dDevice->SetTransform(D3DTS_PROJECTION, &matProj);

        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR);
        FLOORVERTEX floor[4] = {
            { -8.0f, 0.0f, -8.0f, 0.0f, 8.0f },
            { -8.0f, 0.0f, 8.0f, 0.0f, 0.0f },
            { 8.0f, 0.0f, -8.0f, 8.0f, 8.0f },
            { 8.0f, 0.0f, 8.0f, 8.0f, 0.0f },
        };
        g_pd3dDevice->SetTexture(0, g_pFloor);
        g_pd3dDevice->SetFVF(D3DFVF_FLOORVERTEX);
        g_pd3dDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floor, sizeof(FLOORVERTEX));

        // The sign: its keyed pixels are transparent black, dropped by the alpha test.
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT);
        g_pd3dDevice->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_NONE);
        g_pd3dDevice->SetRenderState(D3DRS_ZENABLE, FALSE);
        g_pd3dDevice->SetRenderState(D3DRS_ALPHATESTENABLE, TRUE);
        g_pd3dDevice->SetRenderState(D3DRS_ALPHAREF, 0x80);
        g_pd3dDevice->SetRenderState(D3DRS_ALPHAFUNC, D3DCMP_GREATEREQUAL);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
        DrawScreenQuad(g_pSign, 8.0f, 200.0f, 32.0f, 32.0f);
        g_pd3dDevice->SetRenderState(D3DRS_ALPHATESTENABLE, FALSE);
        if (g_bHaveSnapshot)
        {
            DrawScreenQuad(g_pSnapshot, 216.0f, 160.0f, 96.0f, 72.0f);
            D3DXVECTOR2 frame[5] = {
                D3DXVECTOR2(215.0f, 159.0f), D3DXVECTOR2(312.0f, 159.0f), D3DXVECTOR2(312.0f, 232.0f),
                D3DXVECTOR2(215.0f, 232.0f), D3DXVECTOR2(215.0f, 159.0f)
            };
            g_pLine->Begin();
            g_pLine->Draw(frame, 5, D3DCOLOR_XRGB(255, 200, 0));
            g_pLine->End();
        }
        g_pd3dDevice->SetRenderState(D3DRS_ZENABLE, TRUE);

        g_pd3dDevice->EndScene();
    }
    if (g_bTakeSnapshot)
    {
        TakeSnapshot();
        g_bTakeSnapshot = FALSE;
    }
    g_pd3dDevice->Present(NULL, NULL, NULL, NULL);
}

VOID Cleanup()
{
    SAFE_RELEASE(g_pLine);
    SAFE_RELEASE(g_pSign);
    SAFE_RELEASE(g_pSnapshot);
    SAFE_RELEASE(g_pFloor);
    SAFE_RELEASE(g_pPhoto);
    SAFE_RELEASE(g_pd3dDevice);
    SAFE_RELEASE(g_pD3D);
}

LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == 'S')
            g_bTakeSnapshot = TRUE;
        if (wParam == VK_ESCAPE)
            DestroyWindow(hWnd);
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
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, GetModuleHandle(NULL), NULL, NULL,
                      (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, "PhotoSnapshot", NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow("PhotoSnapshot", "Surfaces: S takes a snapshot", WS_OVERLAPPEDWINDOW, 100, 100, 320,
                             240, NULL, NULL, wc.hInstance, NULL);
    if (SUCCEEDED(InitD3D(hWnd)))
    {
        timeBeginPeriod(1);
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
        timeEndPeriod(1);
    }
    UnregisterClass("PhotoSnapshot", wc.hInstance);
    return 0;
}
