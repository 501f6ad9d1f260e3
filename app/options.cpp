#include "app/options.h"

#include <iostream>

#ifndef CORNROW_VERSION
#define CORNROW_VERSION "unknown"
#endif

namespace cornrow::app {

std::string versionText() { return std::string("cornrow ") + CORNROW_VERSION + "\n"; }

bool answeredHelp(const ParsedArgs& parsed, Command command)
{
    if (parsed.help || parsed.version)
        std::cout << (parsed.help ? levers::helpText(command) : versionText());
    return parsed.help || parsed.version;
}

}  // namespace cornrow::app
