#pragma once
// StageClock: where one frame's time goes, for the bench's fixed-cost column. Each lap waits for
// the GL (glFinish) and books the wall time since the last lap to a stage, so a profiled frame is
// a little slower than a timed one and is never the frame whose time is reported. The fixed part
// of a frame is what does not sample the volume: the CPU's set-up, clears, the ray caster's proxy
// passes, the upsampling of a reduced render. Saturation (the slicers' early-termination passes)
// is the price of fewer samples, so it is not counted as fixed.

#include <array>
#include <chrono>
#include <string_view>

namespace cornrow::core::gl {

enum class Stage { Setup, Clear, Proxy, Sampling, Saturation, Upsample };
inline constexpr int kStageCount = 6;
std::string_view toString(Stage stage);

class StageClock {
public:
    void start();         // waits for the GL and starts the frame's first stage
    void lap(Stage done);  // waits for the GL and books the time since the last lap to `done`
    double ms(Stage stage) const { return ms_[static_cast<int>(stage)]; }
    double totalMs() const;
    double fixedMs() const { return ms(Stage::Setup) + ms(Stage::Clear) + ms(Stage::Proxy) + ms(Stage::Upsample); }

private:
    std::chrono::steady_clock::time_point last_;
    std::array<double, kStageCount> ms_{};
};

// Laps `clock` when there is one: the renderers' way of marking their stages.
inline void lap(StageClock* clock, Stage done)
{
    if (clock)
        clock->lap(done);
}

}  // namespace cornrow::core::gl
