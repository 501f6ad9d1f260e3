#pragma once
// The one way from a volume and the settings a user gives to a scene a mode can render: the
// default window (the data's range), the reference distance (one voxel of the smallest spacing),
// the transfer function, and gradients exactly when the mode, the compositing and the lighting
// need them. Every combination a mode cannot render is refused here, before any GL work, with a
// core::SceneError that names the settings in conflict: the builder asks the renderer's own GL-free
// check, so each refusal is written once.

#include "core/box.h"
#include "core/volume/gradient_volume.h"
#include "core/scene/intensity_window.h"
#include "core/scene/lighting.h"
#include "core/scene/scene.h"
#include "core/scene/transfer_function.h"
#include "core/volume/volume.h"
#include "gradients/gradient_filter.h"
#include "renderer/mode.h"
#include "renderer/sampling.h"

#include <map>
#include <optional>
#include <utility>

namespace cornrow::renderer {

enum class GradientSource { Rgb8, Rgb16F, OnTheFly };

// What the frame shows, as the user sets it.
struct SceneSettings {
    // Data units; default: the transfer function's own window where it is in data units, else
    // SceneCache::defaultWindow(). Both at once are refused.
    std::optional<core::IntensityWindow> window;
    core::TransferFunction transferFunction = core::TransferFunction::preset("ramp");
    core::Classification classification = core::Classification::Post;
    bool opacityCorrection = true;
    core::Lighting lighting;  // off unless enabled
    GradientSource gradientSource = GradientSource::Rgb16F;
    gradients::GradientMethod gradientFilter = gradients::GradientMethod::CentralDifference;
    bool showGradients = false;
    core::Compositing compositing = core::Compositing::Dvr;
    std::optional<double> iso;  // data units; default: the window's centre
    core::Box clip{glm::dvec3(0.0), glm::dvec3(1.0)};  // normalised box coordinates
    bool operator==(const SceneSettings&) const = default;
};

// The default window's percentiles of the finite values, as fractions.
inline constexpr std::pair<double, double> kDefaultWindowPercentiles{0.005, 0.995};

// What the scenes of one volume derive from it, computed on first use and kept: its value range
// and its gradient volume for each filter (the largest CPU object a scene holds). The volume
// must outlive this object; the gradient volumes stay where they are while it lives.
class SceneCache {
public:
    explicit SceneCache(const core::Volume& volume) : volume_(volume) {}
    const core::Volume& volume() const { return volume_; }
    const core::IntensityWindow& dataRange();
    // The window a scene gets when none is given: the 0.5th to 99.5th percentile of the finite
    // values, so that a few bright outliers do not blank the picture (the data's range where the
    // percentiles coincide, as in a two-valued volume).
    const core::IntensityWindow& defaultWindow();
    const core::GradientVolume& gradients(gradients::GradientMethod filter);

private:
    const core::Volume& volume_;
    std::optional<core::IntensityWindow> range_;
    std::optional<core::IntensityWindow> defaultWindow_;
    std::map<gradients::GradientMethod, core::GradientVolume> gradients_;
};

// The scene `mode` renders. Throws core::SceneError, before any GL work and before computing
// gradients, where `mode` cannot render it: the renderer's own refusal, and the sampling's.
core::Scene buildScene(SceneCache& data, Mode mode, const SceneSettings& settings, const Sampling& sampling);

}  // namespace cornrow::renderer
