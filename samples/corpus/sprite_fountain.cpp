// sprite_fountain: the point-sprite particle demo of the D3D9 books: a dynamic
// D3DUSAGE_POINTS vertex buffer refilled with D3DLOCK_DISCARD each frame, D3DFVF_PSIZE per
// particle, D3DRS_POINTSPRITEENABLE and POINTSCALEENABLE (A = 0, B = 0, C = 1: sizes fall off
// with distance), a round glow texture made with LockRect, additive blending with the depth
// writes off, over a lit floor quad. Its own random generator (so runs repeat); P pauses.
// The float render states go in through the *((DWORD*)&f) idiom. Unicode.
#include <windows.h>
#include <mmsystem.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <math.h>

#pragma comment(lib, "d3d9.lib")
#pragma comment(lib, "d3dx9.lib")
#pragma comment(lib, "winmm.lib")

#define NUM_PARTICLES 600

struct POINTVERTEX
{
    D3DXVECTOR3 v;
    FLOAT size;
    D3DCOLOR color;
};
#define D3DFVF_POINTVERTEX (D3DFVF_XYZ | D3DFVF_PSIZE | D3DFVF_DIFFUSE)

struct FLOORVERTEX
{
    FLOAT x, y, z, nx, ny, nz;
};
#define D3DFVF_FLOORVERTEX (D3DFVF_XYZ | D3DFVF_NORMAL)

struct PARTICLE
{
    D3DXVECTOR3 pos, vel;
    float age, life;
};

static LPDIRECT3D9 g_pD3D;
static LPDIRECT3DDEVICE9 g_pd3dDevice;
static LPDIRECT3DVERTEXBUFFER9 g_pParticleVB;
static LPDIRECT3DTEXTURE9 g_pGlow;
static PARTICLE g_particles[NUM_PARTICLES];
static unsigned int g_seed = 2024u;
static bool g_bPaused = false;
static DWORD g_lastTime;

inline DWORD FtoDW(FLOAT f) { return *((DWORD*)&f); }

static float Rand01()
{
    g_seed = g_seed * 1103515245u + 12345u;
    return ((g_seed >> 8) & 0xFFFF) / 65535.0f;
}

static void Emit(PARTICLE& p)
{
    float a = Rand01() * 2.0f * D3DX_PI, r = 0.8f + Rand01() * 1.4f;
    p.pos = D3DXVECTOR3(0.0f, 0.0f, 0.0f);
    p.vel = D3DXVECTOR3(r * cosf(a), 5.5f + Rand01() * 1.0f, r * sinf(a));
    p.age = 0.0f;
    p.life = 1.8f + Rand01() * 0.4f;
}

static HRESULT CreateGlowTexture()
{
    if (FAILED(g_pd3dDevice->CreateTexture(32, 32, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &g_pGlow, NULL)))
        return E_FAIL;
    D3DLOCKED_RECT lr;
    g_pGlow->LockRect(0, &lr, NULL, 0);
    for (int y = 0; y < 32; y++)
    {
        DWORD* row = (DWORD*)((BYTE*)lr.pBits + y * lr.Pitch);
        for (int x = 0; x < 32; x++)
        {
            float dx = (x - 15.5f) / 15.5f, dy = (y - 15.5f) / 15.5f;
            float i = 1.0f - sqrtf(dx * dx + dy * dy);
            if (i < 0.0f)
                i = 0.0f;
            BYTE b = (BYTE)(255.0f * i * i);
            row[x] = D3DCOLOR_ARGB(b, b, b, b);
        }
    }
    g_pGlow->UnlockRect(0);
    return S_OK;
}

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
    d3dpp.AutoDepthStencilFormat = D3DFMT_D16;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pd3dDevice)))
        return E_FAIL;
    if (FAILED(g_pd3dDevice->CreateVertexBuffer(NUM_PARTICLES * sizeof(POINTVERTEX),
                                                D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY | D3DUSAGE_POINTS,
                                                D3DFVF_POINTVERTEX, D3DPOOL_DEFAULT, &g_pParticleVB, NULL)))
        return E_FAIL;
    if (FAILED(CreateGlowTexture()))
        return E_FAIL;
    for (int i = 0; i < NUM_PARTICLES; i++)
    {
        Emit(g_particles[i]);
        g_particles[i].age = Rand01() * g_particles[i].life; // already under way
    }

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 0.8f;
    light.Direction = D3DXVECTOR3(0.2f, -1.0f, 0.3f);
    g_pd3dDevice->SetLight(0, &light);
    g_pd3dDevice->LightEnable(0, TRUE);
    D3DMATERIAL9 mtrl;
    ZeroMemory(&mtrl, sizeof(mtrl));
    mtrl.Diffuse.r = 0.3f, mtrl.Diffuse.g = 0.35f, mtrl.Diffuse.b = 0.45f, mtrl.Diffuse.a = 1.0f;
    g_pd3dDevice->SetMaterial(&mtrl);

    D3DXMATRIXA16 matView, matProj;
    D3DXMatrixLookAtLH(&matView, &D3DXVECTOR3(0.0f, 3.0f, -9.0f), &D3DXVECTOR3(0.0f, 2.5f, 0.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    g_pd3dDevice->SetTransform(D3DTS_VIEW, &matView);
    D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, 4.0f / 3.0f, 1.0f, 100.0f);
    g_pd3dDevice->SetTransform(D3DTS_PROJECTION, &matProj);
    g_lastTime = timeGetTime();
    return S_OK;
}

