// shadow_map: the hardware shadow map of the fixed-function era. A teapot turns over a box
// on a floor, lit by a point light above them. Each frame the casters are drawn from the
// light into a D3DUSAGE_DEPTHSTENCIL texture (D3DFMT_D24S8, a colour target beside it with
// colour writes off, slope-scaled depth bias against acne); then the scene is drawn from the
// camera and stage 0 samples that texture through projective texture coordinates: camera
// space (D3DTSS_TCI_CAMERASPACEPOSITION) back to world, into the light's clip space, scaled
// and biased to texels, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED, so that the depth texture answers
// lit or shadowed per pixel. ADDSMOOTH with the texture factor keeps some light in the shadow
// and stage 1 modulates the lit colour by it. S toggles the shadows, F the 2x2 filter.
// Unicode, TEXT() strings, the checks of the SDK's caps samples.
#include <windows.h>
#include <mmsystem.h>
#include <d3d9.h>
#include <d3dx9.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")
#pragma comment(lib, "winmm.lib")

#define SAFE_RELEASE(p) { if (p) { (p)->Release(); (p) = NULL; } }

static const UINT WIDTH = 320, HEIGHT = 240, SHADOW_SIZE = 256;

struct FLOORVERTEX { FLOAT x, y, z, nx, ny, nz; };
#define D3DFVF_FLOORVERTEX (D3DFVF_XYZ | D3DFVF_NORMAL)

LPDIRECT3D9 g_pD3D = NULL;
LPDIRECT3DDEVICE9 g_pd3dDevice = NULL;
LPD3DXMESH g_pTeapot = NULL, g_pBox = NULL;
LPDIRECT3DTEXTURE9 g_pShadowMap = NULL;
LPDIRECT3DSURFACE9 g_pShadowDepth = NULL, g_pShadowColor = NULL;
D3DXMATRIXA16 g_matView, g_matProj, g_matLightView, g_matLightProj;
D3DXVECTOR3 g_vLight(-1.5f, 4.0f, -1.0f);
BOOL g_bShadows = TRUE, g_bFilter = TRUE;

HRESULT InitD3D(HWND hWnd)
{
    if (NULL == (g_pD3D = Direct3DCreate9(D3D_SDK_VERSION)))
        return E_FAIL;
    // Depth textures are a driver's format: ask before relying on one.
    if (FAILED(g_pD3D->CheckDeviceFormat(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_DEPTHSTENCIL,
                                         D3DRTYPE_TEXTURE, D3DFMT_D24S8)))
    {
        MessageBox(NULL, TEXT("This device has no D24S8 depth textures"), TEXT("ShadowMap.exe"), MB_OK);
        return E_FAIL;
    }
    D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(&d3dpp, sizeof(d3dpp));
    d3dpp.Windowed = TRUE;
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN;
    d3dpp.EnableAutoDepthStencil = TRUE;
    d3dpp.AutoDepthStencilFormat = D3DFMT_D24S8;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pd3dDevice)))
        return E_FAIL;
    D3DCAPS9 caps;
    g_pd3dDevice->GetDeviceCaps(&caps);
    if (!(caps.RasterCaps & D3DPRASTERCAPS_SLOPESCALEDEPTHBIAS))
        return E_FAIL;
    return S_OK;
}

HRESULT InitGeometry()
{
    if (FAILED(g_pd3dDevice->CreateTexture(SHADOW_SIZE, SHADOW_SIZE, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8,
                                           D3DPOOL_DEFAULT, &g_pShadowMap, NULL)))
        return E_FAIL;
    g_pShadowMap->GetSurfaceLevel(0, &g_pShadowDepth);
    // Nothing is seen of it, but a pass needs a render target at least the depth buffer's size.
    if (FAILED(g_pd3dDevice->CreateRenderTarget(SHADOW_SIZE, SHADOW_SIZE, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0,
                                                FALSE, &g_pShadowColor, NULL)))
        return E_FAIL;
    if (FAILED(D3DXCreateTeapot(g_pd3dDevice, &g_pTeapot, NULL)))
        return E_FAIL;
    if (FAILED(D3DXCreateBox(g_pd3dDevice, 1.2f, 0.6f, 1.2f, &g_pBox, NULL)))
        return E_FAIL;

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_POINT;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    light.Position = g_vLight;
    light.Range = 40.0f;
    light.Attenuation0 = 1.0f;
    g_pd3dDevice->SetLight(0, &light);
    g_pd3dDevice->LightEnable(0, TRUE);
    g_pd3dDevice->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(50, 50, 50));
    g_pd3dDevice->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);

    D3DXMatrixLookAtLH(&g_matView, &D3DXVECTOR3(2.5f, 3.0f, -5.0f), &D3DXVECTOR3(0.0f, 0.2f, 0.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&g_matProj, D3DX_PI / 4, (FLOAT)WIDTH / HEIGHT, 1.0f, 50.0f);
    // The light sees the casters and the floor around them through a 90-degree frustum.
    D3DXMatrixLookAtLH(&g_matLightView, &g_vLight, &D3DXVECTOR3(0.0f, 0.0f, 0.0f), &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&g_matLightProj, D3DX_PI / 2, 1.0f, 2.0f, 12.0f);
    return S_OK;
}

