#pragma once
// The split view's third pane, GL-free: |luminance difference| x kDifferenceGain of two frames
// as a black-red-yellow-white heat map, the colour scale its bar shows, and the PSNR of the pair.

#include "core/image/image.h"

#include <glm/glm.hpp>

namespace cornrow::app::viewer {

inline constexpr float kDifferenceGain = 10.0f;

// The colour of a scaled difference e in [0, 1] (clamped): black, red at 1/3, yellow at 2/3, white.
glm::vec3 heatColour(float e);
// Same sizes; the luminance uses Rec. 709's weights.
core::Image differenceHeatMap(const core::Image& a, const core::Image& b);
// dB, peak 1 (infinite for equal frames).
double framePsnr(const core::Image& a, const core::Image& b);

}  // namespace cornrow::app::viewer
