#include "raycaster/ray_caster.h"

#include "core/image/image_metrics.h"
#include "core/error.h"
#include "core/gl/headless_context.h"
#include "core/gl/reduced_resolution.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "reference/reference_renderer.h"
#include "slicer/slice_renderer.h"
#include "support/scenes.h"
#include "support/image_stats.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace cornrow;

namespace {

struct View {
    core::Projection projection = core::Projection::Ortho;
    double azimuth = 0.0, elevation = 0.0, zoom = 1.0;
    glm::ivec2 size{48, 48};
};

core::TransferFunction faintRamp(double maxOpacity)
{
    return core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, maxOpacity}}}, "faint");
}

core::Camera cameraFor(const core::Scene& scene, const View& v)
{
    return core::makeCamera({v.projection, v.azimuth, v.elevation, v.zoom, core::View::Superior}, scene.volume->extent(), v.size,
                            scene.volume->boxAxes().axes);
}

core::Image cast(const core::Scene& scene, const View& v, const raycaster::RayCastSettings& s,
                 double* samplesPerRay = nullptr)
{
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(*scene.volume);
    raycaster::RayCaster caster(programs, textures);
    const core::gl::Framebuffer target(v.size, core::gl::ColorFormat::RGBA32F);
    caster.setCountSamples(samplesPerRay != nullptr);
    caster.draw(scene, cameraFor(scene, v), s, target);
    if (samplesPerRay)
        *samplesPerRay = caster.meanSamplesPerRay();
    return target.read();
}

core::Image slice(const core::Scene& scene, const View& v, double step)
{
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(*scene.volume);
    slicer::SliceRenderer renderer(programs, textures);
    const core::gl::Framebuffer target(v.size, core::gl::ColorFormat::RGBA32F);
    renderer.draw(scene, cameraFor(scene, v), {slicer::SlicingMethod::ViewAligned, {}, step}, target);
    return target.read();
}

}  // namespace

TEST_CASE("ray-cast MIP of a constant-value sphere is its value inside the silhouette, 0 outside", "[gl][raycaster]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=32,value=0.7,radius=0.3");
    auto scene = test::sceneOf(sphere, core::TransferFunction::preset("ramp"));
    scene.compositing = core::Compositing::Mip;
    for (double azimuth : {0.0, 45.0, 90.0}) {
        View v;
        v.azimuth = azimuth;
        v.size = {64, 64};
        const auto image = cast(scene, v, {});
        CHECK(test::allFinite(image));
        // Ortho fits the projected box: the image is `across` box widths wide.
        const double across = 2.0 / cameraFor(scene, v).projectionMatrix[0][0] / sphere.extent().x;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const double r = std::hypot(x + 0.5 - 32, y + 0.5 - 32) / 64 * across;
                if (r < 0.2)
                    CHECK(image.at(x, y).r == Approx(0.7).margin(1e-4));
                else if (r > 0.36)
                    CHECK(image.at(x, y).r == 0.0f);
            }
    }
}

TEST_CASE("halving the step changes the DVR image by shrinking amounts", "[gl][raycaster]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    const auto scene = test::sceneOf(ml, faintRamp(0.1));
    View v;
    v.azimuth = 30;
    v.elevation = 20;
    std::vector<core::Image> images;
    const std::vector<double> steps{4.0, 2.0, 1.0, 0.5, 0.25, 0.125, 0.0625};
    for (double step : steps)
        images.push_back(cast(scene, v, {.step = step, .jitter = false, .earlyExit = 1.0}));
    std::vector<double> change;
    for (std::size_t k = 0; k + 1 < images.size(); ++k)
        change.push_back(core::rmse(images[k], images[k + 1], core::Channels::Rgba));
    std::string orders;
    for (std::size_t k = 0; k + 1 < change.size(); ++k) {
        CHECK(change[k + 1] < change[k]);
        orders += " " + std::to_string(std::log2(change[k] / change[k + 1]));
    }
    WARN("DVR change when the step halves (4 -> 1/16 voxel): " << change.front() << " ... " << change.back()
         << "; observed orders" << orders);
}