void SetMaterial(FLOAT r, FLOAT g, FLOAT b)
{
    D3DMATERIAL9 mtrl;
    ZeroMemory(&mtrl, sizeof(mtrl));
    mtrl.Diffuse.r = mtrl.Ambient.r = r;
    mtrl.Diffuse.g = mtrl.Ambient.g = g;
    mtrl.Diffuse.b = mtrl.Ambient.b = b;
    mtrl.Diffuse.a = mtrl.Ambient.a = 1.0f;
    g_pd3dDevice->SetMaterial(&mtrl);
}

// The casters: the box on the floor and the teapot turning above it.
void DrawCasters()
{
    D3DXMATRIXA16 world, spin, place;
    D3DXMatrixTranslation(&world, 0.0f, -0.7f, 0.0f);
    g_pd3dDevice->SetTransform(D3DTS_WORLD, &world);
    SetMaterial(0.4f, 0.55f, 0.9f);
    g_pBox->DrawSubset(0);

    D3DXMatrixRotationY(&spin, timeGetTime() / 1200.0f);
    D3DXMatrixTranslation(&place, 0.0f, 0.55f, 0.0f);
    world = spin * place;
    g_pd3dDevice->SetTransform(D3DTS_WORLD, &world);
    SetMaterial(0.95f, 0.6f, 0.25f);
    g_pTeapot->DrawSubset(0);
}

void DrawFloor()
{
    const FLOORVERTEX floor[4] = { { -5, -1, -5, 0, 1, 0 }, { -5, -1, 5, 0, 1, 0 }, { 5, -1, -5, 0, 1, 0 },
                                   { 5, -1, 5, 0, 1, 0 } };
    D3DXMATRIXA16 identity;
    D3DXMatrixIdentity(&identity);
    g_pd3dDevice->SetTransform(D3DTS_WORLD, &identity);
    SetMaterial(0.8f, 0.8f, 0.75f);
    g_pd3dDevice->SetFVF(D3DFVF_FLOORVERTEX);
    g_pd3dDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floor, sizeof(FLOORVERTEX));
}

// The casters' depth as the light sees it, into the shadow map.
void RenderShadowMap()
{
    LPDIRECT3DSURFACE9 pBack = NULL, pDepth = NULL;
    g_pd3dDevice->GetRenderTarget(0, &pBack);
    g_pd3dDevice->GetDepthStencilSurface(&pDepth);
    g_pd3dDevice->SetRenderTarget(0, g_pShadowColor);
    g_pd3dDevice->SetDepthStencilSurface(g_pShadowDepth);
    g_pd3dDevice->Clear(0, NULL, D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    g_pd3dDevice->SetTransform(D3DTS_VIEW, &g_matLightView);
    g_pd3dDevice->SetTransform(D3DTS_PROJECTION, &g_matLightProj);
    g_pd3dDevice->SetRenderState(D3DRS_COLORWRITEENABLE, 0);
    // The casters' back faces: the lit front faces lie well in front of what is stored.
    g_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW);
    FLOAT slope = 1.0f, bias = 0.0005f;
    g_pd3dDevice->SetRenderState(D3DRS_SLOPESCALEDEPTHBIAS, *(DWORD *)&slope);
    g_pd3dDevice->SetRenderState(D3DRS_DEPTHBIAS, *(DWORD *)&bias);
    if (SUCCEEDED(g_pd3dDevice->BeginScene()))
    {
        DrawCasters();
        g_pd3dDevice->EndScene();
    }
    g_pd3dDevice->SetRenderState(D3DRS_SLOPESCALEDEPTHBIAS, 0);
    g_pd3dDevice->SetRenderState(D3DRS_DEPTHBIAS, 0);
    g_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
    g_pd3dDevice->SetRenderState(D3DRS_COLORWRITEENABLE, 0xf);
    g_pd3dDevice->SetRenderTarget(0, pBack);
    g_pd3dDevice->SetDepthStencilSurface(pDepth);
    SAFE_RELEASE(pBack);
    SAFE_RELEASE(pDepth);
}

