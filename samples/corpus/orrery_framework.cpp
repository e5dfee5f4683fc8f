// orrery_framework: a small application framework of the kind engines and books build: a
// base class owning the window and device, whose static window procedure finds its object
// through the CREATESTRUCT of WM_NCCREATE and GWLP_USERDATA, and a derived class drawing an
// orrery: an emissive sun with a point light in it and two lit planets with a moon, each an
// octahedron, placed by products of matrices. Page Up and Page Down change the speed.
// Unicode build.
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>

class D3DApp
{
public:
    D3DApp() : m_hWnd(NULL), m_pD3D(NULL), m_pDevice(NULL) {}
    virtual ~D3DApp()
    {
        if (m_pDevice) m_pDevice->Release();
        if (m_pD3D) m_pD3D->Release();
    }

    bool Create(HINSTANCE hInstance, const WCHAR* title, int width, int height)
    {
        WNDCLASSEXW wc;
        ZeroMemory(&wc, sizeof(wc));
        wc.cbSize = sizeof(wc);
        wc.style = CS_OWNDC;
        wc.lpfnWndProc = StaticWndProc;
        wc.hInstance = hInstance;
        wc.hCursor = LoadCursorW(NULL, IDC_ARROW);
        wc.hbrBackground = (HBRUSH)GetStockObject(BLACK_BRUSH);
        wc.lpszClassName = L"D3DAppWindow";
        if (!RegisterClassExW(&wc))
            return false;
        m_hWnd = CreateWindowExW(0, L"D3DAppWindow", title, WS_OVERLAPPEDWINDOW, CW_USEDEFAULT, CW_USEDEFAULT, width,
                                 height, NULL, NULL, hInstance, this);
        if (!m_hWnd)
            return false;
        m_pD3D = Direct3DCreate9(D3D_SDK_VERSION);
        D3DPRESENT_PARAMETERS pp;
        ZeroMemory(&pp, sizeof(pp));
        pp.Windowed = TRUE;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.BackBufferWidth = width;
        pp.BackBufferHeight = height;
        pp.BackBufferFormat = D3DFMT_A8R8G8B8;
        pp.EnableAutoDepthStencil = TRUE;
        pp.AutoDepthStencilFormat = D3DFMT_D24S8;
        if (!m_pD3D || FAILED(m_pD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, m_hWnd,
                                                   D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &m_pDevice)))
            return false;
        ShowWindow(m_hWnd, SW_SHOW);
        return OnCreate();
    }

    int Run()
    {
        MSG msg;
        ZeroMemory(&msg, sizeof(msg));
        DWORD last = timeGetTime();
        while (msg.message != WM_QUIT)
        {
            if (PeekMessageW(&msg, NULL, 0, 0, PM_REMOVE))
            {
                TranslateMessage(&msg);
                DispatchMessageW(&msg);
            }
            else
            {
                DWORD now = timeGetTime();
                OnFrame((now - last) / 1000.0f);
                last = now;
                m_pDevice->Present(NULL, NULL, NULL, NULL);
            }
        }
        return (int)msg.wParam;
    }

protected:
    virtual bool OnCreate() = 0;
    virtual void OnFrame(float dt) = 0;
    virtual LRESULT OnMessage(UINT msg, WPARAM wParam, LPARAM lParam)
    {
        if (msg == WM_DESTROY)
        {
            PostQuitMessage(0);
            return 0;
        }
        return DefWindowProcW(m_hWnd, msg, wParam, lParam);
    }

    HWND m_hWnd;
    IDirect3D9* m_pD3D;
    IDirect3DDevice9* m_pDevice;

private:
    static LRESULT CALLBACK StaticWndProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
    {
        if (msg == WM_NCCREATE)
        {
            CREATESTRUCTW* cs = reinterpret_cast<CREATESTRUCTW*>(lParam);
            SetWindowLongPtrW(hWnd, GWLP_USERDATA, reinterpret_cast<LONG_PTR>(cs->lpCreateParams));
        }
        D3DApp* app = reinterpret_cast<D3DApp*>(GetWindowLongPtrW(hWnd, GWLP_USERDATA));
        if (app)
        {
            app->m_hWnd = hWnd;
            return app->OnMessage(msg, wParam, lParam);
        }
        return DefWindowProcW(hWnd, msg, wParam, lParam);
    }
};

class Orrery : public D3DApp
{
public:
    Orrery() : m_time(0.0f), m_speed(1.0f) {}

protected:
    struct Vertex { D3DXVECTOR3 p, n; };
    Vertex m_octahedron[24];
    float m_time, m_speed;

