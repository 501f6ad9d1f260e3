#pragma once
// Classification, CLI.md: value -> window -> t -> transfer function -> opacity correction. The
// GLSL twin is shaders/common_classify.glsl; the CPU reference uses this one.

#include "core/intensity_window.h"
#include "core/transfer_function.h"

#include <cmath>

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

struct Classifier {
    IntensityWindow window;
    TransferFunction transferFunction = TransferFunction::preset("ramp");
    bool opacityCorrection = true;
    // ds0, the distance at which the transfer function's opacities hold: one voxel of the
    // smallest spacing, in world units (mm).
    double referenceDistance = 1.0;
};

}  // namespace cornrow::core
