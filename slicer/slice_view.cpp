#include "slicer/slice_view.h"

#include "core/error.h"
#include "core/gl/chunk_binders.h"
#include "core/gl/scoped_render_state.h"

#include <algorithm>
#include <cmath>

namespace cornrow::slicer {

glm::vec4 fitSliceIntoImage(glm::dvec2 slice, glm::ivec2 image)
{
    const double sliceAspect = slice.x / slice.y;
    const double imageAspect = static_cast<double>(image.x) / image.y;
    if (sliceAspect >= imageAspect) {
        const double f = imageAspect / sliceAspect;  // fraction of the image height the slice fills
        return glm::vec4(1.0, 1.0 / f, 0.0, -(1.0 - f) / (2.0 * f));
    }
    const double f = sliceAspect / imageAspect;
    return glm::vec4(1.0 / f, 1.0, -(1.0 - f) / (2.0 * f), 0.0);
}

void SliceView::draw(core::gl::SceneTextures& textures, const SliceViewSettings& settings, const core::gl::Framebuffer& target)
{
    shaders::Features features;
    if (settings.labels)
        features.enable(shaders::Feature::LabelsTint);
    const bool overlays = settings.overlays && !settings.overlays->empty();
    if (overlays) {
        core::gl::checkOverlayUnits(*settings.overlays);
        core::gl::enableOverlays(features, *settings.overlays);
    }
    const core::gl::Program& program =
        programs_.get({.vertexStage = "common_fullscreen.vert",
                       .fragmentStage = "slicer_slice_view.frag",
                       .chunks = overlays         ? std::vector<std::string>{"common_window.glsl", "common_classify.glsl",
                                                                             "common_labels.glsl", "common_layers.glsl"}
                                 : settings.labels ? std::vector<std::string>{"common_window.glsl", "common_classify.glsl",
                                                                              "common_labels.glsl"}
                                                   : std::vector<std::string>{"common_window.glsl"},
                       .features = features});
    // The window in texture units; the texture's own position along the axis is texel-centred,
    // so a normalised box position maps to the same texture coordinate.
    const glm::vec2 window = textures.textureMapping().window(settings.window.centre, settings.window.width);
    // The plane's axis: the one neither image direction moves along. Its texture coordinate w
    // lies between voxel layers `first` and `first + 1` at `weight`, as trilinear filtering
    // clamped to the edge takes them.
    const core::SliceFrame& f = settings.frame;
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (std::abs(f.u[a]) + std::abs(f.v[a]) < std::abs(f.u[axis]) + std::abs(f.v[axis]))
            axis = a;
    const int layers = textures.volume().dims()[axis];
    const double position = std::clamp(f.origin[axis] * layers - 0.5, 0.0, static_cast<double>(layers - 1));
    const int first = std::min(static_cast<int>(std::floor(position)), std::max(layers - 2, 0));
    const int count = std::min(layers, 2);
    const double weight = count == 2 ? position - first : 0.0;
    const GLuint stack = textures.scalarLayers(axis, first, count);

    const core::gl::ScopedRenderState restore;
    glActiveTexture(GL_TEXTURE0);

    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    program.use();
    program.set("uLayers", 0);
    program.set("uAxis", axis);
    program.set("uWeight", static_cast<float>(weight));
    program.set("uOrigin", glm::vec3(f.origin));
    program.set("uAcross", glm::vec3(f.u));
    program.set("uUp", glm::vec3(f.v));
    program.set("uImageToSlice", fitSliceIntoImage(f.size, target.size()));
    program.set("uWindow", window);
    glBindTexture(GL_TEXTURE_2D_ARRAY, stack);
    if (settings.labels) {
        const core::LabelLayer& layer = *settings.labels;
        // The labels themselves (not the surface style's nearest shown one): units of their own.
        glActiveTexture(GL_TEXTURE0 + core::gl::kLabelIdsUnit);
        glBindTexture(GL_TEXTURE_3D, textures.labels().labels(*layer.map));
        glActiveTexture(GL_TEXTURE0 + core::gl::kLabelTableUnit);
        glBindTexture(GL_TEXTURE_2D, textures.labels().table(layer));
        program.set("uLabelIds", core::gl::kLabelIdsUnit);
        program.set("uLabelTable", core::gl::kLabelTableUnit);
        program.set("uBoxToLabel", glm::mat4(layer.boxToLabel));
        const glm::vec4 fit = fitSliceIntoImage(f.size, target.size());
        program.set("uPixelAcross", glm::vec3(f.u * static_cast<double>(fit.x) / static_cast<double>(target.size().x)));
        program.set("uPixelUp", glm::vec3(f.v * static_cast<double>(fit.y) / static_cast<double>(target.size().y)));
        glActiveTexture(GL_TEXTURE0);
    }
    if (overlays) {
        core::gl::bindOverlays(program, textures, *settings.overlays);
        glActiveTexture(GL_TEXTURE0);
    }
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace cornrow::slicer
