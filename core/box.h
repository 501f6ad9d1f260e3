#pragma once
// An axis-aligned box in world space: the volume's proxy geometry, or a clip box inside it.

#include <glm/glm.hpp>

#include <algorithm>
#include <limits>
#include <utility>

namespace cornrow::core {

struct Box {
    glm::dvec3 min{0.0}, max{0.0};
    bool operator==(const Box&) const = default;

    glm::dvec3 size() const { return max - min; }
    glm::dvec3 centre() const { return 0.5 * (min + max); }
    bool empty() const { return !(max.x > min.x && max.y > min.y && max.z > min.z); }

    // The volume's box: dims x spacing, centred at the origin.
    static Box centred(glm::dvec3 extent) { return {-0.5 * extent, 0.5 * extent}; }
};

// The slab test: the span [t0, t1] (t0 >= 0) of the ray origin + t direction inside the box, false
// where it misses. Directions parallel to a face give infinities, not NaN. The CPU twin of the
// shaders' slab tests (raycast.frag's slab, slicer_slices.frag's rayInBox).
inline bool clipRay(const glm::dvec3& origin, const glm::dvec3& direction, const Box& box, double& t0, double& t1)
{
    t0 = 0.0;
    t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (direction[a] == 0.0) {
            if (origin[a] < box.min[a] || origin[a] > box.max[a])
                return false;
            continue;
        }
        double near = (box.min[a] - origin[a]) / direction[a];
        double far = (box.max[a] - origin[a]) / direction[a];
        if (near > far)
            std::swap(near, far);
        t0 = std::max(t0, near);
        t1 = std::min(t1, far);
    }
    return t1 > t0;
}

}  // namespace cornrow::core
