// The Win32 layer on SDL2, headless: window classes and procedures, the message loop,
// WM_PAINT after ShowWindow/UpdateWindow, the close sequence WM_CLOSE -> WM_DESTROY ->
// WM_QUIT (also when D3D9EMU_FRAMES asks for it), and bad use answered with errors.
#include "support/test_device.h"

#include <windows.h>
#include <windowsx.h>

#include <SDL.h>

#include <cstdlib>
#include <string>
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

namespace {

// What WM_NCCREATE and WM_CREATE pointed lParam at, and whether WM_NCCREATE is refused.
LPVOID gNcCreateParam = nullptr, gCreateParam = nullptr;
bool gRefuseNcCreate = false;

LRESULT CALLBACK CreateParamsProc(HWND hwnd, UINT msg, WPARAM wParam, LPARAM lParam)
{
    if (msg == WM_NCCREATE) {
        gNcCreateParam = reinterpret_cast<CREATESTRUCTA *>(lParam)->lpCreateParams;
        if (gRefuseNcCreate) return FALSE;
    }
    if (msg == WM_CREATE) gCreateParam = reinterpret_cast<CREATESTRUCTA *>(lParam)->lpCreateParams;
    return DefWindowProcA(hwnd, msg, wParam, lParam);
}

LRESULT CALLBACK ReplacementProc(HWND, UINT msg, WPARAM, LPARAM) { return msg == WM_USER ? 42 : 0; }

UINT_PTR gTimerProcId = 0;
void CALLBACK RecordTimer(HWND, UINT, UINT_PTR id, DWORD) { gTimerProcId = id; }

// The messages of `kind` waiting now, dispatched as a loop would.
std::vector<MSG> drain()
{
    std::vector<MSG> out;
    MSG msg;
    for (int i = 0; i < 100 && PeekMessageA(&msg, nullptr, 0, 0, PM_REMOVE); ++i) {
        if (msg.message != WM_PAINT) out.push_back(msg);
        TranslateMessage(&msg);
        DispatchMessageA(&msg);
    }
    return out;
}

const MSG *findMessage(const std::vector<MSG> &messages, UINT message)
{
    for (const MSG &m : messages)
        if (m.message == message) return &m;
    return nullptr;
}

} // namespace

