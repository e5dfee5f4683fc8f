// lightmap_room: the inside of a box room whose walls carry two textures, a brick pattern
// in stage 0 and a light map in stage 1 (TEXCOORDINDEX 1, MODULATE2X), both made by the
// program with LockRect; M switches the light map off and on, read with GetKeyboardState.
// Unicode build; the FPS counter goes to OutputDebugString once a second.
#include <windows.h>
#include <stdio.h>
#include <d3d9.h>
#include <d3dx9.h>

IDirect3D9* gD3D = NULL;
IDirect3DDevice9* gDevice = NULL;
IDirect3DTexture9* gBricks = NULL;
IDirect3DTexture9* gLightMap = NULL;
bool gUseLightMap = true;

struct RoomVertex
{
    float x, y, z;
    float u0, v0; // bricks, repeating
    float u1, v1; // light map, once across a wall
};
#define ROOM_FVF (D3DFVF_XYZ | D3DFVF_TEX2)
RoomVertex gWalls[5 * 6];

bool FillTexture(IDirect3DTexture9* tex, bool bricks)
{
    D3DSURFACE_DESC desc;
    tex->GetLevelDesc(0, &desc);
    D3DLOCKED_RECT lr;
    if (FAILED(tex->LockRect(0, &lr, NULL, 0)))
        return false;
    for (UINT y = 0; y < desc.Height; ++y)
    {
        DWORD* row = (DWORD*)((BYTE*)lr.pBits + y * lr.Pitch);
        for (UINT x = 0; x < desc.Width; ++x)
        {
            if (bricks)
            {
                UINT offset = ((y / 8) % 2) * 8;
                bool mortar = (y % 8) == 0 || ((x + offset) % 16) == 0;
                row[x] = mortar ? D3DCOLOR_XRGB(180, 180, 170) : D3DCOLOR_XRGB(150, 60 + (x * 7 + y * 3) % 20, 40);
            }
            else
            {
                float dx = (x + 0.5f) / desc.Width - 0.5f, dy = (y + 0.5f) / desc.Height - 0.3f;
                float l = 1.0f - 1.6f * sqrtf(dx * dx + dy * dy);
                BYTE b = (BYTE)(40 + 215 * (l < 0.0f ? 0.0f : l > 1.0f ? 1.0f : l));
                row[x] = D3DCOLOR_XRGB(b, b, (BYTE)(b * 0.85f));
            }
        }
    }
    tex->UnlockRect(0);
    return true;
}

void BuildRoom()
{
    // Left, right, back wall, floor and ceiling of a 4x3x4 room around the origin.
    const D3DXVECTOR3 corner[5] = { D3DXVECTOR3(-2, -1.5f, -2), D3DXVECTOR3(2, -1.5f, 2), D3DXVECTOR3(-2, -1.5f, 2),
                                    D3DXVECTOR3(-2, -1.5f, -2), D3DXVECTOR3(-2, 1.5f, 2) };
    const D3DXVECTOR3 edgeU[5] = { D3DXVECTOR3(0, 0, 4), D3DXVECTOR3(0, 0, -4), D3DXVECTOR3(4, 0, 0),
                                   D3DXVECTOR3(4, 0, 0), D3DXVECTOR3(4, 0, 0) };
    const D3DXVECTOR3 edgeV[5] = { D3DXVECTOR3(0, 3, 0), D3DXVECTOR3(0, 3, 0), D3DXVECTOR3(0, 3, 0),
                                   D3DXVECTOR3(0, 0, 4), D3DXVECTOR3(0, 0, -4) };
    const float st[6][2] = { {0, 0}, {0, 1}, {1, 1}, {0, 0}, {1, 1}, {1, 0} };
    int n = 0;
    for (int w = 0; w < 5; ++w)
        for (int k = 0; k < 6; ++k, ++n)
        {
            D3DXVECTOR3 p = corner[w] + edgeU[w] * st[k][0] + edgeV[w] * st[k][1];
            RoomVertex v = { p.x, p.y, p.z, st[k][0] * 3.0f, (1 - st[k][1]) * 2.0f, st[k][0], 1 - st[k][1] };
            gWalls[n] = v;
        }
}

