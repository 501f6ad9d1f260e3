#include "renderer/scene_builder.h"

#include "core/input_limits.h"

#include "core/error.h"
#include "core/volume/volume_statistics.h"
#include "gradients/gradient_filter.h"
#include "raycaster/ray_scene_check.h"
#include "slicer/slice_plan.h"

#include <algorithm>

namespace cornrow::renderer {

using core::SceneError;
using core::Setting;

SceneCache::SceneCache(const core::Volume& volume, const core::LabelData* labels, std::vector<const core::Volume*> overlays)
    : volume_(volume), labels_(labels)
{
    for (const core::Volume* o : overlays)
        overlays_.push_back(std::make_unique<SceneCache>(*o));
}

const core::IntensityWindow& SceneCache::dataRange()
{
    if (!range_) {
        const auto stats = core::computeStatistics(volume_, 1);
        range_ = core::IntensityWindow::fromRange(stats.min, stats.max);
    }
    return *range_;
}

const core::IntensityWindow& SceneCache::defaultWindow()
{
    if (!defaultWindow_) {
        // 4096 bins: the percentiles are accurate to 1/4096 of the range.
        const auto stats = core::computeStatistics(volume_, 4096);
        range_ = core::IntensityWindow::fromRange(stats.min, stats.max);
        const double lo = stats.percentile(kDefaultWindowPercentiles.first);
        const double hi = stats.percentile(kDefaultWindowPercentiles.second);
        defaultWindow_ = hi > lo ? core::IntensityWindow::fromRange(lo, hi) : *range_;
    }
    return *defaultWindow_;
}

const core::GradientVolume& SceneCache::gradients(gradients::GradientMethod filter)
{
    auto it = gradients_.find(filter);
    // Whole where they fit memory; else by region, for bricks (the renderer then bricks).
    if (it == gradients_.end())
        it = gradients_
                 .emplace(filter, gradients::wholeGradientBytes(volume_) <= core::memoryBudgetBytes()
                                      ? gradients::computeGradients(volume_, filter)
                                      : gradients::gradientsByRegion(volume_, filter))
                 .first;
    return it->second;
}

const core::LabelLayer& SceneCache::labelLayer(const LabelSettings& s)
{
    for (const Layer& l : layers_)
        if (l.settings == s)
            return *l.layer;
    if (!labels_)
        throw core::InternalError("a label layer asked of a scene cache without label data");
    const core::LabelData& data = *labels_;
    std::vector<bool> shown;
    std::vector<double> opacity;
    try {
        shown = core::selectLabels(data.table, s.show);
    } catch (const core::InputError& e) {
        throw SceneError({Setting::LabelSelection}, e.what());
    }
    try {
        opacity = core::labelOpacities(data.table, s.opacity);
    } catch (const core::InputError& e) {
        throw SceneError({Setting::LabelOpacity}, e.what());
    }
    auto layer = std::make_unique<core::LabelLayer>();
    layer->map = &data.map;
    layer->style = s.style;
    layer->entries.assign(shown.size(), glm::vec4(0.0f));
    for (const core::Label& l : data.table.labels())
        layer->entries[l.id] = glm::vec4(glm::vec3(l.colour), shown[l.id] ? static_cast<float>(opacity[l.id]) : 0.0f);
    layer->boxToLabel = core::boxToLabel(volume_, data.map);
    // The gradient's step: one voxel of the label volume's smallest spacing, in world units and
    // along each axis of the intensity's normalised box.
    const glm::dmat4& m = data.map.indexToWorld();
    const double labelVoxel = std::min({glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])), glm::length(glm::dvec3(m[2]))});
    layer->gradientDistance = labelVoxel;
    layer->gradientDelta = labelVoxel / volume_.extent();
    std::shared_ptr<const core::LabelSurface> surface;
    if (s.style == core::LabelStyle::Surface) {
        for (const Layer& l : layers_)
            if (l.surface && l.shown == shown)
                surface = l.surface;
        if (!surface)
            surface = std::make_shared<core::LabelSurface>(core::makeLabelSurface(data.map, shown));
        layer->surface = surface.get();
    }
    constexpr std::size_t kKept = 8;
    if (layers_.size() == kKept)
        layers_.erase(layers_.begin());
    layers_.push_back({s, std::move(layer), surface, std::move(shown)});
    return *layers_.back().layer;
}

