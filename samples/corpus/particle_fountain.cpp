// particle_fountain: a fountain of additive, alpha-blended sprites drawn as pre-transformed
// quads with one DrawPrimitiveUP call a frame, moved by a fixed-step simulation from a small
// random generator of its own (so every run draws the same frames). Space pauses, B switches
// the blend between additive and SRCALPHA/INVSRCALPHA. timeBeginPeriod as games call it.
#include <windows.h>
#include <mmsystem.h>
#include <d3d9.h>
#include <math.h>

#define MAX_PARTICLES 400
#define WIDTH 320
#define HEIGHT 240

struct Particle { float x, y, vx, vy, life; };
struct SpriteVertex { float x, y, z, rhw; D3DCOLOR color; };

static Particle g_particles[MAX_PARTICLES];
static SpriteVertex g_quads[MAX_PARTICLES * 6];
static IDirect3D9* g_d3d;
static IDirect3DDevice9* g_dev;
static bool g_paused = false, g_additive = true;
static unsigned int g_seed = 12345u;

static float Random01()
{
    g_seed = g_seed * 1664525u + 1013904223u;
    return (g_seed >> 8) / 16777216.0f;
}

static void Spawn(Particle& p)
{
    p.x = WIDTH * 0.5f + (Random01() - 0.5f) * 6.0f;
    p.y = HEIGHT - 20.0f;
    p.vx = (Random01() - 0.5f) * 60.0f;
    p.vy = -140.0f - Random01() * 60.0f;
    p.life = 1.0f + Random01() * 1.5f;
}

static void Step(float dt)
{
    for (int i = 0; i < MAX_PARTICLES; ++i)
    {
        Particle& p = g_particles[i];
        p.life -= dt;
        if (p.life <= 0.0f)
            Spawn(p);
        p.vy += 120.0f * dt;
        p.x += p.vx * dt;
        p.y += p.vy * dt;
    }
}

static void Draw()
{
    int n = 0;
    for (int i = 0; i < MAX_PARTICLES; ++i)
    {
        const Particle& p = g_particles[i];
        float s = 2.0f + 2.0f * p.life;
        BYTE a = (BYTE)(p.life > 1.0f ? 255 : 255 * p.life);
        D3DCOLOR c = D3DCOLOR_ARGB(a, 255, (BYTE)(140 + 40 * p.life), 60);
        SpriteVertex corners[4] = { { p.x - s, p.y - s, 0.0f, 1.0f, c }, { p.x + s, p.y - s, 0.0f, 1.0f, c },
                                    { p.x - s, p.y + s, 0.0f, 1.0f, c }, { p.x + s, p.y + s, 0.0f, 1.0f, c } };
        g_quads[n++] = corners[0]; g_quads[n++] = corners[1]; g_quads[n++] = corners[2];
        g_quads[n++] = corners[2]; g_quads[n++] = corners[1]; g_quads[n++] = corners[3];
    }
    g_dev->Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(5, 5, 20), 1.0f, 0);
    g_dev->BeginScene();
    g_dev->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    g_dev->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    g_dev->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    g_dev->SetRenderState(D3DRS_DESTBLEND, g_additive ? D3DBLEND_ONE : D3DBLEND_INVSRCALPHA);
    g_dev->SetRenderState(D3DRS_ZENABLE, FALSE);
    g_dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, MAX_PARTICLES * 2, g_quads, sizeof(SpriteVertex));
    g_dev->EndScene();
    g_dev->Present(NULL, NULL, NULL, NULL);
}

static LRESULT CALLBACK FountainProc(HWND hWnd, UINT uMsg, WPARAM wParam, LPARAM lParam)
{
    switch (uMsg)
    {
    case WM_KEYDOWN:
        if (wParam == VK_SPACE) g_paused = !g_paused;
        if (wParam == 'B') g_additive = !g_additive;
        if (wParam == VK_ESCAPE) SendMessage(hWnd, WM_CLOSE, 0, 0);
        break;
    case WM_DESTROY:
        PostQuitMessage(0);
        break;
    default:
        return DefWindowProc(hWnd, uMsg, wParam, lParam);
    }
    return 0;
}

int APIENTRY WinMain(HINSTANCE hInstance, HINSTANCE, LPSTR, int nCmdShow)
{
    WNDCLASSEXA wcex = { sizeof(WNDCLASSEXA), CS_HREDRAW | CS_VREDRAW, FountainProc, 0, 0, hInstance,
                         LoadIconA(NULL, IDI_APPLICATION), LoadCursorA(NULL, IDC_ARROW),
                         (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, "Fountain", LoadIconA(NULL, IDI_APPLICATION) };
    RegisterClassExA(&wcex);
    HWND hWnd = CreateWindowA("Fountain", "Particle fountain", WS_OVERLAPPEDWINDOW, CW_USEDEFAULT, 0, WIDTH, HEIGHT,
                              NULL, NULL, hInstance, NULL);
    ShowWindow(hWnd, nCmdShow);

    g_d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp;
    ZeroMemory(&pp, sizeof(pp));
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = WIDTH;
    pp.BackBufferHeight = HEIGHT;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    if (FAILED(g_d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                   &g_dev)))
        return 1;
    for (int i = 0; i < MAX_PARTICLES; ++i)
    {
        Spawn(g_particles[i]);
        g_particles[i].life *= Random01(); // staggered, so they do not all start together
    }

    timeBeginPeriod(1);
    const DWORD stepMs = 10;
    DWORD simulated = timeGetTime();
    MSG msg = {};
    bool running = true;
    while (running)
    {
        while (PeekMessage(&msg, NULL, 0, 0, PM_REMOVE))
        {
            if (msg.message == WM_QUIT)
                running = false;
            TranslateMessage(&msg);
            DispatchMessage(&msg);
        }
        if (!running)
            break;
        DWORD now = timeGetTime();
        while (now - simulated >= stepMs)
        {
            if (!g_paused)
                Step(stepMs / 1000.0f);
            simulated += stepMs;
        }
        Draw();
    }
    timeEndPeriod(1);
    g_dev->Release();
    g_d3d->Release();
    return (int)msg.wParam;
}
