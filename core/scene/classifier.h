#pragma once
// The classifier (docs/cli.md): value -> window -> t -> transfer function -> opacity correction,
// post-classified or pre-integrated. The GLSL twin is shaders/common_classify.glsl (with
// common_preintegrate.glsl); the CPU reference integrates the same transfer function and window
// exactly across each sub-interval (core/scene/preintegration.h) instead of per sample, and
// composites samples with these terms only where opacity correction is off.

#include "core/scene/intensity_window.h"
#include "core/scene/transfer_function.h"
#include "core/scene/transfer_function_2d.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace cornrow::core {

// Opacity correction (Engel et al., Real-Time Volume Graphics, section 9.1):
// a' = 1 - (1 - a)^(ds / ds0). Exact at a = 0 and a = 1 for any positive ratio.
inline double correctOpacity(double alpha, double distanceRatio)
{
    if (!(alpha > 0.0))
        return 0.0;
    if (alpha >= 1.0)
        return 1.0;
    return 1.0 - std::pow(1.0 - alpha, distanceRatio);
}

// Post-classification classifies each sample; pre-integration classifies each segment between two
// samples from its front and back value (core/scene/preintegration.h, shaders/common_preintegrate.glsl).
enum class Classification { Post, Preintegrated };

struct Classifier {
    IntensityWindow window;
    Classification classification = Classification::Post;
    TransferFunction transferFunction = TransferFunction::preset("ramp");
    bool opacityCorrection = true;
    // Classification by boundary: a function of (t, g) in place of the 1D one, and Levoy's
    // modulation of the opacity by g (g: the gradient magnitude over the gradient volume's largest).
    std::optional<TransferFunction2D> transferFunction2D;
    bool gradientOpacity = false;
    bool readsGradient() const { return transferFunction2D.has_value() || gradientOpacity; }
    // The largest opacity a sample whose t lies in [t0, t1] may have, whatever its gradient
    // (gradient opacity only lowers it): what empty-space skipping asks.
    double maxOpacity(double t0, double t1) const
    {
        return transferFunction2D ? transferFunction2D->maxOpacity(t0, t1) : transferFunction.maxOpacity(t0, t1);
    }
    // ds0, the distance at which the transfer function's opacities hold: one voxel of the
    // smallest spacing, in world units (mm).
    double referenceDistance = 1.0;
};

// One sample's straight colour and opacity at ds0 from its value and its gradient magnitude
// g in [0, 1] (read only where the classifier reads it): the twin of classifyValue in
// shaders/common_layers.glsl.
inline glm::dvec4 classifyValue(const Classifier& c, double value, double g)
{
    const double t = c.window.apply(value);
    glm::dvec4 rgba = c.transferFunction2D ? c.transferFunction2D->evaluate(t, g) : c.transferFunction.evaluate(t);
    if (c.gradientOpacity)
        rgba.a *= std::clamp(g, 0.0, 1.0);
    return rgba;
}

// The transfer function classified for one fixed sample distance: `size` entries at
// t = i / (size - 1), premultiplied colour and opacity corrected for `distanceRatio` (when
// `correct`). A renderer whose samples all stand for the same distance looks this up instead of
// classifying each sample (one fetch, no pow); the table is smooth wherever the function is, so
// interpolating it differs from classifying the interpolated t by O(1/size^2).
inline std::vector<glm::vec4> classifiedLookupTable(const TransferFunction& tf, int size, double distanceRatio,
                                                    bool correct)
{
    std::vector<glm::vec4> table = tf.lookupTable(size);
    for (glm::vec4& entry : table) {
        const double a = correct ? correctOpacity(entry.a, distanceRatio) : std::clamp<double>(entry.a, 0.0, 1.0);
        entry = glm::vec4(glm::dvec3(entry) * a, a);
    }
    return table;
}

}  // namespace cornrow::core
