#include "core/gl/chunk_binders.h"

#include "core/error.h"
#include "core/scene/preintegration.h"

#include <algorithm>

namespace cornrow::core::gl {

void bindWindow(const Program& program, SceneTextures& textures, const Classifier& classifier)
{
    program.set("uWindow", textures.textureMapping().window(classifier.window.centre, classifier.window.width));
}

ClassificationBinder::ClassificationBinder(const Scene& scene, SceneTextures& textures, const Options& options)
    : scene_(scene), textures_(textures), options_(options)
{
    const bool dvr = scene.compositing == Compositing::Dvr;
    preintegrated_ = scene.classifier.classification == Classification::Preintegrated;
    correction_ = dvr && scene.classifier.opacityCorrection && !preintegrated_;
    // A zero-width window is a step, which no interpolated table reproduces: classified per sample.
    // A tinted sample's colour is its label's: classified per sample.
    // So is a layered scene's (overlays, gradient classification).
    const bool tinted = (scene.labels && scene.labels->style != LabelStyle::Surface) || !scene.overlays.empty() ||
                        scene.classifiesByGradient();
    preclassified_ = dvr && !preintegrated_ && !tinted && options.preclassifiedRatio && textures.textureMapping().window(scene.classifier.window.centre, scene.classifier.window.width).y > 0.0f;
    transferFunction_ = scene.compositing != Compositing::Mip && !preintegrated_;
    filter_ = chooseFilter(scene, textures.textureMapping());
}

void ClassificationBinder::enable(shaders::Features& features) const
{
    if (correction_)
        features.enable(shaders::Feature::OpacityCorrection);
    if (preintegrated_)
        features.enable(shaders::Feature::Preintegrated);
    if (preclassified_)
        features.enable(shaders::Feature::Preclassified);
    if (filter_.exact)
        features.enable(shaders::Feature::FilterExact);
}

void ClassificationBinder::bind(const Program& program) const
{
    const TransferFunction& tf = scene_.classifier.transferFunction;
    if (transferFunction_) {
        glActiveTexture(GL_TEXTURE0 + kTransferFunctionUnit);
        glBindTexture(GL_TEXTURE_1D, textures_.transferFunction(tf));
    }
    program.set("uTransferFunction", kTransferFunctionUnit);
    program.set("uTransferSize", static_cast<float>(SceneTextures::kTransferTableSize));
    if (preclassified_) {
        glActiveTexture(GL_TEXTURE0 + kClassifiedUnit);
        glBindTexture(GL_TEXTURE_1D, textures_.classifiedTransferFunction(tf, *options_.preclassifiedRatio,
                                                                          scene_.classifier.opacityCorrection));
        program.set("uClassified", kClassifiedUnit);
        program.set("uClassifiedMap", SceneTextures::classifiedTableMap(textures_.textureMapping().window(scene_.classifier.window.centre, scene_.classifier.window.width)));
    }
    if (filter_.exact)
        program.set("uSteepRange", glm::vec2(filter_.steepRange));
    if (preintegrated_) {
        glActiveTexture(GL_TEXTURE0 + kPreintegrationUnit);
        glBindTexture(GL_TEXTURE_2D, textures_.preintegrationTable(tf, options_.segmentLength, filter_.exact));
        program.set("uPreintegration", kPreintegrationUnit);
        program.set("uPreintegrationSize", static_cast<float>(textures_.preintegrationSize(filter_.exact)));
        program.set("uBelowWindow", constantSegment(tf, 0.0));
        program.set("uAboveWindow", constantSegment(tf, 1.0));
        if (filter_.exact)  // an infinite slope (a step) cuts every curved piece as finely as allowed
            program.set("uClassificationSlope", static_cast<float>(std::min(filter_.slope, 1e30)));
    }
}

ShadingBinder::ShadingBinder(const Scene& scene, SceneTextures& textures, std::optional<int> stackAxis, bool bricked)
    : scene_(scene), textures_(textures), stackAxis_(stackAxis), bricked_(bricked)
{
    if (scene.needsGradientVolume() && !scene.gradients)
        throw InternalError("the scene needs gradients but has none");
}

void ShadingBinder::enable(shaders::Features& features) const
{
    if (scene_.lit())
        features.enable(shaders::Feature::Lighting);
    if (scene_.needsGradients())
        features.enable(scene_.gradientsOnTheFly                           ? shaders::Feature::GradientOnTheFly
                        : scene_.gradientPacking == GradientPacking::Rgb8 ? shaders::Feature::GradientRgb8
                                                                          : shaders::Feature::GradientRgb16F);
}

void ShadingBinder::bind(const Program& program) const
{
    program.set("uGradient", kGradientUnit);
    if (!scene_.needsGradients())
        return;
    const bool fromTexture = !scene_.gradientsOnTheFly;
    if (fromTexture && !bricked_) {
        glActiveTexture(GL_TEXTURE0 + kGradientUnit);
        if (stackAxis_)
            glBindTexture(GL_TEXTURE_2D_ARRAY, textures_.gradientStack(*scene_.gradients, scene_.gradientPacking, *stackAxis_));
        else
            glBindTexture(GL_TEXTURE_3D, textures_.gradients3D(*scene_.gradients, scene_.gradientPacking));
    }
    // On the fly the gradient is in texture units per world unit times the data scale; without a
    // gradient volume the threshold is relative to the data's scale.
    const float maxMagnitude = scene_.gradients ? scene_.gradients->maxMagnitude
                                                : static_cast<float>(textures_.textureMapping().scale());
    program.set("uGradientScale", fromTexture ? textures_.gradientScale(*scene_.gradients, scene_.gradientPacking) : 1.0f);
    program.set("uGradientThreshold", static_cast<float>(scene_.lighting.gradientThreshold * maxMagnitude));
    program.set("uLightTerms", glm::vec4(scene_.lighting.ambient, scene_.lighting.diffuse, scene_.lighting.specular,
                                         scene_.lighting.shininess));
}

void LabelBinder::enable(shaders::Features& features) const
{
    if (!scene_.labels)
        return;
    features.enable(scene_.labels->style == LabelStyle::Surface ? shaders::Feature::LabelsSurface
                    : scene_.labels->style == LabelStyle::Tint  ? shaders::Feature::LabelsTint
                                                                : shaders::Feature::LabelsMask);
}

void LabelBinder::bind(const Program& program) const
{
    program.set("uLabelIds", kLabelIdsUnit);
    program.set("uLabelTable", kLabelTableUnit);
    program.set("uLabelInside", kLabelInsideUnit);
    if (!scene_.labels)
        return;
    const LabelLayer& layer = *scene_.labels;
    LabelTextures& labels = textures_.labels();
    glActiveTexture(GL_TEXTURE0 + kLabelIdsUnit);
    glBindTexture(GL_TEXTURE_3D, labels.ids(layer));
    glActiveTexture(GL_TEXTURE0 + kLabelTableUnit);
    glBindTexture(GL_TEXTURE_2D, labels.table(layer));
    program.set("uBoxToLabel", glm::mat4(layer.boxToLabel));
    if (layer.style == LabelStyle::Surface) {
        glActiveTexture(GL_TEXTURE0 + kLabelInsideUnit);
        glBindTexture(GL_TEXTURE_3D, labels.inside(layer));
        program.set("uLabelDelta", glm::vec3(layer.gradientDelta));
        program.set("uLabelDistance", static_cast<float>(layer.gradientDistance));
        const Lighting& l = scene_.lighting;
        program.set("uLightTerms", glm::vec4(l.ambient, l.diffuse, l.specular, l.shininess));
    }
}

void checkOverlayUnits(const std::vector<OverlayLayer>& overlays)
{
    if (overlays.empty())
        return;
    GLint units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    const int needed = kFirstOverlayUnit + 2 * static_cast<int>(overlays.size());
    if (needed > units)
        throw InputError(std::to_string(overlays.size()) + " overlays need " + std::to_string(needed) +
                         " texture units; this driver has " + std::to_string(units) + " (--overlay)");
}

void enableOverlays(shaders::Features& features, const std::vector<OverlayLayer>& overlays)
{
    if (overlays.empty())
        return;
    int ops = 0;
    for (std::size_t i = overlays.size(); i-- > 0;)
        ops = ops * 10 + static_cast<int>(overlays[i].op);
    features.enable(shaders::Feature::Overlays, static_cast<int>(overlays.size()));
    features.enable(shaders::Feature::OverlayOps, ops);
}

void bindOverlays(const Program& program, SceneTextures& textures, const std::vector<OverlayLayer>& overlays)
{
    for (std::size_t i = 0; i < overlays.size(); ++i) {
        const OverlayLayer& o = overlays[i];
        SceneTextures& own = textures.overlay(*o.volume);
        const int unit = kFirstOverlayUnit + 2 * static_cast<int>(i);
        const std::string at = "[" + std::to_string(i) + "]";
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_3D, own.scalar3D().name());
        glActiveTexture(GL_TEXTURE0 + unit + 1);
        glBindTexture(GL_TEXTURE_1D, own.transferFunction(o.transferFunction));
        const TextureMapping& mapping = own.textureMapping();
        program.set(("uOverlay" + at).c_str(), unit);
        program.set(("uOverlayTf" + at).c_str(), unit + 1);
        program.set(("uBoxToOverlay" + at).c_str(), glm::mat4(o.boxToOverlay));
        program.set(("uOverlayWindow" + at).c_str(), mapping.window(o.window.centre, o.window.width));
        program.set(("uOverlayThreshold" + at).c_str(), static_cast<float>(mapping.toTexture(o.threshold)));
        program.set(("uOverlayWeight" + at).c_str(), static_cast<float>(o.weight));
    }
    if (!overlays.empty())
        program.set("uTransferSize", static_cast<float>(SceneTextures::kTransferTableSize));
}

