#include "renderer/scene_builder.h"

#include "core/error.h"
#include "core/volume_statistics.h"
#include "gradients/gradient_filter.h"

#include <algorithm>

namespace cornrow::renderer {

using core::SceneError;
using core::Setting;

const core::IntensityWindow& SceneData::dataRange()
{
    if (!range_) {
        const auto stats = core::computeStatistics(volume_, 1);
        range_ = core::IntensityWindow::fromRange(stats.min, stats.max);
    }
    return *range_;
}

const core::GradientVolume& SceneData::gradients(gradients::GradientMethod filter)
{
    auto it = gradients_.find(filter);
    if (it == gradients_.end())
        it = gradients_
                 .emplace(filter, gradients::computeGradients(volume_, filter))
                 .first;
    return it->second;
}

void checkCombination(Mode mode, const SceneSettings& s, const Sampling& sampling)
{
    if (!composites(mode))
        return;  // the single slice shows the windowed data, whatever the rest says
    const bool mip = s.compositing == core::Compositing::Mip;
    const bool shaded = s.lighting.enabled && !mip;
    const bool showsGradients = s.showGradients && !mip;
    if (isSlicer(mode)) {
        if (sampling.slices && sampling.step)
            throw SceneError({Setting::Sampling}, "the slicers take a number of planes or a step between them, not both");
        if (s.compositing == core::Compositing::Iso)
            throw SceneError({Setting::Mode, Setting::Compositing},
                             "the slicers composite DVR and MIP; isosurfaces are found by the ray caster and the reference");
        if ((shaded || showsGradients) && s.gradientSource == GradientSource::OnTheFly)
            throw SceneError({Setting::Mode, Setting::GradientSource},
                             "the slicers read precomputed gradient textures (RGB8 or RGB16F); on-the-fly gradients "
                             "are the ray caster's");
    } else {
        if (showsGradients)
            throw SceneError({Setting::Mode, Setting::ShowGradients},
                             "the slicers show gradients as colours; the ray caster and the reference shade with them");
        if (sampling.slices)
            throw SceneError({Setting::Mode, Setting::Sampling},
                             "the ray caster and the reference take a step along each ray, not a number of planes");
    }
    // The reference integrates each sub-interval exactly whatever the classification says.
    if (s.classification == core::Classification::Preintegrated && mode != Mode::Reference) {
        if (s.compositing != core::Compositing::Dvr)
            throw SceneError({Setting::Classification, Setting::Compositing},
                             "pre-integration classifies the segments of DVR; MIP and isosurfaces take samples "
                             "(post-classification)");
        if (!s.opacityCorrection)
            throw SceneError({Setting::Classification, Setting::OpacityCorrection},
                             "pre-integration integrates each segment over its real length, so its opacity is "
                             "always corrected");
    }
}

core::Scene buildScene(SceneData& data, Mode mode, const SceneSettings& s, const Sampling& sampling)
{
    checkCombination(mode, s, sampling);
    const core::Volume& volume = data.volume();
    core::Scene scene;
    scene.volume = &volume;
    scene.classifier.window = s.window.value_or(data.dataRange());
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
    // The reference always shades from the gradient volume; only the ray caster differentiates
    // the texture itself.
    scene.gradientsOnTheFly = mode == Mode::Ray && s.gradientSource == GradientSource::OnTheFly;
    scene.gradientPacking = s.gradientSource == GradientSource::Rgb8 ? core::GradientPacking::Rgb8
                                                                     : core::GradientPacking::Rgb16F;
    // Computed once per filter, before any timed frame, and only when this frame uses them.
    if (composites(mode) && scene.needsGradientVolume())
        scene.gradients = &data.gradients(s.gradientFilter);
    return scene;
}

}  // namespace cornrow::renderer
