#include "core/scene/sample_filter.h"

#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace cornrow::core {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The largest of the opacity and premultiplied colour changes between two classifications.
double change(const glm::dvec4& a, const glm::dvec4& b)
{
    const glm::dvec3 ca = glm::dvec3(a) * std::clamp(a.a, 0.0, 1.0), cb = glm::dvec3(b) * std::clamp(b.a, 0.0, 1.0);
    return std::max({std::abs(a.a - b.a), std::abs(ca.x - cb.x), std::abs(ca.y - cb.y), std::abs(ca.z - cb.z)});
}

// Per unit of t: the steepest segment of the piecewise linear function.
double slopeOverT(const TransferFunction& tf)
{
    double slope = 0.0;
    const auto& points = tf.points();
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const double d = change(points[i].rgba, points[i + 1].rgba);
        if (d <= 0.0)
            continue;
        const double dt = points[i + 1].t - points[i].t;
        slope = std::max(slope, dt > 0.0 ? d / dt : kInfinity);
    }
    return slope;
}

// A 2D function's boxes along t: each ramps from 0 to its colour over the outer soft/2 of its width.
double slopeOverT(const TransferFunction2D& tf)
{
    double slope = 0.0;
    for (const TransferBox& box : tf.boxes()) {
        const double d = change(box.rgba, glm::dvec4(box.rgba.r, box.rgba.g, box.rgba.b, 0.0));
        const double margin = 0.5 * box.soft * (box.t.y - box.t.x);
        if (d > 0.0)
            slope = std::max(slope, margin > 0.0 ? d / margin : kInfinity);
    }
    return slope;
}

std::string formatted(double v)
{
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
}

}  // namespace

double classificationSlope(const Classifier& classifier, const TextureMapping& mapping)
{
    const double width = mapping.window(classifier.window.centre, classifier.window.width).y;
    const double overT = classifier.transferFunction2D ? slopeOverT(*classifier.transferFunction2D)
                                                       : slopeOverT(classifier.transferFunction);
    if (overT == 0.0)
        return 0.0;
    return width > 0.0 ? overT / width : kInfinity;
}

glm::dvec2 steepRange(const Scene& scene, const TextureMapping& mapping)
{
    const glm::vec2 window = mapping.window(scene.classifier.window.centre, scene.classifier.window.width);
    const double low = window.x - 0.5 * window.y;
    // In t; the window maps it onto texture values (a zero width: everything changes at the centre).
    glm::dvec2 t(1.0, 0.0);
    if (scene.compositing == Compositing::Mip) {
        t = {0.0, 1.0};
    } else if (scene.classifier.transferFunction2D) {
        for (const TransferBox& box : scene.classifier.transferFunction2D->boxes())
            t = {std::min(t.x, box.t.x), std::max(t.y, box.t.y)};
    } else {
        const auto& points = scene.classifier.transferFunction.points();
        for (std::size_t i = 0; i + 1 < points.size(); ++i)
            if (change(points[i].rgba, points[i + 1].rgba) > 0.0)
                t = {std::min(t.x, points[i].t), std::max(t.y, points[i + 1].t)};
    }
    if (t.x > t.y)
        return {1.0, 0.0};
    return {low + std::max(t.x, 0.0) * window.y - kFilterError, low + std::min(t.y, 1.0) * window.y + kFilterError};
}

FilterChoice chooseFilter(const Scene& scene, const TextureMapping& mapping)
{
    FilterChoice c;
    c.requested = scene.filter;
    if (scene.compositing == Compositing::Iso) {
        c.exact = scene.filter == Filter::Exact;
        c.reason = c.exact ? "asked for" : "an isosurface: the filter's error moves the surface by a fraction of a voxel";
        if (c.exact)
            c.steepRange = steepRange(scene, mapping);
        return c;
    }
    if (scene.compositing == Compositing::Mip) {
        const double width = mapping.window(scene.classifier.window.centre, scene.classifier.window.width).y;
        c.slope = width > 0.0 ? 1.0 / width : kInfinity;
    } else {
        c.slope = classificationSlope(scene.classifier, mapping);
    }
    c.sensitivity = c.slope * kFilterQuantum;
    switch (scene.filter) {
    case Filter::Exact:
        c.exact = true;
        c.reason = "asked for";
        break;
    case Filter::Hardware:
        c.reason = "asked for";
        break;
    case Filter::Auto:
        c.exact = c.sensitivity > kFilterErrorBudget;
        c.reason = std::string(scene.compositing == Compositing::Mip ? "the window" : "the classification") +
                   " changes by " + formatted(c.sensitivity) + " within the filter's 1/256, " +
                   (c.exact ? "over" : "within") + " the budget " + formatted(kFilterErrorBudget);
        break;
    }
    if (c.exact)
        c.steepRange = steepRange(scene, mapping);
    return c;
}

}  // namespace cornrow::core
