#include "slicer/slice_renderer.h"

#include "core/bricks/brick_order.h"
#include "core/error.h"
#include "core/gl/chunk_binders.h"
#include "core/gl/frame_timer.h"
#include "core/gl/scoped_render_state.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace cornrow::slicer {

namespace {

// Planes between two saturation passes: a pass costs about what one full-screen plane does, so
// one every 16 planes adds a few percent where nothing saturates.
// (Measured on the lit MRI, step 1/2: every 4, 8, 16, 32 or 64 planes all within the noise; 16
// leaves about 8 samples a pixel where 64 leaves 12.)
constexpr std::size_t kPlanesPerSaturationCheck = 16;

// The slicer's own texture units, after the shared chunks': the scalar (a stack or the 3D texture),
// then for the saturation passes the target so far and the farthest visible offsets.
constexpr int kScalarUnit = core::gl::kFirstRendererUnit;
constexpr int kCompositeUnit = kScalarUnit + 1;
constexpr int kFarthestUnit = kScalarUnit + 2;

// Whether all of `region` lies beyond the camera's near plane: then every ray that meets a visible
// brick enters it through a face the depth pass draws.
bool beyondNearPlane(const core::Box& region, const core::Camera& camera)
{
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner(i & 1 ? region.max.x : region.min.x, i & 2 ? region.max.y : region.min.y,
                                i & 4 ? region.max.z : region.min.z);
        const glm::dvec4 p = camera.viewProjection() * glm::dvec4(corner, 1.0);
        if (!(p.w > 1e-9 && p.z > -p.w * (1.0 - 1e-6)))
            return false;
    }
    return true;
}

// Draws triangles, and where counting, counts the samples they take: one occlusion query per
// draw (a query may not span a saturation pass, which draws too).
class SampleCounter {
public:
    explicit SampleCounter(bool counting) : counting_(counting) {}
    SampleCounter(const SampleCounter&) = delete;
    SampleCounter& operator=(const SampleCounter&) = delete;
    ~SampleCounter()
    {
        if (!queries_.empty())
            glDeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    }

    void draw(GLint first, GLsizei count)
    {
        if (counting_) {
            queries_.push_back(0);
            glGenQueries(1, &queries_.back());
            glBeginQuery(GL_SAMPLES_PASSED, queries_.back());
        }
        glDrawArrays(GL_TRIANGLES, first, count);
        if (counting_)
            glEndQuery(GL_SAMPLES_PASSED);
    }

    // The samples of every draw so far (waits for them).
    std::uint64_t total() const
    {
        std::uint64_t sum = 0;
        for (GLuint query : queries_) {
            GLuint64 count = 0;
            glGetQueryObjectui64v(query, GL_QUERY_RESULT, &count);
            sum += count;
        }
        return sum;
    }

private:
    bool counting_;
    std::vector<GLuint> queries_;
};

}  // namespace

void SliceRenderer::prepareDepthStencil(const core::gl::Framebuffer& target)
{
    const core::gl::ScopedFramebufferBinding restore;
    saturation_.attach(target);
    if (saturation_.remade()) {
        farthestTexture_ = core::gl::makeTexture();
        glActiveTexture(GL_TEXTURE0 + kFarthestUnit);  // a unit of its own: the chunks' stay bound
        glBindTexture(GL_TEXTURE_2D, farthestTexture_.name());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, target.size().x, target.size().y, 0, GL_RED, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        farthest_ = core::gl::makeFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, farthest_.name());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, farthestTexture_.name(), 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw core::InternalError("slicer farthest-offset framebuffer incomplete");
    }
}

void SliceRenderer::markSaturated(const core::gl::Program& saturated, const core::gl::Framebuffer& target, float earlyExit,
                                  const glm::ivec4& scissor, std::optional<float> nextPlane)
{
    saturation_.mark(saturated, target, earlyExit, scissor, kCompositeUnit, [&] {
        if (!nextPlane)
            return;
        glActiveTexture(GL_TEXTURE0 + kFarthestUnit);
        glBindTexture(GL_TEXTURE_2D, farthestTexture_.name());
        saturated.set("uFarthest", kFarthestUnit);
        saturated.set("uNextPlane", *nextPlane);
    });
}

