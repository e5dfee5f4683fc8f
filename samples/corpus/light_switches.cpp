// light_switches: a textbook lighting exercise. A lit sphere and floor under a directional,
// a point and a spot light; F1, F2 and F3 switch them on and off, F4 turns specular on.
// Unicode build (wWinMain, L"strings"), QueryPerformanceCounter timing, the frame rate in
// the title bar through StringCchPrintf and SetWindowText, as programs without a font do.
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#pragma warning(disable : 4996)
#include <strsafe.h>
#pragma warning(default : 4996)

static IDirect3D9* g_d3d = NULL;
static IDirect3DDevice9* g_device = NULL;
static IDirect3DVertexBuffer9* g_sphereVB = NULL;
static IDirect3DIndexBuffer9* g_sphereIB = NULL;
static IDirect3DVertexBuffer9* g_floorVB = NULL;
static BOOL g_lightOn[3] = { TRUE, FALSE, FALSE };
static BOOL g_specular = FALSE;
static UINT g_sphereVerts = 0, g_sphereTris = 0;
static const int kRings = 16, kSegments = 24, kFloorCells = 8;

struct LitVertex
{
    D3DXVECTOR3 pos;
    D3DXVECTOR3 normal;
};
#define LITVERTEX_FVF (D3DFVF_XYZ | D3DFVF_NORMAL)

static HRESULT CreateSphere()
{
    g_sphereVerts = (kRings + 1) * (kSegments + 1);
    g_sphereTris = kRings * kSegments * 2;
    if (FAILED(g_device->CreateVertexBuffer(g_sphereVerts * sizeof(LitVertex), D3DUSAGE_WRITEONLY, LITVERTEX_FVF,
                                            D3DPOOL_MANAGED, &g_sphereVB, NULL)))
        return E_FAIL;
    LitVertex* v = NULL;
    g_sphereVB->Lock(0, 0, (void**)&v, 0);
    for (int r = 0; r <= kRings; ++r)
    {
        float phi = D3DX_PI * r / kRings;
        for (int s = 0; s <= kSegments; ++s)
        {
            float theta = 2.0f * D3DX_PI * s / kSegments;
            D3DXVECTOR3 n(sinf(phi) * cosf(theta), cosf(phi), sinf(phi) * sinf(theta));
            v->normal = n;
            v->pos = n * 1.2f + D3DXVECTOR3(0.0f, 1.2f, 0.0f);
            ++v;
        }
    }
    g_sphereVB->Unlock();

    if (FAILED(g_device->CreateIndexBuffer(g_sphereTris * 3 * sizeof(WORD), D3DUSAGE_WRITEONLY, D3DFMT_INDEX16,
                                           D3DPOOL_MANAGED, &g_sphereIB, NULL)))
        return E_FAIL;
    WORD* idx = NULL;
    g_sphereIB->Lock(0, 0, (void**)&idx, 0);
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < kSegments; ++s)
        {
            WORD a = (WORD)(r * (kSegments + 1) + s), b = (WORD)(a + kSegments + 1);
            *idx++ = a; *idx++ = (WORD)(a + 1); *idx++ = b;
            *idx++ = b; *idx++ = (WORD)(a + 1); *idx++ = (WORD)(b + 1);
        }
    g_sphereIB->Unlock();
    return S_OK;
}

// The floor as a grid of small quads, so that the point and spot lights show their falloff.
static HRESULT CreateFloor()
{
    const UINT count = kFloorCells * kFloorCells * 6;
    if (FAILED(g_device->CreateVertexBuffer(count * sizeof(LitVertex), D3DUSAGE_WRITEONLY, LITVERTEX_FVF,
                                            D3DPOOL_MANAGED, &g_floorVB, NULL)))
        return E_FAIL;
    LitVertex* v = NULL;
    g_floorVB->Lock(0, 0, (void**)&v, 0);
    const float size = 8.0f / kFloorCells;
    for (int z = 0; z < kFloorCells; ++z)
        for (int x = 0; x < kFloorCells; ++x)
        {
            float x0 = -4.0f + x * size, z0 = -4.0f + z * size;
            D3DXVECTOR3 c[6] = { D3DXVECTOR3(x0, 0, z0), D3DXVECTOR3(x0, 0, z0 + size), D3DXVECTOR3(x0 + size, 0, z0),
                                 D3DXVECTOR3(x0 + size, 0, z0), D3DXVECTOR3(x0, 0, z0 + size),
                                 D3DXVECTOR3(x0 + size, 0, z0 + size) };
            for (int i = 0; i < 6; ++i, ++v)
            {
                v->pos = c[i];
                v->normal = D3DXVECTOR3(0.0f, 1.0f, 0.0f);
            }
        }
    g_floorVB->Unlock();
    return S_OK;
}

