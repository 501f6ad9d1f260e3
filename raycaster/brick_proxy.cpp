#include "raycaster/brick_proxy.h"

#include <algorithm>

namespace cornrow::raycaster {

std::vector<glm::vec3> visibleBrickFaces(const core::BrickRanges& ranges, const std::vector<bool>& visible,
                                         const core::Box& box, glm::dvec3 spacing, const core::Box& clip)
{
    const glm::ivec3 n = ranges.bricks;
    const auto brickBox = [&](glm::ivec3 b) {
        const core::Box whole = core::brickBox(ranges, b, box, spacing);
        return core::Box{glm::max(whole.min, clip.min), glm::min(whole.max, clip.max)};
    };
    // A brick counts when it is visible and something of it is left inside the clip box.
    const auto shown = [&](glm::ivec3 b) {
        if (glm::any(glm::lessThan(b, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(b, n)))
            return false;
        return visible[ranges.index(b)] && !brickBox(b).empty();
    };
    std::vector<glm::vec3> triangles;
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                const glm::ivec3 b(x, y, z);
                if (!shown(b))
                    continue;
                const core::Box c = brickBox(b);
                for (int axis = 0; axis < 3; ++axis)
                    for (int side = 0; side < 2; ++side) {
                        glm::ivec3 neighbour = b;
                        neighbour[axis] += side ? 1 : -1;
                        if (shown(neighbour))
                            continue;
                        // The face's four corners, ordered counter-clockwise seen from outside
                        // (along +axis for side 1, -axis for side 0).
                        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                        glm::dvec3 corner[4];
                        for (int k = 0; k < 4; ++k) {
                            corner[k][axis] = side ? c.max[axis] : c.min[axis];
                            const bool du = k == 1 || k == 2, dv = k == 2 || k == 3;
                            corner[k][u] = du ? c.max[u] : c.min[u];
                            corner[k][v] = dv ? c.max[v] : c.min[v];
                        }
                        const int order[2][6] = {{0, 3, 2, 0, 2, 1}, {0, 1, 2, 0, 2, 3}};
                        for (int k : order[side])
                            triangles.emplace_back(corner[k]);
                    }
            }
    return triangles;
}

}  // namespace cornrow::raycaster
