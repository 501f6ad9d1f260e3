#pragma once
// The transfer-function editor's model, GL-free: the points of a transfer function on a canvas
// whose x is t (0 left, 1 right) and whose y is the opacity (0 bottom, 1 top), in normalised
// canvas coordinates. A press on a point selects it and starts a drag; a press on empty canvas
// adds a point there (its colour the function's colour at that t) and drags it; a drag moves the
// selected point in t (kept between its neighbours, so the points stay in order) and opacity; a
// right-click on a point deletes it (the last one stays). The viewer's panel draws the canvas
// and feeds it the mouse; the tests drive it directly.

#include "core/scene/transfer_function.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace cornrow::app::viewer {

class TransferEditor {
public:
    using Points = std::vector<core::TransferPoint>;

    // The point within `radius` (per axis, in canvas units: a pixel radius over the canvas size)
    // nearest to `at`, or none.
    static std::optional<std::size_t> hit(const Points& points, glm::dvec2 at, glm::dvec2 radius);

    // Each returns true when it changed `points` (which must be in ascending t).
    bool press(Points& points, glm::dvec2 at, glm::dvec2 radius);
    bool drag(Points& points, glm::dvec2 at);
    void release() { dragging_ = false; }
    bool remove(Points& points, glm::dvec2 at, glm::dvec2 radius);
    // The selected point's colour (its opacity stays).
    bool setColour(Points& points, glm::dvec3 rgb);

    // Forgets the selection, for a transfer function replaced as a whole (a preset, a file).
    void reset()
    {
        selected_.reset();
        dragging_ = false;
    }
    std::optional<std::size_t> selected() const { return selected_; }
    bool dragging() const { return dragging_; }

private:
    std::optional<std::size_t> selected_;
    bool dragging_ = false;
};

}  // namespace cornrow::app::viewer
