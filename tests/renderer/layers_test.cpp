// Overlays and gradient-magnitude classification end to end: an overlay on another grid lands
// where its world coordinates say in every mode; each operator agrees with its CPU twin; a 2D
// function keeps its mean opacity when the step halves (opacity corrected) in every mode; a frame
// without layers compiles and uploads nothing of them; and, on Colin27, every mode is within
// 35 dB of the reference with a 2 mm activation map mixed and masked, with a 2D function that
// picks ch2bet's surface by its gradient magnitude, and with gradient-magnitude opacity.

#include "core/gl/headless_context.h"
#include "core/image/image_metrics.h"
#include "datasets/volume_spec.h"
#include "renderer/renderer.h"
#include "renderer/scene_builder.h"
#include "slicer/slice_view.h"
#include "support/mricron_data.h"
#include "support/render_modes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace cornrow;
using renderer::Mode;

namespace {

constexpr std::array kModes{Mode::Axis2D, Mode::Axis3D, Mode::ViewAligned, Mode::Ray, Mode::Reference};

core::TransferFunction clear()
{
    return core::TransferFunction({{0.0, {0, 0, 0, 0}}, {1.0, {0, 0, 0, 0}}}, "clear");
}

// The opacity-weighted centre of an image, in pixels (x right, row down from the top).
glm::dvec2 centroid(const core::Image& image)
{
    glm::dvec2 sum(0.0);
    double weight = 0.0;
    for (int row = 0; row < image.height(); ++row)
        for (int x = 0; x < image.width(); ++x) {
            const double a = image.at(x, row).a;
            sum += a * glm::dvec2(x + 0.5, row + 0.5);
            weight += a;
        }
    return weight > 0.0 ? sum / weight : glm::dvec2(-1.0);
}

double meanOpacity(const core::Image& image)
{
    double sum = 0.0;
    for (int row = 0; row < image.height(); ++row)
        for (int x = 0; x < image.width(); ++x)
            sum += image.at(x, row).a;
    return sum / (static_cast<double>(image.width()) * image.height());
}

}  // namespace

TEST_CASE("the operators' CPU twins combine as their definitions say", "[layers]")
{
    using core::OverlayOperator;
    const glm::dvec4 below(0.2, 0.4, 0.6, 0.5), layer(1.0, 0.0, 0.0, 0.25), none(0.0);
    // Mix: opacities as independent layers, colours by extinction; a clear layer changes nothing.
    const glm::dvec4 mixed = core::combineLayer(OverlayOperator::Mix, below, layer, true, 1.0);
    CHECK(mixed.a == Approx(1.0 - 0.5 * 0.75));
    const double tb = -std::log(0.5), tl = -std::log(0.75);
    CHECK(mixed.r == Approx((0.2 * tb + 1.0 * tl) / (tb + tl)));
    const glm::dvec4 unchanged = core::combineLayer(OverlayOperator::Mix, below, none, true, 1.0);
    CHECK(unchanged.r == Approx(below.r));
    CHECK(unchanged.a == Approx(below.a));
    // An opaque layer mixed in is opaque, and its weight finite.
    CHECK(core::combineLayer(OverlayOperator::Mix, below, {1, 1, 1, 1}, true, 1.0).a == 1.0);
    // Max per premultiplied component; over; sum clamped; mask.
    const glm::dvec4 max = core::combineLayer(OverlayOperator::Max, below, layer, true, 1.0);
    CHECK(max.a == Approx(0.5));
    CHECK(max.r * max.a == Approx(0.25));
    const glm::dvec4 over = core::combineLayer(OverlayOperator::Over, below, layer, true, 1.0);
    CHECK(over.a == Approx(0.25 + 0.75 * 0.5));
    CHECK(core::combineLayer(OverlayOperator::Sum, below, layer, true, 4.0).a == 1.0);
    CHECK(core::combineLayer(OverlayOperator::Mask, below, layer, false, 1.0).a == 0.0);
    CHECK(core::combineLayer(OverlayOperator::Mask, below, layer, true, 1.0) == below);
}

