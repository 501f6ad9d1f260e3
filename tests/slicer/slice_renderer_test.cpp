#include "slicer/slice_renderer.h"

#include "core/image/image_metrics.h"
#include "core/gl/headless_context.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "reference/reference_renderer.h"
#include "support/scenes.h"
#include "support/image_stats.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace cornrow;
using slicer::SlicingMethod;

namespace {

struct Setup {
    core::Projection projection = core::Projection::Ortho;
    double azimuth = 0.0, elevation = 0.0;
    SlicingMethod method = SlicingMethod::ViewAligned;
    std::optional<int> slices;
    std::optional<double> step;
    glm::ivec2 size{48, 48};
    core::gl::ColorFormat format = core::gl::ColorFormat::RGBA32F;
};

core::TransferFunction constantTf(double opacity)
{
    return core::TransferFunction({{0.0, {1, 1, 1, opacity}}}, "constant");
}

// Grey t with opacity rising to `maxOpacity`: faint enough to see through the whole volume.
core::TransferFunction faintRamp(double maxOpacity)
{
    return core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, maxOpacity}}}, "faint");
}

core::Image render(const core::Scene& scene, const Setup& s, slicer::SlicePlan* planOut = nullptr,
                   std::size_t* uploaded = nullptr)
{
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(*scene.volume);
    slicer::SliceRenderer renderer(programs, textures);
    const core::gl::Framebuffer target(s.size, s.format);
    const auto camera = core::makeCamera({s.projection, s.azimuth, s.elevation, 1.0, core::View::Superior}, scene.volume->extent(), s.size);
    const auto plan = renderer.draw(scene, camera, {s.method, s.slices, s.step}, target);
    if (planOut)
        *planOut = plan;
    if (uploaded)
        *uploaded = textures.bytesUploaded();
    return target.read();
}

// A slicer of its own for one volume, and a 64x64 float target: for tests that draw several
// frames with one renderer.
struct Slicer {
    explicit Slicer(const core::Volume& volume) : textures(volume), renderer(programs, textures) {}
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures;
    slicer::SliceRenderer renderer;
    const core::gl::Framebuffer target{{64, 64}, core::gl::ColorFormat::RGBA32F};
};

}  // namespace

TEST_CASE("axis3d and view agree at azimuth 0, where they cut the same planes", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    auto scene = test::sceneOf(ml, "");
    scene.classifier.transferFunction = faintRamp(0.1);
    for (auto projection : {core::Projection::Ortho, core::Projection::Perspective}) {
        Setup s;
        s.projection = projection;
        s.method = SlicingMethod::Axis3D;
        const auto axis = render(scene, s);
        s.method = SlicingMethod::ViewAligned;
        const auto view = render(scene, s);
        s.method = SlicingMethod::Axis2D;
        const auto stacks = render(scene, s);
        // Same planes, same samples: only rasterisation order may differ (llvmpipe 22.3: exact).
        CHECK(core::rmse(axis, view, core::Channels::Rgba) < 1e-5);
        // 2D stacks sample voxel layers bilinearly where the 3D texture is trilinear on the same
        // planes: the same values at the layer centres.
        CHECK(core::rmse(axis, stacks, core::Channels::Rgba) < 1e-4);
        CHECK(test::mean(view, 3) > 0.1);  // not empty
    }
}

TEST_CASE("at azimuth 45 the axis-aligned modes differ from view-aligned slicing", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    auto scene = test::sceneOf(ml, "");
    scene.classifier.transferFunction = faintRamp(0.1);
    Setup s;
    s.azimuth = 45;
    s.elevation = 10;
    s.method = SlicingMethod::ViewAligned;
    const auto view = render(scene, s);
    s.method = SlicingMethod::Axis3D;
    const auto axis3d = render(scene, s);
    s.method = SlicingMethod::Axis2D;
    const auto axis2d = render(scene, s);
    const double e3 = core::rmse(axis3d, view, core::Channels::Rgba), e2 = core::rmse(axis2d, view, core::Channels::Rgba);
    WARN("rmse against view at azimuth 45: axis3d " << e3 << ", axis2d " << e2);
    CHECK(e3 > 1e-3);
    CHECK(e2 > 1e-3);
    // On voxel layers, bilinear within a 2D slice is trilinear in 3D: the two axis modes agree.
    CHECK(core::rmse(axis2d, axis3d, core::Channels::Rgba) < 1e-4);
    // So do blended intermediate slices (linear between two bilinear layers, Rezk-Salama et al.).
    s.slices = 45;
    const auto blended = render(scene, s);
    s.method = SlicingMethod::Axis3D;
    CHECK(core::rmse(blended, render(scene, s), core::Channels::Rgba) < 1e-4);
}

