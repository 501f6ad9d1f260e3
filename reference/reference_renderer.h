#pragma once
// The reference: a CPU ray caster in double precision of the same model as the GPU modes, the
// ground truth they converge to. Per pixel one ray through the pixel centre, clipped to the clip
// box analytically, cut into fine sub-intervals (1/16 voxel by default). Reconstruction is
// trilinear on the voxel grid with the texture's conventions (voxel centres at (i + 0.5) / n,
// clamped at the edges, non-finite values replaced as the texture replaces them), or the volume's
// analytic function itself where it has one.
// DVR takes the scalar as linear over each sub-interval and integrates the emission-absorption
// model across it exactly: the window's clamp, the transfer function's breakpoints and the
// opacity (core/scene/preintegration.h), with Blinn-Phong (same headlight and threshold as the GPU
// modes) from the gradient at the sub-interval's ends, linear between them. So its error is the linearisation of the
// scalar and of the shading, second order in the step, whatever the steepness of the transfer
// function; no early termination. With opacity correction off the model is the samples
// themselves, and the reference composites its own (one per sub-interval, uncorrected). MIP and
// isosurfaces sample each sub-interval at its middle; isosurfaces are refined by bisection.
// Rows run in parallel; the result does not depend on the number of threads.

#include "core/scene/camera.h"
#include "core/image/image.h"
#include "core/scene/scene.h"

namespace cornrow::reference {

enum class ReferenceSource { Grid, Analytic };

struct ReferenceSettings {
    double step = 1.0 / 16;  // voxels of the smallest spacing
    ReferenceSource source = ReferenceSource::Grid;
    // DVR (opacity corrected, grid source): rays jump over bricks the classifier makes transparent,
    // keeping every sub-interval boundary where it was (the image is the same to the bit), and
    // stop once this opacity is reached (what is left out is at most 1 - opaqueAt of the
    // brightest colour behind: 1e-9 by default, five orders below the reference's own error).
    bool skipEmptySpace = true;
    double opaqueAt = 1.0 - 1e-9;
};

// Throws InputError when the analytic source is asked of a volume without one, or when a lit
// scene has no gradient volume (its largest magnitude sets the unlit threshold).
core::Image renderReference(const core::Scene& scene, const core::Camera& camera, glm::ivec2 size,
                            const ReferenceSettings& settings);

// The reference's own error, from a second render at twice the step: if the error falls with the
// step at any order p >= 1, the difference between the two images (the coarse one's error minus
// the fine one's, (2^p - 1) times the fine one's) bounds the fine image's error. Metrics as
// core::compareImages (RGB channels).
struct ReferenceError {
    double step = 0.0, comparedStep = 0.0;  // voxels
    double rmse = 0.0, maxAbs = 0.0;
    double psnr() const;
};

struct ReferenceImage {
    core::Image image;  // at settings.step
    ReferenceError error;
};

// The error of `image`, rendered by renderReference with `settings`, from the second render.
ReferenceError estimateReferenceError(const core::Scene& scene, const core::Camera& camera, const ReferenceSettings& settings,
                                      const core::Image& image);

// 1.5 times the work of renderReference.
ReferenceImage renderReferenceWithError(const core::Scene& scene, const core::Camera& camera, glm::ivec2 size,
                                        const ReferenceSettings& settings);

}  // namespace cornrow::reference
