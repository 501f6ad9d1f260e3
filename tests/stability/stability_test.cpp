// Numerical stability on stiff and extreme cases (ctest label `stability`). Every case renders in
// every mode (the three slicers, the GPU ray caster, the CPU reference) and checks what it states;
// all of them check that no output holds NaN or Inf, that alpha stays in [0,1], and that each GPU
// mode stays within a stated RMSE of the reference.
#include "core/scene/classifier.h"
#include "core/gl/headless_context.h"
#include "core/image/image_metrics.h"
#include "reference/reference_renderer.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "slicer/slice_plan.h"
#include "support/scenes.h"
#include "support/image_stats.h"
#include "support/render_modes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cornrow;
using test::Mode;

namespace {

constexpr auto kGpuModes = renderer::kGpuVolumeModes;

struct Case {
    core::Scene scene;
    core::GradientVolume gradients;
};

void checkSane(const core::Image& image, const std::string& what)
{
    INFO(what);
    CHECK(test::allFinite(image));
    for (const auto& p : image.pixels()) {
        if (!(p.a >= 0.0f && p.a <= 1.0f + 1e-5f)) {
            FAIL_CHECK("alpha " << p.a << " outside [0,1]");
            return;
        }
    }
}

// Renders every mode, checks sanity, and checks each GPU mode against the reference; returns the
// largest RMSE.
double checkAllModes(const core::Scene& scene, const test::ViewSettings& v, double bound, const std::string& label)
{
    const auto reference = test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 16));
    checkSane(reference, label + " reference");
    double worst = 0.0;
    for (Mode m : kGpuModes) {
        if (renderer::isSlicer(m) && scene.compositing == core::Compositing::Iso)
            continue;  // isosurfaces are the ray caster's (and the reference's)
        const auto image = test::renderWith(m, scene, v);
        checkSane(image, label + " " + test::name(m));
        INFO(label << " " << test::name(m));
        const double e = core::rmse(image, reference);
        CHECK(e < bound);
        worst = std::max(worst, e);
    }
    return worst;
}

}  // namespace

TEST_CASE("opacity correction at opacity 0 and 1 for ds/ds0 from 1e-4 to 1e3", "[stability]")
{
    for (double ratio : {1e-4, 1e-2, 0.5, 1.0, 7.0, 1e3}) {
        CHECK(core::correctOpacity(0.0, ratio) == 0.0);
        CHECK(core::correctOpacity(1.0, ratio) == 1.0);
        const double a = core::correctOpacity(0.999999, ratio);
        CHECK(std::isfinite(a));
        CHECK(a >= 0.0);
        CHECK(a <= 1.0);
    }
    CHECK(core::correctOpacity(0.5, 1e-4) == Approx(1e-4 * std::log(2.0)).epsilon(1e-3));
    CHECK(core::correctOpacity(0.5, 1e3) == 1.0);
    CHECK(core::correctOpacity(std::nan(""), 2.0) == 0.0);

    // On the GPU: a transfer function of opacity 1 gives alpha exactly 1, of opacity 0 exactly 0,
    // at a ratio of 1/64 (fine ray steps) and of 1000 (planes 1000 voxels of ds0 apart).
    const auto context = core::gl::HeadlessContext::create();
    const auto cube = datasets::loadVolume("synthetic:constant:n=8");
    const auto tall = datasets::loadVolume("synthetic:constant:dims=8x8x4,spacing=1,1,1000");
    for (double opacity : {0.0, 1.0}) {
        const core::TransferFunction tf({{0.0, {1, 1, 1, opacity}}}, "flat");
        const auto scene = test::sceneOf(cube, tf, {0.5, 1.0});
        test::ViewSettings v;
        v.size = {16, 16};
        v.azimuth = 20;
        const auto fine = test::renderWith(Mode::Ray, scene, v, test::stepOf(1.0 / 64));
        CHECK(fine.at(8, 8).a == static_cast<float>(opacity));
        const auto tallScene = test::sceneOf(tall, tf, {0.5, 1.0});
        v.azimuth = 0;
        const auto coarse = test::renderWith(Mode::Axis3D, tallScene, v);
        CHECK(coarse.at(8, 8).a == static_cast<float>(opacity));
        checkSane(coarse, "ratio 1000");
    }
}

