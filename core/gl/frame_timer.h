#pragma once
// Frame timing (docs/design.md): wall time (steady_clock) around glFinish, median and p90 of N frames
// after one warm-up frame; GL_TIME_ELAPSED only where the driver's queries are truthful
// (GlInfo::timerQueriesTrusted), otherwise absent.

#include "core/bricks/brick_order.h"
#include "core/gl/objects.h"

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

namespace cornrow::core::gl {

struct FrameTimes {
    std::vector<double> wallMs;  // one per timed frame
    double medianMs = 0, p90Ms = 0, minMs = 0, maxMs = 0;
    std::optional<double> gpuMedianMs;
};

// Percentile by linear interpolation between order statistics (p in [0,1]).
double percentile(std::vector<double> values, double p);

// The untimed first frame that compiles shaders and uploads textures; the CPU reference, which
// has neither, and the viewer, which times the frames it shows, go without.
enum class WarmUp { Once, None };

// Runs drawFrame once untimed (unless WarmUp::None), then `frames` times timed.
FrameTimes timeFrames(int frames, bool useGpuTimer, const std::function<void()>& drawFrame,
                      WarmUp warmUp = WarmUp::Once);

// The clock of a bricked frame drawn in parts (BrickSpan): asked after each brick whether the
// span's time is spent. With a budget it first waits for the GL to finish the brick before
// (a fence), so the time counts the bricks drawn, not their draws queued, less at most the last
// one's, while the GL's work on a brick still overlaps the next one's upload. Without a budget,
// never spent, and no wait.
class SpanClock {
public:
    explicit SpanClock(const BrickSpan& span);
    ~SpanClock();
    SpanClock(const SpanClock&) = delete;
    SpanClock& operator=(const SpanClock&) = delete;

    bool spent();

private:
    double budgetMs_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    GLsync previous_ = nullptr;
};

}  // namespace cornrow::core::gl
