#pragma once
// The sub-commands of `cornrow` (docs/cli.md). Each takes the arguments after its name and
// returns the exit code; bad input throws core::InputError, which main() turns into exit code 2.

#include <string>
#include <vector>

namespace cornrow::app {

int runInfo(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runCompare(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);

}  // namespace cornrow::app
