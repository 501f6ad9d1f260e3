#include "core/scene/transfer_function.h"

#include "core/scene/classifier.h"
#include "core/error.h"
#include "support/temp_dir.h"

#include <catch2/catch.hpp>

#include <cmath>

#include <filesystem>
#include <fstream>

using cornrow::core::InputError;
using cornrow::core::TransferFunction;
namespace core = cornrow::core;

TEST_CASE("the ramp preset is grey t with opacity t", "[core]")
{
    const auto tf = TransferFunction::preset("ramp");
    CHECK(tf.evaluate(0.25) == glm::dvec4(0.25));
    CHECK(tf.evaluate(-1.0) == glm::dvec4(0.0));
    CHECK(tf.evaluate(2.0) == glm::dvec4(1.0));
    const auto table = tf.lookupTable(5);
    CHECK(table[0].a == 0.0f);
    CHECK(table[1].a == Approx(0.25));
    CHECK(table[4].r == 1.0f);
}

TEST_CASE("every preset is valid", "[core]")
{
    for (const auto& name : TransferFunction::presetNames())
        CHECK_NOTHROW(TransferFunction::preset(name));
    CHECK_THROWS_WITH(TransferFunction::preset("nope"), Catch::Contains("nope") && Catch::Contains("ramp"));
}

TEST_CASE("a jump (two points at the same t) is a step, not a NaN", "[core][stability]")
{
    const TransferFunction tf({{0.5, {0, 0, 0, 0}}, {0.5, {1, 1, 1, 1}}}, "jump");
    CHECK(tf.evaluate(0.4999) == glm::dvec4(0.0));
    CHECK(tf.evaluate(0.5) == glm::dvec4(1.0));
    CHECK(tf.evaluate(0.6) == glm::dvec4(1.0));
}

TEST_CASE("transfer function files are read and checked", "[core]")
{
    cornrow::test::TempDir dir;
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    };
    const auto good = write("good.json", R"({"points": [[0, 0, 0, 0, 0], [0.5, 1, 0, 0, 0.5], [1, 1, 1, 1, 1]]})");
    const auto tf = TransferFunction::fromSpec(good);
    CHECK(tf.evaluate(0.25).r == Approx(0.5));
    CHECK(tf.evaluate(0.75).g == Approx(0.5));

    const auto descending = write("desc.json", R"({"points": [[0.5, 0, 0, 0, 0], [0.2, 1, 1, 1, 1]]})");
    CHECK_THROWS_WITH(TransferFunction::fromSpec(descending), Catch::Contains("desc.json") && Catch::Contains("ascend"));
    const auto outside = write("out.json", R"({"points": [[0, 0, 0, 0, 2]]})");
    CHECK_THROWS_WITH(TransferFunction::fromSpec(outside), Catch::Contains("[0,1]"));
    const auto notJson = write("bad.json", "{points");
    CHECK_THROWS_WITH(TransferFunction::fromSpec(notJson), Catch::Contains("bad.json") && Catch::Contains("JSON"));
    const auto wrongShape = write("shape.json", R"({"points": [[0, 0, 0]]})");
    CHECK_THROWS_WITH(TransferFunction::fromSpec(wrongShape), Catch::Contains("[t, r, g, b, a]"));
    CHECK_THROWS_AS(TransferFunction::fromSpec((dir / "missing.json").string()), InputError);
}

TEST_CASE("the largest opacity over an interval: at its ends or at a point inside", "[unit][transfer-function]")
{
    const core::TransferFunction tf({{0.0, {0, 0, 0, 0}}, {0.4, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 0.8}}, {0.6, {1, 1, 1, 0}}},
                                    "band");
    CHECK(tf.maxOpacity(0.0, 0.4) == 0.0);
    CHECK(tf.maxOpacity(0.0, 0.45) == Approx(0.4));
    CHECK(tf.maxOpacity(0.3, 0.9) == Approx(0.8));  // the peak between the ends
    CHECK(tf.maxOpacity(0.6, 1.0) == 0.0);
}

