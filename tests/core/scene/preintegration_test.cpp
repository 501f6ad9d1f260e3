// The exact segment integral of core/scene/preintegration.h against closed forms and against brute-force
// composition of very many opacity-corrected samples, and the pre-integration table built from it.
#include "core/scene/preintegration.h"

#include "core/scene/classifier.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

using namespace cornrow;
using core::TransferFunction;

namespace {

// Front-to-back composition of n opacity-corrected samples at the middles of n equal parts of the
// segment: converges to the emission-absorption integral at second order in 1/n.
glm::dvec4 bruteForce(const std::function<glm::dvec4(double)>& rgbaAt, double length, int n = 40000)
{
    glm::dvec4 sum(0.0);
    const double d = length / n;
    for (int k = 0; k < n; ++k) {
        const glm::dvec4 c = rgbaAt((k + 0.5) / n);
        const double a = core::correctOpacity(std::clamp(c.a, 0.0, 1.0), d);
        sum += (1.0 - sum.a) * glm::dvec4(glm::dvec3(c) * a, a);
    }
    return sum;
}

double largestDifference(const glm::dvec4& a, const glm::dvec4& b)
{
    const glm::dvec4 d = glm::abs(a - b);
    return std::max({d.r, d.g, d.b, d.a});
}

const TransferFunction kBand({{0.0, {0.2, 0.3, 0.9, 0.0}},
                              {0.40, {1.0, 0.9, 0.8, 0.0}},
                              {0.42, {1.0, 0.5, 0.1, 0.6}},
                              {0.44, {0.3, 0.9, 0.4, 0.0}},
                              {1.0, {1.0, 1.0, 1.0, 0.2}}},
                             "band");

}  // namespace

TEST_CASE("a constant piece: opacity correction's closed form, colour times opacity", "[preintegration]")
{
    for (double a : {0.0, 1e-6, 0.3, 0.999999, 1.0})
        for (double length : {1e-4, 0.5, 1.0, 7.0}) {
            const glm::dvec4 rgba(0.4, 0.5, 0.6, a);
            const glm::dvec4 s = core::integratePiece(rgba, rgba, length);
            const double alpha = core::correctOpacity(a, length);
            // correctOpacity's 1 - pow loses digits at small opacities; expm1 does not.
            CHECK(s.a == Approx(alpha).epsilon(1e-9).margin(1e-15));
            CHECK(s.r == Approx(0.4 * alpha).epsilon(1e-9).margin(1e-15));
        }
}

TEST_CASE("a linear piece matches brute-force composition to 1e-7", "[preintegration]")
{
    for (const auto& [a0, a1] : {std::pair{0.0, 0.6}, std::pair{0.6, 0.0}, std::pair{0.1, 0.9}, std::pair{0.0, 1.0},
                                 std::pair{1.0, 0.2}, std::pair{1e-5, 2e-5}}) {
        const glm::dvec4 front(1.0, 0.2, 0.0, a0), back(0.0, 0.4, 1.0, a1);
        for (double length : {0.25, 1.0, 4.0}) {
            INFO("a " << a0 << " -> " << a1 << " over " << length);
            const glm::dvec4 exact = core::integratePiece(front, back, length);
            const glm::dvec4 brute = bruteForce([&](double u) { return front + (back - front) * u; }, length);
            // Where the opacity reaches 1, -ln(1 - a) has a pole: the brute force's midpoints
            // converge only at first order there (1e-5 at 40000 samples), the integral does not.
            CHECK(largestDifference(exact, brute) < (std::max(a0, a1) == 1.0 ? 2e-5 : 1e-7));
            CHECK(exact.a >= 0.0);
            CHECK(exact.a <= 1.0);
        }
    }
}

TEST_CASE("an opacity of 1 at one point has finite optical depth; over a stretch it is opaque", "[preintegration]")
{
    const TransferFunction peak({{0.4, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 1}}, {0.6, {1, 1, 1, 0}}}, "peak");
    const core::SegmentIntegrator integrator(peak);
    const glm::dvec4 through = integrator.integrate(0.3, 0.7, 1.0);
    CHECK(std::isfinite(through.a));
    CHECK(through.a < 1.0);
    // The brute force never lands on the point itself (n even: no midpoint at t = 0.5).
    const glm::dvec4 brute = bruteForce([&](double u) { return peak.evaluate(0.3 + 0.4 * u); }, 1.0, 200000);
    CHECK(largestDifference(through, brute) < 1e-4);
    const TransferFunction jump({{0.5, {0.9, 0.1, 0.1, 0}}, {0.5, {0.1, 0.9, 0.1, 1}}}, "jump");
    const glm::dvec4 opaque = core::SegmentIntegrator(jump).integrate(0.2, 0.8, 0.01);
    CHECK(opaque.a == 1.0);
    CHECK(opaque.g == Approx(0.9));
}

