#pragma once
// The viewer's layer list, GL-free: the overlays of a frame (--overlay and its --overlay-* levers)
// added, removed, reordered, shown or hidden and given an operator. A frame holds an overlay in
// two lists, its file (FrameOptions::overlays) and its settings (SceneSettings::overlays), paired
// index by index; every operation here changes both, so they stay in step. The list's order is
// the order the layers combine in: the intensity first, then each overlay over what is below it.
// The viewer loads the volumes the list names before its next frame (Viewer::followOverlayLevers).

#include "app/options.h"
#include "core/scene/overlay_layer.h"

#include <cstddef>
#include <string>

namespace cornrow::app::viewer {

// Each returns true when it changed `frame`; an index past the list changes nothing.

// A new overlay at the end (the top), with the default settings; refused for an empty file name
// and past core::kMaxOverlays (the most a frame draws).
bool addOverlay(FrameOptions& frame, const std::string& file);
bool removeOverlay(FrameOptions& frame, std::size_t i);
// Overlay i swapped with the one before it (up: nearer the intensity) or after it (down).
bool moveOverlayUp(FrameOptions& frame, std::size_t i);
bool moveOverlayDown(FrameOptions& frame, std::size_t i);
bool setOverlayVisible(FrameOptions& frame, std::size_t i, bool visible);
bool setOverlayOperator(FrameOptions& frame, std::size_t i, core::OverlayOperator op);

}  // namespace cornrow::app::viewer
