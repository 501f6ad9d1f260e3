#pragma once
// Blinn-Phong shading from the gradient: the CPU twin of blinnPhong in shaders/common_shade.glsl,
// which the reference shades with. A headlight: the light is at the eye. Normals are two-sided
// (flipped to face the viewer); where the gradient magnitude is below the threshold a sample stays
// unlit (its classified colour) instead of dividing by zero.

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace cornrow::core {

struct Lighting {
    bool enabled = false;
    double ambient = 0.25;
    double diffuse = 0.7;
    double specular = 0.35;
    double shininess = 32.0;
    // Fraction of the volume's largest gradient magnitude below which a sample is unlit. Above
    // RGB8 packing's quantisation (0.4% of the largest magnitude).
    double gradientThreshold = 0.02;
    bool operator==(const Lighting&) const = default;
};

// A point's lighting: the straight colour c becomes c * diffuse + specular.
struct Shade {
    double diffuse = 1.0;
    double specular = 0.0;
};

// `toEye` unit; `threshold` the magnitude below which the point stays unlit (Shade{}).
inline Shade blinnPhong(const Lighting& l, const glm::dvec3& gradient, const glm::dvec3& toEye, double threshold)
{
    const double magnitude = glm::length(gradient);
    if (!(magnitude > threshold))
        return {};
    glm::dvec3 n = -gradient / magnitude;
    if (glm::dot(n, toEye) < 0.0)
        n = -n;
    const double cosine = std::max(glm::dot(n, toEye), 0.0);
    return {l.ambient + l.diffuse * cosine, l.specular * std::pow(cosine, l.shininess)};
}

}  // namespace cornrow::core
