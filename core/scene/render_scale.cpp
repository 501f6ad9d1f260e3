#include "core/scene/render_scale.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cornrow::core {

double voxelMatchedScale(const Camera& camera, const Box& box, double voxel, glm::ivec2 imageSize)
{
    double farthest = camera.nearPlane;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
        farthest = std::max(farthest, -(camera.view * glm::dvec4(corner, 1.0)).z);
    }
    const double pixelsPerVoxel = voxel * pixelsPerWorldUnit(camera, farthest, imageSize);
    return pixelsPerVoxel > 1.0 ? 1.0 / pixelsPerVoxel : 1.0;
}

std::string RenderScale::label() const
{
    if (automatic)
        return "auto";
    std::ostringstream s;
    s << fixed;
    return s.str();
}

}  // namespace cornrow::core
