// The scene builder's defaults on real-looking data: the window from the histogram's percentiles,
// the CT presets' own window in Hounsfield units, and the refusal of both windows at once.

#include "core/error.h"
#include "renderer/scene_builder.h"

#include <catch2/catch.hpp>

#include <fstream>

#include "support/temp_dir.h"

using namespace cornrow;

TEST_CASE("the default window is the 0.5th to 99.5th percentile, so outliers do not blank the picture", "[renderer]")
{
    // 1000 voxels rising 0..999, and three bright outliers at 10000: the 0.5th percentile of the
    // 1003 values is about 5, the 99.5th about 998. The bins are 10000/4096 = 2.44 wide, so a
    // window from the data's minimum (0) or its maximum fails the checks, and so would one whose
    // percentiles were off by more than a bin.
    core::Volume v("outliers", {1003, 1, 1}, {1, 1, 1}, core::VoxelType::Float32);
    for (int i = 0; i < 1000; ++i)
        v.setValue(static_cast<std::size_t>(i), i);
    for (int i = 1000; i < 1003; ++i)
        v.setValue(static_cast<std::size_t>(i), 10000.0);
    renderer::SceneCache data(v);
    CHECK(data.dataRange().upper() == Approx(10000.0));
    const core::IntensityWindow w = data.defaultWindow();
    const double bin = 10000.0 / 4096;
    CHECK(w.lower() == Approx(5.0).margin(bin));
    CHECK(w.upper() == Approx(998.0).margin(bin));
    const core::Scene scene = renderer::buildScene(data, renderer::Mode::Ray, {}, {});
    CHECK(scene.classifier.window.centre == w.centre);
    CHECK(scene.classifier.window.width == w.width);

    // Two values only: the percentiles are the values themselves.
    core::Volume two("two", {10, 10, 10}, {1, 1, 1}, core::VoxelType::UInt8);
    for (std::size_t i = 0; i < two.voxelCount(); i += 2)
        two.setValue(i, 200.0);
    renderer::SceneCache twoData(two);
    CHECK(twoData.defaultWindow().lower() == Approx(0.0).margin(0.1));
    CHECK(twoData.defaultWindow().upper() == Approx(200.0).margin(0.1));
    // A constant volume: the range (width 0), never NaN.
    core::Volume flat("flat", {4, 4, 4}, {1, 1, 1}, core::VoxelType::UInt8);
    renderer::SceneCache flatData(flat);
    CHECK(flatData.defaultWindow().width == 0.0);
}

TEST_CASE("CT presets are in Hounsfield units and bring their own window; --window with one is refused", "[renderer]")
{
    core::Volume ct("ct", {8, 8, 8}, {1, 1, 1}, core::VoxelType::Int16);
    for (std::size_t i = 0; i < ct.voxelCount(); ++i)
        ct.setValue(i, i % 2 ? 1200.0 : -1000.0);  // bone and air
    renderer::SceneCache data(ct);
    for (const std::string name : {"ct-bone", "ct-soft-tissue", "ct-lung", "ct-skin"}) {
        INFO(name);
        CHECK(core::TransferFunction::presetInDataUnits(name));
        renderer::SceneSettings settings;
        settings.transferFunction = core::TransferFunction::preset(name);
        const core::Scene scene = renderer::buildScene(data, renderer::Mode::Ray, settings, {});
        CHECK(scene.classifier.window.lower() == Approx(-1000.0));
        CHECK(scene.classifier.window.upper() == Approx(3000.0));
        settings.window = core::IntensityWindow{0.0, 100.0};
        CHECK_THROWS_AS(renderer::buildScene(data, renderer::Mode::Ray, settings, {}), core::SceneError);
    }
    // Bone at 1200 HU is opaque in ct-bone, air clear; the same values are clear in ct-lung.
    const auto bone = core::TransferFunction::preset("ct-bone");
    const auto t = [&](double hu) { return (hu - bone.dataWindow()->lower()) / bone.dataWindow()->width; };
    CHECK(bone.evaluate(t(1200)).a > 0.5);
    CHECK(bone.evaluate(t(-1000)).a == 0.0);
    CHECK(bone.evaluate(t(40)).a == 0.0);  // soft tissue
    CHECK(core::TransferFunction::preset("ct-lung").evaluate(t(1200)).a == 0.0);
    CHECK(core::TransferFunction::preset("ct-lung").evaluate(t(-750)).a > 0.0);
    // The MR presets are fractions of whatever window the scene has.
    for (const std::string name : {"mr-default", "mr-angio", "mr-t2-brain", "mri-brain", "ramp"}) {
        CHECK_FALSE(core::TransferFunction::presetInDataUnits(name));
        CHECK_FALSE(core::TransferFunction::preset(name).dataWindow());
    }
}

TEST_CASE("a transfer-function file may give its points in data units", "[renderer]")
{
    const test::TempDir dir;
    const auto path = dir / "hu.json";
    std::ofstream(path) << R"({"units": "data", "points": [[-500, 0, 0, 0, 0], [0, 1, 0, 0, 0.5], [1500, 1, 1, 1, 1]]})";
    const auto tf = core::TransferFunction::fromJsonFile(path);
    REQUIRE(tf.dataWindow());
    CHECK(tf.dataWindow()->lower() == Approx(-500.0));
    CHECK(tf.dataWindow()->upper() == Approx(1500.0));
    CHECK(tf.points()[1].t == Approx(0.25));
    std::ofstream(dir / "bad.json") << R"({"units": "hounsfield", "points": [[0, 0, 0, 0, 0]]})";
    CHECK_THROWS_AS(core::TransferFunction::fromJsonFile(dir / "bad.json"), core::InputError);
    std::ofstream(dir / "flat.json") << R"({"units": "data", "points": [[5, 0, 0, 0, 0], [5, 1, 1, 1, 1]]})";
    CHECK_THROWS_AS(core::TransferFunction::fromJsonFile(dir / "flat.json"), core::InputError);
}