TEST_CASE("ray caster and view-aligned slicer at matched spacing evaluate nearly the same sum", "[gl][raycaster]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    const auto scene = test::sceneOf(ml, faintRamp(0.1));
    // Azimuth 0, ortho: both take the midpoints of the same unit intervals along every ray.
    View v;
    const double same = core::rmse(cast(scene, v, {.step = 1.0, .jitter = false, .earlyExit = 1.0}), slice(scene, v, 1.0), core::Channels::Rgba);
    CHECK(same < 1e-5);
    // Oblique: inside the box both are midpoint sums with the same ds at another phase, which
    // moves each by about the step-refinement change. At the box boundary they differ by up to one
    // sample: the slicer's planes stop at fixed offsets, the ray's last interval ends at the exit.
    // One sample of this transfer function carries at most opacity 0.1: that bounds every pixel.
    v.azimuth = 30;
    v.elevation = 20;
    const auto ray1 = cast(scene, v, {.step = 1.0, .jitter = false, .earlyExit = 1.0});
    const auto view1 = slice(scene, v, 1.0);
    double worst = 0;
    for (std::size_t i = 0; i < ray1.pixels().size(); ++i)
        worst = std::max(worst, static_cast<double>(std::abs(ray1.pixels()[i].a - view1.pixels()[i].a)));
    const double oblique = core::rmse(ray1, view1, core::Channels::Rgba);
    // Refined, both converge to the same integral.
    const double refined = core::rmse(cast(scene, v, {.step = 1.0 / 16, .jitter = false, .earlyExit = 1.0}),
                                      slice(scene, v, 1.0 / 8), core::Channels::Rgba);
    WARN("ray against view-aligned at matched spacing 1: azimuth 0 RMSE " << same << "; azimuth 30 RMSE " << oblique
         << ", largest alpha difference " << worst << "; ray 1/16 against view 1/8: " << refined);
    CHECK(worst <= 0.1);
    CHECK(oblique < 0.01);
    CHECK(refined < oblique / 4);
}

TEST_CASE("the isosurface of a sphere lands at the analytic radius", "[gl][raycaster]")
{
    const auto context = core::gl::HeadlessContext::create();
    // Value 1 inside radius 0.35 of the box, falling linearly over one voxel: 0.5 on the radius.
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=64,radius=0.35");
    auto scene = test::sceneOf(sphere, core::TransferFunction::preset("ramp"));
    scene.compositing = core::Compositing::Iso;
    scene.iso = 0.5;
    for (double azimuth : {0.0, 30.0}) {
        View v;
        v.azimuth = azimuth;
        v.size = {128, 128};  // two pixels per voxel
        const auto image = cast(scene, v, {.step = 1.0, .jitter = false, .earlyExit = 0.99});
        double hit = 0;
        for (const auto& p : image.pixels())
            hit += p.a;
        // The silhouette's area gives its radius, in voxels: ortho fits the projected box, the
        // image is `across` voxels wide.
        const double across = 2.0 / cameraFor(scene, v).projectionMatrix[0][0];
        const double radius = std::sqrt(hit / std::numbers::pi) * across / 128.0;
        WARN("isosurface radius at azimuth " << azimuth << ": " << radius << " voxels (analytic 22.4)");
        CHECK(radius == Approx(22.4).margin(0.25));
    }
}

