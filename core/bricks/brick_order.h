#pragma once
// The order in which to composite the cells of a rectilinear grid of bricks front to back
// (GL-free): along every ray from the eye (perspective) or along the viewing direction (ortho), a
// cell the ray meets earlier comes earlier in the list. A ray that crosses a face into the next
// cell moves one index further from the eye's cell along that axis (its coordinates move away
// from the eye's, each monotonically), so the index distance from the eye's cell, summed over the
// axes, grows strictly along every ray: sorting the cells by it is a visibility order, with the
// eye inside the grid as well as outside. For bricked rendering: each brick is drawn whole, in
// this order, and composited under what is in front.

#include "core/box.h"
#include "core/bricks/brick_layout.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace cornrow::core {

// `planes`: per axis, the cells' faces in ascending order (planes[a].size() - 1 cells along a).
// Perspective: `eyeOrForward` is the eye; ortho: the viewing direction. Every cell once.
std::vector<glm::ivec3> visibilityOrder(const std::array<std::vector<double>, 3>& planes, bool ortho,
                                        const glm::dvec3& eyeOrForward);

// The bricks of a bricked frame: those it draws (visible, and within the clip box) of all, and
// where a frame drawn in several calls goes on (BrickSpan): `drawn` once it is done.
struct BrickCount {
    std::size_t drawn = 0, total = 0;
    std::size_t next = 0;
    bool done() const { return next >= drawn; }
};

// Which of a bricked frame's bricks (in visibility order) one call draws. The viewer draws a
// frame whose bricks stream over several calls, showing each call's picture: every call but the
// first goes on from where the last stopped, on the same target, scene and view, and keeps what
// they composited. The bricks are drawn as in one call, so the finished frame is the same.
struct BrickSpan {
    std::size_t first = 0;  // 0: a new frame (the target is cleared)
    // Stop after the brick (its upload and draw) that passes this; at least one is drawn.
    double budgetMs = std::numeric_limits<double>::infinity();
};

// A brick to draw and the part of the world it samples: the box it owns cut to the clip box.
struct BrickPart {
    glm::ivec3 brick;
    Box part;
};

// The bricks a frame draws, front to back: those `visible` marks (every one where it is null)
// whose owned box meets the clip box. `planes` from layout.planes().
std::vector<BrickPart> visibleParts(const BrickLayout& layout, const std::array<std::vector<double>, 3>& planes,
                                    const Box& clip, const std::vector<bool>* visible, bool ortho,
                                    const glm::dvec3& eyeOrForward);

}  // namespace cornrow::core
