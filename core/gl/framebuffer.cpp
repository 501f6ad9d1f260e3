#include "core/gl/framebuffer.h"

#include "core/error.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace cornrow::core::gl {

std::string framebufferStatusName(GLenum status)
{
    switch (status) {
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED (this driver cannot render to the format)";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "status 0x%04x", status);
    return hex;
}

Framebuffer::Framebuffer(glm::ivec2 size, ColorFormat format, DepthBuffer depth)
    : size_(size), format_(format), color_(makeTexture()), framebuffer_(makeFramebuffer())
{
    GLint maxTexture = 0, maxRenderbuffer = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
    const int limit = std::min(maxTexture, maxRenderbuffer);
    if (size.x < 1 || size.y < 1 || size.x > limit || size.y > limit)
        throw SceneError({Setting::Size}, "an image of " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                                              " is outside what this OpenGL can render (1.." + std::to_string(limit) + ")");
    const GLenum internalFormat = format == ColorFormat::RGBA8     ? GL_RGBA8
                                  : format == ColorFormat::RGBA16F ? GL_RGBA16F
                                                                   : GL_RGBA32F;
    // Earlier errors are not this framebuffer's: clear them so that an out-of-memory below is.
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
    GLint previousTexture = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);
    glBindTexture(GL_TEXTURE_2D, color_.name());
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), size.x, size.y, 0, GL_RGBA,
                 GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));

    ScopedFramebufferBinding restore;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.name());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.name(), 0);
    if (depth == DepthBuffer::Depth24) {
        depth_ = makeRenderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, depth_.name());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.x, size.y);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.name());
    }
    const std::string image = "an image of " + std::to_string(size.x) + "x" + std::to_string(size.y);
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw InputError(image + ": the GL driver has no memory for its framebuffer");
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw InternalError(image + ": the framebuffer is incomplete (" + framebufferStatusName(status) + ")");
}

void Framebuffer::bind() const
{
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.name());
    glViewport(0, 0, size_.x, size_.y);
}

void Framebuffer::clear(glm::vec4 color) const
{
    ScopedFramebufferBinding restore;
    bind();
    glClearColor(color.r, color.g, color.b, color.a);
    glClear(GL_COLOR_BUFFER_BIT);
}

Image Framebuffer::read() const
{
    ScopedFramebufferBinding restore;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.name());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    GLint previousAlignment = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &previousAlignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    Image glOrder(size_.x, size_.y);
    glReadPixels(0, 0, size_.x, size_.y, GL_RGBA, GL_FLOAT, glOrder.pixels().data());
    glPixelStorei(GL_PACK_ALIGNMENT, previousAlignment);
    // GL's row 0 is the bottom; the image's row 0 is the top.
    Image image(size_.x, size_.y);
    for (int y = 0; y < size_.y; ++y)
        std::copy_n(&glOrder.at(0, size_.y - 1 - y), size_.x, &image.at(0, y));
    return image;
}

}  // namespace cornrow::core::gl