TEST_CASE("early termination changes alpha by less than 1 - A and saves samples", "[gl][raycaster]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    const auto scene = test::sceneOf(ml, faintRamp(0.5));
    View v;
    v.azimuth = 20;
    double samplesAll = 0, samplesEarly = 0;
    const auto all = cast(scene, v, {.step = 0.5, .jitter = false, .earlyExit = 1.0}, &samplesAll);
    const auto early = cast(scene, v, {.step = 0.5, .jitter = false, .earlyExit = 0.99}, &samplesEarly);
    double worst = 0;
    for (std::size_t i = 0; i < all.pixels().size(); ++i)
        for (int c = 0; c < 4; ++c)
            worst = std::max(worst, static_cast<double>(std::abs(all.pixels()[i][c] - early.pixels()[i][c])));
    WARN("early termination at 0.99: largest change " << worst << ", samples per ray " << samplesAll << " -> "
         << samplesEarly);
    CHECK(worst <= 0.01 + 1e-6);
    CHECK(samplesEarly < 0.8 * samplesAll);
}

TEST_CASE("a camera inside the volume and rays parallel to faces render sensibly", "[gl][raycaster][stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    const auto scene = test::sceneOf(ml, faintRamp(0.1));
    View inside;
    inside.projection = core::Projection::Perspective;
    inside.zoom = 20;
    const auto image = cast(scene, inside, {});
    CHECK(test::allFinite(image));
    // Every ray starts at the near plane inside the box: the whole image is covered, and less
    // opaque than from outside (the rays are half as long).
    for (const auto& p : image.pixels())
        CHECK(p.a > 0.05f);
    View outside;
    outside.projection = core::Projection::Perspective;
    CHECK(image.at(24, 24).a < cast(scene, outside, {}).at(24, 24).a);
    for (const auto& [az, el] : {std::pair{0.0, 0.0}, std::pair{90.0, 0.0}, std::pair{0.0, 90.0}}) {
        View axial;
        axial.azimuth = az;
        axial.elevation = el;
        CHECK(test::allFinite(cast(scene, axial, {})));
    }
}

TEST_CASE("gradients: precomputed against on-the-fly; jitter is deterministic", "[gl][raycaster]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=48");
    auto scene = test::sceneOf(ml, core::TransferFunction::preset("mid-band"));
    scene.lighting.enabled = true;
    const auto gradients = gradients::computeGradients(ml);
    scene.gradients = &gradients;
    View v;
    v.azimuth = 30;
    v.elevation = 20;
    v.size = {96, 96};
    scene.gradientPacking = core::GradientPacking::Rgb16F;
    const auto rgb16f = cast(scene, v, {});
    scene.gradientPacking = core::GradientPacking::Rgb8;
    const auto rgb8 = cast(scene, v, {});
    core::Scene onTheFly = scene;
    onTheFly.gradientsOnTheFly = true;
    const auto live = cast(onTheFly, v, {.step = 1.0, .jitter = false, .earlyExit = 0.99});
    const double e8 = core::rmse(rgb8, rgb16f, core::Channels::Red), eLive = core::rmse(live, rgb16f, core::Channels::Red);
    WARN("lit ray cast, red RMSE against RGB16F gradients: RGB8 " << e8 << ", on the fly " << eLive);
    CHECK(e8 < 0.02);
    CHECK(eLive < 0.02);  // the same central differences, at samples instead of voxels
    // Jitter: reproducible, and it moves the samples (against the same frame without it, every
    // other lever equal), by less than a step's worth of change.
    const auto jitterA = cast(scene, v, {.step = 1.0, .jitter = true, .earlyExit = 0.99});
    const auto jitterB = cast(scene, v, {.step = 1.0, .jitter = true, .earlyExit = 0.99});
    const auto still = cast(scene, v, {.step = 1.0, .jitter = false, .earlyExit = 0.99});
    CHECK(jitterA.pixels() == jitterB.pixels());
    const double moved = core::rmse(jitterA, still, core::Channels::Rgba);
    INFO("jitter against none: RMSE " << moved);
    CHECK(moved > 1e-4);
    CHECK(moved < 0.05);
}

