// env_teapot: the environment-mapped teapot of the D3D9 books. A cube map loaded with
// D3DXCreateCubeTextureFromFileEx (looked for beside the program, then in ..\media) is drawn
// as a sky box around the camera (a cube whose positions are its texture coordinates,
// D3DFVF_TEXCOORDSIZE3) and reflected by a lit teapot: D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR,
// turned back into world space by the inverse view rotation in D3DTS_TEXTURE0 with
// D3DTTFF_COUNT3, and modulated with the lit colour. The camera orbits; E toggles the
// reflection, N shows the camera-space normal instead. Unicode, wWinMain, StringCchPrintf.
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <strsafe.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")

#define SAFE_RELEASE(p) { if (p) { (p)->Release(); (p) = NULL; } }

struct SKYVERTEX { FLOAT x, y, z, u, v, w; };
#define D3DFVF_SKYVERTEX (D3DFVF_XYZ | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0))

LPDIRECT3D9 g_pD3D = NULL;
LPDIRECT3DDEVICE9 g_pd3dDevice = NULL;
LPDIRECT3DCUBETEXTURE9 g_pEnvMap = NULL;
LPDIRECT3DVERTEXBUFFER9 g_pSkyVB = NULL;
LPDIRECT3DINDEXBUFFER9 g_pSkyIB = NULL;
LPD3DXMESH g_pTeapot = NULL;
BOOL g_bReflect = TRUE, g_bNormals = FALSE;
FLOAT g_fTime = 0.0f;

HRESULT LoadEnvironment()
{
    const WCHAR *dirs[] = { L"", L"..\\media\\" };
    for (int i = 0; i < 2; i++)
    {
        WCHAR szPath[MAX_PATH];
        StringCchPrintf(szPath, MAX_PATH, L"%ssky_cube.dds", dirs[i]);
        if (SUCCEEDED(D3DXCreateCubeTextureFromFileEx(g_pd3dDevice, szPath, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                                      D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_FILTER_LINEAR,
                                                      D3DX_FILTER_BOX, 0, NULL, NULL, &g_pEnvMap)))
            return S_OK;
    }
    MessageBox(NULL, L"Could not find sky_cube.dds", L"EnvTeapot.exe", MB_OK);
    return E_FAIL;
}

HRESULT InitGeometry()
{
    if (FAILED(LoadEnvironment()))
        return E_FAIL;
    if (FAILED(D3DXCreateTeapot(g_pd3dDevice, &g_pTeapot, NULL)))
        return E_FAIL;

    // The sky box: a cube's eight corners, its positions its directions into the cube map.
    if (FAILED(g_pd3dDevice->CreateVertexBuffer(8 * sizeof(SKYVERTEX), D3DUSAGE_WRITEONLY, D3DFVF_SKYVERTEX,
                                                D3DPOOL_MANAGED, &g_pSkyVB, NULL)))
        return E_FAIL;
    SKYVERTEX *pV;
    g_pSkyVB->Lock(0, 0, (void **)&pV, 0);
    for (int i = 0; i < 8; i++)
    {
        pV[i].x = pV[i].u = (i & 1) ? 10.0f : -10.0f;
        pV[i].y = pV[i].v = (i & 2) ? 10.0f : -10.0f;
        pV[i].z = pV[i].w = (i & 4) ? 10.0f : -10.0f;
    }
    g_pSkyVB->Unlock();
    const WORD faces[36] = { 0, 2, 1, 1, 2, 3,  4, 5, 6, 5, 7, 6,  0, 1, 4, 1, 5, 4,
                             2, 6, 3, 3, 6, 7,  0, 4, 2, 2, 4, 6,  1, 3, 5, 3, 7, 5 };
    if (FAILED(g_pd3dDevice->CreateIndexBuffer(sizeof(faces), D3DUSAGE_WRITEONLY, D3DFMT_INDEX16, D3DPOOL_MANAGED,
                                               &g_pSkyIB, NULL)))
        return E_FAIL;
    VOID *pI;
    g_pSkyIB->Lock(0, 0, &pI, 0);
    memcpy(pI, faces, sizeof(faces));
    g_pSkyIB->Unlock();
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
    d3dpp.EnableAutoDepthStencil = TRUE;
    d3dpp.AutoDepthStencilFormat = D3DFMT_D16;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pd3dDevice)))
        return E_FAIL;
    D3DCAPS9 caps;
    g_pd3dDevice->GetDeviceCaps(&caps);
    if (!(caps.TextureCaps & D3DPTEXTURECAPS_CUBEMAP))
    {
        MessageBox(NULL, L"The device has no cube maps", L"EnvTeapot.exe", MB_OK);
        return E_FAIL;
    }

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    D3DXVec3Normalize((D3DXVECTOR3 *)&light.Direction, &D3DXVECTOR3(-0.5f, -0.6f, 0.7f));
    g_pd3dDevice->SetLight(0, &light);
    g_pd3dDevice->LightEnable(0, TRUE);
    g_pd3dDevice->SetRenderState(D3DRS_AMBIENT, 0x00404040);
    g_pd3dDevice->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP);
    return S_OK;
}

