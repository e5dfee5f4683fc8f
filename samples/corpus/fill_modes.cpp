// fill_modes: a height-field terrain drawn as triangle strips, its fill mode cycled with
// the W key (solid, wireframe, points) and culling switched with C, both read by polling
// GetAsyncKeyState every frame, as game loops do. The window is sized with AdjustWindowRect
// for a 320x240 client area; timing by timeGetTime. ANSI build.
#include <Windows.h>
#include <mmsystem.h>
#include <d3dx9.h>

#pragma comment(lib, "winmm.lib")

namespace
{
IDirect3D9* d3d = 0;
IDirect3DDevice9* device = 0;
IDirect3DVertexBuffer9* terrain = 0;
const int GRID = 24;
DWORD fillMode = D3DFILL_SOLID;
bool cullOn = true;

struct Vertex
{
    float x, y, z;
    D3DCOLOR color;
};
const DWORD VERTEX_FVF = D3DFVF_XYZ | D3DFVF_DIFFUSE;

float Height(int i, int j)
{
    float x = (i - GRID / 2) * 0.5f, z = (j - GRID / 2) * 0.5f;
    return 0.8f * sinf(x * 0.9f) * cosf(z * 0.7f) + 0.3f * sinf(x * z * 0.2f);
}

bool BuildTerrain()
{
    // One strip per row of cells: (GRID + 1) * 2 vertices each.
    const UINT count = GRID * (GRID + 1) * 2;
    if (FAILED(device->CreateVertexBuffer(count * sizeof(Vertex), 0, VERTEX_FVF, D3DPOOL_MANAGED, &terrain, 0)))
        return false;
    Vertex* v;
    terrain->Lock(0, 0, (void**)&v, 0);
    for (int j = 0; j < GRID; ++j)
        for (int i = 0; i <= GRID; ++i)
            for (int k = 0; k < 2; ++k)
            {
                float h = Height(i, j + k);
                v->x = (i - GRID / 2) * 0.5f;
                v->y = h;
                v->z = (j + k - GRID / 2) * 0.5f;
                BYTE g = (BYTE)(120 + 100 * h);
                v->color = D3DCOLOR_XRGB(60, g, 255 - g);
                ++v;
            }
    terrain->Unlock();
    return true;
}

// A key that went down since the last frame (polling sees it held for several frames).
bool Pressed(int vk, bool& wasDown)
{
    bool down = (GetAsyncKeyState(vk) & 0x8000) != 0;
    bool pressed = down && !wasDown;
    wasDown = down;
    return pressed;
}

void Frame()
{
    static bool wDown = false, cDown = false;
    if (Pressed('W', wDown))
        fillMode = fillMode == D3DFILL_SOLID ? D3DFILL_WIREFRAME : fillMode == D3DFILL_WIREFRAME ? D3DFILL_POINT
                                                                                                  : D3DFILL_SOLID;
    if (Pressed('C', cDown))
        cullOn = !cullOn;

    device->Clear(0, 0, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff202020, 1.0f, 0);
    device->BeginScene();
    device->SetRenderState(D3DRS_FILLMODE, fillMode);
    device->SetRenderState(D3DRS_CULLMODE, cullOn ? D3DCULL_CCW : D3DCULL_NONE);
    device->SetRenderState(D3DRS_LIGHTING, FALSE);

    D3DXMATRIX world, view, proj;
    D3DXMatrixRotationY(&world, timeGetTime() * 0.0004f);
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0.0f, 6.0f, -9.0f), &D3DXVECTOR3(0.0f, 0.0f, 0.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 3.0f, 320.0f / 240.0f, 0.1f, 100.0f);
    device->SetTransform(D3DTS_WORLD, &world);
    device->SetTransform(D3DTS_VIEW, &view);
    device->SetTransform(D3DTS_PROJECTION, &proj);
    device->SetFVF(VERTEX_FVF);
    device->SetStreamSource(0, terrain, 0, sizeof(Vertex));
    for (int j = 0; j < GRID; ++j)
        device->DrawPrimitive(D3DPT_TRIANGLESTRIP, j * (GRID + 1) * 2, GRID * 2);
    device->EndScene();
    device->Present(0, 0, 0, 0);
}

LRESULT CALLBACK WndProc(HWND hwnd, UINT msg, WPARAM wp, LPARAM lp)
{
    if (msg == WM_DESTROY)
    {
        PostQuitMessage(0);
        return 0;
    }
    if (msg == WM_KEYDOWN && wp == VK_ESCAPE)
    {
        DestroyWindow(hwnd);
        return 0;
    }
    return DefWindowProc(hwnd, msg, wp, lp);
}
} // namespace

int WINAPI WinMain(HINSTANCE instance, HINSTANCE, LPSTR, int show)
{
    WNDCLASS wc;
    ZeroMemory(&wc, sizeof(wc));
    wc.lpfnWndProc = WndProc;
    wc.hInstance = instance;
    wc.hbrBackground = (HBRUSH)(COLOR_WINDOW + 1);
    wc.hCursor = LoadCursor(0, IDC_ARROW);
    wc.lpszClassName = "FillModes";
    if (!RegisterClass(&wc))
        return 1;

    RECT rc = { 0, 0, 320, 240 };
    AdjustWindowRect(&rc, WS_OVERLAPPEDWINDOW, FALSE);
    HWND hwnd = CreateWindow("FillModes", "Fill modes (W, C)", WS_OVERLAPPEDWINDOW, CW_USEDEFAULT, CW_USEDEFAULT,
                             rc.right - rc.left, rc.bottom - rc.top, 0, 0, instance, 0);
    ShowWindow(hwnd, show);

    d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24X8;
    if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hwnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                 &device)) ||
        !BuildTerrain())
    {
        MessageBox(hwnd, "Could not create the device", "Fill modes", MB_OK | MB_ICONERROR);
        return 1;
    }

    MSG msg = {};
    for (;;)
    {
        if (PeekMessage(&msg, 0, 0, 0, PM_REMOVE))
        {
            if (msg.message == WM_QUIT)
                break;
            TranslateMessage(&msg);
            DispatchMessage(&msg);
        }
        else
        {
            Frame();
        }
    }
    terrain->Release();
    device->Release();
    d3d->Release();
    return (int)msg.wParam;
}