TEST_CASE("the ray caster honours the clip box and leaves no GL state behind", "[gl][raycaster]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto constant = datasets::loadVolume("synthetic:constant:dims=16x16x8");
    auto scene = test::sceneOf(constant, core::TransferFunction({{0.0, {1, 1, 1, 0.2}}}, "constant"));
    scene.clip = {{0.0, 0.0, 0.0}, {0.5, 1.0, 1.0}};
    View v;
    v.size = {32, 32};
    const auto image = cast(scene, v, {});
    CHECK(image.at(8, 16).a == Approx(1.0 - std::pow(0.8, 8.0)).epsilon(1e-4));
    CHECK(image.at(24, 16).a == 0.0f);
    GLint program = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    CHECK(program == 0);
    CHECK_FALSE(glIsEnabled(GL_CULL_FACE));
}

TEST_CASE("empty-space skipping takes fewer samples and leaves the image as sampling everything does", "[gl][raycaster][empty-space]")
{
    const auto context = core::gl::HeadlessContext::create();
    // A small soft sphere in a large empty volume: most bricks are empty.
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=64,value=1,radius=0.2,edge=0.05");
    auto scene = test::sceneOf(sphere, core::TransferFunction({{0.0, {1, 0.8, 0.6, 0.0}}, {0.2, {1, 0.8, 0.6, 0.0}},
                                                         {1.0, {1, 0.8, 0.6, 0.3}}}, "shell"));
    scene.lighting.enabled = true;
    const auto gradients = gradients::computeGradients(sphere);
    scene.gradients = &gradients;
    for (const auto classification : {core::Classification::Post, core::Classification::Preintegrated})
    for (const auto projection : {core::Projection::Ortho, core::Projection::Perspective})
        for (const bool jitter : {false, true})
            for (const double step : {0.37, 1.0}) {
                scene.classifier.classification = classification;
                View v;
                v.projection = projection;
                v.azimuth = 33.0;
                v.elevation = 21.0;
                v.size = {64, 64};
                core::gl::ProgramCache programs;
                core::gl::SceneTextures textures(sphere);
                raycaster::RayCaster caster(programs, textures);
                caster.setCountSamples(true);
                const core::gl::Framebuffer target(v.size, core::gl::ColorFormat::RGBA32F);
                raycaster::RayCastSettings s{.step = step, .jitter = jitter};
                s.skipEmptySpace = false;
                caster.draw(scene, cameraFor(scene, v), s, target);
                const auto all = target.read();
                const double allSamples = caster.lastSampleCount();
                s.skipEmptySpace = true;
                caster.draw(scene, cameraFor(scene, v), s, target);
                const auto skipped = target.read();
                const double skippedSamples = caster.lastSampleCount();
                float worst = 0.0f;
                for (std::size_t i = 0; i < all.pixels().size(); ++i)
                    worst = std::max(worst, glm::length(all.pixels()[i] - skipped.pixels()[i]));
                INFO((classification == core::Classification::Post ? "post" : "pre-integrated") << " step " << step
                     << " jitter " << jitter << ": largest change " << worst << ", samples "
                             << allSamples << " -> " << skippedSamples);
                CHECK(worst < 1e-4f);
                CHECK(skippedSamples < 0.5 * allSamples);
                CHECK(test::mean(skipped, 3) > 0.02);  // the sphere is there
            }
}

TEST_CASE("empty-space skipping: nothing visible renders nothing; a camera inside samples the whole box", "[gl][raycaster][empty-space]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=32,value=0.5,radius=0.3");
    auto scene = test::sceneOf(sphere, core::TransferFunction({{0.0, {1, 1, 1, 0}}, {0.9, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}}, "above"));
    View v;
    v.size = {32, 32};
    const auto nothing = cast(scene, v, {});
    CHECK(test::mean(nothing, 3) == 0.0);
    scene.classifier.transferFunction = faintRamp(0.2);
    v.projection = core::Projection::Perspective;
    v.zoom = 8.0;  // inside the box
    const auto inside = cast(scene, v, {});
    raycaster::RayCastSettings all;
    all.skipEmptySpace = false;
    CHECK(core::rmse(inside, cast(scene, v, all), core::Channels::Rgba) == 0.0);
    CHECK(test::mean(inside, 3) > 0.01);
}

