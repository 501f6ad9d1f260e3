#pragma once
// SliceRenderer: object-order texture slicing. Axis-aligned planes through three stacks of 2D
// textures (axis2d, the classic method, with optional blended intermediate slices), axis-aligned
// planes through the 3D texture (axis3d), or view-aligned planes through it (view), all drawn in
// one call, front to back, into the caller's float framebuffer.
// Supports: DVR (the under operator: dst += (1 - dst.a) src, premultiplied) with per-fragment
// opacity correction for the real distance between planes along each ray, MIP (max blending of
// the windowed value), Blinn-Phong lighting and gradient display from precomputed gradient
// textures (RGB8 or RGB16F), any clip box, empty-space skipping (the planes are cut to the bounds
// of the bricks that can show: DVR, those the classifier can make visible; MIP, those the window
// leaves above 0; axis-aligned ones to their brick layer's visible rectangles; view-aligned
// fragments in front of the visible bricks fail a depth test, and behind them, in DVR, the
// saturation passes mark them done), early termination (DVR), pre-integrated classification (DVR: a fragment
// classifies the segment to the next plane; the clip box's entry faces own the stretch to the
// first plane), bricked volumes (SlicingSettings::brickSize: each visible brick, in visibility
// order, draws the unbricked triangles that reach it and keeps the fragments in its part, so the
// image is the unbricked one). Leaves out: isosurfaces (the ray caster's),
// on-the-fly gradients.

#include "core/bricks/brick_order.h"
#include "core/scene/camera.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/saturation_stencil.h"
#include "core/gl/scene_textures.h"
#include "core/gl/stage_clock.h"
#include "core/scene/scene.h"
#include "slicer/slice_plan.h"

#include <optional>

namespace cornrow::slicer {

class SliceRenderer {
public:
    SliceRenderer(core::gl::ProgramCache& programs, core::gl::SceneTextures& textures)
        : programs_(programs), textures_(textures)
    {
    }

    // Clears `target` and composites the slices into it. Throws SceneError for settings the
    // slicer cannot render (isosurfaces, too many planes).
    SlicePlan draw(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                   const core::gl::Framebuffer& target);

    // Counts the fragments (samples) of the following draws with an occlusion query. The count
    // is read back at the end of each draw, which stalls: use it outside timed frames.
    void setCountSamples(bool count) { countSamples_ = count; }
    // Books the following draws' stages to `clock` (null: none), for the bench's profiled frames.
    void setStageClock(core::gl::StageClock* clock) { clock_ = clock; }
    std::uint64_t lastSampleCount() const { return samples_; }
    // The bricks of the last draw (both 0 where it was not bricked).
    core::BrickCount lastBricks() const { return bricks_; }

private:
    // Early termination and empty-space skipping by depth: the depth-stencil buffer beside the
    // target's colour (saturation_), and a one-channel float target of that size for the
    // farthest visible offsets (farthest_).
    void prepareDepthStencil(const core::gl::Framebuffer& target);
    // View-aligned empty space, into saturation_.composite() (left bound): the depth of the visible bricks'
    // nearest camera-facing faces (`nearest`, vertices of the bound buffer), and with `farthest`
    // the largest offset along the planes' normal of their away-facing ones into farthest_.
    struct FaceRange {
        GLint first;
        GLsizei count;
    };
    void drawVisibleFaces(const core::Camera& camera, const SlicePlan& plan, const core::Box& box, FaceRange nearest,
                          std::optional<FaceRange> farthest, const core::gl::Framebuffer& target);
    // `nextPlane` (view-aligned planes skipping empty space): also mark the pixels whose farthest
    // visible offset (farthest_) lies before it.
    void markSaturated(const core::gl::Program& saturated, const core::gl::Framebuffer& target, float earlyExit,
                       const glm::ivec4& scissor, std::optional<float> nextPlane);

    // Bricked (SlicingSettings::brickSize): each visible brick's part of the planes, in
    // visibility order, with its own textures; `programs` as draw() set them up; with `nearest`
    // (view-aligned, skipping empty space) the fragments in front of the visible bricks' nearest
    // face fail the depth test, as unbricked.
    struct BrickPrograms {
        const core::gl::Program& planes;
        const core::gl::Program& interior;  // KNOWN_LENGTH (and PRECLASSIFIED) for interior polygons
    };
    void drawBricks(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                    const SlicePlan& plan, BrickPrograms programs, const std::vector<glm::vec3>& vertices,
                    GLsizei entryVertices, const core::EmptySpace* empty, std::optional<FaceRange> nearest,
                    const core::gl::Framebuffer& target);

    bool countSamples_ = false;
    core::gl::StageClock* clock_ = nullptr;
    core::gl::SaturationStencil saturation_;
    core::gl::TextureName farthestTexture_;  // R32F: the farthest visible offset along the normal
    core::gl::FramebufferName farthest_;
    core::gl::VertexArrayName emptyArray_ = core::gl::makeVertexArray();
    std::uint64_t samples_ = 0;
    core::BrickCount bricks_;
    core::gl::ProgramCache& programs_;
    core::gl::SceneTextures& textures_;
    core::gl::VertexArrayName vertexArray_ = core::gl::makeVertexArray();
    core::gl::BufferName vertices_ = core::gl::makeBuffer();
};

}  // namespace cornrow::slicer
