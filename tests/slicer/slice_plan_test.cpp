#include "slicer/slice_plan.h"

#include "core/error.h"
#include "datasets/volume_spec.h"

#include "support/scenes.h"

#include <catch2/catch.hpp>

using namespace cornrow;

namespace {

core::Camera cameraAt(double azimuth, double elevation = 0.0)
{
    return core::makeCamera({core::Projection::Ortho, azimuth, elevation, 1.0, core::View::Superior}, glm::dvec3(32.0), {64, 64});
}

}  // namespace

TEST_CASE("axis-aligned defaults: one plane per voxel layer, front to back", "[slicer]")
{
    const auto volume = datasets::loadVolume("synthetic:constant:dims=8x16x32");
    const auto scene = test::sceneOf(volume);
    const auto plan = slicer::planSlices(scene, cameraAt(0), {slicer::SlicingMethod::Axis2D, {}, {}});
    CHECK(plan.stackAxis == 2);
    CHECK(plan.count() == 32);
    CHECK(plan.step() == 1.0);
    CHECK_FALSE(plan.intermediate);
    // The camera is on +z: the first plane is the one with the largest z, on a voxel centre.
    CHECK(plan.polygons.front()[0].z == Approx(15.5));
    CHECK(plan.polygons.back()[0].z == Approx(-15.5));
    const auto side = slicer::planSlices(scene, cameraAt(90), {slicer::SlicingMethod::Axis3D, {}, {}});
    CHECK(side.stackAxis == 0);
    CHECK(side.count() == 8);
    // Other counts fall between layers: axis2d blends two.
    CHECK(slicer::planSlices(scene, cameraAt(0), {slicer::SlicingMethod::Axis2D, 48, {}}).intermediate);
}

TEST_CASE("axis3d and view cut the same planes at azimuth 0", "[slicer]")
{
    const auto volume = datasets::loadVolume("synthetic:sphere:n=32");
    const auto scene = test::sceneOf(volume);
    for (const slicer::SlicingSettings& s : {slicer::SlicingSettings{slicer::SlicingMethod::Axis3D, {}, {}},
                                             slicer::SlicingSettings{slicer::SlicingMethod::Axis3D, 50, {}},
                                             slicer::SlicingSettings{slicer::SlicingMethod::Axis3D, {}, 0.25}}) {
        auto viewSettings = s;
        viewSettings.method = slicer::SlicingMethod::ViewAligned;
        const auto a = slicer::planSlices(scene, cameraAt(0), s);
        const auto v = slicer::planSlices(scene, cameraAt(0), viewSettings);
        REQUIRE(a.count() == v.count());
        for (int k = 0; k < a.count(); ++k)
            CHECK(a.polygons[static_cast<std::size_t>(k)][0].z == Approx(v.polygons[static_cast<std::size_t>(k)][0].z));
    }
}

TEST_CASE("the distance between samples grows as 1/cos for axis-aligned planes", "[slicer]")
{
    const auto volume = datasets::loadVolume("synthetic:sphere:n=32");
    const auto scene = test::sceneOf(volume);
    const auto camera = cameraAt(45);
    const auto axis = slicer::planSlices(scene, camera, {slicer::SlicingMethod::Axis3D, {}, {}});
    CHECK(axis.sampleDistance(camera.forward) == Approx(std::sqrt(2.0)));
    const auto view = slicer::planSlices(scene, camera, {slicer::SlicingMethod::ViewAligned, {}, {}});
    CHECK(view.sampleDistance(camera.forward) == Approx(1.0));
    // The view-aligned sweep covers the box's diagonal extent at 45 degrees.
    CHECK(view.count() == 45);  // floor(32 * sqrt(2))
}

TEST_CASE("clip boxes and anisotropic spacing", "[slicer]")
{
    const auto volume = datasets::loadVolume("synthetic:constant:dims=16x16x16,spacing=1,1,4");
    auto scene = test::sceneOf(volume);
    const auto camera = core::makeCamera({core::Projection::Ortho, 0, 0, 1, core::View::Superior}, volume.extent(), {64, 64});
    const auto plan = slicer::planSlices(scene, camera, {slicer::SlicingMethod::Axis3D, {}, {}});
    CHECK(plan.count() == 16);  // one per layer, 4 mm apart
    CHECK(plan.step() == 4.0);  // in voxels of the smallest spacing
    const auto view = slicer::planSlices(scene, camera, {slicer::SlicingMethod::ViewAligned, {}, {}});
    CHECK(view.count() == 64);
    scene.clip = {{0.25, 0.0, 0.5}, {0.75, 1.0, 1.0}};
    const auto clipped = slicer::planSlices(scene, camera, {slicer::SlicingMethod::ViewAligned, {}, {}});
    CHECK(clipped.count() == 32);
    for (const auto& p : clipped.polygons)
        for (const auto& v : p) {
            CHECK(v.x >= -4.0 - 1e-9);
            CHECK(v.x <= 4.0 + 1e-9);
            CHECK(v.z >= -1e-9);
        }
    CHECK_THROWS_AS(slicer::planSlices(scene, camera, {slicer::SlicingMethod::ViewAligned, 100000, {}}),
                    core::InputError);
}
