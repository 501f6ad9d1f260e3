#pragma once
// What the slicers and the ray caster share as renderers of a frame drawn in passes, front to
// back, into one target: a volume in one texture is a frame of one brick (the slicers split its
// planes into batches), a bricked volume a pass a visible brick. The loop is written once here:
// early termination's saturation checks between passes, the passes one call draws (a bricked
// frame may be drawn in parts, core::BrickSpan), and the stages booked to the bench's clock.

#include "core/bricks/brick_order.h"
#include "core/gl/program_cache.h"
#include "core/gl/scene_textures.h"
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
    // Early termination: a saturation check before every `checkEvery`-th pass (never the first),
    // over the screen rectangles of the passes up to the next check.
    bool checks = false;
    std::size_t checkEvery = 1;
    std::function<glm::ivec4(std::size_t)> rectangle;
    std::function<void(std::size_t, const glm::ivec4&)> check;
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
    // Both draw with the volume's compiled programs and uploaded textures (renderer/renderer.h).
    PassRenderer(ProgramCache& programs, SceneTextures& textures) : programs_(programs), textures_(textures) {}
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
    // Draws the loop's passes (drawPasses); a bricked frame notes where the next call goes on.
    void runPasses(const PassLoop& loop, bool bricked)
    {
        const std::size_t next = drawPasses(loop, clock_);
        if (bricked)
            bricks_.next = next;
    }

    ProgramCache& programs_;
    SceneTextures& textures_;
    bool countSamples_ = false;
    StageClock* clock_ = nullptr;
    BrickCount bricks_;
};

}  // namespace cornrow::core::gl
