// The pictures do not move under a refactor: every scene of tests/golden/scenes.txt is rendered
// again by `cornrow render` and compared, all four channels, with the image the commit before the
// first restructuring rendered (tests/golden/NAME.tif, from tests/golden/make.sh).
#include "core/image/image_metrics.h"
#include "core/image/image_io.h"
#include "support/image_stats.h"
#include "support/run_command.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>

namespace test = cornrow::test;
namespace core = cornrow::core;

namespace {

struct GoldenScene {
    std::string name, flags;
};

std::string trimmed(const std::string& s)
{
    const auto first = s.find_first_not_of(' '), last = s.find_last_not_of(' ');
    return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

// The scenes, and the flags every one of them is given.
std::vector<GoldenScene> goldenScenes(std::string& common)
{
    std::ifstream in(std::string(CORNROW_GOLDEN_DIR) + "/scenes.txt");
    std::vector<GoldenScene> scenes;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line.front() == '#')
            continue;
        const auto bar = line.find('|');
        const GoldenScene scene{trimmed(line.substr(0, bar)), trimmed(line.substr(bar + 1))};
        if (scene.name == "common")
            common = scene.flags;
        else
            scenes.push_back(scene);
    }
    return scenes;
}

}  // namespace

TEST_CASE("every mode's images are those of the commit before the refactor", "[app][golden]")
{
    std::string common;
    const auto scenes = goldenScenes(common);
    REQUIRE(scenes.size() >= 20);
    REQUIRE_FALSE(common.empty());
    test::TempDir dir;
    for (const auto& scene : scenes) {
        INFO(scene.name << ": cornrow render " << common << " " << scene.flags);
        const auto path = dir / (scene.name + ".tif");
        const auto r = test::runCommand(CORNROW_EXE, "render " + common + " " + scene.flags + " --out-float " + path.string());
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const auto golden = cornrow::core::readImage(std::string(CORNROW_GOLDEN_DIR) + "/" + scene.name + ".tif");
        const auto image = cornrow::core::readImage(path);
        REQUIRE(image.width() == golden.width());
        REQUIRE(image.height() == golden.height());
        CHECK(test::maxValue(golden) > 0.5);  // a picture, not a blank that anything matches
        CHECK(core::rmse(image, golden, core::Channels::Rgba) < 1e-6);
    }
}
