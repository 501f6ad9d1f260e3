// The 2D transfer function's histogram (app/viewer/histogram_2d.h).

#include "app/viewer/histogram_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cornrow::app::viewer {

Histogram2D valueGradientHistogram(const core::Volume& volume, const core::IntensityWindow& window,
                                   const core::GradientVolume& gradients, int bins)
{
    Histogram2D h;
    if (!gradients.whole() || gradients.dims != volume.dims() || gradients.gradients.size() != volume.voxelCount() || bins < 1)
        return h;
    h.bins = bins;
    std::vector<std::uint64_t> counts(static_cast<std::size_t>(bins) * static_cast<std::size_t>(bins), 0);
    const std::size_t stride = std::max<std::size_t>(1, (volume.voxelCount() + kHistogram2DSamples - 1) / kHistogram2DSamples);
    const core::Rescale rescale = volume.rescale();
    // A zero field has no boundary anywhere: every voxel in the bottom row.
    const double toG = gradients.maxMagnitude > 0.0f ? 1.0 / gradients.maxMagnitude : 0.0;
    const auto binOf = [bins](double x) { return std::min(static_cast<int>(x * bins), bins - 1); };
    core::forEachSlab(volume, [&](auto voxels, std::size_t first) {
        for (std::size_t j = (stride - first % stride) % stride; j < voxels.size(); j += stride) {
            const double value = rescale.slope * static_cast<double>(voxels[j]) + rescale.intercept;
            const double magnitude = glm::length(gradients.gradients[first + j]);
            if (!std::isfinite(value) || !std::isfinite(magnitude))
                continue;
            const int t = binOf(window.apply(value));
            const int g = binOf(std::clamp(magnitude * toG, 0.0, 1.0));
            ++counts[static_cast<std::size_t>(g) * static_cast<std::size_t>(bins) + static_cast<std::size_t>(t)];
        }
    });
    h.counts.reserve(counts.size());
    for (const std::uint64_t c : counts)
        h.counts.push_back(std::log1p(static_cast<float>(c)));
    h.max = *std::max_element(h.counts.begin(), h.counts.end());
    return h;
}

}  // namespace cornrow::app::viewer
