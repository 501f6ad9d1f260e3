#pragma once
// The render scale: the fraction of the output resolution (per axis) a renderer draws at before
// its image is upsampled to the output (core/gl/reduced_resolution.h). `auto` matches the
// volume's projected resolution: one pixel per voxel at the box's farthest corner, so the grid is
// never sampled more coarsely than the image samples it; never above 1. GL-free.

#include "core/box.h"
#include "core/scene/camera.h"

#include <string>

namespace cornrow::core {

// The scale at which one pixel spans `voxel` world units at the box's farthest corner from the
// eye, at most 1.
double voxelMatchedScale(const Camera& camera, const Box& box, double voxel, glm::ivec2 imageSize);

struct RenderScale {
    bool automatic = false;
    double fixed = 1.0;  // in (0, 1] when not automatic
    bool operator==(const RenderScale&) const = default;

    double resolve(const Camera& camera, const Box& box, double voxel, glm::ivec2 imageSize) const
    {
        return automatic ? voxelMatchedScale(camera, box, voxel, imageSize) : fixed;
    }
    std::string label() const;
};

}  // namespace cornrow::core
