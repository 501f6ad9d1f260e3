#pragma once
// Empty-space skipping by proxy geometry: the outer faces of the bricks the classifier can make
// visible (core/bricks/brick_ranges.h), clipped to the clip box. Drawn in place of the box for the entry
// (nearest front face) and exit (farthest back face) points, rays start at the first visible
// brick and end after the last one; rays that meet none are never cast. Gaps between visible
// bricks along a ray are still sampled, so the image is the box's, sample for sample along each
// ray's own grid. GL-free.

#include "core/box.h"
#include "core/bricks/brick_ranges.h"

#include <glm/glm.hpp>

#include <vector>

namespace cornrow::raycaster {

// Triangles (counter-clockwise seen from outside) of every face between a visible brick and an
// invisible one or the outside, each brick cut to `clip` (world units). `box` is the volume's
// world box, `spacing` its voxel size.
std::vector<glm::vec3> visibleBrickFaces(const core::BrickRanges& ranges, const std::vector<bool>& visible,
                                         const core::Box& box, glm::dvec3 spacing, const core::Box& clip);

}  // namespace cornrow::raycaster
