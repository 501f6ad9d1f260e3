#pragma once
// What the levers set: one frame (what `render` renders, each bench row measures and the viewer
// shows), and each front end's own settings beside it. Plain data, GL-free; every field here is
// set by exactly one lever of the registry (levers/registry.h), and a test holds every lever to
// a round trip through each form it has.

#include "core/image/color_format.h"
#include "core/scene/camera.h"
#include "datasets/volume_spec.h"
#include "renderer/mode.h"
#include "renderer/sampling.h"
#include "renderer/scene_builder.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cornrow::levers {

using renderer::Mode;

// The front ends that take levers: `cornrow render`, `cornrow bench`, `cornrow-view`.
enum class Command { Render, Bench, View };

// One frame.
struct FrameOptions {
    std::string volume = datasets::kDefaultVolumeSpec;
    std::optional<int> volumeFrame;  // of a 4D file; none: the first
    // The label layer's volume and its table (app/layer_inputs.h); "none" for no layer even where
    // the volume holds labels itself.
    std::optional<std::string> labelmap, labelTable;
    // The overlays' volumes, one per entry of scene.overlays (app/layer_inputs.h).
    std::vector<std::string> overlays;
    Mode mode = Mode::ViewAligned;
    renderer::SceneSettings scene;
    renderer::Sampling sampling;
    core::CameraSettings camera;
    glm::ivec2 size{512, 512};
    int frames = 1;
    core::ColorFormat target = core::ColorFormat::RGBA32F;

    // In world space: through the volume's orientation.
    core::Camera makeCamera(const core::Volume& volume) const
    {
        return core::makeCamera(camera, volume.extent(), size, volume.boxAxes().axes);
    }
    bool operator==(const FrameOptions&) const = default;
};

// `cornrow render`'s files and overlays.
struct RenderOutputs {
    std::optional<std::string> out, outFloat, stats;
    std::optional<bool> labels;  // default: on for --mode slice
    bool operator==(const RenderOutputs&) const = default;
};

// `cornrow bench`'s own.
struct BenchSettings {
    std::string out;
    bool images = false;  // write each row's image
    double referenceStep = renderer::Sampling::kDefaultReferenceStep;
    // A sweep's rows multiply (64 steps x 100 azimuths is 6400): above this many the bench asks
    // to be told, rather than start hours of work.
    int maxRows = 2000;
    bool operator==(const BenchSettings&) const = default;
};

// `cornrow-view`'s own: what it shows beside the frame.
struct ViewerSettings {
    bool split = false;
    std::optional<Mode> second;  // the split view's other mode, when chosen (else secondMode's default)
    bool panelCollapsed = false;
    bool help = false;
    std::filesystem::path screenshotDir = ".";
    bool operator==(const ViewerSettings&) const = default;
};

struct Options {
    FrameOptions frame;
    RenderOutputs render;
    BenchSettings bench;
    ViewerSettings viewer;

    bool labelsShown() const { return render.labels.value_or(frame.mode == Mode::Slice); }
    bool operator==(const Options&) const = default;
};

}  // namespace cornrow::levers
