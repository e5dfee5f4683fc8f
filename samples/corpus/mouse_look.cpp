// mouse_look: a camera turned by dragging with the right mouse button (SetCapture while the
// button is held, positions from GET_X_LPARAM/GET_Y_LPARAM) and moved in and out with the
// wheel, over a grid of lines and a few lit boxes. TCHAR strings with TEXT(), built as Unicode.
#include <windows.h>
#include <windowsx.h>
#include <d3d9.h>
#include <d3dx9.h>

IDirect3D9* g_pD3D = NULL;
IDirect3DDevice9* g_pDevice = NULL;
float g_yaw = 0.3f, g_pitch = 0.35f, g_distance = 12.0f;
POINT g_lastMouse;
bool g_dragging = false;

struct GridVertex { float x, y, z; DWORD color; };
struct BoxVertex { float x, y, z, nx, ny, nz; };

GridVertex g_grid[44];
BoxVertex g_box[36];

void MakeGeometry()
{
    int n = 0;
    for (int i = -5; i <= 5; ++i)
    {
        GridVertex a = { (float)i, 0.0f, -5.0f, 0xff808080 }, b = { (float)i, 0.0f, 5.0f, 0xff808080 };
        GridVertex c = { -5.0f, 0.0f, (float)i, 0xff606060 }, d = { 5.0f, 0.0f, (float)i, 0xff606060 };
        g_grid[n++] = a; g_grid[n++] = b; g_grid[n++] = c; g_grid[n++] = d;
    }
    // A unit box from six faces of two triangles, each face with its own normal.
    static const float faces[6][3] = { {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1} };
    n = 0;
    for (int f = 0; f < 6; ++f)
    {
        D3DXVECTOR3 N(faces[f][0], faces[f][1], faces[f][2]);
        D3DXVECTOR3 U(faces[f][1], faces[f][2], faces[f][0]);
        D3DXVECTOR3 V;
        D3DXVec3Cross(&V, &N, &U);
        D3DXVECTOR3 corner[4] = { N - U - V, N - U + V, N + U + V, N + U - V };
        int order[6] = { 0, 1, 2, 0, 2, 3 };
        for (int k = 0; k < 6; ++k)
        {
            BoxVertex v = { corner[order[k]].x * 0.5f, corner[order[k]].y * 0.5f, corner[order[k]].z * 0.5f,
                            N.x, N.y, N.z };
            g_box[n++] = v;
        }
    }
}

void Render()
{
    g_pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 40, 60), 1.0f, 0);
    g_pDevice->BeginScene();

    D3DXVECTOR3 eye(g_distance * cosf(g_pitch) * sinf(g_yaw), g_distance * sinf(g_pitch),
                    -g_distance * cosf(g_pitch) * cosf(g_yaw));
    D3DXMATRIX view, proj, world;
    D3DXMatrixLookAtLH(&view, &eye, &D3DXVECTOR3(0, 0, 0), &D3DXVECTOR3(0, 1, 0));
    D3DXMatrixPerspectiveFovLH(&proj, D3DXToRadian(50.0f), 4.0f / 3.0f, 0.1f, 200.0f);
    g_pDevice->SetTransform(D3DTS_VIEW, &view);
    g_pDevice->SetTransform(D3DTS_PROJECTION, &proj);
    D3DXMatrixIdentity(&world);
    g_pDevice->SetTransform(D3DTS_WORLD, &world);

    g_pDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    g_pDevice->SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE);
    g_pDevice->DrawPrimitiveUP(D3DPT_LINELIST, 22, g_grid, sizeof(GridVertex));

    g_pDevice->SetRenderState(D3DRS_LIGHTING, TRUE);
    g_pDevice->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
    for (int i = 0; i < 5; ++i)
    {
        D3DMATERIAL9 mat;
        ZeroMemory(&mat, sizeof(mat));
        mat.Diffuse = D3DXCOLOR(0.2f + 0.2f * i, 0.9f - 0.15f * i, 0.4f, 1.0f);
        mat.Ambient = mat.Diffuse;
        g_pDevice->SetMaterial(&mat);
        D3DXMATRIX s, t;
        D3DXMatrixScaling(&s, 1.0f, 1.0f + i * 0.5f, 1.0f);
        D3DXMatrixTranslation(&t, -4.0f + i * 2.0f, 0.5f + i * 0.25f, (i % 2) ? 2.0f : -1.0f);
        g_pDevice->SetTransform(D3DTS_WORLD, &(s * t));
        g_pDevice->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 12, g_box, sizeof(BoxVertex));
    }
    g_pDevice->EndScene();
    g_pDevice->Present(NULL, NULL, NULL, NULL);
}

