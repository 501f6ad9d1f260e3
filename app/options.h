#pragma once
// The flag vocabulary of `cornrow render`, `cornrow bench` and `cornrow-view`: one table of every
// flag (name, value syntax, range, default, help line, the commands that take it), from which the
// three parse their arguments and print their help. A frame's levers mean the same in all three;
// `bench` takes each of them as a list (a comma list, or the flag repeated; a value that holds
// commas itself, as --window and --clip do, is one item, so repeat the flag for several).

#include "core/scene/camera.h"
#include "core/error.h"
#include "core/gl/framebuffer.h"
#include "datasets/volume_spec.h"
#include "renderer/mode.h"
#include "renderer/sampling.h"
#include "renderer/scene_builder.h"

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cornrow::app {

using renderer::Mode;

enum class Command { Render, Bench, View };

// One frame as the command line sets it: what `render` renders and each bench row measures.
struct FrameOptions {
    std::string volume = datasets::kDefaultVolumeSpec;
    Mode mode = Mode::View;
    renderer::SceneSettings scene;
    renderer::Sampling sampling;
    core::CameraSettings camera;
    glm::ivec2 size{512, 512};
    int frames = 1;
    core::gl::ColorFormat target = core::gl::ColorFormat::RGBA32F;

    // In world space: through the volume's orientation.
    core::Camera makeCamera(const core::Volume& volume) const
    {
        return core::makeCamera(camera, volume.extent(), size, volume.boxAxes().axes);
    }
};

struct Options {
    FrameOptions frame;
    // render
    std::optional<std::string> out, outFloat, stats;
    std::optional<bool> labels;  // default: on for --mode slice
    bool labelsShown() const { return labels.value_or(frame.mode == Mode::Slice); }
    // bench
    std::string benchOut;
    bool benchImages = false;  // write each row's image
    double referenceStep = renderer::Sampling::kDefaultReferenceStep;
    // cornrow-view
    std::filesystem::path screenshotDir = ".";
};

using Setter = std::function<void(Options&)>;

struct Flag {
    using Parser = std::function<Setter(const std::string& flag, const std::string& value)>;
    Flag(std::string name, std::string benchName, std::string syntax, std::string help, std::string defaultText,
         std::vector<Command> commands, bool picture, bool compound, std::optional<core::Setting> setting,
         std::function<bool(Mode)> usedBy, Parser parse)
        : name(std::move(name)), benchName(std::move(benchName)), syntax(std::move(syntax)), help(std::move(help)),
          defaultText(std::move(defaultText)), commands(std::move(commands)), picture(picture), compound(compound),
          setting(setting), usedBy(std::move(usedBy)), parse(std::move(parse))
    {
    }

    std::string name;        // "--step"
    std::string benchName;   // bench's plural spelling where the contract has one ("--steps")
    std::string syntax;      // the value as help shows it; empty for a switch (which also takes on|off)
    std::string help;
    std::string defaultText; // empty where there is none
    std::vector<Command> commands;
    // A lever of the picture: it changes the reference too, so bench renders one reference per
    // combination of these (the others, such as the mode and its sampling, share it).
    bool picture = false;
    bool compound = false;   // the value holds commas
    std::optional<core::Setting> setting;  // the concept a refusal names
    std::function<bool(Mode)> usedBy;      // the modes it changes anything for
    Parser parse;
    bool single = false;     // bench takes one value, not a list (its folder, the reference step, frames)
    std::string benchDefault;  // the sweep bench makes when the flag is not given (else: the default)

    bool takes(Command c) const;
    bool isSwitch() const { return syntax.empty(); }
};

const std::vector<Flag>& flagTable();
// The flag `name` of `command` (bench's plural spellings included), or null.
const Flag* findFlag(Command command, const std::string& name);

struct ParsedArgs {
    Options options;
    std::set<std::string> given;               // the flags that appeared, by their table name
    std::map<std::string, std::string> text;   // render, view: the value each was given, as given
    // bench: the values of each list flag given, in the order given
    struct Value {
        std::string text;
        Setter set;
    };
    std::vector<std::pair<const Flag*, std::vector<Value>>> lists;
    std::vector<std::string> positional;       // cornrow-view's SPEC
    bool help = false, version = false;
};

// Parses the arguments of `command`; every malformed value, unknown flag or flag given twice
// (render, view) throws InputError naming the flag.
ParsedArgs parseArgs(Command command, const std::vector<std::string>& args);

// The flags given that `mode` does not use (for a warning).
std::vector<std::string> flagsWithoutEffect(const ParsedArgs& parsed, Mode mode);

// A refusal in the user's words: the flags (with their values) of the settings in conflict.
std::string describeRefusal(const core::SceneError& error, const ParsedArgs& parsed);

// The help of one command, generated from the table: every flag with its syntax and default.
std::string helpText(Command command);
// The table as Markdown, for the README (a test checks that the README holds it unchanged).
std::string flagTableMarkdown();
std::string versionText();
// Prints the help or the version when the arguments asked for either; true when they did.
bool answeredHelp(const ParsedArgs& parsed, Command command);

std::string toString(core::Compositing compositing);
std::string toString(core::Classification classification);

}  // namespace cornrow::app
