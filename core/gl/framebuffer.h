#pragma once
// A framebuffer with one float colour attachment (RGBA16F or RGBA32F): every renderer composites
// into one of these; 8 bits exist only in the PNG written at the end. RGBA8 exists for the tests
// that show what an 8-bit target loses.

#include "core/gl/objects.h"
#include "core/image/color_format.h"
#include "core/image/image.h"

#include <glm/glm.hpp>

#include <string>

namespace cornrow::core::gl {

using core::ColorFormat;
enum class DepthBuffer { None, Depth24 };  // a depth attachment for passes that keep the nearest or farthest surface

// "GL_FRAMEBUFFER_UNSUPPORTED (...)", or the status in hex: for the message of an incomplete one.
std::string framebufferStatusName(GLenum status);

class Framebuffer {
public:
    // Throws InputError if `size` exceeds GL_MAX_TEXTURE_SIZE or GL_MAX_RENDERBUFFER_SIZE.
    Framebuffer(glm::ivec2 size, ColorFormat format, DepthBuffer depth = DepthBuffer::None);

    glm::ivec2 size() const { return size_; }
    ColorFormat format() const { return format_; }
    GLuint name() const { return framebuffer_.name(); }
    GLuint colorTexture() const { return color_.name(); }

    // Binds for drawing and sets the viewport to the whole attachment.
    void bind() const;
    void clear(glm::vec4 color) const;
    // Reads the colour attachment back as floats, flipped so row 0 is the top of the picture.
    Image read() const;

private:
    glm::ivec2 size_;
    ColorFormat format_;
    TextureName color_;
    RenderbufferName depth_;
    FramebufferName framebuffer_;
};

}  // namespace cornrow::core::gl
