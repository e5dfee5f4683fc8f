// D3DX's W entry points take wide paths; files are opened by their multibyte name.
#pragma once

#include <d3d9.h>

#include <string>

namespace d3d9emu {

// False when the path is null or has no multibyte form in the current locale.
bool narrowPath(LPCWSTR path, std::string &out);

} // namespace d3d9emu
