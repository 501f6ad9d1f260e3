#include "core/gl/saturation_stencil.h"

#include "core/error.h"

#include <algorithm>

namespace cornrow::core::gl {

glm::ivec4 screenRectangle(const Box& region, const Camera& camera, glm::ivec2 size)
{
    glm::dvec2 lo(1.0), hi(-1.0);
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner(i & 1 ? region.max.x : region.min.x, i & 2 ? region.max.y : region.min.y,
                                i & 4 ? region.max.z : region.min.z);
        const glm::dvec4 p = camera.viewProjection() * glm::dvec4(corner, 1.0);
        if (!(p.w > 1e-9))
            return {0, 0, size.x, size.y};
        lo = glm::min(lo, glm::dvec2(p) / p.w);
        hi = glm::max(hi, glm::dvec2(p) / p.w);
    }
    const glm::ivec2 a = glm::clamp(glm::ivec2(glm::floor((lo * 0.5 + 0.5) * glm::dvec2(size))) - 1, glm::ivec2(0), size);
    const glm::ivec2 b = glm::clamp(glm::ivec2(glm::ceil((hi * 0.5 + 0.5) * glm::dvec2(size))) + 1, glm::ivec2(0), size);
    return {a.x, a.y, std::max(b.x - a.x, 0), std::max(b.y - a.y, 0)};
}

void SaturationStencil::attach(const Framebuffer& target)
{
    remade_ = size_ != target.size();
    if (remade_) {
        stencil_ = makeRenderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, stencil_.name());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, target.size().x, target.size().y);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        marking_ = makeFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, marking_.name());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, stencil_.name());
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw InternalError("saturation framebuffer incomplete");
        size_ = target.size();
        composite_ = {};
    }
    // The target's colour may be another texture from frame to frame: attached every time.
    if (!composite_.name())
        composite_ = makeFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, composite_.name());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.colorTexture(), 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, stencil_.name());
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw InternalError("composite framebuffer incomplete");
}

void SaturationStencil::mark(const Program& saturated, const Framebuffer& target, float earlyExit, const glm::ivec4& scissor,
                             int unit, const std::function<void()>& extra)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(scissor.x, scissor.y, scissor.z, scissor.w);
    glBindFramebuffer(GL_FRAMEBUFFER, marking_.name());
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_STENCIL_TEST);
    // Only pixels not yet done run the test: the passes grow cheaper as pixels saturate.
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, target.colorTexture());
    saturated.use();
    saturated.set("uComposite", unit);
    saturated.set("uEarlyExit", earlyExit);
    if (extra)
        extra();
    glBindVertexArray(emptyArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_SCISSOR_TEST);
    // Wait for it: without the wait llvmpipe (Mesa 22.3) was seen to drop the batch drawn next
    // into the shared stencil on a renderbuffer's first frame; a texture barrier did not help.
    glFinish();
}

}  // namespace cornrow::core::gl
