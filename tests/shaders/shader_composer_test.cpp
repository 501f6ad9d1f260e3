#include "shaders/shader_composer.h"

#include "core/error.h"
#include "shaders/shader_sources.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace cornrow::shaders;
using cornrow::core::InternalError;

TEST_CASE("a composed shader is version, defines, chunks, stage, in that order", "[shaders]")
{
    Features features;
    features.enable(Feature::StackAxis, 2).enable(Feature::Lighting);
    const auto shader = compose("slicer_slice_view.frag", {"common_window.glsl"}, features, &source);
    const auto& t = shader.text;
    REQUIRE(t.rfind("#version 330 core\n", 0) == 0);
    const auto lighting = t.find("#define LIGHTING\n");
    const auto axis = t.find("#define STACK_AXIS 2\n");
    const auto window = t.find("float applyWindow(");
    const auto stage = t.find("uniform sampler2DArray uLayers;");
    REQUIRE(lighting != std::string::npos);
    REQUIRE(axis != std::string::npos);
    REQUIRE(window != std::string::npos);
    REQUIRE(stage != std::string::npos);
    CHECK(lighting < window);
    CHECK(axis < window);
    CHECK(window < stage);
    REQUIRE(shader.parts.size() == 3);
    CHECK(shader.parts[0].name == "<defines>");
    CHECK(shader.parts[1].name == "common_window.glsl");
    CHECK(shader.parts[2].name == "slicer_slice_view.frag");
    CHECK(shader.parts[0].firstLine == 1);
    CHECK(shader.parts[1].firstLine == 4);  // after #version and two defines
}

TEST_CASE("feature keys are equal for equal sets, whatever the order of enabling", "[shaders]")
{
    Features a, b;
    a.enable(Feature::Jitter).enable(Feature::StackAxis, 1);
    b.enable(Feature::StackAxis, 1).enable(Feature::Jitter);
    CHECK(a.key() == b.key());
    b.enable(Feature::Ortho);
    CHECK(a.key() != b.key());
}

TEST_CASE("compiler logs point at the file that holds the line", "[shaders]")
{
    const auto shader = compose("slicer_slice_view.frag", {"common_window.glsl"}, {}, &source);
    const int window = shader.parts[1].firstLine, stage = shader.parts[2].firstLine;
    CHECK(shader.annotateLog("0:" + std::to_string(window + 6) + "(12): error: x") ==
          "common_window.glsl:7(12): error: x");
    CHECK(shader.annotateLog("0(" + std::to_string(stage + 2) + ") : error y") == "slicer_slice_view.frag:3 : error y");
}

TEST_CASE("shaders are embedded in the binary, not read from disk", "[shaders]")
{
    const auto names = cornrow::shaders::names();
    CHECK(std::find(names.begin(), names.end(), "common_window.glsl") != names.end());
    CHECK_FALSE(cornrow::shaders::source("common_fullscreen.vert").empty());
    CHECK_THROWS_AS(cornrow::shaders::source("nope.frag"), InternalError);
}

TEST_CASE("every feature has its own #define name, in capitals", "[shaders]")
{
    std::set<std::string_view> seen;
    for (const Feature f : kAllFeatures) {
        const std::string_view name = defineName(f);
        CHECK(seen.insert(name).second);
        CHECK(std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }));
    }
}
