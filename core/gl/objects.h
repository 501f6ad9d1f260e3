#pragma once
// Thin RAII owners for GL object names (textures, framebuffers, vertex arrays, buffers): move-only,
// deleted with their owner. Richer wrappers (Program, VolumeTexture, Framebuffer) build on these.

#include <GL/glew.h>

#include <utility>

namespace cornrow::core::gl {

template <void (*Delete)(GLuint)> class Object {
public:
    Object() = default;
    explicit Object(GLuint name) : name_(name) {}
    ~Object()
    {
        if (name_)
            Delete(name_);
    }
    Object(Object&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
    Object& operator=(Object&& other) noexcept
    {
        if (this != &other) {
            if (name_)
                Delete(name_);
            name_ = std::exchange(other.name_, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    GLuint name() const { return name_; }

private:
    GLuint name_ = 0;
};

inline void deleteTexture(GLuint name) { glDeleteTextures(1, &name); }
inline void deleteFramebuffer(GLuint name) { glDeleteFramebuffers(1, &name); }
inline void deleteVertexArray(GLuint name) { glDeleteVertexArrays(1, &name); }
inline void deleteBuffer(GLuint name) { glDeleteBuffers(1, &name); }
inline void deleteProgram(GLuint name) { glDeleteProgram(name); }
inline void deleteShader(GLuint name) { glDeleteShader(name); }
inline void deleteRenderbuffer(GLuint name) { glDeleteRenderbuffers(1, &name); }

using TextureName = Object<deleteTexture>;
using FramebufferName = Object<deleteFramebuffer>;
using VertexArrayName = Object<deleteVertexArray>;
using BufferName = Object<deleteBuffer>;
using ProgramName = Object<deleteProgram>;
using ShaderName = Object<deleteShader>;
using RenderbufferName = Object<deleteRenderbuffer>;

inline TextureName makeTexture()
{
    GLuint name = 0;
    glGenTextures(1, &name);
    return TextureName(name);
}
inline FramebufferName makeFramebuffer()
{
    GLuint name = 0;
    glGenFramebuffers(1, &name);
    return FramebufferName(name);
}
inline VertexArrayName makeVertexArray()
{
    GLuint name = 0;
    glGenVertexArrays(1, &name);
    return VertexArrayName(name);
}
inline BufferName makeBuffer()
{
    GLuint name = 0;
    glGenBuffers(1, &name);
    return BufferName(name);
}
inline RenderbufferName makeRenderbuffer()
{
    GLuint name = 0;
    glGenRenderbuffers(1, &name);
    return RenderbufferName(name);
}

// Restores a binding or capability on scope exit, so no GL state leaks out of a draw call.
class ScopedFramebufferBinding {
public:
    ScopedFramebufferBinding()
    {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
        glGetIntegerv(GL_VIEWPORT, viewport_);
    }
    ~ScopedFramebufferBinding()
    {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    }
    ScopedFramebufferBinding(const ScopedFramebufferBinding&) = delete;
    ScopedFramebufferBinding& operator=(const ScopedFramebufferBinding&) = delete;

private:
    GLint draw_ = 0, read_ = 0;
    GLint viewport_[4] = {};
};

}  // namespace cornrow::core::gl