static void SetupLights()
{
    D3DLIGHT9 sun;
    ZeroMemory(&sun, sizeof(sun));
    sun.Type = D3DLIGHT_DIRECTIONAL;
    sun.Diffuse = D3DXCOLOR(0.9f, 0.9f, 0.8f, 1.0f);
    sun.Specular = D3DXCOLOR(1.0f, 1.0f, 1.0f, 1.0f);
    D3DXVec3Normalize((D3DXVECTOR3*)&sun.Direction, &D3DXVECTOR3(-1.0f, -2.0f, 1.0f));
    g_device->SetLight(0, &sun);

    D3DLIGHT9 bulb;
    ZeroMemory(&bulb, sizeof(bulb));
    bulb.Type = D3DLIGHT_POINT;
    bulb.Diffuse = D3DXCOLOR(1.0f, 0.4f, 0.2f, 1.0f);
    bulb.Specular = D3DXCOLOR(1.0f, 0.8f, 0.6f, 1.0f);
    bulb.Position = D3DXVECTOR3(2.5f, 1.5f, -1.5f);
    bulb.Range = 8.0f;
    bulb.Attenuation0 = 0.2f;
    bulb.Attenuation1 = 0.3f;
    g_device->SetLight(1, &bulb);

    D3DLIGHT9 spot;
    ZeroMemory(&spot, sizeof(spot));
    spot.Type = D3DLIGHT_SPOT;
    spot.Diffuse = D3DXCOLOR(0.3f, 0.6f, 1.0f, 1.0f);
    spot.Position = D3DXVECTOR3(-2.0f, 5.0f, -2.0f);
    D3DXVec3Normalize((D3DXVECTOR3*)&spot.Direction, &D3DXVECTOR3(0.5f, -1.0f, 0.5f));
    spot.Range = 20.0f;
    spot.Attenuation0 = 1.0f;
    spot.Theta = D3DXToRadian(20.0f);
    spot.Phi = D3DXToRadian(40.0f);
    spot.Falloff = 1.0f;
    g_device->SetLight(2, &spot);
    g_device->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(30, 30, 30));
}

static HRESULT InitDevice(HWND hWnd)
{
    g_d3d = Direct3DCreate9(D3D_SDK_VERSION);
    if (!g_d3d)
        return E_FAIL;
    D3DPRESENT_PARAMETERS pp;
    ZeroMemory(&pp, sizeof(pp));
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferFormat = D3DFMT_UNKNOWN;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    pp.PresentationInterval = D3DPRESENT_INTERVAL_IMMEDIATE;
    if (FAILED(g_d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                   &pp, &g_device)))
        return E_FAIL;
    if (FAILED(CreateSphere()) || FAILED(CreateFloor()))
        return E_FAIL;
    SetupLights();
    g_device->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);
    return S_OK;
}

