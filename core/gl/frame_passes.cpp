#include "core/gl/frame_passes.h"

#include "core/gl/frame_timer.h"

#include <algorithm>

namespace cornrow::core::gl {

glm::ivec4 rectangleUnion(const glm::ivec4& a, const glm::ivec4& b)
{
    const glm::ivec2 lo = glm::min(glm::ivec2(a.x, a.y), glm::ivec2(b.x, b.y));
    const glm::ivec2 hi = glm::max(glm::ivec2(a.x + a.z, a.y + a.w), glm::ivec2(b.x + b.z, b.y + b.w));
    return {lo, hi - lo};
}

std::size_t drawPasses(const PassLoop& loop, StageClock* clock)
{
    SpanClock spanClock(loop.span);
    for (std::size_t i = std::min(loop.span.first, loop.count); i < loop.count; ++i) {
        if (i > 0 && loop.checks && i % loop.checkEvery == 0) {
            glm::ivec4 checked = loop.rectangle(i);
            for (std::size_t j = i + 1; j < std::min(i + loop.checkEvery, loop.count); ++j)
                checked = rectangleUnion(checked, loop.rectangle(j));
            lap(clock, Stage::Sampling);
            loop.check(i, checked);
            lap(clock, Stage::Saturation);
        }
        loop.draw(i);
        if (spanClock.spent())
            return i + 1;
    }
    return loop.count;
}

}  // namespace cornrow::core::gl
