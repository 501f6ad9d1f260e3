// World coordinates end to end: a volume written as NIfTI in RAS order and as its flipped and
// permuted twins (LAS, LPS, axes permuted, each with the sform that says so) loads and renders
// to the same picture in every mode; a marker on the subject's right-anterior-superior corner
// lands on the image's correct side for each named view; the 2D slice puts the subject's right
// where the convention says.

#include "core/gl/headless_context.h"
#include "core/image/image_metrics.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "renderer/renderer.h"
#include "renderer/scene_builder.h"
#include "support/render_modes.h"
#include "support/temp_dir.h"
#include "support/volume_writers.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>

using namespace cornrow;
using renderer::Mode;

namespace {

// A storage order: stored axis a holds world axis `world[a]`, running along it (+1) or against it.
struct StorageOrder {
    const char* codes;
    std::array<int, 3> world;
    std::array<int, 3> sign;
};

constexpr StorageOrder kOrders[] = {
    {"RAS", {0, 1, 2}, {1, 1, 1}},
    {"LAS", {0, 1, 2}, {-1, 1, 1}},
    {"LPS", {0, 1, 2}, {-1, -1, 1}},
    {"ASR", {1, 2, 0}, {1, 1, 1}},  // axes permuted
    {"SLP", {2, 0, 1}, {1, -1, -1}},  // permuted and flipped
};

// Writes the RAS volume `ras` in `order` as a NIfTI file with the sform of that order.
void writeInOrder(const std::filesystem::path& path, const core::Volume& ras, const StorageOrder& order)
{
    const glm::ivec3 d = ras.dims();
    const glm::dvec3 sp = ras.spacing();
    glm::ivec3 dims;
    glm::dvec3 spacing;
    for (int a = 0; a < 3; ++a) {
        dims[a] = d[order.world[a]];
        spacing[a] = sp[order.world[a]];
    }
    core::Volume stored("stored", dims, spacing, ras.type());
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const glm::ivec3 s(i, j, k);
                glm::ivec3 r;
                for (int a = 0; a < 3; ++a)
                    r[order.world[a]] = order.sign[a] > 0 ? s[a] : d[order.world[a]] - 1 - s[a];
                stored.setValue(stored.index(i, j, k), ras.value(r.x, r.y, r.z));
            }
    test::NiftiHeader h = test::niftiHeaderFor(stored);
    // Column a of the sform: the world direction of stored axis a times its spacing; the origin
    // is where stored voxel 0 lies when RAS voxel 0 is at the world's origin.
    h.srow = {};
    for (int a = 0; a < 3; ++a) {
        const int w = order.world[a];
        h.srow[static_cast<std::size_t>(w)][static_cast<std::size_t>(a)] = static_cast<float>(order.sign[a] * spacing[a]);
        if (order.sign[a] < 0)
            h.srow[static_cast<std::size_t>(w)][3] = static_cast<float>((d[w] - 1) * sp[w]);
    }
    test::writeNiftiFile(path, h, stored.bytes(), false, false);
}

// An asymmetric scene: the Marschner-Lobb signal on an anisotropic grid.
core::Volume asymmetricVolume()
{
    core::Volume v = datasets::loadVolume("synthetic:marschner-lobb:dims=20x16x12,spacing=1,1.5,2");
    return v;
}

// Zero but for a bright block in the right-anterior-superior corner (+x, +y, +z).
core::Volume markerVolume()
{
    core::Volume v("marker", {16, 14, 12}, {1.0, 1.25, 1.5}, core::VoxelType::Float32);
    for (int k = 8; k < 11; ++k)
        for (int j = 9; j < 13; ++j)
            for (int i = 11; i < 15; ++i)
                v.setValue(v.index(i, j, k), 1.0);
    return v;
}

core::Image renderOf(Mode mode, const core::Volume& volume, core::Compositing compositing, bool lit, core::View view,
                     double azimuth, double elevation, glm::ivec2 size)
{
    renderer::SceneCache data(volume);
    renderer::SceneSettings settings;
    settings.window = core::IntensityWindow{0.5, 1.0};
    settings.transferFunction = core::TransferFunction::preset("mid-band");
    settings.compositing = compositing;
    settings.lighting.enabled = lit;
    const renderer::Sampling sampling = test::stepOf(mode == Mode::Reference ? 0.25 : 1.0);
    const core::Scene scene = renderer::buildScene(data, mode, settings, sampling);
    const core::Camera camera = core::makeCamera({core::Projection::Perspective, azimuth, elevation, 1.0, view}, volume.extent(),
                                                 size, volume.boxAxes().axes);
    renderer::Renderer r(volume);
    return r.render(mode, scene, camera, sampling, size);
}

// The centre of the image's brightness, in [-1, 1] (x right, y up).
glm::dvec2 brightCentre(const core::Image& image)
{
    glm::dvec2 sum(0.0);
    double weight = 0.0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const double w = image.at(x, y).r;
            sum += w * glm::dvec2((x + 0.5) / image.width() * 2.0 - 1.0, 1.0 - (y + 0.5) / image.height() * 2.0);
            weight += w;
        }
    return weight > 0.0 ? sum / weight : glm::dvec2(0.0);
}

}  // namespace