TEST_CASE("opacity correction keeps the image when the slice count doubles", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=32");
    auto scene = test::sceneOf(ml, "");
    // Faint enough that doubling the samples without correction nearly doubles the brightness.
    scene.classifier.transferFunction = faintRamp(0.02);
    for (auto method : {SlicingMethod::Axis2D, SlicingMethod::Axis3D, SlicingMethod::ViewAligned}) {
        CAPTURE(static_cast<int>(method));
        Setup s;
        s.method = method;
        s.azimuth = 30;
        s.slices = 32;
        const auto coarse = render(scene, s);
        s.slices = 64;
        const auto fine = render(scene, s);
        const double change = std::abs(test::mean(fine, 0) / test::mean(coarse, 0) - 1.0);
        CHECK(change < 0.03);
        scene.classifier.opacityCorrection = false;
        const auto fineOff = render(scene, s);
        s.slices = 32;
        const auto coarseOff = render(scene, s);
        scene.classifier.opacityCorrection = true;
        const double changeOff = std::abs(test::mean(fineOff, 0) / test::mean(coarseOff, 0) - 1.0);
        WARN("mean brightness change, 32 -> 64 slices: with correction " << change << ", without " << changeOff);
        CHECK(changeOff > 0.3);
    }
}

TEST_CASE("opacity correction is exact on a constant volume, and grows with the view angle", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto constant = datasets::loadVolume("synthetic:constant:n=32");
    auto scene = test::sceneOf(constant, "");
    scene.classifier.transferFunction = constantTf(0.05);
    for (int slices : {8, 32, 100}) {
        Setup s;
        s.method = SlicingMethod::Axis3D;
        s.slices = slices;
        const auto image = render(scene, s);
        // 32 voxels of opacity 0.05 each, however many slices carry them.
        CHECK(image.at(24, 24).a == Approx(1.0 - std::pow(0.95, 32.0)).epsilon(1e-4));
        s.azimuth = 30;
        const auto oblique = render(scene, s);
        // The central ray crosses the z faces: 32 / cos(30 deg) voxels of path.
        CHECK(oblique.at(24, 24).a == Approx(1.0 - std::pow(0.95, 32.0 / std::cos(M_PI / 6))).epsilon(1e-4));
    }
}

TEST_CASE("a thousand faint slices: an 8-bit target loses the image, a float target keeps it", "[gl][slicer][stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto constant = datasets::loadVolume("synthetic:constant:n=16");
    auto scene = test::sceneOf(constant, "");
    scene.classifier.transferFunction = constantTf(0.001);
    scene.classifier.opacityCorrection = false;  // each slice adds exactly 0.001 of what is left
    Setup s;
    s.method = SlicingMethod::Axis3D;
    s.slices = 1000;
    s.size = {16, 16};
    const double expected = 1.0 - std::pow(0.999, 1000.0);  // 0.632
    s.format = core::gl::ColorFormat::RGBA32F;
    const auto f32 = render(scene, s);
    CHECK(f32.at(8, 8).a == Approx(expected).epsilon(1e-3));
    CHECK(f32.at(8, 8).r == Approx(expected).epsilon(1e-3));
    s.format = core::gl::ColorFormat::RGBA8;
    const auto u8 = render(scene, s);
    WARN("alpha after 1000 slices of 0.001: float " << f32.at(8, 8).a << ", 8-bit " << u8.at(8, 8).a);
    CHECK(u8.at(8, 8).a < 0.05);  // every 0.001 rounds away below half an 8-bit step
}

