// Win32 virtual-key codes: by name, and from SDL's key codes.
#pragma once

#include <windows.h>

#include <SDL.h>

#include <string>

namespace d3d9emu::win32 {

// "VK_F2", "F2", "a", "0x71" or "113"; 0 for a name that is no key.
int virtualKeyByName(const std::string &name);
// 0 for a key without a virtual-key code.
int virtualKeyOf(SDL_Keycode key);

} // namespace d3d9emu::win32
