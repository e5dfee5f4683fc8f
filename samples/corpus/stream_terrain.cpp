// stream_terrain: a lit, textured height field fed from three vertex streams through a
// vertex declaration, the way engines split their vertex data: positions and normals that
// never change in stream 0, a colour layer rewritten with D3DLOCK_DISCARD in stream 1 when
// C picks another colouring (height bands, slope, none), texture coordinates in stream 2. A
// static array of D3DVERTEXELEMENT9 ending in D3DDECL_END(), SAFE_RELEASE, a class holding
// the resources, 32-bit indices, and T toggling the texture stage. Unicode.
#include <windows.h>
#include <mmsystem.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <math.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")
#pragma comment(lib, "winmm.lib")

#define SAFE_RELEASE(p) { if (p) { (p)->Release(); (p) = NULL; } }

static const int GRID = 33;          // vertices along a side
static const float CELL = 0.25f;     // world units between them
static const int WIDTH = 320, HEIGHT = 240;

struct GeometryVertex { D3DXVECTOR3 pos; D3DXVECTOR3 normal; };
struct TexVertex { float u, v; };

static const D3DVERTEXELEMENT9 g_TerrainDecl[] =
{
    { 0, 0,  D3DDECLTYPE_FLOAT3,   D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITION, 0 },
    { 0, 12, D3DDECLTYPE_FLOAT3,   D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_NORMAL,   0 },
    { 1, 0,  D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_COLOR,    0 },
    { 2, 0,  D3DDECLTYPE_FLOAT2,   D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_TEXCOORD, 0 },
    D3DDECL_END()
};

static float Height(float x, float z)
{
    return 0.9f * sinf(x * 0.9f) * cosf(z * 0.7f) + 0.35f * sinf(x * 2.3f + z * 1.7f);
}

class Terrain
{
public:
    Terrain() : m_pDecl(NULL), m_pGeometry(NULL), m_pColors(NULL), m_pTexCoords(NULL), m_pIB(NULL),
                m_pTexture(NULL), m_coloring(0) {}

