// Label layers end to end, on Debian's atlases over Colin27: the 2D slice shows each voxel's
// label in its table's colour exactly (the 1 mm AAL and the 2 mm JHU atlas, each on its own
// grid), and every 3D mode draws the cerebellum's regions (surfaces within the brain, and the
// tissue tinted by region) within 35 dB of the reference at its default step.

#include "core/gl/headless_context.h"
#include "core/image/image_metrics.h"
#include "datasets/label_volume.h"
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

// Whether q (a label volume's normalised coordinate) lies within `tolerance` voxels of a voxel
// face on any axis: there float (the GPU) and double (the twin) may take different voxels.
bool nearFace(const glm::dvec3& q, glm::ivec3 dims, double tolerance)
{
    for (int a = 0; a < 3; ++a) {
        const double u = q[a] * dims[a];
        if (std::abs(u - std::round(u)) < tolerance)
            return true;
    }
    return false;
}

}  // namespace

TEST_CASE("a slice through an atlas shows each voxel's label in its table's colour, exactly", "[gl][labels]")
{
    const auto context = core::gl::HeadlessContext::create();
    const core::Volume ch2 = datasets::loadVolume(test::mricronFile("ch2.nii.gz"));
    for (const char* atlas : {"aal.nii.gz", "JHU-WhiteMatter-labels-2mm.nii.gz"}) {
        INFO(atlas);
        const core::LabelData labels = datasets::loadLabelVolume(test::mricronFile(atlas), std::nullopt);
        CHECK(labels.table.source().find(".lut") != std::string::npos);  // the MRIcron table beside it
        renderer::SceneCache data(ch2, &labels);
        renderer::SceneSettings settings;
        settings.labels.style = core::LabelStyle::Tint;  // idAt then reads the labels themselves
        renderer::Sampling sampling;
        sampling.slice.plane = core::SlicePlane::Axial;
        sampling.slice.position = 0.45;
        const core::Scene scene = renderer::buildScene(data, Mode::Slice, settings, sampling);
        const glm::ivec2 size{300, 300};
        renderer::Renderer r(ch2);
        const core::Camera camera = core::makeCamera({}, ch2.extent(), size, ch2.boxAxes().axes);
        const core::Image image = r.render(Mode::Slice, scene, camera, sampling, size);

        // Each pixel's point, as slicer_slice_view.frag takes it (row 0 is the top).
        const core::SliceFrame f = renderer::sliceFrameFor(ch2, sampling);
        const glm::dvec4 fit(slicer::fitSliceIntoImage(f.size, size));
        const auto pointOf = [&](int x, int row) {
            const glm::dvec2 uv = glm::dvec2((x + 0.5) / size.x, 1.0 - (row + 0.5) / size.y) * glm::dvec2(fit.x, fit.y) +
                                  glm::dvec2(fit.z, fit.w);
            return f.origin + uv.x * f.u + uv.y * f.v;
        };
        const core::LabelLayer& layer = *scene.labels;
        const glm::dvec3 across = f.u * fit.x / double(size.x), up = f.v * fit.y / double(size.y);
        std::size_t checked = 0, wrong = 0, outlines = 0;
        for (int row = 0; row < size.y; ++row)
            for (int x = 0; x < size.x; ++x) {
                const glm::dvec3 p = pointOf(x, row);
                const int id = layer.idAt(p);
                if (id == 0 || nearFace(layer.labelCoordinate(p), labels.map.dims(), 1e-4))
                    continue;
                const bool edge = layer.idAt(p + across) != id || layer.idAt(p - across) != id || layer.idAt(p + up) != id ||
                                  layer.idAt(p - up) != id;
                const glm::dvec3 colour = labels.table.find(id)->colour * (edge ? 0.5 : 1.0);
                const glm::dvec3 shown(image.at(x, row));
                ++checked;
                outlines += edge;
                if (glm::length(shown - glm::dvec3(glm::vec3(colour))) != 0.0)
                    ++wrong;
            }
        INFO(checked << " pixels of a label checked, " << outlines << " on outlines");
        CHECK(checked > 5000);
        CHECK(outlines > 200);
        CHECK(wrong == 0);
    }
}

