#pragma once
// Renderer: every mode behind one call, for `render`, `bench`, the viewer and the tests. It owns
// what the modes share for one volume (the compiled programs, the uploaded textures, the render
// scale's reduced target), so switching modes uploads nothing again. The GPU modes need a current
// GL context, made before their first frame; the reference runs on the CPU without one.

#include "core/scene/camera.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/reduced_resolution.h"
#include "core/gl/scene_textures.h"
#include "core/image/image.h"
#include "core/scene/scene.h"
#include "raycaster/ray_caster.h"
#include "renderer/mode.h"
#include "renderer/sampling.h"
#include "slicer/slice_renderer.h"
#include "slicer/slice_view.h"

#include <memory>
#include <optional>

namespace cornrow::renderer {

// What one frame did, for stats and bench rows: the slicers' planes, the distances, the scale.
struct FrameFacts {
    std::optional<int> slices;              // the slicers: planes across the clip box (1: the slice)
    std::optional<double> step;             // voxels: plane spacing or ray step
    std::optional<double> sampleDistance;   // voxels between samples along the central ray
    std::optional<double> renderScale;      // the GPU modes: the fraction of the image drawn
    std::optional<glm::ivec2> renderSize;
    std::optional<int> brickSize;           // bricked frames: voxels a brick owns an edge
    core::BrickCount bricks;                // bricked frames: the bricks drawn, of all
    std::optional<core::FilterChoice> filter;  // the GPU volume modes: the scalar's interpolation
};

// The slicing method of a slicer mode.
slicer::SlicingMethod slicingMethod(Mode mode);

// Mode::Slice: the plane `sampling` names, through this volume (its orientation and extent).
core::SliceFrame sliceFrameFor(const core::Volume& volume, const Sampling& sampling);

class Renderer {
public:
    explicit Renderer(const core::Volume& volume);

    // Clears `target` and draws one frame of a GPU mode into it (at the sampling's render scale,
    // upsampled). Throws SceneError for what the mode cannot draw. A bricked frame may be drawn
    // in parts (`span`; facts.bricks says where the next goes on, and done()): a part after the
    // first keeps what `target` holds and adds to it. An unbricked frame is always whole.
    FrameFacts draw(Mode mode, const core::Scene& scene, const core::Camera& camera, const Sampling& sampling,
                    const core::gl::Framebuffer& target, core::BrickSpan span = {});
    // One frame of any mode as an image of the camera's size: the reference on the CPU, a GPU
    // mode through a target of `format`.
    core::Image render(Mode mode, const core::Scene& scene, const core::Camera& camera, const Sampling& sampling,
                       glm::ivec2 size, core::gl::ColorFormat format = core::gl::ColorFormat::RGBA32F);

    // Counting the samples of the following GPU draws (a stall each: outside timed frames).
    void setCountSamples(bool count);
    // Books the following GPU draws' stages to `clock` (null: none): the bench's profiled frames.
    void setStageClock(core::gl::StageClock* clock);
    double lastSampleCount() const;       // all samples of the last counted draw
    double meanSamplesPerRay() const;     // ray: per pixel whose ray took any

    // The GPU side (made on first use: it needs the context).
    core::gl::SceneTextures& textures() { return gpu().textures; }
    core::gl::ProgramCache& programs() { return gpu().programs; }

    // The bricking a frame of `mode` gets (0: the volume in one texture): the sampling's
    // --brick-size, else kDefaultBrickSize for a volume beyond GL_MAX_3D_TEXTURE_SIZE or one
    // whose textures exceed the budget. Sets the textures' budget. Throws InputError for a budget
    // smaller than one brick, SceneError for a mode that cannot draw bricks.
    int brickSizeFor(Mode mode, const core::Scene& scene, const Sampling& sampling);

private:
    struct Gpu {
        explicit Gpu(const core::Volume& volume);
        int max3DTextureSize = 0;
        std::optional<std::size_t> reportedMemory;  // the driver's, when it says
        core::gl::ProgramCache programs;
        core::gl::SceneTextures textures;
        slicer::SliceRenderer slicer;
        raycaster::RayCaster caster;
        slicer::SliceView sliceView;
        core::gl::ReducedResolution reduced;
    };
    Gpu& gpu();

    const core::Volume& volume_;
    std::unique_ptr<Gpu> gpu_;
    std::optional<Mode> counted_;  // the mode of the last counted draw
    bool countSamples_ = false;
    core::gl::StageClock* clock_ = nullptr;
};

}  // namespace cornrow::renderer
