#pragma once
// The small text files a user hands the program (a transfer function, a RAW sidecar, a viewer
// state): read whole, after checking that the path is a regular file (a FIFO would block, a
// device never end) no larger than kMaxTextFileBytes (a JSON tree takes ten times its text).

#include <cstdint>
#include <filesystem>
#include <string>

namespace cornrow::core {

inline constexpr std::uintmax_t kMaxTextFileBytes = 16u << 20;

// Throws InputError "PATH: WHAT ..." (no such file, not a regular file, too large, unreadable).
std::string readTextFile(const std::filesystem::path& path, const std::string& what);

}  // namespace cornrow::core
