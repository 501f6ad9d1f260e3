// The split view's difference (app/viewer/split_view.h).

#include "app/viewer/split_view.h"

#include "core/image/image_metrics.h"

#include <algorithm>

namespace cornrow::app::viewer {

glm::vec3 heatColour(float e)
{
    e = std::clamp(e, 0.0f, 1.0f);
    return {std::min(3.0f * e, 1.0f), std::clamp(3.0f * e - 1.0f, 0.0f, 1.0f), std::clamp(3.0f * e - 2.0f, 0.0f, 1.0f)};
}

core::Image differenceHeatMap(const core::Image& a, const core::Image& b)
{
    core::Image out(a.width(), a.height());
    for (std::size_t i = 0; i < out.pixels().size() && i < b.pixels().size(); ++i) {
        const glm::vec4 d = glm::abs(a.pixels()[i] - b.pixels()[i]);
        out.pixels()[i] = glm::vec4(heatColour(kDifferenceGain * (0.2126f * d.r + 0.7152f * d.g + 0.0722f * d.b)), 1.0f);
    }
    return out;
}

double framePsnr(const core::Image& a, const core::Image& b) { return core::psnr(core::rmse(a, b)); }

}  // namespace cornrow::app::viewer
