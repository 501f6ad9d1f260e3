#pragma once
// The flags of `cornrow render` (../shared/CLI.md), parsed and validated without GL or files
// beyond the transfer function. Every malformed flag throws InputError naming the flag.

#include "core/box.h"
#include "core/camera.h"
#include "core/intensity_window.h"
#include "core/render_scale.h"
#include "core/scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cornrow::app {

enum class Mode { Axis2D, Axis3D, View, Ray, Reference, Slice };
using core::Compositing;
enum class GradientSource { Rgb8, Rgb16F, OnTheFly };
enum class GradientFilter { CentralDifference, Sobel };
enum class TargetFormat { Rgba8, Rgba16F, Rgba32F };
using core::Projection;

std::string toString(Mode mode);
std::string toString(Compositing compositing);
std::string toString(core::Classification classification);

struct RenderOptions {
    std::string volume;  // spec; the built-in default scene when not given
    Mode mode = Mode::View;
    Compositing compositing = Compositing::Dvr;
    std::optional<double> iso;
    std::optional<int> slices;
    std::optional<double> step;  // in voxels
    std::optional<core::IntensityWindow> window;  // data units; default: the data's min..max
    std::string transferFunction = "ramp";
    bool lighting = false;
    GradientSource gradients = GradientSource::Rgb16F;
    GradientFilter gradientFilter = GradientFilter::CentralDifference;
    bool showGradients = false;
    TargetFormat target = TargetFormat::Rgba32F;
    core::Box clip{glm::dvec3(0.0), glm::dvec3(1.0)};  // normalised box coordinates
    bool opacityCorrection = true;
    core::Classification classification = core::Classification::Post;  // --classification post|preintegrated
    bool jitter = false;
    double earlyExit = core::kDefaultEarlyExit;
    core::RenderScale renderScale;         // --render-scale S|auto
    bool skipEmptySpace = true;           // --empty-space skip|sample (ray, DVR)
    Projection projection = Projection::Perspective;
    double azimuth = 0.0, elevation = 0.0, zoom = 1.0;
    glm::ivec2 size{512, 512};
    int frames = 1;
    std::optional<std::string> out, outFloat, stats;
    bool analyticReference = false;  // --reference-source analytic
    // --mode slice
    int sliceAxis = 2;
    double slicePosition = 0.5;

    std::set<std::string> given;  // the flags that appeared on the command line
};

RenderOptions parseRenderOptions(const std::vector<std::string>& args);

// The flags `mode` does not use, among those given (for a warning).
std::vector<std::string> flagsWithoutEffect(const RenderOptions& options);

}  // namespace cornrow::app
