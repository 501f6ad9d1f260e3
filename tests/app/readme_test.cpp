// The README's commands run as written: every line of its "Use" block, from a fresh folder
// standing in for the repository's root (so the outputs land under its out/, never in the
// checkout), with build/app/ the executables just built. Lines that read mricron-data's MRI
// are run where the package is installed (the test command installs it).
#include "support/mricron_data.h"
#include "support/run_command.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

namespace test = cornrow::test;

namespace {

// The commands of the README's first code block after "## Use", continuation lines joined.
std::vector<std::string> useCommands()
{
    const std::string readme = test::slurp(std::string(CORNROW_SOURCE_DIR) + "/README.md");
    const auto section = readme.find("\n## Use");
    const auto open = readme.find("```\n", section);
    const auto close = readme.find("```", open + 4);
    std::istringstream block(readme.substr(open + 4, close - open - 4));
    std::vector<std::string> commands;
    std::string pending;
    for (std::string line; std::getline(block, line);) {
        if (!line.empty() && line.back() == '\\') {
            pending += line.substr(0, line.size() - 1);
            continue;
        }
        commands.push_back(pending + line);
        pending.clear();
    }
    return commands;
}

}  // namespace

TEST_CASE("every command of the README's Use section runs as written and writes under out/", "[app][readme]")
{
    const auto commands = useCommands();
    REQUIRE(commands.size() >= 10);
    test::TempDir root;
    const std::string bin = std::filesystem::path(CORNROW_EXE).parent_path().string();
    int run = 0;
    for (const auto& written : commands) {
        if (written.find("/usr/share/mricron") != std::string::npos)
            test::mricronFile("ch2.nii.gz");  // the test command installs it
        if (written.find("cornrow-egl") != std::string::npos && std::string(CORNROW_EGL_EXE).empty())
            continue;  // built without EGL
        // The executables of this build in place of build/app/, and the fresh folder as the root.
        const std::string command = std::regex_replace(written, std::regex("build/app/"), bin + "/");
        INFO(written);
        const auto r = test::runCommand("/bin/sh", "-c \"cd '" + root.path().string() + "' && " +
                                                       std::regex_replace(command, std::regex("\""), "\\\"") + "\"");
        INFO(r.err);
        CHECK(r.exitCode == 0);
        ++run;
    }
    CHECK(run >= 11);
    // Everything landed under out/.
    for (const auto& entry : std::filesystem::directory_iterator(root.path()))
        CHECK(entry.path().filename() == "out");
    for (const char* file : {"out/iso.png", "out/band.png", "out/ref.tif", "out/ref.json", "out/cornrows.png",
                             "out/bench-sphere/REPORT.md"})
        CHECK(std::filesystem::exists(root / file));
}

TEST_CASE("the README's compare example shows the error the modes make", "[app][readme]")
{
    // Its scene (mid-band, lit, oblique) is one where axis2d visibly differs from the reference.
    test::TempDir root;
    const std::string bin = std::filesystem::path(CORNROW_EXE).parent_path().string();
    for (const auto& written : useCommands())
        if (written.find("--mode reference") != std::string::npos || written.find("--mode axis2d") != std::string::npos ||
            written.rfind("mkdir", 0) == 0)
            REQUIRE(test::runCommand("/bin/sh", "-c \"cd '" + root.path().string() + "' && " +
                                                    std::regex_replace(written, std::regex("build/app/"), bin + "/") + "\"")
                        .exitCode == 0);
    const auto r = test::runCommand(CORNROW_EXE, "compare '" + (root / "out/cornrows.tif").string() + "' '" +
                                                     (root / "out/ref.tif").string() + "' --json");
    REQUIRE(r.exitCode == 0);
    const double psnr = std::stod(std::regex_replace(r.out, std::regex(R"(.*"psnr":\s*([0-9.eE+-]+).*)"), "$1"));
    INFO(r.out);
    CHECK(psnr < 45.0);  // a visible error, not the 79 dB of a scene that hides it
    CHECK(psnr > 20.0);
}
