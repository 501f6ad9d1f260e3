#include "slicer/slice_renderer.h"

#include "core/bricks/brick_order.h"
#include "core/error.h"
#include "core/gl/chunk_binders.h"
#include "core/gl/scoped_render_state.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace cornrow::slicer {

namespace {

// Planes between two saturation passes: a pass costs about what one full-screen plane does, so
// one every 16 planes adds a few percent where nothing saturates, and stops pixels soon after
// they saturate.
constexpr std::size_t kPlanesPerSaturationCheck = 16;

// The slicer's own texture units, after the shared chunks': the scalar (a stack or the 3D texture),
// then for the saturation passes the target so far and the farthest visible offsets.
constexpr int kScalarUnit = core::gl::kFirstRendererUnit;
constexpr int kCompositeUnit = kScalarUnit + 1;
constexpr int kFarthestUnit = kScalarUnit + 2;

constexpr float kFar = std::numeric_limits<float>::max();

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

core::Box boundsOf(const Polygon& p)
{
    core::Box b{p[0], p[0]};
    for (const glm::dvec3& v : p)
        b = {glm::min(b.min, v), glm::max(b.max, v)};
    return b;
}

glm::ivec4 intersection(const glm::ivec4& a, const glm::ivec4& b)
{
    const glm::ivec2 lo = glm::max(glm::ivec2(a.x, a.y), glm::ivec2(b.x, b.y));
    const glm::ivec2 hi = glm::min(glm::ivec2(a.x + a.z, a.y + a.w), glm::ivec2(b.x + b.z, b.y + b.w));
    return {lo, glm::max(hi - lo, glm::ivec2(0))};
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

// Appends a run, merged with the last where it goes on in the buffer with the same program and
// rectangle.
template <typename Run> void addRun(std::vector<Run>& runs, Run run)
{
    if (run.count == 0)
        return;
    if (!runs.empty() && runs.back().program == run.program && runs.back().first + runs.back().count == run.first &&
        runs.back().scissor == run.scissor)
        runs.back().count += run.count;
    else
        runs.push_back(run);
}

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

void SliceRenderer::drawVisibleFaces(const Frame& frame, bool farthest)
{
    const core::Box box = frame.scene.worldBox();
    // The faces' programs take the planes' vertex stage.
    const auto facesProgram = [&](const char* fragmentStage) -> const core::gl::Program& {
        const core::gl::Program& p =
            programs_.get({.vertexStage = "slicer_slices.vert", .fragmentStage = fragmentStage, .chunks = {}, .features = {}});
        p.use();
        p.set("uViewProjection", glm::mat4(frame.camera.viewProjection()));
        p.set("uBoxMin", glm::vec3(box.min));
        p.set("uBoxSize", glm::vec3(box.size()));
        return p;
    };
    // The nearest visible face per pixel, pulled a little towards the camera so that rounding
    // keeps, rather than drops, the fragments on it.
    facesProgram("slicer_depth.frag");
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
    glDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, frame.geometry.nearFirst, frame.geometry.nearCount);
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
    facesProgram("slicer_farthest.frag").set("uPlaneNormal", glm::vec3(frame.plan.normal));
    glEnable(GL_BLEND);
    glBlendEquation(GL_MAX);
    glBlendFunc(GL_ONE, GL_ONE);
    glDrawArrays(GL_TRIANGLES, frame.geometry.nearFirst + frame.geometry.nearCount, frame.geometry.farCount);
    glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
    glViewport(0, 0, frame.target.size().x, frame.target.size().y);
    glEnable(GL_STENCIL_TEST);
}

SliceRenderer::Programs SliceRenderer::setUpPrograms(const core::Scene& scene, const core::Camera& camera, const SlicePlan& plan,
                                                     bool bricked)
{
    const bool stacks = plan.method == SlicingMethod::Axis2D;
    const bool preintegrated = scene.classifier.classification == core::Classification::Preintegrated;
    const bool ortho = camera.projection == core::Projection::Ortho;
    // The shared chunks. No preclassified table near the clip box's faces: a fragment's distance
    // along its ray varies there. The pre-integration table is exact for the planes' spacing (a
    // ray along their normal); every other length reads the same table
    // (core::preintegrationTable). Keyed on the spacing, not on a view-dependent distance, so
    // orbiting the camera never rebuilds it.
    const core::gl::ClassificationBinder classification(scene, textures_, {.preclassifiedRatio = std::nullopt,
                                                                           .segmentLength = plan.step()});
    // Interior polygons in ortho: every fragment stands for the spacing over the one cosine, so
    // the ray caster's preclassified table serves (one fetch, no pow).
    const double interiorRatio = plan.spacing / (std::max(std::abs(glm::dot(camera.forward, plan.normal)), 1e-6) *
                                                 scene.classifier.referenceDistance);
    const core::gl::ClassificationBinder interiorClassification(
        scene, textures_, {.preclassifiedRatio = ortho ? std::optional<double>(interiorRatio) : std::nullopt,
                           .segmentLength = plan.step()});
    const core::gl::ShadingBinder shading(scene, textures_, stacks ? std::optional<int>(plan.stackAxis) : std::nullopt,
                                          bricked);
    const core::gl::LabelBinder labels(scene, textures_);
    const core::gl::LayerBinder layers(scene, textures_);
    using shaders::Feature;
    shaders::Features features;
    if (stacks) {
        features.enable(Feature::SourceStacks).enable(Feature::StackAxis, plan.stackAxis);
        // A pre-integrated segment may end between layers (where a ray enters or leaves the box).
        if (plan.intermediate || preintegrated)
            features.enable(Feature::Intermediate);
    } else {
        features.enable(Feature::Source3D);
    }
    if (scene.compositing == core::Compositing::Mip)
        features.enable(Feature::CompositeMip);
    shading.enable(features);
    labels.enable(features);
    layers.enable(features);
    if (scene.showsGradients())
        features.enable(Feature::ShowGradients);
    if (ortho)
        features.enable(Feature::Ortho);
    if (bricked)
        features.enable(Feature::Bricked);
    shaders::Features interiorFeatures = features;
    interiorFeatures.enable(Feature::KnownLength);
    interiorClassification.enable(interiorFeatures);
    classification.enable(features);
    const auto program = [&](const shaders::Features& f) -> const core::gl::Program& {
        return programs_.get({.vertexStage = "slicer_slices.vert",
                              .fragmentStage = "slicer_slices.frag",
                              .chunks = core::gl::sharedChunks(),
                              .features = f});
    };
    // Polygons far from the clip box's faces take the variant without the slab test.
    const bool anyInterior = std::any_of(plan.interiorCounts.begin(), plan.interiorCounts.end(), [](auto n) { return n > 0; });
    const Programs programs{&program(features), anyInterior ? &program(interiorFeatures) : &program(features)};

    const core::Volume& volume = *scene.volume;
    glActiveTexture(GL_TEXTURE0 + kScalarUnit);
    if (!bricked)  // each brick binds its own (drawPass)
        glBindTexture(stacks ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_3D,
                      stacks ? textures_.scalarStack(plan.stackAxis) : textures_.scalar3D().name());
    const core::Box box = scene.worldBox();
    const core::Box clip = scene.worldClipBox();
    for (const core::gl::Program* each : {programs.planes, programs.interior}) {
        if (each != programs.planes && !anyInterior)
            break;  // the same program, set already
        const core::gl::Program& p = *each;
        p.use();
        p.set("uScalar", kScalarUnit);
        core::gl::bindWindow(p, textures_, scene.classifier);
        (each == programs.planes ? classification : interiorClassification).bind(p);
        shading.bind(p);
        labels.bind(p);
        layers.bind(p);
        if (preintegrated) {
            p.set("uFirstPlane", static_cast<float>(plan.firstOffset));
            p.set("uPlaneCount", static_cast<float>(plan.count()));
            p.set("uEntryFaces", 0.0f);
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
    return programs;
}

SliceRenderer::Geometry SliceRenderer::geometryOf(const core::Camera& camera, const SlicePlan& plan, Programs programs,
                                                  const core::EmptySpace* empty, bool depthSkip, bool farFaces)
{
    Geometry g;
    // Pre-integrated, the box's entry faces first (the stretch before the first plane), then the planes.
    g.vertices = triangulate(plan.entryFaces);
    g.entryVertices = static_cast<GLsizei>(g.vertices.size());
    const std::vector<glm::vec3> planeVertices = triangulate(plan.polygons);
    g.vertices.insert(g.vertices.end(), planeVertices.begin(), planeVertices.end());
    g.starts = {g.entryVertices};
    for (std::size_t k = 0, plane = 0; k < plan.polygons.size(); ++k) {
        g.starts.push_back(g.starts.back() + 3 * (static_cast<GLint>(plan.polygons[k].size()) - 2));
        while (plan.planeEnds[plane] <= k)
            ++plane;
        const std::size_t planeFirst = plane == 0 ? 0 : plan.planeEnds[plane - 1];
        g.programOf.push_back(k - planeFirst < plan.interiorCounts[plane] ? programs.interior : programs.planes);
    }
    // The visible bricks' faces that face the camera (the depth pass) and, in one texture, those
    // that face away (the farthest offsets the saturation checks read).
    const bool ortho = camera.projection == core::Projection::Ortho;
    const glm::dvec3 eyeOrForward = ortho ? camera.forward : camera.eye;
    const std::vector<Polygon> nearFaces = depthSkip ? visibleFaces(empty->grid, ortho, eyeOrForward, true) : std::vector<Polygon>{};
    const std::vector<Polygon> far = depthSkip && farFaces ? visibleFaces(empty->grid, ortho, eyeOrForward, false) : std::vector<Polygon>{};
    g.nearFirst = static_cast<GLint>(g.vertices.size());
    for (const auto* faces : {&nearFaces, &far}) {
        const std::vector<glm::vec3> faceVertices = triangulate(*faces);
        g.vertices.insert(g.vertices.end(), faceVertices.begin(), faceVertices.end());
    }
    g.nearCount = static_cast<GLsizei>(3 * 2 * nearFaces.size());
    g.farCount = static_cast<GLsizei>(3 * 2 * far.size());
    return g;
}

std::vector<SliceRenderer::Pass> SliceRenderer::batches(const Frame& frame) const
{
    const SlicePlan& plan = frame.plan;
    const Geometry& g = frame.geometry;
    const std::size_t planes = plan.planeEnds.size();
    const std::size_t batch = frame.checks ? kPlanesPerSaturationCheck : std::max<std::size_t>(planes, 1);
    // Only where the planes can reach: the saturation passes cost a fragment a pixel they cover.
    const glm::ivec4 checked = core::gl::screenRectangle(plan.region, frame.camera, frame.target.size());
    std::vector<Pass> passes;
    for (std::size_t i = 0; i < std::max<std::size_t>(planes, 1); i += batch) {
        Pass pass;
        pass.checked = checked;
        if (i > 0 && frame.depthSkip)
            // The next plane's offset, less a margin for rounding: a pixel is done once the
            // farthest visible face lies before it.
            pass.nextPlane = static_cast<float>(glm::dot(plan.polygons[plan.planeEnds[i - 1]][0], plan.normal) - 0.01 * plan.spacing);
        if (i == 0)
            addRun(pass.entry, {frame.programs.planes, 0, g.entryVertices, std::nullopt});
        // Plane by plane, its interior polygons (without the slab test) then the others; runs of
        // one program that follow each other in the vertex buffer are one draw.
        for (std::size_t k = i; k < std::min(i + batch, planes); ++k) {
            const std::size_t planeFirst = k == 0 ? 0 : plan.planeEnds[k - 1];
            for (std::size_t polygon = planeFirst; polygon < plan.planeEnds[k]; ++polygon)
                addRun(pass.runs, {g.programOf[polygon], g.starts[polygon], g.starts[polygon + 1] - g.starts[polygon], std::nullopt});
        }
        passes.push_back(std::move(pass));
    }
    return passes;
}

std::vector<SliceRenderer::Pass> SliceRenderer::brickPasses(const Frame& frame, const core::EmptySpace* empty)
{
    const SlicePlan& plan = frame.plan;
    const Geometry& g = frame.geometry;
    const core::BrickLayout& layout = *frame.layout;
    const core::Box clip = frame.scene.worldClipBox();
    const auto planes = layout.planes(frame.scene.worldBox(), frame.scene.volume->spacing());
    const std::vector<bool>* visible = empty ? &textures_.visibleBricks(layout, *empty) : nullptr;
    const bool ortho = frame.camera.projection == core::Projection::Ortho;
    const double margin = 1e-4 * glm::length(clip.size());
    const auto reaches = [&](const core::Box& b, const core::Box& part) {
        return glm::all(glm::lessThanEqual(b.min, part.max + margin)) && glm::all(glm::greaterThanEqual(b.max, part.min - margin));
    };
    std::vector<core::Box> polygonBounds;
    for (const Polygon& p : plan.polygons)
        polygonBounds.push_back(boundsOf(p));
    std::vector<Pass> passes;
    const glm::ivec2 size = frame.target.size();
    for (const core::BrickPart& brick : core::visibleParts(layout, planes, clip, visible, ortho,
                                                           ortho ? frame.camera.forward : frame.camera.eye)) {
        const core::Box grown{brick.part.min - margin, brick.part.max + margin};
        Pass pass{brick, core::gl::screenRectangle(grown, frame.camera, size), std::nullopt, {}, {}};
        GLint entryFirst = 0;
        for (const Polygon& face : plan.entryFaces) {
            const auto count = static_cast<GLsizei>(3 * (face.size() - 2));
            if (reaches(boundsOf(face), brick.part))
                addRun(pass.entry, {frame.programs.planes, entryFirst, count, pass.checked});
            entryFirst += count;
        }
        // Each plane within the screen rectangle of its part of the brick (its polygon there):
        // the fragments the brick owns lie inside it, and few others do.
        for (std::size_t k = 0; k < plan.polygons.size(); ++k) {
            if (!reaches(polygonBounds[k], brick.part))
                continue;
            const Polygon share = intersectPlaneWithBox(grown, plan.normal, glm::dot(plan.polygons[k][0], plan.normal));
            if (share.empty())
                continue;
            const glm::ivec4 rectangle = intersection(core::gl::screenRectangle(boundsOf(share), frame.camera, size), pass.checked);
            if (rectangle.z > 0 && rectangle.w > 0)
                addRun(pass.runs, {g.programOf[k], g.starts[k], g.starts[k + 1] - g.starts[k], rectangle});
        }
        if (!pass.entry.empty() || !pass.runs.empty())
            passes.push_back(std::move(pass));
    }
    return passes;
}

void SliceRenderer::compositeState(const Frame& frame) const
{
    glBindVertexArray(vertexArray_.name());
    glEnable(GL_BLEND);
    if (frame.scene.compositing == core::Compositing::Mip) {
        glBlendEquation(GL_MAX);
        glBlendFunc(GL_ONE, GL_ONE);
    } else {
        // Front to back, premultiplied: dst += (1 - dst.a) * src.
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    }
    if (frame.depthSkip) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GEQUAL);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glDisable(GL_CULL_FACE);
    if (frame.checks || frame.depthSkip) {
        glStencilFunc(GL_EQUAL, 0, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
}

void SliceRenderer::beginFrame(const Frame& frame, bool newFrame)
{
    glClearColor(0, 0, 0, 0);
    if (frame.checks || frame.depthSkip) {
        prepareDepthStencil(frame.target);
        glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
        glViewport(0, 0, frame.target.size().x, frame.target.size().y);
        glClearStencil(0);
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        // A new frame starts clear; one that goes on keeps its colour, its marks and its depth.
        if (newFrame)
            glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDepthMask(GL_FALSE);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, 0, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    } else {
        frame.target.bind();
        if (newFrame)
            glClear(GL_COLOR_BUFFER_BIT);
    }
    core::gl::lap(clock_, core::gl::Stage::Clear);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(vertexArray_.name());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.name());
    const std::vector<glm::vec3>& vertices = frame.geometry.vertices;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(glm::vec3)), vertices.data(), GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    if (frame.depthSkip && newFrame) {
        drawVisibleFaces(frame, !frame.layout && frame.checks);
        core::gl::lap(clock_, core::gl::Stage::Proxy);
    }
}

void SliceRenderer::drawPass(const Frame& frame, const Pass& pass, const std::function<void(const Run&)>& draw)
{
    const core::Scene& scene = frame.scene;
    if (pass.brick) {
        const std::optional<int> stackAxis =
            frame.settings.method == SlicingMethod::Axis2D ? std::optional<int>(frame.plan.stackAxis) : std::nullopt;
        const core::BrickLayout& layout = *frame.layout;
        const glm::ivec3 b = pass.brick->brick;
        glActiveTexture(GL_TEXTURE0 + kScalarUnit);
        glBindTexture(stackAxis ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_3D, textures_.scalarBrick(layout, b, stackAxis));
        if (scene.needsGradients() && !scene.gradientsOnTheFly) {
            glActiveTexture(GL_TEXTURE0 + core::gl::kGradientUnit);
            glBindTexture(stackAxis ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_3D,
                          textures_.gradientBrick(*scene.gradients, scene.gradientPacking, layout, b, stackAxis));
        }
        // The part, open to infinity where it meets the clip box's faces: a fragment there is
        // the unbricked frame's whatever its position's rounding.
        const core::Box clip = scene.worldClipBox();
        const core::Box& part = pass.brick->part;
        glm::vec3 lo(part.min), hi(part.max);
        for (int a = 0; a < 3; ++a) {
            if (part.min[a] == clip.min[a])
                lo[a] = -kFar;
            if (part.max[a] == clip.max[a])
                hi[a] = kFar;
        }
        for (const core::gl::Program* p : {frame.programs.planes, frame.programs.interior}) {
            p->use();
            p->set("uBrickOrigin", glm::vec3(layout.textureOrigin(b)));
            p->set("uBrickDims", glm::vec3(layout.textureDims(b)));
            p->set("uPartMin", lo);
            p->set("uPartMax", hi);
        }
    }
    // Bricked, every draw within its rectangle.
    if (pass.brick)
        glEnable(GL_SCISSOR_TEST);
    if (!pass.entry.empty()) {
        frame.programs.planes->use();
        frame.programs.planes->set("uEntryFaces", 1.0f);
        for (const Run& run : pass.entry)
            draw(run);
        frame.programs.planes->use();
        frame.programs.planes->set("uEntryFaces", 0.0f);
    }
    for (const Run& run : pass.runs)
        draw(run);
    glDisable(GL_SCISSOR_TEST);
}

SlicePlan SliceRenderer::draw(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                              const core::gl::Framebuffer& target)
{
    checkDrawable(scene);
    bricks_ = {};
    const bool mip = scene.compositing == core::Compositing::Mip;
    const bool preintegrated = scene.classifier.classification == core::Classification::Preintegrated;
    // Empty space is skipped: planes are cut to the bricks the classifier can show (DVR) or the
    // window leaves above 0 (MIP). Not with labels or overlays, whose regions and maps lie where
    // the intensity's classifier may show nothing (a gradient classification skips it: its opacity
    // is bounded by the value's, core::Classifier::maxOpacity).
    const core::EmptySpace* empty = settings.skipEmptySpace && scene.skipsEmptySpace()
                                        ? &textures_.emptySpace(scene.classifier, scene.worldClipBox(), mip)
                                        : nullptr;
    const bool bricked = settings.brickSize > 0;
    const SlicePlan plan = planSlices(scene, camera, settings, empty);
    const core::gl::ScopedRenderState restore;
    Frame frame{scene, camera, settings, plan, target, setUpPrograms(scene, camera, plan, bricked), {}, false, false, std::nullopt};
    if (bricked)
        frame.layout = core::BrickLayout::make(scene.volume->dims(), settings.brickSize, sliceApron(scene, camera, plan));
    // Empty space in front of and behind the visible bricks (view-aligned planes are cut to their
    // bounds only: cut per brick, the many small polygons cost more than their fragments saved).
    // The visible bricks' faces that face the camera write their depth first, and plane fragments
    // in front of the nearest fail the depth test; in one texture, those that face away write
    // their farthest offset along the normal, and the saturation passes mark the pixels the planes
    // have passed. Every sample skipped is transparent. Not pre-integrated (a segment reaches on
    // into the next brick), nor with the near plane cutting the visible bounds (a ray could start
    // in a brick).
    frame.depthSkip = plan.stackAxis < 0 && empty && !preintegrated && !empty->fillsBounds && !plan.polygons.empty() &&
                      beyondNearPlane(plan.region, camera);
    frame.geometry = geometryOf(camera, plan, frame.programs, empty, frame.depthSkip, !bricked);
    // Early termination (DVR): a pass marks in the stencil the pixels that have saturated (what
    // later planes would add is at most 1 - earlyExit), or whose ray has left the visible bricks;
    // later planes skip them. In one texture every few planes, bricked before each brick.
    const bool bound = settings.earlyExit < 1.0;
    frame.checks = !mip && (bricked ? bound : (bound || frame.depthSkip) && plan.planeEnds.size() > kPlanesPerSaturationCheck);
    const std::vector<Pass> passes = bricked ? brickPasses(frame, empty) : batches(frame);
    frame.checks = frame.checks && passes.size() > 1;
    const std::size_t first = bricked ? std::min(settings.span.first, passes.size()) : 0;
    if (bricked)
        bricks_ = {passes.size(), frame.layout->count(), passes.size()};
    core::gl::lap(clock_, core::gl::Stage::Setup);
    beginFrame(frame, first == 0);
    samples_ = 0;
    if (first == passes.size()) {
        glDisable(GL_STENCIL_TEST);
        return plan;
    }
    compositeState(frame);
    const float earlyExit = bound ? static_cast<float>(settings.earlyExit) : 2.0f;  // 2: never
    const core::gl::Program* saturated =
        frame.checks ? &programs_.get({.vertexStage = "common_fullscreen.vert",
                                       .fragmentStage = "slicer_saturated.frag",
                                       .chunks = {},
                                       .features = frame.depthSkip && !bricked
                                                       ? shaders::Features{}.enable(shaders::Feature::Farthest)
                                                       : shaders::Features{}})
                     : nullptr;
    SampleCounter counter(countSamples_);
    const core::gl::Program* current = nullptr;
    const auto drawRun = [&](const Run& run) {
        if (current != run.program)
            run.program->use();
        current = run.program;
        if (run.scissor)
            glScissor(run.scissor->x, run.scissor->y, run.scissor->z, run.scissor->w);
        counter.draw(run.first, run.count);
    };
    // Bricked, a check is before every n-th brick, over the rectangles up to the next one.
    const std::size_t every = bricked ? core::gl::checkInterval(passes.size()) : 1;
    runPasses(
        {.count = passes.size(),
         .span = bricked ? settings.span : core::BrickSpan{},
         .checks = frame.checks,
         .checkEvery = every,
         .rectangle = [&](std::size_t i) { return passes[i].checked; },
         .check =
             [&](std::size_t i, const glm::ivec4& checked) {
                 markSaturated(*saturated, target, earlyExit, checked, passes[i].nextPlane);
                 glBindFramebuffer(GL_FRAMEBUFFER, saturation_.composite());
                 compositeState(frame);
                 current = nullptr;
             },
         .draw =
             [&](std::size_t i) {
                 drawPass(frame, passes[i], drawRun);
                 current = nullptr;
             }},
        bricked);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    samples_ = counter.total();
    core::gl::lap(clock_, core::gl::Stage::Sampling);
    return plan;
}

}  // namespace cornrow::slicer
