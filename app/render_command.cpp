// `cornrow render`: loads the volume, builds the scene (renderer/scene_builder.h), renders it
// headless through the Renderer facade into a float target, and writes the PNG, the float TIFF
// and the stats JSON.

#include "app/commands.h"
#include "app/layer_inputs.h"
#include "app/options.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/gl/frame_timer.h"
#include "core/gl/framebuffer.h"
#include "core/gl/headless_context.h"
#include "core/image/image_io.h"
#include "core/image/image_labels.h"
#include "datasets/volume_spec.h"
#include "reference/reference_renderer.h"
#include "renderer/renderer.h"
#include "renderer/scene_builder.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <iostream>
#include <sstream>

#include <sys/resource.h>

namespace cornrow::app {

namespace {

// What one render did, for the stats JSON: the plan's slices and distances where a slicer ran.
struct RenderSummary {
    core::gl::FrameTimes times;
    renderer::FrameFacts facts;
    std::optional<double> samplesPerRay;
    std::size_t textureBytes = 0;
    std::size_t brickPeakBytes = 0;  // bricked: the most the brick textures held at once
    std::size_t brickUploads = 0;
    std::optional<reference::ReferenceError> referenceError;  // --mode reference
};

// The process's peak resident memory so far (Linux reports kilobytes).
std::size_t peakResidentBytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

nlohmann::json optional(const std::optional<double>& v)
{
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json statsJson(const FrameOptions& o, const core::Volume& volume, const RenderSummary& r,
                         const core::gl::GlInfo& gl, std::string_view backend, const core::IntensityWindow& window)
{
    nlohmann::json j;
    j["mode"] = renderer::toString(o.mode);
    j["compositing"] = o.mode == Mode::Slice ? nlohmann::json(nullptr) : nlohmann::json(levers::nameOf(o.scene.compositing));
    j["classification"] = o.mode == Mode::Slice || o.mode == Mode::Reference
                              ? nlohmann::json(nullptr)
                              : nlohmann::json(levers::nameOf(o.scene.classification));
    if (r.referenceError) {
        const auto& e = *r.referenceError;
        j["reference_error"] = {{"rmse", e.rmse},
                                {"psnr", std::isinf(e.psnr()) ? nlohmann::json(nullptr) : nlohmann::json(e.psnr())},
                                {"max_abs", e.maxAbs},
                                {"step", e.step},
                                {"compared_step", e.comparedStep},
                                {"estimate", "the difference against a render at twice the step: a bound on this "
                                             "image's error for convergence of any order >= 1"}};
    } else {
        j["reference_error"] = nullptr;
    }
    if (r.facts.filter) {
        const core::FilterChoice& f = *r.facts.filter;
        j["filter"] = {{"requested", levers::nameOf(f.requested)},
                       {"used", f.exact ? "exact" : "hardware"},
                       {"sensitivity", std::isfinite(f.sensitivity) ? nlohmann::json(f.sensitivity) : nlohmann::json("inf")},
                       {"budget", core::kFilterErrorBudget},
                       {"reason", f.reason}};
    } else {
        j["filter"] = nullptr;
    }
    j["slices"] = r.facts.slices ? nlohmann::json(*r.facts.slices) : nlohmann::json(nullptr);
    j["step"] = optional(r.facts.step);
    j["sample_distance"] = optional(r.facts.sampleDistance);
    j["width"] = o.size.x;
    j["height"] = o.size.y;
    j["frames"] = o.frames;
    j["frame_ms"] = {{"median", r.times.medianMs}, {"p90", r.times.p90Ms}, {"min", r.times.minMs}, {"max", r.times.maxMs}};
    j["gpu_ms"] = {{"median", optional(r.times.gpuMedianMs)}};
    j["gl_renderer"] = gl.renderer;
    j["gl_version"] = gl.version;
    j["gl_backend"] = backend;
    j["samples_per_ray"] = optional(r.samplesPerRay);
    j["render_scale"] = optional(r.facts.renderScale);
    j["render_size"] = r.facts.renderSize ? nlohmann::json{r.facts.renderSize->x, r.facts.renderSize->y} : nlohmann::json(nullptr);
    j["texture_bytes"] = r.textureBytes;
    // Memory: the process's peak resident size (a mapped volume's pages count while touched) and
    // the GPU's textures: whole ones uploaded, and bricks at their peak within the budget.
    j["memory"] = {{"peak_resident_bytes", peakResidentBytes()},
                   {"volume_mapped", volume.mapped()},
                   {"brick_size", r.facts.brickSize ? nlohmann::json(*r.facts.brickSize) : nlohmann::json(nullptr)},
                   {"brick_peak_gpu_bytes", r.brickPeakBytes},
                   {"brick_uploads", r.brickUploads},
                   {"gpu_texture_bytes", r.textureBytes + r.brickPeakBytes}};
    j["window"] = {{"centre", window.centre}, {"width", window.width}};
    j["volume"] = {{"name", volume.name()},
                   {"dims", {volume.dims().x, volume.dims().y, volume.dims().z}},
                   {"spacing", {volume.spacing().x, volume.spacing().y, volume.spacing().z}},
                   {"type", core::toString(volume.type())}};
    return j;
}

// What share of the image shows in the PNG: pixels with a channel of at least one 8-bit level.
double shownFraction(const core::Image& image)
{
    std::size_t shown = 0;
    for (const auto& p : image.pixels())
        shown += std::max({p.r, p.g, p.b}) >= 1.0f / 255.0f ? 1 : 0;
    return image.pixels().empty() ? 0.0 : static_cast<double>(shown) / static_cast<double>(image.pixels().size());
}

// Below this share of pixels (1 in 200) the image counts as nearly empty.
constexpr double kNearlyEmpty = 0.005;

// Why an image came out (nearly) black, in the user's terms.
std::string emptyImageCause(const FrameOptions& o, const core::IntensityWindow& window, const core::IntensityWindow& dataRange)
{
    const auto text = [](double v) {
        std::ostringstream s;
        s << v;  // six significant digits, no trailing zeros
        return s.str();
    };
    const auto range = "the data's range [" + text(dataRange.lower()) + ", " + text(dataRange.upper()) + "]";
    if (window.lower() > dataRange.upper() || (window.width == 0.0 && window.centre >= dataRange.upper()))
        return "the window (--window) lies above " + range + ", so every value is below it";
    if (o.mode == Mode::Slice)
        return "the window (--window) shows the values of this slice as black";
    if (o.scene.compositing == core::Compositing::Iso) {
        const double iso = o.scene.iso.value_or(window.centre);
        if (iso < dataRange.lower() || iso > dataRange.upper())
            return "the isosurface value (--iso " + text(iso) + ") lies outside " + range;
    }
    if (o.scene.transferFunction.maxOpacity(0.0, 1.0) <= 0.0)
        return "the transfer function (--tf) has no opacity anywhere";
    // The data's values through the window: where on the transfer function they land.
    const double t0 = window.apply(dataRange.lower()), t1 = window.apply(dataRange.upper());
    if (o.scene.compositing == core::Compositing::Dvr && o.scene.transferFunction.maxOpacity(std::min(t0, t1), std::max(t0, t1)) <= 0.0)
        return "the transfer function (--tf) has no opacity where the window (--window) puts the data (t " + text(std::min(t0, t1)) +
               " to " + text(std::max(t0, t1)) + ")";
    if (o.scene.clip.size().x * o.scene.clip.size().y * o.scene.clip.size().z < 1e-3)
        return "the clip box (--clip) keeps almost nothing";
    return "the transfer function (--tf) gives the values in view almost no colour or opacity, or the camera looks past "
           "the volume (--zoom, --pan, --azimuth, --elevation)";
}

void addJson(core::AtomicFileSet& outputs, const std::string& path, nlohmann::json json)
{
    outputs.add(path, [path, json = std::move(json)](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << json.dump(2) << "\n";
        if (!out.flush())
            throw core::InputError(path + ": cannot write");
    });
}

// The files render reads: the volume's, and a transfer function's (a preset reads none).
std::vector<std::filesystem::path> inputFiles(const core::Volume& volume, const ParsedArgs& parsed)
{
    std::vector<std::filesystem::path> inputs = volume.sourceFiles();
    if (const auto tf = parsed.text.find("--tf"); tf != parsed.text.end() && tf->second.ends_with(".json"))
        inputs.emplace_back(tf->second);
    const renderer::SceneSettings& scene = parsed.options.frame.scene;
    if (scene.transferFunction2D && !scene.transferFunction2D->name().empty())
        inputs.emplace_back(scene.transferFunction2D->name());
    for (const auto& overlay : scene.overlays)
        if (overlay.transferFunction.name().ends_with(".json"))
            inputs.emplace_back(overlay.transferFunction.name());
    return inputs;
}

}  // namespace

int runRender(const std::vector<std::string>& args)
{
    const ParsedArgs parsed = levers::parseArgs(Command::Render, args);
    if (answeredHelp(parsed, Command::Render))
        return 0;
    const Options& options = parsed.options;
    const FrameOptions& o = options.frame;
    // Check the output folders before the work, not after it.
    for (const auto& path : {options.render.out, options.render.outFloat, options.render.stats})
        if (path) {
            const std::filesystem::path folder = std::filesystem::path(*path).parent_path();
            std::error_code ec;
            if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
                throw core::InputError(*path + ": folder '" + folder.string() + "' does not exist");
            // All or nothing: an output that cannot be written is refused before any is.
            if (std::filesystem::is_directory(*path, ec))
                throw core::InputError(*path + ": is a folder, not a file to write");
        }

    const core::Volume volume = datasets::loadVolume(o.volume, o.volumeFrame);
    if (const auto& f = volume.frames(); f.count > 1 && !o.volumeFrame)
        std::cerr << "cornrow render: warning: " << volume.name() << " holds " << f.count << " volumes; rendering frame 0 "
                  << "(--frame N picks another)\n";
    const std::optional<core::LabelData> labels = loadLabels(o, volume);
    std::vector<std::filesystem::path> inputs = inputFiles(volume, parsed);
    for (const auto& file : labelInputFiles(o, labels))
        inputs.push_back(file);
    const std::vector<core::Volume> overlays = loadOverlays(o);
    for (const auto& file : overlayInputFiles(overlays))
        inputs.push_back(file);
    for (const auto& path : {options.render.out, options.render.outFloat, options.render.stats})
        if (path)
            core::refuseOverwritingInputs(*path, inputs);
    renderer::SceneCache data(volume, labels ? &*labels : nullptr, pointersTo(overlays));
    RenderSummary summary;
    core::Image image;
    core::IntensityWindow window;  // the scene's, for the black-image warning and the stats
    std::unique_ptr<core::gl::HeadlessContext> context;
    try {
        // Refused combinations end here, before any GL work.
        const core::Scene scene = renderer::buildScene(data, o.mode, o.scene, o.sampling);
        window = scene.classifier.window;
        if (const auto unused = levers::flagsWithoutEffect(parsed, o.mode); !unused.empty()) {
            std::string list;
            for (const auto& flag : unused)
                list += (list.empty() ? "" : ", ") + flag;
            std::cerr << "cornrow render: warning: --mode " << renderer::toString(o.mode) << " ignores " << list << "\n";
        }
        const core::Camera camera = o.makeCamera(volume);
        context = core::gl::HeadlessContext::create();
        renderer::Renderer renderer(volume);
        const bool trusted = context->info().timerQueriesTrusted;
        if (o.mode == Mode::Reference) {
            // CPU work: no warm-up frame, and each frame renders the image.
            summary.times = core::gl::timeFrames(o.frames, false, [&] { image = renderer.render(o.mode, scene, camera, o.sampling, o.size); },
                                                 core::gl::WarmUp::None);
            summary.facts.step = summary.facts.sampleDistance = o.sampling.stepFor(o.mode);
            // Its own error, from one more render at twice the step (outside the timed frames).
            summary.referenceError = reference::estimateReferenceError(
                scene, camera, {o.sampling.stepFor(o.mode), o.sampling.referenceSource}, image);
        } else {
            const core::gl::Framebuffer target(o.size, o.target);
            summary.times = core::gl::timeFrames(o.frames, trusted, [&] { summary.facts = renderer.draw(o.mode, scene, camera, o.sampling, target); });
            if (o.mode == Mode::Ray) {
                // One more frame, counted, for the samples per ray (outside the timed ones).
                renderer.setCountSamples(true);
                renderer.draw(o.mode, scene, camera, o.sampling, target);
                summary.samplesPerRay = renderer.meanSamplesPerRay();
            }
            image = target.read();
        }
        summary.textureBytes = renderer.textures().bytesUploaded();
        summary.brickPeakBytes = renderer.textures().brickCache().peakResidentBytes();
        summary.brickUploads = renderer.textures().brickCache().uploads();
    } catch (const core::SceneError& e) {
        throw core::InputError(levers::describeRefusal(e, parsed));
    }

    if (const double shown = shownFraction(image); shown < kNearlyEmpty) {
        std::ostringstream what;
        if (shown == 0.0)
            what << "the image is black (no pixel reaches one 8-bit level)";
        else
            what << "the image is nearly black (" << std::lround(shown * static_cast<double>(image.pixels().size())) << " of "
                 << image.pixels().size() << " pixels reach one 8-bit level)";
        std::cerr << "cornrow render: warning: " << what.str() << "; likely cause: " << emptyImageCause(o, window, data.dataRange())
                  << "\n";
    }
    if (options.labelsShown()) {
        // After the warning's check, which must see the rendered picture alone.
        if (o.mode == Mode::Slice) {
            const core::SliceFrame slice = renderer::sliceFrameFor(volume, o.sampling);
            core::drawEdgeLabels(image, core::edgeLabels(slice.worldRight, slice.worldUp));
        } else {
            const core::Camera camera = o.makeCamera(volume);
            core::drawEdgeLabels(image, core::edgeLabels(camera.worldRight(), camera.worldUp()));
        }
    }
    // A mapped file that shrank under the render made zeros of its voxels: no image of them.
    volume.checkIntact();
    core::AtomicFileSet outputs;  // all of them or none
    if (options.render.out)
        core::addPng(outputs, *options.render.out, image);
    if (options.render.outFloat)
        core::addFloatTiff(outputs, *options.render.outFloat, image);
    if (options.render.stats)
        addJson(outputs, *options.render.stats, statsJson(o, volume, summary, context->info(), context->backend(), window));
    outputs.commit();
    std::cout << "rendered " << renderer::toString(o.mode) << " of " << volume.name() << " at " << o.size.x << "x"
              << o.size.y << ": " << summary.times.medianMs << " ms median of " << o.frames << " frame"
              << (o.frames == 1 ? "" : "s") << " on " << context->info().renderer;
    if (options.render.out)
        std::cout << " -> " << *options.render.out;
    if (summary.facts.filter && summary.facts.filter->exact)
        std::cout << "; exact filter (" << (summary.facts.filter->requested == core::Filter::Auto ? "auto: " : "")
                  << summary.facts.filter->reason << ")";
    if (summary.referenceError)
        std::cout << "; own error (against step " << summary.referenceError->comparedStep << "): RMSE "
                  << summary.referenceError->rmse << ", PSNR " << summary.referenceError->psnr() << " dB";
    std::cout << "\n";
    return 0;
}

}  // namespace cornrow::app
