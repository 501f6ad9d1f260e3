// Image quality against the double-precision reference (ctest label `quality`): cornrows at oblique
// views, convergence under refinement, the ray caster and the view-aligned slicer against the
// reference, and the lighting error of each gradient source. The numbers are printed (WARN).
#include "core/gl/headless_context.h"
#include "core/image/image_metrics.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "support/scenes.h"
#include "support/image_stats.h"
#include "support/render_modes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace cornrow;
using test::Mode;

namespace {

struct Subject {
    std::string label;
    core::Volume volume;
    core::TransferFunction tf;
    // The same frequencies along every ray direction: only the slicing changes with the view.
    bool isotropic;
};

core::Scene sceneOf(const Subject& s) { return test::sceneOf(s.volume, s.tf); }

std::vector<Subject> subjects()
{
    std::vector<Subject> list;
    list.push_back({"marschner-lobb", datasets::loadVolume("synthetic:marschner-lobb:n=48"),
                    core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.1}}}, "faint ramp"), false});
    list.push_back({"sphere", datasets::loadVolume("synthetic:sphere:n=48,radius=0.35"),
                    core::TransferFunction({{0.3, {1, 1, 1, 0}}, {0.7, {1, 1, 1, 0.3}}}, "shell"), true});
    return list;
}

// The ground truth: the reference at its default step, 1/16 voxel.
core::Image referenceOf(const core::Scene& scene, const test::ViewSettings& v)
{
    return test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 16));
}

double errorOf(Mode mode, const core::Scene& scene, const test::ViewSettings& v, const core::Image& reference,
               const renderer::Sampling& s = test::stepOf(1.0), double* cornrow = nullptr)
{
    const core::Image image = test::renderWith(mode, scene, v, s);
    if (cornrow)
        *cornrow = core::cornrowMeasure(image, reference);
    return core::rmse(image, reference);
}

renderer::Sampling analyticAt(double step)
{
    auto s = test::stepOf(step);
    s.referenceSource = reference::ReferenceSource::Analytic;
    return s;
}

}  // namespace

TEST_CASE("cornrows: axis-aligned error grows from azimuth 0 to 45, view-aligned and ray-cast error do not",
          "[quality]")
{
    const auto context = core::gl::HeadlessContext::create();
    for (const Subject& subject : subjects()) {
        const auto scene = sceneOf(subject);
        // Perspective, so that no view is a degenerate one where every ray runs down a row of
        // voxel centres (ortho at azimuth 0 makes every mode exact to 1e-6).
        test::ViewSettings v;
        v.projection = core::Projection::Perspective;
        v.size = {96, 96};
        v.elevation = 0;
        double e[5][2] = {}, c[5][2] = {};
        for (int a = 0; a < 2; ++a) {
            v.azimuth = a == 0 ? 0.0 : 45.0;
            const auto reference = referenceOf(scene, v);
            for (Mode m : renderer::kGpuVolumeModes)
                e[static_cast<int>(m)][a] = errorOf(m, scene, v, reference, {}, &c[static_cast<int>(m)][a]);
        }
        std::ostringstream report;
        report << subject.label << ", RMSE (cornrow measure) at azimuth 0 -> 45:";
        for (Mode m : renderer::kGpuVolumeModes) {
            const int i = static_cast<int>(m);
            report << "  " << test::name(m) << " " << e[i][0] << " (" << c[i][0] << ") -> " << e[i][1] << " (" << c[i][1]
                   << ")";
        }
        WARN(report.str());
        const int a2 = static_cast<int>(Mode::Axis2D), vw = static_cast<int>(Mode::ViewAligned), ry = static_cast<int>(Mode::Ray);
        // The slice spacing along the ray grows by sqrt(2) and the planes turn 45 degrees away
        // from the view: a clear factor in error and in its striped part.
        CHECK(e[a2][1] > 2.0 * e[a2][0]);
        CHECK(c[a2][1] > 2.0 * c[a2][0]);
        CHECK(e[a2][1] > 1.1 * e[vw][1]);
        CHECK(c[a2][1] > 1.1 * c[vw][1]);
        if (subject.isotropic) {
            // View-aligned planes and rays keep their spacing along the ray: the error stays.
            CHECK(e[vw][1] < 1.5 * e[vw][0]);
            CHECK(e[ry][1] < 1.5 * e[ry][0]);
            CHECK(e[a2][1] > 3.0 * e[vw][1]);
        }
        // Marschner-Lobb is not isotropic: at azimuth 0 the rays run along z, where the signal
        // varies slowly; at 45 they cross its rings, so every mode's sampling error grows there
        // (the ray caster's too) and only the excess of the axis-aligned modes is cornrows.
    }
}

