// mirror_room: the planar mirror of the D3D9 books. A lit teapot turns in front of a wall
// mirror; each frame the scene is drawn reflected (D3DXMatrixReflect of the mirror's
// D3DXPLANE) into a render-target texture with its own depth buffer, the reflected winding
// culled the other way and a user clip plane keeping only what lies in front of the mirror;
// then the room is drawn and the mirror quad samples that texture through projective
// texture coordinates: camera-space positions (D3DTSS_TCI_CAMERASPACEPOSITION) times the
// projection and a scale-and-bias matrix, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED. M toggles
// the mirror. ANSI, the SDK's Begin/EndScene checks and SAFE_RELEASE.
#include <windows.h>
#include <mmsystem.h>
#include <d3d9.h>
#include <d3dx9.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")
#pragma comment(lib, "winmm.lib")

#define SAFE_RELEASE(p) { if (p) { (p)->Release(); (p) = NULL; } }

static const UINT WIDTH = 320, HEIGHT = 240, MIRROR_SIZE = 256;
static const float MIRROR_Z = 2.0f;

struct WALLVERTEX { float x, y, z, nx, ny, nz; };
#define D3DFVF_WALLVERTEX (D3DFVF_XYZ | D3DFVF_NORMAL)

LPDIRECT3D9 g_pD3D = NULL;
LPDIRECT3DDEVICE9 g_pDevice = NULL;
LPD3DXMESH g_pTeapot = NULL;
LPDIRECT3DTEXTURE9 g_pMirrorTexture = NULL;
LPDIRECT3DSURFACE9 g_pMirrorSurface = NULL, g_pMirrorDepth = NULL;
D3DXMATRIXA16 g_matView, g_matProj;
BOOL g_bMirror = TRUE;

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
    d3dpp.AutoDepthStencilFormat = D3DFMT_D24S8;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pDevice)))
        return E_FAIL;

    D3DCAPS9 caps;
    g_pDevice->GetDeviceCaps(&caps);
    if (caps.MaxUserClipPlanes < 1)
        return E_FAIL;
    if (FAILED(g_pDevice->CreateTexture(MIRROR_SIZE, MIRROR_SIZE, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8,
                                        D3DPOOL_DEFAULT, &g_pMirrorTexture, NULL)))
        return E_FAIL;
    g_pMirrorTexture->GetSurfaceLevel(0, &g_pMirrorSurface);
    if (FAILED(g_pDevice->CreateDepthStencilSurface(MIRROR_SIZE, MIRROR_SIZE, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, 0,
                                                    TRUE, &g_pMirrorDepth, NULL)))
        return E_FAIL;
    if (FAILED(D3DXCreateTeapot(g_pDevice, &g_pTeapot, NULL)))
        return E_FAIL;

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_POINT;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    light.Position = D3DXVECTOR3(-2.0f, 3.0f, -3.0f);
    light.Range = 30.0f;
    light.Attenuation0 = 1.0f;
    g_pDevice->SetLight(0, &light);
    g_pDevice->LightEnable(0, TRUE);
    g_pDevice->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(40, 40, 40));
    g_pDevice->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);

    D3DXMatrixLookAtLH(&g_matView, &D3DXVECTOR3(-1.5f, 1.8f, -4.5f), &D3DXVECTOR3(0.3f, 0.2f, MIRROR_Z),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&g_matProj, D3DX_PI / 3, (float)WIDTH / HEIGHT, 0.5f, 50.0f);
    return S_OK;
}

void SetMaterial(float r, float g, float b)
{
    D3DMATERIAL9 m;
    ZeroMemory(&m, sizeof(m));
    m.Diffuse.r = m.Ambient.r = r;
    m.Diffuse.g = m.Ambient.g = g;
    m.Diffuse.b = m.Ambient.b = b;
    m.Diffuse.a = 1.0f;
    m.Specular.r = m.Specular.g = m.Specular.b = 0.6f;
    m.Power = 20.0f;
    g_pDevice->SetMaterial(&m);
}

// The room and the teapot; `reflect` puts everything behind the mirror, as seen in it.
void DrawScene(const D3DXMATRIX &reflect)
{
    const WALLVERTEX floor[4] = { { -4, -1, -6, 0, 1, 0 }, { -4, -1, MIRROR_Z, 0, 1, 0 }, { 4, -1, -6, 0, 1, 0 },
                                  { 4, -1, MIRROR_Z, 0, 1, 0 } };
    g_pDevice->SetTransform(D3DTS_WORLD, &reflect);
    SetMaterial(0.35f, 0.5f, 0.35f);
    g_pDevice->SetFVF(D3DFVF_WALLVERTEX);
    g_pDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floor, sizeof(WALLVERTEX));

    D3DXMATRIXA16 spin, place, world;
    D3DXMatrixRotationY(&spin, timeGetTime() / 1500.0f);
    D3DXMatrixTranslation(&place, 0.0f, -0.25f, 0.3f);
    world = spin * place * reflect;
    g_pDevice->SetTransform(D3DTS_WORLD, &world);
    SetMaterial(0.9f, 0.55f, 0.2f);
    g_pDevice->SetRenderState(D3DRS_SPECULARENABLE, TRUE);
    g_pTeapot->DrawSubset(0);
    g_pDevice->SetRenderState(D3DRS_SPECULARENABLE, FALSE);
}

