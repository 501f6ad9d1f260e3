#pragma once
// Frame timing, DESIGN.md: wall time (steady_clock) around glFinish, median and p90 of N frames
// after one warm-up frame; GL_TIME_ELAPSED only where the driver's queries are truthful
// (GlInfo::timerQueriesTrusted), otherwise absent.

#include "core/brick_order.h"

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

// Whether a bricked frame drawn in parts has spent its span's time since `started`. With a
// budget the GL's queued work is finished first: the time is that of the bricks drawn, not of
// their draws queued. Without one, never (and no wait).
bool spanSpent(const BrickSpan& span, std::chrono::steady_clock::time_point started);

}  // namespace cornrow::core::gl
