// Renders scenes through the library's public D3D9 API on a named backend.
#pragma once

#include "scene/scene.h"

#include <d3d9.h>

#include <memory>
#include <string>

namespace conformance {

// Puts the scene's D3DX shape's vertices and faces into `vertices` and `indices`, for the
// reference (made on a CPU device; D3DX builds the same mesh on any). Throws if it cannot.
void fillD3dxShape(Scene &scene);

class D3D9Renderer {
public:
    // A device for the scene by `method`, a backend (D3D9EMU_BACKEND) with an optional
    // lighting mode after a slash (D3D9EMU_LIGHTING): "cpu", "cpu/per-pixel".
    D3D9Renderer(const std::string &method, const Scene &scene);
    ~D3D9Renderer();

    // The frame's image; coverage is found by rendering over two clear colours.
    Image render(size_t frame);
    // Median time of one frame (clear, states, draw, Present), over at least N frames and 50 ms.
    double millisecondsPerFrame(size_t frame, int minimumFrames);
    // Whether a plain draw after the scene still renders exactly.
    bool laterDrawsUnaffected();

private:
    struct Impl;
    // A texture's drawn scene, on the device that samples the texture.
    D3D9Renderer(IDirect3DDevice9 *device, const Scene &scene);
    void build(const Scene &scene);
    Impl &m() { return *impl_; }
    // The textures the scene draws into, drawn; then the scene, shown when `present`.
    void draw(size_t frame, uint32_t clearColor, bool present = true);
    std::vector<uint32_t> pixels();
    std::unique_ptr<Impl> impl_;
};

} // namespace conformance
