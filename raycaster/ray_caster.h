#pragma once
// RayCaster: the single-pass GLSL ray caster, for comparison with the slicers on equal terms. Each
// pixel's ray runs from the near plane; its span in the clip box (shared with the slicer) is a
// slab test in the shader, so a camera inside the box just works. Skipping empty space (DVR), the
// span shrinks to the visible bricks' bounds, or comes from their outer faces rendered into float
// textures (Voreen's entry/exit points) where those hug the visible part tighter; the steps stay
// laid from the clip box, so the image is the one sampling everything gives. Classification and
// shading are the slicer's GLSL chunks, unchanged.
// Supports: DVR front to back with early ray termination, MIP, isosurfaces (first crossing
// refined by bisection, shaded), steps from 1/16 to 4 voxels (any positive step works), jitter,
// precomputed (RGB8, RGB16F) or on-the-fly gradients, post-classification or pre-integration (DVR:
// segments between the samples, shaders/common_preintegrate.glsl).

#include "core/bricks/brick_order.h"
#include "core/scene/camera.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/saturation_stencil.h"
#include "core/gl/scene_textures.h"
#include "core/gl/stage_clock.h"
#include "core/scene/scene.h"

#include <memory>

namespace cornrow::raycaster {

struct RayCastSettings {
    double step = 1.0;        // voxels of the smallest spacing
    bool jitter = false;
    double earlyExit = core::kDefaultEarlyExit;  // 1 disables early termination
    // DVR and MIP: rays sample only from the first to the last brick that can show along each
    // ray (DVR: the classifier can make it visible; MIP: the window leaves it above 0;
    // core/bricks/brick_ranges.h, raycaster/brick_proxy.h).
    bool skipEmptySpace = true;
    // Bricked (core/bricks/brick_layout.h): voxels a brick owns along each edge, or 0 for the volume in
    // one texture. Each visible brick is one pass, front to back, with the same samples.
    int brickSize = 0;
    core::BrickSpan span = {};  // bricked: which bricks this call draws (all, by default)
};

// The apron bricks need for these settings: a voxel for trilinear interpolation, one more for
// central differences in the shader, and a step more where a ray reads the sample before the
// brick's first (pre-integration's front, the isosurface's bracket).
int brickApron(const core::Scene& scene, const RayCastSettings& settings);


class RayCaster {
public:
    RayCaster(core::gl::ProgramCache& programs, core::gl::SceneTextures& textures)
        : programs_(programs), textures_(textures)
    {
    }

    // Clears `target` and casts one ray per pixel into it. Throws SceneError for what the ray
    // caster cannot show (gradient display).
    void draw(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& settings,
              const core::gl::Framebuffer& target);

    // Counts the samples each ray takes in the following draws, into a second target read back
    // by the functions below (a write a pixel, and a stall to read: use it outside timed frames).
    void setCountSamples(bool count) { countSamples_ = count; }
    // Books the following draws' stages to `clock` (null: none), for the bench's profiled frames.
    void setStageClock(core::gl::StageClock* clock) { clock_ = clock; }
    // Samples per ray of the last counted draw, averaged over the pixels whose ray took any (so
    // the saving of early termination is visible).
    double meanSamplesPerRay() const;
    // All samples of the last counted draw (the sum over pixels).
    double totalSamples() const;
    // The bricks of the last draw (both 0 where it was not bricked).
    core::BrickCount lastBricks() const { return bricks_; }

private:
    // The bricked frame: each visible brick's owned box, drawn as its back faces in visibility
    // order with its textures bound, blended under the frame (MIP: the maximum).
    // With early termination (DVR) or isosurfaces, a pass marks the pixels that are done (opacity
    // at the bound; a surface hit) before every n-th brick (n: one while there are few, so that a
    // frame takes at most about 32 passes), over the rectangles of the bricks up to the next
    // pass, and their rays there are not cast. `framebuffer` is the frame's, onto `target`.
    void drawBricks(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& settings,
                    const core::gl::Program& caster, const core::gl::Framebuffer& target, GLuint framebuffer);
    // Entry and exit points (only when the brick proxy is drawn) and the per-pixel sample count
    // (only when counting), kept between frames of one size.
    std::unique_ptr<core::gl::Framebuffer> entry_, exit_, samples_;
    bool countSamples_ = false;
    core::gl::StageClock* clock_ = nullptr;
    core::BrickCount bricks_;
    core::gl::SaturationStencil saturation_;  // bricked: the pixels that are done
    // The proxy of the last draw that skipped empty space, rebuilt when visibility or clip change:
    // its triangles wait in proxy_ until uploaded to proxyVertices_.
    unsigned proxyGeneration_ = 0;  // of the textures' EmptySpace it was built from
    std::vector<glm::vec3> proxy_;
    GLsizei proxyVertexCount_ = 0;
    core::gl::ProgramCache& programs_;
    core::gl::SceneTextures& textures_;
    core::gl::VertexArrayName proxyArray_ = core::gl::makeVertexArray();
    core::gl::BufferName proxyVertices_ = core::gl::makeBuffer();
    core::gl::VertexArrayName emptyArray_ = core::gl::makeVertexArray();
    core::gl::VertexArrayName brickArray_ = core::gl::makeVertexArray();
    core::gl::BufferName brickVertices_ = core::gl::makeBuffer();
};

}  // namespace cornrow::raycaster