TEST_F(Win32, StockObjectsBrushesAndTheDeviceContextOfFontSizingCode)
{
    HGDIOBJ black = GetStockObject(BLACK_BRUSH);
    EXPECT_NE(black, nullptr);
    EXPECT_NE(black, GetStockObject(WHITE_BRUSH));
    EXPECT_EQ(GetStockObject(BLACK_BRUSH), black); // the same object every time
    EXPECT_NE(GetStockObject(DEFAULT_GUI_FONT), nullptr);
    EXPECT_EQ(GetStockObject(9), nullptr); // no stock object has index 9
    EXPECT_EQ(GetStockObject(-1), nullptr);
    EXPECT_TRUE(DeleteObject(black)); // deleting a stock object does nothing and succeeds
    HBRUSH brush = CreateSolidBrush(RGB(10, 20, 30));
    ASSERT_NE(brush, nullptr);
    EXPECT_TRUE(DeleteObject(brush));
    EXPECT_FALSE(DeleteObject(brush)); // no longer an object

    // A window class with a stock brush, as nearly every program registers it.
    WNDCLASSA wc = {CS_CLASSDC, RecordingProc, 0, 0, GetModuleHandleA(nullptr), LoadIconA(nullptr, IDI_APPLICATION),
                    LoadCursorA(nullptr, IDC_ARROW), static_cast<HBRUSH>(GetStockObject(BLACK_BRUSH)), nullptr,
                    "stock brush"};
    ASSERT_NE(RegisterClassA(&wc), 0);
    HWND hwnd = CreateWindowA("stock brush", "x", WS_OVERLAPPEDWINDOW, 0, 0, 32, 32, nullptr, nullptr, nullptr, nullptr);
    ASSERT_NE(hwnd, nullptr);

    HDC dc = GetDC(hwnd);
    ASSERT_NE(dc, nullptr);
    EXPECT_EQ(GetDeviceCaps(dc, LOGPIXELSY), 96);
    EXPECT_EQ(GetDeviceCaps(dc, LOGPIXELSX), 96);
    EXPECT_EQ(GetDeviceCaps(dc, BITSPIXEL), 32);
    EXPECT_EQ(GetDeviceCaps(nullptr, LOGPIXELSY), 0);
    // The SDK's way to a 12-point font height: -MulDiv(12, LOGPIXELSY, 72).
    EXPECT_EQ(-MulDiv(12, GetDeviceCaps(dc, LOGPIXELSY), 72), -16);
    HFONT font = CreateFontA(-16, 0, 0, 0, FW_BOLD, FALSE, FALSE, FALSE, DEFAULT_CHARSET, OUT_DEFAULT_PRECIS,
                             CLIP_DEFAULT_PRECIS, DEFAULT_QUALITY, DEFAULT_PITCH | FF_DONTCARE, "Arial");
    ASSERT_NE(font, nullptr);
    EXPECT_EQ(SelectObject(dc, font), GetStockObject(SYSTEM_FONT)); // the DC's first font
    TEXTMETRICA tm;
    ASSERT_TRUE(GetTextMetricsA(dc, &tm)); // the selected font's, in a window's DC too
    EXPECT_EQ(tm.tmWeight, FW_BOLD);
    EXPECT_EQ(tm.tmAscent + tm.tmDescent - tm.tmInternalLeading, 16); // the em asked for
    testing::internal::CaptureStderr();
    EXPECT_FALSE(TextOutA(dc, 0, 0, "hi", 2)); // a window's DC draws nothing: it says so, once
    EXPECT_FALSE(TextOutA(dc, 0, 0, "hi", 2));
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_NE(said.find("TextOut"), std::string::npos);
    EXPECT_EQ(said.find("TextOut"), said.rfind("TextOut"));
    EXPECT_TRUE(DeleteObject(font));
    EXPECT_EQ(ReleaseDC(hwnd, dc), 1);
    EXPECT_NE(GetDC(nullptr), nullptr); // the screen's

    PAINTSTRUCT ps;
    InvalidateRect(hwnd, nullptr, TRUE);
    EXPECT_NE(BeginPaint(hwnd, &ps), nullptr);
    EXPECT_EQ(ps.rcPaint.right, 32);
    EXPECT_TRUE(EndPaint(hwnd, &ps));
    MSG msg;
    EXPECT_FALSE(PeekMessageA(&msg, hwnd, 0, 0, PM_NOREMOVE)); // BeginPaint validated it
    DestroyWindow(hwnd);
    EXPECT_TRUE(UnregisterClassA("stock brush", nullptr));
}

TEST_F(Win32, MulDivRoundsHalfAwayFromZeroAndFailsOnZeroOrOverflow)
{
    EXPECT_EQ(MulDiv(3, 1, 2), 2);
    EXPECT_EQ(MulDiv(-3, 1, 2), -2);
    EXPECT_EQ(MulDiv(3, 1, -2), -2);
    EXPECT_EQ(MulDiv(-3, -1, -2), -2);
    EXPECT_EQ(MulDiv(10, 96, 72), 13);
    EXPECT_EQ(MulDiv(5, 7, 0), -1);
    EXPECT_EQ(MulDiv(65536, 65536, 1), -1);
    EXPECT_EQ(MulDiv(65536, 65536, 4), 1073741824);
}

TEST_F(Win32, StockCursorsAndIconsLoadAndResourcesOfAnRcFileDoNot)
{
    EXPECT_NE(LoadCursorA(nullptr, IDC_ARROW), nullptr);
    EXPECT_NE(LoadCursorW(nullptr, MAKEINTRESOURCEW(32512)), nullptr);
    EXPECT_NE(LoadIconA(nullptr, IDI_APPLICATION), LoadIconA(nullptr, IDI_WARNING));
    EXPECT_NE(LoadImageA(nullptr, IDC_ARROW, IMAGE_CURSOR, 0, 0, LR_SHARED), nullptr);
    testing::internal::CaptureStderr();
    EXPECT_EQ(LoadIconA(GetModuleHandleA(nullptr), MAKEINTRESOURCEA(101)), nullptr); // IDI_MYICON of an .rc
    EXPECT_EQ(GetLastError(), DWORD(ERROR_RESOURCE_NAME_NOT_FOUND));
    EXPECT_EQ(LoadImageA(nullptr, "sky.bmp", IMAGE_BITMAP, 0, 0, LR_LOADFROMFILE), nullptr);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("LoadIcon"), std::string::npos);
}

