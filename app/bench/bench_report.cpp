// The bench's outputs (app/bench/bench_rows.h): tables over the rows of each scene, the files.

#include "app/bench/bench_rows.h"

#include "core/atomic_file.h"
#include "app/options.h"
#include "core/error.h"

#include <nlohmann/json.hpp>

#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>

namespace cornrow::app::bench {

namespace fs = std::filesystem;
using core::InputError;

std::string fixed(double v, int digits)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

std::string scientific(double v, int digits)
{
    std::ostringstream s;
    s << std::scientific << std::setprecision(digits) << v;
    return s.str();
}

std::string psnrText(double psnr) { return std::isinf(psnr) ? "inf" : fixed(psnr, 2); }
// A claimed PSNR: "> X" where it is only a lower bound (the reference cannot resolve more).
std::string psnrText(double psnr, bool backed) { return (backed ? "" : "> ") + psnrText(psnr); }

void writeText(const fs::path& path, const std::string& text)
{
    core::writeAtomically(path, [&](const fs::path& temp) {
        std::ofstream out(temp);
        out << text;
        if (!out.flush())
            throw InputError(path.string() + ": cannot write");
    });
}

// PSNR against frame time, per mode its configurations and their Pareto front, log time axis;
// drawn by gnuplot.

std::string machine()
{
    utsname u{};
    uname(&u);
    return std::string(u.sysname) + " " + u.release + " " + u.machine + ", " +
           std::to_string(std::thread::hardware_concurrency()) + " cores";
}

namespace {

// A configuration across the views of its orbit: mean frame time, worst view's PSNR.
struct Configuration {
    std::string mode, sampling;  // mode: the row's variant (mode and classification)
    double ms = 0, worstPsnr = 0;  // the worst view's claimed PSNR
    bool backed = true;            // every view's PSNR backed by the reference
};

std::vector<Configuration> configurations(const std::vector<Row>& rows, const std::string& scene)
{
    std::map<std::pair<std::string, std::string>, std::vector<const Row*>> groups;
    for (const Row& r : rows)
        if (r.scene == scene)
            groups[{r.variant(), r.sampling}].push_back(&r);
    std::vector<Configuration> list;
    for (const auto& [key, members] : groups) {
        Configuration c{key.first, key.second, 0.0, std::numeric_limits<double>::infinity()};
        for (const Row* r : members) {
            c.ms += r->times.medianMs / static_cast<double>(members.size());
            if (r->claimedPsnr() < c.worstPsnr) {
                c.worstPsnr = r->claimedPsnr();
                c.backed = r->backed();
            }
        }
        list.push_back(c);
    }
    return list;
}

// The configurations no other beats in both time and error, fastest first.
std::vector<Configuration> paretoFront(std::vector<Configuration> list)
{
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.ms < b.ms; });
    std::vector<Configuration> front;
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& c : list)
        if (c.worstPsnr > best) {
            front.push_back(c);
            best = c.worstPsnr;
        }
    return front;
}

}  // namespace

std::string paretoTable(const std::vector<Row>& rows, const std::string& scene)
{
    const auto list = configurations(rows, scene);
    std::ostringstream s;
    s << "| mode | sampling | mean frame ms | worst-view PSNR dB |\n| --- | --- | --- | --- |\n";
    for (const auto& c : paretoFront(list))
        s << "| " << c.mode << " | " << c.sampling << " | " << fixed(c.ms, 1) << " | " << psnrText(c.worstPsnr, c.backed) << " |\n";
    s << "\n| error level | fastest configuration | mean frame ms |\n| --- | --- | --- |\n";
    for (double level : {30.0, 35.0, 40.0, 45.0, 50.0}) {
        const Configuration* fastest = nullptr;
        for (const auto& c : list)
            if (c.worstPsnr >= level && (!fastest || c.ms < fastest->ms))
                fastest = &c;
        s << "| PSNR >= " << level << " dB | "
          << (fastest ? fastest->mode + ", " + fastest->sampling : std::string("none reaches it")) << " | "
          << (fastest ? fixed(fastest->ms, 1) : std::string("-")) << " |\n";
    }
    return s.str();
}

