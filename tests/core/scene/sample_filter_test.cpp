// The choice of filter (core/scene/sample_filter.h): which classifications the texture unit's
// fixed-point weights would spoil, and the range of values the exact filter must read.
#include "core/scene/sample_filter.h"

#include "core/scene/scene.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace cornrow::core;

namespace {

Scene sceneWith(const std::string& preset, double centre = 0.5, double width = 1.0)
{
    Scene s;
    s.classifier.transferFunction = TransferFunction::preset(preset);
    s.classifier.window = IntensityWindow{centre, width};
    return s;
}

const TextureMapping kIdentity{0.0, 1.0};

}  // namespace

TEST_CASE("the classification's slope: the steepest segment over the window's width", "[core]")
{
    // narrow-band: opacity 0.6 over 0.02 of t.
    CHECK(classificationSlope(sceneWith("narrow-band").classifier, kIdentity) == Approx(30.0));
    // Half the window: twice as steep; in a texture of data 0..1000, a window 500 wide is half of it.
    CHECK(classificationSlope(sceneWith("narrow-band", 0.5, 0.5).classifier, kIdentity) == Approx(60.0));
    CHECK(classificationSlope(sceneWith("narrow-band", 500, 500).classifier, TextureMapping{0.0, 1000.0}) == Approx(60.0));
    // mid-band: opacity 0.5 and colour 0.9 * 0.5 over 0.08.
    CHECK(classificationSlope(sceneWith("mid-band").classifier, kIdentity) == Approx(6.25));
    // A zero-width window is a step.
    CHECK(std::isinf(classificationSlope(sceneWith("ramp", 0.5, 0.0).classifier, kIdentity)));
    // A constant function changes nothing, whatever the window.
    Scene constant = sceneWith("ramp", 0.5, 0.0);
    constant.classifier.transferFunction = TransferFunction({{0.0, {1, 1, 1, 0.3}}, {1.0, {1, 1, 1, 0.3}}}, "flat");
    CHECK(classificationSlope(constant.classifier, kIdentity) == 0.0);
}

TEST_CASE("auto takes the exact filter for the stiff presets and a narrow window, the texture unit for smooth ones",
          "[core]")
{
    for (const char* stiff : {"narrow-band", "step", "surface-band"}) {
        INFO(stiff);
        CHECK(chooseFilter(sceneWith(stiff), kIdentity).exact);
    }
    for (const char* smooth : {"ramp", "mid-band", "brain-surface", "mr-default", "mri-brain"}) {
        INFO(smooth);
        const FilterChoice c = chooseFilter(sceneWith(smooth), kIdentity);
        CHECK_FALSE(c.exact);
        CHECK(c.sensitivity <= kFilterErrorBudget);
        CHECK(c.reason.find("within the budget") != std::string::npos);
    }
    CHECK(chooseFilter(sceneWith("ramp", 0.5, 0.05), kIdentity).exact);  // 1/0.05/256 = 0.078
    CHECK(chooseFilter(sceneWith("ramp", 0.5, 0.0), kIdentity).exact);
    // Asked for, either way.
    Scene s = sceneWith("narrow-band");
    s.filter = Filter::Hardware;
    CHECK_FALSE(chooseFilter(s, kIdentity).exact);
    s = sceneWith("ramp");
    s.filter = Filter::Exact;
    CHECK(chooseFilter(s, kIdentity).exact);
    // MIP weighs the window; an isosurface keeps the texture unit unless told.
    s = sceneWith("narrow-band");
    s.compositing = Compositing::Mip;
    CHECK_FALSE(chooseFilter(s, kIdentity).exact);
    s.classifier.window.width = 0.01;
    CHECK(chooseFilter(s, kIdentity).exact);
    s.compositing = Compositing::Iso;
    CHECK_FALSE(chooseFilter(s, kIdentity).exact);
}

TEST_CASE("the steep range: where the classification changes, in texture values, widened by the filter's error", "[core]")
{
    // narrow-band changes between t = 0.40 and 0.44; a window of centre 0.5 and width 0.5 maps t
    // onto 0.25 + 0.5 t.
    const glm::dvec2 r = steepRange(sceneWith("narrow-band", 0.5, 0.5), kIdentity);
    CHECK(r.x == Approx(0.25 + 0.5 * 0.40 - kFilterError));
    CHECK(r.y == Approx(0.25 + 0.5 * 0.44 + kFilterError));
    // A constant function changes nowhere: an empty range.
    Scene constant = sceneWith("ramp");
    constant.classifier.transferFunction = TransferFunction({{0.0, {1, 1, 1, 0.3}}, {1.0, {1, 1, 1, 0.3}}}, "flat");
    const glm::dvec2 none = steepRange(constant, kIdentity);
    CHECK(none.x > none.y);
    // A 2D function: its boxes' values.
    Scene boxes = sceneWith("ramp");
    boxes.classifier.transferFunction2D = TransferFunction2D({{{0.2, 0.3}, {0.0, 1.0}, {1, 1, 1, 0.5}, 0.5}}, "box");
    const glm::dvec2 b = steepRange(boxes, kIdentity);
    CHECK(b.x == Approx(0.2 - kFilterError));
    CHECK(b.y == Approx(0.3 + kFilterError));
}