TEST_CASE("thousands of faint slices: float targets hold the image, 8-bit targets lose it", "[stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    const auto scene = test::sceneOf(ml, core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.05}}}, "faint"), {0.5, 1.0});
    test::ViewSettings v;
    v.azimuth = 30;
    v.size = {32, 32};
    const auto reference = test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 16));
    renderer::Sampling sampling;
    sampling.slices = 4000;  // 1/125 voxel apart: each slice carries about 1e-4 of opacity
    const auto f32 = test::renderWith(Mode::ViewAligned, scene, v, sampling);
    const auto f16 = test::renderWith(Mode::ViewAligned, scene, v, sampling, core::gl::ColorFormat::RGBA16F);
    const auto u8 = test::renderWith(Mode::ViewAligned, scene, v, sampling, core::gl::ColorFormat::RGBA8);
    const double e32 = core::rmse(f32, reference), e16 = core::rmse(f16, reference), e8 = core::rmse(u8, reference);
    WARN("4000 view-aligned slices, RMSE against the reference: RGBA32F " << e32 << ", RGBA16F " << e16 << ", RGBA8 "
         << e8 << " (mean alpha: reference " << test::mean(reference, 3) << ", 8-bit " << test::mean(u8, 3) << ")");
    CHECK(e32 < 1e-3);
    CHECK(e8 > 0.1);  // the image is lost: contributions below half an 8-bit step round away
}

TEST_CASE("stiff transfer functions, zero window width, zero gradients", "[stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    test::ViewSettings v;
    v.azimuth = 30;
    v.elevation = 20;
    v.size = {48, 48};
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    // A jump from 0 to full opacity within one value: the sum becomes a surface.
    const core::TransferFunction jump({{0.5, {1, 0.8, 0.6, 0}}, {0.5, {1, 0.8, 0.6, 1}}}, "jump");
    // Stiff: the slicers and the reference disagree by where their samples land on the jump;
    // bounded by the silhouette's share of the picture.
    checkAllModes(test::sceneOf(ml, jump, {0.5, 1.0}), v, 0.15, "jump");
    // Window width 0: a step at the centre, no division by zero.
    checkAllModes(test::sceneOf(ml, core::TransferFunction::preset("ramp"), {0.5, 0.0}), v, 0.15, "window 0");
    // A constant volume, lit: every gradient is zero and every sample stays unlit.
    const auto constant = datasets::loadVolume("synthetic:constant:n=16");
    Case lit{test::sceneOf(constant, core::TransferFunction({{0, {0.6, 0.6, 0.6, 0.1}}}, "grey"), {0.5, 1.0}), {}};
    lit.gradients = gradients::computeGradients(constant);
    lit.scene.gradients = &lit.gradients;
    lit.scene.lighting.enabled = true;
    // The slicers differ from the reference only along the box's silhouette, where their planes
    // end (4e-3 RMSE at 48x48 on llvmpipe 22.3, the whole box in view).
    checkAllModes(lit.scene, v, 6e-3, "constant lit");
    const auto image = test::renderWith(Mode::ViewAligned, lit.scene, v);
    CHECK(image.at(24, 24).r == Approx(0.6 * image.at(24, 24).a).epsilon(1e-4));  // unlit colour
}

TEST_CASE("NaN, Inf and values at the type's limits", "[stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    test::ViewSettings v;
    v.azimuth = 30;
    v.size = {32, 32};
    auto nan = datasets::loadVolume("synthetic:marschner-lobb:n=16");
    for (int i = 0; i < 16; ++i) {
        nan.setValue(nan.index(i, 8, 8), std::numeric_limits<double>::quiet_NaN());
        nan.setValue(nan.index(8, i, 8), std::numeric_limits<double>::infinity());
        nan.setValue(nan.index(8, 8, i), -std::numeric_limits<double>::infinity());
    }
    Case c{test::sceneOf(nan, core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.1}}}, "faint"), {0.5, 1.0}), {}};
    c.gradients = gradients::computeGradients(nan);
    c.scene.gradients = &c.gradients;
    c.scene.lighting.enabled = true;
    checkAllModes(c.scene, v, 0.02, "NaN and Inf voxels");

    auto limits = datasets::loadVolume("synthetic:ramp:n=16,type=int16");
    limits.setValue(0, -32768);
    limits.setValue(1, 32767);
    checkAllModes(test::sceneOf(limits, core::TransferFunction::preset("ramp"), {0.0, 65535.0}), v, 0.02, "int16 limits");
    auto huge = datasets::loadVolume("synthetic:sphere:n=16");
    for (std::size_t i = 0; i < huge.voxelCount(); ++i)
        huge.setValue(i, huge.value(i) * 3e38);
    // The window keeps the top half of a 16^3 sphere's edge: a thin shell, where axis-aligned
    // planes at 30 degrees show their cornrows (0.04 RMSE on llvmpipe 22.3).
    checkAllModes(test::sceneOf(huge, core::TransferFunction::preset("ramp"), {1.5e38, 3e38}), v, 0.06, "float near its maximum");
}

