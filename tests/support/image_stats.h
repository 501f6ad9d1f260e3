#pragma once
// Small image facts for the renderer tests; the measures (RMSE, PSNR, SSIM) are core/image/image_metrics.h.

#include "core/image/image.h"

#include <algorithm>
#include <cmath>

namespace cornrow::test {

inline float maxValue(const core::Image& image)
{
    float m = 0.0f;
    for (const auto& p : image.pixels())
        m = std::max({m, p.r, p.g, p.b, p.a});
    return m;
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
