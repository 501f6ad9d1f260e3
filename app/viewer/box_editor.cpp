// The 2D transfer function's editor (app/viewer/box_editor.h).

#include "app/viewer/box_editor.h"

#include <algorithm>
#include <cstddef>

namespace cornrow::app::viewer {

namespace {

glm::dvec2 clampToCanvas(glm::dvec2 at) { return glm::clamp(at, glm::dvec2(0.0), glm::dvec2(1.0)); }

// A box's range along the canvas's x (t) or y (g).
glm::dvec2& rangeOf(core::TransferBox& box, int axis) { return axis == 0 ? box.t : box.g; }

bool inside(const core::TransferBox& box, glm::dvec2 at)
{
    return at.x >= box.t.x && at.x <= box.t.y && at.y >= box.g.x && at.y <= box.g.y;
}

// The last box (the one drawn on top) that holds `at`.
std::optional<std::size_t> boxAt(const BoxEditor::Boxes& boxes, glm::dvec2 at)
{
    for (std::size_t i = boxes.size(); i-- > 0;)
        if (inside(boxes[i], at))
            return i;
    return std::nullopt;
}

// The range from the corner that stays to the one the mouse moves, in either order, at least
// kMinBoxSize long and inside [0, 1] (against an edge, the corner that stays gives way).
glm::dvec2 span(double fixed, double moving)
{
    moving = std::clamp(moving, 0.0, 1.0);
    if (moving >= fixed) {
        const double hi = std::max(moving, fixed + BoxEditor::kMinBoxSize);
        return hi > 1.0 ? glm::dvec2(1.0 - BoxEditor::kMinBoxSize, 1.0) : glm::dvec2(fixed, hi);
    }
    const double lo = std::min(moving, fixed - BoxEditor::kMinBoxSize);
    return lo < 0.0 ? glm::dvec2(0.0, BoxEditor::kMinBoxSize) : glm::dvec2(lo, fixed);
}

// `range` moved by `offset` as far as [0, 1] lets it, its length kept.
glm::dvec2 shifted(glm::dvec2 range, double offset)
{
    const double length = range.y - range.x;
    const double lo = std::clamp(range.x + offset, 0.0, 1.0 - length);
    return {lo, std::min(lo + length, 1.0)};
}

}  // namespace

core::TransferBox firstBox(const core::TransferFunction& tf)
{
    core::TransferBox box;
    box.t = {0.3, 1.0};
    box.g = {0.2, 1.0};
    box.rgba = glm::dvec4(glm::clamp(glm::dvec3(tf.evaluate(0.65)), 0.0, 1.0), 0.5);
    box.soft = 0.3;
    return box;
}

std::optional<BoxEditor::Grip> BoxEditor::hit(const Boxes& boxes, glm::dvec2 at, glm::dvec2 radius)
{
    std::optional<Grip> nearest;
    double best = 1.0;  // in units of the radius: an ellipse, since the canvas is not square
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (const glm::ivec2 corner : {glm::ivec2(0, 0), glm::ivec2(1, 0), glm::ivec2(0, 1), glm::ivec2(1, 1)}) {
            const glm::dvec2 p(boxes[i].t[corner.x], boxes[i].g[corner.y]);
            const double distance = glm::length((p - at) / glm::max(radius, glm::dvec2(1e-9)));
            if (distance <= best) {
                best = distance;
                nearest = Grip{i, corner};
            }
        }
    if (nearest)
        return nearest;
    if (const auto i = boxAt(boxes, at))
        return Grip{*i, std::nullopt};
    return std::nullopt;
}

bool BoxEditor::press(Boxes& boxes, glm::dvec2 at, glm::dvec2 radius)
{
    at = clampToCanvas(at);
    pressedAt_ = at;
    if (const auto grip = hit(boxes, at, radius)) {
        selected_ = grip->box;
        corner_ = grip->corner;
        start_ = boxes[grip->box];
        dragging_ = true;
        return false;
    }
    if (boxes.size() >= core::kMaxTransferBoxes) {
        reset();
        return false;
    }
    // Its near corner at the press where it fits, its far corner the one a drag pulls.
    const glm::dvec2 lo = glm::min(at, glm::dvec2(1.0 - kNewBoxSize));
    core::TransferBox box;
    box.t = {lo.x, std::min(lo.x + kNewBoxSize, 1.0)};
    box.g = {lo.y, std::min(lo.y + kNewBoxSize, 1.0)};
    box.rgba = glm::dvec4(1.0, 1.0, 1.0, kNewBoxOpacity);
    box.soft = kNewBoxSoft;
    boxes.push_back(box);
    selected_ = boxes.size() - 1;
    corner_ = glm::ivec2(1);
    start_ = box;
    dragging_ = true;
    return true;
}

bool BoxEditor::drag(Boxes& boxes, glm::dvec2 at)
{
    if (!dragging_)
        return false;
    core::TransferBox* box = selectedIn(boxes);
    if (!box)
        return false;
    const glm::dvec2 offset = clampToCanvas(at) - pressedAt_;
    const core::TransferBox before = *box;
    for (int axis = 0; axis < 2; ++axis) {
        const glm::dvec2& from = rangeOf(start_, axis);
        if (!corner_) {
            rangeOf(*box, axis) = shifted(from, offset[axis]);
            continue;
        }
        const bool upper = (*corner_)[axis] == 1;
        rangeOf(*box, axis) = span(upper ? from.x : from.y, (upper ? from.y : from.x) + offset[axis]);
    }
    return !(*box == before);
}

bool BoxEditor::remove(Boxes& boxes, glm::dvec2 at)
{
    const auto i = boxAt(boxes, clampToCanvas(at));
    if (!i)
        return false;
    boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(*i));
    if (selected_ && *selected_ == *i)
        selected_.reset();
    else if (selected_ && *selected_ > *i)
        --*selected_;
    dragging_ = false;
    return true;
}

bool BoxEditor::setColour(Boxes& boxes, glm::dvec3 rgb)
{
    core::TransferBox* box = selectedIn(boxes);
    if (!box)
        return false;
    const glm::dvec4 rgba(glm::clamp(rgb, glm::dvec3(0.0), glm::dvec3(1.0)), box->rgba.a);
    if (rgba == box->rgba)
        return false;
    box->rgba = rgba;
    return true;
}

bool BoxEditor::setOpacity(Boxes& boxes, double opacity)
{
    core::TransferBox* box = selectedIn(boxes);
    opacity = std::clamp(opacity, 0.0, 1.0);
    if (!box || box->rgba.a == opacity)
        return false;
    box->rgba.a = opacity;
    return true;
}

bool BoxEditor::setSoft(Boxes& boxes, double soft)
{
    core::TransferBox* box = selectedIn(boxes);
    soft = std::clamp(soft, 0.0, 1.0);
    if (!box || box->soft == soft)
        return false;
    box->soft = soft;
    return true;
}

core::TransferBox* BoxEditor::selectedIn(Boxes& boxes) const
{
    return selected_ && *selected_ < boxes.size() ? &boxes[*selected_] : nullptr;
}

}  // namespace cornrow::app::viewer