    bool OnCreate()
    {
        // Eight faces, flat shaded: each face's three corners share its normal.
        const D3DXVECTOR3 axes[6] = { D3DXVECTOR3(1, 0, 0), D3DXVECTOR3(0, 1, 0), D3DXVECTOR3(0, 0, 1),
                                      D3DXVECTOR3(-1, 0, 0), D3DXVECTOR3(0, -1, 0), D3DXVECTOR3(0, 0, -1) };
        int k = 0;
        for (int sx = 0; sx < 2; ++sx)
            for (int sy = 0; sy < 2; ++sy)
                for (int sz = 0; sz < 2; ++sz)
                {
                    D3DXVECTOR3 a = axes[sx * 3], b = axes[1 + sy * 3], c = axes[2 + sz * 3];
                    if ((sx + sy + sz) % 2) { D3DXVECTOR3 t = b; b = c; c = t; }
                    D3DXVECTOR3 n;
                    D3DXVec3Normalize(&n, &(a + b + c));
                    m_octahedron[k].p = a; m_octahedron[k++].n = n;
                    m_octahedron[k].p = b; m_octahedron[k++].n = n;
                    m_octahedron[k].p = c; m_octahedron[k++].n = n;
                }
        D3DLIGHT9 sun;
        ZeroMemory(&sun, sizeof(sun));
        sun.Type = D3DLIGHT_POINT;
        sun.Diffuse = D3DXCOLOR(1.0f, 0.95f, 0.8f, 1.0f);
        sun.Range = 100.0f;
        sun.Attenuation0 = 1.0f;
        m_pDevice->SetLight(0, &sun);
        m_pDevice->LightEnable(0, TRUE);
        m_pDevice->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(20, 20, 30));
        m_pDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        return true;
    }

    void Body(const D3DXMATRIX& world, D3DXCOLOR diffuse, D3DXCOLOR emissive)
    {
        D3DMATERIAL9 m;
        ZeroMemory(&m, sizeof(m));
        m.Diffuse = m.Ambient = diffuse;
        m.Emissive = emissive;
        m_pDevice->SetMaterial(&m);
        m_pDevice->SetTransform(D3DTS_WORLD, &world);
        m_pDevice->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 8, m_octahedron, sizeof(Vertex));
    }

    void OnFrame(float dt)
    {
        m_time += dt * m_speed;
        m_pDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 10), 1.0f, 0);
        m_pDevice->BeginScene();
        D3DXMATRIXA16 view, proj;
        D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(0.0f, 7.0f, -10.0f), &D3DXVECTOR3(0.0f, 0.0f, 0.0f),
                           &D3DXVECTOR3(0.0f, 1.0f, 0.0f));
        D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, 4.0f / 3.0f, 1.0f, 100.0f);
        m_pDevice->SetTransform(D3DTS_VIEW, &view);
        m_pDevice->SetTransform(D3DTS_PROJECTION, &proj);
        m_pDevice->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);

        D3DXMATRIXA16 spin, scale, orbit, place, moonOrbit, moonPlace, moonScale;
        D3DXMatrixRotationY(&spin, m_time);
        D3DXMatrixScaling(&scale, 1.2f, 1.2f, 1.2f);
        Body(scale * spin, D3DXCOLOR(0, 0, 0, 1), D3DXCOLOR(1.0f, 0.8f, 0.2f, 1.0f));

        D3DXMatrixScaling(&scale, 0.5f, 0.5f, 0.5f);
        D3DXMatrixTranslation(&place, 3.5f, 0.0f, 0.0f);
        D3DXMatrixRotationY(&orbit, m_time * 0.8f);
        D3DXMATRIXA16 planet = scale * spin * place * orbit;
        Body(planet, D3DXCOLOR(0.2f, 0.5f, 1.0f, 1.0f), D3DXCOLOR(0, 0, 0, 1));

        D3DXMatrixScaling(&moonScale, 0.2f, 0.2f, 0.2f);
        D3DXMatrixTranslation(&moonPlace, 0.9f, 0.0f, 0.0f);
        D3DXMatrixRotationY(&moonOrbit, m_time * 3.0f);
        Body(moonScale * moonPlace * moonOrbit * place * orbit, D3DXCOLOR(0.7f, 0.7f, 0.7f, 1.0f), D3DXCOLOR(0, 0, 0, 1));

        D3DXMatrixScaling(&scale, 0.7f, 0.7f, 0.7f);
        D3DXMatrixTranslation(&place, -5.5f, 0.0f, 0.0f);
        D3DXMatrixRotationY(&orbit, m_time * 0.4f + 1.0f);
        Body(scale * spin * place * orbit, D3DXCOLOR(0.9f, 0.4f, 0.3f, 1.0f), D3DXCOLOR(0, 0, 0, 1));
        m_pDevice->EndScene();
    }

    LRESULT OnMessage(UINT msg, WPARAM wParam, LPARAM lParam)
    {
        if (msg == WM_KEYDOWN && wParam == VK_PRIOR)
            m_speed *= 2.0f;
        if (msg == WM_KEYDOWN && wParam == VK_NEXT)
            m_speed *= 0.5f;
        return D3DApp::OnMessage(msg, wParam, lParam);
    }
};

int WINAPI wWinMain(HINSTANCE hInstance, HINSTANCE, LPWSTR, int)
{
    Orrery app;
    if (!app.Create(hInstance, L"Orrery", 320, 240))
    {
        MessageBoxW(NULL, L"Could not start Direct3D", L"Orrery", MB_OK | MB_ICONSTOP);
        return 1;
    }
    return app.Run();
}
