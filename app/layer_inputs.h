#pragma once
// The frame's layers' data, as every front end loads it. The label layer: --labelmap (with
// --lut), else the volume itself where it says it holds labels (NIfTI intent label), else none
// ("--labelmap none" turns the volume's own off). The overlays: each --overlay's volume.

#include "core/scene/label_layer.h"
#include "levers/options.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace cornrow::app {

// Throws InputError for --lut without a label layer, and as datasets::loadLabelVolume does.
std::optional<core::LabelData> loadLabels(const levers::FrameOptions& frame, const core::Volume& volume);

// The files a label layer was read from (its volume's and its table's), which no output may replace.
std::vector<std::filesystem::path> labelInputFiles(const levers::FrameOptions& frame, const std::optional<core::LabelData>& labels);

// Each --overlay's volume, in order. Throws InputError naming the flag and file for a volume that
// loads as --volume would refuse it, holds labels (whole-number ids, which are never interpolated:
// --labelmap takes them) or holds several volumes (a 4D file).
std::vector<core::Volume> loadOverlays(const levers::FrameOptions& frame);

// The files the overlays were read from, which no output may replace.
std::vector<std::filesystem::path> overlayInputFiles(const std::vector<core::Volume>& overlays);

// Pointers to each, for renderer::SceneCache.
std::vector<const core::Volume*> pointersTo(const std::vector<core::Volume>& overlays);

}  // namespace cornrow::app
