#pragma once
// Synthetic volumes, each defined by a continuous field over normalised box coordinates
// p in [0,1]^3 and sampled at voxel centres p = (i + 0.5) / dims. The field is kept on the volume
// (Volume::analytic) so a reference renderer can sample the function itself instead of the grid.
//
// Values are in [0,1] before typing: float32 volumes hold them as they are; integer types scale
// them to the type's full positive range (255, 65535, 32767) and round, as real data would be.
//
// Generators: marschner-lobb (Marschner and Lobb 1994), sphere, shells, shepp-logan (3D,
// the higher-contrast variant), and the stiff cases constant, step, slab, ramp. The extreme
// shapes (1x1x1, 512x512x1, 100:1 spacing) come from the `dims` and `spacing` keys.

#include "core/volume/volume.h"

#include <map>
#include <string>
#include <vector>

namespace cornrow::datasets {

// The Marschner-Lobb test signal at x in [-1,1]^3:
// rho = (1 - sin(pi z / 2) + alpha (1 + rho_r(sqrt(x^2 + y^2)))) / (2 (1 + alpha)),
// rho_r(r) = cos(2 pi fM cos(pi r / 2)). Values lie in [0,1].
double marschnerLobb(const glm::dvec3& x, double fm = 6.0, double alpha = 0.25);

struct GeneratorSettings {
    glm::ivec3 dims{64};
    glm::dvec3 spacing{1.0};
    core::VoxelType type = core::VoxelType::Float32;
    // Generator-specific keys (fm, alpha, radius, value, ...), already split from the spec.
    std::map<std::string, std::string> keys;
};

// Throws InputError naming `spec` for an unknown generator, an unknown key or a bad value.
core::Volume generate(const std::string& spec, const std::string& generator,
                      const GeneratorSettings& settings);

std::vector<std::string> generatorNames();

}  // namespace cornrow::datasets
