#pragma once
// Intensity windowing, docs/cli.md: value -> t = clamp((value - (C - W/2)) / W, 0, 1). Width 0 is a
// step at C (t = 1 at and above C), never a division by zero. The GLSL twin is
// shaders/common_window.glsl; the two must agree (tested).

#include <cmath>

namespace cornrow::core {

struct IntensityWindow {
    double centre = 0.5;
    double width = 1.0;
    bool operator==(const IntensityWindow&) const = default;

    double lower() const { return centre - 0.5 * width; }
    double upper() const { return centre + 0.5 * width; }

    double apply(double value) const
    {
        if (std::isnan(value))
            return 0.0;
        if (!(width > 0.0))
            return value >= centre ? 1.0 : 0.0;
        const double t = (value - lower()) / width;
        return t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    }

    static IntensityWindow fromRange(double lo, double hi)
    {
        return {0.5 * (lo + hi), hi - lo};
    }
};

}  // namespace cornrow::core