static void Update(float dt)
{
    for (int i = 0; i < NUM_PARTICLES; i++)
    {
        PARTICLE& p = g_particles[i];
        p.age += dt;
        if (p.age >= p.life)
            Emit(p);
        p.vel.y -= 5.5f * dt;
        p.pos += p.vel * dt;
    }
}

static void DrawParticles()
{
    POINTVERTEX* v;
    if (FAILED(g_pParticleVB->Lock(0, 0, (void**)&v, D3DLOCK_DISCARD)))
        return;
    for (int i = 0; i < NUM_PARTICLES; i++)
    {
        const PARTICLE& p = g_particles[i];
        float t = p.age / p.life;
        v[i].v = p.pos;
        v[i].size = 0.2f + 0.25f * t; // world units: POINTSCALE_C = 1 divides by the distance
        BYTE fade = (BYTE)(255.0f * (1.0f - t));
        v[i].color = D3DCOLOR_ARGB(fade, fade, (BYTE)(fade * (0.5f + 0.5f * t)), (BYTE)(fade * t));
    }
    g_pParticleVB->Unlock();

    g_pd3dDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    g_pd3dDevice->SetRenderState(D3DRS_ZWRITEENABLE, FALSE);
    g_pd3dDevice->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    g_pd3dDevice->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE);
    g_pd3dDevice->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
    g_pd3dDevice->SetRenderState(D3DRS_POINTSPRITEENABLE, TRUE);
    g_pd3dDevice->SetRenderState(D3DRS_POINTSCALEENABLE, TRUE);
    g_pd3dDevice->SetRenderState(D3DRS_POINTSIZE_MIN, FtoDW(1.0f));
    g_pd3dDevice->SetRenderState(D3DRS_POINTSCALE_A, FtoDW(0.0f));
    g_pd3dDevice->SetRenderState(D3DRS_POINTSCALE_B, FtoDW(0.0f));
    g_pd3dDevice->SetRenderState(D3DRS_POINTSCALE_C, FtoDW(1.0f));
    g_pd3dDevice->SetTexture(0, g_pGlow);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    g_pd3dDevice->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
    g_pd3dDevice->SetStreamSource(0, g_pParticleVB, 0, sizeof(POINTVERTEX));
    g_pd3dDevice->SetFVF(D3DFVF_POINTVERTEX);
    g_pd3dDevice->DrawPrimitive(D3DPT_POINTLIST, 0, NUM_PARTICLES);

    g_pd3dDevice->SetRenderState(D3DRS_POINTSPRITEENABLE, FALSE);
    g_pd3dDevice->SetRenderState(D3DRS_POINTSCALEENABLE, FALSE);
    g_pd3dDevice->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
    g_pd3dDevice->SetRenderState(D3DRS_ZWRITEENABLE, TRUE);
    g_pd3dDevice->SetRenderState(D3DRS_LIGHTING, TRUE);
    g_pd3dDevice->SetTexture(0, NULL);
}

static void Render()
{
    DWORD now = timeGetTime();
    float dt = (now - g_lastTime) / 1000.0f;
    g_lastTime = now;
    if (!g_bPaused)
        Update(dt > 0.1f ? 0.1f : dt);

    g_pd3dDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(8, 8, 24), 1.0f, 0);
    if (SUCCEEDED(g_pd3dDevice->BeginScene()))
    {
        D3DXMATRIXA16 matWorld;
        D3DXMatrixIdentity(&matWorld);
        g_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
        FLOORVERTEX floor[4] = { { -6, 0, -6, 0, 1, 0 }, { -6, 0, 6, 0, 1, 0 }, { 6, 0, -6, 0, 1, 0 }, { 6, 0, 6, 0, 1, 0 } };
        g_pd3dDevice->SetFVF(D3DFVF_FLOORVERTEX);
        g_pd3dDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floor, sizeof(FLOORVERTEX));
        DrawParticles();
        g_pd3dDevice->EndScene();
    }
    g_pd3dDevice->Present(NULL, NULL, NULL, NULL);
}

static LRESULT WINAPI MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_CHAR:
        if (wParam == 'p' || wParam == 'P')
            g_bPaused = !g_bPaused;
        return 0;
    case WM_KEYDOWN:
        if (wParam == VK_ESCAPE)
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
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, hInst, NULL, NULL, NULL, NULL, L"SpriteFountain",
                      NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow(L"SpriteFountain", L"Point sprite fountain", WS_OVERLAPPEDWINDOW, 100, 100, 320, 240, NULL,
                             NULL, hInst, NULL);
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
    if (g_pGlow) g_pGlow->Release();
    if (g_pParticleVB) g_pParticleVB->Release();
    if (g_pd3dDevice) g_pd3dDevice->Release();
    if (g_pD3D) g_pD3D->Release();
    UnregisterClass(L"SpriteFountain", hInst);
    return 0;
}
