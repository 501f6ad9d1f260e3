// `cornrow render`: loads the volume, renders it headless into a float target, and writes the PNG,
// the float TIFF and the stats JSON. The only place where options, files and renderers meet.

#include "app/commands.h"
#include "app/render_options.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/gl/frame_timer.h"
#include "core/gl/framebuffer.h"
#include "core/gl/headless_context.h"
#include "core/gl/program_cache.h"
#include "core/gl/reduced_resolution.h"
#include "core/gl/volume_texture.h"
#include "core/image_io.h"
#include "core/volume_statistics.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "raycaster/ray_caster.h"
#include "raycaster/reference_renderer.h"
#include "slicer/slice_renderer.h"
#include "slicer/slice_view.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>
#include <iostream>

namespace cornrow::app {

namespace {

// What one render did, for the stats JSON: the plan's slices and distances where a slicer ran.
struct RenderSummary {
    core::gl::FrameTimes times;
    std::optional<int> slices;
    std::optional<double> step, sampleDistance;
    std::optional<double> samplesPerRay;
    std::optional<double> renderScale;  // the scale the GPU modes drew at
    std::optional<glm::ivec2> renderSize;
    std::size_t textureBytes = 0;
    std::optional<raycaster::ReferenceError> referenceError;  // --mode reference
};

nlohmann::json optional(const std::optional<double>& v)
{
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json statsJson(const RenderOptions& o, const core::Volume& volume, const RenderSummary& r,
                         const core::gl::GlInfo& gl, std::string_view backend, const core::IntensityWindow& window)
{
    nlohmann::json j;
    j["mode"] = toString(o.mode);
    j["compositing"] = o.mode == Mode::Slice ? nlohmann::json(nullptr) : nlohmann::json(toString(o.compositing));
    j["classification"] = o.mode == Mode::Slice || o.mode == Mode::Reference ? nlohmann::json(nullptr)
                                                                             : nlohmann::json(toString(o.classification));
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
    j["slices"] = r.slices ? nlohmann::json(*r.slices) : nlohmann::json(nullptr);
    j["step"] = optional(r.step);
    j["sample_distance"] = optional(r.sampleDistance);
    j["width"] = o.size.x;
    j["height"] = o.size.y;
    j["frames"] = o.frames;
    j["frame_ms"] = {{"median", r.times.medianMs}, {"p90", r.times.p90Ms}, {"min", r.times.minMs}, {"max", r.times.maxMs}};
    j["gpu_ms"] = {{"median", optional(r.times.gpuMedianMs)}};
    j["gl_renderer"] = gl.renderer;
    j["gl_version"] = gl.version;
    j["gl_backend"] = backend;
    j["samples_per_ray"] = optional(r.samplesPerRay);
    j["render_scale"] = optional(r.renderScale);
    j["render_size"] = r.renderSize ? nlohmann::json{r.renderSize->x, r.renderSize->y} : nlohmann::json(nullptr);
    j["texture_bytes"] = r.textureBytes;
    j["window"] = {{"centre", window.centre}, {"width", window.width}};
    j["volume"] = {{"name", volume.name()},
                   {"dims", {volume.dims().x, volume.dims().y, volume.dims().z}},
                   {"spacing", {volume.spacing().x, volume.spacing().y, volume.spacing().z}},
                   {"type", core::toString(volume.type())}};
    return j;
}

core::gl::ColorFormat colorFormat(TargetFormat f)
{
    return f == TargetFormat::Rgba8 ? core::gl::ColorFormat::RGBA8
           : f == TargetFormat::Rgba16F ? core::gl::ColorFormat::RGBA16F
                                        : core::gl::ColorFormat::RGBA32F;
}

void writeJson(const std::string& path, const nlohmann::json& json)
{
    core::writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << json.dump(2) << "\n";
        if (!out.flush())
            throw core::InputError(path + ": cannot write");
    });
}

}  // namespace

