#pragma once
// The volume spec of docs/cli.md: a path (.raw with sidecar or name pattern, .tif/.tiff, a folder of
// TIFFs, .nii/.nii.gz) or `synthetic:NAME[:key=value,...]`. Dispatches to the loader or generator.

#include "core/volume/volume.h"

#include <string>

namespace cornrow::datasets {

// The built-in default scene's volume, used when no spec is given.
inline constexpr const char* kDefaultVolumeSpec = "synthetic:marschner-lobb:n=64";

// Throws InputError naming the spec (or the file) on any problem.
core::Volume loadVolume(const std::string& spec);

}  // namespace cornrow::datasets
