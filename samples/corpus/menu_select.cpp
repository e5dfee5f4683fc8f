// menu_select: a game's title menu of five buttons drawn as pre-transformed quads: Up and
// Down move the highlight, Enter picks it (the background takes the button's colour), and a
// left click picks the button under the pointer, found with GetCursorPos and ScreenToClient
// as many programs do instead of reading lParam. Choices are logged with sprintf_s and
// OutputDebugStringA. ANSI build.
#include <windows.h>
#include <stdio.h>
#include <d3d9.h>

#define BUTTONS 5

typedef struct
{
    float x, y, z, rhw;
    DWORD diffuse;
} HUDVERTEX;

static IDirect3D9 *pD3D;
static IDirect3DDevice9 *pDev;
static HWND hMainWnd;
static int selected = 0, chosen = -1;
static const DWORD buttonColor[BUTTONS] = { 0xffc03030, 0xff30a030, 0xff3050c0, 0xffc0a020, 0xff8030a0 };

static RECT ButtonRect(int i)
{
    RECT r;
    SetRect(&r, 90, 30 + i * 38, 230, 30 + i * 38 + 28);
    return r;
}

static void Rect(const RECT &r, DWORD color)
{
    HUDVERTEX v[4] = {
        { (float)r.left, (float)r.top, 0.0f, 1.0f, color }, { (float)r.right, (float)r.top, 0.0f, 1.0f, color },
        { (float)r.left, (float)r.bottom, 0.0f, 1.0f, color }, { (float)r.right, (float)r.bottom, 0.0f, 1.0f, color },
    };
    pDev->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof(HUDVERTEX));
}

static void Choose(int i)
{
    char line[64];
    chosen = i;
    sprintf_s(line, sizeof(line), "menu_select: button %d chosen\n", i + 1);
    OutputDebugStringA(line);
}

static void Paint()
{
    DWORD background = chosen >= 0 ? (buttonColor[chosen] & 0x00ffffff) | 0xff000000 : 0xff101018;
    pDev->Clear(0, NULL, D3DCLEAR_TARGET, background, 1.0f, 0);
    pDev->BeginScene();
    pDev->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    for (int i = 0; i < BUTTONS; i++)
    {
        RECT r = ButtonRect(i);
        if (i == selected)
        {
            RECT frame = r;
            InflateRect(&frame, 4, 4);
            Rect(frame, 0xffffffff);
        }
        Rect(r, buttonColor[i]);
        RECT shade = r;
        shade.top = shade.bottom - 6;
        Rect(shade, 0xff000000 | ((buttonColor[i] >> 1) & 0x007f7f7f));
    }
    pDev->EndScene();
    pDev->Present(NULL, NULL, NULL, NULL);
}

static LRESULT CALLBACK MenuProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_KEYDOWN:
        if (wParam == VK_UP && selected > 0) selected--;
        if (wParam == VK_DOWN && selected < BUTTONS - 1) selected++;
        if (wParam == VK_RETURN) Choose(selected);
        if (wParam == VK_ESCAPE) PostMessage(hWnd, WM_CLOSE, 0, 0);
        return 0;
    case WM_LBUTTONDOWN:
    {
        POINT pt;
        GetCursorPos(&pt);
        ScreenToClient(hWnd, &pt);
        for (int i = 0; i < BUTTONS; i++)
        {
            RECT r = ButtonRect(i);
            if (PtInRect(&r, pt))
            {
                selected = i;
                Choose(i);
            }
        }
        return 0;
    }
    case WM_DESTROY:
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

int WINAPI WinMain(HINSTANCE hInstance, HINSTANCE hPrevInstance, LPSTR lpCmdLine, int nCmdShow)
{
    UNREFERENCED_PARAMETER(hPrevInstance);
    UNREFERENCED_PARAMETER(lpCmdLine);
    WNDCLASS wc = { CS_HREDRAW | CS_VREDRAW, MenuProc, 0, 0, hInstance, LoadIcon(NULL, IDI_WINLOGO),
                    LoadCursor(NULL, IDC_HAND), (HBRUSH)GetStockObject(BLACK_BRUSH), NULL, "MenuSelect" };
    if (!RegisterClass(&wc))
        return FALSE;
    hMainWnd = CreateWindow("MenuSelect", "Main menu", WS_OVERLAPPED | WS_CAPTION | WS_SYSMENU | WS_MINIMIZEBOX,
                            CW_USEDEFAULT, CW_USEDEFAULT, 320, 240, NULL, NULL, hInstance, NULL);
    if (!hMainWnd)
        return FALSE;
    pD3D = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS d3dpp;
    memset(&d3dpp, 0, sizeof(d3dpp));
    d3dpp.Windowed = TRUE;
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN;
    if (pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hMainWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &d3dpp,
                           &pDev) != D3D_OK)
    {
        MessageBox(hMainWnd, "CreateDevice failed", "Main menu", MB_OK | MB_ICONEXCLAMATION);
        return FALSE;
    }
    ShowWindow(hMainWnd, nCmdShow);
    UpdateWindow(hMainWnd);

    MSG msg;
    for (;;)
    {
        if (PeekMessage(&msg, NULL, 0, 0, PM_NOREMOVE))
        {
            if (!GetMessage(&msg, NULL, 0, 0))
                break;
            TranslateMessage(&msg);
            DispatchMessage(&msg);
        }
        else
        {
            Paint();
        }
    }
    pDev->Release();
    pD3D->Release();
    return (int)msg.wParam;
}