LRESULT CALLBACK MsgProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    switch (msg)
    {
    case WM_RBUTTONDOWN:
        SetCapture(hWnd);
        g_dragging = true;
        g_lastMouse.x = GET_X_LPARAM(lParam);
        g_lastMouse.y = GET_Y_LPARAM(lParam);
        return 0;
    case WM_RBUTTONUP:
        ReleaseCapture();
        g_dragging = false;
        return 0;
    case WM_MOUSEMOVE:
        if (g_dragging && (wParam & MK_RBUTTON))
        {
            int x = GET_X_LPARAM(lParam), y = GET_Y_LPARAM(lParam);
            g_yaw += (x - g_lastMouse.x) * 0.01f;
            g_pitch += (y - g_lastMouse.y) * 0.01f;
            if (g_pitch > 1.4f) g_pitch = 1.4f;
            if (g_pitch < 0.05f) g_pitch = 0.05f;
            g_lastMouse.x = x;
            g_lastMouse.y = y;
        }
        return 0;
    case WM_MOUSEWHEEL:
        g_distance -= GET_WHEEL_DELTA_WPARAM(wParam) / (float)WHEEL_DELTA;
        if (g_distance < 3.0f) g_distance = 3.0f;
        return 0;
    case WM_DESTROY:
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProc(hWnd, msg, wParam, lParam);
}

INT WINAPI wWinMain(HINSTANCE hInst, HINSTANCE, LPWSTR, INT)
{
    WNDCLASSEX wc = { sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0L, 0L, GetModuleHandle(NULL), NULL,
                      LoadCursor(NULL, IDC_ARROW), (HBRUSH)GetStockObject(DKGRAY_BRUSH), NULL, TEXT("MouseLook"),
                      NULL };
    RegisterClassEx(&wc);
    HWND hWnd = CreateWindow(TEXT("MouseLook"), TEXT("Mouse look: drag with the right button, wheel to zoom"),
                             WS_OVERLAPPEDWINDOW, 50, 50, 320, 240, NULL, NULL, wc.hInstance, NULL);

    g_pD3D = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(&d3dpp, sizeof(d3dpp));
    d3dpp.Windowed = TRUE;
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN;
    d3dpp.EnableAutoDepthStencil = TRUE;
    d3dpp.AutoDepthStencilFormat = D3DFMT_D16;
    if (FAILED(g_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                                    &d3dpp, &g_pDevice)))
        return 0;

    D3DLIGHT9 light;
    ZeroMemory(&light, sizeof(light));
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0f;
    light.Direction = D3DXVECTOR3(0.4f, -1.0f, 0.6f);
    g_pDevice->SetLight(0, &light);
    g_pDevice->LightEnable(0, TRUE);
    g_pDevice->SetRenderState(D3DRS_AMBIENT, 0x00404040);
    g_pDevice->SetRenderState(D3DRS_NORMALIZENORMALS, TRUE);
    MakeGeometry();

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
    g_pDevice->Release();
    g_pD3D->Release();
    UnregisterClass(TEXT("MouseLook"), wc.hInstance);
    return 0;
}
