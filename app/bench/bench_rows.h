#pragma once
// The rows of `cornrow bench` and what is written from them: results.csv, results.json,
// REPORT.md (the reference's own error, the Pareto front, the fastest configuration of each mode,
// every row) and error_vs_time.png (gnuplot).

#include "core/bricks/brick_order.h"
#include "core/gl/frame_timer.h"
#include "core/gl/gl_info.h"
#include "app/bench/sampling_roofline.h"
#include "core/gl/stage_clock.h"
#include "core/image/image_metrics.h"
#include "core/scene/scene.h"
#include "reference/reference_renderer.h"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cornrow::app::bench {

struct Row {
    std::string volume;  // the volume's name
    std::string scene;   // the volume and the picture levers that vary between scenes: what a table compares within
    std::string mode;
    std::string compositing = "dvr";
    core::Classification classification = core::Classification::Post;
    std::string settings;  // the other levers that vary between rows, as flags
    std::string sampling;  // as asked: "step 0.5" or "64 slices" (the plane count varies by view)
    std::optional<int> slices;
    double step = 0;  // voxels: plane spacing or ray step
    double renderScale = 1;  // the fraction of the image's resolution drawn (auto: resolved per view)
    double azimuth = 0;
    core::gl::FrameTimes times;
    // Medians over profiled frames (core/gl/stage_clock.h) of each stage; the fixed part of a
    // frame is all but sampling: set-up, clears, proxy passes, upsampling.
    std::array<double, core::gl::kStageCount> stageMs{};
    double fixedMs = 0;
    core::ImageComparison error;
    // The reference's own error (RMSE) in this view. A measured RMSE m is within r of the true
    // one, so it is backed when r <= m / 3 (the true PSNR then within -2.5..+3.5 dB of it);
    // otherwise the row claims only what is sure, PSNR(m + r), as a lower bound.
    double referenceRmse = 0;
    bool backed() const { return referenceRmse <= error.rmse / 3.0; }
    double claimedPsnr() const { return backed() ? error.psnr : core::psnr(error.rmse + referenceRmse); }
    // Mode, classification and the varying levers: what the tables and the plot tell apart.
    std::string variant() const
    {
        return mode + (classification == core::Classification::Preintegrated ? " pre" : "") +
               (settings.empty() ? "" : " " + settings);
    }
    double cornrow = 0;
    double samplesPerPixel = 0;
    double samplesPerSecond = 0;
    double rooflineFraction = 0;  // of the roofline of the mode's kind (ray loop, or blended slices)
    std::size_t textureBytes = 0;
    // With --brick-sizes each combination renders unbricked first (the baseline), then at each
    // size: the bricking the frame got (none: one texture), the bricks it drew of all, and the
    // RMSE of a bricked row's image against the baseline's.
    std::optional<int> brickSize;
    core::BrickCount bricks;
    bool brickBaseline = false;
    std::optional<double> unbrickedRmse;
    double earlyExit = 1.0;  // below 1 the two sides stop a pixel at different samples
    std::string filter;      // the scalar's interpolation the frame used: exact or hardware (--filter auto chooses)
    std::string image;  // with --images: the file of its image, relative to the bench folder
};

// One scene of the report: its rooflines and its reference's own error per view.
struct SceneFacts {
    std::string name;
    Roofline ray, slicing;
    std::vector<std::pair<double, reference::ReferenceError>> referenceErrors;  // per azimuth
};

// What the whole run shares: the machine, the GL, and every lever's value or values.
struct RunFacts {
    std::string machine;
    core::gl::GlInfo gl;
    std::string backend;
    int frames = 1;
    double referenceStep = 0;
    std::vector<std::pair<std::string, std::vector<std::string>>> levers;  // flag -> its values
};

std::string fixed(double v, int digits);
std::string scientific(double v, int digits = 2);
std::string psnrText(double psnr);
std::string psnrText(double psnr, bool backed);  // "> X" where only a lower bound
std::string machine();
void writeText(const std::filesystem::path& path, const std::string& text);

std::string paretoTable(const std::vector<Row>& rows, const std::string& scene);

// results.csv, results.json, REPORT.md and the plot; returns the plot's note where it is missing.
void writeResults(const std::filesystem::path& dir, const std::vector<Row>& rows, const std::vector<SceneFacts>& scenes,
                  const RunFacts& run, double elapsedSeconds);

}  // namespace cornrow::app::bench
