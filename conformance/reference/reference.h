// The independent reference renderer: the expected image of a scene's frame.
#pragma once

#include "scene/scene.h"

namespace conformance {

Image renderReference(const Scene &scene, size_t frame = 0);

// The scene's ideal cylinder, ray-cast and lit at every pixel with its exact normal: what
// an infinitely fine tessellation would give (scene.idealRadius > 0).
Image renderIdealCylinder(const Scene &scene, size_t frame = 0);

} // namespace conformance
