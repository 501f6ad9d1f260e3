#pragma once
// Writes an output file so that it either appears complete or not at all: the content goes to a
// temporary file beside the target, which is renamed over it only once it is fully written.
// "Never a partial output file" (the bad-input rule) rests on this.

#include <filesystem>
#include <functional>

namespace cornrow::core {

// Calls write(tempPath); on success renames tempPath to `target`, on any exception removes
// tempPath and rethrows. Throws InputError naming `target` if its folder does not exist or the
// rename fails.
void writeAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path& tempPath)>& write);

}  // namespace cornrow::core
