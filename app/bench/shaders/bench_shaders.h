#pragma once
// The bench's own shaders (this folder), embedded at build time like shaders/: the rooflines'
// stages. The lookup falls back to shaders/ for the stages they share (the full-screen triangle).

#include <string_view>
#include <vector>

namespace cornrow::app::bench::embedded {

// The text of app/bench/shaders/NAME; throws InternalError if no such file was embedded.
std::string_view source(std::string_view name);
std::vector<std::string_view> names();

}  // namespace cornrow::app::bench::embedded

namespace cornrow::app::bench {

// A file of this folder, else of shaders/ (a shaders::SourceLookup).
std::string_view benchShaderSource(std::string_view name);

}  // namespace cornrow::app::bench