TEST_CASE("the classified table is premultiplied and opacity-corrected for its one distance", "[unit][transfer-function]")
{
    const core::TransferFunction tf({{0.0, {0.2, 0.4, 0.6, 0.0}}, {1.0, {1.0, 0.5, 0.25, 1.0}}}, "ramp-ish");
    const int n = 1024;
    // Entry i stands for t = i / (n - 1), where the ramp's opacity is t and its colour linear
    // between the two points; corrected for a distance `ratio` times ds0 the opacity is
    // 1 - (1 - t)^ratio (docs/cli.md), and the colour is premultiplied by it. (Floats: 1e-6.)
    for (double ratio : {0.25, 1.0, 2.0}) {
        const auto table = core::classifiedLookupTable(tf, n, ratio, true);
        REQUIRE(table.size() == static_cast<std::size_t>(n));
        for (int i : {0, 1, 300, 512, 1022, 1023}) {
            const double t = i / double(n - 1);
            const double a = 1.0 - std::pow(1.0 - t, ratio);
            CHECK(table[i].a == Approx(a).margin(1e-6));
            CHECK(table[i].r == Approx((0.2 + 0.8 * t) * a).margin(1e-6));
            CHECK(table[i].g == Approx((0.4 + 0.1 * t) * a).margin(1e-6));
            CHECK(table[i].b == Approx((0.6 - 0.35 * t) * a).margin(1e-6));
        }
        CHECK(table.back().a == 1.0f);  // opaque stays opaque at every distance
    }
    // Uncorrected, the opacity is the function's own whatever the distance.
    const auto uncorrected = core::classifiedLookupTable(tf, n, 4.0, false);
    CHECK(uncorrected[512].a == Approx(512.0 / 1023).margin(1e-6));
    CHECK(uncorrected[512].r == Approx((0.2 + 0.8 * 512.0 / 1023) * 512.0 / 1023).margin(1e-6));
}

TEST_CASE("a transfer-function path that is a folder, or a file with text after its JSON, is an input error", "[core]")
{
    cornrow::test::TempDir dir;
    std::filesystem::create_directory(dir / "folder.json");
    CHECK_THROWS_AS(cornrow::core::TransferFunction::fromSpec((dir / "folder.json").string()), cornrow::core::InputError);
    std::ofstream(dir / "trailing.json") << R"({"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]} {"points": []})";
    CHECK_THROWS_WITH(cornrow::core::TransferFunction::fromSpec((dir / "trailing.json").string()), Catch::Contains("not valid JSON"));
}

// Found by fuzz/transfer_function_fuzzer.cpp: a function in data units came back from its own
// file with t differing in the last bits (its [0,1] points were mapped back through the window).
TEST_CASE("fuzz finding: a function in data units reads back from its file to the same points", "[core]")
{
    cornrow::test::TempDir dir;
    std::ofstream(dir / "found.json")
        << R"({"points":[[-2000.1,0.0,0.0,0.0,0.0],[-200.0,0.5,0.3,0.2,0.0],[-80.0,0.9,0.75,0.45,0.02],)"
           R"([40.42949672960,0.85,0.35,0.3,0.08],[120.0,0.95,0.6,0.5,0.1],[400.1,1.0,0.95,0.85,0.3],)"
           R"([3000.0,1.0,1.0,1.0,0.4]],"units":"data"})";
    const auto tf = TransferFunction::fromJsonFile(dir / "found.json");
    tf.writeJsonFile(dir / "again.json");
    const auto again = TransferFunction::fromJsonFile(dir / "again.json");
    CHECK(samePoints(tf.points(), again.points()));
    REQUIRE(again.dataWindow());
    CHECK(again.dataWindow()->lower() == tf.dataWindow()->lower());
    CHECK(again.dataWindow()->width == tf.dataWindow()->width);
}