TEST_CASE("a segment that starts opaque and turns transparent is finite, against brute force", "[preintegration]")
{
    // From the ramp's top (opacity 1) down: where 1 - a rounded to 0 the depth was 0 * inf and
    // the table's row from t = 1 came out NaN (the pre-integrated renderers' black speckles).
    const TransferFunction ramp({{0.0, {0.0, 0.0, 0.0, 0.0}}, {1.0, {1.0, 0.5, 0.25, 1.0}}}, "ramp");
    const core::SegmentIntegrator integrator(ramp);
    for (const double back : {0.999, 0.99, 0.95, 0.8}) {
        const glm::dvec4 down = integrator.integrate(1.0, back, 0.5);
        INFO("t from 1 to " << back);
        CHECK(std::isfinite(down.r));
        CHECK(std::isfinite(down.a));
        const glm::dvec4 brute = bruteForce([&](double u) { return ramp.evaluate(1.0 + (back - 1.0) * u); }, 0.5);
        CHECK(largestDifference(down, brute) < 1e-4);
    }
    for (const glm::vec4& entry : core::preintegrationTable(ramp, 256, 0.5)) {
        REQUIRE(std::isfinite(entry.r));
        REQUIRE(std::isfinite(entry.a));
    }
}

TEST_CASE("segments across breakpoints, both directions, against brute force", "[preintegration]")
{
    const core::SegmentIntegrator integrator(kBand);
    for (const auto& [t0, t1] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.0}, std::pair{0.39, 0.45}, std::pair{0.43, 0.41},
                                 std::pair{-0.5, 1.5}, std::pair{0.2, 0.2}, std::pair{0.42, 0.42}}) {
        for (double length : {0.5, 1.0, 3.0}) {
            INFO("t " << t0 << " -> " << t1 << " over " << length);
            const glm::dvec4 exact = integrator.integrate(t0, t1, length);
            const glm::dvec4 brute = bruteForce([&, t0 = t0, t1 = t1](double u) { return kBand.evaluate(t0 + (t1 - t0) * u); }, length);
            CHECK(largestDifference(exact, brute) < 2e-7);
        }
    }
    CHECK(integrator.integrate(0.1, 0.39, 2.0) == glm::dvec4(0.0));
}

TEST_CASE("lighting is the shaded straight colour along the segment", "[preintegration]")
{
    const core::SegmentIntegrator integrator(kBand);
    const core::SegmentShading light = core::SegmentShading::constant({0.6, 0.25});
    const glm::dvec4 lit = integrator.integrate(0.38, 0.46, 1.0, light);
    const glm::dvec4 brute = bruteForce(
        [&](double u) {
            const glm::dvec4 c = kBand.evaluate(0.38 + 0.08 * u);
            return glm::dvec4(glm::dvec3(c) * 0.6 + 0.25, c.a);
        },
        1.0);
    CHECK(largestDifference(lit, brute) < 1e-7);
}

TEST_CASE("shading linear along the segment lights a thin band where it lies", "[preintegration]")
{
    const core::SegmentIntegrator integrator(kBand);
    const core::SegmentShading light{{0.2, 0.0}, {1.0, 0.4}};  // front: dark, back: bright with a highlight
    const glm::dvec4 lit = integrator.integrate(0.30, 0.50, 1.0, light);
    const glm::dvec4 brute = bruteForce(
        [&](double u) {
            const glm::dvec4 c = kBand.evaluate(0.30 + 0.20 * u);
            return glm::dvec4(glm::dvec3(c) * (0.2 + 0.8 * u) + 0.4 * u, c.a);
        },
        1.0);
    // The product of two linear functions is not linear: each piece takes the lit colour as
    // linear between its ends, exact to the square of the piece's share of the shading change.
    CHECK(largestDifference(lit, brute) < 2e-3);
    // The band sits at 0.6 of the way: lit as there, not as at the segment's middle.
    const glm::dvec4 unlit = integrator.integrate(0.30, 0.50, 1.0);
    CHECK(lit.r / unlit.r == Approx(0.2 + 0.8 * 0.6 + 0.4 * 0.6 / kBand.evaluate(0.42).r).epsilon(0.05));
}

