#pragma once
// Numbers on the command line, shared by the flags of every command: each malformed value throws
// InputError naming the flag, as "FLAG: expected ..., got 'TEXT'".

#include "core/scene/render_scale.h"

#include <string>

namespace cornrow::levers {

// A finite number, the whole text.
double parseNumber(const std::string& flag, const std::string& text);
// The same, or a fraction "a/b" (steps are naturally written as fractions of a voxel).
double parseNumberOrFraction(const std::string& flag, const std::string& text);
// "auto" or a scale in (0, 1], a number or a fraction.
core::RenderScale parseRenderScale(const std::string& flag, const std::string& text);

}  // namespace cornrow::levers
