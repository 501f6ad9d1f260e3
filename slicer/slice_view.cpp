#include "slicer/slice_view.h"

#include "core/error.h"
#include "core/gl/scoped_render_state.h"

#include <algorithm>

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

void SliceView::draw(const core::gl::VolumeTexture& volume, const SliceViewSettings& settings,
                     const core::gl::Framebuffer& target)
{
    const core::gl::Program& program = programs_.get({.vertexStage = "common_fullscreen.vert",
                                                      .fragmentStage = "slicer_slice_view.frag",
                                                      .chunks = {"common_window.glsl"},
                                                      .features = {}});
    // The window in texture units; the texture's own position along the axis is texel-centred,
    // so a normalised box position maps to the same texture coordinate.
    const glm::vec2 window = volume.mapping().window(settings.window);

    const core::gl::ScopedRenderState restore;
    glActiveTexture(GL_TEXTURE0);

    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    program.use();
    program.set("uVolume", 0);
    program.set("uOrigin", glm::vec3(settings.frame.origin));
    program.set("uAcross", glm::vec3(settings.frame.u));
    program.set("uUp", glm::vec3(settings.frame.v));
    program.set("uImageToSlice", fitSliceIntoImage(settings.frame.size, target.size()));
    program.set("uWindow", window);
    glBindTexture(GL_TEXTURE_3D, volume.name());
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace cornrow::slicer