void DrawReflection()
{
    LPDIRECT3DSURFACE9 pBack = NULL, pDepth = NULL;
    g_pDevice->GetRenderTarget(0, &pBack);
    g_pDevice->GetDepthStencilSurface(&pDepth);
    g_pDevice->SetRenderTarget(0, g_pMirrorSurface);
    g_pDevice->SetDepthStencilSurface(g_pMirrorDepth);
    g_pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(20, 25, 45), 1.0f, 0);

    // Reflected in the mirror's plane (facing the room, -z); what was in front is now behind it,
    // and only that is kept: the clip plane (world space) z >= MIRROR_Z.
    D3DXPLANE mirror;
    D3DXPlaneFromPointNormal(&mirror, &D3DXVECTOR3(0.0f, 0.0f, MIRROR_Z), &D3DXVECTOR3(0.0f, 0.0f, -1.0f));
    D3DXMATRIXA16 reflect;
    D3DXMatrixReflect(&reflect, &mirror);
    const float keepBehind[4] = { 0.0f, 0.0f, 1.0f, -MIRROR_Z };
    g_pDevice->SetClipPlane(0, keepBehind);
    g_pDevice->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    g_pDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW); // a reflection turns the winding over
    if (SUCCEEDED(g_pDevice->BeginScene()))
    {
        DrawScene(reflect);
        g_pDevice->EndScene();
    }
    g_pDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
    g_pDevice->SetRenderState(D3DRS_CLIPPLANEENABLE, 0);

    g_pDevice->SetRenderTarget(0, pBack);
    g_pDevice->SetDepthStencilSurface(pDepth);
    SAFE_RELEASE(pBack);
    SAFE_RELEASE(pDepth);
}

void DrawMirror()
{
    const WALLVERTEX quad[4] = { { -2.6f, -0.95f, MIRROR_Z, 0, 0, -1 }, { -2.6f, 2.2f, MIRROR_Z, 0, 0, -1 },
                                 { 2.8f, -0.95f, MIRROR_Z, 0, 0, -1 }, { 2.8f, 2.2f, MIRROR_Z, 0, 0, -1 } };
    D3DXMATRIXA16 identity;
    D3DXMatrixIdentity(&identity);
    g_pDevice->SetTransform(D3DTS_WORLD, &identity);
    // Camera space -> clip space -> texture space: x/w, y/w from [-1, 1] to [0, 1], y down.
    D3DXMATRIXA16 bias(0.5f, 0.0f, 0.0f, 0.0f, 0.0f, -0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.5f, 0.5f, 0.0f, 1.0f);
    D3DXMATRIXA16 project = g_matProj * bias;
    g_pDevice->SetTransform(D3DTS_TEXTURE0, &project);
    g_pDevice->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    g_pDevice->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
    g_pDevice->SetTexture(0, g_pMirrorTexture);
    g_pDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    g_pDevice->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    g_pDevice->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
    g_pDevice->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
    g_pDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    g_pDevice->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
    g_pDevice->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP);
    g_pDevice->SetRenderState(D3DRS_LIGHTING, FALSE); // the glass tints what it reflects
    g_pDevice->SetRenderState(D3DRS_TEXTUREFACTOR, D3DCOLOR_XRGB(200, 215, 230));
    g_pDevice->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_TFACTOR);
    g_pDevice->SetFVF(D3DFVF_WALLVERTEX);
    g_pDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(WALLVERTEX));
    g_pDevice->SetRenderState(D3DRS_LIGHTING, TRUE);
    g_pDevice->SetTexture(0, NULL);
    g_pDevice->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 0);
    g_pDevice->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    g_pDevice->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_CURRENT);
}

void Render()
{
    g_pDevice->SetTransform(D3DTS_VIEW, &g_matView);
    g_pDevice->SetTransform(D3DTS_PROJECTION, &g_matProj);
    if (g_bMirror)
        DrawReflection();
    g_pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(20, 25, 45), 1.0f, 0);
    if (SUCCEEDED(g_pDevice->BeginScene()))
    {
        D3DXMATRIXA16 identity;
        D3DXMatrixIdentity(&identity);
        DrawScene(identity);
        if (g_bMirror)
            DrawMirror();
        g_pDevice->EndScene();
    }
    g_pDevice->Present(NULL, NULL, NULL, NULL);
}

void Cleanup()
{
    SAFE_RELEASE(g_pTeapot);
    SAFE_RELEASE(g_pMirrorDepth);
    SAFE_RELEASE(g_pMirrorSurface);
    SAFE_RELEASE(g_pMirrorTexture);
    SAFE_RELEASE(g_pDevice);
    SAFE_RELEASE(g_pD3D);
}

LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == 'M')
            g_bMirror = !g_bMirror;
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

INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR, INT)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, GetModuleHandle(NULL), NULL, NULL, NULL, NULL,
                      "MirrorRoom", NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow("MirrorRoom", "Mirror room", WS_OVERLAPPEDWINDOW, 100, 100, WIDTH, HEIGHT, NULL, NULL,
                             wc.hInstance, NULL);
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
            else if (g_pDevice)
                Render();
        }
    }
    else
        Cleanup();
    UnregisterClass("MirrorRoom", wc.hInstance);
    return 0;
}
