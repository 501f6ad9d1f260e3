// `cornrow bench`: frame time and error against the reference for every volume, mode, slice count
// or step and view of an orbit, as CSV, JSON, a Markdown report with the Pareto front, and a plot
// of PSNR against frame time (gnuplot). References are rendered once per view and cached on disk
// under DIR/cache by a hash of the scene. Progress goes to stderr; the Pareto table to stdout.

#include "app/commands.h"
#include "app/number_text.h"
#include "app/render_options.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/gl/frame_timer.h"
#include "core/gl/headless_context.h"
#include "core/gl/reduced_resolution.h"
#include "core/gl/sampling_roofline.h"
#include "core/image_io.h"
#include "core/image_metrics.h"
#include "core/render_scale.h"
#include "core/volume_statistics.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "raycaster/ray_caster.h"
#include "raycaster/reference_renderer.h"
#include "slicer/slice_renderer.h"

#include <nlohmann/json.hpp>

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

namespace cornrow::app {

namespace {

using core::InputError;
namespace fs = std::filesystem;

enum class BenchMode { Axis2D, Axis3D, View, Ray };

std::string toString(BenchMode m)
{
    const char* names[] = {"axis2d", "axis3d", "view", "ray"};
    return names[static_cast<int>(m)];
}

struct BenchOptions {
    std::vector<std::string> volumes;
    std::vector<BenchMode> modes;
    std::vector<int> slices;
    std::vector<double> steps{2.0, 1.0, 0.5};
    std::vector<double> azimuths{0.0, 22.5, 45.0};
    int frames = 5;
    glm::ivec2 size{256, 256};
    std::string out;
    std::string transferFunction = "mid-band";
    bool lighting = true;
    double elevation = 20.0;
    core::Projection projection = core::Projection::Perspective;
    double referenceStep = 1.0 / 16;
    std::optional<core::IntensityWindow> window;  // data units; default: the data's range
    double earlyExit = core::kDefaultEarlyExit;
    std::vector<core::RenderScale> renderScales{core::RenderScale{}};
    std::vector<core::Classification> classifications{core::Classification::Post};
};

std::vector<std::string> splitList(const std::string& flag, const std::string& text)
{
    std::vector<std::string> items;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');)
        if (!item.empty())
            items.push_back(item);
    if (items.empty())
        throw InputError(flag + ": expected a comma-separated list, got '" + text + "'");
    return items;
}

BenchOptions parseBench(const std::vector<std::string>& args)
{
    BenchOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string flag = args[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= args.size())
                throw InputError(flag + ": needs a value");
            return args[++i];
        };
        if (flag == "--volume") {
            o.volumes.push_back(value());
        } else if (flag == "--modes") {
            for (const auto& m : splitList(flag, value())) {
                if (m == "axis2d") o.modes.push_back(BenchMode::Axis2D);
                else if (m == "axis3d") o.modes.push_back(BenchMode::Axis3D);
                else if (m == "view") o.modes.push_back(BenchMode::View);
                else if (m == "ray") o.modes.push_back(BenchMode::Ray);
                else throw InputError("--modes: unknown mode '" + m + "' (axis2d, axis3d, view, ray)");
            }
        } else if (flag == "--slices") {
            o.slices.clear();
            for (const auto& n : splitList(flag, value())) {
                const double v = parseNumberOrFraction(flag, n);
                if (v < 1 || v > 65536 || v != std::floor(v))
                    throw InputError("--slices: expected positive integers, got '" + n + "'");
                o.slices.push_back(static_cast<int>(v));
            }
        } else if (flag == "--steps") {
            o.steps.clear();
            for (const auto& s : splitList(flag, value())) {
                const double v = parseNumberOrFraction(flag, s);
                if (!(v >= 1.0 / 64 && v <= 16))
                    throw InputError("--steps: expected steps between 1/64 and 16 voxels, got '" + s + "'");
                o.steps.push_back(v);
            }
        } else if (flag == "--azimuths") {
            o.azimuths.clear();
            for (const auto& a : splitList(flag, value()))
                o.azimuths.push_back(parseNumberOrFraction(flag, a));
        } else if (flag == "--frames") {
            const double v = parseNumberOrFraction(flag, value());
            if (v < 1 || v > 1000 || v != std::floor(v))
                throw InputError("--frames: expected an integer in 1..1000");
            o.frames = static_cast<int>(v);
        } else if (flag == "--size") {
            const std::string v = value();
            int w = 0, h = 0;
            char x = 0;
            std::istringstream s(v);
            if (!(s >> w >> x >> h) || x != 'x' || w < 1 || h < 1 || w > 8192 || h > 8192 || !s.eof())
                throw InputError("--size: expected WxH, got '" + v + "'");
            o.size = {w, h};
        } else if (flag == "--out") {
            o.out = value();
        } else if (flag == "--tf") {
            o.transferFunction = value();
            core::TransferFunction::fromSpec(o.transferFunction);
        } else if (flag == "--lighting") {
            const std::string v = value();
            if (v != "on" && v != "off")
                throw InputError("--lighting: expected on or off, got '" + v + "'");
            o.lighting = v == "on";
        } else if (flag == "--elevation") {
            o.elevation = parseNumberOrFraction(flag, value());
        } else if (flag == "--projection") {
            const std::string v = value();
            if (v != "perspective" && v != "ortho")
                throw InputError("--projection: expected perspective or ortho, got '" + v + "'");
            o.projection = v == "ortho" ? core::Projection::Ortho : core::Projection::Perspective;
        } else if (flag == "--window") {
            const std::string v = value();
            const auto comma = v.find(',');
            if (comma == std::string::npos)
                throw InputError("--window: expected C,W (centre and width in data units), got '" + v + "'");
            const double width = parseNumberOrFraction(flag, v.substr(comma + 1));
            if (width < 0.0)
                throw InputError("--window: expected a width of 0 or more, got '" + v + "'");
            o.window = core::IntensityWindow{parseNumberOrFraction(flag, v.substr(0, comma)), width};
        } else if (flag == "--early-exit") {
            o.earlyExit = parseNumberOrFraction(flag, value());
            if (!(o.earlyExit > 0.0 && o.earlyExit <= 1.0))
                throw InputError("--early-exit: expected an opacity in (0, 1]");
        } else if (flag == "--render-scales") {
            o.renderScales.clear();
            for (const auto& item : splitList(flag, value()))
                o.renderScales.push_back(parseRenderScale(flag, item));
        } else if (flag == "--classifications") {
            o.classifications.clear();
            for (const auto& c : splitList(flag, value())) {
                if (c == "post") o.classifications.push_back(core::Classification::Post);
                else if (c == "preintegrated") o.classifications.push_back(core::Classification::Preintegrated);
                else throw InputError("--classifications: unknown classification '" + c + "' (post, preintegrated)");
            }
        } else if (flag == "--reference-step") {
            o.referenceStep = parseNumberOrFraction(flag, value());
            if (!(o.referenceStep >= 1.0 / 256 && o.referenceStep <= 1.0))
                throw InputError("--reference-step: expected a step between 1/256 and 1 voxel");
        } else {
            throw InputError(flag + ": unknown flag for bench (see cornrow help)");
        }
    }
    if (o.volumes.empty())
        o.volumes.push_back(datasets::kDefaultVolumeSpec);
    if (o.modes.empty())
        o.modes = {BenchMode::Axis2D, BenchMode::Axis3D, BenchMode::View, BenchMode::Ray};
    if (o.out.empty())
        throw InputError("--out DIR: bench needs an output folder");
    return o;
}

