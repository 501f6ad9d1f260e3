#include "renderer/renderer.h"

#include "core/error.h"
#include "core/gl/gl_info.h"

#include <cmath>
#include "reference/reference_renderer.h"

namespace cornrow::renderer {

slicer::SlicingMethod slicingMethod(Mode mode)
{
    switch (mode) {
    case Mode::Axis2D: return slicer::SlicingMethod::Axis2D;
    case Mode::Axis3D: return slicer::SlicingMethod::Axis3D;
    case Mode::ViewAligned: return slicer::SlicingMethod::ViewAligned;
    default: throw core::InternalError(std::string(toString(mode)) + " is not a slicer");
    }
}

Renderer::Gpu::Gpu(const core::Volume& volume)
    : textures(volume), slicer(programs, textures), caster(programs, textures), sliceView(programs), reduced(programs)
{
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3DTextureSize);
    reportedMemory = core::gl::reportedTextureMemory();
}

namespace {

std::string mib(std::size_t bytes)
{
    const double m = static_cast<double>(bytes) / (1 << 20);
    char text[32];
    std::snprintf(text, sizeof text, m < 10 ? "%.2f" : "%.0f", m);
    return text;
}

}  // namespace

int Renderer::brickSizeFor(Mode mode, const core::Scene& scene, const Sampling& s)
{
    Gpu& g = gpu();
    // The driver's memory less a quarter for targets and tables, or the stated default.
    const std::size_t budget = s.bricking.gpuBudgetMiB ? static_cast<std::size_t>(*s.bricking.gpuBudgetMiB * (1 << 20))
                               : g.reportedMemory ? *g.reportedMemory / 4 * 3
                                                  : static_cast<std::size_t>(Bricking::kDefaultGpuBudgetMiB * (1 << 20));
    g.textures.setGpuBudget(budget);
    const core::Volume& volume = *scene.volume;
    const std::optional<core::GradientPacking> gradients =
        scene.needsGradients() && !scene.gradientsOnTheFly ? std::optional(scene.gradientPacking) : std::nullopt;
    int size = s.bricking.size.value_or(0);
    std::string why = "--brick-size " + std::to_string(size);
    if (!s.bricking.size && mode != Mode::Slice) {
        const glm::ivec3 d = volume.dims();
        const core::GpuMemoryEstimate whole = core::estimateGpuMemory(volume);
        const std::size_t bytes = (mode == Mode::Axis2D ? whole.stacks2D : whole.scalar3D) +
                                  (!gradients ? 0 : *gradients == core::GradientPacking::Rgb8 ? whole.gradientRgb8 : whole.gradientRgb16f);
        const std::string dims = std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
        if (std::max({d.x, d.y, d.z}) > g.max3DTextureSize)
            why = "dims " + dims + " exceed GL_MAX_3D_TEXTURE_SIZE " + std::to_string(g.max3DTextureSize);
        else if (gradients && scene.gradients && !scene.gradients->whole())
            why = "its gradient volume does not fit memory";  // made brick by brick
        else if (bytes > budget)
            why = "its textures (" + mib(bytes) + " MiB) exceed --gpu-budget " + mib(budget) + " MiB";
        else
            return 0;
        size = Bricking::kDefaultSize;
    }
    if (size == 0)
        return 0;
    // The slicers' apron is the view's (slicer::sliceApron); pre-integrated, the usual one is
    // checked here: a segment to the next plane at a cosine of 1/4 or more.
    const double step = s.slices ? 1.0 : s.stepFor(mode);
    const int apron = mode == Mode::Ray ? raycaster::brickApron(scene, {.step = step})
                      : scene.classifier.classification == core::Classification::Preintegrated
                          ? 1 + static_cast<int>(std::ceil(4.0 * step - 1e-9))
                          : 1;
    const core::BrickLayout layout = core::BrickLayout::make(volume.dims(), size, apron);
    const std::size_t brick = g.textures.brickBytes(layout, gradients);
    if (brick > budget)
        throw core::InputError("--gpu-budget " + mib(budget) + " MiB: smaller than one brick's textures (" + mib(brick) +
                               " MiB at --brick-size " + std::to_string(size) + ")");
    if (scene.labels)
        throw core::SceneError({core::Setting::Labels}, why + ": this frame would be bricked, and a label layer is drawn over "
                                                             "the volume in one texture only");
    if (scene.layered())
        throw core::SceneError({scene.layerSetting()},
                               why + ": this frame would be bricked, and overlays and gradient classification are drawn "
                                     "over the volume in one texture only");
    return size;
}