// For each mode, its fastest configuration at each error level (every mode's, not only the front's).
namespace {

// With --brick-sizes: each bricked row after its baseline (frame time against brick size and
// bricks drawn, RMSE against the unbricked image); empty where the scene has none.
std::string brickingTable(const std::vector<Row>& rows, const std::string& scene)
{
    std::ostringstream t;
    for (const Row& r : rows) {
        if (r.scene != scene || (!r.brickBaseline && !r.unbrickedRmse && !r.brickSize))
            continue;
        if (t.tellp() == 0)
            t << "| mode | settings | sampling | azimuth | brick size | bricks drawn | of | median ms | ms per brick drawn | "
                 "RMSE against unbricked |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
        const bool bricked = r.brickSize.has_value();
        t << "| " << r.mode << (r.classification == core::Classification::Preintegrated ? " pre" : "") << " | "
          << (r.settings.empty() ? "-" : r.settings) << " | " << r.sampling << " | " << r.azimuth << " | "
          << (bricked ? std::to_string(*r.brickSize) : "whole") << " | " << (bricked ? std::to_string(r.bricks.drawn) : "1") << " | "
          << (bricked ? std::to_string(r.bricks.total) : "1") << " | " << fixed(r.times.medianMs, 1) << " | "
          << (bricked && r.bricks.drawn > 0 ? fixed(r.times.medianMs / static_cast<double>(r.bricks.drawn), 3) : "-") << " | "
          << (r.unbrickedRmse ? scientific(*r.unbrickedRmse) : r.brickBaseline ? "baseline" : "-") << " |\n";
    }
    return t.str();
}

std::string perModeTable(const std::vector<Row>& rows, const std::string& scene)
{
    const auto list = configurations(rows, scene);
    std::vector<std::string> modes;
    for (const auto& c : list)
        if (std::find(modes.begin(), modes.end(), c.mode) == modes.end())
            modes.push_back(c.mode);
    const double levels[] = {35.0, 40.0, 45.0, 50.0};
    std::ostringstream s;
    s << "| mode |";
    for (double level : levels)
        s << " PSNR >= " << level << " dB |";
    s << "\n| --- |";
    for (std::size_t i = 0; i < std::size(levels); ++i)
        s << " --- |";
    s << "\n";
    for (const auto& mode : modes) {
        s << "| " << mode << " |";
        for (double level : levels) {
            const Configuration* fastest = nullptr;
            for (const auto& c : list)
                if (c.mode == mode && c.worstPsnr >= level && (!fastest || c.ms < fastest->ms))
                    fastest = &c;
            s << " " << (fastest ? fastest->sampling + ": " + fixed(fastest->ms, 1) + " ms" : std::string("none")) << " |";
        }
        s << "\n";
    }
    return s.str();
}

// Runs a plot script (its errors appended to plot/gnuplot.log); a failed plot leaves no image.
bool runGnuplot(const fs::path& script, const fs::path& image, std::string& note)
{
    const std::string command = "gnuplot '" + script.string() + "' 2>>'" + (script.parent_path() / "gnuplot.log").string() + "'";
    if (std::system(command.c_str()) == 0)
        return true;
    std::error_code ignored;
    fs::remove(image, ignored);
    note = "gnuplot failed (see plot/gnuplot.log)";
    return false;
}

// PSNR against frame time, per mode its configurations and their Pareto front, log time axis;
// drawn by gnuplot.
bool plot(const fs::path& dir, const std::vector<Row>& rows, const std::vector<std::string>& scenes, std::string& note)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
        note = "gnuplot is not installed (Debian package gnuplot-nox): no plot";
        return false;
    }
    const fs::path data = dir / "plot";
    fs::create_directories(data);
    std::ostringstream script;
    script << "set terminal pngcairo size 900," << 420 * scenes.size() << " font 'DejaVu Sans,10'\n"
           << "set output '" << (dir / "error_vs_time.png").string() << "'\n"
           << "set logscale x\nset grid\nset key bottom right\n"
           << "set xlabel 'frame time (ms, log scale)'\nset ylabel 'PSNR against the reference (dB)'\n"
           << "set multiplot layout " << scenes.size() << ",1\n";
    for (std::size_t v = 0; v < scenes.size(); ++v) {
        const auto list = configurations(rows, scenes[v]);
        std::map<std::string, std::vector<Configuration>> byMode;
        for (const auto& c : list)
            if (std::isfinite(c.worstPsnr))
                byMode[c.mode].push_back(c);
        script << "set title \"" << scenes[v] << " (mean over views; worst-view PSNR)\" noenhanced\nplot ";
        // Per mode: every configuration as a dot, its Pareto front (steps and render scales
        // together) as the line.
        bool first = true;
        int colour = 1;
        for (auto& [mode, configs] : byMode) {
            const fs::path all = data / (std::to_string(v) + "_" + mode + ".dat");
            const fs::path front = data / (std::to_string(v) + "_" + mode + "_front.dat");
            std::ofstream allOut(all), frontOut(front);
            for (const auto& c : configs)
                allOut << c.ms << " " << c.worstPsnr << "\n";
            for (const auto& c : paretoFront(configs))
                frontOut << c.ms << " " << c.worstPsnr << "\n";
            script << (first ? "" : ", ") << "'" << all.string() << "' using 1:2 with points pt 7 ps 0.6 lc " << colour
                   << " notitle, '" << front.string() << "' using 1:2 with linespoints lw 2 pt 7 lc " << colour << " title '"
                   << mode << "'";
            first = false;
            ++colour;
        }
        script << "\n";
    }
    script << "unset multiplot\n";
    const fs::path scriptPath = data / "error_vs_time.gp";
    std::ofstream(scriptPath) << script.str();
    return runGnuplot(scriptPath, dir / "error_vs_time.png", note);
}

