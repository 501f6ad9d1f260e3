#pragma once
// The command line of `render`, `bench` and `cornrow-view`, read through the registry: every
// malformed value, unknown flag or flag given twice (render, view) throws InputError naming the
// flag. `bench` takes each lever as a list (a comma list, or the flag repeated; a value that holds
// commas itself, as --window and --clip do, is one item, so repeat the flag for several).

#include "levers/lever.h"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cornrow::levers {

struct ParsedArgs {
    Options options;
    std::set<std::string> given;               // the flags that appeared, by their registry name
    std::map<std::string, std::string> text;   // render, view: the value each was given, as given
    // bench: the values of each list lever given, in the order given
    struct Value {
        std::string text;
        Setter set;
    };
    std::vector<std::pair<const Lever*, std::vector<Value>>> lists;
    std::vector<std::string> positional;       // cornrow-view's SPEC
    bool help = false, version = false;
};

ParsedArgs parseArgs(Command command, const std::vector<std::string>& args);

// The levers given that `mode` does not use (for a warning).
std::vector<std::string> flagsWithoutEffect(const ParsedArgs& parsed, Mode mode);

// A refusal in the user's words: the flags (with their values) of the settings in conflict.
std::string describeRefusal(const core::SceneError& error, const ParsedArgs& parsed);

// Bench: takes one value of `lever`, not a list.
bool takesOneValue(const Lever& lever, Command command);

}  // namespace cornrow::levers
