#pragma once
// What one frame shows, shared by every renderer: the volume (and its gradients when lighting
// needs them), the classifier, the lighting, the clip box and the compositing. Plain data;
// renderers hold the GPU copies.

#include "core/box.h"
#include "core/classifier.h"
#include "core/error.h"
#include "core/gradient_volume.h"
#include "core/lighting.h"
#include "core/volume.h"

namespace cornrow::core {

enum class Compositing { Dvr, Mip, Iso };

// Early ray termination once the opacity reaches this: what the rest of the ray could still add
// is below half an 8-bit level, so no PNG pixel changes (0.99 costs ~44 dB on issue 8's P1).
inline constexpr double kDefaultEarlyExit = 1.0 - 1.0 / 510.0;

struct Scene {
    const Volume* volume = nullptr;
    const GradientVolume* gradients = nullptr;  // set when lighting or gradient display needs it
    GradientPacking gradientPacking = GradientPacking::Rgb16F;
    Classifier classifier;
    Lighting lighting;
    Compositing compositing = Compositing::Dvr;
    double iso = 0.5;  // data units, for Compositing::Iso
    bool showGradients = false;  // colour = normalised gradient direction (as mgrView shows it)
    // In normalised box coordinates [0,1]^3; the whole box by default.
    Box clip{glm::dvec3(0.0), glm::dvec3(1.0)};

    bool needsGradients() const { return lighting.enabled || showGradients; }
    // Pre-integration classifies the segments of DVR over their real length: MIP and isosurfaces
    // take samples, and opacity correction cannot be off. Throws InputError otherwise.
    void checkClassification() const
    {
        if (classifier.classification != Classification::Preintegrated)
            return;
        if (compositing != Compositing::Dvr)
            throw InputError("--classification preintegrated: pre-integration classifies the segments of DVR; "
                             "MIP and isosurfaces take samples (use --classification post)");
        if (!classifier.opacityCorrection)
            throw InputError("--opacity-correction off: pre-integration integrates each segment over its real "
                             "length, so its opacity is always corrected (use --classification post)");
    }
    Box worldBox() const { return Box::centred(volume->extent()); }
    Box worldClipBox() const
    {
        const Box box = worldBox();
        return {box.min + clip.min * box.size(), box.min + clip.max * box.size()};
    }
};

}  // namespace cornrow::core