TEST_CASE("MIP of a sphere of value v is v inside its silhouette and 0 outside", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=32,value=0.7,radius=0.3");
    auto scene = test::sceneOf(sphere, "", {0.5, 1.0});  // t = value on [0, 1]
    scene.compositing = core::Compositing::Mip;
    for (auto method : {SlicingMethod::Axis2D, SlicingMethod::Axis3D, SlicingMethod::ViewAligned})
        for (double azimuth : {0.0, 45.0}) {
            Setup s;
            s.method = method;
            s.azimuth = azimuth;
            s.size = {64, 64};
            const auto image = render(scene, s);
            // Ortho fits the projected box: the image is `across` box widths wide, the
            // silhouette's radius 0.3 of a box width.
            const auto camera = core::makeCamera({s.projection, azimuth, 0.0, 1.0, core::View::Superior}, sphere.extent(), s.size);
            const double across = 2.0 / camera.projectionMatrix[0][0] / sphere.extent().x;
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

TEST_CASE("the lit sphere's highlight lies where the headlight puts it", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=48,radius=0.35");
    auto scene = test::sceneOf(sphere, "");
    // An opaque shell at the half-value surface.
    scene.classifier.transferFunction = core::TransferFunction({{0.4, {0.8, 0.8, 0.8, 0}}, {0.6, {0.8, 0.8, 0.8, 1}}}, "shell");
    scene.lighting.enabled = true;
    const auto gradients = gradients::computeGradients(sphere);
    scene.gradients = &gradients;
    for (auto projection : {core::Projection::Ortho, core::Projection::Perspective})
        for (double azimuth : {0.0, 30.0}) {
            Setup s;
            s.projection = projection;
            s.azimuth = azimuth;
            s.elevation = 20;
            s.size = {64, 64};
            const auto image = render(scene, s);
            glm::ivec2 brightest(0);
            for (int y = 0; y < 64; ++y)
                for (int x = 0; x < 64; ++x)
                    if (image.at(x, y).r > image.at(brightest.x, brightest.y).r)
                        brightest = {x, y};
            // With the light at the eye, the highlight is where the normal faces the eye: the
            // middle of the disc for a sphere at the centre.
            INFO("brightest pixel " << brightest.x << "," << brightest.y);
            CHECK(std::hypot(brightest.x + 0.5 - 32, brightest.y + 0.5 - 32) < 3.0);
            CHECK(image.at(brightest.x, brightest.y).r > image.at(32, 12).r + 0.2f);  // dimmer towards the rim
        }
}

TEST_CASE("window width 0 and NaN voxels give no NaN", "[gl][slicer][stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=16");
    ml.setValue(ml.index(8, 8, 8), std::nan(""));
    auto scene = test::sceneOf(ml, "", {0.5, 0.0});
    const auto gradients = gradients::computeGradients(ml);
    scene.gradients = &gradients;
    scene.lighting.enabled = true;
    for (auto method : {SlicingMethod::Axis2D, SlicingMethod::Axis3D, SlicingMethod::ViewAligned}) {
        Setup s;
        s.method = method;
        s.azimuth = 45;
        const auto image = render(scene, s);
        CHECK(test::allFinite(image));
        for (const auto& p : image.pixels()) {
            CHECK(p.a >= 0.0f);
            CHECK(p.a <= 1.0f + 1e-6f);
        }
    }
}

TEST_CASE("clip box, lazy uploads and no leaked GL state", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto constant = datasets::loadVolume("synthetic:constant:dims=16x16x8");
    auto scene = test::sceneOf(constant, "");
    scene.classifier.transferFunction = constantTf(0.2);
    std::size_t uploaded = 0;
    Setup s;
    s.method = SlicingMethod::Axis2D;
    s.size = {32, 32};
    render(scene, s, nullptr, &uploaded);
    CHECK(uploaded == 16 * 16 * 8 * 4);  // float32: one stack (z) of R32F, nothing else
    s.method = SlicingMethod::ViewAligned;
    render(scene, s, nullptr, &uploaded);
    CHECK(uploaded == 16 * 16 * 8 * 4);  // the 3D texture alone
    GLint program = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    CHECK(program == 0);
    CHECK_FALSE(glIsEnabled(GL_BLEND));

    scene.clip = {{0.0, 0.0, 0.0}, {0.5, 1.0, 1.0}};
    const auto clipped = render(scene, s);
    CHECK(clipped.at(8, 16).a > 0.5f);
    CHECK(clipped.at(24, 16).a == 0.0f);  // x > 0.5 is clipped away
}

TEST_CASE("gradients shown as colour", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ramp = datasets::loadVolume("synthetic:ramp:n=16");
    auto scene = test::sceneOf(ramp, "");
    scene.classifier.transferFunction = constantTf(1.0);
    scene.showGradients = true;
    const auto gradients = gradients::computeGradients(ramp);
    scene.gradients = &gradients;
    for (auto packing : {core::GradientPacking::Rgb8, core::GradientPacking::Rgb16F}) {
        scene.gradientPacking = packing;
        const auto image = render(scene, Setup{});
        // The gradient is +x everywhere: colour (1, 0.5, 0.5).
        CHECK(image.at(24, 24).r == Approx(1.0).margin(0.01));
        CHECK(image.at(24, 24).g == Approx(0.5).margin(0.01));
        CHECK(image.at(24, 24).b == Approx(0.5).margin(0.01));
    }
}

TEST_CASE("8-bit against 16-bit-float gradient textures: the lighting error of each", "[gl][slicer]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=48");
    auto scene = test::sceneOf(ml, "mid-band");
    scene.lighting.enabled = true;
    const auto central = gradients::computeGradients(ml);
    const auto sobel = gradients::computeGradients(ml, gradients::GradientMethod::Sobel);
    Setup s;
    s.azimuth = 30;
    s.elevation = 20;
    s.size = {96, 96};
    scene.gradients = &central;
    scene.gradientPacking = core::GradientPacking::Rgb16F;
    const auto rgb16f = render(scene, s);
    scene.gradientPacking = core::GradientPacking::Rgb8;
    const auto rgb8 = render(scene, s);
    scene.gradients = &sobel;
    const auto sobel8 = render(scene, s);
    const double packingError = core::rmse(rgb8, rgb16f, core::Channels::Red), filterError = core::rmse(sobel8, rgb8, core::Channels::Red);
    WARN("lit Marschner-Lobb, red channel RMSE: rgb8 against rgb16f " << packingError
         << "; Sobel against central differences (both rgb8) " << filterError);
    CHECK(packingError > 0.0);      // 8 bits do change the shading...
    CHECK(packingError < 0.02);     // ...by little next to the image's range
    CHECK(filterError > packingError);  // the filter matters more than the packing
}

