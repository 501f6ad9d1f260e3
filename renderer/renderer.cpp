#include "renderer/renderer.h"

#include "core/error.h"
#include "reference/reference_renderer.h"

namespace cornrow::renderer {

slicer::SlicingMethod slicingMethod(Mode mode)
{
    switch (mode) {
    case Mode::Axis2D: return slicer::SlicingMethod::Axis2D;
    case Mode::Axis3D: return slicer::SlicingMethod::Axis3D;
    case Mode::View: return slicer::SlicingMethod::ViewAligned;
    default: throw core::InternalError(std::string(toString(mode)) + " is not a slicer");
    }
}

Renderer::Renderer(const core::Volume& volume)
    : textures_(volume), slicer_(programs_, textures_), caster_(programs_, textures_), sliceView_(programs_)
{
}

FrameFacts Renderer::draw(Mode mode, const core::Scene& scene, const core::Camera& camera, const Sampling& s,
                          const core::gl::Framebuffer& target)
{
    FrameFacts facts;
    if (mode == Mode::Reference)
        throw core::InternalError("the reference renders on the CPU: Renderer::render");
    if (mode == Mode::Slice) {
        sliceView_.draw(textures_.scalar3D(), scene.volume->extent(), {s.sliceAxis, s.slicePosition, scene.classifier.window},
                        target);
        facts.slices = 1;
        return facts;
    }
    const double scale = s.renderScale.resolve(camera, scene.worldClipBox(), scene.classifier.referenceDistance, target.size());
    facts.renderScale = scale;
    facts.renderSize = core::gl::reducedSize(target.size(), scale);
    if (mode == Mode::Ray) {
        const raycaster::RayCastSettings settings{s.stepFor(mode), s.jitter, s.earlyExit, s.skipEmptySpace};
        reduced_.render(target, scale, [&](const auto& into) { caster_.draw(scene, camera, settings, into); });
        facts.step = facts.sampleDistance = settings.step;
    } else {
        const slicer::SlicingSettings settings{slicingMethod(mode), s.slices,
                                               s.slices ? std::nullopt : std::optional<double>(s.stepFor(mode)),
                                               s.skipEmptySpace};
        slicer::SlicePlan plan;
        reduced_.render(target, scale, [&](const auto& into) { plan = slicer_.draw(scene, camera, settings, into); });
        facts.slices = plan.count();
        facts.step = plan.step();
        facts.sampleDistance = plan.sampleDistance(camera.forward);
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
    slicer_.setCountSamples(count);
    caster_.setCountSamples(count);
}

double Renderer::lastSampleCount() const
{
    if (!counted_)
        return 0.0;
    return *counted_ == Mode::Ray ? caster_.totalSamples() : static_cast<double>(slicer_.lastSampleCount());
}

double Renderer::meanSamplesPerRay() const
{
    return counted_ == Mode::Ray ? caster_.meanSamplesPerRay() : 0.0;
}

}  // namespace cornrow::renderer