TEST_CASE("a 2D transfer function's boxes weigh as the contract says", "[layers]")
{
    const core::TransferFunction2D tf({{{0.2, 0.6}, {0.5, 1.0}, {1, 0.5, 0, 0.8}, 0.5}}, "test");
    CHECK(tf.evaluate(0.4, 0.75).a == Approx(0.8));  // the middle: weight 1
    CHECK(tf.evaluate(0.1, 0.75).a == 0.0);           // outside t
    CHECK(tf.evaluate(0.4, 0.4).a == 0.0);            // outside g
    // Soft 0.5: the weight falls over the outer quarter of the width on each side.
    CHECK(tf.evaluate(0.25, 0.75).a == Approx(0.8 * 0.5));
    CHECK_THROWS_WITH(core::TransferFunction2D({{{0.5, 1.5}, {0, 1}, {1, 1, 1, 1}, 0}}, "f.json"),
                      "f.json: box 0 spans t [0.5, 1.5], outside its axis: expected 0 <= t0 < t1 <= 1");
    CHECK_THROWS_WITH(core::TransferFunction2D({{{0, 1}, {0.5, 0.5}, {1, 1, 1, 1}, 0}}, "f.json"),
                      Catch::Contains("spans g [0.5, 0.5]"));
    const core::TransferFunction2D back = core::TransferFunction2D::fromJson(tf.toJson(), "again");
    CHECK(back.boxes() == tf.boxes());
}

