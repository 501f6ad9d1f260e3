#pragma once
// What one frame shows, shared by every renderer: the volume (and its gradients when lighting
// needs them), the classifier, the lighting, the clip box and the compositing. Plain data;
// renderers hold the GPU copies.

#include "core/box.h"
#include "core/scene/classifier.h"
#include "core/scene/label_layer.h"
#include "core/scene/overlay_layer.h"
#include "core/scene/sample_filter.h"
#include "core/error.h"
#include "core/volume/gradient_volume.h"
#include "core/scene/lighting.h"
#include "core/volume/volume.h"

#include <vector>

namespace cornrow::core {

enum class Compositing { Dvr, Mip, Iso };

// Early ray termination once the opacity reaches this: what the rest of the ray could still add
// is below half an 8-bit level, so no PNG pixel changes (0.99 would cost visible error).
inline constexpr double kDefaultEarlyExit = 1.0 - 1.0 / 510.0;

struct Scene {
    const Volume* volume = nullptr;
    // The gradient volume, set when the scene shades or shows gradients from textures
    // (needsGradientVolume); the ray caster can instead differentiate the scalar texture.
    const GradientVolume* gradients = nullptr;
    GradientPacking gradientPacking = GradientPacking::Rgb16F;
    bool gradientsOnTheFly = false;
    Classifier classifier;
    // How the GPU renderers read the scalar between voxels (core/scene/sample_filter.h).
    Filter filter = Filter::Auto;
    // A label volume with its table and selection, where the frame shows one.
    const LabelLayer* labels = nullptr;
    // Further volumes combined with the intensity per sample, in order (core/scene/overlay_layer.h).
    std::vector<OverlayLayer> overlays;
    Lighting lighting;
    Compositing compositing = Compositing::Dvr;
    double iso = 0.5;  // data units, for Compositing::Iso
    bool showGradients = false;  // colour = normalised gradient direction (as mgrView shows it)
    // In normalised box coordinates [0,1]^3; the whole box by default.
    Box clip{glm::dvec3(0.0), glm::dvec3(1.0)};

    // The one definition of what a scene uses. MIP takes the largest windowed value: it is
    // neither lit nor coloured by gradients, whatever the lighting says.
    bool lit() const { return lighting.enabled && compositing != Compositing::Mip; }
    bool showsGradients() const { return showGradients && compositing != Compositing::Mip; }
    // A 2D transfer function or gradient-magnitude opacity reads |gradient| at every sample.
    bool classifiesByGradient() const { return compositing == Compositing::Dvr && classifier.readsGradient(); }
    bool needsGradients() const { return lit() || showsGradients() || classifiesByGradient(); }
    // On the fly too, a gradient classification takes its scale (the largest magnitude) from the
    // gradient volume.
    bool needsGradientVolume() const { return needsGradients() && (!gradientsOnTheFly || classifiesByGradient()); }
    // Whether a sample's classification reads more than its value: a label layer, overlays or the
    // gradient. Such a scene is drawn from whole textures and is classified per sample.
    bool layered() const { return labels || !overlays.empty() || classifiesByGradient(); }
    // Whether the classifier over a brick's values bounds its opacity (Classifier::maxOpacity,
    // which holds whatever the gradient): not where labels or overlays may show what the intensity
    // does not.
    bool skipsEmptySpace() const { return !labels && overlays.empty(); }
    // Pre-integration classifies the segments of DVR over their real length: MIP and isosurfaces
    // take samples, and opacity correction cannot be off. Throws SceneError otherwise.
    void checkClassification() const
    {
        if (classifier.classification != Classification::Preintegrated)
            return;
        if (compositing != Compositing::Dvr)
            throw SceneError({Setting::Classification, Setting::Compositing},
                             "pre-integration classifies the segments of DVR; MIP and isosurfaces take samples "
                             "(post-classification)");
        if (!classifier.opacityCorrection)
            throw SceneError({Setting::Classification, Setting::OpacityCorrection},
                             "pre-integration integrates each segment over its real length, so its opacity is "
                             "always corrected");
    }
    // A label layer is drawn in DVR with post-classification: MIP and isosurfaces show the
    // intensity alone, and a tinted sample's colour is not the pre-integration table's. Throws
    // SceneError otherwise.
    void checkLabels() const
    {
        if (!labels)
            return;
        if (compositing != Compositing::Dvr)
            throw SceneError({Setting::Labels, Setting::Compositing},
                             "a label layer is drawn in DVR; MIP and isosurfaces show the intensity alone");
        if (classifier.classification == Classification::Preintegrated)
            throw SceneError({Setting::Labels, Setting::Classification},
                             "a label layer classifies each sample (post-classification): its regions' colours are no "
                             "part of the pre-integration table");
        if (showsGradients())
            throw SceneError({Setting::Labels, Setting::ShowGradients},
                             "a label layer colours by region, not by the gradient's direction");
    }
    // Overlays and a gradient classification are drawn in DVR with post-classification, as a
    // label layer is. Throws SceneError otherwise.
    void checkLayers() const
    {
        checkLabels();
        if (overlays.empty() && !classifier.readsGradient())
            return;
        const Setting what = layerSetting();
        if (compositing != Compositing::Dvr)
            throw SceneError({what, Setting::Compositing},
                             "overlays and gradient-magnitude classification are drawn in DVR; MIP and isosurfaces show the "
                             "intensity alone");
        if (classifier.classification == Classification::Preintegrated)
            throw SceneError({what, Setting::Classification},
                             "overlays and gradient-magnitude classification classify each sample (post-classification): the "
                             "pre-integration table holds the 1D transfer function of one volume alone");
        if (!overlays.empty() && showsGradients())
            throw SceneError({Setting::Overlays, Setting::ShowGradients}, "overlays colour by layer, not by the gradient's direction");
    }
    // The setting a refusal of the overlays or the gradient classification names.
    Setting layerSetting() const
    {
        return !overlays.empty() ? Setting::Overlays
               : classifier.transferFunction2D ? Setting::TransferFunction2D
                                               : Setting::GradientOpacity;
    }
    Box worldBox() const { return Box::centred(volume->extent()); }
    Box worldClipBox() const
    {
        const Box box = worldBox();
        return {box.min + clip.min * box.size(), box.min + clip.max * box.size()};
    }
};

}  // namespace cornrow::core