TEST_F(Win32, WindowTextPositionSizeAndLongs)
{
    HWND hwnd = create(64, 48);
    ASSERT_NE(hwnd, nullptr);
    EXPECT_TRUE(SetWindowTextA(hwnd, "FPS: 60.0"));
    char text[32];
    EXPECT_EQ(GetWindowTextA(hwnd, text, 32), 9);
    EXPECT_STREQ(text, "FPS: 60.0");
    EXPECT_EQ(GetWindowTextA(hwnd, text, 4), 3); // cut to fit, terminated
    EXPECT_STREQ(text, "FPS");
    EXPECT_TRUE(SetWindowTextW(hwnd, L"\u00e9t\u00e9"));
    wchar_t wide[8];
    EXPECT_EQ(GetWindowTextW(hwnd, wide, 8), 3);
    EXPECT_EQ(std::wstring(wide), L"\u00e9t\u00e9");
    EXPECT_EQ(GetWindowTextLengthW(hwnd), 3);

    // AdjustWindowRect adds no frame: a window here is its client area.
    RECT r = {0, 0, 640, 480};
    EXPECT_TRUE(AdjustWindowRect(&r, WS_OVERLAPPEDWINDOW, FALSE));
    EXPECT_EQ(r.right - r.left, 640);
    EXPECT_EQ(r.bottom - r.top, 480);
    EXPECT_FALSE(AdjustWindowRect(nullptr, WS_OVERLAPPEDWINDOW, FALSE));

    // Resizing by the program sends WM_SIZE at once, as on Windows.
    gSeen.clear();
    EXPECT_TRUE(SetWindowPos(hwnd, nullptr, 0, 0, 100, 80, SWP_NOMOVE | SWP_NOZORDER));
    EXPECT_TRUE(seen(WM_SIZE));
    RECT client, window;
    ASSERT_TRUE(GetClientRect(hwnd, &client));
    ASSERT_TRUE(GetWindowRect(hwnd, &window));
    EXPECT_EQ(client.right, 100);
    EXPECT_EQ(client.bottom, 80);
    EXPECT_EQ(window.right - window.left, 100);
    EXPECT_TRUE(MoveWindow(hwnd, 0, 0, 50, 40, TRUE));
    ASSERT_TRUE(GetClientRect(hwnd, &client));
    EXPECT_EQ(client.right, 50);

    // The user data slot and the window procedure, as C++ frameworks use them.
    int object = 0;
    EXPECT_EQ(SetWindowLongPtrA(hwnd, GWLP_USERDATA, reinterpret_cast<LONG_PTR>(&object)), 0);
    EXPECT_EQ(GetWindowLongPtrA(hwnd, GWLP_USERDATA), reinterpret_cast<LONG_PTR>(&object));
    const LONG_PTR old = SetWindowLongPtrA(hwnd, GWLP_WNDPROC, reinterpret_cast<LONG_PTR>(ReplacementProc));
    EXPECT_EQ(old, reinterpret_cast<LONG_PTR>(RecordingProc));
    EXPECT_EQ(SendMessageA(hwnd, WM_USER, 0, 0), 42);
    SetWindowLongPtrA(hwnd, GWLP_WNDPROC, old);
    EXPECT_EQ(GetWindowLongPtrA(nullptr, GWLP_USERDATA), 0);
    EXPECT_EQ(GetLastError(), DWORD(ERROR_INVALID_WINDOW_HANDLE));
    EXPECT_GT(GetSystemMetrics(SM_CXSCREEN), 0);
    DestroyWindow(hwnd);
}