void SliceRenderer::drawVisibleFaces(const core::Camera& camera, const SlicePlan& plan, const core::Box& box,
                                     FaceRange nearest, std::optional<FaceRange> farthest,
                                     const core::gl::Framebuffer& target)
{
    // The nearest visible face per pixel, pulled a little towards the camera so that rounding
    // keeps, rather than drops, the fragments on it.
    const core::gl::Program& depth = programs_.get({.vertexStage = "slicer_slices.vert",
                                                    .fragmentStage = "slicer_depth.frag",
                                                    .chunks = {},
                                                    .features = {}});
    depth.use();
    depth.set("uViewProjection", glm::mat4(camera.viewProjection()));
    depth.set("uBoxMin", glm::vec3(box.min));
    depth.set("uBoxSize", glm::vec3(box.size()));
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
    glDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, nearest.first, nearest.count);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (!farthest)
        return;
    // The farthest visible offset per pixel, into its own float target (max blending).
    glBindFramebuffer(GL_FRAMEBUFFER, farthest_.name());
    glDisable(GL_STENCIL_TEST);
    const float lowest[4] = {-std::numeric_limits<float>::max(), 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, lowest);
    const core::gl::Program& far = programs_.get({.vertexStage = "slicer_slices.vert",
                                                  .fragmentStage = "slicer_farthest.frag",
                                                  .chunks = {},
                                                  .features = {}});
    far.use();
    far.set("uViewProjection", glm::mat4(camera.viewProjection()));
    far.set("uBoxMin", glm::vec3(box.min));
    far.set("uBoxSize", glm::vec3(box.size()));
    far.set("uPlaneNormal", glm::vec3(plan.normal));
    glEnable(GL_BLEND);
    glBlendEquation(GL_MAX);
    glBlendFunc(GL_ONE, GL_ONE);
    glDrawArrays(GL_TRIANGLES, farthest->first, farthest->count);
    glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
    glViewport(0, 0, target.size().x, target.size().y);
    glEnable(GL_STENCIL_TEST);
}

