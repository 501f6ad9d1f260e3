#pragma once
// Blinn-Phong shading from the gradient (shaders/common_shade.glsl). A headlight: the light is at
// the eye. Normals are two-sided (flipped to face the viewer); where the gradient magnitude is
// below the threshold a sample stays unlit (its classified colour) instead of dividing by zero.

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
};

}  // namespace cornrow::core
