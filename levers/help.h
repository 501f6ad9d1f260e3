#pragma once
// The help of each command and the README's table of flags, generated from the registry.

#include "levers/lever.h"

#include <string>

namespace cornrow::levers {

// The help of one command: every lever it takes, with its syntax and default.
std::string helpText(Command command);
// The registry as Markdown, for the README (a test checks that the README holds it unchanged).
std::string flagTableMarkdown();

}  // namespace cornrow::levers
