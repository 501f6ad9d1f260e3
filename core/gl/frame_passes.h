#pragma once
// What the slicers and the ray caster share as renderers of a frame drawn in passes, front to
// back, into one target: a volume in one texture is a frame of one brick (the slicers split its
// planes into batches), a bricked volume a pass a visible brick. The loop is written once here:
// early termination's saturation checks between passes, the passes one call draws (a bricked
// frame may be drawn in parts, core::BrickSpan), and the stages booked to the bench's clock.

#include "core/bricks/brick_order.h"
#include "core/gl/stage_clock.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace cornrow::core::gl {

struct PassLoop {
    std::size_t count = 0;  // the frame's passes
    BrickSpan span;         // which of them this call draws
    // Whether a saturation check precedes pass i (i > 0), and the check.
    std::function<bool(std::size_t)> checkBefore;
    std::function<void(std::size_t)> check;
    std::function<void(std::size_t)> draw;
};

// Bricked frames check before every n-th pass, n such that a frame takes at most about this many
// checks: a check is a pass and a wait (SaturationStencil::mark), so one before each of many
// small bricks costs more than their samples saved.
inline constexpr std::size_t kChecksPerFrame = 32;
inline std::size_t checkInterval(std::size_t passes) { return std::max<std::size_t>(1, (passes + kChecksPerFrame - 1) / kChecksPerFrame); }
// The smallest rectangle (x, y, width, height) holding both.
glm::ivec4 rectangleUnion(const glm::ivec4& a, const glm::ivec4& b);

// Draws the span's passes (at least one where any is left) and returns the index after the last
// one drawn: the frame is done when it is `count`.
std::size_t drawPasses(const PassLoop& loop, StageClock* clock);

// The interface the Renderer facade drives both kinds of renderer through.
class PassRenderer {
public:
    virtual ~PassRenderer() = default;
    // Counts the samples of the following draws (a stall each to read back: outside timed frames).
    void setCountSamples(bool count) { countSamples_ = count; }
    // Books the following draws' stages to `clock` (null: none), for the bench's profiled frames.
    void setStageClock(StageClock* clock) { clock_ = clock; }
    // The bricks of the last draw (all 0 where the volume was in one texture).
    BrickCount lastBricks() const { return bricks_; }
    // All samples of the last counted draw.
    virtual double lastSampleCount() const = 0;

protected:
    bool countSamples_ = false;
    StageClock* clock_ = nullptr;
    BrickCount bricks_;
};

}  // namespace cornrow::core::gl