Renderer::Renderer(const core::Volume& volume) : volume_(volume) {}

Renderer::Gpu& Renderer::gpu()
{
    if (!gpu_) {
        gpu_ = std::make_unique<Gpu>(volume_);
        gpu_->slicer.setCountSamples(countSamples_);
        gpu_->caster.setCountSamples(countSamples_);
        gpu_->slicer.setStageClock(clock_);
        gpu_->caster.setStageClock(clock_);
    }
    return *gpu_;
}

core::SliceFrame sliceFrameFor(const core::Volume& volume, const Sampling& s)
{
    return core::sliceFrame(volume.boxAxes().axes, volume.extent(), s.slice.plane, s.slice.position, s.slice.convention);
}

FrameFacts Renderer::draw(Mode mode, const core::Scene& scene, const core::Camera& camera, const Sampling& s,
                          const core::gl::Framebuffer& target, core::BrickSpan span)
{
    FrameFacts facts;
    if (mode == Mode::Reference)
        throw core::InternalError("the reference renders on the CPU: Renderer::render");
    Gpu& g = gpu();
    if (mode == Mode::Slice) {
        g.sliceView.draw(g.textures, {sliceFrameFor(*scene.volume, s), scene.classifier.window, scene.labels, &scene.overlays},
                         target);
        facts.slices = 1;
        return facts;
    }
    const double scale = s.renderScale.resolve(camera, scene.worldClipBox(), scene.classifier.referenceDistance, target.size());
    facts.renderScale = scale;
    facts.renderSize = core::gl::reducedSize(target.size(), scale);
    facts.filter = core::chooseFilter(scene, g.textures.textureMapping());  // as the renderers' ClassificationBinder
    const int brickSize = brickSizeFor(mode, scene, s);
    if (brickSize > 0)
        facts.brickSize = brickSize;
    if (mode == Mode::Ray) {
        const raycaster::RayCastSettings settings{s.stepFor(mode), s.jitter, s.earlyExit, s.skipEmptySpace, brickSize, span};
        g.reduced.render(target, scale, [&](const auto& into) { g.caster.draw(scene, camera, settings, into); }, clock_);
        facts.step = facts.sampleDistance = settings.step;
        facts.bricks = g.caster.lastBricks();
    } else {
        // Without a step the plan's own default: one plane per voxel layer along the axis
        // (axis-aligned), one voxel apart (view-aligned).
        const slicer::SlicingSettings settings{slicingMethod(mode), s.slices, s.slices ? std::nullopt : s.step,
                                               s.skipEmptySpace, s.earlyExit, brickSize, span};
        slicer::SlicePlan plan;
        g.reduced.render(target, scale, [&](const auto& into) { plan = g.slicer.draw(scene, camera, settings, into); }, clock_);
        facts.slices = plan.count();
        facts.step = plan.step();
        facts.sampleDistance = plan.sampleDistance(camera.forward);
        facts.bricks = g.slicer.lastBricks();
    }
    counted_ = countSamples_ ? std::optional<Mode>(mode) : std::nullopt;
    return facts;
}

core::Image Renderer::render(Mode mode, const core::Scene& scene, const core::Camera& camera, const Sampling& s,
                             glm::ivec2 size, core::gl::ColorFormat format)
{
    if (mode == Mode::Reference)
        return reference::renderReference(scene, camera, size, {s.stepFor(mode), s.referenceSource});
    const core::gl::Framebuffer target(size, format);
    draw(mode, scene, camera, s, target);
    return target.read();
}

void Renderer::setCountSamples(bool count)
{
    countSamples_ = count;
    if (gpu_) {
        gpu_->slicer.setCountSamples(count);
        gpu_->caster.setCountSamples(count);
    }
}

void Renderer::setStageClock(core::gl::StageClock* clock)
{
    clock_ = clock;
    if (gpu_) {
        gpu_->slicer.setStageClock(clock);
        gpu_->caster.setStageClock(clock);
    }
}

double Renderer::lastSampleCount() const
{
    if (!counted_ || !gpu_)
        return 0.0;
    return *counted_ == Mode::Ray ? gpu_->caster.lastSampleCount() : gpu_->slicer.lastSampleCount();
}

double Renderer::meanSamplesPerRay() const
{
    return counted_ == Mode::Ray && gpu_ ? gpu_->caster.meanSamplesPerRay() : 0.0;
}

}  // namespace cornrow::renderer
