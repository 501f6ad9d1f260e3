#pragma once
// Empty-space skipping's data (GL-free): the range of normalised values in each brick of
// size^3 voxels, over the voxels trilinear interpolation reads anywhere inside the brick (the
// brick and a one-voxel apron, clamped at the volume's edge as the texture clamps). A brick whose
// whole range the classifier maps to opacity 0 contributes nothing to any DVR ray, whatever the
// step, so the ray caster need not sample it.

#include "core/classifier.h"
#include "core/texture_data.h"

#include <glm/glm.hpp>

#include <vector>

namespace cornrow::core {

struct BrickRanges {
    int brickSize = 8;            // voxels per brick edge
    glm::ivec3 dims{0};           // the volume's voxels
    glm::ivec3 bricks{0};         // ceil(dims / brickSize)
    std::vector<glm::vec2> range;  // (min, max) in texture units per brick, x fastest
    double dataAtZero = 0.0, dataAtOne = 1.0;  // texture units -> data units, as NormalisedVoxels

    std::size_t index(glm::ivec3 b) const
    {
        return (static_cast<std::size_t>(b.z) * bricks.y + b.y) * bricks.x + b.x;
    }
};

BrickRanges computeBrickRanges(const NormalisedVoxels& voxels, glm::ivec3 dims, int brickSize = 8);

// Per brick: can the classifier give any value of its range an opacity above 0?
std::vector<bool> visibleBricks(const BrickRanges& ranges, const Classifier& classifier);

}  // namespace cornrow::core