struct Row {
    std::string volume;
    std::string mode;
    core::Classification classification = core::Classification::Post;
    std::string sampling;  // as asked: "step 0.5" or "64 slices" (the plane count varies by view)
    std::optional<int> slices;
    double step = 0;  // voxels: plane spacing or ray step
    double renderScale = 1;  // the fraction of the image's resolution drawn (auto: resolved per view)
    double azimuth = 0;
    core::gl::FrameTimes times;
    core::ImageComparison error;
    // The reference's own error (RMSE) in this view. A measured RMSE m is within r of the true
    // one, so it is backed when r <= m / 3 (the true PSNR then within -2.5..+3.5 dB of it);
    // otherwise the row claims only what is sure, PSNR(m + r), as a lower bound.
    double referenceRmse = 0;
    bool backed() const { return referenceRmse <= error.rmse / 3.0; }
    double claimedPsnr() const { return backed() ? error.psnr : core::psnr(error.rmse + referenceRmse); }
    // Mode and classification: what the tables and the plot tell apart.
    std::string variant() const
    {
        return mode + (classification == core::Classification::Preintegrated ? " pre" : "");
    }
    double cornrow = 0;
    double samplesPerPixel = 0;
    double samplesPerSecond = 0;
    double rooflineFraction = 0;  // of the roofline of the mode's kind (ray loop, or blended slices)
    std::size_t textureBytes = 0;
};


