// A program written only against the D3D9 API, built outside the project with
// `g++ outside_app.cpp $(pkg-config --cflags --libs d3d9emu)`: renders a lit triangle
// headless and checks the colour it reads back.
#include <d3d9.h>
#include <d3dx9.h>

#include <cstdio>

struct Vertex {
    float x, y, z, nx, ny, nz;
};

int main()
{
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    if (!d3d) return 1;
    D3DPRESENT_PARAMETERS pp;
    ZeroMemory(&pp, sizeof pp);
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = 64;
    pp.BackBufferHeight = 64;
    IDirect3DDevice9 *dev = NULL;
    if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, NULL, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                 &dev)))
        return 2;
    D3DMATERIAL9 m;
    ZeroMemory(&m, sizeof m);
    m.Diffuse.r = 1.0f;
    dev->SetMaterial(&m);
    D3DLIGHT9 l;
    ZeroMemory(&l, sizeof l);
    l.Type = D3DLIGHT_DIRECTIONAL;
    l.Diffuse.r = l.Diffuse.g = l.Diffuse.b = 1.0f;
    l.Direction.z = 1.0f;
    dev->SetLight(0, &l);
    dev->LightEnable(0, TRUE);
    D3DXMATRIX proj;
    D3DXMatrixOrthoLH(&proj, 2.0f, 2.0f, 0.0f, 1.0f);
    dev->SetTransform(D3DTS_PROJECTION, &proj);
    const Vertex tri[3] = {{-1, 1, 0.5f, 0, 0, -1}, {1, 1, 0.5f, 0, 0, -1}, {-1, -1, 0.5f, 0, 0, -1}};
    dev->Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 0), 1.0f, 0);
    dev->BeginScene();
    dev->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL);
    dev->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, tri, sizeof(Vertex));
    dev->EndScene();
    dev->Present(NULL, NULL, NULL, NULL);

    IDirect3DSurface9 *back = NULL, *copy = NULL;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    dev->CreateOffscreenPlainSurface(64, 64, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &copy, NULL);
    dev->GetRenderTargetData(back, copy);
    D3DLOCKED_RECT lr;
    copy->LockRect(&lr, NULL, D3DLOCK_READONLY);
    const DWORD lit = ((const DWORD *)lr.pBits)[8 * (lr.Pitch / 4) + 8];
    const DWORD dark = ((const DWORD *)lr.pBits)[56 * (lr.Pitch / 4) + 56];
    copy->UnlockRect();
    copy->Release();
    back->Release();
    dev->Release();
    d3d->Release();
    std::printf("outside_app: lit pixel %08x, unlit pixel %08x\n", (unsigned)lit, (unsigned)dark);
    return (lit & 0xffffff) == 0xff0000 && (dark & 0xffffff) == 0 ? 0 : 3;
}