TEST_CASE("sampling: every mode's error falls as slices or steps refine", "[quality]")
{
    const auto context = core::gl::HeadlessContext::create();
    const Subject subject = subjects().front();
    const auto scene = sceneOf(subject);
    test::ViewSettings v;
    v.azimuth = 30;
    v.elevation = 20;
    v.size = {64, 64};
    const auto reference = test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 32));
    for (Mode m : renderer::kCompositingModes) {
        std::vector<double> errors;
        for (double step : {2.0, 1.0, 0.5, 0.25})
            errors.push_back(errorOf(m, scene, v, reference, test::stepOf(step)));
        std::ostringstream report;
        report << test::name(m) << " RMSE at steps 2, 1, 1/2, 1/4:";
        for (double e : errors)
            report << " " << e;
        report << "; observed orders";
        for (std::size_t k = 0; k + 1 < errors.size(); ++k)
            report << " " << std::log2(errors[k] / errors[k + 1]);
        WARN(report.str());
        for (std::size_t k = 0; k + 1 < errors.size(); ++k)
            CHECK(errors[k + 1] < errors[k]);
    }
}

TEST_CASE("the ray caster at step 1/8 and the view-aligned slicer at matched spacing match the reference",
          "[quality]")
{
    const auto context = core::gl::HeadlessContext::create();
    for (const Subject& subject : subjects()) {
        const auto scene = sceneOf(subject);
        test::ViewSettings v;
        v.projection = core::Projection::Perspective;
        v.azimuth = 30;
        v.elevation = 20;
        v.size = {64, 64};
        const auto reference = referenceOf(scene, v);
        const double ray = core::psnr(errorOf(Mode::Ray, scene, v, reference, test::stepOf(1.0 / 8)));
        const double view = core::psnr(errorOf(Mode::ViewAligned, scene, v, reference, test::stepOf(1.0 / 8)));
        WARN(subject.label << ": PSNR against the reference at spacing 1/8: ray " << ray << " dB, view " << view << " dB");
        // float32 textures and targets, 1/8 against 1/16 voxel: the sampling error left is about
        // a quarter of the 1/8 step's (order 2), well under 1e-3 RMS.
        CHECK(ray > 55.0);
        CHECK(view > 50.0);
    }
}

TEST_CASE("gradients: the lighting error of RGB8, RGB16F and on-the-fly gradients", "[quality]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=48");
    auto scene = test::sceneOf(ml, core::TransferFunction::preset("mid-band"));
    scene.lighting.enabled = true;
    const auto gradients = gradients::computeGradients(ml);
    scene.gradients = &gradients;
    test::ViewSettings v;
    v.azimuth = 30;
    v.elevation = 20;
    v.size = {96, 96};
    const auto reference = test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 8));
    scene.gradientPacking = core::GradientPacking::Rgb16F;
    const double e16 = errorOf(Mode::Ray, scene, v, reference, test::stepOf(1.0 / 8));
    scene.gradientPacking = core::GradientPacking::Rgb8;
    const double e8 = errorOf(Mode::Ray, scene, v, reference, test::stepOf(1.0 / 8));
    core::Scene live = scene;
    live.gradientsOnTheFly = true;
    const double eLive = errorOf(Mode::Ray, live, v, reference, test::stepOf(1.0 / 8));
    WARN("lit ray cast at step 1/8, RMSE against the reference (interpolated central differences): RGB16F " << e16
         << ", RGB8 " << e8 << ", on the fly " << eLive);
    CHECK(e16 < e8);
    CHECK(e8 < 0.02);
    CHECK(eLive < 0.05);
}

