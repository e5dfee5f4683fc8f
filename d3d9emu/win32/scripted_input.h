// D3D9EMU_INPUT: keyboard and mouse input delivered at given presented frames, so that a
// headless run (a test, CI) can press the keys and click where a person would.
//   D3D9EMU_INPUT="30:key:VK_F2;60:click:100,120;90:move:200,40"
// Each entry is FRAME:ACTION[:ARGUMENTS], separated by ';' or spaces; it is delivered once
// FRAME frames have been presented.
#pragma once

#include <windows.h>

#include <cstdint>
#include <string>
#include <vector>

namespace d3d9emu::win32 {

struct ScriptedInput {
    enum Kind { KeyDown, KeyUp, MouseMove, ButtonDown, ButtonUp, Wheel };
    uint64_t frame = 0;
    Kind kind = KeyDown;
    int vk = 0;       // the key, or for buttons VK_LBUTTON / VK_RBUTTON / VK_MBUTTON
    int x = 0, y = 0; // client coordinates of mouse input
    int delta = 0;    // wheel
};

// The entries in delivery order (by frame, then as written). A malformed entry is left out
// with a line on stderr naming it.
std::vector<ScriptedInput> parseScriptedInput(const std::string &text);

} // namespace d3d9emu::win32
