#pragma once
// Runs a built executable the way a user's shell does, for the tests of the command line: exit
// code, whether a signal ended it, and what it printed.

#include "support/temp_dir.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace cornrow::test {

struct CommandResult {
    int exitCode = -1;
    bool signalled = false;
    std::string out, err;
};

inline std::string slurp(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// `exe` with `args` as one shell command line (quote what needs quoting).
inline CommandResult runCommand(const std::string& exe, const std::string& args)
{
    TempDir dir;
    const std::string command = "'" + exe + "' " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
    const int status = std::system(command.c_str());
    CommandResult r;
    // std::system runs /bin/sh: a child killed by a signal shows as 128 + signal.
    r.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "out");
    r.err = slurp(dir / "err");
    return r;
}

}  // namespace cornrow::test
