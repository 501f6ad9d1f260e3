// Every lever of the registry, each at a value other than its default (its declared example),
// through every form it has: flags -> options; flags -> frame -> the copied render command ->
// frame; flags -> the viewer's state JSON -> options. Each must come back equal (the structs'
// defaulted ==, which sees every field whether or not a lever sets it). A lever left out of a
// form, a codec that does not read back what it writes, or a frame lever the viewer takes but the
// copied line cannot carry fails here.
#include "levers/command_line.h"
#include "levers/parse.h"
#include "levers/registry.h"
#include "levers/state_json.h"

#include <catch2/catch.hpp>

using namespace cornrow;
using namespace cornrow::levers;

namespace {

// The mode a lever is tried in: the one it names, else the default where it is used, else the
// first mode that uses it.
Mode modeFor(const Lever& l)
{
    if (l.name() == "--mode")
        return *renderer::modeNamed(l.declaration().example);
    if (l.usedBy(FrameOptions{}.mode))
        return FrameOptions{}.mode;
    for (const Mode m : renderer::kAllModes)
        if (l.usedBy(m))
            return m;
    FAIL(l.name() << " is used by no mode");
    return Mode::ViewAligned;
}

std::vector<std::string> args(Command command, const Lever& l, Mode mode)
{
    const std::string name = command == Command::Bench && !l.declaration().benchName.empty() ? l.declaration().benchName : l.name();
    std::vector<std::string> a{name, l.declaration().example};
    // A lever that qualifies a repeated one (--overlay-op) follows an item of it.
    if (const std::string& head = l.declaration().after; !head.empty())
        a.insert(a.begin(), {head, lever(command, head).declaration().example});
    if (l.name() != "--mode" && findLever(command, "--mode"))
        a.insert(a.begin(), {"--mode", std::string(renderer::toString(mode))});
    return a;
}

}  // namespace

TEST_CASE("every lever is declared with a help, a default's words, commands, modes and an example", "[levers]")
{
    REQUIRE(registry().size() >= 45);
    for (const Lever& l : registry()) {
        INFO(l.name());
        CHECK(l.name().starts_with("--"));
        CHECK_FALSE(l.declaration().help.empty());
        CHECK_FALSE(l.declaration().commands.empty());
        CHECK(l.declaration().usedBy != nullptr);
        CHECK_FALSE(l.declaration().example.empty());
        if (l.declaration().scope != Scope::Output)
            CHECK_FALSE(l.declaration().defaultText.empty());
        // A frame lever the viewer takes must be one the copied render line can carry.
        if (l.declaration().scope == Scope::Frame && l.takes(Command::View))
            CHECK(l.takes(Command::Render));
    }
}

TEST_CASE("every lever's example is taken by every command that takes it, and changes the options", "[levers]")
{
    for (const Lever& l : registry())
        for (const Command c : {Command::Render, Command::Bench, Command::View}) {
            if (!l.takes(c))
                continue;
            INFO(l.name() << " " << l.declaration().example << " (command " << static_cast<int>(c) << ")");
            std::vector<std::string> given{l.name(), l.declaration().example};
            if (const std::string& head = l.declaration().after; !head.empty())
                given.insert(given.begin(), {head, lever(c, head).declaration().example});
            const ParsedArgs parsed = parseArgs(c, given);
            if (!takesOneValue(l, c)) {
                // Bench keeps a list lever's values for its sweep: applied, they change the options.
                REQUIRE(parsed.lists.size() == 1);
                Options o;
                parsed.lists[0].second.at(0).set(o);
                CHECK_FALSE(o == Options{});
            } else {
                CHECK_FALSE(parsed.options == Options{});
            }
        }
}

TEST_CASE("every frame lever goes through the copied render command and back", "[levers]")
{
    std::size_t tried = 0;
    for (const Lever& l : registry()) {
        if (!l.takes(Command::Render) || l.declaration().scope != Scope::Frame)
            continue;
        const Mode mode = modeFor(l);
        INFO(l.name() << " " << l.declaration().example << " in mode " << renderer::toString(mode));
        const FrameOptions frame = parseArgs(Command::Render, args(Command::Render, l, mode)).options.frame;
        const std::vector<std::string> line = renderCommandLine(frame);
        INFO("copied: " << shellLine(line));
        CHECK(parseArgs(Command::Render, line).options.frame == frame);
        ++tried;
    }
    CHECK(tried >= 35);
}

TEST_CASE("every lever of the viewer goes through its state file and back", "[levers]")
{
    std::size_t tried = 0;
    for (const Lever& l : registry()) {
        if (!l.takes(Command::View) || l.declaration().scope == Scope::Output)
            continue;
        const Mode mode = l.name() == "--mode" ? modeFor(l) : FrameOptions{}.mode;
        INFO(l.name() << " " << l.declaration().example);
        const Options options = parseArgs(Command::View, args(Command::View, l, mode)).options;
        const std::string json = leversJson(options, Command::View).dump();
        INFO(json);
        CHECK(readLeversJson(json, "state.json", Command::View, Options{}) == options);
        ++tried;
    }
    CHECK(tried >= 30);
}

TEST_CASE("all of the viewer's levers at once go through its state file and the copied line", "[levers]")
{
    std::vector<std::string> all{"--mode", "ray"};
    for (const Lever& l : registry())
        if (l.takes(Command::View) && l.name() != "--mode" && l.declaration().scope != Scope::Output)
            all.insert(all.end(), {l.name(), l.declaration().example});
    // A second overlay, with every qualifier.
    for (const Lever& l : registry())
        if (l.declaration().repeated)
            all.insert(all.end(), {l.name(), l.declaration().example});
    const Options options = parseArgs(Command::View, all).options;
    CHECK(readLeversJson(leversJson(options, Command::View).dump(), "s", Command::View, Options{}) == options);
    CHECK(parseArgs(Command::Render, renderCommandLine(options.frame)).options.frame == options.frame);
}

TEST_CASE("the state file is held to the flags' own ranges and names the key at fault", "[levers]")
{
    const Options base;
    const auto error = [&](const std::string& frame) {
        try {
            readLeversJson(R"({"version": 2, "frame": )" + frame + "}", "v.json", Command::View, base);
        } catch (const core::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(error(R"({"step": 100})") == "v.json: view state key 'frame.step': expected a step between 1/1024 and 64 voxels, got '100'");
    CHECK(error(R"({"clip": [0.5, 0, 0, 0.25, 1, 1]})").find("0 <= min < max <= 1") != std::string::npos);
    CHECK(error(R"({"early-exit": 0})").find("an opacity in (0, 1]") != std::string::npos);
    CHECK(error(R"({"shading": [2, 0.5, 0.5, 8]})").find("weights A, D and S in [0, 1]") != std::string::npos);
    CHECK(error(R"({"mode": "slice"})").find("axis2d|axis3d|view|ray") != std::string::npos);
    CHECK(error(R"({"brick-size": 1})").find("an integer in 2..4096") != std::string::npos);
    CHECK(error(R"({"gpu-budget": 0})").find("frame.gpu-budget") != std::string::npos);
    CHECK(error(R"({"no-such-lever": 1})").find("no such setting") != std::string::npos);
    CHECK(error(R"({"split": true})").find("no such setting of frame") != std::string::npos);  // it is the viewer's
    // Saved and read back: the bricking the viewer takes.
    Options o;
    o.frame.sampling.bricking.size = 48;
    o.frame.sampling.bricking.gpuBudgetMiB = 256;
    CHECK(readLeversJson(leversJson(o, Command::View).dump(), "s", Command::View, base) == o);
}
