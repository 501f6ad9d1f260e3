#pragma once
// SliceRenderer: object-order texture slicing. Axis-aligned planes through three stacks of 2D
// textures (axis2d, the classic method, with optional blended intermediate slices), axis-aligned
// planes through the 3D texture (axis3d), or view-aligned planes through it (view), front to back,
// into the caller's float framebuffer.
// Supports: DVR (the under operator: dst += (1 - dst.a) src, premultiplied) with per-fragment
// opacity correction for the real distance between planes along each ray, MIP (max blending of
// the windowed value), Blinn-Phong lighting and gradient display from precomputed gradient
// textures (RGB8 or RGB16F), any clip box, empty-space skipping (the planes are cut to the bounds
// of the bricks that can show: DVR, those the classifier can make visible; MIP, those the window
// leaves above 0; axis-aligned ones to their brick layer's visible rectangles; view-aligned
// fragments in front of the visible bricks fail a depth test, and behind them, in DVR, the
// saturation passes mark them done), early termination (DVR), pre-integrated classification
// (DVR: a fragment classifies the segment to the next plane; the clip box's entry faces own the
// stretch to the first plane), bricked volumes.
// Leaves out: isosurfaces (the ray caster's), on-the-fly gradients.
//
// One draw path. A frame is a list of passes (core/gl/frame_passes.h): a volume in one texture is
// one brick, its planes drawn in batches with an early-termination check between them; a bricked
// volume draws each visible brick in visibility order, its own textures bound, each of its planes
// within the screen rectangle of that plane's part of the brick. A brick draws the unbricked
// frame's own plane triangles and keeps the fragments whose position lies in its part, half-open:
// every fragment is the unbricked one, at the same interpolated position, and belongs to exactly
// one brick (cut to the brick instead, the cut edges snap to the rasteriser's grid on their own
// and single pixels come out a sample off).

#include "core/bricks/brick_order.h"
#include "core/scene/camera.h"
#include "core/gl/frame_passes.h"
#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/saturation_stencil.h"
#include "core/gl/scene_textures.h"
#include "core/scene/scene.h"
#include "slicer/slice_plan.h"

#include <optional>

namespace cornrow::slicer {

class SliceRenderer : public core::gl::PassRenderer {
public:
    using PassRenderer::PassRenderer;

    // Clears `target` (or, for a bricked frame drawn in parts, goes on with it) and composites the
    // slices into it. Throws SceneError for settings the slicer cannot render (isosurfaces, too
    // many planes).
    SlicePlan draw(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                   const core::gl::Framebuffer& target);

    double lastSampleCount() const override { return static_cast<double>(samples_); }

private:
    // The two programs a frame draws its planes with: with the slab test, and without it for the
    // polygons far from the clip box's faces (`interior`, the same program where there are none).
    struct Programs {
        const core::gl::Program* planes;
        const core::gl::Program* interior;
    };
    // A range of the vertex buffer drawn with one program, within a screen rectangle where given.
    struct Run {
        const core::gl::Program* program;
        GLint first;
        GLsizei count;
        std::optional<glm::ivec4> scissor;
    };
    // One pass of a frame: a brick (none: the whole volume, bound once), the rectangle the
    // saturation check before it covers, and its draws.
    struct Pass {
        std::optional<core::BrickPart> brick;
        glm::ivec4 checked{0};
        std::optional<float> nextPlane;  // the check also marks pixels whose farthest visible face lies before this
        std::vector<Run> entry, runs;
    };
    // Where the frame's geometry lies in the vertex buffer: the entry faces (pre-integration),
    // each polygon's first vertex and program, the visible bricks' near and far faces.
    struct Geometry {
        std::vector<glm::vec3> vertices;
        GLsizei entryVertices = 0;
        std::vector<GLint> starts;  // a fan of n vertices is n - 2 triangles
        std::vector<const core::gl::Program*> programOf;
        GLint nearFirst = 0;
        GLsizei nearCount = 0, farCount = 0;
    };
    // What the frame's passes share.
    struct Frame {
        const core::Scene& scene;
        const core::Camera& camera;
        const SlicingSettings& settings;
        const SlicePlan& plan;
        const core::gl::Framebuffer& target;
        Programs programs;
        Geometry geometry;
        bool depthSkip = false;  // view-aligned empty space skipped by depth
        bool checks = false;     // early termination: a saturation check between passes
        std::optional<core::BrickLayout> layout;  // bricked
    };

    // The programs of the frame, their uniforms set and the chunks' textures bound.
    Programs setUpPrograms(const core::Scene& scene, const core::Camera& camera, const SlicePlan& plan, bool bricked);
    Geometry geometryOf(const core::Camera& camera, const SlicePlan& plan, Programs programs, const core::EmptySpace* empty,
                        bool depthSkip, bool farFaces);
    // The passes of a frame in one texture: batches of planes, a check between them.
    std::vector<Pass> batches(const Frame& frame) const;
    // The passes of a bricked frame: each visible brick's share of the planes.
    std::vector<Pass> brickPasses(const Frame& frame, const core::EmptySpace* empty);
    // Clears the target (a new frame) or keeps it, with the depth-stencil buffer where checks or
    // the depth skip need it, and draws the visible bricks' faces' depth (and farthest offsets).
    void beginFrame(const Frame& frame, bool newFrame);
    void drawPass(const Frame& frame, const Pass& pass, const std::function<void(const Run&)>& draw);
    void compositeState(const Frame& frame) const;

    // Early termination and empty-space skipping by depth: the depth-stencil buffer beside the
    // target's colour (saturation_), and a one-channel float target of that size for the
    // farthest visible offsets (farthest_).
    void prepareDepthStencil(const core::gl::Framebuffer& target);
    // View-aligned empty space, into saturation_.composite() (left bound): the depth of the visible bricks'
    // nearest camera-facing faces, and with `farthest` the largest offset along the planes'
    // normal of their away-facing ones into farthest_.
    void drawVisibleFaces(const Frame& frame, bool farthest);
    // `nextPlane` (view-aligned planes skipping empty space): also mark the pixels whose farthest
    // visible offset (farthest_) lies before it.
    void markSaturated(const core::gl::Program& saturated, const core::gl::Framebuffer& target, float earlyExit,
                       const glm::ivec4& scissor, std::optional<float> nextPlane);

    core::gl::SaturationStencil saturation_;
    core::gl::TextureName farthestTexture_;  // R32F: the farthest visible offset along the normal
    core::gl::FramebufferName farthest_;
    std::uint64_t samples_ = 0;
    core::gl::VertexArrayName vertexArray_ = core::gl::makeVertexArray();
    core::gl::BufferName vertices_ = core::gl::makeBuffer();
};

}  // namespace cornrow::slicer
