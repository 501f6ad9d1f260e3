#include "core/gl/stage_clock.h"

#include "core/gl/objects.h"

#include <numeric>

namespace cornrow::core::gl {

std::string_view toString(Stage stage)
{
    switch (stage) {
    case Stage::Setup: return "setup";
    case Stage::Clear: return "clear";
    case Stage::Proxy: return "proxy";
    case Stage::Sampling: return "sampling";
    case Stage::Saturation: return "saturation";
    case Stage::Upsample: return "upsample";
    }
    return "?";
}

void StageClock::start()
{
    glFinish();
    ms_.fill(0.0);
    last_ = std::chrono::steady_clock::now();
}

void StageClock::lap(Stage done)
{
    glFinish();
    const auto now = std::chrono::steady_clock::now();
    ms_[static_cast<int>(done)] += std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
}

double StageClock::totalMs() const
{
    return std::accumulate(ms_.begin(), ms_.end(), 0.0);
}

}  // namespace cornrow::core::gl