int runRender(const std::vector<std::string>& args)
{
    const RenderOptions o = parseRenderOptions(args);
    // Check the output folders before the work, not after it.
    for (const auto& path : {o.out, o.outFloat, o.stats})
        if (path) {
            const std::filesystem::path folder = std::filesystem::path(*path).parent_path();
            std::error_code ec;
            if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
                throw core::InputError(*path + ": folder '" + folder.string() + "' does not exist");
        }
    if (const auto unused = flagsWithoutEffect(o); !unused.empty()) {
        std::string list;
        for (const auto& flag : unused)
            list += (list.empty() ? "" : ", ") + flag;
        std::cerr << "cornrow render: warning: --mode " << toString(o.mode) << " ignores " << list << "\n";
    }

    const core::Volume volume = datasets::loadVolume(o.volume);
    core::IntensityWindow window;
    if (o.window) {
        window = *o.window;
    } else {
        const auto stats = core::computeStatistics(volume, 1);
        window = core::IntensityWindow::fromRange(stats.min, stats.max);
    }

    const auto context = core::gl::HeadlessContext::create();
    const core::gl::Framebuffer target(o.size, colorFormat(o.target));
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(volume);
    RenderSummary summary;
    std::optional<core::Image> reference;  // --mode reference renders on the CPU, not into `target`
    if (o.mode == Mode::Slice) {
        slicer::SliceView view(programs);
        const slicer::SliceViewSettings settings{o.sliceAxis, o.slicePosition, window};
        summary.times = core::gl::timeFrames(o.frames, context->info().timerQueriesTrusted, [&] {
            view.draw(textures.scalar3D(), volume.extent(), settings, target);
        });
        summary.slices = 1;
    } else {
        core::Scene scene;
        scene.volume = &volume;
        scene.classifier.window = window;
        scene.classifier.transferFunction = core::TransferFunction::fromSpec(o.transferFunction);
        scene.classifier.opacityCorrection = o.opacityCorrection;
        scene.classifier.classification = o.classification;
        const glm::dvec3 spacing = volume.spacing();
        scene.classifier.referenceDistance = std::min({spacing.x, spacing.y, spacing.z});
        scene.lighting.enabled = o.lighting;
        scene.showGradients = o.showGradients;
        scene.compositing = o.compositing;
        scene.iso = o.iso.value_or(window.centre);
        scene.clip = o.clip;
        const bool ray = o.mode == Mode::Ray;
        const bool onTheFly = o.gradients == GradientSource::OnTheFly;
        if (onTheFly && !ray && scene.needsGradients())
            throw core::InputError("--gradients onthefly: the slicers use precomputed gradient textures "
                                   "(rgb8 or rgb16f); on-the-fly gradients are the ray caster's");
        scene.gradientPacking = o.gradients == GradientSource::Rgb8 ? core::GradientPacking::Rgb8
                                                                    : core::GradientPacking::Rgb16F;
        // Gradients only when the scene uses them: computed once, before the timed frames.
        core::GradientVolume gradientVolume;
        if (scene.needsGradients() && scene.compositing != core::Compositing::Mip && !onTheFly) {
            gradientVolume = gradients::computeGradients(volume, o.gradientFilter == GradientFilter::Sobel
                                                                     ? gradients::GradientMethod::Sobel
                                                                     : gradients::GradientMethod::CentralDifference);
            scene.gradients = &gradientVolume;
        }
        const core::Camera camera = core::makeCamera({o.projection, o.azimuth, o.elevation, o.zoom},
                                                     volume.extent(), o.size);
        // The GPU modes draw at the render scale and are upsampled into the target.
        core::gl::ReducedResolution reduced;
        const double scale = o.renderScale.resolve(camera, scene.worldClipBox(), scene.classifier.referenceDistance, o.size);
        if (o.mode != Mode::Reference) {
            summary.renderScale = scale;
            summary.renderSize = core::gl::reducedSize(o.size, scale);
        }
        if (o.mode == Mode::Reference) {
            if (o.slices)
                throw core::InputError("--slices: the reference takes --step S (in voxels, default 1/16)");
            const raycaster::ReferenceSettings settings{
                o.step.value_or(1.0 / 16),
                o.analyticReference ? raycaster::ReferenceSource::Analytic : raycaster::ReferenceSource::Grid};
            // CPU work: timed without a warm-up frame, and written straight into the image.
            core::Image image;
            std::vector<double> ms;
            for (int f = 0; f < o.frames; ++f) {
                const auto start = std::chrono::steady_clock::now();
                image = raycaster::renderReference(scene, camera, o.size, settings);
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            }
            summary.times.wallMs = ms;
            summary.times.medianMs = core::gl::percentile(ms, 0.5);
            summary.times.p90Ms = core::gl::percentile(ms, 0.9);
            summary.times.minMs = *std::min_element(ms.begin(), ms.end());
            summary.times.maxMs = *std::max_element(ms.begin(), ms.end());
            summary.step = settings.step;
            summary.sampleDistance = settings.step;
            // Its own error, from one more render at twice the step (outside the timed frames).
            summary.referenceError = raycaster::estimateReferenceError(scene, camera, settings, image);
            reference = std::move(image);
        } else if (ray) {
            raycaster::RayCaster caster(programs, textures);
            const raycaster::RayCastSettings settings{o.step.value_or(1.0), o.jitter, o.earlyExit, onTheFly, o.skipEmptySpace};
            if (o.slices)
                throw core::InputError("--slices: the ray caster takes --step S (in voxels)");
            summary.times = core::gl::timeFrames(o.frames, context->info().timerQueriesTrusted, [&] {
                reduced.render(target, scale, [&](const auto& into) { caster.draw(scene, camera, settings, into); });
            });
            summary.step = settings.step;
            summary.sampleDistance = settings.step;
            // One more frame, counted, for the samples per ray (outside the timed ones).
            caster.setCountSamples(true);
            reduced.render(target, scale, [&](const auto& into) { caster.draw(scene, camera, settings, into); });
            summary.samplesPerRay = caster.meanSamplesPerRay();
        } else {
        slicer::SlicingSettings settings;
        settings.method = o.mode == Mode::Axis2D ? slicer::SlicingMethod::Axis2D
                          : o.mode == Mode::Axis3D ? slicer::SlicingMethod::Axis3D
                                                   : slicer::SlicingMethod::ViewAligned;
        settings.slices = o.slices;
        settings.step = o.step;
        settings.skipEmptySpace = o.skipEmptySpace;
        slicer::SliceRenderer renderer(programs, textures);
        slicer::SlicePlan plan;
        summary.times = core::gl::timeFrames(o.frames, context->info().timerQueriesTrusted, [&] {
            reduced.render(target, scale, [&](const auto& into) { plan = renderer.draw(scene, camera, settings, into); });
        });
        summary.slices = plan.count();
        summary.step = plan.step();
        summary.sampleDistance = plan.sampleDistance(camera.forward);
        }
    }
    summary.textureBytes = textures.bytesUploaded();
    const core::Image image = reference ? std::move(*reference) : target.read();

    if (o.out)
        core::writePng(*o.out, image);
    if (o.outFloat)
        core::writeFloatTiff(*o.outFloat, image);
    if (o.stats)
        writeJson(*o.stats, statsJson(o, volume, summary, context->info(), context->backend(), window));
    std::cout << "rendered " << toString(o.mode) << " of " << volume.name() << " at " << o.size.x << "x"
              << o.size.y << ": " << summary.times.medianMs << " ms median of " << o.frames << " frame"
              << (o.frames == 1 ? "" : "s") << " on " << context->info().renderer;
    if (o.out)
        std::cout << " -> " << *o.out;
    if (summary.referenceError)
        std::cout << "; own error (against step " << summary.referenceError->comparedStep << "): RMSE "
                  << summary.referenceError->rmse << ", PSNR " << summary.referenceError->psnr() << " dB";
    std::cout << "\n";
    return 0;
}

}  // namespace cornrow::app
