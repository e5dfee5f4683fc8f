// The Win32 layer on SDL2, headless: window classes and procedures, the message loop,
// WM_PAINT after ShowWindow/UpdateWindow, the close sequence WM_CLOSE -> WM_DESTROY ->
// WM_QUIT (also when D3D9EMU_FRAMES asks for it), and bad use answered with errors.
#include "support/test_device.h"

#include <windows.h>

#include <SDL.h>

#include <vector>

namespace {

std::vector<UINT> gSeen;
HWND gCreated = nullptr;

LRESULT CALLBACK RecordingProc(HWND hwnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    gSeen.push_back(msg);
    if (msg == WM_CREATE) gCreated = hwnd;
    if (msg == WM_DESTROY) PostQuitMessage(7);
    if (msg == WM_PAINT) {
        ValidateRect(hwnd, nullptr);
        return 0;
    }
    return DefWindowProcA(hwnd, msg, wParam, lParam);
}

LRESULT CALLBACK RefusingProc(HWND, UINT msg, WPARAM, LPARAM) { return msg == WM_CREATE ? -1 : 12345; }

// A windowed device on `hwnd` with a back buffer of the window's size.
IDirect3DDevice9 *deviceOn(IDirect3D9 *d3d, HWND hwnd, D3DPRESENT_PARAMETERS &pp, HRESULT &hr)
{
    pp = D3DPRESENT_PARAMETERS{};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    IDirect3DDevice9 *dev = nullptr;
    hr = d3d->CreateDevice(0, D3DDEVTYPE_HAL, hwnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
    return dev;
}

bool seen(UINT msg)
{
    for (UINT m : gSeen)
        if (m == msg) return true;
    return false;
}

class Win32 : public ::testing::Test {
protected:
    void SetUp() override
    {
        // Whatever an earlier test left queued (a WM_QUIT, say) is not this test's.
        MSG left;
        for (int i = 0; i < 100 && PeekMessageA(&left, nullptr, 0, 0, PM_REMOVE); ++i) {
        }
        gSeen.clear();
        WNDCLASSEXA wc = {sizeof(WNDCLASSEXA), CS_CLASSDC, RecordingProc, 0, 0, GetModuleHandleA(nullptr), nullptr,
                          nullptr, nullptr, nullptr, "test class", nullptr};
        ASSERT_NE(RegisterClassExA(&wc), 0);
    }
    void TearDown() override { UnregisterClassA("test class", GetModuleHandleA(nullptr)); }

    HWND create(int w = 64, int h = 48)
    {
        return CreateWindowA("test class", "test", WS_OVERLAPPEDWINDOW, 0, 0, w, h, nullptr, nullptr, nullptr, nullptr);
    }

    ScopedEnv headless_{"D3D9EMU_HEADLESS", "1"};
};

} // namespace

TEST_F(Win32, CreateShowUpdatePaintAndTheCloseSequence)
{
    HWND hwnd = create();
    ASSERT_NE(hwnd, nullptr);
    EXPECT_EQ(gCreated, hwnd);
    EXPECT_TRUE(seen(WM_CREATE));
    EXPECT_TRUE(IsWindow(hwnd));
    ShowWindow(hwnd, SW_SHOWDEFAULT);
    UpdateWindow(hwnd);
    EXPECT_TRUE(seen(WM_PAINT)); // sent by UpdateWindow, validated by the procedure
    RECT rc;
    ASSERT_TRUE(GetClientRect(hwnd, &rc));
    EXPECT_EQ(rc.right, 64);
    EXPECT_EQ(rc.bottom, 48);

    // A posted WM_KEYDOWN for Escape, translated, also posts WM_CHAR 27.
    PostMessageA(hwnd, WM_KEYDOWN, VK_ESCAPE, 1);
    MSG msg;
    ASSERT_TRUE(PeekMessageA(&msg, nullptr, 0, 0, PM_REMOVE));
    EXPECT_EQ(msg.message, UINT(WM_KEYDOWN));
    EXPECT_TRUE(TranslateMessage(&msg));
    DispatchMessageA(&msg);
    ASSERT_TRUE(PeekMessageA(&msg, nullptr, 0, 0, PM_REMOVE));
    EXPECT_EQ(msg.message, UINT(WM_CHAR));
    EXPECT_EQ(msg.wParam, WPARAM(27));

    // WM_CLOSE goes to DefWindowProc, which destroys the window: WM_DESTROY, then WM_QUIT.
    PostMessageA(hwnd, WM_CLOSE, 0, 0);
    int loops = 0;
    while (GetMessageA(&msg, nullptr, 0, 0) && ++loops < 1000) DispatchMessageA(&msg);
    EXPECT_EQ(msg.message, UINT(WM_QUIT));
    EXPECT_EQ(msg.wParam, WPARAM(7));
    EXPECT_TRUE(seen(WM_DESTROY));
    EXPECT_FALSE(IsWindow(hwnd));
    EXPECT_FALSE(DestroyWindow(hwnd)); // destroying twice is an error, not a crash
}

TEST_F(Win32, ResizingSendsWM_SIZEWithTheNewClientSize)
{
    HWND hwnd = create(64, 48);
    ASSERT_NE(hwnd, nullptr);
    SDL_SetWindowSize(reinterpret_cast<SDL_Window *>(hwnd), 100, 80); // as the user dragging its frame
    MSG msg;
    bool sized = false;
    for (int i = 0; i < 10 && !sized && PeekMessageA(&msg, nullptr, 0, 0, PM_REMOVE); ++i) {
        if (msg.message == WM_SIZE) {
            sized = true;
            EXPECT_EQ(LOWORD(msg.lParam), 100);
            EXPECT_EQ(HIWORD(msg.lParam), 80);
        }
        DispatchMessageA(&msg);
    }
    EXPECT_TRUE(sized);
    DestroyWindow(hwnd);
}

TEST_F(Win32, AWindowProcedureRefusingWM_CREATEFailsCreateWindow)
{
    WNDCLASSEXA wc = {sizeof(WNDCLASSEXA), 0, RefusingProc, 0, 0, nullptr, nullptr, nullptr, nullptr, nullptr, "refusing",
                      nullptr};
    ASSERT_NE(RegisterClassExA(&wc), 0);
    EXPECT_EQ(CreateWindowA("refusing", "x", 0, 0, 0, 8, 8, nullptr, nullptr, nullptr, nullptr), nullptr);
    EXPECT_EQ(RegisterClassExA(&wc), 0); // the same name twice
    EXPECT_TRUE(UnregisterClassA("refusing", nullptr));
    EXPECT_EQ(CreateWindowA("no such class", "x", 0, 0, 0, 8, 8, nullptr, nullptr, nullptr, nullptr), nullptr);
}

TEST_F(Win32, DeviceOnAWindowTakesItsSizeAndFailsCleanlyOnceItIsGone)
{
    HWND hwnd = create(40, 30);
    ASSERT_NE(hwnd, nullptr);
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp;
    HRESULT hr;
    IDirect3DDevice9 *dev = deviceOn(d3d, hwnd, pp, hr);
    ASSERT_EQ(hr, D3D_OK);
    EXPECT_EQ(pp.BackBufferWidth, 40u);
    EXPECT_EQ(pp.BackBufferHeight, 30u);
    EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    DestroyWindow(hwnd);
    EXPECT_EQ(dev->Present(nullptr, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL); // the window is gone
    D3DPRESENT_PARAMETERS pp2;
    EXPECT_EQ(deviceOn(d3d, hwnd, pp2, hr), nullptr);
    EXPECT_EQ(hr, D3DERR_INVALIDCALL);
    dev->Release();
    d3d->Release();
}

TEST_F(Win32, FramesVariableClosesTheWindowThroughTheMessageLoop)
{
    ScopedEnv frames("D3D9EMU_FRAMES", "3");
    HWND hwnd = create();
    ASSERT_NE(hwnd, nullptr);
    ShowWindow(hwnd, SW_SHOW);
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp;
    HRESULT hr;
    IDirect3DDevice9 *dev = deviceOn(d3d, hwnd, pp, hr);
    ASSERT_EQ(hr, D3D_OK);
    MSG msg = {};
    int presents = 0;
    while (msg.message != WM_QUIT && presents < 100) {
        if (PeekMessageA(&msg, nullptr, 0, 0, PM_REMOVE)) {
            TranslateMessage(&msg);
            DispatchMessageA(&msg);
        } else {
            dev->Present(nullptr, nullptr, nullptr, nullptr);
            ++presents;
        }
    }
    EXPECT_EQ(msg.message, UINT(WM_QUIT));
    EXPECT_EQ(presents, 3);
    EXPECT_TRUE(seen(WM_CLOSE));
    EXPECT_TRUE(seen(WM_DESTROY));
    dev->Release();
    d3d->Release();
}

TEST_F(Win32, UnicodeFunctionsAndTimers)
{
    WNDCLASSEXW wc = {sizeof(WNDCLASSEXW), 0, RecordingProc, 0, 0, nullptr, nullptr, nullptr, nullptr, nullptr,
                      L"w\u00e9de", nullptr};
    ASSERT_NE(RegisterClassExW(&wc), 0);
    HWND hwnd = CreateWindowW(L"w\u00e9de", L"\u00e9t\u00e9", 0, 0, 0, 8, 8, nullptr, nullptr, nullptr, nullptr);
    ASSERT_NE(hwnd, nullptr);
    EXPECT_STREQ(SDL_GetWindowTitle(reinterpret_cast<SDL_Window *>(hwnd)), "\xc3\xa9t\xc3\xa9"); // UTF-8
    DestroyWindow(hwnd);
    EXPECT_TRUE(UnregisterClassW(L"w\u00e9de", nullptr));
    LARGE_INTEGER f, a, b;
    ASSERT_TRUE(QueryPerformanceFrequency(&f));
    QueryPerformanceCounter(&a);
    Sleep(2);
    QueryPerformanceCounter(&b);
    EXPECT_GE(double(b.QuadPart - a.QuadPart) / double(f.QuadPart), 0.002);
    const DWORD t0 = GetTickCount();
    Sleep(5);
    EXPECT_GE(GetTickCount() - t0, 4u);
}