static void Render(float seconds)
{
    g_device->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(10, 10, 30), 1.0f, 0);
    if (FAILED(g_device->BeginScene()))
        return;
    for (DWORD i = 0; i < 3; ++i)
        g_device->LightEnable(i, g_lightOn[i]);
    g_device->SetRenderState(D3DRS_SPECULARENABLE, g_specular);

    D3DXMATRIX view, proj, world;
    float eyeAngle = seconds * 0.5f;
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(7.0f * sinf(eyeAngle), 4.0f, -7.0f * cosf(eyeAngle)),
                       &D3DXVECTOR3(0.0f, 0.8f, 0.0f), &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, 4.0f / 3.0f, 0.5f, 50.0f);
    g_device->SetTransform(D3DTS_VIEW, &view);
    g_device->SetTransform(D3DTS_PROJECTION, &proj);
    D3DXMatrixIdentity(&world);
    g_device->SetTransform(D3DTS_WORLD, &world);

    D3DMATERIAL9 m;
    ZeroMemory(&m, sizeof(m));
    m.Diffuse = m.Ambient = D3DXCOLOR(0.8f, 0.8f, 0.8f, 1.0f);
    m.Specular = D3DXCOLOR(1.0f, 1.0f, 1.0f, 1.0f);
    m.Power = 24.0f;
    g_device->SetMaterial(&m);
    g_device->SetFVF(LITVERTEX_FVF);
    g_device->SetStreamSource(0, g_floorVB, 0, sizeof(LitVertex));
    g_device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, kFloorCells * kFloorCells * 2);

    m.Diffuse = m.Ambient = D3DXCOLOR(0.9f, 0.85f, 0.2f, 1.0f);
    g_device->SetMaterial(&m);
    g_device->SetStreamSource(0, g_sphereVB, 0, sizeof(LitVertex));
    g_device->SetIndices(g_sphereIB);
    g_device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, g_sphereVerts, 0, g_sphereTris);

    g_device->EndScene();
    g_device->Present(NULL, NULL, NULL, NULL);
}

static void Cleanup()
{
    if (g_floorVB) g_floorVB->Release();
    if (g_sphereIB) g_sphereIB->Release();
    if (g_sphereVB) g_sphereVB->Release();
    if (g_device) g_device->Release();
    if (g_d3d) g_d3d->Release();
}

static LRESULT WINAPI LightsProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        switch (wParam)
        {
        case VK_F1: g_lightOn[0] = !g_lightOn[0]; break;
        case VK_F2: g_lightOn[1] = !g_lightOn[1]; break;
        case VK_F3: g_lightOn[2] = !g_lightOn[2]; break;
        case VK_F4: g_specular = !g_specular; break;
        case VK_ESCAPE: DestroyWindow(hWnd); break;
        }
        return 0;
    case WM_DESTROY:
        Cleanup();
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

int WINAPI wWinMain(HINSTANCE hInst, HINSTANCE, LPWSTR, int)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, LightsProc, 0, 0, hInst, LoadIcon(NULL, IDI_APPLICATION),
                      LoadCursor(NULL, IDC_ARROW), (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, L"LightSwitches", NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow(L"LightSwitches", L"Light switches", WS_OVERLAPPEDWINDOW, 100, 100, 320, 240, NULL,
                             NULL, hInst, NULL);
    if (FAILED(InitDevice(hWnd)))
    {
        MessageBox(hWnd, L"Direct3D could not start", L"Light switches", MB_ICONERROR | MB_OK);
        return 1;
    }
    ShowWindow(hWnd, SW_SHOWDEFAULT);
    UpdateWindow(hWnd);

    LARGE_INTEGER frequency, start, now, lastTitle;
    QueryPerformanceFrequency(&frequency);
    QueryPerformanceCounter(&start);
    lastTitle = start;
    int framesSinceTitle = 0;
    MSG msg;
    ZeroMemory(&msg, sizeof(msg));
    while (msg.message != WM_QUIT)
    {
        if (PeekMessage(&msg, NULL, 0U, 0U, PM_REMOVE))
        {
            TranslateMessage(&msg);
            DispatchMessage(&msg);
            continue;
        }
        QueryPerformanceCounter(&now);
        Render((float)(now.QuadPart - start.QuadPart) / (float)frequency.QuadPart);
        ++framesSinceTitle;
        double elapsed = (double)(now.QuadPart - lastTitle.QuadPart) / (double)frequency.QuadPart;
        if (elapsed >= 0.25)
        {
            WCHAR title[128];
            StringCchPrintf(title, 128, L"Light switches - %.1f fps - lights %s %s %s", framesSinceTitle / elapsed,
                            g_lightOn[0] ? L"sun" : L"-", g_lightOn[1] ? L"bulb" : L"-", g_lightOn[2] ? L"spot" : L"-");
            SetWindowText(hWnd, title);
            framesSinceTitle = 0;
            lastTitle = now;
        }
    }
    UnregisterClass(L"LightSwitches", hInst);
    return 0;
}
