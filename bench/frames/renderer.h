// One implementation drawing the benchmark scenes: frame() draws frame f completely
// (clear, draw, present or finish); pixels() reads the result as 0xAARRGGBB, top row first.
#pragma once

#include "frames/scenes.h"

#include <memory>

namespace bench {

class Renderer {
public:
    virtual ~Renderer() = default;
    virtual void frame(int f) = 0;
    virtual std::vector<uint32_t> pixels() = 0;
};

// Ours: the scene through the public D3D9 API (D3D9EMU_BACKEND picks the backend).
std::unique_ptr<Renderer> makeD3D9Renderer(const Scene &scene);
// The peer: the same scene on Mesa's OpenGL fixed-function pipeline through OSMesa.
std::unique_ptr<Renderer> makeGlRenderer(const Scene &scene);

// The fill and draw-call scenes' geometry, shared by both: pre-transformed quads as
// (x, y, colour) corners in D3D screen coordinates, four per quad (strip order).
struct Corner {
    float x, y;
    uint32_t color;
};
std::vector<Corner> fillQuads(const Scene &scene);
std::vector<Corner> drawCallQuads(const Scene &scene);

} // namespace bench
