#pragma once
// A gradient per voxel in world units (data units per mm, the spacing applied), and its packing
// for the GPU. Computed by gradients/, uploaded by core/gl/, only when a scene needs it.

#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace cornrow::core {

struct GradientVolume {
    glm::ivec3 dims{0};
    std::vector<glm::vec3> gradients;  // x fastest; empty where made by region
    float maxMagnitude = 0.0f;
    // Out of core (a volume whose gradient volume does not fit memory): no voxel is kept, and
    // `region` makes the gradients of [origin, origin + dims) when asked (a brick's texture), as
    // the whole volume would have them; `refusal` says why what needs them all cannot have them.
    std::function<GradientVolume(glm::ivec3 origin, glm::ivec3 dims)> region;
    std::string refusal;
    bool whole() const { return !region; }

    const glm::vec3& at(int x, int y, int z) const
    {
        return gradients[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x];
    }
};

enum class GradientPacking { Rgb8, Rgb16F };

// Gradients divided by `scale` (the largest magnitude, or 1 for a zero field) so they lie in
// [-1,1]^3; RGB8 maps that to [0,255] as (g + 1) / 2, RGB16F holds half floats.
struct PackedGradients {
    GradientPacking packing = GradientPacking::Rgb8;
    glm::ivec3 dims{0};
    std::vector<std::byte> texels;  // 3 bytes (RGB8) or 3 halves (RGB16F) per voxel
    float scale = 1.0f;
};

// RGB8 or RGB16F of the gradient divided by its largest magnitude, so the error of 8-bit gradients
// can be measured against 16-bit floats. A zero field packs with scale 1 (no division by zero).
PackedGradients packGradients(const GradientVolume& gradients, GradientPacking packing);
// The same with a given scale: a region's gradients packed as their whole volume's are.
PackedGradients packGradients(const GradientVolume& gradients, GradientPacking packing, float scale);
// The scale packGradients divides by: the largest magnitude, or 1 for a zero field.
inline float packingScale(const GradientVolume& gradients) { return gradients.maxMagnitude > 0.0f ? gradients.maxMagnitude : 1.0f; }
// The gradient one packed voxel decodes to (tests and the CPU reference).
glm::vec3 unpackGradient(const PackedGradients& packed, std::size_t index);

}  // namespace cornrow::core
