#include "core/volume/gradient_volume.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace cornrow::core {

PackedGradients packGradients(const GradientVolume& g, GradientPacking packing) { return packGradients(g, packing, packingScale(g)); }

PackedGradients packGradients(const GradientVolume& g, GradientPacking packing, float scale)
{
    PackedGradients p;
    p.packing = packing;
    p.dims = g.dims;
    p.scale = scale;
    const float inverse = 1.0f / p.scale;
    const std::size_t n = g.gradients.size();
    p.texels.resize(n * (packing == GradientPacking::Rgb8 ? 3 : 6));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
            const float unit = std::clamp(g.gradients[i][static_cast<int>(c)] * inverse, -1.0f, 1.0f);
            if (packing == GradientPacking::Rgb8) {
                p.texels[3 * i + c] = static_cast<std::byte>(std::lround((unit * 0.5f + 0.5f) * 255.0f));
            } else {
                const std::uint16_t half = glm::packHalf1x16(unit);
                std::memcpy(p.texels.data() + 6 * i + 2 * c, &half, 2);
            }
        }
    return p;
}

glm::vec3 unpackGradient(const PackedGradients& p, std::size_t i)
{
    glm::vec3 g;
    for (std::size_t c = 0; c < 3; ++c) {
        if (p.packing == GradientPacking::Rgb8) {
            const float byte = static_cast<float>(std::to_integer<int>(p.texels[3 * i + c]));
            g[static_cast<int>(c)] = (byte / 255.0f * 2.0f - 1.0f) * p.scale;
        } else {
            std::uint16_t half;
            std::memcpy(&half, p.texels.data() + 6 * i + 2 * c, 2);
            g[static_cast<int>(c)] = glm::unpackHalf1x16(half) * p.scale;
        }
    }
    return g;
}

}  // namespace cornrow::core
