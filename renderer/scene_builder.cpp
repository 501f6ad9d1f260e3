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
    const glm::dvec3 spacing = volume.spacing();
    scene.classifier.referenceDistance = std::min({spacing.x, spacing.y, spacing.z});
    scene.lighting = s.lighting;
    scene.showGradients = s.showGradients;
    scene.compositing = s.compositing;
    scene.iso = s.iso.value_or(scene.classifier.window.centre);
    scene.clip = s.clip;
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