TEST_CASE("a volume and its flipped and permuted twins give the same picture in every mode", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    const test::TempDir dir;
    const core::Volume ras = asymmetricVolume();
    std::vector<core::Volume> twins;
    for (const auto& order : kOrders) {
        const auto path = dir.path() / (std::string(order.codes) + ".nii");
        writeInOrder(path, ras, order);
        twins.push_back(datasets::loadVolume(path.string()));
        CHECK(core::axisCodes(twins.back().boxAxes().axes) == order.codes);
    }
    for (Mode mode : test::kCompositingModes)
        for (const bool lit : {false, true}) {
            const core::Image expected = renderOf(mode, twins[0], core::Compositing::Dvr, lit, core::View::Anterior, 30, 20, {40, 40});
            CHECK(core::rmse(expected, core::Image(40, 40)) > 0.02);  // something is drawn
            for (std::size_t t = 1; t < twins.size(); ++t) {
                const core::Image image = renderOf(mode, twins[t], core::Compositing::Dvr, lit, core::View::Anterior, 30, 20, {40, 40});
                const double e = core::rmse(image, expected, core::Channels::Rgba);
                INFO(test::name(mode) << (lit ? " lit" : "") << ": " << kOrders[t].codes << " against RAS, RMSE " << e);
                // The same samples in a different storage order: float rounding only.
                CHECK(e < 1e-4);
            }
        }
}

TEST_CASE("a marker on the subject's right-anterior-superior corner lands where each named view puts it", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    const test::TempDir dir;
    const core::Volume ras = markerVolume();
    // Image x and y sign of the marker: anterior faces the subject (their right on our left).
    const std::pair<core::View, glm::dvec2> expected[] = {
        {core::View::Anterior, {-1, 1}}, {core::View::Posterior, {1, 1}}, {core::View::Left, {-1, 1}},
        {core::View::Right, {1, 1}},     {core::View::Superior, {1, 1}},  {core::View::Inferior, {-1, 1}}};
    for (const auto& order : {kOrders[0], kOrders[1], kOrders[3], kOrders[4]}) {
        const auto path = dir.path() / (std::string(order.codes) + ".nii");
        writeInOrder(path, ras, order);
        const core::Volume volume = datasets::loadVolume(path.string());
        for (Mode mode : test::kCompositingModes)
            for (const auto& [view, side] : expected) {
                const glm::dvec2 c = brightCentre(renderOf(mode, volume, core::Compositing::Mip, false, view, 0, 0, {32, 32}));
                INFO(order.codes << " " << test::name(mode) << " from " << core::toString(view) << ": marker at " << c.x << ", " << c.y);
                CHECK(c.x * side.x > 0.15);
                CHECK(c.y * side.y > 0.15);
            }
    }
}

TEST_CASE("the 2D slice puts the subject's right where the convention says, in every storage order", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    const test::TempDir dir;
    const core::Volume ras = markerVolume();
    for (const auto& order : kOrders) {
        const auto path = dir.path() / (std::string(order.codes) + ".nii");
        writeInOrder(path, ras, order);
        const core::Volume volume = datasets::loadVolume(path.string());
        renderer::SceneCache data(volume);
        renderer::SceneSettings settings;
        settings.window = core::IntensityWindow{0.5, 1.0};
        renderer::Renderer r(volume);
        for (const auto convention : {core::Convention::Radiological, core::Convention::Neurological}) {
            renderer::Sampling s;
            s.slice.convention = convention;
            // Through the marker: axial at z 9.5 of 12, coronal at y 11 of 14.
            const std::pair<core::SlicePlane, double> planes[] = {{core::SlicePlane::Axial, 9.5 / 12}, {core::SlicePlane::Coronal, 11.0 / 14}};
            for (const auto& [plane, position] : planes) {
                s.slice.plane = plane;
                s.slice.position = position;
                const core::Scene scene = renderer::buildScene(data, Mode::Slice, settings, s);
                const glm::dvec2 c = brightCentre(r.render(Mode::Slice, scene, core::Camera{}, s, {32, 32}));
                INFO(order.codes << " " << core::toString(plane) << ": marker at " << c.x << ", " << c.y);
                // Radiological: the subject's right on the image's left; up is anterior (axial) or superior.
                CHECK(c.x * (convention == core::Convention::Radiological ? -1.0 : 1.0) > 0.3);
                CHECK(c.y > 0.1);
            }
            // Sagittal: anterior on the left, superior up, either convention.
            s.slice.plane = core::SlicePlane::Sagittal;
            s.slice.position = 12.5 / 16;
            const core::Scene scene = renderer::buildScene(data, Mode::Slice, settings, s);
            const glm::dvec2 c = brightCentre(r.render(Mode::Slice, scene, core::Camera{}, s, {32, 32}));
            INFO(order.codes << " sagittal: marker at " << c.x << ", " << c.y);
            CHECK(c.x < -0.3);
            CHECK(c.y > 0.1);
        }
    }
}