TEST_CASE("one-voxel-thick and 1x1x1 volumes, 100:1 spacing", "[stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    test::ViewSettings v;
    v.azimuth = 30;
    v.elevation = 20;
    v.size = {32, 32};
    const core::TransferFunction faint({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.3}}}, "faint");
    const auto slab = datasets::loadVolume("synthetic:ramp:dims=16x16x1");
    checkAllModes(test::sceneOf(slab, faint, {0.5, 1.0}), v, 0.02, "one voxel thick");
    const auto one = datasets::loadVolume("synthetic:constant:n=1");
    const auto scene = test::sceneOf(one, core::TransferFunction({{0, {1, 1, 1, 0.5}}}, "half"), {0.5, 1.0});
    // One voxel: a single plane. At an oblique view the rays that cross only the box's side faces
    // meet no plane at all in the axis-aligned modes (0.13 RMSE on llvmpipe 22.3); finite still.
    checkAllModes(scene, v, 0.15, "1x1x1");
    // Straight through the single voxel along z: exactly its opacity.
    test::ViewSettings axial;
    axial.size = {8, 8};
    CHECK(test::renderWith(Mode::Ray, scene, axial).at(4, 4).a == Approx(0.5).epsilon(1e-5));
    CHECK(test::renderWith(Mode::ViewAligned, scene, axial).at(4, 4).a == Approx(0.5).epsilon(1e-5));
    const auto anisotropic = datasets::loadVolume("synthetic:sphere:dims=32x32x8,spacing=1,1,100");
    checkAllModes(test::sceneOf(anisotropic, faint, {0.5, 1.0}), v, 0.05, "spacing 100:1");
}

TEST_CASE("views exactly along an axis and at 45 degrees: the stack choice is stable", "[stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=24");
    const auto scene = test::sceneOf(ml, core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.1}}}, "faint"), {0.5, 1.0});
    for (const auto& [az, el] : {std::pair{0.0, 0.0}, std::pair{45.0, 0.0}, std::pair{90.0, 0.0}, std::pair{0.0, 90.0},
                                 std::pair{45.0, 35.264389682754654}, std::pair{-45.0, 0.0}, std::pair{135.0, 0.0}}) {
        test::ViewSettings v;
        v.azimuth = az;
        v.elevation = el;
        v.size = {32, 32};
        const auto camera = test::cameraFor(scene, v);
        // The stack is the one most nearly facing the camera (at a tie, either of the tied).
        const auto plan = slicer::planSlices(scene, camera, {slicer::SlicingMethod::Axis2D, {}, {}});
        const glm::dvec3 facing = glm::abs(camera.forward);
        REQUIRE(plan.stackAxis >= 0);
        CHECK(facing[plan.stackAxis] >= std::max({facing.x, facing.y, facing.z}) - 1e-9);
        const auto a = test::renderWith(Mode::Axis2D, scene, v);
        const auto b = test::renderWith(Mode::Axis2D, scene, v);
        CHECK(a.pixels() == b.pixels());
        checkAllModes(scene, v, 0.01, "azimuth " + std::to_string(az) + ", elevation " + std::to_string(el));
    }
}

