#pragma once
// The reference: a CPU ray caster in double precision of the same model as the GPU modes, the
// ground truth they converge to. Per pixel one ray through the pixel centre, clipped to the clip
// box analytically; each step an interval sampled at its middle (as the GPU ray caster), with a
// fine step (1/16 voxel by default). Reconstruction is trilinear on the voxel grid with the
// texture's conventions (voxel centres at (i + 0.5) / n, clamped at the edges, non-finite values
// replaced as the texture replaces them), or the volume's analytic function itself where it has
// one. Classification evaluates the transfer function exactly (no lookup table), then opacity
// correction, Blinn-Phong with the same headlight and threshold, and DVR (no early
// termination), MIP or isosurface compositing. Rows run in parallel; the result does not depend
// on the number of threads.

#include "core/camera.h"
#include "core/image.h"
#include "core/scene.h"

namespace cornrow::raycaster {

enum class ReferenceSource { Grid, Analytic };

struct ReferenceSettings {
    double step = 1.0 / 16;  // voxels of the smallest spacing
    ReferenceSource source = ReferenceSource::Grid;
};

// Throws InputError when the analytic source is asked of a volume without one, or when a lit
// scene has no gradient volume (its largest magnitude sets the unlit threshold).
core::Image renderReference(const core::Scene& scene, const core::Camera& camera, glm::ivec2 size,
                            const ReferenceSettings& settings);

}  // namespace cornrow::raycaster
