#pragma once
// Early termination for renderers that composite in several passes (the slicers' batches of
// planes, the bricks of the slicers and of the ray caster): a depth-stencil buffer of the
// target's size, attached beside the target's colour (composite()) and alone (so the pass that
// marks saturated pixels can read the colour as a texture). Each marking pass
// (shaders/slicer_saturated.frag) writes the stencil where a pixel's opacity has reached the
// bound; draws with the stencil test EQUAL 0 then skip those pixels before their fragment shader.

#include "core/box.h"
#include "core/scene/camera.h"
#include "core/gl/framebuffer.h"
#include "core/gl/objects.h"
#include "core/gl/program.h"

#include <glm/glm.hpp>

#include <functional>

namespace cornrow::core::gl {

// The pixels `region` covers on screen, as a scissor box (x, y, width, height); the whole target
// where a corner is behind the camera.
glm::ivec4 screenRectangle(const Box& region, const Camera& camera, glm::ivec2 size);

class SaturationStencil {
public:
    // Makes the buffer (again where the size changed), attaches it and the target's colour to
    // composite(), and leaves composite() bound. Its contents are the caller's to clear.
    void attach(const Framebuffer& target);
    GLuint composite() const { return composite_.name(); }
    GLuint renderbuffer() const { return stencil_.name(); }
    // True where attach() made a new buffer (the caller's own attachments of it are stale).
    bool remade() const { return remade_; }

    // Within `scissor`, marks the pixels whose opacity in `target` has reached `earlyExit`
    // (`saturated`: slicer_saturated.frag, reading the colour from texture unit `unit`; `extra`
    // sets any further uniforms and textures of its features). Leaves blending, the depth test,
    // face culling and the scissor test off, the stencil-only framebuffer bound, the stencil test
    // on with its operation incrementing, its own program and vertex array bound and `unit`
    // active; the caller restores its own state.
    void mark(const Program& saturated, const Framebuffer& target, float earlyExit, const glm::ivec4& scissor, int unit,
              const std::function<void()>& extra = {});

private:
    glm::ivec2 size_{0};
    bool remade_ = false;
    RenderbufferName stencil_;
    FramebufferName composite_, marking_;
    VertexArrayName emptyArray_ = makeVertexArray();
};

}  // namespace cornrow::core::gl