TEST_CASE("every 3D mode draws the cerebellum's regions (surfaces, tint, mask) within 35 dB of the reference", "[gl][labels][quality]")
{
    const auto context = core::gl::HeadlessContext::create();
    const core::Volume ch2 = datasets::loadVolume(test::mricronFile("ch2.nii.gz"));
    const core::LabelData aal = datasets::loadLabelVolume(test::mricronFile("aal.nii.gz"), std::nullopt);
    renderer::SceneCache data(ch2, &aal);
    renderer::SceneCache intensityAlone(ch2);
    const glm::ivec2 size{96, 96};
    const core::Camera camera = core::makeCamera({core::Projection::Perspective, 0.0, -25.0, 1.0, core::View::Posterior},
                                                 ch2.extent(), size, ch2.boxAxes().axes);
    renderer::Renderer r(ch2);
    for (const core::LabelStyle style : {core::LabelStyle::Surface, core::LabelStyle::Tint, core::LabelStyle::Mask}) {
        renderer::SceneSettings settings;
        settings.labels.show = "Cerebelum*";
        settings.labels.style = style;
        settings.lighting.enabled = true;
        if (style != core::LabelStyle::Surface)
            settings.transferFunction = core::TransferFunction::preset("mri-brain");
        const renderer::Sampling defaults;
        const core::Image reference =
            r.render(Mode::Reference, renderer::buildScene(data, Mode::Reference, settings, defaults), camera, defaults, size);
        // The regions are in the picture: it differs from the intensity's alone.
        const core::Image alone = r.render(Mode::Reference, renderer::buildScene(intensityAlone, Mode::Reference, settings, defaults),
                                           camera, defaults, size);
        CHECK(core::rmse(reference, alone) > 0.005);
        for (const Mode mode : {Mode::Axis2D, Mode::Axis3D, Mode::ViewAligned, Mode::Ray}) {
            const core::Image image = r.render(mode, renderer::buildScene(data, mode, settings, defaults), camera, defaults, size);
            const double psnr = core::psnr(core::rmse(image, reference));
            INFO((style == core::LabelStyle::Surface ? "surface, " : style == core::LabelStyle::Tint ? "tint, " : "mask, ")
                 << test::name(mode) << ": " << psnr << " dB");
            CHECK(psnr > 35.0);
        }
    }
}

TEST_CASE("a label layer is refused where it cannot be drawn, naming what conflicts", "[gl][labels]")
{
    const auto labelled = datasets::loadVolume("synthetic:sphere:n=16");
    const core::LabelData labels = datasets::labelsOfVolume(
        [] {
            core::Volume v("ids", {8, 8, 8}, {1, 1, 1}, core::VoxelType::UInt8);
            v.setValue(v.index(4, 4, 4), 3.0);
            return v;
        }(),
        std::nullopt);
    renderer::SceneCache data(labelled, &labels);
    renderer::SceneSettings settings;
    settings.compositing = core::Compositing::Mip;
    CHECK_THROWS_AS(renderer::buildScene(data, Mode::Ray, settings, {}), core::SceneError);
    settings.compositing = core::Compositing::Dvr;
    settings.classification = core::Classification::Preintegrated;
    CHECK_THROWS_AS(renderer::buildScene(data, Mode::ViewAligned, settings, {}), core::SceneError);
    settings.classification = core::Classification::Post;
    settings.labels.show = "Cerebelum*";  // a generated table names its labels "label N"
    CHECK_THROWS_WITH(renderer::buildScene(data, Mode::Ray, settings, {}), Catch::Contains("no label of generated is named 'Cerebelum*'"));
    settings.labels.show = "label 3";
    CHECK_NOTHROW(renderer::buildScene(data, Mode::Ray, settings, {}));
}
