// resize_reset: a program that keeps its back buffer the size of the window: on WM_SIZE it
// releases its D3DPOOL_DEFAULT vertex buffer, calls Reset with the new client size from
// GetClientRect, and builds the buffer again. R makes the window larger with SetWindowPos;
// the picture is a ring of coloured triangles, drawn with an aspect-correct projection.
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>

static LPDIRECT3D9 s_d3d;
static LPDIRECT3DDEVICE9 s_device;
static LPDIRECT3DVERTEXBUFFER9 s_ring;
static D3DPRESENT_PARAMETERS s_pp;
static bool s_resetNeeded = false;
static const int kSlices = 24;

struct RingVertex { float x, y, z; DWORD c; };

static bool CreateRing()
{
    if (FAILED(s_device->CreateVertexBuffer(kSlices * 3 * sizeof(RingVertex), D3DUSAGE_WRITEONLY,
                                            D3DFVF_XYZ | D3DFVF_DIFFUSE, D3DPOOL_DEFAULT, &s_ring, NULL)))
        return false;
    RingVertex* v;
    s_ring->Lock(0, 0, (void**)&v, D3DLOCK_DISCARD);
    for (int i = 0; i < kSlices; ++i)
    {
        float a0 = 2 * D3DX_PI * i / kSlices, a1 = 2 * D3DX_PI * (i + 0.7f) / kSlices;
        DWORD c = D3DCOLOR_XRGB((i * 10) % 256, 255 - (i * 10) % 256, 128 + (i % 2) * 100);
        RingVertex tri[3] = { { 0.6f * cosf(a0), 0.6f * sinf(a0), 0, c }, { 1.0f * cosf(a0), 1.0f * sinf(a0), 0, c },
                              { 1.0f * cosf(a1), 1.0f * sinf(a1), 0, c } };
        memcpy(v + i * 3, tri, sizeof(tri));
    }
    s_ring->Unlock();
    return true;
}

static void ResetDevice(HWND hWnd)
{
    RECT rc;
    GetClientRect(hWnd, &rc);
    if (rc.right == 0 || rc.bottom == 0)
        return;
    if (s_ring)
    {
        s_ring->Release();
        s_ring = NULL;
    }
    s_pp.BackBufferWidth = rc.right;
    s_pp.BackBufferHeight = rc.bottom;
    if (FAILED(s_device->Reset(&s_pp)))
    {
        OutputDebugString(TEXT("Reset failed\n"));
        return;
    }
    CreateRing();
    s_device->SetRenderState(D3DRS_LIGHTING, FALSE);
    s_device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
}

static void Render()
{
    if (!s_ring)
        return;
    s_device->Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(30, 30, 30), 1.0f, 0);
    s_device->BeginScene();
    D3DXMATRIX world, view, proj;
    D3DXMatrixRotationZ(&world, GetTickCount() / 1500.0f);
    D3DXMatrixTranslation(&view, 0.0f, 0.0f, 3.0f);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 3, (float)s_pp.BackBufferWidth / s_pp.BackBufferHeight, 0.1f, 10.0f);
    s_device->SetTransform(D3DTS_WORLD, &world);
    s_device->SetTransform(D3DTS_VIEW, &view);
    s_device->SetTransform(D3DTS_PROJECTION, &proj);
    s_device->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    s_device->SetStreamSource(0, s_ring, 0, sizeof(RingVertex));
    s_device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, kSlices);
    s_device->EndScene();
    s_device->Present(NULL, NULL, NULL, NULL);
}

static LRESULT CALLBACK ResizeProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_SIZE:
        if (s_device && wParam != SIZE_MINIMIZED)
            s_resetNeeded = true;
        return 0;
    case WM_KEYDOWN:
        if (wParam == 'R')
            SetWindowPos(hWnd, NULL, 0, 0, 400, 200, SWP_NOMOVE | SWP_NOZORDER);
        return 0;
    case WM_DESTROY:
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

int WINAPI WinMain(HINSTANCE hInstance, HINSTANCE, LPSTR, int nShowCmd)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), 0, ResizeProc, 0, 0, hInstance, NULL, LoadCursor(NULL, IDC_ARROW),
                      (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, TEXT("ResizeReset"), NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow(TEXT("ResizeReset"), TEXT("Resize and Reset"), WS_OVERLAPPEDWINDOW, CW_USEDEFAULT,
                             CW_USEDEFAULT, 240, 180, NULL, NULL, hInstance, NULL);
    s_d3d = Direct3DCreate9(D3D_SDK_VERSION);
    ZeroMemory(&s_pp, sizeof(s_pp));
    s_pp.Windowed = TRUE;
    s_pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    s_pp.BackBufferFormat = D3DFMT_UNKNOWN;
    if (FAILED(s_d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &s_pp,
                                   &s_device)))
        return 1;
    ResetDevice(hWnd);
    ShowWindow(hWnd, nShowCmd);
    MSG msg;
    ZeroMemory(&msg, sizeof(msg));
    while (msg.message != WM_QUIT)
    {
        if (PeekMessage(&msg, NULL, 0, 0, PM_REMOVE))
        {
            TranslateMessage(&msg);
            DispatchMessage(&msg);
            continue;
        }
        if (s_resetNeeded)
        {
            s_resetNeeded = false;
            ResetDevice(hWnd);
        }
        Render();
    }
    if (s_ring) s_ring->Release();
    s_device->Release();
    s_d3d->Release();
    return 0;
}