LayerBinder::LayerBinder(const Scene& scene, SceneTextures& textures) : scene_(scene), textures_(textures)
{
    checkOverlayUnits(scene.overlays);
}

void LayerBinder::enable(shaders::Features& features) const
{
    if (scene_.classifiesByGradient() && scene_.classifier.transferFunction2D)
        features.enable(shaders::Feature::TransferFunction2D, static_cast<int>(scene_.classifier.transferFunction2D->boxes().size()));
    if (scene_.classifiesByGradient() && scene_.classifier.gradientOpacity)
        features.enable(shaders::Feature::GradientOpacity);
    if (scene_.compositing == Compositing::Dvr)
        enableOverlays(features, scene_.overlays);
}

void LayerBinder::bind(const Program& program) const
{
    if (scene_.classifiesByGradient()) {
        if (!scene_.gradients)
            throw InternalError("a gradient classification without a gradient volume");
        const double largest = scene_.gradients->maxMagnitude;
        program.set("uGradientMagnitudeScale", largest > 0.0 ? static_cast<float>(1.0 / largest) : 0.0f);
        if (const auto& tf = scene_.classifier.transferFunction2D) {
            const auto& boxes = tf->boxes();
            for (std::size_t i = 0; i < boxes.size(); ++i) {
                const std::string at = "[" + std::to_string(i) + "]";
                const TransferBox& b = boxes[i];
                program.set(("uBoxRange" + at).c_str(), glm::vec4(b.t.x, b.t.y, b.g.x, b.g.y));
                program.set(("uBoxColour" + at).c_str(), glm::vec4(b.rgba));
                program.set(("uBoxSoft" + at).c_str(), static_cast<float>(b.soft));
            }
        }
    }
    if (scene_.compositing == Compositing::Dvr)
        bindOverlays(program, textures_, scene_.overlays);
}

}  // namespace cornrow::core::gl