TEST_CASE("an overlay on another grid lands where its world coordinates say, in every mode", "[gl][layers]")
{
    const auto context = core::gl::HeadlessContext::create();
    // A clear 64 mm cube, and a blob on a 3 x 2.5 x 3.5 mm grid placed elsewhere, at (10, -6, 4).
    const core::Volume cube = datasets::loadVolume("synthetic:constant:n=32,spacing=2,2,2,origin=-31,-31,-31,value=0");
    const core::Volume blob =
        datasets::loadVolume("synthetic:blobs:dims=20x24x18,spacing=3,2.5,3.5,origin=-25,-28,-27,at=10,-6,4,radius=5");
    renderer::SceneCache data(cube, nullptr, {&blob});
    renderer::SceneSettings settings;
    settings.transferFunction = clear();
    settings.overlays.resize(1);
    settings.overlays[0].window = core::IntensityWindow{0.5, 1.0};
    settings.overlays[0].transferFunction = core::TransferFunction::preset("ramp");
    const glm::ivec2 size{64, 64};
    const core::Camera camera = core::makeCamera({core::Projection::Ortho, 0.0, 0.0, 1.0, core::View::Superior}, cube.extent(), size,
                                                 cube.boxAxes().axes);
    // Where the world point is drawn: world -> the cube's voxel index -> its centred box -> clip.
    const glm::dvec3 index(glm::inverse(cube.indexToWorld()) * glm::dvec4(10.0, -6.0, 4.0, 1.0));
    const glm::dvec3 box = (index + 0.5) * cube.spacing() - 0.5 * cube.extent();
    const glm::dvec4 clip = camera.viewProjection() * glm::dvec4(box, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    const glm::dvec2 expected((ndc.x * 0.5 + 0.5) * size.x, (0.5 - ndc.y * 0.5) * size.y);
    renderer::Renderer r(cube);
    for (const Mode mode : kModes) {
        const renderer::Sampling sampling;
        const core::Image image = r.render(mode, renderer::buildScene(data, mode, settings, sampling), camera, sampling, size);
        const glm::dvec2 at = centroid(image);
        INFO(test::name(mode) << ": drawn at " << at.x << ", " << at.y << "; expected " << expected.x << ", " << expected.y);
        CHECK(glm::length(at - expected) < 0.5);
    }
}

TEST_CASE("an overlay over a 2D slice lands where its world coordinates say, and a mask keeps the grey within it", "[gl][layers]")
{
    const auto context = core::gl::HeadlessContext::create();
    // A ramp along x under the blob of the test above, sliced axially through the blob's centre.
    const core::Volume cube = datasets::loadVolume("synthetic:ramp:n=32,spacing=2,2,2,origin=-31,-31,-31");
    const core::Volume blob =
        datasets::loadVolume("synthetic:blobs:dims=20x24x18,spacing=3,2.5,3.5,origin=-25,-28,-27,at=10,-6,4,radius=5");
    renderer::SceneCache data(cube, nullptr, {&blob});
    renderer::Sampling sampling;
    sampling.slice.plane = core::SlicePlane::Axial;
    sampling.slice.position = (4.0 + 32.0) / 64.0;
    const glm::ivec2 size{128, 128};
    const core::Camera camera = core::makeCamera({}, cube.extent(), size, cube.boxAxes().axes);
    renderer::Renderer r(cube);
    const core::SliceFrame f = renderer::sliceFrameFor(cube, sampling);
    const glm::dvec4 fit(slicer::fitSliceIntoImage(f.size, size));
    const auto worldOf = [&](int x, int row) {
        const glm::dvec2 uv = glm::dvec2((x + 0.5) / size.x, 1.0 - (row + 0.5) / size.y) * glm::dvec2(fit.x, fit.y) +
                              glm::dvec2(fit.z, fit.w);
        const glm::dvec3 p = f.origin + uv.x * f.u + uv.y * f.v;  // the cube's normalised box
        return glm::dvec3(cube.indexToWorld() * glm::dvec4(p * glm::dvec3(cube.dims()) - 0.5, 1.0));
    };
    for (const core::OverlayOperator op : {core::OverlayOperator::Mix, core::OverlayOperator::Mask}) {
        renderer::SceneSettings settings;
        settings.overlays.resize(1);
        settings.overlays[0].window = core::IntensityWindow{0.75, 0.5};  // the map's values 0.5..1: red, opacity 0..1
        settings.overlays[0].transferFunction = core::TransferFunction({{0.0, {1, 0, 0, 0}}, {1.0, {1, 0, 0, 1}}}, "red");
        settings.overlays[0].op = op;
        settings.overlays[0].threshold = 0.5;
        const core::Image image = r.render(Mode::Slice, renderer::buildScene(data, Mode::Slice, settings, sampling), camera, sampling, size);
        // Mix: the red over the grey ramp, where the map is; mask: the grey only where the map reaches 0.5.
        glm::dvec3 sum(0.0);
        double weight = 0.0, outside = 0.0;
        for (int row = 0; row < size.y; ++row)
            for (int x = 0; x < size.x; ++x) {
                const glm::vec4 c = image.at(x, row);
                const double w = op == core::OverlayOperator::Mix ? std::max(c.r - c.g, 0.0f) : c.a;
                sum += w * worldOf(x, row);
                weight += w;
                if (glm::length(glm::dvec2(worldOf(x, row)) - glm::dvec2(10.0, -6.0)) > 8.0)
                    outside += w;
            }
        REQUIRE(weight > 0.0);
        const glm::dvec3 at = sum / weight;
        INFO((op == core::OverlayOperator::Mix ? "mixed" : "masked") << ": at " << at.x << ", " << at.y << " mm; "
                                                                   << outside / weight << " of it beyond 8 mm");
        CHECK(glm::length(glm::dvec2(at) - glm::dvec2(10.0, -6.0)) < 0.5);
        CHECK(outside < 1e-3 * weight);
    }
}

TEST_CASE("every operator agrees with the reference in every mode", "[gl][layers]")
{
    const auto context = core::gl::HeadlessContext::create();
    const core::Volume sphere = datasets::loadVolume("synthetic:sphere:n=32,radius=0.3");
    // Two maps on their own grid: one over the sphere's edge, one beside it.
    const core::Volume a = datasets::loadVolume("synthetic:blobs:n=20,spacing=2,2,2,origin=-4,-4,-4,at=8,16,16,radius=6");
    const core::Volume b = datasets::loadVolume("synthetic:blobs:n=16,spacing=2.5,2.5,2.5,origin=2,2,2,at=20,12,18,radius=8");
    renderer::SceneCache data(sphere, nullptr, {&a, &b});
    const glm::ivec2 size{48, 48};
    const core::Camera camera = core::makeCamera({core::Projection::Perspective, 30.0, 20.0, 1.0, core::View::Superior},
                                                 sphere.extent(), size, sphere.boxAxes().axes);
    renderer::Renderer r(sphere);
    using core::OverlayOperator;
    for (const OverlayOperator op : {OverlayOperator::Mix, OverlayOperator::Max, OverlayOperator::Mask, OverlayOperator::Sum,
                                     OverlayOperator::Over}) {
        renderer::SceneSettings settings;
        settings.transferFunction = core::TransferFunction::preset("mid-band");
        settings.lighting.enabled = true;
        settings.overlays.resize(2);
        settings.overlays[0].op = op;
        settings.overlays[0].threshold = 0.3;
        settings.overlays[0].weight = 0.7;
        settings.overlays[1].transferFunction = core::TransferFunction::preset("ramp");
        const renderer::Sampling sampling = test::stepOf(0.5), exact;
        const core::Image reference =
            r.render(Mode::Reference, renderer::buildScene(data, Mode::Reference, settings, exact), camera, exact, size);
        for (const Mode mode : {Mode::Axis2D, Mode::Axis3D, Mode::ViewAligned, Mode::Ray}) {
            const core::Image image = r.render(mode, renderer::buildScene(data, mode, settings, sampling), camera, sampling, size);
            const double psnr = core::psnr(core::rmse(image, reference));
            INFO("operator " << static_cast<int>(op) << ", " << test::name(mode) << ": " << psnr << " dB");
            CHECK(psnr > 35.0);
        }
    }
}

TEST_CASE("halving the step keeps a 2D function's mean opacity within 2 percent, in every mode", "[gl][layers]")
{
    const auto context = core::gl::HeadlessContext::create();
    const core::Volume shells = datasets::loadVolume("synthetic:shells:n=40,count=3,edge=2");
    renderer::SceneCache data(shells);
    renderer::SceneSettings settings;
    settings.transferFunction2D = core::TransferFunction2D({{{0.1, 1.0}, {0.2, 1.0}, {0.9, 0.8, 0.6, 0.3}, 0.4}}, "test");
    const glm::ivec2 size{48, 48};
    const core::Camera camera = core::makeCamera({core::Projection::Perspective, 20.0, 30.0, 1.0, core::View::Superior},
                                                 shells.extent(), size, shells.boxAxes().axes);
    renderer::Renderer r(shells);
    for (const Mode mode : kModes) {
        std::vector<double> means;
        for (const double step : {1.0, 0.5}) {
            const renderer::Sampling sampling = test::stepOf(step);
            means.push_back(meanOpacity(r.render(mode, renderer::buildScene(data, mode, settings, sampling), camera, sampling, size)));
        }
        INFO(test::name(mode) << ": mean opacity " << means[0] << " at step 1, " << means[1] << " at 1/2");
        CHECK(means[1] > 0.05);
        CHECK(std::abs(means[0] - means[1]) < 0.02 * means[1]);
    }
}

TEST_CASE("a frame without layers compiles and uploads nothing of them", "[gl][layers]")
{
    const auto context = core::gl::HeadlessContext::create();
    const core::Volume sphere = datasets::loadVolume("synthetic:sphere:n=32");
    const core::Volume map = datasets::loadVolume("synthetic:blobs:n=24");
    renderer::SceneCache plain(sphere);
    renderer::SceneCache hidden(sphere, nullptr, {&map});
    renderer::SceneSettings settings;
    renderer::SceneSettings hiding = settings;
    hiding.overlays.resize(1);
    hiding.overlays[0].visible = false;
    const core::Camera camera = core::makeCamera({}, sphere.extent(), {32, 32}, sphere.boxAxes().axes);
    for (const Mode mode : {Mode::Axis2D, Mode::Axis3D, Mode::ViewAligned, Mode::Ray}) {
        INFO(test::name(mode));
        renderer::Renderer withNone(sphere), withHidden(sphere);
        const renderer::Sampling sampling;
        withNone.render(mode, renderer::buildScene(plain, mode, settings, sampling), camera, sampling, {32, 32});
        withHidden.render(mode, renderer::buildScene(hidden, mode, hiding, sampling), camera, sampling, {32, 32});
        CHECK(withHidden.textures().bytesUploaded() == withNone.textures().bytesUploaded());
        for (const auto& [key, entry] : withHidden.programs().entries())
            for (const shaders::Feature f : {shaders::Feature::Overlays, shaders::Feature::OverlayOps, shaders::Feature::TransferFunction2D,
                                             shaders::Feature::GradientOpacity})
                CHECK_FALSE(entry.description.features.has(f));
    }
}

TEST_CASE("overlays and 2D functions are refused where they cannot be drawn, naming what conflicts", "[gl][layers]")
{
    const core::Volume sphere = datasets::loadVolume("synthetic:sphere:n=16");
    const core::Volume map = datasets::loadVolume("synthetic:blobs:n=8");
    renderer::SceneCache data(sphere, nullptr, {&map});
    renderer::SceneSettings settings;
    settings.overlays.resize(1);
    const auto refusal = [&](Mode mode, const renderer::SceneSettings& s, const renderer::Sampling& sampling = {}) {
        try {
            renderer::buildScene(data, mode, s, sampling);
        } catch (const core::SceneError& e) {
            return std::string(e.what());
        }
        return std::string("none");
    };
    renderer::SceneSettings mip = settings;
    mip.compositing = core::Compositing::Mip;
    CHECK(refusal(Mode::Ray, mip).find("drawn in DVR") != std::string::npos);
    renderer::SceneSettings pre = settings;
    pre.classification = core::Classification::Preintegrated;
    CHECK(refusal(Mode::ViewAligned, pre).find("post-classification") != std::string::npos);
    renderer::SceneSettings colours = settings;
    colours.showGradients = true;
    CHECK(refusal(Mode::Axis3D, colours).find("not by the gradient's direction") != std::string::npos);
    renderer::SceneSettings twoD;
    twoD.overlays.resize(1);
    twoD.overlays[0].visible = false;
    twoD.transferFunction2D = core::TransferFunction2D({{{0, 1}, {0, 1}, {1, 1, 1, 1}, 0}}, "t");
    twoD.compositing = core::Compositing::Iso;
    CHECK(refusal(Mode::Ray, twoD).find("drawn in DVR") != std::string::npos);
    twoD.compositing = core::Compositing::Dvr;
    CHECK(refusal(Mode::Ray, twoD) == "none");
}

TEST_CASE("Colin27 with a 2 mm activation map, mixed and masked, and ch2bet's surface by gradient magnitude: every mode "
          "within 35 dB of the reference",
          "[gl][layers][quality]")
{
    const auto context = core::gl::HeadlessContext::create();
    const glm::ivec2 size{96, 96};
    // Two blobs on the MNI 2 mm grid, in world coordinates: in the right parietal and the left frontal cortex.
    const core::Volume activation = datasets::loadVolume(
        "synthetic:blobs:dims=91x109x91,spacing=2,2,2,origin=-90,-126,-72,at=40,-40,55,-35,25,40,radius=12,value=6");
    {
        const core::Volume ch2 = datasets::loadVolume(test::mricronFile("ch2.nii.gz"));
        renderer::SceneCache data(ch2, nullptr, {&activation});
        renderer::Renderer r(ch2);
        const core::Camera camera = core::makeCamera({core::Projection::Perspective, 20.0, 30.0, 1.0, core::View::Superior},
                                                     ch2.extent(), size, ch2.boxAxes().axes);
        for (const core::OverlayOperator op : {core::OverlayOperator::Mix, core::OverlayOperator::Mask}) {
            renderer::SceneSettings settings;
            settings.transferFunction = core::TransferFunction::preset("mr-default");
            settings.lighting.enabled = true;
            settings.overlays.resize(1);
            settings.overlays[0].window = core::IntensityWindow{3.0, 6.0};
            settings.overlays[0].op = op;
            settings.overlays[0].threshold = 1.0;
            const renderer::Sampling defaults;
            const core::Image reference =
                r.render(Mode::Reference, renderer::buildScene(data, Mode::Reference, settings, defaults), camera, defaults, size);
            for (const Mode mode : {Mode::Axis2D, Mode::Axis3D, Mode::ViewAligned, Mode::Ray}) {
                const core::Image image = r.render(mode, renderer::buildScene(data, mode, settings, defaults), camera, defaults, size);
                const double psnr = core::psnr(core::rmse(image, reference));
                INFO("activation " << (op == core::OverlayOperator::Mix ? "mixed" : "masked") << ", " << test::name(mode) << ": "
                                   << psnr << " dB");
                CHECK(psnr > 35.0);
            }
        }
    }
    {
        const core::Volume ch2bet = datasets::loadVolume(test::mricronFile("ch2bet.nii.gz"));
        renderer::SceneCache data(ch2bet);
        renderer::Renderer r(ch2bet);
        const core::Camera camera = core::makeCamera({core::Projection::Perspective, 30.0, 20.0, 1.0, core::View::Left},
                                                     ch2bet.extent(), size, ch2bet.boxAxes().axes);
        // A 2D function's box, and Levoy's modulation of the brain-surface preset.
        for (const bool twoD : {true, false}) {
            renderer::SceneSettings settings;
            if (twoD)
                settings.transferFunction2D = core::TransferFunction2D({{{0.25, 1.0}, {0.15, 1.0}, {0.95, 0.8, 0.7, 0.5}, 0.3}}, "surface");
            else
                settings.transferFunction = core::TransferFunction::preset("brain-surface");
            settings.gradientOpacity = !twoD;
            settings.lighting.enabled = true;
            const renderer::Sampling defaults;
            const core::Image reference =
                r.render(Mode::Reference, renderer::buildScene(data, Mode::Reference, settings, defaults), camera, defaults, size);
            for (const Mode mode : {Mode::Axis2D, Mode::Axis3D, Mode::ViewAligned, Mode::Ray}) {
                const core::Image image = r.render(mode, renderer::buildScene(data, mode, settings, defaults), camera, defaults, size);
                const double psnr = core::psnr(core::rmse(image, reference));
                INFO("ch2bet " << (twoD ? "by a 2D function, " : "with gradient opacity, ") << test::name(mode) << ": " << psnr << " dB");
                CHECK(psnr > 35.0);
            }
        }
    }
}