    HRESULT Create(IDirect3DDevice9* pDevice)
    {
        HRESULT hr;
        if (FAILED(hr = pDevice->CreateVertexDeclaration(g_TerrainDecl, &m_pDecl)))
            return hr;

        const UINT count = GRID * GRID;
        if (FAILED(hr = pDevice->CreateVertexBuffer(count * sizeof(GeometryVertex), D3DUSAGE_WRITEONLY, 0,
                                                    D3DPOOL_MANAGED, &m_pGeometry, NULL)))
            return hr;
        GeometryVertex* pGeo;
        m_pGeometry->Lock(0, 0, (void**)&pGeo, 0);
        const float half = (GRID - 1) * CELL * 0.5f;
        for (int j = 0; j < GRID; ++j)
            for (int i = 0; i < GRID; ++i)
            {
                float x = i * CELL - half, z = j * CELL - half, e = 0.01f;
                GeometryVertex& v = pGeo[j * GRID + i];
                v.pos = D3DXVECTOR3(x, Height(x, z), z);
                D3DXVECTOR3 dx(2 * e, Height(x + e, z) - Height(x - e, z), 0.0f);
                D3DXVECTOR3 dz(0.0f, Height(x, z + e) - Height(x, z - e), 2 * e);
                D3DXVec3Cross(&v.normal, &dz, &dx);
                D3DXVec3Normalize(&v.normal, &v.normal);
                m_heights[j * GRID + i] = v.pos.y;
                m_slopes[j * GRID + i] = v.normal.y;
            }
        m_pGeometry->Unlock();

        if (FAILED(hr = pDevice->CreateVertexBuffer(count * sizeof(D3DCOLOR), D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY,
                                                    0, D3DPOOL_DEFAULT, &m_pColors, NULL)))
            return hr;
        Recolor();

        if (FAILED(hr = pDevice->CreateVertexBuffer(count * sizeof(TexVertex), D3DUSAGE_WRITEONLY, 0,
                                                    D3DPOOL_MANAGED, &m_pTexCoords, NULL)))
            return hr;
        TexVertex* pTex;
        m_pTexCoords->Lock(0, 0, (void**)&pTex, 0);
        for (int j = 0; j < GRID; ++j)
            for (int i = 0; i < GRID; ++i)
            {
                pTex[j * GRID + i].u = i / 4.0f;
                pTex[j * GRID + i].v = j / 4.0f;
            }
        m_pTexCoords->Unlock();

        const UINT indexCount = (GRID - 1) * (GRID - 1) * 6;
        if (FAILED(hr = pDevice->CreateIndexBuffer(indexCount * sizeof(DWORD), D3DUSAGE_WRITEONLY, D3DFMT_INDEX32,
                                                   D3DPOOL_MANAGED, &m_pIB, NULL)))
            return hr;
        DWORD* pIndex;
        m_pIB->Lock(0, 0, (void**)&pIndex, 0);
        for (int j = 0; j < GRID - 1; ++j)
            for (int i = 0; i < GRID - 1; ++i)
            {
                DWORD a = j * GRID + i, b = a + 1, c = a + GRID, d = c + 1;
                *pIndex++ = a; *pIndex++ = c; *pIndex++ = b;
                *pIndex++ = b; *pIndex++ = c; *pIndex++ = d;
            }
        m_pIB->Unlock();

        // A grass-and-stone pattern made by hand, 16 x 16.
        if (FAILED(hr = pDevice->CreateTexture(16, 16, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &m_pTexture, NULL)))
            return hr;
        D3DLOCKED_RECT lr;
        m_pTexture->LockRect(0, &lr, NULL, 0);
        for (int y = 0; y < 16; ++y)
        {
            DWORD* row = (DWORD*)((BYTE*)lr.pBits + y * lr.Pitch);
            for (int x = 0; x < 16; ++x)
            {
                int n = (x * 7 + y * 13 + (x * y) % 5) % 9;
                row[x] = ((x / 4 + y / 4) & 1) ? D3DCOLOR_XRGB(200 + n * 5, 200 + n * 5, 190)
                                               : D3DCOLOR_XRGB(150 + n * 8, 160 + n * 6, 140);
            }
        }
        m_pTexture->UnlockRect(0);
        return S_OK;
    }

    // Only the colour stream is written again; the other two stay as they are.
    void Recolor()
    {
        D3DCOLOR* pColor;
        if (FAILED(m_pColors->Lock(0, 0, (void**)&pColor, D3DLOCK_DISCARD)))
            return;
        for (int k = 0; k < GRID * GRID; ++k)
        {
            float h = m_heights[k];
            if (m_coloring == 0)
                pColor[k] = h > 0.6f ? D3DCOLOR_XRGB(240, 240, 250) : h > -0.2f ? D3DCOLOR_XRGB(90, 170, 70)
                                                                      : D3DCOLOR_XRGB(70, 110, 200);
            else if (m_coloring == 1)
            {
                BYTE s = (BYTE)(255 * m_slopes[k] * m_slopes[k]);
                pColor[k] = D3DCOLOR_XRGB(255 - s / 2, s, 80);
            }
            else
                pColor[k] = D3DCOLOR_XRGB(255, 255, 255);
        }
        m_pColors->Unlock();
    }

    void NextColoring() { m_coloring = (m_coloring + 1) % 3; Recolor(); }

    void Draw(IDirect3DDevice9* pDevice, bool textured)
    {
        pDevice->SetVertexDeclaration(m_pDecl);
        pDevice->SetStreamSource(0, m_pGeometry, 0, sizeof(GeometryVertex));
        pDevice->SetStreamSource(1, m_pColors, 0, sizeof(D3DCOLOR));
        pDevice->SetStreamSource(2, m_pTexCoords, 0, sizeof(TexVertex));
        pDevice->SetIndices(m_pIB);
        pDevice->SetTexture(0, textured ? m_pTexture : NULL);
        pDevice->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, GRID * GRID, 0, (GRID - 1) * (GRID - 1) * 2);
        pDevice->SetStreamSource(1, NULL, 0, 0);
        pDevice->SetStreamSource(2, NULL, 0, 0);
    }

    void Release()
    {
        SAFE_RELEASE(m_pTexture);
        SAFE_RELEASE(m_pIB);
        SAFE_RELEASE(m_pTexCoords);
        SAFE_RELEASE(m_pColors);
        SAFE_RELEASE(m_pGeometry);
        SAFE_RELEASE(m_pDecl);
    }

