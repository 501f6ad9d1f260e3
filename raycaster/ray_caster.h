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
#include "core/gl/chunk_binders.h"
#include "core/gl/frame_passes.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/saturation_stencil.h"
#include "core/gl/scene_textures.h"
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


// One draw path: a frame is a list of passes (core/gl/frame_passes.h, the loop the slicers share).
// A volume in one texture is one pass, a full-screen triangle; a bricked volume a pass a visible
// brick, its owned box's back faces in visibility order with its textures bound, blended under
// the frame (MIP: the maximum). With early termination (DVR) or isosurfaces, a check marks the
// pixels that are done (opacity at the bound; a surface hit) before every n-th brick, over the
// rectangles of the bricks up to the next check, and their rays there are not cast.
class RayCaster : public core::gl::PassRenderer {
public:
    using PassRenderer::PassRenderer;

    // Clears `target` (or, for a bricked frame drawn in parts, goes on with it) and casts one ray
    // per pixel into it. Throws SceneError for what the ray caster cannot show (gradient display).
    void draw(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& settings,
              const core::gl::Framebuffer& target);

    // Samples per ray of the last counted draw, averaged over the pixels whose ray took any (so
    // the saving of early termination is visible).
    double meanSamplesPerRay() const;
    // All samples of the last counted draw (the sum over pixels).
    double lastSampleCount() const override;

private:
    // Where rays sample: the clip box, or skipping empty space the visible bricks' bounds, or
    // their faces rasterised into entry and exit points (the proxy).
    struct RaySpan {
        core::Box box;
        bool proxy = false;
    };
    RaySpan raySpan(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& settings);
    const core::gl::Program& program(const core::Scene& scene, const RayCastSettings& settings, bool proxy,
                                      const core::gl::ClassificationBinder& classification,
                                      const core::gl::ShadingBinder& shading, const core::gl::LabelBinder& labels, const core::gl::LayerBinder& layers);
    // The entry and exit points: the nearest front face and the farthest back face of the proxy.
    void drawEntryAndExit(const core::Camera& camera, glm::ivec2 size);
    // The colour target, and the sample counter when counting.
    core::gl::FramebufferName frameTarget(const core::gl::Framebuffer& target);
    void setUniforms(const core::gl::Program& caster, const core::Scene& scene, const core::Camera& camera,
                     const RayCastSettings& settings, const core::Box& rayBox, glm::ivec2 size);
    // The bricked frame's passes after the set-up: `framebuffer` is the frame's, onto `target`.
    void drawBricks(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& settings,
                    const core::gl::Program& caster, const core::gl::Framebuffer& target, GLuint framebuffer);
    // A brick's textures and the box it owns (the part of the ray it samples).
    void drawBrick(const core::Scene& scene, const core::gl::Program& caster, const core::BrickLayout& layout,
                   const core::Box& owned, const glm::ivec3& brick);

    // Entry and exit points (only when the brick proxy is drawn) and the per-pixel sample count
    // (only when counting), kept between frames of one size.
    std::unique_ptr<core::gl::Framebuffer> entry_, exit_, samples_;
    core::gl::SaturationStencil saturation_;  // bricked: the pixels that are done
    // The proxy of the last draw that skipped empty space, rebuilt when visibility or clip change:
    // its triangles wait in proxy_ until uploaded to proxyVertices_.
    unsigned proxyGeneration_ = 0;  // of the textures' EmptySpace it was built from
    std::vector<glm::vec3> proxy_;
    GLsizei proxyVertexCount_ = 0;
    core::gl::VertexArrayName proxyArray_ = core::gl::makeVertexArray();
    core::gl::BufferName proxyVertices_ = core::gl::makeBuffer();
    core::gl::VertexArrayName emptyArray_ = core::gl::makeVertexArray();
    core::gl::VertexArrayName brickArray_ = core::gl::makeVertexArray();
    core::gl::BufferName brickVertices_ = core::gl::makeBuffer();
};

}  // namespace cornrow::raycaster