TEST_CASE("empty-space skipping cuts the planes to the visible bricks and leaves the image", "[gl][slicer][empty-space]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=64,value=1,radius=0.2,edge=0.05");
    auto scene = test::sceneOf(sphere, "");
    scene.classifier.transferFunction =
        core::TransferFunction({{0.0, {1, 1, 1, 0.0}}, {0.2, {1, 1, 1, 0.0}}, {1.0, {1, 1, 1, 0.3}}}, "shell");
    for (const auto classification : {core::Classification::Post, core::Classification::Preintegrated})
    for (const auto method : {SlicingMethod::Axis2D, SlicingMethod::Axis3D, SlicingMethod::ViewAligned})
        for (const auto projection : {core::Projection::Ortho, core::Projection::Perspective}) {
            // Pre-integrated planes reach one segment beyond the visible bricks (slice_plan.cpp).
            scene.classifier.classification = classification;
            Slicer slicer(sphere);
            auto& renderer = slicer.renderer;
            const auto& target = slicer.target;
            const auto camera = core::makeCamera({projection, 33.0, 21.0, 1.0, core::View::Superior}, sphere.extent(), {64, 64});
            renderer.setCountSamples(true);
            slicer::SlicingSettings settings{method, std::nullopt, 0.7};
            settings.skipEmptySpace = false;
            settings.earlyExit = 1.0;  // early termination's batches follow the planes drawn
            const auto planAll = renderer.draw(scene, camera, settings, target);
            const auto all = target.read();
            const auto fragmentsAll = renderer.lastSampleCount();
            settings.skipEmptySpace = true;
            const auto planSkip = renderer.draw(scene, camera, settings, target);
            const auto skipped = target.read();
            INFO((classification == core::Classification::Post ? "post" : "pre-integrated") << " fragments "
                 << fragmentsAll << " -> " << renderer.lastSampleCount());
            // The same planes where the clip box puts them, fewer and shorter where nothing shows.
            CHECK(planSkip.spacing == planAll.spacing);
            CHECK(planSkip.normal == planAll.normal);
            CHECK(planSkip.planeEnds.size() < planAll.planeEnds.size());
            CHECK(renderer.lastSampleCount() < fragmentsAll / (classification == core::Classification::Post ? 4 : 2));
            CHECK(core::rmse(all, skipped, core::Channels::Rgba) < 1e-5);
            CHECK(test::mean(skipped, 3) > 0.02);
            // The eye inside the visible bricks' bounds (perspective; ortho keeps its distance):
            // view-aligned planes skip no empty space by depth there, as a ray may start inside a
            // visible brick; still exact.
            const auto inside = core::makeCamera({projection, 33.0, 21.0, 30.0, core::View::Superior}, sphere.extent(), {64, 64});
            settings.skipEmptySpace = false;
            renderer.draw(scene, inside, settings, target);
            const auto insideAll = target.read();
            settings.skipEmptySpace = true;
            renderer.draw(scene, inside, settings, target);
            CHECK(core::rmse(insideAll, target.read(), core::Channels::Rgba) < 1e-5);
            CHECK(test::mean(insideAll, 3) > 0.02);
        }
}

