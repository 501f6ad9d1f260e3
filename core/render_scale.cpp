#include "core/render_scale.h"

#include "core/error.h"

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

RenderScale RenderScale::parse(const std::string& flag, const std::string& text)
{
    if (text == "auto")
        return {true, 1.0};
    double value = std::nan("");
    try {
        std::size_t used = 0;
        const auto slash = text.find('/');
        if (slash == std::string::npos) {
            value = std::stod(text, &used);
            if (used != text.size())
                value = std::nan("");
        } else {
            value = std::stod(text.substr(0, slash), &used) / std::stod(text.substr(slash + 1));
        }
    } catch (const std::exception&) {
    }
    if (!(value > 0.0 && value <= 1.0))
        throw InputError(flag + ": expected auto or a scale in (0, 1], got '" + text + "'");
    return {false, value};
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
