#include "app/layer_inputs.h"

#include "core/error.h"
#include "datasets/label_table_loader.h"
#include "datasets/label_volume.h"
#include "datasets/volume_spec.h"

namespace cornrow::app {

namespace {

bool turnedOff(const levers::FrameOptions& frame) { return frame.labelmap && *frame.labelmap == "none"; }

}  // namespace

std::optional<core::LabelData> loadLabels(const levers::FrameOptions& frame, const core::Volume& volume)
{
    if (frame.labelmap && !turnedOff(frame))
        return datasets::loadLabelVolume(*frame.labelmap, frame.labelTable);
    if (!turnedOff(frame) && volume.holdsLabels())
        return datasets::labelsOfVolume(volume, frame.labelTable);
    if (frame.labelTable)
        throw core::InputError("--lut " + *frame.labelTable + ": a colour table needs a label volume (--labelmap FILE)");
    return std::nullopt;
}

std::vector<std::filesystem::path> labelInputFiles(const levers::FrameOptions& frame, const std::optional<core::LabelData>& labels)
{
    std::vector<std::filesystem::path> files;
    if (!labels)
        return files;
    files = labels->map.sourceFiles();
    if (frame.labelTable)
        files.emplace_back(*frame.labelTable);
    // A table found beside the volume is an input too (an aal.json an output could replace).
    if (!files.empty())
        for (const auto& table : datasets::tablesBeside(files.front()))
            files.push_back(table);
    return files;
}

std::vector<core::Volume> loadOverlays(const levers::FrameOptions& frame)
{
    std::vector<core::Volume> overlays;
    for (const std::string& spec : frame.overlays) {
        core::Volume v = [&] {
            try {
                return datasets::loadVolume(spec, std::nullopt);
            } catch (const core::InputError& e) {
                const std::string why = e.what();
                throw core::InputError(why.starts_with(spec) ? "--overlay " + why : "--overlay " + spec + ": " + why);
            }
        }();
        if (v.holdsLabels())
            throw core::InputError("--overlay " + spec + ": holds labels (NIfTI intent label), ids that are never "
                                   "interpolated: give it as --labelmap");
        if (v.frames().count > 1)
            throw core::InputError("--overlay " + spec + ": holds " + std::to_string(v.frames().count) +
                                   " volumes (a 4D file); an overlay is one volume");
        overlays.push_back(std::move(v));
    }
    return overlays;
}

std::vector<std::filesystem::path> overlayInputFiles(const std::vector<core::Volume>& overlays)
{
    std::vector<std::filesystem::path> files;
    for (const core::Volume& v : overlays)
        for (const auto& f : v.sourceFiles())
            files.push_back(f);
    return files;
}

std::vector<const core::Volume*> pointersTo(const std::vector<core::Volume>& overlays)
{
    std::vector<const core::Volume*> p;
    for (const core::Volume& v : overlays)
        p.push_back(&v);
    return p;
}

}  // namespace cornrow::app
