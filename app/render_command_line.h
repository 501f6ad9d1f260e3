#pragma once
// The `cornrow render` arguments that reproduce a frame: the inverse of parseArgs(Command::Render)
// for the levers a frame holds, so that the viewer can hand its current view to the command line.
// GL-free. Written: the volume, mode, compositing, window, transfer function, step, camera and
// size always; the other levers where they differ from the table's defaults and the mode uses
// them. Left out: the outputs (--out, --stats ...) and what no flag carries yet (see
// unreproducedSettings).

#include "app/options.h"

#include <string>
#include <vector>

namespace cornrow::app {

// The arguments after `cornrow render`. The transfer function is written as its name, which must
// be a preset whose points it has or the .json file it was read from (or is written to): throws
// InputError naming it otherwise, since the points themselves have no flag.
std::vector<std::string> renderCommandLine(const FrameOptions& frame);

// The settings of `frame` the line above cannot carry, in words ("lighting ambient 0.3"), so a
// caller can say what the command will not reproduce; empty when it reproduces everything.
std::vector<std::string> unreproducedSettings(const FrameOptions& frame);

// A number as the shortest text that parses back to the same double.
std::string exactNumber(double value);

// `args` as one POSIX shell line: arguments with characters outside [A-Za-z0-9_./:=,+-@%]
// single-quoted.
std::string shellLine(const std::vector<std::string>& args);

}  // namespace cornrow::app