TEST_CASE("the window's clamp and a zero-width window are integrated exactly", "[preintegration]")
{
    const TransferFunction ramp = TransferFunction::preset("ramp");
    const core::SegmentIntegrator integrator(ramp);
    // Values 0 -> 100 through the window [40, 60]: t is 0 for 40% of the way, a ramp over 20%,
    // 1 (opaque: opacity 1) from 60% on.
    const core::IntensityWindow window{50.0, 20.0};
    for (const auto& [v0, v1] : {std::pair{0.0, 100.0}, std::pair{100.0, 0.0}, std::pair{45.0, 55.0}, std::pair{-5.0, 30.0}}) {
        INFO("v " << v0 << " -> " << v1);
        const glm::dvec4 exact = integrator.integrateValues(window, v0, v1, 2.0);
        const glm::dvec4 brute =
            bruteForce([&, v0 = v0, v1 = v1](double u) { return ramp.evaluate(window.apply(v0 + (v1 - v0) * u)); }, 2.0);
        CHECK(largestDifference(exact, brute) < 1e-6);
    }
    const TransferFunction half({{0.0, {1, 0, 0, 0.1}}, {1.0, {0, 1, 0, 0.5}}}, "two");
    const core::SegmentIntegrator steps(half);
    const core::IntensityWindow step{30.0, 0.0};
    const glm::dvec4 exact = steps.integrateValues(step, 0.0, 40.0, 4.0);
    const glm::dvec4 brute = bruteForce([&](double u) { return half.evaluate(step.apply(40.0 * u)); }, 4.0);
    CHECK(largestDifference(exact, brute) < 1e-6);
}

TEST_CASE("the pre-integration table: exact at its length, opacity exact at every length", "[preintegration]")
{
    const int size = 64;
    const double length = 1.0;
    const auto table = core::preintegrationTable(kBand, size, length);
    const core::SegmentIntegrator integrator(kBand);
    double colourErrorHalf = 0.0, colourErrorDouble = 0.0;
    for (int j = 0; j < size; j += 3)
        for (int i = 0; i < size; i += 3) {
            if (std::abs(i - j) < 1)
                continue;  // the diagonal integrates a texel's width instead
            const double t0 = i / (size - 1.0), t1 = j / (size - 1.0);
            const glm::vec4 e = table[static_cast<std::size_t>(j) * size + i];
            for (double d : {0.5, 1.0, 2.0}) {
                const glm::dvec4 exact = integrator.integrate(t0, t1, d);
                const double alpha = 1.0 - std::exp(-e.a * d);
                const glm::dvec3 colour = glm::dvec3(e) * alpha;
                INFO("t " << t0 << " -> " << t1 << " over " << d);
                CHECK(alpha == Approx(exact.a).margin(2e-6));  // float storage
                const double colourError = glm::length(colour - glm::dvec3(exact));
                if (d == 1.0)
                    CHECK(colourError < 2e-6);
                else
                    (d < 1.0 ? colourErrorHalf : colourErrorDouble) = std::max(d < 1.0 ? colourErrorHalf : colourErrorDouble, colourError);
            }
        }
    WARN("pre-integration table for length 1 read at length 1/2 and 2: largest colour error " << colourErrorHalf << " and "
         << colourErrorDouble << " (self-attenuation within the segment)");
    // The band reaches opacity 0.6 per voxel; a segment's colour changes with its length only
    // through self-attenuation, a few percent of the colour at most here.
    CHECK(colourErrorHalf < 0.05);
    CHECK(colourErrorDouble < 0.1);
}

TEST_CASE("a band narrower than a table texel keeps its integral", "[preintegration]")
{
    const int size = 256;
    const double centre = 100.3 / 255.0, width = 0.2 / 255.0;  // a fifth of a texel, off the grid
    const TransferFunction thin({{centre - width / 2, {1, 1, 1, 0}}, {centre, {1, 1, 1, 0.5}}, {centre + width / 2, {1, 1, 1, 0}}},
                                "thin");
    const auto table = core::preintegrationTable(thin, size, 1.0);
    for (const glm::vec4& e : table) {
        REQUIRE(std::isfinite(e.a));
        REQUIRE(e.a >= 0.0f);
    }
    // A segment from t = 0.3 to 0.5 crosses the band: its optical depth is the band's integral
    // over the t span, read from the entries around it.
    const core::SegmentIntegrator integrator(thin);
    const double exact = integrator.integrate(0.3, 0.5, 1.0).a;
    const int i = static_cast<int>(std::round(0.3 * (size - 1))), j = static_cast<int>(std::round(0.5 * (size - 1)));
    const double alpha = 1.0 - std::exp(-table[static_cast<std::size_t>(j) * size + i].a);
    CHECK(alpha == Approx(exact).epsilon(0.02));
    // A segment that stays inside the band's texel still sees it (the texel-wide diagonal), with
    // the optical depth of a texel-wide stretch in t.
    const int k = static_cast<int>(std::round(centre * (size - 1)));
    CHECK(table[static_cast<std::size_t>(k) * size + k].a > 0.0f);
}

TEST_CASE("building the table: time for the viewer's edits", "[preintegration]")
{
    const TransferFunction tf = TransferFunction::preset("brain-surface");
    for (int size : {128, 256, 512}) {
        const auto start = std::chrono::steady_clock::now();
        const auto table = core::preintegrationTable(tf, size, 1.0);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        WARN("pre-integration table " << size << "x" << size << ": " << ms << " ms");
        CHECK(table.size() == static_cast<std::size_t>(size) * size);
    }
}
