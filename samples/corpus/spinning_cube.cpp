// spinning_cube: a coloured, indexed cube turning with GetTickCount, in the style of the
// beginner lessons found on the web: a global device, a WNDCLASSEX with a stock brush,
// CreateWindowEx, a PeekMessage game loop, Escape to quit, the multi-byte (ANSI) spelling,
// and the camera set up with the address of temporaries, as MSVC allows.
#include <windows.h>
#include <windowsx.h>
#include <d3d9.h>
#include <d3dx9.h>

#pragma comment (lib, "d3d9.lib")
#pragma comment (lib, "d3dx9.lib")

#define WIN_W 320
#define WIN_H 240

LPDIRECT3D9 pD3D;
LPDIRECT3DDEVICE9 pDevice;
LPDIRECT3DVERTEXBUFFER9 pCubeVB = NULL;
LPDIRECT3DINDEXBUFFER9 pCubeIB = NULL;

struct CUBEVERTEX { FLOAT X, Y, Z; DWORD COLOR; };
#define CUBEFVF (D3DFVF_XYZ | D3DFVF_DIFFUSE)

void StartDirect3D(HWND hWnd);
void DrawFrame(void);
void StopDirect3D(void);
void BuildCube(void);

LRESULT CALLBACK CubeProc(HWND hWnd, UINT message, WPARAM wParam, LPARAM lParam);

int WINAPI WinMain(HINSTANCE hInstance, HINSTANCE hPrevInstance, LPSTR lpCmdLine, int nCmdShow)
{
    UNREFERENCED_PARAMETER(hPrevInstance);
    UNREFERENCED_PARAMETER(lpCmdLine);
    HWND hWnd;
    WNDCLASSEX wc;

    ZeroMemory(&wc, sizeof(WNDCLASSEX));
    wc.cbSize = sizeof(WNDCLASSEX);
    wc.style = CS_HREDRAW | CS_VREDRAW;
    wc.lpfnWndProc = CubeProc;
    wc.hInstance = hInstance;
    wc.hCursor = LoadCursor(NULL, IDC_ARROW);
    wc.hbrBackground = (HBRUSH)GetStockObject(BLACK_BRUSH);
    wc.lpszClassName = "CubeWindow";
    RegisterClassEx(&wc);

    hWnd = CreateWindowEx(0, "CubeWindow", "Spinning cube", WS_OVERLAPPEDWINDOW, 0, 0,
                          WIN_W, WIN_H, NULL, NULL, hInstance, NULL);
    ShowWindow(hWnd, nCmdShow);

    StartDirect3D(hWnd);

    MSG msg;
    while (TRUE)
    {
        while (PeekMessage(&msg, NULL, 0, 0, PM_REMOVE))
        {
            TranslateMessage(&msg);
            DispatchMessage(&msg);
        }
        if (msg.message == WM_QUIT)
            break;
        DrawFrame();
    }

    StopDirect3D();
    return (int)msg.wParam;
}

LRESULT CALLBACK CubeProc(HWND hWnd, UINT message, WPARAM wParam, LPARAM lParam)
{
    switch (message)
    {
    case WM_KEYDOWN:
        if (wParam == VK_ESCAPE)
            PostMessage(hWnd, WM_CLOSE, 0, 0);
        break;
    case WM_DESTROY:
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, message, wParam, lParam);
}

void StartDirect3D(HWND hWnd)
{
    pD3D = Direct3DCreate9(D3D_SDK_VERSION);

    D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(&d3dpp, sizeof(d3dpp));
    d3dpp.Windowed = TRUE;
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    d3dpp.hDeviceWindow = hWnd;
    d3dpp.BackBufferFormat = D3DFMT_X8R8G8B8;
    d3dpp.BackBufferWidth = WIN_W;
    d3dpp.BackBufferHeight = WIN_H;
    d3dpp.EnableAutoDepthStencil = TRUE;
    d3dpp.AutoDepthStencilFormat = D3DFMT_D16;

    pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &d3dpp, &pDevice);

    BuildCube();

    pDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    pDevice->SetRenderState(D3DRS_ZENABLE, TRUE);
}

void DrawFrame(void)
{
    pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(16, 24, 48), 1.0f, 0);

    pDevice->BeginScene();
    pDevice->SetFVF(CUBEFVF);

    D3DXMATRIX matView;
    D3DXMatrixLookAtLH(&matView, &D3DXVECTOR3(4.0f, 6.0f, -14.0f), &D3DXVECTOR3(0.0f, 0.0f, 0.0f),
                       &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    pDevice->SetTransform(D3DTS_VIEW, &matView);

    D3DXMATRIX matProjection;
    D3DXMatrixPerspectiveFovLH(&matProjection, D3DXToRadian(45), (FLOAT)WIN_W / (FLOAT)WIN_H, 1.0f,
                               100.0f);
    pDevice->SetTransform(D3DTS_PROJECTION, &matProjection);

    float angle = GetTickCount() * 0.0015f;
    D3DXMATRIX matRotateY;
    D3DXMatrixRotationY(&matRotateY, angle);
    pDevice->SetTransform(D3DTS_WORLD, &matRotateY);

    pDevice->SetStreamSource(0, pCubeVB, 0, sizeof(CUBEVERTEX));
    pDevice->SetIndices(pCubeIB);
    pDevice->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 8, 0, 12);

    pDevice->EndScene();
    pDevice->Present(NULL, NULL, NULL, NULL);
}

void StopDirect3D(void)
{
    pCubeVB->Release();
    pCubeIB->Release();
    pDevice->Release();
    pD3D->Release();
}

void BuildCube(void)
{
    CUBEVERTEX vertices[] =
    {
        { -3.0f, 3.0f, -3.0f, D3DCOLOR_XRGB(230, 40, 40), },
        { 3.0f, 3.0f, -3.0f, D3DCOLOR_XRGB(250, 200, 30), },
        { -3.0f, -3.0f, -3.0f, D3DCOLOR_XRGB(40, 180, 60), },
        { 3.0f, -3.0f, -3.0f, D3DCOLOR_XRGB(30, 90, 220), },
        { -3.0f, 3.0f, 3.0f, D3DCOLOR_XRGB(200, 60, 200), },
        { 3.0f, 3.0f, 3.0f, D3DCOLOR_XRGB(255, 255, 255), },
        { -3.0f, -3.0f, 3.0f, D3DCOLOR_XRGB(20, 20, 20), },
        { 3.0f, -3.0f, 3.0f, D3DCOLOR_XRGB(120, 220, 230), },
    };
    pDevice->CreateVertexBuffer(8 * sizeof(CUBEVERTEX), 0, CUBEFVF, D3DPOOL_MANAGED, &pCubeVB, NULL);
    VOID* pVoid;
    pCubeVB->Lock(0, 0, (void**)&pVoid, 0);
    memcpy(pVoid, vertices, sizeof(vertices));
    pCubeVB->Unlock();

    short indices[] =
    {
        0, 1, 2, 2, 1, 3,   // front
        4, 0, 6, 6, 0, 2,   // left
        7, 5, 6, 6, 5, 4,   // back
        3, 1, 7, 7, 1, 5,   // right
        4, 5, 0, 0, 5, 1,   // top
        3, 7, 2, 2, 7, 6,   // bottom
    };
    pDevice->CreateIndexBuffer(36 * sizeof(short), 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &pCubeIB, NULL);
    pCubeIB->Lock(0, 0, (void**)&pVoid, 0);
    memcpy(pVoid, indices, sizeof(indices));
    pCubeIB->Unlock();
}