void Render()
{
    static DWORD lastReport = GetTickCount();
    static int frames = 0;
    BYTE keys[256];
    static bool mWasDown = false;
    if (GetKeyboardState(keys))
    {
        bool mDown = (keys['M'] & 0x80) != 0;
        if (mDown && !mWasDown)
            gUseLightMap = !gUseLightMap;
        mWasDown = mDown;
    }

    gDevice->Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0);
    gDevice->BeginScene();
    D3DXMATRIX view, proj, world;
    D3DXMatrixIdentity(&world);
    float sway = sinf(GetTickCount() / 900.0f) * 0.6f;
    D3DXMatrixLookAtLH(&view, &D3DXVECTOR3(sway, 0.2f, -4.5f), &D3DXVECTOR3(0, 0, 0), &D3DXVECTOR3(0, 1, 0));
    D3DXMatrixPerspectiveFovLH(&proj, D3DXToRadian(60), 4.0f / 3.0f, 0.1f, 50.0f);
    gDevice->SetTransform(D3DTS_WORLD, &world);
    gDevice->SetTransform(D3DTS_VIEW, &view);
    gDevice->SetTransform(D3DTS_PROJECTION, &proj);
    gDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    gDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);

    gDevice->SetTexture(0, gBricks);
    gDevice->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    gDevice->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    gDevice->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 0);
    gDevice->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
    gDevice->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
    gDevice->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR);
    if (gUseLightMap)
    {
        gDevice->SetTexture(1, gLightMap);
        gDevice->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_MODULATE2X);
        gDevice->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        gDevice->SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_CURRENT);
        gDevice->SetTextureStageState(1, D3DTSS_TEXCOORDINDEX, 1);
        gDevice->SetSamplerState(1, D3DSAMP_MINFILTER, D3DTEXF_LINEAR);
        gDevice->SetSamplerState(1, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR);
        gDevice->SetSamplerState(1, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP);
        gDevice->SetSamplerState(1, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP);
    }
    else
    {
        gDevice->SetTexture(1, NULL);
        gDevice->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
    }
    gDevice->SetFVF(ROOM_FVF);
    gDevice->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 10, gWalls, sizeof(RoomVertex));
    gDevice->EndScene();
    gDevice->Present(NULL, NULL, NULL, NULL);

    ++frames;
    DWORD now = GetTickCount();
    if (now - lastReport >= 1000)
    {
        WCHAR line[64];
        swprintf_s(line, L"lightmap_room: %d frames in %u ms\n", frames, now - lastReport);
        OutputDebugStringW(line);
        frames = 0;
        lastReport = now;
    }
}

LRESULT CALLBACK RoomProc(HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    if (msg == WM_DESTROY)
    {
        PostQuitMessage(0);
        return 0;
    }
    return DefWindowProcW(hWnd, msg, wParam, lParam);
}

int WINAPI wWinMain(HINSTANCE hInstance, HINSTANCE, PWSTR, int nCmdShow)
{
    WNDCLASSW wc = {};
    wc.lpfnWndProc = RoomProc;
    wc.hInstance = hInstance;
    wc.hbrBackground = (HBRUSH)GetStockObject(BLACK_BRUSH);
    wc.lpszClassName = L"LightmapRoom";
    RegisterClassW(&wc);
    HWND hWnd = CreateWindowExW(0, L"LightmapRoom", L"Light-mapped room (M)", WS_OVERLAPPEDWINDOW, CW_USEDEFAULT,
                                CW_USEDEFAULT, 320, 240, NULL, NULL, hInstance, NULL);
    gD3D = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D16;
    if (FAILED(gD3D->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp,
                                  &gDevice)) ||
        FAILED(gDevice->CreateTexture(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &gBricks,
                                      NULL)) ||
        FAILED(gDevice->CreateTexture(32, 32, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &gLightMap, NULL)) ||
        !FillTexture(gBricks, true) || !FillTexture(gLightMap, false))
        return 1;
    BuildRoom();
    ShowWindow(hWnd, nCmdShow);
    MSG msg = {};
    while (msg.message != WM_QUIT)
    {
        if (PeekMessageW(&msg, NULL, 0, 0, PM_REMOVE))
        {
            TranslateMessage(&msg);
            DispatchMessageW(&msg);
        }
        else
            Render();
    }
    gLightMap->Release();
    gBricks->Release();
    gDevice->Release();
    gD3D->Release();
    return 0;
}