SlicePlan SliceRenderer::draw(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                              const core::gl::Framebuffer& target)
{
    checkDrawable(scene);
    bricks_ = {};
    const bool preintegrated = scene.classifier.classification == core::Classification::Preintegrated;
    // Empty space is skipped: planes are cut to the bricks the classifier can show (DVR) or the
    // window leaves above 0 (MIP).
    const bool mip = scene.compositing == core::Compositing::Mip;
    const core::EmptySpace* empty = settings.skipEmptySpace
                                        ? &textures_.emptySpace(scene.classifier, scene.worldClipBox(), mip)
                                        : nullptr;
    const bool bricked = settings.brickSize > 0;
    const SlicePlan plan = planSlices(scene, camera, settings, empty);
    const bool stacks = settings.method == SlicingMethod::Axis2D;
    // The shared chunks. No preclassified table near the clip box's faces: a fragment's distance
    // along its ray varies there. The pre-integration table is exact for the planes' spacing (a
    // ray along their normal); every other length reads the same table
    // (core::preintegrationTable). Keyed on the spacing, not on a view-dependent distance, so
    // orbiting the camera never rebuilds it.
    const core::gl::ClassificationBinder classification(scene, textures_, {.preclassifiedRatio = std::nullopt,
                                                                           .segmentLength = plan.step()});
    // Interior polygons in ortho: every fragment stands for the spacing over the one cosine, so
    // the ray caster's preclassified table serves (one fetch, no pow).
    const bool ortho = camera.projection == core::Projection::Ortho;
    const double interiorRatio = plan.spacing / (std::max(std::abs(glm::dot(camera.forward, plan.normal)), 1e-6) *
                                                 scene.classifier.referenceDistance);
    const core::gl::ClassificationBinder interiorClassification(
        scene, textures_, {.preclassifiedRatio = ortho ? std::optional<double>(interiorRatio) : std::nullopt,
                           .segmentLength = plan.step()});
    const core::gl::ShadingBinder shading(scene, textures_, stacks ? std::optional<int>(plan.stackAxis) : std::nullopt,
                                          bricked);

    shaders::Features features;
    if (stacks) {
        features.enable(shaders::Feature::SourceStacks).enable(shaders::Feature::StackAxis, plan.stackAxis);
        // A pre-integrated segment may end between layers (where a ray enters or leaves the box).
        if (plan.intermediate || preintegrated)
            features.enable(shaders::Feature::Intermediate);
    } else {
        features.enable(shaders::Feature::Source3D);
    }
    if (mip)
        features.enable(shaders::Feature::CompositeMip);
    shading.enable(features);
    if (scene.showsGradients())
        features.enable(shaders::Feature::ShowGradients);
    if (ortho)
        features.enable(shaders::Feature::Ortho);
    if (bricked)
        features.enable(shaders::Feature::Bricked);
    shaders::Features interiorFeatures = features;
    interiorFeatures.enable(shaders::Feature::KnownLength);
    interiorClassification.enable(interiorFeatures);
    classification.enable(features);
    const core::gl::Program& program = programs_.get(
        {.vertexStage = "slicer_slices.vert",
         .fragmentStage = "slicer_slices.frag",
         .chunks = core::gl::sharedChunks(),
         .features = features});
    // Polygons far from the clip box's faces take the variant without the slab test.
    const bool anyInterior = std::any_of(plan.interiorCounts.begin(), plan.interiorCounts.end(), [](auto n) { return n > 0; });
    const core::gl::Program& interior = anyInterior ? programs_.get({.vertexStage = "slicer_slices.vert",
                                                                     .fragmentStage = "slicer_slices.frag",
                                                                     .chunks = core::gl::sharedChunks(),
                                                                     .features = interiorFeatures})
                                                    : program;

    // Pre-integrated, the box's entry faces first (the stretch before the first plane), then the planes.
    std::vector<glm::vec3> vertices = triangulate(plan.entryFaces);
    const auto entryVertices = static_cast<GLsizei>(vertices.size());
    const std::vector<glm::vec3> planeVertices = triangulate(plan.polygons);
    vertices.insert(vertices.end(), planeVertices.begin(), planeVertices.end());
    const core::gl::ScopedRenderState restore;

    const core::Volume& volume = *scene.volume;
    glActiveTexture(GL_TEXTURE0 + kScalarUnit);
    if (!bricked)  // each brick binds its own (drawBricks)
        glBindTexture(stacks ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_3D,
                      stacks ? textures_.scalarStack(plan.stackAxis) : textures_.scalar3D().name());

    const core::Box box = scene.worldBox();
    const core::Box clip = scene.worldClipBox();
    for (const core::gl::Program* each : {&program, &interior}) {
        if (each != &program && !anyInterior)
            break;  // the same program, set already
        const core::gl::Program& p = *each;
        p.use();
        p.set("uScalar", kScalarUnit);
        core::gl::bindWindow(p, textures_, scene.classifier);
        (each == &program ? classification : interiorClassification).bind(p);
        shading.bind(p);
        if (preintegrated) {
            p.set("uFirstPlane", static_cast<float>(plan.firstOffset));
            p.set("uPlaneCount", static_cast<float>(plan.count()));
        }
        p.set("uViewProjection", glm::mat4(camera.viewProjection()));
        p.set("uBoxMin", glm::vec3(box.min));
        p.set("uBoxSize", glm::vec3(box.size()));
        p.set("uEye", glm::vec3(camera.eye));
        p.set("uForward", glm::vec3(camera.forward));
        p.set("uPlaneNormal", glm::vec3(plan.normal));
        p.set("uPlaneSpacing", static_cast<float>(plan.spacing));
        p.set("uReferenceDistance", static_cast<float>(scene.classifier.referenceDistance));
        p.set("uClipMin", glm::vec3(clip.min));
        p.set("uClipMax", glm::vec3(clip.max));
        if (stacks)
            p.set("uLayers", static_cast<float>(volume.dims()[plan.stackAxis]));
        if (bricked)
            p.set("uVolumeDims", glm::vec3(volume.dims()));
    }
    // Empty space in front of and behind the visible bricks (view-aligned planes are cut to their
    // bounds only: cut per brick, the many small polygons cost more than their fragments saved).
    // The visible bricks' faces that face the camera write their depth first, and plane fragments
    // in front of the nearest fail the depth test; those that face away write their farthest
    // offset along the normal, and the saturation passes mark the pixels the planes have passed.
    // Every sample skipped is transparent. Not pre-integrated (a segment reaches on into the next
    // brick), nor with the near plane cutting the visible bounds (a ray could start in a brick).
    const bool depthSkip = plan.stackAxis < 0 && empty && !preintegrated && !empty->fillsBounds &&
                           !plan.polygons.empty() && beyondNearPlane(plan.region, camera);
    const glm::dvec3 eyeOrForward = ortho ? camera.forward : camera.eye;
    const std::vector<Polygon> nearFaces = depthSkip ? visibleFaces(empty->grid, ortho, eyeOrForward, true) : std::vector<Polygon>{};
    const std::vector<Polygon> farFaces =
        depthSkip && !bricked ? visibleFaces(empty->grid, ortho, eyeOrForward, false) : std::vector<Polygon>{};  // unbricked only
    const auto nearFirst = static_cast<GLint>(vertices.size());
    for (const auto* faces : {&nearFaces, &farFaces}) {
        const std::vector<glm::vec3> faceVertices = triangulate(*faces);
        vertices.insert(vertices.end(), faceVertices.begin(), faceVertices.end());
    }
    const auto nearCount = static_cast<GLsizei>(3 * 2 * nearFaces.size());
    const auto farCount = static_cast<GLsizei>(3 * 2 * farFaces.size());
    if (bricked) {
        // The bricks skip what lies in front of the nearest visible face the same way.
        const std::optional<FaceRange> nearest = depthSkip ? std::optional<FaceRange>({nearFirst, nearCount}) : std::nullopt;
        drawBricks(scene, camera, settings, plan, {program, interior}, vertices, entryVertices, empty, nearest, target);
        return plan;
    }
    // Early termination (DVR): every few planes a pass marks in the stencil the pixels that have
    // saturated (what later planes would add is at most 1 - earlyExit), or whose ray has left the
    // visible bricks; later planes skip them.
    const std::size_t planes = plan.planeEnds.size();
    const bool checks = !mip && (settings.earlyExit < 1.0 || depthSkip) && planes > kPlanesPerSaturationCheck;
    const float earlyExit = settings.earlyExit < 1.0 ? static_cast<float>(settings.earlyExit) : 2.0f;  // 2: never
    core::gl::lap(clock_, core::gl::Stage::Setup);
    glClearColor(0, 0, 0, 0);
    if (checks || depthSkip) {
        prepareDepthStencil(target);
        glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
        glViewport(0, 0, target.size().x, target.size().y);
        glClearStencil(0);
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDepthMask(GL_FALSE);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, 0, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    } else {
        target.bind();
        glClear(GL_COLOR_BUFFER_BIT);
    }
    core::gl::lap(clock_, core::gl::Stage::Clear);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(vertexArray_.name());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.name());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(glm::vec3)), vertices.data(),
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    if (depthSkip) {
        const std::optional<FaceRange> farthest =
            checks ? std::optional<FaceRange>({nearFirst + nearCount, farCount}) : std::nullopt;
        drawVisibleFaces(camera, plan, box, {nearFirst, nearCount}, farthest, target);
        core::gl::lap(clock_, core::gl::Stage::Proxy);
    }
    // The state every plane is drawn in (restored after each saturation pass).
    const auto compositeState = [&] {
        glEnable(GL_BLEND);
        if (mip) {
            glBlendEquation(GL_MAX);
            glBlendFunc(GL_ONE, GL_ONE);
        } else {
            // Front to back, premultiplied: dst += (1 - dst.a) * src.
            glBlendEquation(GL_FUNC_ADD);
            glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
        }
        if (depthSkip) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_GEQUAL);
        }
        if (checks) {
            glStencilFunc(GL_EQUAL, 0, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        }
    };
    compositeState();
    SampleCounter counter(countSamples_);
    const core::gl::Program* current = nullptr;
    const auto draw = [&](const core::gl::Program& p, GLint first, GLsizei count) {
        if (current != &p)
            p.use();
        current = &p;
        counter.draw(first, count);
    };
    if (entryVertices > 0) {
        program.use();
        program.set("uEntryFaces", 1.0f);
        draw(program, 0, entryVertices);
    }
    if (preintegrated) {
        program.use();
        program.set("uEntryFaces", 0.0f);
    }
    // Each polygon's first vertex: a fan of n vertices is n - 2 triangles.
    std::vector<GLint> starts{entryVertices};
    for (const Polygon& p : plan.polygons)
        starts.push_back(starts.back() + 3 * (static_cast<GLint>(p.size()) - 2));
    const std::size_t batch = checks ? kPlanesPerSaturationCheck : std::max<std::size_t>(planes, 1);
    // Only where the planes can reach: the saturation passes cost a fragment a pixel they cover.
    const glm::ivec4 scissor = core::gl::screenRectangle(plan.region, camera, target.size());
    const core::gl::Program* saturated =
        checks ? &programs_.get({.vertexStage = "common_fullscreen.vert",
                                 .fragmentStage = "slicer_saturated.frag",
                                 .chunks = {},
                                 .features = depthSkip ? shaders::Features{}.enable(shaders::Feature::Farthest) : shaders::Features{}})
               : nullptr;
    for (std::size_t i = 0; i < planes; i += batch) {
        if (i > 0) {
            core::gl::lap(clock_, core::gl::Stage::Sampling);
            // The next plane's offset, less a margin for rounding: a pixel is done once the
            // farthest visible face lies before it.
            const std::optional<float> nextPlane =
                depthSkip ? std::optional<float>(static_cast<float>(glm::dot(plan.polygons[plan.planeEnds[i - 1]][0], plan.normal) -
                                                                    0.01 * plan.spacing))
                          : std::nullopt;
            markSaturated(*saturated, target, earlyExit, scissor, nextPlane);
            core::gl::lap(clock_, core::gl::Stage::Saturation);
            glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
            current = nullptr;
            glBindVertexArray(vertexArray_.name());
            compositeState();
        }
        // Plane by plane, its interior polygons (without the slab test) then the others; runs of
        // one program that follow each other in the vertex buffer are one draw.
        const core::gl::Program* runProgram = nullptr;
        std::size_t runFirst = 0, runEnd = 0;
        const auto add = [&](const core::gl::Program& p, std::size_t first, std::size_t end) {
            if (end == first)
                return;
            if (runProgram == &p && runEnd == first) {
                runEnd = end;
                return;
            }
            if (runProgram)
                draw(*runProgram, starts[runFirst], starts[runEnd] - starts[runFirst]);
            runProgram = &p;
            runFirst = first;
            runEnd = end;
        };
        for (std::size_t k = i; k < std::min(i + batch, planes); ++k) {
            const std::size_t planeFirst = k == 0 ? 0 : plan.planeEnds[k - 1];
            const std::size_t split = planeFirst + plan.interiorCounts[k];
            add(interior, planeFirst, split);
            add(program, split, plan.planeEnds[k]);
        }
        if (runProgram)
            draw(*runProgram, starts[runFirst], starts[runEnd] - starts[runFirst]);
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    samples_ = counter.total();
    core::gl::lap(clock_, core::gl::Stage::Sampling);
    return plan;
}

