#include "core/gl/reduced_resolution.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace cornrow::core::gl {

glm::ivec2 reducedSize(glm::ivec2 size, double scale)
{
    return {std::max(1, static_cast<int>(std::lround(size.x * scale))), std::max(1, static_cast<int>(std::lround(size.y * scale)))};
}

void ReducedResolution::render(const Framebuffer& target, double scale, const std::function<void(const Framebuffer&)>& draw)
{
    if (!(scale > 0.0 && scale <= 1.0))
        throw InternalError("render scale outside (0, 1]");
    const glm::ivec2 size = reducedSize(target.size(), scale);
    if (size == target.size()) {
        draw(target);
        return;
    }
    if (!reduced_ || reduced_->size() != size || reduced_->format() != target.format())
        reduced_ = std::make_unique<Framebuffer>(size, target.format());
    draw(*reduced_);
    // The blit's linear filter samples the source at the target's pixel centres mapped into it,
    // the same alignment as a bilinear texture lookup; edges clamp.
    const ScopedFramebufferBinding restore;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, reduced_->name());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.name());
    glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, target.size().x, target.size().y, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

}  // namespace cornrow::core::gl
