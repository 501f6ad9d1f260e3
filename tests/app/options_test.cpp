#include "app/render_options.h"

#include "app/number_text.h"
#include "support/input_error.h"

#include <catch2/catch.hpp>

using namespace cornrow::app;

namespace {

std::string errorOf(const std::vector<std::string>& args)
{
    return cornrow::test::inputErrorText([&] { parseRenderOptions(args); });
}

}  // namespace

TEST_CASE("defaults: the built-in scene, 512x512, one frame, opacity correction on", "[app]")
{
    const auto o = parseRenderOptions({});
    CHECK(o.volume == "synthetic:marschner-lobb:n=64");
    CHECK(o.size == glm::ivec2(512, 512));
    CHECK(o.frames == 1);
    CHECK(o.opacityCorrection);
    CHECK(o.earlyExit == cornrow::core::kDefaultEarlyExit);
    CHECK_FALSE(o.window);
}

TEST_CASE("the whole flag set of CLI.md parses", "[app]")
{
    const auto o = parseRenderOptions(
        {"--volume", "synthetic:sphere", "--mode", "view", "--compositing", "iso", "--iso", "0.5",
         "--step", "1/8", "--window", "100,0", "--tf", "ct-bone", "--lighting", "--gradients", "rgb8",
         "--opacity-correction", "off", "--jitter", "--early-exit", "1", "--projection", "ortho",
         "--azimuth", "45", "--elevation=-30", "--zoom", "2.5", "--size", "640x480", "--frames", "10",
         "--out", "a.png", "--out-float", "a.tif", "--stats", "a.json"});
    CHECK(o.mode == Mode::View);
    CHECK(o.compositing == Compositing::Iso);
    CHECK(*o.iso == 0.5);
    CHECK(*o.step == 0.125);
    CHECK(o.window->centre == 100.0);
    CHECK(o.window->width == 0.0);
    CHECK(o.transferFunction == "ct-bone");
    CHECK(o.lighting);
    CHECK(o.gradients == GradientSource::Rgb8);
    CHECK_FALSE(o.opacityCorrection);
    CHECK(o.jitter);
    CHECK(o.earlyExit == 1.0);
    CHECK(o.projection == Projection::Ortho);
    CHECK(o.azimuth == 45.0);
    CHECK(o.elevation == -30.0);
    CHECK(o.zoom == 2.5);
    CHECK(o.size == glm::ivec2(640, 480));
    CHECK(o.frames == 10);
    CHECK(*o.out == "a.png");
    CHECK(*o.outFloat == "a.tif");
    CHECK(*o.stats == "a.json");
    CHECK(parseRenderOptions({"--slices", "256"}).slices == 256);
    CHECK(parseRenderOptions({}).classification == cornrow::core::Classification::Post);
    CHECK(parseRenderOptions({"--classification", "preintegrated"}).classification ==
          cornrow::core::Classification::Preintegrated);
}

TEST_CASE("malformed or unknown flags are named in the error", "[app]")
{
    CHECK_THAT(errorOf({"--bogus"}), Catch::Contains("--bogus") && Catch::Contains("unknown flag"));
    CHECK_THAT(errorOf({"stray"}), Catch::Contains("stray"));
    CHECK_THAT(errorOf({"--slices"}), Catch::Contains("--slices") && Catch::Contains("needs a value"));
    CHECK_THAT(errorOf({"--slices", "abc"}), Catch::Contains("--slices") && Catch::Contains("'abc'"));
    CHECK_THAT(errorOf({"--slices", "0"}), Catch::Contains("--slices"));
    CHECK_THAT(errorOf({"--step", "-1"}), Catch::Contains("--step"));
    CHECK_THAT(errorOf({"--step", "1/0"}), Catch::Contains("--step"));
    CHECK_THAT(errorOf({"--mode", "splat"}), Catch::Contains("--mode") && Catch::Contains("axis2d"));
    CHECK_THAT(errorOf({"--window", "5"}), Catch::Contains("--window"));
    CHECK_THAT(errorOf({"--window", "5,-1"}), Catch::Contains("--window"));
    CHECK_THAT(errorOf({"--size", "0x10"}), Catch::Contains("--size"));
    CHECK_THAT(errorOf({"--size", "big"}), Catch::Contains("--size"));
    CHECK_THAT(errorOf({"--zoom", "0"}), Catch::Contains("--zoom"));
    CHECK_THAT(errorOf({"--azimuth", "nan"}), Catch::Contains("--azimuth"));
    CHECK_THAT(errorOf({"--early-exit", "0"}), Catch::Contains("--early-exit"));
    CHECK_THAT(errorOf({"--out", "a.jpg"}), Catch::Contains("--out") && Catch::Contains(".png"));
    CHECK_THAT(errorOf({"--out-float", "a.png"}), Catch::Contains("--out-float"));
    CHECK_THAT(errorOf({"--tf", "nope"}), Catch::Contains("nope"));
    CHECK_THAT(errorOf({"--lighting=yes"}), Catch::Contains("--lighting"));
    CHECK_THAT(errorOf({"--frames", "2", "--frames", "3"}), Catch::Contains("twice"));
    CHECK_THAT(errorOf({"--slices", "4", "--step", "1"}), Catch::Contains("--slices and --step"));
    CHECK_THAT(errorOf({"--compositing", "iso"}), Catch::Contains("--iso"));
}

TEST_CASE("flags a mode does not use are reported", "[app]")
{
    const auto o = parseRenderOptions({"--mode", "slice", "--lighting", "--size", "8x8"});
    CHECK(flagsWithoutEffect(o) == std::vector<std::string>{"--lighting"});
    const auto r = parseRenderOptions({"--mode", "ray", "--jitter"});
    CHECK(flagsWithoutEffect(r).empty());
    const auto v = parseRenderOptions({"--mode", "view", "--jitter"});
    CHECK(flagsWithoutEffect(v) == std::vector<std::string>{"--jitter"});
}

TEST_CASE("the render scale parses auto, decimals and fractions above 0 up to 1", "[unit][render-scale]")
{
    CHECK(cornrow::app::parseRenderScale("--render-scale", "auto").automatic);
    CHECK(cornrow::app::parseRenderScale("--render-scale", "0.5").fixed == 0.5);
    CHECK(cornrow::app::parseRenderScale("--render-scale", "1/3").fixed == Approx(1.0 / 3));
    for (const char* bad : {"0", "-1", "1.5", "x", "0.5x", "nan", "", "1/0"})
        CHECK_THROWS_AS(cornrow::app::parseRenderScale("--render-scale", bad), cornrow::core::InputError);
    CHECK(parseRenderOptions({"--render-scale", "1/4"}).renderScale.fixed == 0.25);
    CHECK(errorOf({"--render-scale", "2"}).find("--render-scale") != std::string::npos);
}