private:
    IDirect3DVertexDeclaration9* m_pDecl;
    IDirect3DVertexBuffer9* m_pGeometry;
    IDirect3DVertexBuffer9* m_pColors;
    IDirect3DVertexBuffer9* m_pTexCoords;
    IDirect3DIndexBuffer9* m_pIB;
    IDirect3DTexture9* m_pTexture;
    float m_heights[GRID * GRID];
    float m_slopes[GRID * GRID];
    int m_coloring;
};

static LPDIRECT3D9 g_pD3D = NULL;
static LPDIRECT3DDEVICE9 g_pd3dDevice = NULL;
static Terrain g_terrain;
static bool g_bTextured = true;

static HRESULT InitD3D(HWND hWnd)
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
                                    &d3dpp, &g_pd3dDevice)))
        return E_FAIL;

    D3DCAPS9 caps;
    g_pd3dDevice->GetDeviceCaps(&caps);
    if (caps.MaxStreams < 3)
    {
        MessageBox(hWnd, L"This device cannot read three vertex streams.", L"stream_terrain", MB_OK);
        return E_FAIL;
    }

    g_pd3dDevice->SetRenderState(D3DRS_LIGHTING, TRUE);
    g_pd3dDevice->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(60, 60, 70));
    g_pd3dDevice->SetRenderState(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1);
    g_pd3dDevice->SetRenderState(D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_COLOR1);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
    g_pd3dDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    D3DXVECTOR3 dir(-0.5f, -1.0f, 0.4f);
    D3DXVec3Normalize((D3DXVECTOR3*)&light.Direction, &dir);
    g_pd3dDevice->SetLight(0, &light);
    g_pd3dDevice->LightEnable(0, TRUE);

    return g_terrain.Create(g_pd3dDevice);
}

static void Render()
{
    g_pd3dDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(120, 150, 200), 1.0f, 0);
    if (SUCCEEDED(g_pd3dDevice->BeginScene()))
    {
        D3DXMATRIXA16 matWorld;
        D3DXMatrixRotationY(&matWorld, timeGetTime() / 2000.0f);
        g_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
        D3DXMATRIXA16 matView;
        D3DXMatrixLookAtLH(&matView, &D3DXVECTOR3(0.0f, 4.5f, -7.5f), &D3DXVECTOR3(0.0f, -0.5f, 0.0f),
                           &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
        g_pd3dDevice->SetTransform(D3DTS_VIEW, &matView);
        D3DXMATRIXA16 matProj;
        D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, (float)WIDTH / HEIGHT, 0.5f, 50.0f);
        g_pd3dDevice->SetTransform(D3DTS_PROJECTION, &matProj);

        g_terrain.Draw(g_pd3dDevice, g_bTextured);
        g_pd3dDevice->EndScene();
    }
    g_pd3dDevice->Present(NULL, NULL, NULL, NULL);
}

static LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == 'C')
            g_terrain.NextColoring();
        else if (wParam == 'T')
            g_bTextured = !g_bTextured;
        else if (wParam == VK_ESCAPE)
            DestroyWindow(hWnd);
        return 0;
    case WM_DESTROY:
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

INT WINAPI wWinMain(HINSTANCE hInst, HINSTANCE, LPWSTR, INT)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, GetModuleHandle(NULL), NULL, NULL, NULL, NULL,
                      L"StreamTerrain", NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow(L"StreamTerrain", L"Three vertex streams", WS_OVERLAPPEDWINDOW, 100, 100, WIDTH, HEIGHT,
                             NULL, NULL, wc.hInstance, NULL);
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
    g_terrain.Release();
    SAFE_RELEASE(g_pd3dDevice);
    SAFE_RELEASE(g_pD3D);
    UnregisterClass(L"StreamTerrain", wc.hInstance);
    return 0;
}
