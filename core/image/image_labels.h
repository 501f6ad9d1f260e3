#pragma once
// The orientation letters (orientation.h's EdgeLabels) drawn into an image, white on a black
// outline, at the middle of each edge: what a radiology viewer shows around a slice or a 3D view.
// A built-in 5x7 font of the six letters R, L, A, P, S, I; scaled with the image.

#include "core/image/image.h"
#include "core/volume/orientation.h"

namespace cornrow::core {

void drawEdgeLabels(Image& image, const EdgeLabels& labels);

}  // namespace cornrow::core