TEST_CASE("render scale: a constant volume upsampled from half resolution is the same image", "[gl][raycaster][render-scale]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto constant = datasets::loadVolume("synthetic:constant:dims=32x32x16,value=1");
    const auto scene = test::sceneOf(constant, core::TransferFunction({{0.0, {0.5, 0.7, 0.9, 0.05}}}, "constant"));
    View v;
    v.size = {64, 64};
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(constant);
    raycaster::RayCaster caster(programs, textures);
    const core::gl::Framebuffer target(v.size, core::gl::ColorFormat::RGBA32F);
    core::gl::ReducedResolution reduced(programs);
    const core::Camera camera = cameraFor(scene, v);
    reduced.render(target, 1.0, [&](const auto& into) { caster.draw(scene, camera, {}, into); });
    const auto full = target.read();
    reduced.render(target, 0.5, [&](const auto& into) {
        CHECK(into.size() == glm::ivec2(32, 32));
        caster.draw(scene, camera, {}, into);
    });
    const auto half = target.read();
    // 16 voxels deep at opacity 0.05 each: the closed form, everywhere in both.
    const double alpha = 1.0 - std::pow(0.95, 16.0);
    CHECK(half.at(0, 0).a == Approx(alpha).epsilon(1e-4));
    CHECK(half.at(63, 63).a == Approx(alpha).epsilon(1e-4));
    CHECK(core::rmse(full, half, core::Channels::Rgba) < 1e-5);
    CHECK_THROWS(reduced.render(target, 0.0, [](const auto&) {}));
}

TEST_CASE("the empty space follows the classifier from one draw to the next", "[gl][raycaster][empty-space]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=32,value=0.5,radius=0.3");
    auto scene = test::sceneOf(sphere, core::TransferFunction({{0.0, {1, 1, 1, 0}}, {0.9, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}}, "above"));
    View v;
    v.size = {32, 32};
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(sphere);
    raycaster::RayCaster caster(programs, textures);
    const core::gl::Framebuffer target(v.size, core::gl::ColorFormat::RGBA32F);
    caster.draw(scene, cameraFor(scene, v), {}, target);
    CHECK(test::mean(target.read(), 3) == 0.0);
    // The same renderer and textures, a transfer function that shows the sphere; then the window.
    scene.classifier.transferFunction = faintRamp(0.5);
    caster.draw(scene, cameraFor(scene, v), {}, target);
    const double shown = test::mean(target.read(), 3);
    CHECK(shown > 0.05);
    scene.classifier.window = {2.0, 0.5};  // everything below the window: t = 0, opacity 0
    caster.draw(scene, cameraFor(scene, v), {}, target);
    CHECK(test::mean(target.read(), 3) == 0.0);
}

