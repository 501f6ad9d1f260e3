#include "gradients/gradient_filter.h"

#include "core/input_limits.h"

#include "core/parallel.h"
#include "core/volume_statistics.h"

#include <algorithm>
#include <cmath>

namespace cornrow::gradients {

namespace {

// Data values as floats, non-finite ones replaced as core/texture_data.h replaces them.
std::vector<float> finiteValues(const core::Volume& volume)
{
    const auto stats = core::computeStatistics(volume, 1);
    std::vector<float> values(volume.voxelCount());
    core::parallelFor(0, volume.dims().z, [&](int z) {
        const std::size_t begin = volume.index(0, 0, z);
        const std::size_t end = begin + static_cast<std::size_t>(volume.dims().x) * volume.dims().y;
        for (std::size_t i = begin; i < end; ++i) {
            const double v = volume.value(i);
            values[i] = static_cast<float>(std::isnan(v) ? stats.min : std::isinf(v) ? (v > 0 ? stats.max : stats.min) : v);
        }
    });
    return values;
}

}  // namespace

core::GradientVolume computeGradients(const core::Volume& volume, GradientMethod method)
{
    const glm::ivec3 d = volume.dims();
    const glm::dvec3 spacing = volume.spacing();
    // The float copy of the values and the gradients themselves, beside the volume.
    core::checkFitsMemory(volume.name() + ": its gradient volume", volume.voxelCount() * (sizeof(float) + sizeof(glm::vec3)));
    const std::vector<float> v = finiteValues(volume);
    const auto at = [&](int x, int y, int z) {
        return v[(static_cast<std::size_t>(z) * d.y + y) * d.x + x];
    };
    core::GradientVolume result;
    result.dims = d;
    result.gradients.resize(volume.voxelCount());
    std::vector<float> maxPerSlice(static_cast<std::size_t>(d.z), 0.0f);
    core::parallelFor(0, d.z, [&](int z) {
        float sliceMax = 0.0f;
        for (int y = 0; y < d.y; ++y)
            for (int x = 0; x < d.x; ++x) {
                const glm::ivec3 p(x, y, z);
                glm::ivec3 lo, hi;
                for (int a = 0; a < 3; ++a) {
                    lo[a] = std::max(p[a] - 1, 0);
                    hi[a] = std::min(p[a] + 1, d[a] - 1);
                }
                glm::vec3 g(0.0f);
                for (int a = 0; a < 3; ++a) {
                    const int steps = hi[a] - lo[a];
                    if (steps == 0)
                        continue;  // one voxel thick along this axis: no derivative
                    const float distance = static_cast<float>(steps * spacing[a]);
                    glm::ivec3 plus = p, minus = p;
                    plus[a] = hi[a];
                    minus[a] = lo[a];
                    if (method == GradientMethod::CentralDifference) {
                        g[a] = (at(plus.x, plus.y, plus.z) - at(minus.x, minus.y, minus.z)) / distance;
                        continue;
                    }
                    // Sobel: the difference smoothed by (1, 2, 1) along both other axes.
                    const int b = (a + 1) % 3, c = (a + 2) % 3;
                    float sum = 0.0f, weights = 0.0f;
                    for (int db = -1; db <= 1; ++db)
                        for (int dc = -1; dc <= 1; ++dc) {
                            glm::ivec3 q = p;
                            q[b] = std::clamp(p[b] + db, 0, d[b] - 1);
                            q[c] = std::clamp(p[c] + dc, 0, d[c] - 1);
                            const float w = static_cast<float>((2 - std::abs(db)) * (2 - std::abs(dc)));
                            glm::ivec3 qp = q, qm = q;
                            qp[a] = hi[a];
                            qm[a] = lo[a];
                            sum += w * (at(qp.x, qp.y, qp.z) - at(qm.x, qm.y, qm.z));
                            weights += w;
                        }
                    g[a] = sum / (weights * distance);
                }
                result.gradients[volume.index(x, y, z)] = g;
                sliceMax = std::max(sliceMax, glm::length(g));
            }
        maxPerSlice[static_cast<std::size_t>(z)] = sliceMax;
    });
    result.maxMagnitude = *std::max_element(maxPerSlice.begin(), maxPerSlice.end());
    return result;
}

}  // namespace cornrow::gradients
