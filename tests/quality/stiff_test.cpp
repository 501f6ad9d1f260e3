// Stiff transfer functions against the reference (ctest label `quality`): a narrow band, a step
// from opacity 0 to 1 within one data unit of the window, and a high-opacity surface band, on the
// Colin27 MRI (brain extracted, Debian's mricron-data) and on Marschner-Lobb. Post-classification
// and pre-integrated classification at steps 2, 1 and 1/2 in every GPU mode, with the observed
// convergence order; the reference's own error is checked to be far below what is measured. And
// that refining the step never costs accuracy (the exact filter, which --filter auto takes for
// these functions). The numbers are printed (WARN).
#include "core/gl/frame_timer.h"
#include "core/gl/headless_context.h"
#include "core/image/image_metrics.h"
#include "core/volume/volume_statistics.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "support/mricron_data.h"
#include "support/scenes.h"
#include "support/render_modes.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>
#include <sstream>

using namespace cornrow;
using test::Mode;

namespace {

const char* const kMri = "/usr/share/mricron/templates/ch2bet.nii.gz";

core::TransferFunction stepWithin(double width)
{
    // Opacity 0 to 1 between t = 0.5 and 0.5 + width, one colour.
    return core::TransferFunction({{0.5, {0.9, 0.8, 0.7, 0.0}}, {0.5 + width, {0.9, 0.8, 0.7, 1.0}}}, "step");
}

struct Stiff {
    std::string label;
    core::TransferFunction tf;
    bool lit = false;  // the step is an opaque surface: lit, its picture is its shape
    // What pre-integration gains over post-classification at each step, at least (dB). Measured on
    // llvmpipe 22.3 at 72x72: the bands 5 to 12 dB; the lit step 2.5 to 4, since an opaque
    // surface's error is mostly where it lies between two samples, which both classifications
    // place by the same linear reconstruction.
    double gain = 5.0;
};

std::vector<Stiff> stiffFunctions(const core::Volume& volume, const core::IntensityWindow& window)
{
    // One unit of integer data; a float volume's window (Marschner-Lobb: 0..1) has 256 levels.
    const bool integer = volume.type() != core::VoxelType::Float32;
    return {{"narrow band", core::TransferFunction::preset("narrow-band")},
            {integer ? "step within one data unit" : "step within 1/256 of the window",
             stepWithin(integer ? 1.0 / window.width : 1.0 / 256), true, 2.0},
            {"surface band", core::TransferFunction::preset("surface-band")}};
}

// The function over the window; the step is lit, from these gradients.
core::Scene stiffScene(const core::Volume& volume, const Stiff& stiff, const core::IntensityWindow& window,
                       const core::GradientVolume& gradients)
{
    core::Scene scene = test::sceneOf(volume, stiff.tf, window);
    if (stiff.lit) {
        scene.lighting.enabled = true;
        scene.gradients = &gradients;
    }
    return scene;
}

double psnrOf(Mode mode, core::Scene scene, core::Classification c, const test::ViewSettings& v, double step,
              const core::Image& reference)
{
    scene.classifier.classification = c;
    return core::psnr(core::rmse(test::renderWith(mode, scene, v, test::stepOf(step)), reference));
}

// The reference with its own error; every accuracy claimed below is at least 10 dB under it.
core::Image checkedReference(const core::Scene& scene, const test::ViewSettings& v, double& ownPsnr)
{
    const auto r = reference::renderReferenceWithError(scene, test::cameraFor(scene, v), v.size, {1.0 / 16});
    ownPsnr = r.error.psnr();
    return r.image;
}

constexpr auto kModes = renderer::kGpuVolumeModes;

// Where the comparison of two steps stops meaning anything: the pre-integration table's own
// resolution (1024 entries a side, RGBA16F) leaves an error near 70 to 80 dB that wobbles by up
// to a decibel as more, shorter segments read it (the surface band along z: 73.8, 73.0, 72.3 dB
// at steps 1, 1/2, 1/4), far below what an 8-bit picture shows (half a level is 54 dB).
constexpr double kTableFloorDb = 60.0;

// What the reference can back: a PSNR whose error is at least three times the reference's own
// (as the bench claims them); above that, the bound; and no more than kTableFloorDb.
double backed(double psnr, double ownPsnr)
{
    return std::min({psnr, ownPsnr - 20.0 * std::log10(3.0), kTableFloorDb});
}

}  // namespace