void SliceRenderer::drawBricks(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                               const SlicePlan& plan, BrickPrograms programs, const std::vector<glm::vec3>& vertices,
                               GLsizei entryVertices, const core::EmptySpace* empty, std::optional<FaceRange> nearest,
                               const core::gl::Framebuffer& target)
{
    const core::Volume& volume = *scene.volume;
    const core::BrickLayout layout = core::BrickLayout::make(volume.dims(), settings.brickSize, sliceApron(scene, camera, plan));
    const auto planes = layout.planes(scene.worldBox(), volume.spacing());
    const core::Box clip = scene.worldClipBox();
    const std::vector<bool>* visible = empty ? &textures_.visibleBricks(layout, *empty) : nullptr;
    const bool ortho = camera.projection == core::Projection::Ortho;
    const bool mip = scene.compositing == core::Compositing::Mip;
    const bool preintegrated = scene.classifier.classification == core::Classification::Preintegrated;
    const std::optional<int> stackAxis =
        settings.method == SlicingMethod::Axis2D ? std::optional<int>(plan.stackAxis) : std::nullopt;

    // Each brick draws the unbricked triangles that reach its part, within its rectangle on
    // screen, and keeps the fragments whose position lies in the part, half-open (BRICKED): the
    // triangles and so each fragment's interpolated position are the unbricked frame's to the
    // bit, and every fragment is one brick's. (Cut to the brick instead, polygons' edges snap to
    // the rasteriser's grid apart and interpolate apart: seen, single pixels a sample off.)
    struct Run {
        const core::gl::Program* program;
        GLint first;
        GLsizei count;
    };
    struct Pass {
        glm::ivec3 brick;
        core::Box part;
        std::vector<Run> entry, runs;
    };
    // Each polygon's first vertex (a fan of n vertices is n - 2 triangles) and which program it takes.
    std::vector<GLint> starts{entryVertices};
    std::vector<const core::gl::Program*> programOf;
    for (std::size_t k = 0, plane = 0; k < plan.polygons.size(); ++k) {
        starts.push_back(starts.back() + 3 * (static_cast<GLint>(plan.polygons[k].size()) - 2));
        while (plan.planeEnds[plane] <= k)
            ++plane;
        const std::size_t planeFirst = plane == 0 ? 0 : plan.planeEnds[plane - 1];
        programOf.push_back(k - planeFirst < plan.interiorCounts[plane] ? &programs.interior : &programs.planes);
    }
    const auto bounds = [](const Polygon& p) {
        core::Box b{p[0], p[0]};
        for (const glm::dvec3& v : p)
            b = {glm::min(b.min, v), glm::max(b.max, v)};
        return b;
    };
    const double margin = 1e-4 * glm::length(clip.size());
    const auto reaches = [&](const core::Box& b, const core::Box& part) {
        return glm::all(glm::lessThanEqual(b.min, part.max + margin)) && glm::all(glm::greaterThanEqual(b.max, part.min - margin));
    };
    std::vector<core::Box> polygonBounds;
    for (const Polygon& p : plan.polygons)
        polygonBounds.push_back(bounds(p));
    const auto addRun = [](std::vector<Run>& runs, const core::gl::Program* program, GLint first, GLsizei count) {
        if (!runs.empty() && runs.back().program == program && runs.back().first + runs.back().count == first)
            runs.back().count += count;
        else
            runs.push_back({program, first, count});
    };
    std::vector<Pass> passes;
    for (const auto& [b, part] : core::visibleParts(layout, planes, clip, visible, ortho, ortho ? camera.forward : camera.eye)) {
        Pass pass{b, part, {}, {}};
        GLint entryFirst = 0;
        for (const Polygon& face : plan.entryFaces) {
            const auto count = static_cast<GLsizei>(3 * (face.size() - 2));
            if (reaches(bounds(face), part))
                addRun(pass.entry, &programs.planes, entryFirst, count);
            entryFirst += count;
        }
        for (std::size_t k = 0; k < plan.polygons.size(); ++k)
            if (reaches(polygonBounds[k], part))
                addRun(pass.runs, programOf[k], starts[k], starts[k + 1] - starts[k]);
        if (!pass.entry.empty() || !pass.runs.empty())
            passes.push_back(std::move(pass));
    }
    const std::size_t first = std::min(settings.span.first, passes.size());
    bricks_ = {passes.size(), layout.count(), passes.size()};
    // Early termination (DVR): before each brick a pass marks the pixels it covers that have
    // saturated; its planes skip them.
    const bool checks = !mip && settings.earlyExit < 1.0 && passes.size() > 1;
    core::gl::lap(clock_, core::gl::Stage::Setup);
    glClearColor(0, 0, 0, 0);
    // A new frame starts clear; one that goes on keeps its colour, its marks and its depth.
    if (checks || nearest) {
        prepareDepthStencil(target);
        glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
        glViewport(0, 0, target.size().x, target.size().y);
        glClearStencil(0);
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        if (first == 0)
            glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDepthMask(GL_FALSE);
        glEnable(GL_STENCIL_TEST);
    } else {
        target.bind();
        if (first == 0)
            glClear(GL_COLOR_BUFFER_BIT);
    }
    core::gl::lap(clock_, core::gl::Stage::Clear);
    samples_ = 0;
    if (first == passes.size()) {
        glDisable(GL_STENCIL_TEST);
        return;
    }
    const core::gl::Program* saturated = checks ? &programs_.get({.vertexStage = "common_fullscreen.vert",
                                                                  .fragmentStage = "slicer_saturated.frag",
                                                                  .chunks = {},
                                                                  .features = {}})
                                                : nullptr;
    const auto compositeState = [&] {
        glBindVertexArray(vertexArray_.name());
        glEnable(GL_BLEND);
        glBlendEquation(mip ? GL_MAX : GL_FUNC_ADD);
        glBlendFunc(mip ? GL_ONE : GL_ONE_MINUS_DST_ALPHA, GL_ONE);  // DVR front to back, premultiplied
        if (nearest) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_GEQUAL);
        } else {
            glDisable(GL_DEPTH_TEST);
        }
        glDisable(GL_CULL_FACE);
        if (checks || nearest) {
            glStencilFunc(GL_EQUAL, 0, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        }
    };
    glBindVertexArray(vertexArray_.name());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.name());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(glm::vec3)), vertices.data(), GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    if (nearest && first == 0) {
        glStencilFunc(GL_EQUAL, 0, 0xFF);  // the faces write depth only, wherever they are
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        drawVisibleFaces(camera, plan, scene.worldBox(), *nearest, std::nullopt, target);
        core::gl::lap(clock_, core::gl::Stage::Proxy);
    }
    compositeState();
    SampleCounter counter(countSamples_);
    const auto draw = [&](const Run& run) {
        run.program->use();
        counter.draw(run.first, run.count);
    };
    const bool gradientTextures = scene.needsGradients() && !scene.gradientsOnTheFly;
    const float earlyExit = static_cast<float>(settings.earlyExit);
    constexpr float kFar = std::numeric_limits<float>::max();
    core::gl::SpanClock spanClock(settings.span);
    for (std::size_t i = first; i < passes.size(); ++i) {
        const Pass& pass = passes[i];
        const glm::ivec4 scissor = core::gl::screenRectangle({pass.part.min - margin, pass.part.max + margin}, camera, target.size());
        if (checks && i > 0) {
            core::gl::lap(clock_, core::gl::Stage::Sampling);
            markSaturated(*saturated, target, earlyExit, scissor, std::nullopt);
            core::gl::lap(clock_, core::gl::Stage::Saturation);
            glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
            compositeState();
        }
        glActiveTexture(GL_TEXTURE0 + kScalarUnit);
        glBindTexture(stackAxis ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_3D, textures_.scalarBrick(layout, pass.brick, stackAxis));
        if (gradientTextures) {
            glActiveTexture(GL_TEXTURE0 + core::gl::kGradientUnit);
            glBindTexture(stackAxis ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_3D,
                          textures_.gradientBrick(*scene.gradients, scene.gradientPacking, layout, pass.brick, stackAxis));
        }
        // The part, open to infinity where it meets the clip box's faces: a fragment there is
        // the unbricked frame's whatever its position's rounding.
        glm::vec3 lo(pass.part.min), hi(pass.part.max);
        for (int a = 0; a < 3; ++a) {
            if (pass.part.min[a] == clip.min[a])
                lo[a] = -kFar;
            if (pass.part.max[a] == clip.max[a])
                hi[a] = kFar;
        }
        for (const core::gl::Program* p : {&programs.planes, &programs.interior}) {
            p->use();
            p->set("uBrickOrigin", glm::vec3(layout.textureOrigin(pass.brick)));
            p->set("uBrickDims", glm::vec3(layout.textureDims(pass.brick)));
            p->set("uPartMin", lo);
            p->set("uPartMax", hi);
        }
        glEnable(GL_SCISSOR_TEST);
        glScissor(scissor.x, scissor.y, scissor.z, scissor.w);
        if (preintegrated && !pass.entry.empty()) {
            programs.planes.use();
            programs.planes.set("uEntryFaces", 1.0f);
            for (const Run& run : pass.entry)
                draw(run);
            programs.planes.use();
            programs.planes.set("uEntryFaces", 0.0f);
        }
        for (const Run& run : pass.runs)
            draw(run);
        glDisable(GL_SCISSOR_TEST);
        if (spanClock.spent()) {
            bricks_.next = i + 1;
            break;
        }
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    samples_ = counter.total();
    core::gl::lap(clock_, core::gl::Stage::Sampling);
}

}  // namespace cornrow::slicer
