#pragma once
// Overlays: further scalar volumes (a second modality, a statistical or probability map) drawn
// with the intensity volume, each on its own grid and placed by its own orientation, read in its
// own normalised coordinates through one matrix from the intensity box's (as a label layer is),
// classified by its own window and 1D transfer function, and combined per sample with what the
// layers below give, by one operator each, in the order given:
//   mix   emission-absorption mixing: extinctions add, colours weighted by extinction
//   max   the larger of the two, per premultiplied component
//   mask  what is below, only where the overlay's value reaches its threshold (its own classification unused)
//   sum   what is below plus `weight` times the overlay, premultiplied, clamped
//   over  the overlay over what is below (premultiplied `over`)
// Colours are straight and opacities hold at the reference distance; the combination is then
// opacity corrected once, as a single sample. The GLSL twin is shaders/common_layers.glsl; the
// reference samples each overlay trilinearly with the texture's conventions and calls these.

#include "core/scene/intensity_window.h"
#include "core/scene/transfer_function.h"
#include "core/volume/volume.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace cornrow::core {

enum class OverlayOperator { Mix, Max, Mask, Sum, Over };

// The shader's texture units and its unrolled combinations hold this many.
inline constexpr int kMaxOverlays = 8;

struct OverlayLayer {
    const Volume* volume = nullptr;
    glm::dmat4 boxToOverlay{1.0};  // the intensity's normalised box coordinates -> the overlay's
    IntensityWindow window;        // data units of the overlay
    TransferFunction transferFunction = TransferFunction::preset("heat");
    OverlayOperator op = OverlayOperator::Mix;
    double threshold = 0.0;  // mask: the overlay's value (data units) at which a sample passes
    double weight = 1.0;     // sum: the overlay's weight
};

// The overlay's normalised coordinates of p (the intensity's normalised box coordinates).
inline glm::dvec3 overlayCoordinate(const OverlayLayer& o, const glm::dvec3& p)
{
    return glm::dvec3(o.boxToOverlay * glm::dvec4(p, 1.0));
}

// Opacities are clamped below 1 for their extinction, so that an opaque layer's weight is
// finite; the combined opacity itself is exact.
inline constexpr double kMixOpacityLimit = 1.0 - 1.0 / 4096.0;

inline double extinction(double alpha)
{
    return -std::log(1.0 - std::clamp(alpha, 0.0, kMixOpacityLimit));
}

// `below` and `layer` straight RGBA at the reference distance; `passes` the mask's test.
inline glm::dvec4 combineLayer(OverlayOperator op, const glm::dvec4& below, const glm::dvec4& layer, bool passes, double weight)
{
    const auto premultiplied = [](const glm::dvec4& c) { return glm::dvec4(glm::dvec3(c) * c.a, c.a); };
    const auto straight = [](const glm::dvec4& p) {
        const double a = std::clamp(p.a, 0.0, 1.0);
        return p.a > 0.0 ? glm::dvec4(glm::clamp(glm::dvec3(p) / p.a, 0.0, 1.0), a) : glm::dvec4(0.0);
    };
    switch (op) {
    case OverlayOperator::Mix: {
        const double tb = extinction(below.a), tl = extinction(layer.a), sum = tb + tl;
        const double alpha = 1.0 - (1.0 - std::clamp(below.a, 0.0, 1.0)) * (1.0 - std::clamp(layer.a, 0.0, 1.0));
        return sum > 0.0 ? glm::dvec4((glm::dvec3(below) * tb + glm::dvec3(layer) * tl) / sum, alpha) : glm::dvec4(0.0);
    }
    case OverlayOperator::Max:
        return straight(glm::max(premultiplied(below), premultiplied(layer)));
    case OverlayOperator::Mask:
        return passes ? below : glm::dvec4(glm::dvec3(below), 0.0);
    case OverlayOperator::Sum:
        return straight(premultiplied(below) + weight * premultiplied(layer));
    case OverlayOperator::Over:
        return straight(premultiplied(layer) + (1.0 - std::clamp(layer.a, 0.0, 1.0)) * premultiplied(below));
    }
    return below;
}

// The overlay's value (data units, trilinear) classified and combined with `below`.
inline glm::dvec4 applyOverlay(const OverlayLayer& o, const glm::dvec4& below, double value)
{
    const bool passes = value >= o.threshold;
    const glm::dvec4 layer = o.op == OverlayOperator::Mask ? glm::dvec4(0.0) : o.transferFunction.evaluate(o.window.apply(value));
    return combineLayer(o.op, below, layer, passes, o.weight);
}

}  // namespace cornrow::core
