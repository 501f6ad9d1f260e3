#include "core/image/image.h"

#include "core/input_limits.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace cornrow::core {

// Every image a size comes to (a flag, a file's header) is checked against the memory budget.
Image::Image(int width, int height, glm::vec4 fill) : width_(std::max(width, 0)), height_(std::max(height, 0))
{
    const auto bytes = static_cast<std::uintmax_t>(width_) * static_cast<std::uintmax_t>(height_) * sizeof(glm::vec4);
    checkFitsMemory("an image of " + std::to_string(width) + "x" + std::to_string(height), bytes);
    pixels_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), fill);
}

}  // namespace cornrow::core