TEST_F(Win32, CreateParamsReachWM_NCCREATEAndWM_CREATE)
{
    WNDCLASSEXA wc = {sizeof(WNDCLASSEXA), 0, CreateParamsProc, 0, 0, nullptr, nullptr, nullptr, nullptr, nullptr,
                      "params", nullptr};
    ASSERT_NE(RegisterClassExA(&wc), 0);
    int app = 0;
    HWND hwnd = CreateWindowExA(0, "params", "x", 0, 0, 0, 8, 8, nullptr, nullptr, nullptr, &app);
    ASSERT_NE(hwnd, nullptr);
    EXPECT_EQ(gNcCreateParam, &app);
    EXPECT_EQ(gCreateParam, &app);
    DestroyWindow(hwnd);
    gRefuseNcCreate = true;
    EXPECT_EQ(CreateWindowExA(0, "params", "x", 0, 0, 0, 8, 8, nullptr, nullptr, nullptr, &app), nullptr);
    gRefuseNcCreate = false;
    EXPECT_TRUE(UnregisterClassA("params", nullptr));
}

TEST_F(Win32, RectHelpersBehaveAsDocumented)
{
    RECT a, b, r;
    SetRect(&a, 0, 0, 10, 10);
    SetRect(&b, 5, 5, 20, 20);
    EXPECT_TRUE(IntersectRect(&r, &a, &b));
    EXPECT_EQ(r.left, 5);
    EXPECT_EQ(r.right, 10);
    EXPECT_TRUE(UnionRect(&r, &a, &b));
    EXPECT_EQ(r.right, 20);
    EXPECT_EQ(r.top, 0);
    SetRect(&b, 30, 30, 40, 40);
    EXPECT_FALSE(IntersectRect(&r, &a, &b));
    EXPECT_TRUE(IsRectEmpty(&r));
    POINT inside = {9, 9}, edge = {10, 5};
    EXPECT_TRUE(PtInRect(&a, inside));
    EXPECT_FALSE(PtInRect(&a, edge)); // right and bottom edges are outside
    InflateRect(&a, 2, 3);
    EXPECT_EQ(a.left, -2);
    EXPECT_EQ(a.bottom, 13);
    OffsetRect(&a, 2, 3);
    RECT c;
    SetRect(&c, 0, 0, 14, 16);
    EXPECT_TRUE(EqualRect(&a, &c));
    SetRectEmpty(&c);
    EXPECT_TRUE(IsRectEmpty(&c));
}

TEST_F(Win32, TimersPostWM_TIMERAndCallTheirProcedures)
{
    HWND hwnd = create();
    ASSERT_NE(hwnd, nullptr);
    EXPECT_NE(SetTimer(hwnd, 7, 10, nullptr), UINT_PTR(0));
    MSG msg;
    int loops = 0;
    do {
        ASSERT_TRUE(GetMessageA(&msg, nullptr, 0, 0));
        DispatchMessageA(&msg);
    } while (msg.message != WM_TIMER && ++loops < 1000);
    EXPECT_EQ(msg.message, UINT(WM_TIMER));
    EXPECT_EQ(msg.hwnd, hwnd);
    EXPECT_EQ(msg.wParam, WPARAM(7));
    EXPECT_TRUE(KillTimer(hwnd, 7));
    EXPECT_FALSE(KillTimer(hwnd, 7));

    const UINT_PTR id = SetTimer(nullptr, 0, 10, RecordTimer); // a thread timer with a procedure
    ASSERT_NE(id, UINT_PTR(0));
    loops = 0;
    while (gTimerProcId != id && ++loops < 1000 && GetMessageA(&msg, nullptr, 0, 0)) DispatchMessageA(&msg);
    EXPECT_EQ(gTimerProcId, id);
    EXPECT_TRUE(KillTimer(nullptr, id));
    DestroyWindow(hwnd);
}