TEST_CASE("pre-integration is exact on a constant volume and where the scalar is linear along the ray", "[gl][raycaster][preintegration]")
{
    const auto context = core::gl::HeadlessContext::create();
    // Constant: 16 voxels deep at opacity 0.3 each, whatever the step (the closed form of opacity
    // correction, which pre-integration reproduces for any segment length).
    const auto constant = datasets::loadVolume("synthetic:constant:dims=16x16x16,value=1");
    auto flat = test::sceneOf(constant, core::TransferFunction({{0.0, {0.5, 0.7, 0.9, 0.3}}}, "constant"));
    flat.classifier.classification = core::Classification::Preintegrated;
    View v;
    v.size = {16, 16};
    for (double step : {0.37, 1.0, 2.5}) {
        const auto image = cast(flat, v, {.step = step, .earlyExit = 1.0});
        CHECK(image.at(8, 8).a == Approx(1.0 - std::pow(0.7, 16.0)).epsilon(1e-5));
        CHECK(image.at(8, 8).b == Approx(0.9 * (1.0 - std::pow(0.7, 16.0))).epsilon(1e-5));
    }
    // A ramp along z seen along z: the scalar is linear along every ray inside the clip box (which
    // leaves out the half voxel at each face, where the texture clamps), so pre-integrated segments
    // of any length are exact up to the table; post-classification is not.
    const auto ramp = datasets::loadVolume("synthetic:ramp:n=32,axis=z");
    auto scene = test::sceneOf(ramp, core::TransferFunction({{0.0, {0.2, 0.1, 0.9, 0.0}}, {0.45, {0.9, 0.5, 0.1, 0.25}},
                                                       {0.55, {0.9, 0.9, 0.2, 0.02}}, {1.0, {1, 1, 1, 0.1}}}, "bands"));
    scene.clip = {{0.0, 0.0, 1.0 / 64}, {1.0, 1.0, 63.0 / 64}};
    v.size = {24, 24};
    const auto reference = reference::renderReference(scene, cameraFor(scene, v), v.size, {1.0 / 16});
    for (double step : {0.37, 1.0, 2.5}) {
        scene.classifier.classification = core::Classification::Preintegrated;
        const double pre = core::rmse(cast(scene, v, {.step = step, .earlyExit = 1.0}), reference, core::Channels::Rgba);
        scene.classifier.classification = core::Classification::Post;
        const double post = core::rmse(cast(scene, v, {.step = step, .earlyExit = 1.0}), reference, core::Channels::Rgba);
        INFO("step " << step << ": RMSE pre-integrated " << pre << ", post " << post);
        CHECK(pre < 4e-4);  // the 256-entry RGBA16F table: 2^-11 relative precision, and its interpolation
        if (step > 1.0)
            CHECK(pre < post / 10.0);
    }
}

TEST_CASE("pre-integration refuses MIP, isosurfaces and uncorrected opacity", "[gl][raycaster][preintegration]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=16");
    auto scene = test::sceneOf(sphere, faintRamp(0.2));
    scene.classifier.classification = core::Classification::Preintegrated;
    View v;
    v.size = {8, 8};
    scene.compositing = core::Compositing::Mip;
    CHECK_THROWS_AS(cast(scene, v, {}), core::InputError);
    scene.compositing = core::Compositing::Iso;
    CHECK_THROWS_AS(cast(scene, v, {}), core::InputError);
    scene.compositing = core::Compositing::Dvr;
    scene.classifier.opacityCorrection = false;
    CHECK_THROWS_AS(cast(scene, v, {}), core::InputError);
}

TEST_CASE("MIP skips the bricks the window maps to 0 and leaves the image as sampling everything does", "[gl][raycaster][empty-space]")
{
    // A bright ball in a dark box, the window's floor above the dark: only the ball's bricks can
    // hold a ray's maximum.
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=64,value=1,radius=0.25,edge=0.1");
    auto scene = test::sceneOf(sphere, "");
    scene.compositing = core::Compositing::Mip;
    scene.classifier.window = core::IntensityWindow::fromRange(0.1, 1.0);
    for (const auto projection : {core::Projection::Ortho, core::Projection::Perspective}) {
        View v;
        v.projection = projection;
        v.azimuth = 33.0;
        v.elevation = 21.0;
        v.size = {64, 64};
        core::gl::ProgramCache programs;
        core::gl::SceneTextures textures(sphere);
        raycaster::RayCaster caster(programs, textures);
        caster.setCountSamples(true);
        const core::gl::Framebuffer target(v.size, core::gl::ColorFormat::RGBA32F);
        raycaster::RayCastSettings s{.step = 0.5};
        s.skipEmptySpace = false;
        caster.draw(scene, cameraFor(scene, v), s, target);
        const auto all = target.read();
        const double allSamples = caster.lastSampleCount();
        s.skipEmptySpace = true;
        caster.draw(scene, cameraFor(scene, v), s, target);
        INFO("samples " << allSamples << " -> " << caster.lastSampleCount());
        CHECK(core::rmse(all, target.read(), core::Channels::Rgba) < 1e-6);
        CHECK(caster.lastSampleCount() < 0.6 * allSamples);
        CHECK(test::mean(all, 0) > 0.05);
    }
}