TEST_CASE("the camera inside the volume", "[stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=24");
    auto scene = test::sceneOf(ml, core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.1}}}, "faint"), {0.5, 1.0});
    test::ViewSettings v;
    v.projection = core::Projection::Perspective;
    v.zoom = 20;
    v.azimuth = 10;
    v.size = {32, 32};
    checkAllModes(scene, v, 0.01, "inside");
    // Pre-integrated slicers draw no entry faces with the eye inside the box: the stretch from the
    // eye to the first plane is left out (0.0014 RMSE on llvmpipe 22.3).
    scene.classifier.classification = core::Classification::Preintegrated;
    checkAllModes(scene, v, 0.01, "inside, pre-integrated");
}

TEST_CASE("the reference is deterministic", "[stability]")
{
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=24");
    const auto scene = test::sceneOf(ml, core::TransferFunction::preset("mid-band"), {0.5, 1.0});
    test::ViewSettings v;
    v.azimuth = 33;
    v.size = {24, 24};
    const auto a = test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 8));
    const auto b = test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 8));
    CHECK(a.pixels() == b.pixels());
}

TEST_CASE("pre-integration: a band narrower than a table texel, an opacity of 1 at one point only", "[stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    test::ViewSettings v;
    v.azimuth = 30;
    v.elevation = 20;
    v.size = {48, 48};
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    // A fifth of a texel of the 256-entry pre-integration table, off its grid (and below the
    // 1024-entry post-classification table's texel too).
    const double centre = 128.3 / 255.0, width = 0.2 / 255.0;
    const core::TransferFunction thin({{centre - width / 2, {1, 0.9, 0.8, 0}}, {centre, {1, 0.9, 0.8, 0.8}},
                                       {centre + width / 2, {1, 0.9, 0.8, 0}}}, "thin");
    // Opacity 1 at t = 0.5 and nowhere else: -ln(1 - a) is infinite there but integrable, so a ray
    // through it keeps a finite optical depth; a sample that lands on it is opaque.
    const core::TransferFunction point({{0.4, {0.8, 0.9, 1, 0}}, {0.5, {0.8, 0.9, 1, 1}}, {0.6, {0.8, 0.9, 1, 0}}}, "point");
    for (const auto& [tf, label] : {std::pair{thin, "band of a fifth of a texel"}, std::pair{point, "opacity 1 at a point"}}) {
        auto scene = test::sceneOf(ml, tf, {0.5, 1.0});
        double worst[2] = {};
        for (const auto c : {core::Classification::Post, core::Classification::Preintegrated}) {
            scene.classifier.classification = c;
            const bool pre = c == core::Classification::Preintegrated;
            // Measured on llvmpipe 22.3: the thin band 0.016 pre-integrated (smeared over a
            // texel, its integral kept) against 0.03 post (samples miss it); the point 0.016 and 0.034.
            worst[pre] = checkAllModes(scene, v, pre ? 0.03 : 0.1, std::string(label) + (pre ? " pre-integrated" : " post"));
        }
        WARN(label << ": largest RMSE against the reference over the GPU modes at step 1: post " << worst[0]
                   << ", pre-integrated " << worst[1]);
        CHECK(worst[1] < worst[0]);
    }
}

TEST_CASE("the reference's own error estimate bounds its error", "[stability]")
{
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=24");
    const auto gradients = gradients::computeGradients(ml);
    test::ViewSettings v;
    v.projection = core::Projection::Perspective;
    v.azimuth = 30;
    v.elevation = 20;
    v.size = {32, 32};
    for (const char* preset : {"narrow-band", "step", "mid-band"}) {
        auto scene = test::sceneOf(ml, core::TransferFunction::preset(preset), {0.5, 1.0});
        scene.lighting.enabled = true;
        scene.gradients = &gradients;
        const auto camera = test::cameraFor(scene, v);
        const auto truth = reference::renderReference(scene, camera, v.size, {1.0 / 128});
        for (double step : {1.0 / 4, 1.0 / 16}) {
            const auto r = reference::renderReferenceWithError(scene, camera, v.size, {step});
            const double actual = core::rmse(r.image, truth);
            INFO(preset << " at step " << step << ": estimate " << r.error.rmse << ", actual " << actual);
            CHECK(std::isfinite(r.error.rmse));
            CHECK(actual <= r.error.rmse * 1.05);  // 5% for the truth's own error at 1/128
            CHECK(r.error.comparedStep == 2.0 * step);
        }
    }
}