TEST_F(Win32, KeysAndMouseArriveAsMessagesAndAsKeyboardState)
{
    HWND hwnd = create(64, 48);
    ASSERT_NE(hwnd, nullptr);
    ShowWindow(hwnd, SW_SHOW);
    SDL_Window *sdl = reinterpret_cast<SDL_Window *>(hwnd);
    drain();

    SDL_Event e = {};
    e.type = SDL_KEYDOWN;
    e.key.windowID = SDL_GetWindowID(sdl);
    e.key.keysym.sym = SDLK_F2;
    SDL_PushEvent(&e);
    std::vector<MSG> got = drain();
    const MSG *down = findMessage(got, WM_KEYDOWN);
    ASSERT_NE(down, nullptr);
    EXPECT_EQ(down->wParam, WPARAM(VK_F2));
    EXPECT_NE(GetAsyncKeyState(VK_F2) & 0x8000, 0);
    EXPECT_LT(GetKeyState(VK_F2), 0);
    BYTE keys[256];
    ASSERT_TRUE(GetKeyboardState(keys));
    EXPECT_NE(keys[VK_F2] & 0x80, 0);
    e.type = SDL_KEYUP;
    SDL_PushEvent(&e);
    got = drain();
    ASSERT_NE(findMessage(got, WM_KEYUP), nullptr);
    EXPECT_EQ(findMessage(got, WM_KEYUP)->lParam & (LPARAM(1) << 31), LPARAM(1) << 31);
    EXPECT_EQ(GetAsyncKeyState(VK_F2), 0);

    e = SDL_Event{};
    e.type = SDL_MOUSEBUTTONDOWN;
    e.button.windowID = SDL_GetWindowID(sdl);
    e.button.button = SDL_BUTTON_LEFT;
    e.button.x = 12;
    e.button.y = 34;
    SDL_PushEvent(&e);
    got = drain();
    const MSG *click = findMessage(got, WM_LBUTTONDOWN);
    ASSERT_NE(click, nullptr);
    EXPECT_EQ(GET_X_LPARAM(click->lParam), 12);
    EXPECT_EQ(GET_Y_LPARAM(click->lParam), 34);
    EXPECT_EQ(click->wParam & MK_LBUTTON, WPARAM(MK_LBUTTON));
    EXPECT_NE(GetAsyncKeyState(VK_LBUTTON) & 0x8000, 0);
    POINT p;
    ASSERT_TRUE(GetCursorPos(&p));
    ASSERT_TRUE(ScreenToClient(hwnd, &p));
    EXPECT_EQ(p.x, 12);
    EXPECT_EQ(p.y, 34);
    ASSERT_TRUE(ClientToScreen(hwnd, &p));
    POINT screen;
    GetCursorPos(&screen);
    EXPECT_EQ(p.x, screen.x);
    e.type = SDL_MOUSEBUTTONUP;
    SDL_PushEvent(&e);
    drain();
    EXPECT_EQ(GetAsyncKeyState(VK_LBUTTON), 0);

    EXPECT_EQ(SetCapture(hwnd), nullptr);
    EXPECT_EQ(GetCapture(), hwnd);
    EXPECT_TRUE(ReleaseCapture());
    EXPECT_EQ(GetCapture(), nullptr);
    EXPECT_EQ(ShowCursor(FALSE), -1);
    EXPECT_EQ(ShowCursor(TRUE), 0);
    DestroyWindow(hwnd);
}

