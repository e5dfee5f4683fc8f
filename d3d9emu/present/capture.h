// FrameCapture: D3D9EMU_CAPTURE=dir writes every presented frame as dir/frame_NNNNN.png.
#pragma once

#include "backends/backend.h"

#include <string>

namespace d3d9emu {

class FrameCapture {
public:
    explicit FrameCapture(std::string directory);
    void write(backend::Surface &backBuffer, uint64_t frame);

private:
    std::string directory_;
    bool failed_ = false;
};

} // namespace d3d9emu
