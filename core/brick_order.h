#pragma once
// The order in which to composite the cells of a rectilinear grid of bricks front to back
// (GL-free): along every ray from the eye (perspective) or along the viewing direction (ortho), a
// cell the ray meets earlier comes earlier in the list. A ray that crosses a face into the next
// cell moves one index further from the eye's cell along that axis (its coordinates move away
// from the eye's, each monotonically), so the index distance from the eye's cell, summed over the
// axes, grows strictly along every ray: sorting the cells by it is a visibility order, with the
// eye inside the grid as well as outside. For bricked rendering: each brick is drawn whole, in
// this order, and composited under what is in front.

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace cornrow::core {

// `planes`: per axis, the cells' faces in ascending order (planes[a].size() - 1 cells along a).
// Perspective: `eyeOrForward` is the eye; ortho: the viewing direction. Every cell once.
std::vector<glm::ivec3> visibilityOrder(const std::array<std::vector<double>, 3>& planes, bool ortho,
                                        const glm::dvec3& eyeOrForward);

}  // namespace cornrow::core
