// timer_clock: an analogue clock drawn with pre-transformed triangles, redrawn from WM_TIMER
// in a blocking GetMessage loop, the structure of programs that grew out of GDI ones. The
// hands read GetLocalTime; the window class has a stock brush and a stock icon. ANSI build.
#include <windows.h>
#include <d3d9.h>
#include <math.h>

#define IDT_REDRAW 1
#define FACE_SEGMENTS 48

struct ScreenVertex { FLOAT x, y, z, rhw; DWORD color; };
#define SCREEN_FVF (D3DFVF_XYZRHW | D3DFVF_DIFFUSE)

static LPDIRECT3D9 d3d;
static LPDIRECT3DDEVICE9 dev;
static const float PI = 3.14159265f;

static void Hand(float cx, float cy, float angle, float length, float width, DWORD color)
{
    // A thin quad from the centre towards `angle` (0 = twelve o'clock, clockwise).
    float dx = sinf(angle), dy = -cosf(angle);
    float px = -dy * width, py = dx * width;
    ScreenVertex q[4] = {
        { cx - px, cy - py, 0.5f, 1.0f, color }, { cx + px, cy + py, 0.5f, 1.0f, color },
        { cx - px + dx * length, cy - py + dy * length, 0.5f, 1.0f, color },
        { cx + px + dx * length, cy + py + dy * length, 0.5f, 1.0f, color },
    };
    dev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof(ScreenVertex));
}

static void DrawClock(HWND hwnd)
{
    RECT rc;
    GetClientRect(hwnd, &rc);
    float cx = rc.right * 0.5f, cy = rc.bottom * 0.5f, r = (rc.bottom < rc.right ? rc.bottom : rc.right) * 0.45f;

    SYSTEMTIME now;
    GetLocalTime(&now);
    float seconds = now.wSecond + now.wMilliseconds / 1000.0f;
    float minutes = now.wMinute + seconds / 60.0f;
    float hours = (now.wHour % 12) + minutes / 60.0f;

    dev->Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(40, 40, 40), 1.0f, 0);
    if (FAILED(dev->BeginScene()))
        return;
    dev->SetFVF(SCREEN_FVF);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);

    ScreenVertex face[FACE_SEGMENTS + 2];
    face[0].x = cx; face[0].y = cy; face[0].z = 0.5f; face[0].rhw = 1.0f; face[0].color = 0xfff0f0e0;
    for (int i = 0; i <= FACE_SEGMENTS; ++i)
    {
        float a = 2.0f * PI * i / FACE_SEGMENTS;
        ScreenVertex v = { cx + r * sinf(a), cy - r * cosf(a), 0.5f, 1.0f, 0xffb0a890 };
        face[i + 1] = v;
    }
    dev->DrawPrimitiveUP(D3DPT_TRIANGLEFAN, FACE_SEGMENTS, face, sizeof(ScreenVertex));
    for (int tick = 0; tick < 12; ++tick)
    {
        float a = 2.0f * PI * tick / 12.0f;
        Hand(cx + r * 0.85f * sinf(a), cy - r * 0.85f * cosf(a), a, r * 0.1f, 1.5f, 0xff303030);
    }
    Hand(cx, cy, hours / 12.0f * 2.0f * PI, r * 0.5f, 4.0f, 0xff202020);
    Hand(cx, cy, minutes / 60.0f * 2.0f * PI, r * 0.75f, 3.0f, 0xff202020);
    Hand(cx, cy, seconds / 60.0f * 2.0f * PI, r * 0.85f, 1.0f, 0xffc00000);
    // A stopwatch hand: once round every second.
    Hand(cx, cy, now.wMilliseconds / 1000.0f * 2.0f * PI, r * 0.3f, 2.0f, 0xff0060c0);
    dev->EndScene();
    dev->Present(NULL, NULL, NULL, NULL);
}

static LRESULT CALLBACK ClockProc(HWND hwnd, UINT msg, WPARAM wp, LPARAM lp)
{
    switch (msg)
    {
    case WM_CREATE:
        SetTimer(hwnd, IDT_REDRAW, 40, NULL);
        return 0;
    case WM_TIMER:
        if (wp == IDT_REDRAW && dev)
            DrawClock(hwnd);
        return 0;
    case WM_PAINT:
    {
        PAINTSTRUCT ps;
        BeginPaint(hwnd, &ps);
        EndPaint(hwnd, &ps);
        return 0;
    }
    case WM_DESTROY:
        KillTimer(hwnd, IDT_REDRAW);
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hwnd, msg, wp, lp);
}

int WINAPI WinMain(HINSTANCE inst, HINSTANCE, LPSTR, int show)
{
    WNDCLASSEX wc;
    ZeroMemory(&wc, sizeof(wc));
    wc.cbSize = sizeof(wc);
    wc.lpfnWndProc = ClockProc;
    wc.hInstance = inst;
    wc.hIcon = LoadIcon(NULL, IDI_APPLICATION);
    wc.hIconSm = LoadIcon(NULL, IDI_APPLICATION);
    wc.hCursor = LoadCursor(NULL, IDC_ARROW);
    wc.hbrBackground = (HBRUSH)GetStockObject(WHITE_BRUSH);
    wc.lpszClassName = "D3DClock";
    if (!RegisterClassEx(&wc))
    {
        MessageBox(NULL, "RegisterClassEx failed", "Clock", MB_ICONERROR);
        return 0;
    }
    HWND hwnd = CreateWindowEx(WS_EX_APPWINDOW, "D3DClock", "Clock", WS_OVERLAPPED | WS_CAPTION | WS_SYSMENU,
                               CW_USEDEFAULT, CW_USEDEFAULT, 240, 240, NULL, NULL, inst, NULL);
    if (!hwnd)
        return 0;

    d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp;
    ZeroMemory(&pp, sizeof(pp));
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_COPY;
    if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hwnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                 &dev)))
    {
        d3d->Release();
        return 0;
    }
    ShowWindow(hwnd, show);
    UpdateWindow(hwnd);

    MSG msg;
    while (GetMessage(&msg, NULL, 0, 0) > 0)
    {
        TranslateMessage(&msg);
        DispatchMessage(&msg);
    }
    dev->Release();
    d3d->Release();
    return (int)msg.wParam;
}
