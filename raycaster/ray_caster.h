#pragma once
// RayCaster: the single-pass GLSL ray caster, for comparison with the slicers on equal terms. Ray
// entry and exit points come from the clip box's front and back faces rendered into float
// textures (Voreen's entry/exit points), so the clip box shared with the slicer just works; where
// the camera is inside the box, rays start at the near plane. Rays parallel to a face need no
// division. Classification and shading are the slicer's GLSL chunks, unchanged.
// Supports: DVR front to back with early ray termination, MIP, isosurfaces (first crossing
// refined by bisection, shaded), steps from 1/16 to 4 voxels (any positive step works), jitter,
// precomputed (RGB8, RGB16F) or on-the-fly gradients, empty-space skipping by proxy geometry
// (the faces of the visible bricks). Leaves out: pre-integration.

#include "core/camera.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/scene_textures.h"
#include "core/scene.h"

#include <memory>

namespace cornrow::raycaster {

struct RayCastSettings {
    double step = 1.0;        // voxels of the smallest spacing
    bool jitter = false;
    double earlyExit = core::kDefaultEarlyExit;  // 1 disables early termination
    bool onTheFlyGradients = false;
    // DVR: rays start at the first brick the classifier can make visible and end after the last
    // (raycaster/brick_proxy.h); off, or with the camera at or inside the clip box, the box's faces.
    bool skipEmptySpace = true;
};


class RayCaster {
public:
    RayCaster(core::gl::ProgramCache& programs, core::gl::SceneTextures& textures)
        : programs_(programs), textures_(textures)
    {
    }

    // Clears `target` and casts one ray per pixel into it. Throws InputError for what the ray
    // caster cannot show (gradient display).
    void draw(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& settings,
              const core::gl::Framebuffer& target);

    // Samples per ray of the last draw, averaged over the pixels whose ray meets the box (so the
    // saving of early termination is visible). Reads back from the GPU: call outside timing.
    double meanSamplesPerRay() const;
    // All samples of the last draw (the sum over pixels). Reads back from the GPU.
    double totalSamples() const;

private:
    // Entry points, exit points and the per-pixel sample count, kept between frames of one size.
    std::unique_ptr<core::gl::Framebuffer> entry_, exit_, samples_;
    // The proxy of the last draw that skipped empty space, rebuilt when visibility or clip change.
    std::vector<bool> proxyVisible_;
    core::Box proxyClip_;
    std::vector<glm::vec3> proxy_;
    core::gl::ProgramCache& programs_;
    core::gl::SceneTextures& textures_;
    core::gl::VertexArrayName boxArray_ = core::gl::makeVertexArray();
    core::gl::BufferName boxVertices_ = core::gl::makeBuffer();
    core::gl::VertexArrayName emptyArray_ = core::gl::makeVertexArray();
};

}  // namespace cornrow::raycaster
