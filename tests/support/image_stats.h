#pragma once
// Small image measures for the renderer tests (the project's metrics proper live in core/ once the
// image-quality work lands).

#include "core/image.h"

#include <cmath>

namespace cornrow::test {

inline double rmse(const core::Image& a, const core::Image& b, int channel = -1)
{
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i)
        for (int c = 0; c < 4; ++c)
            if (channel < 0 || channel == c) {
                const double d = static_cast<double>(a.pixels()[i][c]) - b.pixels()[i][c];
                sum += d * d;
                ++n;
            }
    return std::sqrt(sum / static_cast<double>(n));
}

inline double mean(const core::Image& image, int channel)
{
    double sum = 0.0;
    for (const auto& p : image.pixels())
        sum += p[channel];
    return sum / static_cast<double>(image.pixels().size());
}

inline bool allFinite(const core::Image& image)
{
    for (const auto& p : image.pixels())
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(p[c]))
                return false;
    return true;
}

}  // namespace cornrow::test