TEST_CASE("early termination stops compositing saturated pixels, within the early-exit bound", "[gl][slicer][early-exit]")
{
    // A dense sphere: rays through its middle saturate a few planes in; the planes behind add
    // what the bound allows, at most 1 - earlyExit per channel.
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=64,value=1,radius=0.4,edge=0.05");
    auto scene = test::sceneOf(sphere, "");
    scene.classifier.transferFunction =
        core::TransferFunction({{0.0, {1, 0.5, 0.2, 0.0}}, {0.5, {1, 0.5, 0.2, 0.3}}, {1.0, {0.2, 0.5, 1, 0.6}}}, "dense");
    for (const auto method : {SlicingMethod::Axis2D, SlicingMethod::Axis3D, SlicingMethod::ViewAligned})
        for (const auto projection : {core::Projection::Ortho, core::Projection::Perspective}) {
            Slicer slicer(sphere);
            auto& renderer = slicer.renderer;
            const auto& target = slicer.target;
            const auto camera = core::makeCamera({projection, 20.0, 10.0, 1.0, core::View::Superior}, sphere.extent(), {64, 64});
            renderer.setCountSamples(true);
            slicer::SlicingSettings settings{method, std::nullopt, 0.5};
            settings.earlyExit = 1.0;
            renderer.draw(scene, camera, settings, target);
            const auto all = target.read();
            const auto every = renderer.lastSampleCount();
            for (double exit : {0.998, 0.95}) {
                settings.earlyExit = exit;
                renderer.draw(scene, camera, settings, target);  // twice: the first frame of its stencil too
                renderer.draw(scene, camera, settings, target);
                const auto early = target.read();
                INFO("early exit " << exit << ": fragments " << every << " -> " << renderer.lastSampleCount());
                CHECK(renderer.lastSampleCount() < every * 3 / 4);
                double worst = 0.0;
                for (std::size_t i = 0; i < all.pixels().size(); ++i)
                    for (int c = 0; c < 4; ++c)
                        worst = std::max(worst, static_cast<double>(std::abs(all.pixels()[i][c] - early.pixels()[i][c])));
                CHECK(worst <= 1.0 - exit + 1e-5);
                CHECK(worst > 0.0);  // it did stop somewhere
            }
        }
}

