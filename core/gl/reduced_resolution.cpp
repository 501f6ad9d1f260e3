#include "core/gl/reduced_resolution.h"

#include "core/error.h"
#include "core/gl/scoped_render_state.h"

#include <algorithm>
#include <cmath>

namespace cornrow::core::gl {

glm::ivec2 reducedSize(glm::ivec2 size, double scale)
{
    return {std::max(1, static_cast<int>(std::lround(size.x * scale))), std::max(1, static_cast<int>(std::lround(size.y * scale)))};
}

void ReducedResolution::render(const Framebuffer& target, double scale, const std::function<void(const Framebuffer&)>& draw,
                               StageClock* clock)
{
    if (!(scale > 0.0 && scale <= 1.0))
        throw InternalError("render scale outside (0, 1]");
    const glm::ivec2 size = reducedSize(target.size(), scale);
    if (size == target.size()) {
        draw(target);
        return;
    }
    if (!reduced_ || reduced_->size() != size || reduced_->format() != target.format()) {
        reduced_ = std::make_unique<Framebuffer>(size, target.format());
        GLint previous = 0;
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
        glBindTexture(GL_TEXTURE_2D, reduced_->colorTexture());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    }
    draw(*reduced_);
    // A full-screen triangle whose bilinear fetch samples the reduced image at the target's pixel
    // centres mapped into it (the alignment of a linear blit); edges clamp.
    const ScopedRenderState restore;
    const Program& upsample = programs_.get(
        {.vertexStage = "common_fullscreen.vert", .fragmentStage = "common_upsample.frag", .chunks = {}, .features = {}});
    target.bind();
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, reduced_->colorTexture());
    upsample.use();
    upsample.set("uReduced", 0);
    glBindVertexArray(emptyArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    lap(clock, Stage::Upsample);
}

}  // namespace cornrow::core::gl
