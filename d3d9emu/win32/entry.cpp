// main() for programs written with WinMain or wWinMain: whichever the program defines.
#include <windows.h>

#include <string>

// Weak: a program defines one of the two (the other stays null).
extern "C" int WINAPI WinMain(HINSTANCE, HINSTANCE, LPSTR, int) __attribute__((weak));
extern "C" int WINAPI wWinMain(HINSTANCE, HINSTANCE, LPWSTR, int) __attribute__((weak));

int main(int argc, char **argv)
{
    // The command line without the program name, as WinMain receives it.
    std::string line;
    for (int i = 1; i < argc; ++i) {
        if (i > 1) line += ' ';
        line += argv[i];
    }
    HINSTANCE instance = GetModuleHandleA(nullptr);
    if (wWinMain) {
        std::wstring wide(line.begin(), line.end());
        return wWinMain(instance, nullptr, &wide[0], SW_SHOWDEFAULT);
    }
    if (WinMain) return WinMain(instance, nullptr, &line[0], SW_SHOWDEFAULT);
    MessageBoxA(nullptr, "the program defines neither WinMain nor wWinMain", "d3d9emu", MB_ICONERROR);
    return 1;
}