VOID Cleanup()
{
    SAFE_RELEASE(g_pTeapot);
    SAFE_RELEASE(g_pSkyIB);
    SAFE_RELEASE(g_pSkyVB);
    SAFE_RELEASE(g_pEnvMap);
    SAFE_RELEASE(g_pd3dDevice);
    SAFE_RELEASE(g_pD3D);
}

VOID Render()
{
    g_fTime += 0.04f;
    D3DXVECTOR3 vEye(4.0f * sinf(g_fTime * 0.5f), 1.2f, -4.0f * cosf(g_fTime * 0.5f));
    D3DXMATRIXA16 matView, matProj, matWorld;
    D3DXMatrixLookAtLH(&matView, &vEye, &D3DXVECTOR3(0.0f, 0.0f, 0.0f), &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, 4.0f / 3.0f, 0.5f, 100.0f);
    g_pd3dDevice->SetTransform(D3DTS_VIEW, &matView);
    g_pd3dDevice->SetTransform(D3DTS_PROJECTION, &matProj);

    g_pd3dDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 0), 1.0f, 0);
    if (SUCCEEDED(g_pd3dDevice->BeginScene()))
    {
        // The sky: centred on the eye, unlit, without depth.
        D3DXMatrixTranslation(&matWorld, vEye.x, vEye.y, vEye.z);
        g_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
        g_pd3dDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
        g_pd3dDevice->SetRenderState(D3DRS_ZWRITEENABLE, FALSE);
        g_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        g_pd3dDevice->SetTexture(0, g_pEnvMap);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        g_pd3dDevice->SetStreamSource(0, g_pSkyVB, 0, sizeof(SKYVERTEX));
        g_pd3dDevice->SetIndices(g_pSkyIB);
        g_pd3dDevice->SetFVF(D3DFVF_SKYVERTEX);
        g_pd3dDevice->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 8, 0, 12);
        g_pd3dDevice->SetRenderState(D3DRS_ZWRITEENABLE, TRUE);
        g_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);

        // The teapot, lit, reflecting the sky: camera-space reflections back to world space.
        D3DMATERIAL9 mtrl;
        ZeroMemory(&mtrl, sizeof(mtrl));
        mtrl.Diffuse.r = 0.9f; mtrl.Diffuse.g = 0.85f; mtrl.Diffuse.b = 0.75f; mtrl.Diffuse.a = 1.0f;
        mtrl.Ambient = mtrl.Diffuse;
        g_pd3dDevice->SetMaterial(&mtrl);
        D3DXMatrixRotationY(&matWorld, g_fTime * 0.3f);
        g_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
        g_pd3dDevice->SetRenderState(D3DRS_LIGHTING, TRUE);
        D3DXMATRIXA16 matInvView;
        D3DXMatrixInverse(&matInvView, NULL, &matView);
        matInvView._41 = matInvView._42 = matInvView._43 = 0.0f; // directions: no translation
        g_pd3dDevice->SetTransform(D3DTS_TEXTURE0, &matInvView);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX,
                                           g_bNormals ? D3DTSS_TCI_CAMERASPACENORMAL
                                                      : D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        if (!g_bReflect)
            g_pd3dDevice->SetTexture(0, NULL);
        g_pTeapot->DrawSubset(0);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 0);
        g_pd3dDevice->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
        g_pd3dDevice->SetTexture(0, NULL);
        g_pd3dDevice->EndScene();
    }
    g_pd3dDevice->Present(NULL, NULL, NULL, NULL);
}

LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == 'E')
            g_bReflect = !g_bReflect;
        else if (wParam == 'N')
            g_bNormals = !g_bNormals;
        else if (wParam == VK_ESCAPE)
            PostQuitMessage(0);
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
                      LoadCursor(NULL, IDC_ARROW), (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, L"EnvTeapot", NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow(L"EnvTeapot", L"Environment-mapped teapot", WS_OVERLAPPEDWINDOW, 100, 100, 320, 240,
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
    UnregisterClass(L"EnvTeapot", wc.hInstance);
    return 0;
}
