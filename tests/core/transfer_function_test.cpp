#include "core/transfer_function.h"

#include "core/error.h"
#include "support/temp_dir.h"

#include <catch2/catch.hpp>

#include <fstream>

using cornrow::core::InputError;
using cornrow::core::TransferFunction;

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