// Run by the scripted_input_and_fixed_clocks test with D3D9EMU_INPUT and
// D3D9EMU_FIXED_TIMESTEP_MS=16 set (both are read once per process).
TEST(Win32Scripted, InputArrivesAtItsFramesAndEveryClockFollowsThePresents)
{
    ASSERT_STREQ(std::getenv("D3D9EMU_FIXED_TIMESTEP_MS"), "16");
    ScopedEnv headless("D3D9EMU_HEADLESS", "1");
    WNDCLASSEXA wc = {sizeof(WNDCLASSEXA), 0, RecordingProc, 0, 0, nullptr, nullptr, nullptr, nullptr, nullptr,
                      "scripted", nullptr};
    ASSERT_NE(RegisterClassExA(&wc), 0);
    HWND hwnd = CreateWindowA("scripted", "x", WS_OVERLAPPEDWINDOW, 0, 0, 64, 48, nullptr, nullptr, nullptr, nullptr);
    ASSERT_NE(hwnd, nullptr);
    ShowWindow(hwnd, SW_SHOW);
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp;
    HRESULT hr;
    IDirect3DDevice9 *dev = deviceOn(d3d, hwnd, pp, hr);
    ASSERT_EQ(hr, D3D_OK);

    // Frame by frame: what arrived before the frame was presented, and the clocks then.
    std::vector<std::vector<MSG>> perFrame;
    std::vector<bool> f2Down;
    for (int frame = 0; frame < 8; ++frame) {
        perFrame.push_back(drain());
        f2Down.push_back((GetAsyncKeyState(VK_F2) & 0x8000) != 0);
        EXPECT_EQ(GetTickCount(), DWORD(16 * frame));
        EXPECT_EQ(GetTickCount64(), ULONGLONG(16 * frame));
        EXPECT_EQ(timeGetTime(), DWORD(16 * frame));
        LARGE_INTEGER c, f;
        QueryPerformanceCounter(&c);
        QueryPerformanceFrequency(&f);
        EXPECT_EQ(c.QuadPart, LONGLONG(16 * frame) * f.QuadPart / 1000);
        SYSTEMTIME st;
        GetSystemTime(&st);
        EXPECT_EQ(st.wYear, 2000);
        EXPECT_EQ(st.wMilliseconds, WORD(16 * frame));
        dev->Present(nullptr, nullptr, nullptr, nullptr);
    }
    // D3D9EMU_INPUT="1:key:VK_F2;3:click:10,20;4:move:5,6;5:wheel:-120;6:down:A;6:bogus"
    EXPECT_EQ(findMessage(perFrame[0], WM_KEYDOWN), nullptr);
    ASSERT_NE(findMessage(perFrame[1], WM_KEYDOWN), nullptr);
    EXPECT_EQ(findMessage(perFrame[1], WM_KEYDOWN)->wParam, WPARAM(VK_F2));
    EXPECT_TRUE(f2Down[1]);
    ASSERT_NE(findMessage(perFrame[2], WM_KEYUP), nullptr);
    EXPECT_FALSE(f2Down[2]);
    const MSG *click = findMessage(perFrame[3], WM_LBUTTONDOWN);
    ASSERT_NE(click, nullptr);
    EXPECT_EQ(GET_X_LPARAM(click->lParam), 10);
    EXPECT_EQ(GET_Y_LPARAM(click->lParam), 20);
    EXPECT_NE(findMessage(perFrame[3], WM_MOUSEMOVE), nullptr); // it moved there first
    EXPECT_NE(findMessage(perFrame[4], WM_LBUTTONUP), nullptr);
    const MSG *move = findMessage(perFrame[4], WM_MOUSEMOVE);
    ASSERT_NE(move, nullptr);
    EXPECT_EQ(GET_X_LPARAM(move->lParam), 5);
    const MSG *wheel = findMessage(perFrame[5], WM_MOUSEWHEEL);
    ASSERT_NE(wheel, nullptr);
    EXPECT_EQ(GET_WHEEL_DELTA_WPARAM(wheel->wParam), -120);
    ASSERT_NE(findMessage(perFrame[6], WM_CHAR), nullptr); // TranslateMessage made the character
    EXPECT_EQ(findMessage(perFrame[6], WM_CHAR)->wParam, WPARAM('a'));
    EXPECT_LT(GetKeyState('A'), 0); // held: no "up" was scripted
    dev->Release();
    d3d->Release();
    DestroyWindow(hwnd);
}

// A program whose GetMessage loop draws only on WM_TIMER still runs when its clock moves
// only with presented frames.
TEST(Win32Scripted, ATimerDrivenLoopRunsOnTheFixedClock)
{
    ScopedEnv headless("D3D9EMU_HEADLESS", "1");
    WNDCLASSEXA wc = {sizeof(WNDCLASSEXA), 0, RecordingProc, 0, 0, nullptr, nullptr, nullptr, nullptr, nullptr,
                      "timer loop", nullptr};
    ASSERT_NE(RegisterClassExA(&wc), 0);
    HWND hwnd = CreateWindowA("timer loop", "x", WS_OVERLAPPEDWINDOW, 0, 0, 16, 16, nullptr, nullptr, nullptr, nullptr);
    ASSERT_NE(hwnd, nullptr);
    ASSERT_NE(SetTimer(hwnd, 1, 33, nullptr), UINT_PTR(0));
    MSG msg;
    while (PeekMessageA(&msg, nullptr, 0, 0, PM_REMOVE)) { // an earlier test's WM_QUIT
    }
    int timers = 0;
    for (int i = 0; i < 50 && timers < 3 && GetMessageA(&msg, nullptr, 0, 0); ++i)
        if (msg.message == WM_TIMER) ++timers;
    EXPECT_EQ(timers, 3);
    DestroyWindow(hwnd);
}

