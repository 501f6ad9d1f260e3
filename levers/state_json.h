#pragma once
// The levers of one command as JSON, and back: the viewer's saved state. Each lever the command
// takes in the frame's or the viewer's scope is a key named as its flag without the dashes
// ("early-exit"), under "frame" or "viewer"; a value reads back through the lever's own codec,
// so the file is held to the same ranges and refusals as the flags. GL-free.

#include "levers/lever.h"

#include <string>

namespace cornrow::levers {

// What a file of this form says it is, and its version.
inline constexpr const char* kStateFormat = "cornrow levers";
inline constexpr int kStateVersion = 2;

Json leversJson(const Options& options, Command command);
// Reads `json` into a copy of `base`: a key not given keeps the base's value. Throws InputError
// "SOURCE: view state key 'frame.step': expected ..." for a value out of range, an unknown key,
// or a file of another form.
Options readLeversJson(const std::string& text, const std::string& source, Command command, const Options& base);

}  // namespace cornrow::levers
