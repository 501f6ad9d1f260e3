#pragma once
// Each shared GLSL chunk (shaders/common_*.glsl) with its one C++ binder: the defines it is
// compiled with, and the uniforms and texture units it reads, set in one place for every GPU
// renderer. Each chunk's CPU twin, which the reference computes with, is named beside its binder.
// A binder is made from the scene before the program is chosen (its features are part of the
// program's key) and binds after the program is in use. The renderers' own textures take the
// units from kFirstRendererUnit on.

#include "core/gl/program.h"
#include "core/gl/scene_textures.h"
#include "core/scene/scene.h"
#include "shaders/shader_composer.h"

#include <optional>

namespace cornrow::core::gl {

// The texture units of the chunks; a renderer's own start at kFirstRendererUnit.
enum TextureUnit : int {
    kTransferFunctionUnit = 0,  // common_classify.glsl: uTransferFunction
    kClassifiedUnit = 1,        // common_classify.glsl, PRECLASSIFIED: uClassified
    kPreintegrationUnit = 2,    // common_preintegrate.glsl: uPreintegration
    kGradientUnit = 3,          // common_shade.glsl: uGradient (declared by the stage, 3D or 2D array)
    kLabelIdsUnit = 4,          // common_labels.glsl: uLabelIds
    kLabelTableUnit = 5,        // common_labels.glsl: uLabelTable
    kLabelInsideUnit = 6,       // common_labels.glsl, LABELS_SURFACE: uLabelInside
    kFirstRendererUnit = 7,     // a renderer's own: kRendererUnits of them
    kRendererUnits = 3,
    kFirstOverlayUnit = kFirstRendererUnit + kRendererUnits,  // common_layers.glsl: overlay i's
                                                              // volume at +2i, its function at +2i+1
};

// The shader chunks every GPU renderer composes, in order.
inline const std::vector<std::string>& sharedChunks()
{
    static const std::vector<std::string> chunks{"common_box.glsl", "common_window.glsl", "common_classify.glsl",
                                                 "common_preintegrate.glsl", "common_shade.glsl", "common_labels.glsl",
                                                 "common_layers.glsl"};
    return chunks;
}

// common_window.glsl: uWindow, the window in texture units. CPU twin: IntensityWindow::apply
// (core/scene/intensity_window.h), on data values (core::TextureMapping turns one into the other).
void bindWindow(const Program& program, SceneTextures& textures, const Classifier& classifier);

// common_classify.glsl and common_preintegrate.glsl: post-classification (OPACITY_CORRECTION for
// DVR with correction on; PRECLASSIFIED, a table for one fixed sample distance, where the renderer
// allows it and the window has width) or pre-integration (PREINTEGRATED, the table for segments of
// `segmentLength` ds0); FILTER_EXACT where core::chooseFilter takes the exact filter, with
// uClassificationSlope. CPU twins: core::Classifier and classifiedLookupTable
// (core/scene/classifier.h), core::SegmentIntegrator and preintegrationTable
// (core/scene/preintegration.h), core::chooseFilter (core/scene/sample_filter.h).
class ClassificationBinder {
public:
    struct Options {
        std::optional<double> preclassifiedRatio;  // ds/ds0 of every sample, where all are equal
        double segmentLength = 1.0;                // pre-integration: the table's length, ds0
    };
    ClassificationBinder(const Scene& scene, SceneTextures& textures, const Options& options);
    void enable(shaders::Features& features) const;
    void bind(const Program& program) const;
    bool preintegrated() const { return preintegrated_; }
    const FilterChoice& filter() const { return filter_; }

private:
    const Scene& scene_;
    SceneTextures& textures_;
    Options options_;
    FilterChoice filter_;
    bool preintegrated_ = false, preclassified_ = false, correction_ = false, transferFunction_ = false;
};

// common_shade.glsl: LIGHTING for a lit scene, the gradients' source (GRADIENT_RGB8, _RGB16F or
// _ONTHEFLY) wherever the scene needs gradients; uGradient, uGradientScale, uGradientThreshold,
// uLightTerms. The gradient texture is the 3D one, or with `stackAxis` the slicer's stack along
// that axis; `bricked`, none (the renderer binds each brick's, SceneTextures::gradientBrick).
// CPU twin: core::blinnPhong (core/scene/lighting.h).
class ShadingBinder {
public:
    ShadingBinder(const Scene& scene, SceneTextures& textures, std::optional<int> stackAxis = std::nullopt,
                  bool bricked = false);
    void enable(shaders::Features& features) const;
    void bind(const Program& program) const;

private:
    const Scene& scene_;
    SceneTextures& textures_;
    std::optional<int> stackAxis_;
    bool bricked_;
};

// common_labels.glsl: LABELS_TINT or LABELS_SURFACE where the scene has a label layer; its ids,
// table and placement, and for the surface style the indicator, the gradient's step and the light
// terms (a label surface is always lit, whatever the intensity's lighting). CPU twin:
// core::LabelLayer (core/scene/label_layer.h).
class LabelBinder {
public:
    LabelBinder(const Scene& scene, SceneTextures& textures) : scene_(scene), textures_(textures) {}
    void enable(shaders::Features& features) const;
    void bind(const Program& program) const;

private:
    const Scene& scene_;
    SceneTextures& textures_;
};

// common_layers.glsl: TF2D and GRADIENT_OPACITY where the scene classifies by gradient magnitude
// (the boxes, the magnitude's scale), OVERLAYS and OVERLAY_OPS where it has overlays (each one's
// texture, function, placement, window, threshold and weight, in its own texture units). CPU
// twins: core::classifyValue (core/scene/classifier.h), core::TransferFunction2D, core::applyOverlay
// (core/scene/overlay_layer.h). Throws InputError when the driver has too few texture units for
// the overlays.
// The overlays' part, for a stage that draws them without a scene (the 2D slice view): the
// driver's units checked (InputError), the defines, the textures and uniforms.
void checkOverlayUnits(const std::vector<OverlayLayer>& overlays);
void enableOverlays(shaders::Features& features, const std::vector<OverlayLayer>& overlays);
void bindOverlays(const Program& program, SceneTextures& textures, const std::vector<OverlayLayer>& overlays);

class LayerBinder {
public:
    LayerBinder(const Scene& scene, SceneTextures& textures);
    void enable(shaders::Features& features) const;
    void bind(const Program& program) const;

private:
    const Scene& scene_;
    SceneTextures& textures_;
};

// common_box.glsl: the slab test; no defines, uniforms or textures (the callers pass their box).
// CPU twin: core::clipRay (core/box.h).

}  // namespace cornrow::core::gl
