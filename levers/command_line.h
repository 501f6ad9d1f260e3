#pragma once
// The `cornrow render` arguments that reproduce a frame, written from the registry: every frame
// lever render takes that the frame's mode uses, where it differs from the default (some always:
// the volume, mode, compositing, transfer function, step, camera and size), so that the viewer can
// hand its view to the command line and render draws the same picture. GL-free.

#include "levers/options.h"

#include <string>
#include <vector>

namespace cornrow::levers {

// The arguments after `cornrow render`. The transfer function is written as its name, which must
// be a preset whose points it has or the .json file it was read from (or is written to): throws
// InputError naming it otherwise, since the points themselves have no flag.
std::vector<std::string> renderCommandLine(const FrameOptions& frame);

// `args` as one POSIX shell line: arguments with characters outside [A-Za-z0-9_./:=,+-@%]
// single-quoted.
std::string shellLine(const std::vector<std::string>& args);

}  // namespace cornrow::levers