std::string hexHash(const std::string& key)
{
    // FNV-1a, 64 bits: stable across runs and builds (std::hash is not).
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : key) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

std::string fixed(double v, int digits)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

std::string psnrText(double psnr) { return std::isinf(psnr) ? "inf" : fixed(psnr, 2); }
// A claimed PSNR: "> X" where it is only a lower bound (the reference cannot resolve more).
std::string psnrText(double psnr, bool backed) { return (backed ? "" : "> ") + psnrText(psnr); }

struct Progress {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    int total = 0, done = 0;
    double elapsed() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    void report(const std::string& what)
    {
        ++done;
        const double e = elapsed();
        const double remaining = done ? e / done * (total - done) : 0.0;
        std::cerr << "bench: [" << done << "/" << total << "] " << what << "  elapsed " << fixed(e, 1)
                  << " s, about " << fixed(remaining, 0) << " s left\n";
    }
};

// A configuration across the views of its orbit: mean frame time, worst view's PSNR.
struct Configuration {
    std::string mode, sampling;  // mode: the row's variant (mode and classification)
    double ms = 0, worstPsnr = 0;  // the worst view's claimed PSNR
    bool backed = true;            // every view's PSNR backed by the reference
};

std::vector<Configuration> configurations(const std::vector<Row>& rows, const std::string& volume)
{
    std::map<std::pair<std::string, std::string>, std::vector<const Row*>> groups;
    for (const Row& r : rows)
        if (r.volume == volume)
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

std::string paretoTable(const std::vector<Row>& rows, const std::string& volume)
{
    const auto list = configurations(rows, volume);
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

// For each mode, its fastest configuration at each error level (issue 8 asks for every mode's).
std::string perModeTable(const std::vector<Row>& rows, const std::string& volume)
{
    const auto list = configurations(rows, volume);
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
bool plot(const fs::path& dir, const std::vector<Row>& rows, const std::vector<std::string>& volumes, std::string& note)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
        note = "gnuplot is not installed (Debian package gnuplot-nox): no plot";
        return false;
    }
    const fs::path data = dir / "plot";
    fs::create_directories(data);
    std::ostringstream script;
    script << "set terminal pngcairo size 900," << 420 * volumes.size() << " font 'DejaVu Sans,10'\n"
           << "set output '" << (dir / "error_vs_time.png").string() << "'\n"
           << "set logscale x\nset grid\nset key bottom right\n"
           << "set xlabel 'frame time (ms, log scale)'\nset ylabel 'PSNR against the reference (dB)'\n"
           << "set multiplot layout " << volumes.size() << ",1\n";
    for (std::size_t v = 0; v < volumes.size(); ++v) {
        const auto list = configurations(rows, volumes[v]);
        std::map<std::string, std::vector<Configuration>> byMode;
        for (const auto& c : list)
            if (std::isfinite(c.worstPsnr))
                byMode[c.mode].push_back(c);
        script << "set title \"" << volumes[v] << " (mean over views; worst-view PSNR)\" noenhanced\nplot ";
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
    const std::string command = "gnuplot '" + scriptPath.string() + "' 2>'" + (data / "gnuplot.log").string() + "'";
    if (std::system(command.c_str()) != 0) {
        note = "gnuplot failed (see plot/gnuplot.log)";
        return false;
    }
    return true;
}

std::string machine()
{
    utsname u{};
    uname(&u);
    return std::string(u.sysname) + " " + u.release + " " + u.machine + ", " +
           std::to_string(std::thread::hardware_concurrency()) + " cores";
}

}  // namespace

int runBench(const std::vector<std::string>& args)
{
    const BenchOptions o = parseBench(args);
    const fs::path dir(o.out);
    std::error_code ec;
    fs::create_directories(dir / "cache", ec);
    if (!fs::is_directory(dir / "cache", ec))
        throw InputError(o.out + ": cannot create the output folder");
    Progress progress;
    const auto context = core::gl::HeadlessContext::create();
    const core::gl::GlInfo& gl = context->info();
    std::vector<Row> rows;
    std::map<std::string, core::gl::Roofline> rooflines, slicingRooflines;
    std::vector<std::string> names;
    std::map<std::string, std::vector<std::pair<double, raycaster::ReferenceError>>> referenceErrors;  // per volume, per view

    // Everything is loaded first so that progress can count the work.
    std::vector<core::Volume> volumes;
    for (const auto& spec : o.volumes)
        volumes.push_back(datasets::loadVolume(spec));
    for (const auto& v : volumes) {
        names.push_back(v.name());
        for (BenchMode m : o.modes)
            progress.total += static_cast<int>(o.azimuths.size() * o.renderScales.size() * o.classifications.size() *
                                               (m != BenchMode::Ray && !o.slices.empty() ? o.slices.size() : o.steps.size()));
        progress.total += static_cast<int>(o.azimuths.size());  // references
    }

    for (const core::Volume& volume : volumes) {
        core::Scene scene;
        scene.volume = &volume;
        const auto stats = core::computeStatistics(volume, 1);
        scene.classifier.window = o.window.value_or(core::IntensityWindow::fromRange(stats.min, stats.max));
        scene.classifier.transferFunction = core::TransferFunction::fromSpec(o.transferFunction);
        const glm::dvec3 spacing = volume.spacing();
        scene.classifier.referenceDistance = std::min({spacing.x, spacing.y, spacing.z});
        scene.lighting.enabled = o.lighting;
        core::GradientVolume gradients;
        if (o.lighting) {
            gradients = gradients::computeGradients(volume);
            scene.gradients = &gradients;
        }
        core::gl::ProgramCache programs;
        core::gl::SceneTextures textures(volume);
        rooflines[volume.name()] = core::gl::measureSamplingRoofline(programs, textures.scalar3D(), o.size, 128,
                                                                     o.frames, gl.timerQueriesTrusted);
        slicingRooflines[volume.name()] = core::gl::measureSlicingRoofline(programs, textures.scalar3D(), o.size, 128,
                                                                           o.frames, gl.timerQueriesTrusted);
        slicer::SliceRenderer slicer(programs, textures);
        raycaster::RayCaster caster(programs, textures);
        const core::gl::Framebuffer target(o.size, core::gl::ColorFormat::RGBA32F);
        core::gl::ReducedResolution reduced;
        for (double azimuth : o.azimuths) {
            const core::Camera camera =
                core::makeCamera({o.projection, azimuth, o.elevation, 1.0}, volume.extent(), o.size);
            // The reference of this view, from the cache when the same scene was rendered before.
            std::ostringstream key;
            key << "v3|" << volume.name() << "|" << scene.classifier.window.centre << "," << scene.classifier.window.width << "|" << volume.dims().x << "x" << volume.dims().y << "x" << volume.dims().z
                << "|" << o.transferFunction << "|" << o.lighting << "|" << azimuth << "|" << o.elevation << "|"
                << static_cast<int>(o.projection) << "|" << o.size.x << "x" << o.size.y << "|" << o.referenceStep;
            for (const auto& p : scene.classifier.transferFunction.points())
                key << "|" << p.t << "," << p.rgba.r << "," << p.rgba.g << "," << p.rgba.b << "," << p.rgba.a;
            // With it, its own error (core: renderReferenceWithError), in a JSON file beside it.
            const fs::path cached = dir / "cache" / (hexHash(key.str()) + ".tif");
            fs::path cachedError = cached;
            cachedError.replace_extension(".json");
            core::Image reference;
            raycaster::ReferenceError referenceError;
            if (fs::exists(cached, ec) && fs::exists(cachedError, ec)) {
                reference = core::readImage(cached);
                const auto e = nlohmann::json::parse(std::ifstream(cachedError));
                referenceError = {e.at("step").get<double>(), e.at("compared_step").get<double>(), e.at("rmse").get<double>(),
                                  e.at("max_abs").get<double>()};
                progress.report(volume.name() + " azimuth " + fixed(azimuth, 1) + ": reference from the cache");
            } else {
                const auto rendered =
                    raycaster::renderReferenceWithError(scene, camera, o.size, {o.referenceStep, raycaster::ReferenceSource::Grid});
                reference = rendered.image;
                referenceError = rendered.error;
                core::writeFloatTiff(cached, reference);
                writeText(cachedError, nlohmann::json{{"step", referenceError.step},
                                                      {"compared_step", referenceError.comparedStep},
                                                      {"rmse", referenceError.rmse},
                                                      {"max_abs", referenceError.maxAbs}}
                                               .dump() + "\n");
                progress.report(volume.name() + " azimuth " + fixed(azimuth, 1) + ": reference rendered, own PSNR " +
                                psnrText(referenceError.psnr()) + " dB");
            }
            referenceErrors[volume.name()].push_back({azimuth, referenceError});
            for (BenchMode mode : o.modes) {
                std::vector<std::pair<std::optional<int>, double>> samplings;
                if (mode != BenchMode::Ray && !o.slices.empty())
                    for (int n : o.slices)
                        samplings.emplace_back(n, 0.0);
                else
                    for (double s : o.steps)
                        samplings.emplace_back(std::nullopt, s);
                for (const core::Classification classification : o.classifications)
                for (const auto& [slices, step] : samplings)
                for (const core::RenderScale& renderScale : o.renderScales) {
                    scene.classifier.classification = classification;
                    Row row;
                    row.volume = volume.name();
                    row.classification = classification;
                    row.referenceRmse = referenceError.rmse;
                    row.mode = toString(mode);
                    row.azimuth = azimuth;
                    row.sampling = (slices ? std::to_string(*slices) + " slices" : "step " + fixed(step, 3)) +
                                   (renderScale.automatic || renderScale.fixed != 1.0 ? ", scale " + renderScale.label() : "");
                    row.renderScale = renderScale.resolve(camera, scene.worldClipBox(), scene.classifier.referenceDistance, o.size);
                    const auto scaled = [&](const std::function<void(const core::gl::Framebuffer&)>& draw) {
                        return [&, draw] { reduced.render(target, row.renderScale, draw); };
                    };
                    double samples = 0;
                    if (mode == BenchMode::Ray) {
                        const raycaster::RayCastSettings settings{step, false, o.earlyExit, false};
                        row.times = core::gl::timeFrames(o.frames, gl.timerQueriesTrusted,
                                                         scaled([&](const auto& into) { caster.draw(scene, camera, settings, into); }));
                        caster.setCountSamples(true);
                        scaled([&](const auto& into) { caster.draw(scene, camera, settings, into); })();
                        caster.setCountSamples(false);
                        samples = caster.totalSamples();
                        row.step = step;
                    } else {
                        const slicer::SlicingSettings settings{
                            mode == BenchMode::Axis2D   ? slicer::SlicingMethod::Axis2D
                            : mode == BenchMode::Axis3D ? slicer::SlicingMethod::Axis3D
                                                        : slicer::SlicingMethod::ViewAligned,
                            slices, slices ? std::nullopt : std::optional<double>(step)};
                        slicer::SlicePlan plan;
                        row.times = core::gl::timeFrames(o.frames, gl.timerQueriesTrusted, scaled([&](const auto& into) {
                                                             plan = slicer.draw(scene, camera, settings, into);
                                                         }));
                        slicer.setCountSamples(true);
                        scaled([&](const auto& into) { slicer.draw(scene, camera, settings, into); })();
                        slicer.setCountSamples(false);
                        samples = static_cast<double>(slicer.lastSampleCount());
                        row.slices = plan.count();
                        row.step = plan.step();
                    }
                    const core::Image image = target.read();
                    row.error = core::compareImages(image, reference);
                    row.cornrow = core::cornrowMeasure(image, reference);
                    row.samplesPerPixel = samples / (static_cast<double>(o.size.x) * o.size.y);
                    row.samplesPerSecond = samples / (row.times.medianMs * 1e-3);
                    row.rooflineFraction = row.samplesPerSecond / (mode == BenchMode::Ray ? rooflines : slicingRooflines)[volume.name()].samplesPerSecond;
                    row.textureBytes = textures.bytesUploaded();
                    progress.report(volume.name() + " " + row.variant() + " " +
                                    (mode == BenchMode::Ray ? "step " + fixed(step, 3) : std::to_string(*row.slices) + " slices") +
                                    (row.renderScale != 1.0 ? " scale " + fixed(row.renderScale, 3) : "") +
                                    " azimuth " + fixed(azimuth, 1) + ": " + fixed(row.times.medianMs, 1) + " ms, PSNR " +
                                    psnrText(row.claimedPsnr(), row.backed()) + " dB");
                    rows.push_back(row);
                }
            }
        }
    }

    // results.csv and results.json
    std::ostringstream csv;
    csv << "volume,mode,compositing,slices,step,azimuth,frame_ms_median,frame_ms_p90,frame_ms_min,gpu_ms_median,"
           "rmse,psnr,ssim,cornrow,samples_per_pixel,samples_per_second,roofline_fraction,texture_bytes,render_scale,"
           "classification,reference_rmse,psnr_backed,psnr_claimed\n";
    nlohmann::json jsonRows = nlohmann::json::array();
    for (const Row& r : rows) {
        const std::string gpu = r.times.gpuMedianMs ? std::to_string(*r.times.gpuMedianMs) : "";
        csv << '"' << r.volume << "\"," << r.mode << ",dvr," << (r.slices ? std::to_string(*r.slices) : "") << ","
            << r.step << "," << r.azimuth << "," << r.times.medianMs << "," << r.times.p90Ms << "," << r.times.minMs << ","
            << gpu << "," << r.error.rmse << "," << (std::isinf(r.error.psnr) ? "inf" : std::to_string(r.error.psnr)) << ","
            << r.error.ssim << "," << r.cornrow << "," << r.samplesPerPixel << "," << r.samplesPerSecond << ","
            << r.rooflineFraction << "," << r.textureBytes << "," << r.renderScale << "," << toString(r.classification) << ","
            << r.referenceRmse << "," << (r.backed() ? "true" : "false") << ","
            << (std::isinf(r.claimedPsnr()) ? "inf" : std::to_string(r.claimedPsnr())) << "\n";
        jsonRows.push_back({{"volume", r.volume},
                            {"mode", r.mode},
                            {"compositing", "dvr"},
                            {"slices", r.slices ? nlohmann::json(*r.slices) : nlohmann::json(nullptr)},
                            {"step", r.step},
                            {"azimuth", r.azimuth},
                            {"frame_ms_median", r.times.medianMs},
                            {"frame_ms_p90", r.times.p90Ms},
                            {"frame_ms_min", r.times.minMs},
                            {"gpu_ms_median", r.times.gpuMedianMs ? nlohmann::json(*r.times.gpuMedianMs) : nlohmann::json(nullptr)},
                            {"rmse", r.error.rmse},
                            {"psnr", std::isinf(r.error.psnr) ? nlohmann::json(nullptr) : nlohmann::json(r.error.psnr)},
                            {"ssim", r.error.ssim},
                            {"cornrow", r.cornrow},
                            {"samples_per_pixel", r.samplesPerPixel},
                            {"samples_per_second", r.samplesPerSecond},
                            {"roofline_fraction", r.rooflineFraction},
                            {"texture_bytes", r.textureBytes},
                            {"render_scale", r.renderScale},
                            {"classification", toString(r.classification)},
                            {"reference_rmse", r.referenceRmse},
                            {"psnr_backed", r.backed()},
                            {"psnr_claimed", std::isinf(r.claimedPsnr()) ? nlohmann::json(nullptr) : nlohmann::json(r.claimedPsnr())}});
    }
    writeText(dir / "results.csv", csv.str());
    nlohmann::json meta{{"machine", machine()},
                        {"gl_renderer", gl.renderer},
                        {"gl_version", gl.version},
                        {"size", {o.size.x, o.size.y}},
                        {"frames", o.frames},
                        {"transfer_function", o.transferFunction},
                        {"lighting", o.lighting},
                        {"reference_step", o.referenceStep}};
    meta["early_exit"] = o.earlyExit;
    for (const auto& [name, views] : referenceErrors)
        for (const auto& [azimuth, e] : views)
            meta["reference_error"][name].push_back({{"azimuth", azimuth},
                                                     {"rmse", e.rmse},
                                                     {"psnr", std::isinf(e.psnr()) ? nlohmann::json(nullptr) : nlohmann::json(e.psnr())},
                                                     {"max_abs", e.maxAbs},
                                                     {"compared_step", e.comparedStep}});
    for (const auto& [name, r] : rooflines)
        meta["roofline_samples_per_second"][name] = r.samplesPerSecond;
    for (const auto& [name, r] : slicingRooflines)
        meta["slicing_roofline_samples_per_second"][name] = r.samplesPerSecond;
    writeText(dir / "results.json", nlohmann::json{{"meta", meta}, {"rows", jsonRows}}.dump(2) + "\n");

    std::string plotNote;
    const bool plotted = plot(dir, rows, names, plotNote);

    // REPORT.md
    std::ostringstream report;
    report << "# cornrow bench\n\n"
           << "Machine: " << machine() << ". OpenGL: " << gl.renderer << " (" << gl.version << ", "
           << context->backend() << "). Image " << o.size.x << "x" << o.size.y << ", " << o.frames
           << " timed frames after one warm-up (wall time around glFinish; GPU timer "
           << (gl.timerQueriesTrusted ? "recorded" : "not trustworthy on this driver: null") << "). Transfer function "
           << o.transferFunction << ", lighting " << (o.lighting ? "on" : "off") << ", elevation " << o.elevation
           << ", window " << (o.window ? fixed(o.window->centre, 2) + "," + fixed(o.window->width, 2) : std::string("the data range"))
           << ", ray early exit at opacity " << fixed(o.earlyExit, 4)
           << ". Error against the CPU reference at step " << fixed(o.referenceStep, 4)
           << " voxel (sub-intervals integrated exactly; its own error, the difference against a render at twice its "
              "step, is listed per view). A PSNR is backed when the reference's own RMSE is at most a third of the "
              "measured one; otherwise the report claims only the lower bound PSNR(measured + reference RMSE), "
              "written \"> X\", and uses that bound in every table.\n\n";
    if (plotted)
        report << "![PSNR against frame time](error_vs_time.png)\n\n";
    else
        report << "(" << plotNote << ")\n\n";
    for (const auto& name : names) {
        const auto& roof = rooflines[name];
        const auto& slicing = slicingRooflines[name];
        report << "## " << name << "\n\nRooflines: ray loop, " << roof.fetchesPerPixel << " trilinear fetches per pixel in "
               << fixed(roof.times.medianMs, 2) << " ms = " << fixed(roof.samplesPerSecond / 1e6, 1)
               << " M samples/s; blended slices, " << slicing.fetchesPerPixel << " full-screen slices of one trilinear fetch in "
               << fixed(slicing.times.medianMs, 2) << " ms = " << fixed(slicing.samplesPerSecond / 1e6, 1)
               << " M samples/s. \"Of roofline\" is against the ray loop's for ray and the blended slices' for the slicers.\n\n"
               << "### The reference's own error\n\n| azimuth | RMSE | PSNR dB | max abs | against step |\n| --- | --- | --- | --- | --- |\n";
        for (const auto& [azimuth, e] : referenceErrors[name])
            report << "| " << azimuth << " | " << e.rmse << " | " << psnrText(e.psnr()) << " | " << fixed(e.maxAbs, 5) << " | "
                   << fixed(e.comparedStep, 4) << " |\n";
        report << "\n### Pareto front\n\n" << paretoTable(rows, name)
               << "\n### Fastest configuration of each mode\n\n" << perModeTable(rows, name)
               << "\n### All rows\n\n| mode | classification | slices | step | scale | azimuth | median ms | p90 ms | PSNR dB | SSIM | cornrow | "
                  "samples/px | M samples/s | of roofline |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
        for (const Row& r : rows)
            if (r.volume == name)
                report << "| " << r.mode << " | " << toString(r.classification) << " | " << (r.slices ? std::to_string(*r.slices) : "-") << " | " << fixed(r.step, 3)
                       << " | " << fixed(r.renderScale, 3) << " | " << r.azimuth << " | " << fixed(r.times.medianMs, 1) << " | " << fixed(r.times.p90Ms, 1)
                       << " | " << psnrText(r.claimedPsnr(), r.backed()) << " | " << fixed(r.error.ssim, 4) << " | " << fixed(r.cornrow, 5)
                       << " | " << fixed(r.samplesPerPixel, 1) << " | " << fixed(r.samplesPerSecond / 1e6, 1) << " | "
                       << fixed(100.0 * r.rooflineFraction, 0) << "% |\n";
        report << "\n";
    }
    writeText(dir / "REPORT.md", report.str());

    for (const auto& name : names)
        std::cout << "Pareto front for " << name << " (" << o.size.x << "x" << o.size.y << ", " << gl.renderer << ")\n\n"
                  << paretoTable(rows, name) << "\n";
    std::cout << "wrote " << (dir / "REPORT.md").string() << ", results.csv, results.json"
              << (plotted ? ", error_vs_time.png" : "") << " in " << fixed(progress.elapsed(), 1) << " s\n";
    std::cerr << "bench: total " << fixed(progress.elapsed(), 1) << " s\n";
    return 0;
}

}  // namespace cornrow::app
