#pragma once
// Renderer: every mode behind one call, for `render`, `bench`, the viewer and the tests. It owns
// what the modes share for one volume (the compiled programs, the uploaded textures, the render
// scale's reduced target), so switching modes uploads nothing again. Needs a current GL context;
// the reference alone runs on the CPU.

#include "core/camera.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/reduced_resolution.h"
#include "core/gl/scene_textures.h"
#include "core/image.h"
#include "core/scene.h"
#include "raycaster/ray_caster.h"
#include "renderer/mode.h"
#include "renderer/sampling.h"
#include "slicer/slice_renderer.h"
#include "slicer/slice_view.h"

#include <optional>

namespace cornrow::renderer {

// What one frame did, for stats and bench rows: the slicers' planes, the distances, the scale.
struct FrameFacts {
    std::optional<int> slices;              // the slicers: planes across the clip box (1: the slice)
    std::optional<double> step;             // voxels: plane spacing or ray step
    std::optional<double> sampleDistance;   // voxels between samples along the central ray
    std::optional<double> renderScale;      // the GPU modes: the fraction of the image drawn
    std::optional<glm::ivec2> renderSize;
};

// The slicing method of a slicer mode.
slicer::SlicingMethod slicingMethod(Mode mode);

class Renderer {
public:
    explicit Renderer(const core::Volume& volume);

    // Clears `target` and draws one frame of a GPU mode into it (at the sampling's render scale,
    // upsampled). Throws SceneError for what the mode cannot draw.
    FrameFacts draw(Mode mode, const core::Scene& scene, const core::Camera& camera, const Sampling& sampling,
                    const core::gl::Framebuffer& target);
    // One frame of any mode as an image of the camera's size: the reference on the CPU, a GPU
    // mode through a target of `format`.
    core::Image render(Mode mode, const core::Scene& scene, const core::Camera& camera, const Sampling& sampling,
                       glm::ivec2 size, core::gl::ColorFormat format = core::gl::ColorFormat::RGBA32F);

    // Counting the samples of the following GPU draws (a stall each: outside timed frames).
    void setCountSamples(bool count);
    double lastSampleCount() const;       // all samples of the last counted draw
    double meanSamplesPerRay() const;     // ray: per pixel whose ray took any

    core::gl::SceneTextures& textures() { return textures_; }
    core::gl::ProgramCache& programs() { return programs_; }

private:
    core::gl::ProgramCache programs_;
    core::gl::SceneTextures textures_;
    slicer::SliceRenderer slicer_;
    raycaster::RayCaster caster_;
    slicer::SliceView sliceView_;
    core::gl::ReducedResolution reduced_;
    std::optional<Mode> counted_;  // the mode of the last counted draw
    bool countSamples_ = false;
};

}  // namespace cornrow::renderer
