#pragma once
// A float RGBA image: linear, premultiplied colour, what every renderer produces. Row 0 is the top
// of the picture (the camera's up), as in the PNG.

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace cornrow::core {

class Image {
public:
    Image() = default;
    // Throws InputError if the image would not fit in memory (core/input_limits.h).
    Image(int width, int height, glm::vec4 fill = glm::vec4(0.0f));

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return pixels_.empty(); }

    glm::vec4& at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
    const glm::vec4& at(int x, int y) const
    {
        return pixels_[static_cast<std::size_t>(y) * width_ + x];
    }
    std::vector<glm::vec4>& pixels() { return pixels_; }
    const std::vector<glm::vec4>& pixels() const { return pixels_; }

private:
    int width_ = 0;
    int height_ = 0;
    std::vector<glm::vec4> pixels_;
};

}  // namespace cornrow::core
