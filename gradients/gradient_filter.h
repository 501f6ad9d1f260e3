#pragma once
// The gradient volume: central differences (default) or the 3x3x3 Sobel operator, in world units
// (data units per mm, each axis divided by its spacing), computed once per volume, on all cores.
// Borders use one-sided differences (the neighbour outside is the border voxel itself, and the
// distance is the real one), so a linear ramp has the same gradient everywhere. Non-finite voxels
// enter as the texture sees them (NaN and -Inf as the minimum, +Inf as the maximum), so no
// gradient is NaN.
// Packing for the GPU is core::packGradients.

#include "core/volume/gradient_volume.h"
#include "core/volume/volume.h"

#include <cstdint>
#include <optional>
#include <string>

namespace cornrow::gradients {

enum class GradientMethod { CentralDifference, Sobel };

// Throws InputError where the gradient volume (wholeGradientBytes) does not fit memory.
core::GradientVolume computeGradients(const core::Volume& volume,
                                      GradientMethod method = GradientMethod::CentralDifference);
std::uintmax_t wholeGradientBytes(const core::Volume& volume);
// Where they do not fit: why, as the one line that refuses what needs them whole (the lit
// reference); none where they fit.
std::optional<std::string> wholeGradientRefusal(const core::Volume& volume);

// Out of core: the same gradients by region (core::GradientVolume::region), for bricks, made when
// asked and never all at once; a pass over the volume (a slab at a time) finds their largest
// magnitude first. `volume` must outlive the result.
core::GradientVolume gradientsByRegion(const core::Volume& volume, GradientMethod method = GradientMethod::CentralDifference);

}  // namespace cornrow::gradients