TEST_CASE("stiff transfer functions: pre-integration beats post-classification at every step and never worsens",
          "[quality][slow]")
{
    const auto context = core::gl::HeadlessContext::create();
    std::vector<std::pair<std::string, core::Volume>> subjects;
    subjects.emplace_back("marschner-lobb", datasets::loadVolume("synthetic:marschner-lobb:n=48"));
    subjects.emplace_back("ch2bet", datasets::loadVolume(test::mricronFile("ch2bet.nii.gz")));
    for (const auto& [name, volume] : subjects) {
        const auto stats = core::computeStatistics(volume, 1);
        const core::IntensityWindow window = core::IntensityWindow::fromRange(stats.min, stats.max);
        test::ViewSettings v;
        v.projection = core::Projection::Perspective;
        v.azimuth = 30;
        v.elevation = 20;
        v.size = {72, 72};
        const core::GradientVolume gradients = gradients::computeGradients(volume);
        for (const Stiff& stiff : stiffFunctions(volume, window)) {
            const core::Scene scene = stiffScene(volume, stiff, window, gradients);
            double own = 0.0;
            const core::Image reference = checkedReference(scene, v, own);
            std::ostringstream report;
            report << name << ", " << stiff.label << (stiff.lit ? ", lit" : "") << ": reference's own PSNR " << own << " dB";
            for (Mode m : kModes) {
                double post[3], pre[3];
                const double steps[] = {2.0, 1.0, 0.5};
                for (int k = 0; k < 3; ++k) {
                    post[k] = psnrOf(m, scene, core::Classification::Post, v, steps[k], reference);
                    pre[k] = psnrOf(m, scene, core::Classification::Preintegrated, v, steps[k], reference);
                }
                // Order from two halvings of the step: 20 log10(2^p) dB per halving.
                const double orderPost = (post[2] - post[0]) / (2 * 6.0206), orderPre = (pre[2] - pre[0]) / (2 * 6.0206);
                report << "\n  " << test::name(m) << " PSNR at steps 2, 1, 1/2: post " << post[0] << " " << post[1] << " "
                       << post[2] << " (order " << orderPost << "), pre-integrated " << pre[0] << " " << pre[1] << " "
                       << pre[2] << " (order " << orderPre << ")";
                INFO(name << ", " << stiff.label << ", " << test::name(m));
                for (int k = 0; k < 3; ++k)
                    CHECK(pre[k] > post[k] + stiff.gain);
                // With the exact filter pre-integration reaches the reference's own error at step
                // 1 or 1/2 (up to 70 dB); what the reference backs never falls as the step refines.
                CHECK(backed(pre[1], own) >= backed(pre[0], own) - 0.5);
                CHECK(backed(pre[2], own) >= backed(pre[1], own) - 0.5);
            }
            WARN(report.str());
        }
    }
}

TEST_CASE("stiff transfer functions: a finer step never costs more than 0.5 dB, in every mode, along z and at 30 degrees",
          "[quality][slow]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto mri = datasets::loadVolume(test::mricronFile("ch2bet.nii.gz"));
    const auto stats = core::computeStatistics(mri, 1);
    const core::IntensityWindow window = core::IntensityWindow::fromRange(stats.min, stats.max);
    const core::GradientVolume gradients = gradients::computeGradients(mri);
    for (const double azimuth : {0.0, 30.0}) {
        test::ViewSettings v;  // ortho, from above: along z at azimuth 0
        v.azimuth = azimuth;
        v.size = {mri.dims().x / 2, mri.dims().y / 2};
        for (const Stiff& stiff : stiffFunctions(mri, window)) {
            const core::Scene scene = stiffScene(mri, stiff, window, gradients);  // --filter auto
            double own = 0.0;
            const core::Image reference = checkedReference(scene, v, own);
            std::ostringstream report;
            report << "ch2bet, " << stiff.label << (stiff.lit ? ", lit" : "") << ", azimuth " << azimuth
                   << ": reference's own PSNR " << own << " dB; PSNR at steps 1, 1/2, 1/4";
            for (Mode m : kModes)
                for (const auto c : {core::Classification::Post, core::Classification::Preintegrated}) {
                    double psnr[3];
                    const double steps[] = {1.0, 0.5, 0.25};
                    for (int k = 0; k < 3; ++k)
                        psnr[k] = backed(psnrOf(m, scene, c, v, steps[k], reference), own);
                    report << "\n  " << test::name(m) << (c == core::Classification::Post ? " post: " : " pre-integrated: ")
                           << psnr[0] << " " << psnr[1] << " " << psnr[2];
                    INFO("ch2bet, " << stiff.label << ", azimuth " << azimuth << ", " << test::name(m)
                                    << (c == core::Classification::Post ? ", post" : ", pre-integrated"));
                    CHECK(psnr[1] >= psnr[0] - 0.5);
                    CHECK(psnr[2] >= psnr[1] - 0.5);
                }
            WARN(report.str());
        }
    }
}

