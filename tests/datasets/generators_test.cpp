#include "datasets/generators.h"

#include "core/error.h"
#include "core/volume/volume_statistics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace cornrow;
using datasets::GeneratorSettings;

namespace {

core::Volume make(const std::string& name, glm::ivec3 dims = glm::ivec3(32),
                  std::map<std::string, std::string> keys = {},
                  core::VoxelType type = core::VoxelType::Float32)
{
    GeneratorSettings s;
    s.dims = dims;
    s.type = type;
    s.keys = std::move(keys);
    return datasets::generate("synthetic:" + name, name, s);
}

// The ML formula written out again, independently of the implementation.
double mlReference(double x, double y, double z, double fm, double a)
{
    const double pi = std::numbers::pi;
    const double r = std::hypot(x, y);
    return (1 - std::sin(pi * z / 2) + a * (1 + std::cos(2 * pi * fm * std::cos(pi * r / 2)))) / (2 * (1 + a));
}

}  // namespace

TEST_CASE("Marschner-Lobb matches its formula at known points", "[datasets]")
{
    CHECK(datasets::marschnerLobb({0, 0, 0}) == Approx(mlReference(0, 0, 0, 6, 0.25)));
    // At the origin: rho_r(0) = cos(2 pi 6) = 1, so rho = (1 + 2 alpha) / (2 (1 + alpha)) = 0.6.
    CHECK(datasets::marschnerLobb({0, 0, 0}) == Approx(0.6));
    // z = 1 with r = 1: sin = 1, cos(pi/2) = 0 -> rho_r = 1: rho = 2 alpha / (2 (1 + alpha)) = 0.2.
    CHECK(datasets::marschnerLobb({1, 0, 1}) == Approx(0.2));
    CHECK(datasets::marschnerLobb({0.3, -0.2, 0.7}, 4.0, 0.5) == Approx(mlReference(0.3, -0.2, 0.7, 4, 0.5)));
}

TEST_CASE("the Marschner-Lobb volume samples the function at voxel centres", "[datasets]")
{
    const auto v = make("marschner-lobb", glm::ivec3(41), {{"fm", "6"}, {"alpha", "0.25"}});
    REQUIRE(v.analytic());
    for (const glm::ivec3 i : {glm::ivec3(0, 0, 0), glm::ivec3(20, 20, 20), glm::ivec3(3, 17, 40)}) {
        const glm::dvec3 p = (glm::dvec3(i) + 0.5) / 41.0;
        const glm::dvec3 x = 2.0 * p - 1.0;
        CHECK(v.value(i.x, i.y, i.z) == Approx(mlReference(x.x, x.y, x.z, 6, 0.25)).epsilon(1e-6));
        CHECK(v.analytic()(p) == Approx(mlReference(x.x, x.y, x.z, 6, 0.25)));
    }
    const auto s = core::computeStatistics(v);
    CHECK(s.min >= 0.0);
    CHECK(s.max <= 1.0);
}

TEST_CASE("integer types scale the field to the type's range", "[datasets]")
{
    const auto v = make("constant", glm::ivec3(2), {{"value", "1"}}, core::VoxelType::UInt8);
    CHECK(v.value(0) == 255.0);
    CHECK(v.analytic()({0.5, 0.5, 0.5}) == 255.0);
    const auto h = make("constant", glm::ivec3(2), {{"value", "0.5"}}, core::VoxelType::UInt16);
    CHECK(h.value(0) == 32768.0);  // round(0.5 * 65535)
}

TEST_CASE("sphere: value inside, zero outside, half value on the radius", "[datasets]")
{
    const auto v = make("sphere", glm::ivec3(64), {{"radius", "0.3"}, {"value", "2"}});
    CHECK(v.value(32, 32, 32) == 2.0);
    CHECK(v.value(0, 0, 0) == 0.0);
    const auto& f = v.analytic();
    CHECK(f({0.8, 0.5, 0.5}) == Approx(1.0));  // on the radius: half of 2
    CHECK(f({0.5, 0.5, 0.5 + 0.3 - 1.0 / 64}) == Approx(2.0));  // one voxel inside: full
    const auto hard = make("sphere", glm::ivec3(16), {{"edge", "0"}});
    const auto s = core::computeStatistics(hard, 4);
    CHECK(s.histogram[1] + s.histogram[2] == 0);  // only 0 and 1, nothing between
}

TEST_CASE("shells, Shepp-Logan, step, slab and ramp have their shapes", "[datasets]")
{
    const auto shells = make("shells", glm::ivec3(48), {{"count", "3"}});
    CHECK(shells.value(24, 24, 24) == 0.0);  // the centre is between shells
    CHECK(core::computeStatistics(shells).max == Approx(1.0));

    const auto sl = make("shepp-logan", glm::ivec3(64));
    const auto& f = sl.analytic();
    CHECK(f({0.5, 0.5, 0.5}) == Approx(0.2));           // inside skull, brain 1 - 0.8
    CHECK(f({0.5, 0.5 + 0.5 * 0.9, 0.5}) == Approx(1.0));  // the skull shell (y between 0.874 and 0.92)
    CHECK(f({0.01, 0.01, 0.01}) == 0.0);

    const auto step = make("step", glm::ivec3(8, 2, 2));
    CHECK(step.value(3, 0, 0) == 0.0);
    CHECK(step.value(4, 0, 0) == 1.0);

    const auto slab = make("slab", glm::ivec3(4, 4, 9));
    const auto ss = core::computeStatistics(slab);
    CHECK(ss.mean == Approx(1.0 / 9.0));
    CHECK(slab.value(0, 0, 4) == 1.0);
    CHECK(slab.value(0, 0, 3) == 0.0);

    const auto ramp = make("ramp", glm::ivec3(10, 1, 1));
    CHECK(ramp.value(0) == Approx(0.05));
    CHECK(ramp.value(9) == Approx(0.95));
}

TEST_CASE("extreme shapes: 1x1x1 and 512x512x1", "[datasets][stability]")
{
    const auto one = make("marschner-lobb", glm::ivec3(1));
    CHECK(one.voxelCount() == 1);
    CHECK(one.value(0) == Approx(0.6));  // the centre of the box is the origin of [-1,1]^3
    const auto flat = make("shepp-logan", {512, 512, 1});
    CHECK(flat.voxelCount() == 512u * 512u);
}

TEST_CASE("unknown generators and keys, and bad values, are input errors", "[datasets]")
{
    CHECK_THROWS_WITH(make("teapot"), Catch::Contains("teapot") && Catch::Contains("marschner-lobb"));
    CHECK_THROWS_WITH(make("sphere", glm::ivec3(4), {{"radiuss", "1"}}), Catch::Contains("radiuss"));
    CHECK_THROWS_WITH(make("marschner-lobb", glm::ivec3(4), {{"fm", "six"}}), Catch::Contains("'six'"));
    CHECK_THROWS_WITH(make("sphere", glm::ivec3(4), {{"radius", "5"}}), Catch::Contains("outside"));
    CHECK_THROWS_WITH(make("step", glm::ivec3(4), {{"axis", "w"}}), Catch::Contains("x, y or z"));
}
