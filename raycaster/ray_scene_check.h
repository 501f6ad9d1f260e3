#pragma once
// What the ray caster can draw, GL-free: RayCaster::draw asks it, and the scene builder before any
// GL work.

#include "core/scene/scene.h"

namespace cornrow::raycaster {

// Throws SceneError for a scene the ray caster cannot draw (gradient display, pre-integration
// outside DVR).
void checkDrawable(const core::Scene& scene);

}  // namespace cornrow::raycaster
