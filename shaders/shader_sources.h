#pragma once
// The shader files of this folder, embedded at build time (cmake/EmbedShaders.cmake).

#include <string_view>
#include <vector>

namespace cornrow::shaders {

// The text of shaders/NAME; throws InternalError if no such file was embedded.
std::string_view source(std::string_view name);
std::vector<std::string_view> names();

}  // namespace cornrow::shaders
