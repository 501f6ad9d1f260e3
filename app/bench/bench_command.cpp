// `cornrow bench`: frame time and error against the reference for every combination of the
// levers given (each render lever as a list), per volume and view, written as CSV, JSON, a
// Markdown report with the Pareto front and a plot of PSNR against frame time. The scene of each
// row comes from the scene builder and renders through the Renderer facade, exactly as `cornrow
// render` renders it; references are rendered once per picture (the levers the registry marks as
// changing the picture) and cached on disk. Progress goes to stderr; the Pareto tables to stdout.

#include "app/bench/bench_rows.h"
#include "app/bench/reference_cache.h"
#include "app/bench/sampling_roofline.h"
#include "app/commands.h"
#include "app/layer_inputs.h"
#include "app/options.h"

#include "core/error.h"
#include "core/input_limits.h"
#include "core/volume/volume_statistics.h"
#include "core/gl/headless_context.h"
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
using levers::Lever;
using Value = ParsedArgs::Value;
namespace fs = std::filesystem;

// One lever's values in the sweep.
struct Sweep {
    const Lever* lever;
    std::vector<Value> values;
};

// The bench's plan: the volumes, the picture levers (one reference per combination), the mode and
// its sampling, and the other levers of the rows; every list as given, or the bench's sweep.
struct BenchPlan {
    Options base;
    std::vector<std::string> volumes;
    std::vector<Sweep> picture, rows;
    std::vector<Value> modes, slices, steps;
    std::vector<Value> brickSizes;  // each after an unbricked baseline
};

std::vector<Value> valuesOf(const ParsedArgs& parsed, const Lever& lever)
{
    for (const auto& [l, values] : parsed.lists)
        if (l == &lever)
            return values;
    std::vector<Value> values;
    std::stringstream s(lever.declaration().benchDefault);
    for (std::string item; std::getline(s, item, ',');)
        values.push_back({item, lever.parse(Command::Bench, lever.name(), item)});
    return values;
}

BenchPlan planBench(const ParsedArgs& parsed)
{
    BenchPlan plan;
    plan.base = parsed.options;
    if (plan.base.bench.out.empty())
        throw InputError("--out DIR: bench needs an output folder");
    for (const Lever& l : levers::registry()) {
        if (!l.takes(Command::Bench) || levers::takesOneValue(l, Command::Bench))
            continue;
        std::vector<Value> values = valuesOf(parsed, l);
        if (l.name() == "--volume") {
            for (const auto& v : values)
                plan.volumes.push_back(v.text);
            if (plan.volumes.empty())
                plan.volumes.push_back(datasets::kDefaultVolumeSpec);
        } else if (l.name() == "--mode") {
            plan.modes = values;
        } else if (l.name() == "--slices") {
            plan.slices = values;
        } else if (l.name() == "--step") {
            plan.steps = values;
        } else if (l.name() == "--brick-size") {
            plan.brickSizes = values;
        } else if (!values.empty()) {
            (l.declaration().picture ? plan.picture : plan.rows).push_back({&l, values});
        }
    }
    return plan;
}

// Calls `visit` with one value of each lever, for every combination (the last lever fastest).
void forEachCombination(const std::vector<Sweep>& sweeps, const std::function<void(const std::vector<const Value*>&)>& visit)
{
    std::vector<std::size_t> at(sweeps.size(), 0);
    while (true) {
        std::vector<const Value*> combination;
        for (std::size_t i = 0; i < sweeps.size(); ++i)
            combination.push_back(&sweeps[i].values[at[i]]);
        visit(combination);
        std::size_t i = sweeps.size();
        while (i > 0 && ++at[i - 1] == sweeps[i - 1].values.size())
            at[--i] = 0;
        if (i == 0)
            return;
    }
}

std::size_t combinations(const std::vector<Sweep>& sweeps)
{
    std::size_t n = 1;
    for (const auto& s : sweeps)
        n *= s.values.size();
    return n;
}

