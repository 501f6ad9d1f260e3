#include "core/gl/scoped_render_state.h"

namespace cornrow::core::gl {

ScopedRenderState::ScopedRenderState()
{
    blend_ = glIsEnabled(GL_BLEND);
    depth_ = glIsEnabled(GL_DEPTH_TEST);
    cull_ = glIsEnabled(GL_CULL_FACE);
    glGetIntegerv(GL_BLEND_SRC_RGB, &srcRgb_);
    glGetIntegerv(GL_BLEND_DST_RGB, &dstRgb_);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &srcAlpha_);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &dstAlpha_);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &equationRgb_);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &equationAlpha_);
    glGetIntegerv(GL_CULL_FACE_MODE, &cullMode_);
    glGetIntegerv(GL_FRONT_FACE, &frontFace_);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
    for (int unit = 0; unit < kUnits; ++unit) {
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        glGetIntegerv(GL_TEXTURE_BINDING_1D, &textures1D_[unit]);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &textures2D_[unit]);
        glGetIntegerv(GL_TEXTURE_BINDING_3D, &textures3D_[unit]);
        glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &texturesArray_[unit]);
    }
    glActiveTexture(static_cast<GLenum>(activeTexture_));
}

ScopedRenderState::~ScopedRenderState()
{
    for (int unit = 0; unit < kUnits; ++unit) {
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        glBindTexture(GL_TEXTURE_1D, static_cast<GLuint>(textures1D_[unit]));
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(textures2D_[unit]));
        glBindTexture(GL_TEXTURE_3D, static_cast<GLuint>(textures3D_[unit]));
        glBindTexture(GL_TEXTURE_2D_ARRAY, static_cast<GLuint>(texturesArray_[unit]));
    }
    glActiveTexture(static_cast<GLenum>(activeTexture_));
    glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(arrayBuffer_));
    glBindVertexArray(static_cast<GLuint>(vertexArray_));
    glUseProgram(static_cast<GLuint>(program_));
    glBlendEquationSeparate(static_cast<GLenum>(equationRgb_), static_cast<GLenum>(equationAlpha_));
    glBlendFuncSeparate(static_cast<GLenum>(srcRgb_), static_cast<GLenum>(dstRgb_), static_cast<GLenum>(srcAlpha_),
                        static_cast<GLenum>(dstAlpha_));
    glCullFace(static_cast<GLenum>(cullMode_));
    glFrontFace(static_cast<GLenum>(frontFace_));
    blend_ ? glEnable(GL_BLEND) : glDisable(GL_BLEND);
    depth_ ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
    cull_ ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
}

}  // namespace cornrow::core::gl
