#pragma once
// What the 2D transfer function's canvas shows under its boxes, GL-free: how many voxels fall at
// each (t, g), t the value through the window (clamped to [0, 1], as the classifier takes it) and
// g the gradient magnitude over the gradient volume's largest, so the arcs of the boundaries
// (Kniss et al. 2002, fig. 3) show where a box would pick them out. One pass over the voxels,
// every k-th where the volume holds more than kHistogram2DSamples; the caller keeps it for the
// volume, window and gradient volume it was made for.

#include "core/scene/intensity_window.h"
#include "core/volume/gradient_volume.h"
#include "core/volume/volume.h"

#include <cstddef>
#include <vector>

namespace cornrow::app::viewer {

inline constexpr int kHistogram2DBins = 64;
inline constexpr std::size_t kHistogram2DSamples = std::size_t{16} << 20;

struct Histogram2D {
    int bins = 0;  // along each axis
    // log1p of the count in each bin, t fastest, from g = 0 (the canvas's bottom row) up.
    std::vector<float> counts;
    float max = 0.0f;  // the largest, for the grey scale
    bool empty() const { return counts.empty(); }
    float at(int t, int g) const { return counts[static_cast<std::size_t>(g) * static_cast<std::size_t>(bins) + static_cast<std::size_t>(t)]; }
};

// Non-finite values are left out. Empty (no bins) where the gradient volume is not whole (made by
// region, for a volume whose gradients do not fit memory) or not of this volume's size.
Histogram2D valueGradientHistogram(const core::Volume& volume, const core::IntensityWindow& window,
                                   const core::GradientVolume& gradients, int bins = kHistogram2DBins);

}  // namespace cornrow::app::viewer