namespace {

// What only the sampling decides; the scene itself is asked of the renderer that draws it.
void checkSampling(Mode mode, const Sampling& sampling)
{
    if (isSlicer(mode) && sampling.slices && sampling.step)
        throw SceneError({Setting::Sampling}, "the slicers take a number of planes or a step between them, not both");
    if ((mode == Mode::Ray || mode == Mode::Reference) && sampling.slices)
        throw SceneError({Setting::Mode, Setting::Sampling},
                         "the ray caster and the reference take a step along each ray, not a number of planes");
}

// The renderer's own refusal (slicer::checkDrawable, raycaster::checkDrawable); the reference,
// which integrates whatever the classification says, shades and never shows gradient colours.
void checkDrawable(Mode mode, const core::Scene& scene)
{
    if (isSlicer(mode))
        slicer::checkDrawable(scene);
    else if (mode == Mode::Ray || (mode == Mode::Reference && scene.showsGradients()))
        raycaster::checkDrawable(scene);
}

// The overlays shown, each placed on the intensity's box and classified by its own settings.
std::vector<core::OverlayLayer> overlayLayers(SceneCache& data, const SceneSettings& s)
{
    if (s.overlays.size() != data.overlayCount())
        throw core::InternalError("overlay settings for " + std::to_string(s.overlays.size()) + " overlays, volumes for " +
                                  std::to_string(data.overlayCount()));
    std::vector<core::OverlayLayer> layers;
    for (std::size_t i = 0; i < s.overlays.size(); ++i) {
        const OverlaySettings& o = s.overlays[i];
        if (!o.visible)
            continue;
        SceneCache& cache = data.overlay(i);
        if (o.window && o.transferFunction.dataWindow())
            throw SceneError({Setting::Overlays, Setting::TransferFunction},
                             "overlay " + std::to_string(i + 1) + ": its transfer function is given in data units and brings its own window");
        core::OverlayLayer layer;
        layer.volume = &cache.volume();
        layer.boxToOverlay = core::boxToGrid(data.volume(), cache.volume().dims(), cache.volume().indexToWorld());
        layer.window = o.window.value_or(o.transferFunction.dataWindow().value_or(cache.defaultWindow()));
        layer.transferFunction = o.transferFunction;
        layer.op = o.op;
        layer.threshold = o.threshold.value_or(layer.window.centre);
        layer.weight = o.weight;
        layers.push_back(std::move(layer));
    }
    if (layers.size() > static_cast<std::size_t>(core::kMaxOverlays))
        throw SceneError({Setting::Overlays}, std::to_string(layers.size()) + " overlays shown, more than the " +
                                                  std::to_string(core::kMaxOverlays) + " a frame takes");
    return layers;
}

}  // namespace

core::Scene buildScene(SceneCache& data, Mode mode, const SceneSettings& s, const Sampling& sampling)
{
    checkSampling(mode, sampling);
    const core::Volume& volume = data.volume();
    core::Scene scene;
    scene.volume = &volume;
    if (s.window && s.transferFunction.dataWindow())
        throw SceneError({Setting::Window, Setting::TransferFunction},
                         "the transfer function is given in data units and brings its own window");
    scene.classifier.window = s.window.value_or(s.transferFunction.dataWindow().value_or(data.defaultWindow()));
    scene.classifier.transferFunction = s.transferFunction;
    scene.classifier.opacityCorrection = s.opacityCorrection;
    scene.classifier.classification = s.classification;
    scene.filter = s.filter;
    scene.classifier.transferFunction2D = s.transferFunction2D;
    scene.classifier.gradientOpacity = s.gradientOpacity;
    const glm::dvec3 spacing = volume.spacing();
    scene.classifier.referenceDistance = std::min({spacing.x, spacing.y, spacing.z});
    scene.lighting = s.lighting;
    scene.showGradients = s.showGradients;
    scene.compositing = s.compositing;
    scene.iso = s.iso.value_or(scene.classifier.window.centre);
    scene.clip = s.clip;
    if (data.labels()) {
        scene.labels = &data.labelLayer(s.labels);
        // The surface style: the regions within the tissue around them, faint (none where the
        // volume is itself the label volume).
        if (s.labels.style == core::LabelStyle::Surface)
            scene.classifier.transferFunction =
                s.transferFunction.withOpacityScaled(data.labels()->ofTheVolume ? 0.0 : s.labels.context);
    }
    scene.overlays = overlayLayers(data, s);
    if (composites(mode))
        scene.checkLayers();
    // The reference always shades from the gradient volume (a slicer asked for on-the-fly
    // gradients refuses them below).
    scene.gradientsOnTheFly = mode != Mode::Reference && s.gradientSource == GradientSource::OnTheFly;
    scene.gradientPacking = s.gradientSource == GradientSource::Rgb8 ? core::GradientPacking::Rgb8
                                                                     : core::GradientPacking::Rgb16F;
    if (composites(mode))
        checkDrawable(mode, scene);
    // Computed once per filter, before any timed frame, and only when this frame uses them. The
    // reference reads them whole: refused before any pass where they do not fit.
    if (mode == Mode::Reference && scene.needsGradientVolume())
        if (const auto refusal = gradients::wholeGradientRefusal(volume))
            throw core::InputError(*refusal);
    if (composites(mode) && scene.needsGradientVolume())
        scene.gradients = &data.gradients(s.gradientFilter);
    return scene;
}

}  // namespace cornrow::renderer
