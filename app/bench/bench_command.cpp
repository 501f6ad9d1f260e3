// `cornrow bench`: frame time and error against the reference for every combination of the
// levers given (app/options.h: each render lever as a list), per volume and view, written as CSV,
// JSON, a Markdown report with the Pareto front and a plot of PSNR against frame time. The scene
// of each row comes from the scene builder and renders through the Renderer facade, exactly as
// `cornrow render` renders it; references are rendered once per picture and cached on disk.
// Progress goes to stderr; the Pareto tables to stdout.

#include "app/bench/bench_rows.h"
#include "app/bench/reference_cache.h"
#include "app/commands.h"
#include "app/options.h"

#include "core/error.h"
#include "core/gl/headless_context.h"
#include "app/bench/sampling_roofline.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "datasets/volume_spec.h"
#include "renderer/renderer.h"
#include "renderer/scene_builder.h"

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace cornrow::app {

namespace {

using core::InputError;
using Value = ParsedArgs::Value;
namespace fs = std::filesystem;

struct Lever {
    const Flag* flag;
    std::vector<Value> values;
};

// The bench's plan: the volumes, the picture levers (one reference per combination), the mode and
// its sampling, and the other levers of the rows; every list as given, or the bench's sweep.
struct BenchPlan {
    Options base;
    std::vector<std::string> volumes;
    std::vector<Lever> picture, rows;
    std::vector<Value> modes, slices, steps;
    std::vector<Value> brickSizes;  // each after an unbricked baseline
};

std::vector<Value> valuesOf(const ParsedArgs& parsed, const Flag& flag)
{
    for (const auto& [f, values] : parsed.lists)
        if (f == &flag)
            return values;
    std::vector<Value> values;
    std::stringstream s(flag.benchDefault);
    for (std::string item; std::getline(s, item, ',');)
        values.push_back({item, flag.parse(flag.name, item)});
    return values;
}

BenchPlan planBench(const ParsedArgs& parsed)
{
    BenchPlan plan;
    plan.base = parsed.options;
    if (plan.base.benchOut.empty())
        throw InputError("--out DIR: bench needs an output folder");
    for (const Flag& f : flagTable()) {
        if (!f.takes(Command::Bench) || f.single)
            continue;
        std::vector<Value> values = valuesOf(parsed, f);
        if (f.name == "--volume") {
            for (const auto& v : values)
                plan.volumes.push_back(v.text);
            if (plan.volumes.empty())
                plan.volumes.push_back(datasets::kDefaultVolumeSpec);
        } else if (f.name == "--mode") {
            for (const auto& v : values) {
                Options o;
                v.set(o);
                if (!renderer::onGpu(o.frame.mode) || !renderer::composites(o.frame.mode))
                    throw InputError("--modes: bench measures the GPU modes (axis2d, axis3d, view, ray) against the "
                                     "reference, got '" + v.text + "'");
            }
            plan.modes = values;
        } else if (f.name == "--slices") {
            plan.slices = values;
        } else if (f.name == "--step") {
            plan.steps = values;
        } else if (f.name == "--brick-size") {
            plan.brickSizes = values;
        } else if (!values.empty()) {
            (f.picture ? plan.picture : plan.rows).push_back({&f, values});
        }
    }
    return plan;
}

// Calls `visit` with one value of each lever, for every combination (the last lever fastest).
void forEachCombination(const std::vector<Lever>& levers, const std::function<void(const std::vector<const Value*>&)>& visit)
{
    std::vector<std::size_t> at(levers.size(), 0);
    while (true) {
        std::vector<const Value*> combination;
        for (std::size_t i = 0; i < levers.size(); ++i)
            combination.push_back(&levers[i].values[at[i]]);
        visit(combination);
        std::size_t i = levers.size();
        while (i > 0 && ++at[i - 1] == levers[i - 1].values.size())
            at[--i] = 0;
        if (i == 0)
            return;
    }
}

std::size_t combinations(const std::vector<Lever>& levers)
{
    std::size_t n = 1;
    for (const auto& l : levers)
        n *= l.values.size();
    return n;
}

// The levers that vary, as flags: what tells scenes (or rows) apart in the tables.
std::string varying(const std::vector<Lever>& levers, const std::vector<const Value*>& values,
                    const std::set<std::string>& leaveOut = {})
{
    std::string text;
    for (std::size_t i = 0; i < levers.size(); ++i)
        if (levers[i].values.size() > 1 && !leaveOut.contains(levers[i].flag->name))
            text += (text.empty() ? "" : " ") + levers[i].flag->name + " " + values[i]->text;
    return text;
}

// The stages of `frames` profiled frames (after the timed ones, so their waits time nothing
// reported), each stage's median into the row.
void profileStages(bench::Row& row, int frames, const std::function<void()>& drawFrame, renderer::Renderer& renderer)
{
    core::gl::StageClock clock;
    std::array<std::vector<double>, core::gl::kStageCount> laps;
    std::vector<double> fixed;
    renderer.setStageClock(&clock);
    for (int i = 0; i < std::max(frames, 1); ++i) {
        clock.start();
        drawFrame();
        for (int s = 0; s < core::gl::kStageCount; ++s)
            laps[s].push_back(clock.ms(static_cast<core::gl::Stage>(s)));
        fixed.push_back(clock.fixedMs());
    }
    renderer.setStageClock(nullptr);
    for (int s = 0; s < core::gl::kStageCount; ++s)
        row.stageMs[s] = core::gl::percentile(laps[s], 0.5);
    row.fixedMs = core::gl::percentile(fixed, 0.5);
}

// Everything the reference's picture depends on, from the resolved scene and camera.
std::string pictureKey(const core::Scene& scene, const core::Camera& camera, const FrameOptions& o, double referenceStep)
{
    std::ostringstream key;
    key.precision(17);
    const core::Volume& v = *scene.volume;
    key << "v4|" << v.name() << "|" << v.dims().x << "x" << v.dims().y << "x" << v.dims().z << "|" << scene.classifier.window.centre
        << "," << scene.classifier.window.width << "|" << scene.classifier.opacityCorrection << "|" << scene.lit() << ","
        << scene.lighting.ambient << "," << scene.lighting.diffuse << "," << scene.lighting.specular << ","
        << scene.lighting.shininess << "|" << static_cast<int>(scene.compositing) << "," << scene.iso << "|"
        << scene.clip.min.x << "," << scene.clip.min.y << "," << scene.clip.min.z << "," << scene.clip.max.x << ","
        << scene.clip.max.y << "," << scene.clip.max.z << "|" << static_cast<int>(o.scene.gradientFilter) << "|" << o.size.x << "x"
        << o.size.y << "|" << referenceStep;
    for (const auto& p : scene.classifier.transferFunction.points())
        key << "|" << p.t << "," << p.rgba.r << "," << p.rgba.g << "," << p.rgba.b << "," << p.rgba.a;
    for (const glm::dmat4& m : {camera.view, camera.projectionMatrix})
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                key << "," << m[c][r];
    return key.str();
}

struct Progress {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::size_t total = 0, done = 0;
    double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
    void report(const std::string& what)
    {
        ++done;
        const double e = elapsed();
        const double remaining = done ? e / static_cast<double>(done) * static_cast<double>(total - std::min(done, total)) : 0.0;
        std::cerr << "bench: [" << done << "/" << total << "] " << what << "  elapsed " << bench::fixed(e, 1) << " s, about "
                  << bench::fixed(remaining, 0) << " s left\n";
    }
};

}  // namespace

int runBench(const std::vector<std::string>& args)
{
    const ParsedArgs parsed = parseArgs(Command::Bench, args);
    if (answeredHelp(parsed, Command::Bench))
        return 0;
    const BenchPlan plan = planBench(parsed);
    const fs::path dir(plan.base.benchOut);

    // Everything is loaded first so that progress can count the work, and so that a volume
    // that does not load leaves no output folder behind.
    std::vector<core::Volume> volumes;
    for (const auto& spec : plan.volumes)
        volumes.push_back(datasets::loadVolume(spec));
    std::error_code ec;
    fs::create_directories(dir / "cache", ec);
    if (plan.base.benchImages)
        fs::create_directories(dir / "images", ec);
    if (!fs::is_directory(dir / "cache", ec) || (plan.base.benchImages && !fs::is_directory(dir / "images", ec)))
        throw InputError(plan.base.benchOut + ": cannot create the output folder");
    std::size_t samplings = 0;
    for (const auto& mode : plan.modes) {
        Options o;
        mode.set(o);
        samplings += renderer::isSlicer(o.frame.mode) && !plan.slices.empty() ? plan.slices.size() : plan.steps.size();
    }
    Progress progress;
    const std::size_t bricking = plan.brickSizes.empty() ? 1 : 1 + plan.brickSizes.size();
    progress.total = volumes.size() * combinations(plan.picture) * (1 + samplings * combinations(plan.rows) * bricking);

    const auto context = core::gl::HeadlessContext::create();
    const core::gl::GlInfo& gl = context->info();
    std::vector<bench::Row> rows;
    std::vector<bench::SceneFacts> scenes;
    std::map<std::string, std::size_t> refusals;  // one line per kind of combination refused
    for (const core::Volume& volume : volumes) {
        renderer::SceneData data(volume);
        renderer::Renderer renderer(volume);
        std::map<std::pair<int, int>, std::pair<bench::Roofline, bench::Roofline>> rooflines;  // per image size
        std::unique_ptr<core::gl::Framebuffer> target;
        forEachCombination(plan.picture, [&](const std::vector<const Value*>& pictureValues) {
            Options picture = plan.base;
            for (const Value* v : pictureValues)
                v->set(picture);
            FrameOptions& frame = picture.frame;
            const std::string sceneName = volume.name() + [&] {
                const std::string v = varying(plan.picture, pictureValues, {"--azimuth"});
                return v.empty() ? v : " " + v;
            }();
            auto facts = std::find_if(scenes.begin(), scenes.end(), [&](const auto& s) { return s.name == sceneName; });
            if (facts == scenes.end()) {
                scenes.push_back({sceneName, {}, {}, {}});
                facts = scenes.end() - 1;
            }
            const auto sizeKey = std::pair(frame.size.x, frame.size.y);
            if (!rooflines.contains(sizeKey))
                rooflines[sizeKey] = {bench::measureSamplingRoofline(renderer.programs(), renderer.textures().scalar3D(), frame.size,
                                                                        128, plan.base.frame.frames, gl.timerQueriesTrusted),
                                      bench::measureSlicingRoofline(renderer.programs(), renderer.textures().scalar3D(), frame.size,
                                                                       128, plan.base.frame.frames, gl.timerQueriesTrusted)};
            facts->ray = rooflines[sizeKey].first;
            facts->slicing = rooflines[sizeKey].second;

            // The reference of this picture, from the cache when it was rendered before.
            renderer::Sampling referenceSampling;
            referenceSampling.step = plan.base.referenceStep;
            const core::Scene referenceScene = renderer::buildScene(data, renderer::Mode::Reference, frame.scene, referenceSampling);
            const core::Camera camera = frame.makeCamera(volume);
            const auto reference =
                bench::cachedReference(dir / "cache", pictureKey(referenceScene, camera, frame, plan.base.referenceStep),
                                       referenceScene, camera, frame.size, {plan.base.referenceStep, reference::ReferenceSource::Grid});
            facts->referenceErrors.push_back({frame.camera.azimuth, reference.error});
            progress.report(sceneName + " azimuth " + bench::fixed(frame.camera.azimuth, 1) + ": reference " +
                            (reference.fromCache ? "from the cache"
                                                 : "rendered, own PSNR " + bench::psnrText(reference.error.psnr()) + " dB"));

            for (const Value& modeValue : plan.modes) {
                Options withMode = picture;
                modeValue.set(withMode);
                const Mode mode = withMode.frame.mode;
                const bool bySlices = renderer::isSlicer(mode) && !plan.slices.empty();
                // One row: `brick` the brick size (null: none given, or the baseline), `unbricked`
                // the baseline's image where this row is compared with one. Returns the image,
                // none where the combination is refused.
                const auto measureRow = [&](const Value& samplingValue, const std::vector<const Value*>& rowValues,
                                            const Value* brick, const core::Image* unbricked) -> std::optional<core::Image> {
                        Options row = withMode;
                        samplingValue.set(row);
                        for (const Value* v : rowValues)
                            v->set(row);
                        if (brick)
                            brick->set(row);
                        const FrameOptions& o = row.frame;
                        bench::Row r;
                        r.volume = volume.name();
                        r.scene = sceneName;
                        r.mode = std::string(renderer::toString(mode));
                        r.compositing = toString(o.scene.compositing);
                        r.classification = o.scene.classification;
                        r.settings = varying(plan.rows, rowValues, {"--classification", "--render-scale"});
                        if (brick)
                            r.settings += (r.settings.empty() ? "" : " ") + std::string("--brick-size ") + brick->text;
                        r.brickBaseline = !brick && !plan.brickSizes.empty();
                        r.azimuth = o.camera.azimuth;
                        r.referenceRmse = reference.error.rmse;
                        r.sampling = (bySlices ? samplingValue.text + " slices" : "step " + bench::fixed(o.sampling.stepFor(mode), 3)) +
                                     (o.sampling.renderScale.automatic || o.sampling.renderScale.fixed != 1.0
                                          ? ", scale " + o.sampling.renderScale.label()
                                          : "");
                        const std::string what = sceneName + " " + r.variant() + " " + r.sampling + " azimuth " + bench::fixed(r.azimuth, 1);
                        // The row's own target: its size is the picture's, its format a row lever.
                        if (!target || target->size() != o.size || target->format() != o.target)
                            target = std::make_unique<core::gl::Framebuffer>(o.size, o.target);
                        core::Scene scene;
                        renderer::FrameFacts frameFacts;
                        try {
                            // Refused here (the combination) or by the first frame (too many planes).
                            scene = renderer::buildScene(data, mode, o.scene, o.sampling);
                            frameFacts = renderer.draw(mode, scene, camera, o.sampling, *target);
                        } catch (const core::SceneError& e) {
                            ++refusals[r.mode + ": " + e.what()];  // one line per mode and reason
                            progress.report(what + ": refused");
                            return std::nullopt;
                        }
                        // That first frame was the warm-up.
                        r.times = core::gl::timeFrames(o.frames, gl.timerQueriesTrusted,
                                                       [&] { frameFacts = renderer.draw(mode, scene, camera, o.sampling, *target); },
                                                       core::gl::WarmUp::None);
                        profileStages(r, o.frames, [&] { renderer.draw(mode, scene, camera, o.sampling, *target); }, renderer);
                        renderer.setCountSamples(true);
                        renderer.draw(mode, scene, camera, o.sampling, *target);
                        renderer.setCountSamples(false);
                        const double samples = renderer.lastSampleCount();
                        r.slices = renderer::isSlicer(mode) ? frameFacts.slices : std::nullopt;
                        r.step = frameFacts.step.value_or(0.0);
                        r.renderScale = frameFacts.renderScale.value_or(1.0);
                        const core::Image image = target->read();
                        r.error = core::compareImages(image, reference.image);
                        r.brickSize = frameFacts.brickSize;
                        r.bricks = frameFacts.bricks;
                        if (unbricked)
                            r.unbrickedRmse = core::compareImages(image, *unbricked).rmse;
                        r.earlyExit = o.sampling.earlyExit;
                        r.cornrow = core::cornrowMeasure(image, reference.image);
                        r.samplesPerPixel = samples / (static_cast<double>(o.size.x) * o.size.y);
                        r.samplesPerSecond = samples / (r.times.medianMs * 1e-3);
                        r.rooflineFraction = r.samplesPerSecond / (mode == Mode::Ray ? facts->ray : facts->slicing).samplesPerSecond;
                        r.textureBytes = renderer.textures().bytesUploaded();
                        if (plan.base.benchImages) {
                            r.image = "images/" + std::to_string(rows.size()) + ".tif";
                            core::writeFloatTiff(dir / r.image, image);
                        }
                        progress.report(what + (r.renderScale != 1.0 ? " (scale " + bench::fixed(r.renderScale, 3) + ")" : "") +
                                        ": " + bench::fixed(r.times.medianMs, 1) + " ms, PSNR " +
                                        bench::psnrText(r.claimedPsnr(), r.backed()) + " dB" +
                                        (r.unbrickedRmse ? ", RMSE against unbricked " + bench::scientific(*r.unbrickedRmse) : ""));
                        rows.push_back(r);
                        return image;
                };
                for (const Value& samplingValue : bySlices ? plan.slices : plan.steps)
                    forEachCombination(plan.rows, [&](const std::vector<const Value*>& rowValues) {
                        const std::optional<core::Image> baseline = measureRow(samplingValue, rowValues, nullptr, nullptr);
                        for (const Value& size : plan.brickSizes)
                            measureRow(samplingValue, rowValues, &size, baseline ? &*baseline : nullptr);
                    });
            }
        });
    }
    for (const auto& [why, count] : refusals)
        std::cerr << "bench: refused " << count << " row" << (count == 1 ? "" : "s") << ", " << why << "\n";
    if (rows.empty())
        throw InputError("no combination of the levers given can be rendered (see the refusals above)");

    bench::RunFacts run{bench::machine(), gl, std::string(context->backend()), plan.base.frame.frames, plan.base.referenceStep, {}};
    for (const Flag& f : flagTable())
        if (f.takes(Command::Bench) && !f.single && f.name != "--volume") {
            std::vector<std::string> values;
            for (const auto& v : valuesOf(parsed, f))
                values.push_back(v.text);
            if (values.empty())
                values.push_back(f.defaultText);
            run.levers.emplace_back(f.benchName.empty() ? f.name : f.benchName, values);
        }
    bench::writeResults(dir, rows, scenes, run, progress.elapsed());
    std::cerr << "bench: total " << bench::fixed(progress.elapsed(), 1) << " s\n";
    return 0;
}

}  // namespace cornrow::app
