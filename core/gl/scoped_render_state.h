#pragma once
// Saves every piece of GL state a renderer's draw call may change and restores it on scope exit,
// so no GL state leaks out of a draw: the program, vertex array and array buffer, the
// texture bindings of units 0-7 (1D, 2D, 3D, 2D array), the active unit, blending (enable,
// functions, equations), depth test, face culling and winding, and the framebuffer bindings and viewport.

#include "core/gl/objects.h"

namespace cornrow::core::gl {

class ScopedRenderState {
public:
    ScopedRenderState();
    ~ScopedRenderState();
    ScopedRenderState(const ScopedRenderState&) = delete;
    ScopedRenderState& operator=(const ScopedRenderState&) = delete;

private:
    static constexpr int kUnits = 8;  // the shared chunks' and every renderer's own
    ScopedFramebufferBinding framebuffer_;
    GLboolean blend_ = GL_FALSE, depth_ = GL_FALSE, cull_ = GL_FALSE;
    GLint srcRgb_ = 0, dstRgb_ = 0, srcAlpha_ = 0, dstAlpha_ = 0, equationRgb_ = 0, equationAlpha_ = 0;
    GLint cullMode_ = 0, frontFace_ = 0, program_ = 0, vertexArray_ = 0, arrayBuffer_ = 0, activeTexture_ = 0;
    GLint textures1D_[kUnits] = {}, textures2D_[kUnits] = {}, textures3D_[kUnits] = {}, texturesArray_[kUnits] = {};
};

}  // namespace cornrow::core::gl
