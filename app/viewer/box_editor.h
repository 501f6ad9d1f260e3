#pragma once
// The 2D transfer function's editor, GL-free: the boxes of a core::TransferFunction2D on a
// canvas whose x is t (0 left, 1 right) and whose y is the gradient magnitude g (0 bottom, 1
// top), in normalised canvas coordinates. A press near a box's corner grabs that corner and a
// drag resizes the box (the opposite corner stays; the box turns over where the corner crosses
// it); a press inside a box selects it and a drag moves it; a press on empty canvas adds a box
// there (kNewBoxSize square, white at opacity 0.5, soft 0.3) and a drag resizes it from its far
// corner. Every box stays inside [0, 1]^2 and at least kMinBoxSize wide and tall, so the boxes
// always make a valid function. A right-click in a box deletes it; deleting the last leaves no
// boxes, which the viewer takes as no 2D function (the frame goes back to its 1D function).
// Where boxes overlap, the later one (drawn on top) is hit. The viewer's panel draws the canvas
// and feeds it the mouse; the tests drive it directly.

#include "core/scene/transfer_function.h"
#include "core/scene/transfer_function_2d.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace cornrow::app::viewer {

// The box a 2D function starts from: the upper values (t 0.3 to 1) where they change (g 0.2 to
// 1), coloured as the 1D function `tf` is at t = 0.65, at opacity 0.5, soft 0.3.
core::TransferBox firstBox(const core::TransferFunction& tf);

class BoxEditor {
public:
    using Boxes = std::vector<core::TransferBox>;
    static constexpr double kNewBoxSize = 0.1;
    static constexpr double kMinBoxSize = 0.01;
    static constexpr double kNewBoxOpacity = 0.5;
    static constexpr double kNewBoxSoft = 0.3;

    // What a press at `at` would grab: a box and, where `at` is within `radius` (per axis, in
    // canvas units) of one of its corners, that corner (x: 0 the t0 side, 1 the t1 side; y: 0
    // the g0 side, 1 the g1 side). A corner anywhere wins over the inside of a box.
    struct Grip {
        std::size_t box;
        std::optional<glm::ivec2> corner;
    };
    static std::optional<Grip> hit(const Boxes& boxes, glm::dvec2 at, glm::dvec2 radius);

    // Each returns true when it changed `boxes`. A press on empty canvas with kMaxTransferBoxes
    // boxes already adds none: false, and nothing selected.
    bool press(Boxes& boxes, glm::dvec2 at, glm::dvec2 radius);
    bool drag(Boxes& boxes, glm::dvec2 at);
    void release() { dragging_ = false; }
    bool remove(Boxes& boxes, glm::dvec2 at);
    // The selected box's colour, opacity and softness, each clamped to [0, 1].
    bool setColour(Boxes& boxes, glm::dvec3 rgb);
    bool setOpacity(Boxes& boxes, double opacity);
    bool setSoft(Boxes& boxes, double soft);

    // Forgets the selection, for boxes replaced as a whole (a file, a view, the 2D function off).
    void reset()
    {
        selected_.reset();
        dragging_ = false;
    }
    std::optional<std::size_t> selected() const { return selected_; }
    bool dragging() const { return dragging_; }

private:
    core::TransferBox* selectedIn(Boxes& boxes) const;

    std::optional<std::size_t> selected_;
    bool dragging_ = false;
    // The drag: the box and the mouse as they were at the press, and the corner it moves (none:
    // the whole box moves). A drag applies the mouse's offset since the press, so a box grabbed
    // off its corner does not jump to the mouse.
    core::TransferBox start_;
    glm::dvec2 pressedAt_{0.0};
    std::optional<glm::ivec2> corner_;
};

}  // namespace cornrow::app::viewer