// Frame time against the bricks a frame drew, log-log: a line per mode and brick size through its
// rows (scenes with more or fewer visible bricks: clip boxes, transfer functions, views); drawn by
// gnuplot.
bool plotBricks(const fs::path& dir, const std::vector<Row>& rows, std::string& note)
{
    std::map<std::string, std::map<int, std::vector<const Row*>>> series;  // mode -> brick size -> rows
    for (const Row& r : rows)
        if (r.brickSize && r.bricks.drawn > 0)
            series[r.mode][*r.brickSize].push_back(&r);
    if (series.empty())
        return false;
    const fs::path data = dir / "plot";
    fs::create_directories(data);
    std::ostringstream script;
    script << "set terminal pngcairo size 900,480 font 'DejaVu Sans,10'\n"
           << "set output '" << (dir / "time_vs_bricks.png").string() << "'\n"
           << "set logscale xy\nset grid\nset key outside right top\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.05\n"
           << "set xlabel 'bricks drawn (log scale)'\nset ylabel 'frame time (ms, log scale)'\n"
           << "set title 'Bricked frames: frame time against the bricks drawn' noenhanced\nplot ";
    int colour = 0;
    bool first = true;
    for (auto& [mode, bySize] : series) {
        ++colour;
        int pointType = 5;
        for (auto& [size, members] : bySize) {
            const fs::path file = data / ("bricks_" + mode + "_" + std::to_string(size) + ".dat");
            std::ofstream out(file);
            std::stable_sort(members.begin(), members.end(),
                             [](const Row* a, const Row* b) { return a->bricks.drawn < b->bricks.drawn; });
            for (const Row* r : members)
                out << r->bricks.drawn << " " << r->times.medianMs << "\n";
            script << (first ? "" : ", ") << "'" << file.string() << "' using 1:2 with linespoints pt " << pointType
                   << " ps 0.9 lc " << colour << " title '" << mode << ", bricks of " << size << "'";
            first = false;
            pointType += 2;
        }
    }
    script << "\n";
    const fs::path scriptPath = data / "time_vs_bricks.gp";
    std::ofstream(scriptPath) << script.str();
    return runGnuplot(scriptPath, dir / "time_vs_bricks.png", note);
}

