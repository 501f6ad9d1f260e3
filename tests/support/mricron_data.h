#pragma once
// Debian's mricron-data: the Colin27 MRI (ch2.nii.gz, ch2bet.nii.gz) and the atlases on its grid.
// The test command installs the package (scripts/test.sh), so a test that needs one of its files
// fails, naming the package, where it is missing: it never passes without looking.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

namespace cornrow::test {

inline constexpr const char* kMricronTemplates = "/usr/share/mricron/templates/";

// The path of templates/NAME, required to exist.
inline std::string mricronFile(const std::string& name)
{
    const std::string path = kMricronTemplates + name;
    INFO(path << " is missing: install Debian's mricron-data (scripts/test.sh does)");
    REQUIRE(std::filesystem::exists(path));
    return path;
}

}  // namespace cornrow::test