TEST_CASE("the stiff scene: the MRI with a narrow band, one pixel per voxel column, along z", "[quality][slow]")
{
    test::mricronFile("ch2bet.nii.gz");
    const auto context = core::gl::HeadlessContext::create();
    const auto mri = datasets::loadVolume(kMri);
    const auto stats = core::computeStatistics(mri, 1);
    const core::Scene scene =
        test::sceneOf(mri, core::TransferFunction::preset("narrow-band"), core::IntensityWindow::fromRange(stats.min, stats.max));
    test::ViewSettings v;
    v.size = {mri.dims().x, mri.dims().y};
    double own = 0.0;
    const core::Image reference = checkedReference(scene, v, own);
    const double rayPre = psnrOf(Mode::Ray, scene, core::Classification::Preintegrated, v, 1.0, reference);
    const double viewPre = psnrOf(Mode::ViewAligned, scene, core::Classification::Preintegrated, v, 1.0, reference);
    const double rayPost = psnrOf(Mode::Ray, scene, core::Classification::Post, v, 0.25, reference);
    const double viewPost = psnrOf(Mode::ViewAligned, scene, core::Classification::Post, v, 0.25, reference);
    WARN("ch2bet, narrow band, ortho along z: reference's own PSNR " << own << " dB; pre-integrated at step 1: ray "
         << rayPre << " dB, view " << viewPre << " dB; post at step 1/4: ray " << rayPost << " dB, view " << viewPost << " dB");
    CHECK(own >= 55.0);
    CHECK(rayPre >= 40.0);
    CHECK(viewPre >= 40.0);
    CHECK(rayPre > rayPost + 10.0);
    CHECK(viewPre > viewPost + 10.0);
    // At 30 degrees, where segments cross the planes of voxel centres: the exact filter (auto)
    // follows the field across them.
    v.azimuth = 30;
    double ownOblique = 0.0;
    const core::Image oblique = checkedReference(scene, v, ownOblique);
    double pre[2][2];
    for (int k = 0; k < 2; ++k) {
        pre[0][k] = psnrOf(Mode::Ray, scene, core::Classification::Preintegrated, v, k == 0 ? 1.0 : 0.5, oblique);
        pre[1][k] = psnrOf(Mode::ViewAligned, scene, core::Classification::Preintegrated, v, k == 0 ? 1.0 : 0.5, oblique);
    }
    WARN("at azimuth 30: reference's own PSNR " << ownOblique << " dB; pre-integrated at steps 1 and 1/2: ray " << pre[0][0]
         << " " << pre[0][1] << " dB, view " << pre[1][0] << " " << pre[1][1] << " dB");
    CHECK(ownOblique >= 55.0);
    for (int m = 0; m < 2; ++m) {
        CHECK(pre[m][0] >= 40.0);
        CHECK(pre[m][1] >= 45.0);
    }
}

TEST_CASE("the pre-integration table: size and format against error and build time", "[quality][slow]")
{
    const auto context = core::gl::HeadlessContext::create();
    std::vector<std::pair<std::string, core::Volume>> subjects;
    subjects.emplace_back("marschner-lobb", datasets::loadVolume("synthetic:marschner-lobb:n=48"));
    subjects.emplace_back("ch2bet", datasets::loadVolume(test::mricronFile("ch2bet.nii.gz")));
    for (const auto& [name, volume] : subjects) {
        const auto stats = core::computeStatistics(volume, 1);
        core::Scene scene = test::sceneOf(volume, core::TransferFunction::preset("narrow-band"),
                                    core::IntensityWindow::fromRange(stats.min, stats.max));
        scene.classifier.classification = core::Classification::Preintegrated;
        test::ViewSettings v;
        v.projection = core::Projection::Perspective;
        v.azimuth = 30;
        v.elevation = 20;
        v.size = {96, 96};
        const core::Camera camera = test::cameraFor(scene, v);
        const core::Image reference = reference::renderReference(scene, camera, v.size, {1.0 / 16});
        std::map<std::tuple<int, bool, double>, double> psnr;
        std::ostringstream report;
        report << name << ", narrow band, pre-integrated ray caster: PSNR at steps 1 and 1/4 by table size and format";
        for (int size : {64, 128, 256, 512, 1024})
            for (bool half : {false, true}) {
                core::gl::ProgramCache programs;
                core::gl::SceneTextures textures(volume);
                textures.setPreintegrationFormat(size, half);
                raycaster::RayCaster caster(programs, textures);
                const core::gl::Framebuffer target(v.size, core::gl::ColorFormat::RGBA32F);
                report << "\n  " << size << "x" << size << (half ? " RGBA16F " : " RGBA32F ")
                       << size * size * (half ? 8 : 16) / 1024 << " KiB:";
                for (double step : {1.0, 0.25}) {
                    caster.draw(scene, camera, {.step = step, .earlyExit = 1.0}, target);
                    psnr[{size, half, step}] = core::psnr(core::rmse(target.read(), reference));
                    report << " " << psnr[{size, half, step}] << " dB";
                }
                const auto times = core::gl::timeFrames(5, false, [&] { caster.draw(scene, camera, {.step = 1.0}, target); });
                report << ", " << times.medianMs << " ms a frame at step 1";
            }
        WARN(report.str());
        // The exact filter (--filter auto takes it for the narrow band) follows the field so
        // closely that the table is what is left: at step 1/4, 1024 entries (the exact filter's
        // kFinePreintegrationTableSize) gain 7 dB or more over 256 (the hardware filter's, whose
        // own error stops near 38 dB) and under 2 over 512; half floats cost under 0.5 dB.
        CHECK(psnr[{1024, false, 0.25}] > psnr[{256, false, 0.25}] + 5.0);
        CHECK(psnr[{1024, false, 0.25}] < psnr[{512, false, 0.25}] + 2.0);
        CHECK(std::abs(psnr[{1024, true, 0.25}] - psnr[{1024, false, 0.25}]) < 0.5);
    }
}
