#pragma once
// How a mode samples the volume, as every front end describes it: the planes or the step, the
// ray caster's levers, the render scale, the reference's source; beside it how the GPU modes
// brick the volume and where the single slice lies. A lever a mode does not use is ignored by it
// (app/ warns). GL-free.

#include "core/volume/orientation.h"
#include "core/scene/render_scale.h"
#include "core/scene/scene.h"
#include "reference/reference_renderer.h"
#include "renderer/mode.h"

#include <optional>

namespace cornrow::renderer {

// How the GPU modes hold the volume: bricks of `size` voxels an edge whatever the volume's size
// (else only a volume beyond the texture limit or the budget is bricked, at kDefaultSize), within
// the texture memory `gpuBudgetMiB` (else the driver's, or kDefaultGpuBudgetMiB where it says
// nothing).
struct Bricking {
    std::optional<int> size;
    std::optional<double> gpuBudgetMiB;
    static constexpr int kDefaultSize = 128;
    static constexpr double kDefaultGpuBudgetMiB = 2048;
    bool operator==(const Bricking&) const = default;
};

// Where Mode::Slice's plane lies: the world plane, where along its axis (in [0, 1], towards R, A
// or S), and which side the subject's right is drawn on.
struct SlicePlacement {
    core::SlicePlane plane = core::SlicePlane::Axial;
    double position = 0.5;
    core::Convention convention = core::Convention::Radiological;
    bool operator==(const SlicePlacement&) const = default;
};

struct Sampling {
    std::optional<int> slices;    // the slicers: planes across the clip box (instead of a step)
    // Voxels of the smallest spacing. Default: the ray caster 1, the reference 1/16 (stepFor); the
    // slicers one plane per voxel layer along the axis (axis-aligned) or one voxel apart (view).
    std::optional<double> step;
    bool jitter = false;          // ray: offset each ray's first sample by a per-pixel hash
    double earlyExit = core::kDefaultEarlyExit;  // DVR: stop a pixel at this opacity (1: never)
    bool skipEmptySpace = true;   // GPU modes, DVR: sample only the bricks the classifier can show
    core::RenderScale renderScale;  // GPU modes: draw at this fraction of the image and upsample
    reference::ReferenceSource referenceSource = reference::ReferenceSource::Grid;
    // Not sampling, but what the facade needs beside it to draw the same frame: how the GPU modes
    // hold the volume, and the single slice's plane.
    Bricking bricking;
    SlicePlacement slice;

    static constexpr double kDefaultStep = 1.0;
    static constexpr double kDefaultReferenceStep = 1.0 / 16;
    // The ray caster's and the reference's step.
    double stepFor(Mode mode) const
    {
        return step.value_or(mode == Mode::Reference ? kDefaultReferenceStep : kDefaultStep);
    }
    bool operator==(const Sampling&) const = default;
};

}  // namespace cornrow::renderer