// The levers that vary, as flags: what tells scenes (or rows) apart in the tables.
std::string varying(const std::vector<Sweep>& sweeps, const std::vector<const Value*>& values,
                    const std::set<std::string>& leaveOut = {})
{
    std::string text;
    for (std::size_t i = 0; i < sweeps.size(); ++i)
        if (sweeps[i].values.size() > 1 && !leaveOut.contains(sweeps[i].lever->name()))
            text += (text.empty() ? "" : " ") + sweeps[i].lever->name() + " " + values[i]->text;
    return text;
}

// Everything the reference's picture depends on: the value of every lever the registry marks as
// changing the picture, what the volume's file held (its size, range and default window, and a
// hash of its voxels and geometry: the same name and dims with other values is another picture),
// and the reference's step.
std::string pictureKey(const Options& picture, const core::Volume& volume, std::uint64_t contentHash,
                       renderer::SceneCache& data, double referenceStep)
{
    levers::Json key{{"key", 8}, {"reference-step", referenceStep}, {"content", bench::hexHash(std::to_string(contentHash))}};
    // A label layer's ids and table, by content: the same file names with other labels are
    // another picture.
    if (const core::LabelData* labels = data.labels()) {
        const auto& ids = labels->map.ids();
        std::string table;
        for (const core::Label& l : labels->table.labels())
            table += std::to_string(l.id) + l.name + std::to_string(l.colour.r) + std::to_string(l.colour.g) +
                     std::to_string(l.colour.b) + std::to_string(l.opacity) + ";";
        key["labels"] = {bench::hexHash(std::string(reinterpret_cast<const char*>(ids.data()), ids.size() * sizeof(ids[0]))),
                         bench::hexHash(table), labels->ofTheVolume};
    }
    // The overlays' voxels and geometry by content, as the volume's.
    for (std::size_t i = 0; i < data.overlayCount(); ++i)
        key["overlays"].push_back(bench::hexHash(std::to_string(core::contentHash(data.overlay(i).volume()))));
    const core::IntensityWindow& range = data.dataRange();
    const core::IntensityWindow& window = data.defaultWindow();
    key["volume"] = {volume.name(),       volume.dims().x, volume.dims().y, volume.dims().z, volume.spacing().x,
                     volume.spacing().y, volume.spacing().z, range.centre,  range.width,     window.centre,
                     window.width};
    for (const Lever& l : levers::registry())
        if (l.declaration().picture)
            key["levers"][l.key()] = l.toJson(picture);
    return key.dump();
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

// One volume's part of the run: its pictures, each with its reference, and their rows.
class VolumeBench {
public:
    VolumeBench(const BenchPlan& plan, const core::Volume& volume, const core::LabelData* labels,
                const std::vector<const core::Volume*>& overlays, const core::gl::GlInfo& gl,
                Progress& progress, std::vector<bench::Row>& rows, std::vector<bench::SceneFacts>& scenes,
                std::map<std::string, std::size_t>& refusals)
        : plan_(plan), volume_(volume), gl_(gl), progress_(progress), rows_(rows), scenes_(scenes), refusals_(refusals),
          data_(volume, labels, overlays), renderer_(volume), dir_(plan.base.bench.out), contentHash_(core::contentHash(volume))
    {
    }

    void run()
    {
        forEachCombination(plan_.picture, [&](const std::vector<const Value*>& pictureValues) { picture(pictureValues); });
    }

private:
    struct Picture {
        Options options;
        std::string sceneName;
        bench::SceneFacts* facts;
        core::Camera camera;
        bench::CachedReference reference;
    };

    void picture(const std::vector<const Value*>& pictureValues);
    bench::SceneFacts& factsOf(const std::string& sceneName, glm::ivec2 size);
    // One row: `brick` the brick size (null: none given, or the baseline), `unbricked` the
    // baseline's image where this row is compared with one. Returns the image, none where the
    // combination is refused.
    std::optional<core::Image> measureRow(const Picture& picture, const Options& withMode, const Value& samplingValue,
                                          const std::vector<const Value*>& rowValues, const Value* brick,
                                          const core::Image* unbricked);
    void fillRow(bench::Row& r, const Picture& picture, const FrameOptions& o, const core::Scene& scene,
                 renderer::FrameFacts& frameFacts, const core::Image* unbricked);

    const BenchPlan& plan_;
    const core::Volume& volume_;
    const core::gl::GlInfo& gl_;
    Progress& progress_;
    std::vector<bench::Row>& rows_;
    std::vector<bench::SceneFacts>& scenes_;
    std::map<std::string, std::size_t>& refusals_;  // one line per kind of combination refused
    renderer::SceneCache data_;
    renderer::Renderer renderer_;
    fs::path dir_;
    std::uint64_t contentHash_;  // of the voxels, for the reference cache's key
    std::map<std::pair<int, int>, std::pair<bench::Roofline, bench::Roofline>> rooflines_;  // per image size
    std::unique_ptr<core::gl::Framebuffer> target_;
};

bench::SceneFacts& VolumeBench::factsOf(const std::string& sceneName, glm::ivec2 size)
{
    auto facts = std::find_if(scenes_.begin(), scenes_.end(), [&](const auto& s) { return s.name == sceneName; });
    if (facts == scenes_.end()) {
        scenes_.push_back({sceneName, {}, {}, {}});
        facts = scenes_.end() - 1;
    }
    const auto sizeKey = std::pair(size.x, size.y);
    if (!rooflines_.contains(sizeKey)) {
        const int frames = plan_.base.frame.frames;
        const auto& texture = renderer_.textures().scalar3D();
        rooflines_[sizeKey] = {
            bench::measureSamplingRoofline(renderer_.programs(), texture, size, 128, frames, gl_.timerQueriesTrusted),
            bench::measureSlicingRoofline(renderer_.programs(), texture, size, 128, frames, gl_.timerQueriesTrusted)};
    }
    facts->ray = rooflines_[sizeKey].first;
    facts->slicing = rooflines_[sizeKey].second;
    return *facts;
}

void VolumeBench::picture(const std::vector<const Value*>& pictureValues)
{
    Picture p{plan_.base, "", nullptr, {}, {}};
    for (const Value* v : pictureValues)
        v->set(p.options);
    const FrameOptions& frame = p.options.frame;
    const std::string v = varying(plan_.picture, pictureValues, {"--azimuth"});
    p.sceneName = volume_.name() + (v.empty() ? v : " " + v);
    p.facts = &factsOf(p.sceneName, frame.size);

    // The reference of this picture, from the cache when it was rendered before.
    const double referenceStep = plan_.base.bench.referenceStep;
    renderer::Sampling referenceSampling;
    referenceSampling.step = referenceStep;
    const core::Scene referenceScene = renderer::buildScene(data_, renderer::Mode::Reference, frame.scene, referenceSampling);
    p.camera = frame.makeCamera(volume_);
    p.reference = bench::cachedReference(dir_ / "cache", pictureKey(p.options, volume_, contentHash_, data_, referenceStep), referenceScene,
                                         p.camera, frame.size, {referenceStep, reference::ReferenceSource::Grid});
    p.facts->referenceErrors.push_back({frame.camera.azimuth, p.reference.error});
    progress_.report(p.sceneName + " azimuth " + bench::fixed(frame.camera.azimuth, 1) + ": reference " +
                     (p.reference.fromCache ? "from the cache"
                                            : "rendered, own PSNR " + bench::psnrText(p.reference.error.psnr()) + " dB"));

    for (const Value& modeValue : plan_.modes) {
        Options withMode = p.options;
        modeValue.set(withMode);
        const bool bySlices = renderer::isSlicer(withMode.frame.mode) && !plan_.slices.empty();
        for (const Value& samplingValue : bySlices ? plan_.slices : plan_.steps)
            forEachCombination(plan_.rows, [&](const std::vector<const Value*>& rowValues) {
                const std::optional<core::Image> baseline = measureRow(p, withMode, samplingValue, rowValues, nullptr, nullptr);
                for (const Value& size : plan_.brickSizes)
                    measureRow(p, withMode, samplingValue, rowValues, &size, baseline ? &*baseline : nullptr);
            });
    }
}

std::optional<core::Image> VolumeBench::measureRow(const Picture& picture, const Options& withMode, const Value& samplingValue,
                                                   const std::vector<const Value*>& rowValues, const Value* brick,
                                                   const core::Image* unbricked)
{
    Options row = withMode;
    samplingValue.set(row);
    for (const Value* v : rowValues)
        v->set(row);
    if (brick)
        brick->set(row);
    const FrameOptions& o = row.frame;
    const Mode mode = o.mode;
    const bool bySlices = renderer::isSlicer(mode) && !plan_.slices.empty();
    bench::Row r;
    r.volume = volume_.name();
    r.scene = picture.sceneName;
    r.mode = std::string(renderer::toString(mode));
    r.compositing = levers::nameOf(o.scene.compositing);
    r.classification = o.scene.classification;
    r.settings = varying(plan_.rows, rowValues, {"--classification", "--render-scale"});
    if (brick)
        r.settings += (r.settings.empty() ? "" : " ") + std::string("--brick-size ") + brick->text;
    r.brickBaseline = !brick && !plan_.brickSizes.empty();
    r.azimuth = o.camera.azimuth;
    r.referenceRmse = picture.reference.error.rmse;
    r.sampling = (bySlices ? samplingValue.text + " slices" : "step " + bench::fixed(o.sampling.stepFor(mode), 3)) +
                 (o.sampling.renderScale.automatic || o.sampling.renderScale.fixed != 1.0 ? ", scale " + o.sampling.renderScale.label()
                                                                                          : "");
    const std::string what = picture.sceneName + " " + r.variant() + " " + r.sampling + " azimuth " + bench::fixed(r.azimuth, 1);
    // The row's own target: its size is the picture's, its format a row lever.
    if (!target_ || target_->size() != o.size || target_->format() != o.target)
        target_ = std::make_unique<core::gl::Framebuffer>(o.size, o.target);
    core::Scene scene;
    renderer::FrameFacts frameFacts;
    try {
        // Refused here (the combination) or by the first frame (too many planes).
        scene = renderer::buildScene(data_, mode, o.scene, o.sampling);
        frameFacts = renderer_.draw(mode, scene, picture.camera, o.sampling, *target_);
    } catch (const core::SceneError& e) {
        ++refusals_[r.mode + ": " + e.what()];  // one line per mode and reason
        progress_.report(what + ": refused");
        return std::nullopt;
    }
    fillRow(r, picture, o, scene, frameFacts, unbricked);
    const core::Image image = target_->read();
    if (plan_.base.bench.images) {
        r.image = "images/" + std::to_string(rows_.size()) + ".tif";
        core::writeFloatTiff(dir_ / r.image, image);
    }
    progress_.report(what + (r.renderScale != 1.0 ? " (scale " + bench::fixed(r.renderScale, 3) + ")" : "") + ": " +
                     bench::fixed(r.times.medianMs, 1) + " ms, PSNR " + bench::psnrText(r.claimedPsnr(), r.backed()) + " dB" +
                     (r.unbrickedRmse ? ", RMSE against unbricked " + bench::scientific(*r.unbrickedRmse) : ""));
    rows_.push_back(r);
    return image;
}

// The row's measurements, after the first frame (the warm-up): the timed frames, the profiled
// ones, a counted one, and the image's error.
void VolumeBench::fillRow(bench::Row& r, const Picture& picture, const FrameOptions& o, const core::Scene& scene,
                          renderer::FrameFacts& frameFacts, const core::Image* unbricked)
{
    const Mode mode = o.mode;
    const auto draw = [&] { return renderer_.draw(mode, scene, picture.camera, o.sampling, *target_); };
    r.times = core::gl::timeFrames(o.frames, gl_.timerQueriesTrusted, [&] { frameFacts = draw(); }, core::gl::WarmUp::None);
    profileStages(r, o.frames, [&] { draw(); }, renderer_);
    renderer_.setCountSamples(true);
    draw();
    renderer_.setCountSamples(false);
    const double samples = renderer_.lastSampleCount();
    r.slices = renderer::isSlicer(mode) ? frameFacts.slices : std::nullopt;
    r.step = frameFacts.step.value_or(0.0);
    r.renderScale = frameFacts.renderScale.value_or(1.0);
    const core::Image image = target_->read();
    r.error = core::compareImages(image, picture.reference.image);
    r.brickSize = frameFacts.brickSize;
    r.bricks = frameFacts.bricks;
    r.filter = frameFacts.filter ? (frameFacts.filter->exact ? "exact" : "hardware") : "";
    if (unbricked)
        r.unbrickedRmse = core::compareImages(image, *unbricked).rmse;
    r.earlyExit = o.sampling.earlyExit;
    r.cornrow = core::cornrowMeasure(image, picture.reference.image);
    r.samplesPerPixel = samples / (static_cast<double>(o.size.x) * o.size.y);
    r.samplesPerSecond = samples / (r.times.medianMs * 1e-3);
    r.rooflineFraction = r.samplesPerSecond / (mode == Mode::Ray ? picture.facts->ray : picture.facts->slicing).samplesPerSecond;
    r.textureBytes = renderer_.textures().bytesUploaded();
}

// Every lever's value or values, for the report.
std::vector<std::pair<std::string, std::vector<std::string>>> leverValues(const ParsedArgs& parsed)
{
    std::vector<std::pair<std::string, std::vector<std::string>>> levers;
    for (const Lever& l : levers::registry())
        if (l.takes(Command::Bench) && !levers::takesOneValue(l, Command::Bench) && l.name() != "--volume") {
            std::vector<std::string> values;
            for (const auto& v : valuesOf(parsed, l))
                values.push_back(v.text);
            if (values.empty())
                values.push_back(l.declaration().defaultText);
            levers.emplace_back(l.declaration().benchName.empty() ? l.name() : l.declaration().benchName, values);
        }
    // The frame's own layers, where given: each overlay with its settings, the label volume.
    for (const Lever& l : levers::registry())
        if (l.takes(Command::Bench) && l.declaration().single && l.declaration().scope == levers::Scope::Frame &&
            parsed.given.contains(l.name())) {
            std::vector<std::string> values;
            if (l.repeated()) {
                for (const auto& text : l.itemTexts(parsed.options))
                    values.push_back(text.value_or("(default)"));
            } else if (const auto text = l.text(parsed.options)) {
                values.push_back(*text);
            }
            if (!values.empty())
                levers.emplace_back(l.name(), values);
        }
    return levers;
}

// The run once its volumes are loaded and its folders made.
int runBenchInto(const BenchPlan& plan, const ParsedArgs& parsed, const std::vector<core::Volume>& volumes,
                 const std::vector<std::optional<core::LabelData>>& labels, const std::vector<core::Volume>& overlays,
                 Progress& progress)
{
    const fs::path dir(plan.base.bench.out);
    const auto context = core::gl::HeadlessContext::create();
    const core::gl::GlInfo& gl = context->info();
    std::vector<bench::Row> rows;
    std::vector<bench::SceneFacts> scenes;
    std::map<std::string, std::size_t> refusals;
    for (std::size_t i = 0; i < volumes.size(); ++i) {
        const core::Volume& volume = volumes[i];
        VolumeBench(plan, volume, labels[i] ? &*labels[i] : nullptr, pointersTo(overlays), gl, progress, rows, scenes, refusals)
            .run();
        volume.checkIntact();  // a mapped file that shrank under the run: its rows measured zeros
    }
    for (const auto& [why, count] : refusals)
        std::cerr << "bench: refused " << count << " row" << (count == 1 ? "" : "s") << ", " << why << "\n";
    if (rows.empty())
        throw InputError("no combination of the levers given can be rendered (see the refusals above)");

    const bench::RunFacts run{bench::machine(), gl, std::string(context->backend()), plan.base.frame.frames,
                              plan.base.bench.referenceStep, leverValues(parsed)};
    bench::writeResults(dir, rows, scenes, run, progress.elapsed());
    std::cerr << "bench: total " << bench::fixed(progress.elapsed(), 1) << " s\n";
    return 0;
}

}  // namespace