TEST_CASE("pre-integrated slicing is exact on a constant volume and where the scalar is linear along the ray", "[gl][slicer][preintegration]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto constant = datasets::loadVolume("synthetic:constant:dims=16x16x16,value=1");
    auto flat = test::sceneOf(constant, "");
    flat.classifier.transferFunction = core::TransferFunction({{0.0, {0.5, 0.7, 0.9, 0.3}}}, "constant");
    flat.classifier.classification = core::Classification::Preintegrated;
    const auto ramp = datasets::loadVolume("synthetic:ramp:n=32,axis=z");
    auto scene = test::sceneOf(ramp, "");
    scene.classifier.transferFunction = core::TransferFunction(
        {{0.0, {0.2, 0.1, 0.9, 0.0}}, {0.45, {0.9, 0.5, 0.1, 0.25}}, {0.55, {0.9, 0.9, 0.2, 0.02}}, {1.0, {1, 1, 1, 0.1}}},
        "bands");
    // The scalar is linear along every ray inside the clip box, which leaves out the half voxel
    // at each face where the texture clamps: pre-integrated slabs are exact up to the table.
    scene.clip = {{0.0, 0.0, 1.0 / 64}, {1.0, 1.0, 63.0 / 64}};
    const glm::ivec2 size{24, 24};
    const auto camera = core::makeCamera({core::Projection::Ortho, 0.0, 0.0, 1.0, core::View::Superior}, ramp.extent(), size);
    const auto reference = reference::renderReference(scene, camera, size, {1.0 / 16});
    for (const auto method : {SlicingMethod::Axis2D, SlicingMethod::Axis3D, SlicingMethod::ViewAligned})
        for (double step : {0.37, 1.0, 2.5}) {
            Setup s;
            s.method = method;
            s.step = step;
            s.size = {16, 16};
            INFO("method " << static_cast<int>(method) << " step " << step);
            const auto image = render(flat, s);
            CHECK(image.at(8, 8).a == Approx(1.0 - std::pow(0.7, 16.0)).epsilon(1e-5));
            s.size = size;
            scene.classifier.classification = core::Classification::Preintegrated;
            const double pre = core::rmse(render(scene, s), reference, core::Channels::Rgba);
            scene.classifier.classification = core::Classification::Post;
            const double post = core::rmse(render(scene, s), reference, core::Channels::Rgba);
            INFO("RMSE pre-integrated " << pre << ", post " << post);
            // The 256-entry RGBA16F table: 2^-11 relative precision, and its interpolation.
            CHECK(pre < 4e-4);
            if (step > 1.0)
                CHECK(pre < post / 10.0);
        }
}

TEST_CASE("MIP planes are cut to the bricks the window leaves above 0, and the image stays", "[gl][slicer][empty-space]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto sphere = datasets::loadVolume("synthetic:sphere:n=64,value=1,radius=0.25,edge=0.1");
    auto scene = test::sceneOf(sphere, "");
    scene.compositing = core::Compositing::Mip;
    scene.classifier.window = core::IntensityWindow::fromRange(0.1, 1.0);
    for (const auto method : {SlicingMethod::Axis2D, SlicingMethod::Axis3D, SlicingMethod::ViewAligned})
        for (const auto projection : {core::Projection::Ortho, core::Projection::Perspective}) {
            Slicer slicer(sphere);
            auto& renderer = slicer.renderer;
            const auto camera = core::makeCamera({projection, 33.0, 21.0, 1.0, core::View::Superior}, sphere.extent(), {64, 64});
            renderer.setCountSamples(true);
            slicer::SlicingSettings settings{method, std::nullopt, 0.7};
            settings.skipEmptySpace = false;
            renderer.draw(scene, camera, settings, slicer.target);
            const auto all = slicer.target.read();
            const auto fragmentsAll = renderer.lastSampleCount();
            settings.skipEmptySpace = true;
            renderer.draw(scene, camera, settings, slicer.target);
            INFO("method " << static_cast<int>(method) << " fragments " << fragmentsAll << " -> " << renderer.lastSampleCount());
            CHECK(core::rmse(all, slicer.target.read(), core::Channels::Rgba) < 1e-6);
            CHECK(renderer.lastSampleCount() < fragmentsAll / 2);
            CHECK(test::mean(all, 0) > 0.05);
        }
}
