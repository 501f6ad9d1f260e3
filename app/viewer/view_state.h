#pragma once
// What the viewer shows, in one struct: the levers of `cornrow-view` (levers/options.h), the
// frame in the vocabulary of `cornrow render` and the viewer's own settings (the split view, the
// second mode, the panel). GL-free: how a state becomes the frame each mode draws, the split
// view's second mode, the camera reset, and the state as JSON (what "save view" writes and "load
// view" reads: every lever the viewer takes, from the registry).

#include "app/options.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace cornrow::app::viewer {

// The frame, as `cornrow render` takes it: the step and the window always set; the transfer
// function is the one shown and edited; the classification as asked for (pre-integration is
// used where it applies: renderedFrame). Beside it the viewer's own levers.
using ViewState = levers::Options;

// The modes the viewer shows (keys 1-4), as the registry's --mode gives them to cornrow-view.
const std::vector<Mode>& viewerModes();

// The split view's other mode: the one chosen, else the ray caster, or axis2d when the first is
// the ray caster (a difference against itself would be black).
Mode secondMode(const ViewState& state);
// Why the split view has no difference to show (the two modes are the same), or empty.
std::string splitRefusal(const ViewState& state);

// Pre-integration is for DVR with opacity correction; elsewhere post-classification is drawn.
bool preintegrationApplies(const FrameOptions& frame);

// The frame `mode` draws at `size`: the classification that applies, the isosurface at the
// window's centre unless set, gradient colours only for the slicers (the ray caster shades), and
// the slicers' gradients from a texture where on-the-fly was asked for (the ray caster's only).
// This is also the frame "copy render command" writes, so that render draws the same picture.
FrameOptions renderedFrame(const ViewState& state, Mode mode, glm::ivec2 size);

// The camera of `initial` (view, angles, zoom, pan); nothing else changes.
void resetCamera(ViewState& state, const ViewState& initial);

// The state as JSON and back. Reading throws InputError naming `source` and the key at fault; a
// key that is missing keeps the value of `base`.
std::string viewStateJson(const ViewState& state);
ViewState parseViewState(const std::string& json, const std::string& source, const ViewState& base);
void writeViewState(const std::filesystem::path& path, const ViewState& state);
ViewState readViewState(const std::filesystem::path& path, const ViewState& base);

}  // namespace cornrow::app::viewer
