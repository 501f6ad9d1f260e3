#include "core/volume/volume_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cornrow::core {

double VolumeStatistics::percentile(double fraction) const
{
    if (finiteCount == 0 || histogram.empty())
        return min;
    const double target = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(finiteCount);
    const double binWidth = (max - min) / static_cast<double>(histogram.size());
    double below = 0.0;
    for (std::size_t bin = 0; bin < histogram.size(); ++bin) {
        const double inBin = static_cast<double>(histogram[bin]);
        if (below + inBin >= target && inBin > 0.0)
            return min + binWidth * (static_cast<double>(bin) + (target - below) / inBin);
        below += inBin;
    }
    return max;
}

VolumeStatistics computeStatistics(const Volume& volume, int histogramBins)
{
    VolumeStatistics stats;
    const Rescale rescale = volume.rescale();
    // Two passes over the stored values: range first, then the histogram over that range.
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    double sum = 0.0;
    // Slab by slab: a mapped volume's pages leave resident memory as the pass goes.
    forEachSlab(volume, [&](auto voxels, std::size_t) {
        for (const auto stored : voxels) {
            const double v = rescale.slope * static_cast<double>(stored) + rescale.intercept;
            if (std::isnan(v)) {
                ++stats.nanCount;
            } else if (std::isinf(v)) {
                ++stats.infCount;
            } else {
                ++stats.finiteCount;
                lo = std::min(lo, v);
                hi = std::max(hi, v);
                sum += v;
            }
        }
    });
    if (stats.finiteCount == 0)
        return stats;
    stats.min = lo;
    stats.max = hi;
    stats.mean = sum / static_cast<double>(stats.finiteCount);
    stats.histogram.assign(static_cast<std::size_t>(std::max(histogramBins, 1)), 0);
    const double scale = hi > lo ? static_cast<double>(stats.histogram.size()) / (hi - lo) : 0.0;
    const auto lastBin = stats.histogram.size() - 1;
    forEachSlab(volume, [&](auto voxels, std::size_t) {
        for (const auto stored : voxels) {
            const double v = rescale.slope * static_cast<double>(stored) + rescale.intercept;
            if (!std::isfinite(v))
                continue;
            const auto bin = static_cast<std::size_t>((v - lo) * scale);
            ++stats.histogram[std::min(bin, lastBin)];
        }
    });
    return stats;
}

}  // namespace cornrow::core
