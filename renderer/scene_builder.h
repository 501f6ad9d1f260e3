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
#include "core/scene/label_layer.h"
#include "core/scene/label_table.h"
#include "core/volume/label_map.h"
#include "core/scene/lighting.h"
#include "core/scene/scene.h"
#include "core/scene/transfer_function.h"
#include "core/volume/volume.h"
#include "gradients/gradient_filter.h"
#include "renderer/mode.h"
#include "renderer/sampling.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cornrow::renderer {

enum class GradientSource { Rgb8, Rgb16F, OnTheFly };

// The surface style's intensity around the regions: its transfer function's opacity times this,
// so that the regions show within the tissue around them.
inline constexpr double kDefaultLabelContext = 0.02;

// A label layer as the user sets it; the label volume and its table come with the SceneCache.
struct LabelSettings {
    std::string show = "*";    // ids, names, patterns (core::selectLabels)
    std::string opacity;       // NAME=A,... over the table's (core::labelOpacities)
    core::LabelStyle style = core::LabelStyle::Surface;
    double context = kDefaultLabelContext;
    bool operator==(const LabelSettings&) const = default;
};

// An overlay as the user sets it; its volume comes with the SceneCache (core/scene/overlay_layer.h).
struct OverlaySettings {
    // Data units of the overlay; default: its transfer function's own where that is in data
    // units, else the 0.5th..99.5th percentile of its values.
    std::optional<core::IntensityWindow> window;
    core::TransferFunction transferFunction = core::TransferFunction::preset("heat");
    core::OverlayOperator op = core::OverlayOperator::Mix;
    std::optional<double> threshold;  // mask, data units; default: the window's centre
    double weight = 1.0;              // sum
    bool visible = true;              // a hidden overlay is left out of the scene (the viewer's layer list)
    bool operator==(const OverlaySettings&) const = default;
};

// What the frame shows, as the user sets it.
struct SceneSettings {
    // Data units; default: the transfer function's own window where it is in data units, else
    // SceneCache::defaultWindow(). Both at once are refused.
    std::optional<core::IntensityWindow> window;
    core::TransferFunction transferFunction = core::TransferFunction::preset("ramp");
    core::Classification classification = core::Classification::Post;
    core::Filter filter = core::Filter::Auto;  // the GPU modes' interpolation of the scalar
    bool opacityCorrection = true;
    core::Lighting lighting;  // off unless enabled
    GradientSource gradientSource = GradientSource::Rgb16F;
    gradients::GradientMethod gradientFilter = gradients::GradientMethod::CentralDifference;
    bool showGradients = false;
    core::Compositing compositing = core::Compositing::Dvr;
    std::optional<double> iso;  // data units; default: the window's centre
    core::Box clip{glm::dvec3(0.0), glm::dvec3(1.0)};  // normalised box coordinates
    LabelSettings labels;  // read where the cache has label data
    std::vector<OverlaySettings> overlays;  // one per overlay volume of the cache, in order
    // Classification by boundary (core/scene/transfer_function_2d.h): in place of the 1D function,
    // and Levoy's gradient-magnitude opacity.
    std::optional<core::TransferFunction2D> transferFunction2D;
    bool gradientOpacity = false;
    bool operator==(const SceneSettings&) const = default;
};

// The default window's percentiles of the finite values, as fractions.
inline constexpr std::pair<double, double> kDefaultWindowPercentiles{0.005, 0.995};

// What the scenes of one volume derive from it, computed on first use and kept: its value range
// and its gradient volume for each filter (the largest CPU object a scene holds). The volume
// must outlive this object; the gradient volumes stay where they are while it lives.
class SceneCache {
public:
    // `labels` and `overlays`, where given, must outlive this object too.
    explicit SceneCache(const core::Volume& volume, const core::LabelData* labels = nullptr,
                        std::vector<const core::Volume*> overlays = {});
    const core::Volume& volume() const { return volume_; }
    std::size_t overlayCount() const { return overlays_.size(); }
    // The cache of overlay i's own volume (its window and range).
    SceneCache& overlay(std::size_t i) { return *overlays_.at(i); }
    const core::LabelData* labels() const { return labels_; }
    // The layer these settings make of the label data, kept (with the surface style's derived
    // volumes) for the last few settings asked: the scenes that point to it stay valid while
    // they are among them. Throws SceneError naming the selection or the opacities for a name,
    // pattern or id the table lacks.
    const core::LabelLayer& labelLayer(const LabelSettings& settings);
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
    const core::LabelData* labels_ = nullptr;
    std::vector<std::unique_ptr<SceneCache>> overlays_;
    struct Layer {
        LabelSettings settings;
        std::unique_ptr<core::LabelLayer> layer;
        std::shared_ptr<const core::LabelSurface> surface;
        std::vector<bool> shown;
    };
    std::vector<Layer> layers_;  // most recent last
};

// The scene `mode` renders. Throws core::SceneError, before any GL work and before computing
// gradients, where `mode` cannot render it: the renderer's own refusal, and the sampling's.
core::Scene buildScene(SceneCache& data, Mode mode, const SceneSettings& settings, const Sampling& sampling);

}  // namespace cornrow::renderer
