#include "gradients/gradient_filter.h"

#include "core/input_limits.h"

#include "core/parallel.h"
#include "core/volume/volume_statistics.h"

#include <algorithm>
#include <cmath>

namespace cornrow::gradients {

namespace {

// Data values as floats, non-finite ones replaced as core/volume/texture_data.h replaces them (by the
// volume's finite minimum `lo` and maximum `hi`).
struct Finite {
    double lo, hi;
    float operator()(double v) const { return static_cast<float>(std::isnan(v) ? lo : std::isinf(v) ? (v > 0 ? hi : lo) : v); }
};

Finite finiteOf(const core::Volume& volume)
{
    const auto stats = core::computeStatistics(volume, 1);
    return {stats.min, stats.max};
}

// The gradients of the voxels in [origin, origin + size), from a float copy of that box and the
// voxel around it (clamped to the volume): so a region's gradients are the whole volume's there.
core::GradientVolume regionGradients(const core::Volume& volume, GradientMethod method, Finite finite, glm::ivec3 origin,
                                     glm::ivec3 size)
{
    const glm::ivec3 d = volume.dims();
    const glm::dvec3 spacing = volume.spacing();
    const glm::ivec3 from = glm::max(origin - 1, glm::ivec3(0)), to = glm::min(origin + size + 1, d);
    const glm::ivec3 copy = to - from;
    std::vector<float> v(static_cast<std::size_t>(copy.x) * copy.y * copy.z);
    core::parallelFor(0, copy.z, [&](int z) {
        for (int y = 0; y < copy.y; ++y) {
            const std::size_t in = volume.index(from.x, from.y + y, from.z + z);
            float* out = &v[(static_cast<std::size_t>(z) * copy.y + y) * copy.x];
            for (int x = 0; x < copy.x; ++x)
                out[x] = finite(volume.value(in + static_cast<std::size_t>(x)));
        }
    });
    const auto at = [&](int x, int y, int z) {
        return v[(static_cast<std::size_t>(z - from.z) * copy.y + (y - from.y)) * copy.x + (x - from.x)];
    };
    core::GradientVolume result;
    result.dims = size;
    result.gradients.resize(static_cast<std::size_t>(size.x) * size.y * size.z);
    std::vector<float> maxPerSlice(static_cast<std::size_t>(size.z), 0.0f);
    core::parallelFor(0, size.z, [&](int rz) {
        float sliceMax = 0.0f;
        for (int ry = 0; ry < size.y; ++ry)
            for (int rx = 0; rx < size.x; ++rx) {
                const glm::ivec3 p = origin + glm::ivec3(rx, ry, rz);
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
                result.gradients[(static_cast<std::size_t>(rz) * size.y + ry) * size.x + rx] = g;
                sliceMax = std::max(sliceMax, glm::length(g));
            }
        maxPerSlice[static_cast<std::size_t>(rz)] = sliceMax;
    });
    result.maxMagnitude = maxPerSlice.empty() ? 0.0f : *std::max_element(maxPerSlice.begin(), maxPerSlice.end());
    return result;
}

}  // namespace

std::uintmax_t wholeGradientBytes(const core::Volume& volume)
{
    // The float copy of the values and the gradients themselves, beside the volume.
    return volume.voxelCount() * (sizeof(float) + sizeof(glm::vec3));
}

std::optional<std::string> wholeGradientRefusal(const core::Volume& volume)
{
    try {
        core::checkFitsMemory(volume.name() + ": its gradient volume", wholeGradientBytes(volume));
    } catch (const core::InputError& e) {
        return std::string(e.what()) + "; the GPU modes make them brick by brick";
    }
    return std::nullopt;
}

core::GradientVolume computeGradients(const core::Volume& volume, GradientMethod method)
{
    core::checkFitsMemory(volume.name() + ": its gradient volume", wholeGradientBytes(volume));
    return regionGradients(volume, method, finiteOf(volume), glm::ivec3(0), volume.dims());
}

core::GradientVolume gradientsByRegion(const core::Volume& volume, GradientMethod method)
{
    const Finite finite = finiteOf(volume);
    const glm::ivec3 d = volume.dims();
    core::GradientVolume result;
    result.dims = d;
    // The largest magnitude (the packing's scale), a slab of layers at a time: about 256 MiB of
    // copy and gradients together (16 bytes a voxel; at least one layer), the slab's pages let go
    // after it.
    const std::size_t layer = static_cast<std::size_t>(d.x) * d.y;
    const int slab = static_cast<int>(std::clamp<std::size_t>((std::size_t{256} << 20) / (layer * 16), 1, static_cast<std::size_t>(d.z)));
    for (int z = 0; z < d.z; z += slab) {
        const int layers = std::min(slab, d.z - z);
        result.maxMagnitude = std::max(result.maxMagnitude, regionGradients(volume, method, finite, {0, 0, z}, {d.x, d.y, layers}).maxMagnitude);
        const int first = std::max(z - 1, 0), last = std::min(z + layers + 1, d.z);
        volume.releaseVoxels(static_cast<std::size_t>(first) * layer, static_cast<std::size_t>(last - first) * layer);
    }
    result.region = [&volume, method, finite](glm::ivec3 origin, glm::ivec3 size) {
        return regionGradients(volume, method, finite, origin, size);
    };
    result.refusal = wholeGradientRefusal(volume).value_or(volume.name() + ": its gradients are made by region, not whole");
    return result;
}

}  // namespace cornrow::gradients
