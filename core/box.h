#pragma once
// An axis-aligned box in world space: the volume's proxy geometry, or a clip box inside it.

#include <glm/glm.hpp>

namespace cornrow::core {

struct Box {
    glm::dvec3 min{0.0}, max{0.0};

    glm::dvec3 size() const { return max - min; }
    glm::dvec3 centre() const { return 0.5 * (min + max); }
    bool empty() const { return !(max.x > min.x && max.y > min.y && max.z > min.z); }

    // The volume's box: dims x spacing, centred at the origin.
    static Box centred(glm::dvec3 extent) { return {-0.5 * extent, 0.5 * extent}; }
};

}  // namespace cornrow::core
