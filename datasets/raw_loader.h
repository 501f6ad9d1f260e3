#pragma once
// RAW volumes: headerless voxels, x fastest. The layout comes from a JSON sidecar `NAME.raw.json`
// ({"dims": [x, y, z], "type": "uint8", "spacing": [1, 1, 1], "endian": "little"}, optional
// "header_bytes" to skip, optional "index_to_world": 3 or 4 rows of voxel index -> world RAS mm,
// whose column lengths are the spacing) or, without one, from the name pattern `name_WxHxD_TYPE.raw` used by
// public volume collections (spacing 1, little-endian). The file's size must match exactly.

#include "core/volume/volume.h"

#include <filesystem>

namespace cornrow::datasets {

core::Volume loadRaw(const std::filesystem::path& path);

}  // namespace cornrow::datasets
