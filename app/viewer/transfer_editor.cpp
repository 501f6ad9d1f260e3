// The transfer-function editor's model (app/viewer/transfer_editor.h).

#include "app/viewer/transfer_editor.h"

#include <algorithm>

namespace cornrow::app::viewer {

namespace {

glm::dvec2 clampToCanvas(glm::dvec2 at) { return glm::clamp(at, glm::dvec2(0.0), glm::dvec2(1.0)); }

}  // namespace

std::optional<std::size_t> TransferEditor::hit(const Points& points, glm::dvec2 at, glm::dvec2 radius)
{
    std::optional<std::size_t> nearest;
    double best = 1.0;  // in units of the radius: an ellipse, since the canvas is not square
    for (std::size_t i = 0; i < points.size(); ++i) {
        const glm::dvec2 d = (glm::dvec2(points[i].t, points[i].rgba.a) - at) / glm::max(radius, glm::dvec2(1e-9));
        const double distance = glm::length(d);
        if (distance <= best) {
            best = distance;
            nearest = i;
        }
    }
    return nearest;
}

bool TransferEditor::press(Points& points, glm::dvec2 at, glm::dvec2 radius)
{
    at = clampToCanvas(at);
    dragging_ = true;
    if (const auto i = hit(points, at, radius)) {
        selected_ = i;
        return false;
    }
    // A new point after every point at or before its t, coloured as the function is there.
    const auto after = std::upper_bound(points.begin(), points.end(), at.x, [](double t, const auto& p) { return t < p.t; });
    const glm::dvec4 here = points.empty() ? glm::dvec4(1.0) : core::TransferFunction(points, "editor").evaluate(at.x);
    selected_ = static_cast<std::size_t>(after - points.begin());
    points.insert(after, {at.x, glm::dvec4(glm::dvec3(here), at.y)});
    return true;
}

bool TransferEditor::drag(Points& points, glm::dvec2 at)
{
    if (!dragging_ || !selected_ || *selected_ >= points.size())
        return false;
    at = clampToCanvas(at);
    const std::size_t i = *selected_;
    const double lo = i > 0 ? points[i - 1].t : 0.0;
    const double hi = i + 1 < points.size() ? points[i + 1].t : 1.0;
    core::TransferPoint& p = points[i];
    const core::TransferPoint before = p;
    p.t = std::clamp(at.x, lo, hi);
    p.rgba.a = at.y;
    return p.t != before.t || p.rgba.a != before.rgba.a;
}

bool TransferEditor::remove(Points& points, glm::dvec2 at, glm::dvec2 radius)
{
    const auto i = hit(points, clampToCanvas(at), radius);
    if (!i || points.size() <= 1)
        return false;
    points.erase(points.begin() + static_cast<std::ptrdiff_t>(*i));
    if (selected_ && *selected_ == *i)
        selected_.reset();
    else if (selected_ && *selected_ > *i)
        --*selected_;
    dragging_ = false;
    return true;
}

bool TransferEditor::setColour(Points& points, glm::dvec3 rgb)
{
    if (!selected_ || *selected_ >= points.size())
        return false;
    glm::dvec4& c = points[*selected_].rgba;
    const glm::dvec4 colour(glm::clamp(rgb, glm::dvec3(0.0), glm::dvec3(1.0)), c.a);
    if (colour == c)
        return false;
    c = colour;
    return true;
}

}  // namespace cornrow::app::viewer