// GDI in the device context of a surface (IDirect3DSurface9::GetDC): fills, pixels and text
// of the selected font in the text and background colours, in 32 and 16-bit formats; the
// surface locked while the DC is held; a back buffer drawn into keeps what GDI drew.
TEST(Win32Gdi, DrawsIntoASurfaceDc)
{
    TestDevice dev(64, 32);
    ASSERT_TRUE(dev);
    IDirect3DSurface9 *surface = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(64, 32, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &surface, nullptr), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(surface->LockRect(&lr, nullptr, 0), D3D_OK);
    for (int y = 0; y < 32; ++y) std::memset(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch, 0, 64 * 4);
    surface->UnlockRect();
    HDC dc = nullptr;
    ASSERT_EQ(surface->GetDC(&dc), D3D_OK);
    ASSERT_NE(dc, nullptr);
    HDC again = nullptr;
    EXPECT_EQ(surface->GetDC(&again), D3DERR_INVALIDCALL); // one DC at a time
    EXPECT_EQ(surface->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL); // locked while the DC is held

    HBRUSH red = CreateSolidBrush(RGB(255, 0, 0));
    const RECT box = {0, 0, 10, 10};
    EXPECT_EQ(FillRect(dc, &box, red), 1);
    EXPECT_EQ(GetPixel(dc, 5, 5), RGB(255, 0, 0));
    EXPECT_EQ(GetPixel(dc, 10, 5), RGB(0, 0, 0));
    EXPECT_EQ(SetPixel(dc, 20, 3, RGB(0, 255, 0)), RGB(0, 255, 0));
    EXPECT_EQ(GetPixel(dc, 64, 0), CLR_INVALID);

    HFONT font = CreateFontA(-16, 0, 0, 0, FW_NORMAL, FALSE, FALSE, FALSE, DEFAULT_CHARSET, OUT_DEFAULT_PRECIS,
                             CLIP_DEFAULT_PRECIS, DEFAULT_QUALITY, DEFAULT_PITCH | FF_DONTCARE, "Arial");
    SelectObject(dc, font);
    EXPECT_EQ(SetTextColor(dc, RGB(255, 255, 255)), RGB(0, 0, 0)); // the previous colour
    EXPECT_EQ(SetBkColor(dc, RGB(0, 0, 255)), RGB(255, 255, 255));
    EXPECT_EQ(SetBkMode(dc, OPAQUE), OPAQUE);
    SIZE extent;
    ASSERT_TRUE(GetTextExtentPoint32A(dc, "Hi", 2, &extent));
    EXPECT_GT(extent.cx, 8);
    TEXTMETRICA tm;
    ASSERT_TRUE(GetTextMetricsA(dc, &tm));
    EXPECT_EQ(extent.cy, tm.tmHeight);
    ASSERT_TRUE(TextOutA(dc, 30, 8, "Hi", 2));
    int white = 0, blue = 0, other = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const COLORREF c = GetPixel(dc, x, y);
            const bool inCell = x >= 30 && x < 30 + extent.cx && y >= 8 && y < 8 + extent.cy;
            if (c == RGB(255, 255, 255)) white += inCell;
            else if (c == RGB(0, 0, 255)) blue += inCell; // the opaque background of the cell
            else if (!inCell && c != RGB(0, 0, 0) && !(x < 10 && y < 10) && !(x == 20 && y == 3)) ++other;
        }
    EXPECT_GT(white, 15); // the glyphs' strokes
    EXPECT_GT(blue, extent.cx * extent.cy / 3);
    EXPECT_EQ(other, 0); // nothing outside the cell
    // DrawText: the size asked for, then the text centred in a rectangle, transparent.
    RECT measure = {0, 0, 0, 0};
    EXPECT_EQ(DrawTextA(dc, "Hi", -1, &measure, DT_CALCRECT | DT_SINGLELINE), tm.tmHeight);
    EXPECT_EQ(measure.right, extent.cx);
    SetBkMode(dc, TRANSPARENT);
    RECT area = {0, 12, 64, 32};
    FillRect(dc, &area, static_cast<HBRUSH>(GetStockObject(BLACK_BRUSH)));
    EXPECT_EQ(DrawTextA(dc, "Hi", -1, &area, DT_CENTER | DT_SINGLELINE), tm.tmHeight);
    EXPECT_EQ(surface->ReleaseDC(dc), D3D_OK);
    EXPECT_EQ(surface->ReleaseDC(dc), D3DERR_INVALIDCALL);
    EXPECT_EQ(FillRect(dc, &box, red), 0); // the handle names nothing now

    // What GDI drew is in the surface's pixels.
    ASSERT_EQ(surface->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    auto pixel = [&](int x, int y) { return reinterpret_cast<const uint32_t *>(static_cast<uint8_t *>(lr.pBits) + y * lr.Pitch)[x]; };
    EXPECT_EQ(pixel(5, 5) & 0xFFFFFF, 0xFF0000u);
    EXPECT_EQ(pixel(20, 3) & 0xFFFFFF, 0x00FF00u);
    int left = 0, right = 0;
    for (int y = 12; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool lit = (pixel(x, y) & 0xFFFFFF) == 0xFFFFFF;
            (x < 32 ? left : right) += lit;
            EXPECT_FALSE(lit && (x < 32 - extent.cx / 2 - 1 || x > 32 + extent.cx / 2 + 1)) << x << "," << y;
        }
    EXPECT_GT(left, 5); // the centred text, about the middle
    EXPECT_GT(right, 5);
    surface->UnlockRect();

    // 16 bits, and the formats GDI has no DC for.
    IDirect3DSurface9 *small = nullptr;
    ASSERT_EQ(dev->CreateOffscreenPlainSurface(8, 8, D3DFMT_R5G6B5, D3DPOOL_SYSTEMMEM, &small, nullptr), D3D_OK);
    ASSERT_EQ(small->GetDC(&dc), D3D_OK);
    EXPECT_EQ(FillRect(dc, &box, red), 1);
    EXPECT_EQ(GetPixel(dc, 1, 1), RGB(255, 0, 0));
    small->ReleaseDC(dc);
    ASSERT_EQ(small->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(*static_cast<const uint16_t *>(lr.pBits), 0xF800);
    small->UnlockRect();
    small->Release();
    for (D3DFORMAT format : {D3DFMT_DXT1, D3DFMT_L8, D3DFMT_A8}) {
        IDirect3DSurface9 *none = nullptr;
        ASSERT_EQ(dev->CreateOffscreenPlainSurface(8, 8, format, D3DPOOL_SYSTEMMEM, &none, nullptr), D3D_OK);
        EXPECT_EQ(none->GetDC(&dc), D3DERR_INVALIDCALL);
        none->Release();
    }
    EXPECT_EQ(surface->GetDC(nullptr), D3DERR_INVALIDCALL);

    // The back buffer: drawn into by the device, then by GDI, then read back.
    IDirect3DSurface9 *back = nullptr;
    dev->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0);
    ASSERT_EQ(back->GetDC(&dc), D3D_OK);
    const RECT corner = {0, 0, 4, 4};
    FillRect(dc, &corner, red);
    back->ReleaseDC(dc);
    const std::vector<uint32_t> px = dev.readBack();
    EXPECT_EQ(px[1 * 64 + 1] & 0xFFFFFF, 0xFF0000u);
    EXPECT_EQ(px[10 * 64 + 10] & 0xFFFFFF, 0x0000FFu);
    back->Release();
    // A surface released with its DC held: the handle names nothing from then on.
    ASSERT_EQ(surface->GetDC(&dc), D3D_OK);
    surface->Release();
    EXPECT_EQ(FillRect(dc, &box, red), 0);
    EXPECT_EQ(GetPixel(dc, 0, 0), CLR_INVALID);
    DeleteObject(font);
    DeleteObject(red);
}