int runBench(const std::vector<std::string>& args)
{
    const ParsedArgs parsed = levers::parseArgs(Command::Bench, args);
    if (answeredHelp(parsed, Command::Bench))
        return 0;
    const BenchPlan plan = planBench(parsed);
    const fs::path dir(plan.base.bench.out);

    std::size_t samplings = 0;
    for (const auto& mode : plan.modes) {
        Options o;
        mode.set(o);
        samplings += renderer::isSlicer(o.frame.mode) && !plan.slices.empty() ? plan.slices.size() : plan.steps.size();
    }
    const std::size_t bricking = plan.brickSizes.empty() ? 1 : 1 + plan.brickSizes.size();
    const std::size_t pictures = plan.volumes.size() * combinations(plan.picture);
    const std::size_t timedRows = pictures * samplings * combinations(plan.rows) * bricking;
    if (timedRows > static_cast<std::size_t>(plan.base.bench.maxRows))
        throw InputError("bench: the levers given make " + std::to_string(timedRows) + " rows, more than --max-rows " +
                         std::to_string(plan.base.bench.maxRows) + " (say --max-rows " + std::to_string(timedRows) +
                         " to run them all; each takes its frames and its share of a reference)");
    Progress progress;
    progress.total = pictures + timedRows;

    // Everything is loaded first so that progress can count the work, and so that a volume
    // that does not load leaves no output folder behind. They stay loaded together: the memory
    // they take in all is checked as it grows, not each alone.
    std::vector<core::Volume> volumes;
    std::vector<std::optional<core::LabelData>> labels;  // each volume's label layer, where it has one
    std::uintmax_t heldBytes = 0;
    for (const auto& spec : plan.volumes) {
        volumes.push_back(datasets::loadVolume(spec, plan.base.frame.volumeFrame));
        labels.push_back(loadLabels(plan.base.frame, volumes.back()));
        heldBytes += volumes.back().mapped() ? 0 : volumes.back().byteSize();
        if (volumes.size() > 1)
            core::checkFitsMemory(spec + " with the " + std::to_string(volumes.size() - 1) + " volume" +
                                      (volumes.size() == 2 ? "" : "s") + " loaded before it",
                                  heldBytes);
    }
    // The overlays are the frame's, drawn with every volume.
    const std::vector<core::Volume> overlays = loadOverlays(plan.base.frame);
    std::error_code ec;
    // A run that fails (a full disk, a refused scene) takes away the folder it made, not one that
    // was there before (its cache holds earlier runs' references).
    const bool madeFolder = !fs::exists(dir, ec);
    fs::create_directories(dir / "cache", ec);
    if (plan.base.bench.images)
        fs::create_directories(dir / "images", ec);
    if (!fs::is_directory(dir / "cache", ec) || (plan.base.bench.images && !fs::is_directory(dir / "images", ec)))
        throw InputError(plan.base.bench.out + ": cannot create the output folder");
    try {
        return runBenchInto(plan, parsed, volumes, labels, overlays, progress);
    } catch (...) {
        if (madeFolder)
            fs::remove_all(dir, ec);
        throw;
    }
}

}  // namespace cornrow::app