nlohmann::json nullIfInfinite(double v) { return std::isinf(v) || std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

std::string csvField(const std::string& text)
{
    std::string quoted = "\"";
    for (char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

}  // namespace

namespace {

// results.csv and the rows of results.json.
nlohmann::json writeRows(const fs::path& dir, const std::vector<Row>& rows)
{
    std::ostringstream csv;
    csv << "volume,mode,compositing,slices,step,azimuth,frame_ms_median,frame_ms_p90,frame_ms_min,gpu_ms_median,"
           "rmse,psnr,ssim,cornrow,samples_per_pixel,samples_per_second,roofline_fraction,texture_bytes,render_scale,"
           "classification,reference_rmse,psnr_backed,psnr_claimed,scene,settings,image,fixed_ms,brick_size,bricks_drawn,"
           "bricks_total,unbricked_rmse,filter";
    for (int st = 0; st < core::gl::kStageCount; ++st)
        csv << "," << core::gl::toString(static_cast<core::gl::Stage>(st)) << "_ms";
    csv << "\n";
    nlohmann::json jsonRows = nlohmann::json::array();
    for (const Row& r : rows) {
        const std::string gpu = r.times.gpuMedianMs ? std::to_string(*r.times.gpuMedianMs) : "";
        csv << csvField(r.volume) << "," << r.mode << "," << r.compositing << "," << (r.slices ? std::to_string(*r.slices) : "") << ","
            << r.step << "," << r.azimuth << "," << r.times.medianMs << "," << r.times.p90Ms << "," << r.times.minMs << ","
            << gpu << "," << r.error.rmse << "," << (std::isinf(r.error.psnr) ? "inf" : std::to_string(r.error.psnr)) << ","
            << r.error.ssim << "," << r.cornrow << "," << r.samplesPerPixel << "," << r.samplesPerSecond << ","
            << r.rooflineFraction << "," << r.textureBytes << "," << r.renderScale << "," << levers::nameOf(r.classification) << ","
            << r.referenceRmse << "," << (r.backed() ? "true" : "false") << ","
            << (std::isinf(r.claimedPsnr()) ? "inf" : std::to_string(r.claimedPsnr())) << "," << csvField(r.scene) << ","
            << csvField(r.settings) << "," << r.image << "," << r.fixedMs << "," << (r.brickSize ? std::to_string(*r.brickSize) : "")
            << "," << r.bricks.drawn << "," << r.bricks.total << "," << (r.unbrickedRmse ? scientific(*r.unbrickedRmse, 6) : "")
            << "," << r.filter;
        nlohmann::json stages;
        for (int st = 0; st < core::gl::kStageCount; ++st) {
            csv << "," << r.stageMs[st];
            stages[std::string(core::gl::toString(static_cast<core::gl::Stage>(st)))] = r.stageMs[st];
        }
        csv << "\n";
        jsonRows.push_back({{"volume", r.volume},
                            {"scene", r.scene},
                            {"mode", r.mode},
                            {"compositing", r.compositing},
                            {"settings", r.settings},
                            {"slices", r.slices ? nlohmann::json(*r.slices) : nlohmann::json(nullptr)},
                            {"step", r.step},
                            {"azimuth", r.azimuth},
                            {"frame_ms_median", r.times.medianMs},
                            {"frame_ms_p90", r.times.p90Ms},
                            {"frame_ms_min", r.times.minMs},
                            {"fixed_ms", r.fixedMs},
                            {"stage_ms", stages},
                            {"gpu_ms_median", r.times.gpuMedianMs ? nlohmann::json(*r.times.gpuMedianMs) : nlohmann::json(nullptr)},
                            {"rmse", r.error.rmse},
                            {"psnr", nullIfInfinite(r.error.psnr)},
                            {"ssim", r.error.ssim},
                            {"cornrow", r.cornrow},
                            {"samples_per_pixel", r.samplesPerPixel},
                            {"samples_per_second", r.samplesPerSecond},
                            {"roofline_fraction", r.rooflineFraction},
                            {"texture_bytes", r.textureBytes},
                            {"render_scale", r.renderScale},
                            {"classification", levers::nameOf(r.classification)},
                            {"reference_rmse", r.referenceRmse},
                            {"psnr_backed", r.backed()},
                            {"psnr_claimed", nullIfInfinite(r.claimedPsnr())},
                            {"brick_size", r.brickSize ? nlohmann::json(*r.brickSize) : nlohmann::json(nullptr)},
                            {"bricks_drawn", r.bricks.drawn},
                            {"bricks_total", r.bricks.total},
                            {"brick_baseline", r.brickBaseline},
                            {"unbricked_rmse", r.unbrickedRmse ? nlohmann::json(*r.unbrickedRmse) : nlohmann::json(nullptr)},
                            {"filter", r.filter},
                            {"image", r.image.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.image)}});
    }
    writeText(dir / "results.csv", csv.str());
    return jsonRows;
}

// results.json: the run's facts, every lever's values, the references' own errors, the rows.
void writeJson(const fs::path& dir, const nlohmann::json& jsonRows, const std::vector<SceneFacts>& scenes, const RunFacts& run)
{
    nlohmann::json meta{{"machine", run.machine},
                        {"gl_renderer", run.gl.renderer},
                        {"gl_version", run.gl.version},
                        {"frames", run.frames},
                        {"reference_step", run.referenceStep}};
    for (const auto& [flag, values] : run.levers)
        meta["levers"][flag] = values;
    for (const auto& scene : scenes) {
        for (const auto& [azimuth, e] : scene.referenceErrors)
            meta["reference_error"][scene.name].push_back({{"azimuth", azimuth},
                                                           {"rmse", e.rmse},
                                                           {"psnr", nullIfInfinite(e.psnr())},
                                                           {"max_abs", e.maxAbs},
                                                           {"compared_step", e.comparedStep}});
        meta["roofline_samples_per_second"][scene.name] = scene.ray.samplesPerSecond;
        meta["slicing_roofline_samples_per_second"][scene.name] = scene.slicing.samplesPerSecond;
    }
    writeText(dir / "results.json", nlohmann::json{{"meta", meta}, {"rows", jsonRows}}.dump(2) + "\n");

}

// One scene's section of REPORT.md.
void sceneReport(std::ostringstream& report, const SceneFacts& scene, const std::vector<Row>& rows, bool bricksPlotted,
                 const std::string& bricksNote)
{
    report << "## " << scene.name << "\n\nRooflines: ray loop, " << scene.ray.fetchesPerPixel << " trilinear fetches per pixel in "
           << fixed(scene.ray.times.medianMs, 2) << " ms = " << fixed(scene.ray.samplesPerSecond / 1e6, 1)
           << " M samples/s; blended slices, " << scene.slicing.fetchesPerPixel << " full-screen slices of one trilinear fetch in "
           << fixed(scene.slicing.times.medianMs, 2) << " ms = " << fixed(scene.slicing.samplesPerSecond / 1e6, 1)
           << " M samples/s. \"Of roofline\" is against the ray loop's for ray and the blended slices' for the slicers.\n\n"
           << "### The reference's own error\n\n| azimuth | RMSE | PSNR dB | max abs | against step |\n| --- | --- | --- | --- | --- |\n";
    for (const auto& [azimuth, e] : scene.referenceErrors)
        report << "| " << azimuth << " | " << e.rmse << " | " << psnrText(e.psnr()) << " | " << fixed(e.maxAbs, 5) << " | "
               << fixed(e.comparedStep, 4) << " |\n";
    if (const std::string bricking = brickingTable(rows, scene.name); !bricking.empty()) {
        report << "\n### Bricking\n\nEach bricked row after the unbricked frame of the same settings (\"whole\": "
                  "one texture; a baseline beyond the texture limit or the budget is itself bricked, at the size "
                  "shown). Bricks drawn: those the classifier leaves visible within the clip box. The RMSE is the "
                  "bricked image's against the baseline's, over RGBA.";
        if (const auto early = std::find_if(rows.begin(), rows.end(),
                                            [&](const Row& r) { return r.scene == scene.name && r.unbrickedRmse && r.earlyExit < 1.0; });
            early != rows.end())
            report << " Early termination was on (`--early-exit " << early->earlyExit
                   << "`): both sides stop a pixel once its opacity reaches that, but at different samples (an unbricked "
                      "ray at once, a bricked one within each brick and across bricks at up to 32 checks a frame; an "
                      "unbricked slicer every 16 planes, a bricked one at up to 32 checks a frame too), so a pixel may "
                      "differ by up to "
                   << fixed(1.0 - early->earlyExit, 3) << "; `--early-exit 1` compares every sample.";
        report << "\n\n" << bricking;
        if (bricksPlotted)
            report << "\n![Frame time against bricks drawn](time_vs_bricks.png)\n";
        else if (!bricksNote.empty())
            report << "\n(" << bricksNote << ")\n";
    }
    report << "\n### Pareto front\n\n" << paretoTable(rows, scene.name)
           << "\n### Fastest configuration of each mode\n\n" << perModeTable(rows, scene.name)
           << "\n### All rows\n\n| mode | classification | settings | slices | step | scale | azimuth | median ms | p90 ms | fixed ms | "
              "PSNR dB | SSIM | cornrow | samples/px | M samples/s | of roofline |\n| --- | --- | --- | --- | --- | --- | --- | --- | "
              "--- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const Row& r : rows)
        if (r.scene == scene.name)
            report << "| " << r.mode << " | " << levers::nameOf(r.classification) << " | " << (r.settings.empty() ? "-" : r.settings)
                   << " | " << (r.slices ? std::to_string(*r.slices) : "-") << " | " << fixed(r.step, 3) << " | "
                   << fixed(r.renderScale, 3) << " | " << r.azimuth << " | " << fixed(r.times.medianMs, 1) << " | "
                   << fixed(r.times.p90Ms, 1) << " | " << fixed(r.fixedMs, 1) << " | " << psnrText(r.claimedPsnr(), r.backed()) << " | " << fixed(r.error.ssim, 4)
                   << " | " << fixed(r.cornrow, 5) << " | " << fixed(r.samplesPerPixel, 1) << " | "
                   << fixed(r.samplesPerSecond / 1e6, 1) << " | " << fixed(100.0 * r.rooflineFraction, 0) << "% |\n";
    report << "\n";
}

}  // namespace

void writeResults(const fs::path& dir, const std::vector<Row>& rows, const std::vector<SceneFacts>& scenes,
                  const RunFacts& run, double elapsedSeconds)
{
    writeJson(dir, writeRows(dir, rows), scenes, run);
    std::vector<std::string> names;
    for (const auto& scene : scenes)
        names.push_back(scene.name);
    std::string plotNote;
    std::error_code noLog;
    fs::remove(dir / "plot" / "gnuplot.log", noLog);  // this run's errors only
    const bool plotted = plot(dir, rows, names, plotNote);
    std::string bricksNote;
    const bool bricksPlotted = plotBricks(dir, rows, bricksNote);

    std::string levers;
    for (const auto& [flag, values] : run.levers) {
        std::string list;
        for (const auto& v : values)
            list += (list.empty() ? "" : values.size() > 1 && v.find(',') != std::string::npos ? "; " : ",") + v;
        levers += (levers.empty() ? "" : ", ") + flag + " " + list;
    }
    std::ostringstream report;
    report << "# cornrow bench\n\n"
           << "Machine: " << run.machine << ". OpenGL: " << run.gl.renderer << " (" << run.gl.version << ", " << run.backend
           << "). " << run.frames << " timed frame" << (run.frames == 1 ? "" : "s")
           << " after one warm-up (wall time around glFinish; GPU timer "
           << (run.gl.timerQueriesTrusted ? "recorded" : "not trustworthy on this driver: null") << "). Levers: " << levers
           << ". Error against the CPU reference at step " << fixed(run.referenceStep, 4)
           << " voxel (sub-intervals integrated exactly; its own error, the difference against a render at twice its "
              "step, is listed per view). A PSNR is backed when the reference's own RMSE is at most a third of the "
              "measured one; otherwise the report claims only the lower bound PSNR(measured + reference RMSE), "
              "written \"> X\", and uses that bound in every table.\n\n";
    if (plotted)
        report << "![PSNR against frame time](error_vs_time.png)\n\n";
    else
        report << "(" << plotNote << ")\n\n";
    for (const auto& scene : scenes)
        sceneReport(report, scene, rows, bricksPlotted, bricksNote);
    writeText(dir / "REPORT.md", report.str());

    for (const auto& scene : scenes)
        std::cout << "Pareto front for " << scene.name << " (" << run.gl.renderer << ")\n\n" << paretoTable(rows, scene.name) << "\n";
    std::cout << "wrote " << (dir / "REPORT.md").string() << ", results.csv, results.json"
              << (plotted ? ", error_vs_time.png" : "") << (bricksPlotted ? ", time_vs_bricks.png" : "") << " in " << fixed(elapsedSeconds, 1) << " s\n";
}

}  // namespace cornrow::app::bench
