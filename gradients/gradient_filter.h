#pragma once
// The gradient volume: central differences (default) or the 3x3x3 Sobel operator, in world units
// (data units per mm, each axis divided by its spacing), computed once per volume, on all cores.
// Borders use one-sided differences (the neighbour outside is the border voxel itself, and the
// distance is the real one), so a linear ramp has the same gradient everywhere. Non-finite voxels
// enter as the texture sees them (NaN and -Inf as the minimum, +Inf as the maximum), so no
// gradient is NaN.
// Packing for the GPU is core::packGradients.

#include "core/gradient_volume.h"
#include "core/volume.h"

namespace cornrow::gradients {

enum class GradientMethod { CentralDifference, Sobel };

core::GradientVolume computeGradients(const core::Volume& volume,
                                      GradientMethod method = GradientMethod::CentralDifference);

}  // namespace cornrow::gradients
