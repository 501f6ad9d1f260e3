#pragma once
// The levers as the command-line programs use them (levers/: the registry, its parser and help),
// and what only the programs know: their version, and answering --help and --version.

#include "levers/command_line.h"
#include "levers/help.h"
#include "levers/parse.h"
#include "levers/registry.h"

#include <string>

namespace cornrow::app {

using levers::Command;
using levers::FrameOptions;
using levers::Mode;
using levers::Options;
using levers::ParsedArgs;

std::string versionText();
// Prints the help or the version when the arguments asked for either; true when they did.
bool answeredHelp(const ParsedArgs& parsed, Command command);

}  // namespace cornrow::app