// Stage 0: the shadow map's answer (1 lit, 0 shadowed) through ADDSMOOTH with the factor
// (0.45): 1 or 0.45. Stage 1: that times the lit vertex colour.
void SetShadowStages()
{
    D3DXMATRIXA16 invView, toTexels;
    D3DXMatrixInverse(&invView, NULL, &g_matView);
    const FLOAT offset = 0.5f + 0.5f / SHADOW_SIZE; // to the texel centres
    D3DXMATRIXA16 bias(0.5f, 0.0f, 0.0f, 0.0f, 0.0f, -0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, offset, offset, 0.0f, 1.0f);
    toTexels = invView * g_matLightView * g_matLightProj * bias;
    g_pd3dDevice->SetTransform(D3DTS_TEXTURE0, &toTexels);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
    g_pd3dDevice->SetTexture(0, g_pShadowMap);
    const D3DTEXTUREFILTERTYPE filter = g_bFilter ? D3DTEXF_LINEAR : D3DTEXF_POINT;
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_MINFILTER, filter);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, filter);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_BORDER);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_BORDER);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_BORDERCOLOR, 0xFFFFFFFF); // outside the map: lit
    g_pd3dDevice->SetRenderState(D3DRS_TEXTUREFACTOR, D3DCOLOR_XRGB(115, 115, 115));
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_ADDSMOOTH);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_TFACTOR);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
    g_pd3dDevice->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_MODULATE);
    g_pd3dDevice->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_CURRENT);
    g_pd3dDevice->SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
    g_pd3dDevice->SetTextureStageState(1, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    g_pd3dDevice->SetTextureStageState(1, D3DTSS_ALPHAARG1, D3DTA_CURRENT);
}

void ResetStages()
{
    g_pd3dDevice->SetTexture(0, NULL);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 0);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_CURRENT);
    g_pd3dDevice->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
    g_pd3dDevice->SetTextureStageState(1, D3DTSS_ALPHAOP, D3DTOP_DISABLE);
}

VOID Render()
{
    if (g_bShadows)
        RenderShadowMap();
    g_pd3dDevice->SetTransform(D3DTS_VIEW, &g_matView);
    g_pd3dDevice->SetTransform(D3DTS_PROJECTION, &g_matProj);
    g_pd3dDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(30, 35, 50), 1.0f, 0);
    if (SUCCEEDED(g_pd3dDevice->BeginScene()))
    {
        if (g_bShadows)
            SetShadowStages();
        DrawFloor();
        DrawCasters();
        ResetStages();
        g_pd3dDevice->EndScene();
    }
    g_pd3dDevice->Present(NULL, NULL, NULL, NULL);
}

VOID Cleanup()
{
    SAFE_RELEASE(g_pBox);
    SAFE_RELEASE(g_pTeapot);
    SAFE_RELEASE(g_pShadowColor);
    SAFE_RELEASE(g_pShadowDepth);
    SAFE_RELEASE(g_pShadowMap);
    SAFE_RELEASE(g_pd3dDevice);
    SAFE_RELEASE(g_pD3D);
}

LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == 'S')
            g_bShadows = !g_bShadows;
        else if (wParam == 'F')
            g_bFilter = !g_bFilter;
        else if (wParam == VK_ESCAPE)
            DestroyWindow(hWnd);
        return 0;
    case WM_DESTROY:
        Cleanup();
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

INT WINAPI wWinMain(HINSTANCE hInst, HINSTANCE, LPWSTR, INT)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, GetModuleHandle(NULL), NULL,
                      LoadCursor(NULL, IDC_ARROW), (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, TEXT("ShadowMap"), NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow(TEXT("ShadowMap"), TEXT("Shadow map"), WS_OVERLAPPEDWINDOW, 100, 100, WIDTH, HEIGHT,
                             NULL, NULL, wc.hInstance, NULL);
    if (SUCCEEDED(InitD3D(hWnd)) && SUCCEEDED(InitGeometry()))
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
    else
        Cleanup();
    UnregisterClass(TEXT("ShadowMap"), wc.hInstance);
    return 0;
}
