#include "core/gl/frame_timer.h"

#include "core/gl/objects.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace cornrow::core::gl {

double percentile(std::vector<double> values, double p)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const double position = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(position);
    const auto hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (position - static_cast<double>(lo));
}

FrameTimes timeFrames(int frames, bool useGpuTimer, const std::function<void()>& drawFrame, WarmUp warmUp)
{
    frames = std::max(frames, 1);
    if (warmUp == WarmUp::Once) {
        drawFrame();
        glFinish();
    }
    FrameTimes times;
    std::vector<double> gpuMs;
    GLuint query = 0;
    if (useGpuTimer)
        glGenQueries(1, &query);
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        if (query)
            glBeginQuery(GL_TIME_ELAPSED, query);
        drawFrame();
        if (query)
            glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        const auto end = std::chrono::steady_clock::now();
        times.wallMs.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        if (query) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
            gpuMs.push_back(static_cast<double>(ns) * 1e-6);
        }
    }
    if (query)
        glDeleteQueries(1, &query);
    times.medianMs = percentile(times.wallMs, 0.5);
    times.p90Ms = percentile(times.wallMs, 0.9);
    times.minMs = *std::min_element(times.wallMs.begin(), times.wallMs.end());
    times.maxMs = *std::max_element(times.wallMs.begin(), times.wallMs.end());
    if (!gpuMs.empty())
        times.gpuMedianMs = percentile(gpuMs, 0.5);
    return times;
}

SpanClock::SpanClock(const BrickSpan& span) : budgetMs_(span.budgetMs) {}

SpanClock::~SpanClock()
{
    if (previous_)
        glDeleteSync(previous_);
}

bool SpanClock::spent()
{
    if (!std::isfinite(budgetMs_))
        return false;
    if (previous_) {
        constexpr GLuint64 kSecond = 1'000'000'000;
        while (glClientWaitSync(previous_, GL_SYNC_FLUSH_COMMANDS_BIT, kSecond) == GL_TIMEOUT_EXPIRED) {
        }
        glDeleteSync(previous_);
    }
    previous_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count() >= budgetMs_;
}

}  // namespace cornrow::core::gl