TEST_CASE("the reference converges as its own step refines", "[quality]")
{
    const Subject subject = subjects().front();
    const auto scene = sceneOf(subject);
    test::ViewSettings v;
    v.azimuth = 30;
    // Marschner-Lobb is a function of z plus one of (x, y): at elevation 0 the rays see no cross
    // term inside a cell, trilinear reconstruction is linear between the voxel planes the
    // reference cuts at, and it is exact at any step. Elevation brings in the x-y term.
    v.elevation = 20;
    v.size = {48, 48};
    const auto finest = test::renderWith(Mode::Reference, scene, v, test::stepOf(1.0 / 64));
    std::vector<double> errors;
    for (double step : {1.0 / 4, 1.0 / 8, 1.0 / 16})
        errors.push_back(core::rmse(test::renderWith(Mode::Reference, scene, v, test::stepOf(step)), finest));
    WARN("reference RMSE against step 1/64 at steps 1/4, 1/8, 1/16: " << errors[0] << " " << errors[1] << " " << errors[2]
         << "; orders " << std::log2(errors[0] / errors[1]) << " " << std::log2(errors[1] / errors[2]));
    CHECK(errors[1] < errors[0] / 2.5);
    CHECK(errors[2] < errors[1] / 2.5);
    // Closed form: the analytic source and the grid agree where the grid is exact (a ramp).
    const auto ramp = datasets::loadVolume("synthetic:ramp:n=16");
    const auto rampScene = test::sceneOf(ramp, core::TransferFunction({{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.1}}}, "faint"));
    v.azimuth = 0;
    const auto grid = test::renderWith(Mode::Reference, rampScene, v, test::stepOf(1.0 / 16));
    const auto exact = test::renderWith(Mode::Reference, rampScene, v, analyticAt(1.0 / 16));
    // Trilinear reproduces a linear function except in the half voxel at each edge (clamped).
    CHECK(core::rmse(grid, exact) < 0.01);
}

TEST_CASE("the reference's jumps over transparent bricks leave its image to the bit, its stop short of opacity 1 within 1e-9",
          "[quality]")
{
    // A dense ball in a mostly empty box: rays jump over the transparent bricks around it and stop
    // inside it, where they saturate.
    const auto ball = datasets::loadVolume("synthetic:sphere:n=48,value=1,radius=0.3,edge=0.05");
    auto scene = test::sceneOf(ball, core::TransferFunction({{0.0, {1, 0.6, 0.3, 0.0}}, {0.2, {1, 0.6, 0.3, 0.0}},
                                                             {1.0, {0.3, 0.6, 1, 0.8}}}, "dense"));
    for (const auto projection : {core::Projection::Ortho, core::Projection::Perspective}) {
        const auto camera = core::makeCamera({projection, 30.0, 20.0, 1.0, core::View::Superior}, ball.extent(), {40, 40});
        reference::ReferenceSettings all;
        all.skipEmptySpace = false;
        all.opaqueAt = 1.0;
        reference::ReferenceSettings jumps = all;
        jumps.skipEmptySpace = true;
        const core::Image everything = reference::renderReference(scene, camera, {40, 40}, all);
        CHECK(core::rmse(reference::renderReference(scene, camera, {40, 40}, jumps), everything, core::Channels::Rgba) == 0.0);
        const core::Image stopped = reference::renderReference(scene, camera, {40, 40}, reference::ReferenceSettings{});
        double worst = 0.0;
        for (std::size_t i = 0; i < stopped.pixels().size(); ++i)
            for (int c = 0; c < 4; ++c)
                worst = std::max(worst, static_cast<double>(std::abs(stopped.pixels()[i][c] - everything.pixels()[i][c])));
        CHECK(worst <= 1e-9 + 1e-7);  // the stop's bound, and the float image's rounding
        CHECK(test::mean(everything, 3) > 0.05);
        CHECK(everything.at(20, 20).a > 0.999);  // saturated in the middle: the stop was reached
    }
}
