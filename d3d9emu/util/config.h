// The environment-variable configuration, read once when a device is created.
#pragma once

#include <string>

namespace d3d9emu {

struct Config {
    std::string backend = "cpu";  // D3D9EMU_BACKEND
    std::string captureDir;       // D3D9EMU_CAPTURE: write every presented frame there as PNG
    bool stats = false;           // D3D9EMU_STATS=1: print statistics at device release
    unsigned threads = 0;         // D3D9EMU_THREADS: rasteriser workers, 0 = one per core

    static Config fromEnvironment();
};

} // namespace d3d9emu
