// Compiled alone with -std=c++98 ... c++20 -Wall -Wextra -pedantic -Werror: the public
// headers need nothing but themselves and the C library.
#include <d3d9.h>
#include <d3d9caps.h>
#include <d3d9types.h>
#include <d3dx9.h>
#include <d3dx9math.h>
#include <mmsystem.h>
#include <strsafe.h>
#include <tchar.h>
#include <windows.h>
#include <windowsx.h>
#include <Windows.h>
#include <D3DX9.h>

static D3DXMATRIXA16 aligned;

int main()
{
    D3DXVECTOR3 v(1.0f, 2.0f, 3.0f);
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    D3DXVec3TransformCoord(&v, &v, &m);
    D3DCOLOR c = D3DCOLOR_XRGB(1, 2, 3);
    HRESULT hr = D3DERR_INVALIDCALL;
    IDirect3D9 *d3d = 0;
    char text[16];
    StringCchPrintfA(text, 16, "%d", 42);
    wchar_t wide[16];
    swprintf_s(wide, L"%s", L"wide");
    (void)aligned;
    (void)c;
    return FAILED(hr) && d3d == 0 ? 0 : 1;
}
