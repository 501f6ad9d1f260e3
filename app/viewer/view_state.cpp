// The viewer's state (app/viewer/view_state.h): the frames it draws and its JSON file.

#include "app/viewer/view_state.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text_file.h"
#include "levers/state_json.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace cornrow::app::viewer {

const std::vector<Mode>& viewerModes()
{
    static const std::vector<Mode> modes = levers::modesOf(Command::View);
    return modes;
}

Mode secondMode(const ViewState& state)
{
    if (state.frame.scene.compositing == core::Compositing::Iso)
        return Mode::Ray;  // isosurfaces are the ray caster's
    return state.viewer.second.value_or(state.frame.mode == Mode::Ray ? Mode::Axis2D : Mode::Ray);
}

std::string splitRefusal(const ViewState& state)
{
    if (secondMode(state) != state.frame.mode)
        return "";
    if (state.frame.scene.compositing == core::Compositing::Iso)
        return "isosurfaces: only the ray caster draws them, so there is no second mode to compare";
    return "the second mode is the first (" + std::string(renderer::toString(state.frame.mode)) +
           "): choose another to see a difference";
}

bool preintegrationApplies(const FrameOptions& frame)
{
    return frame.scene.classification == core::Classification::Preintegrated &&
           frame.scene.compositing == core::Compositing::Dvr && frame.scene.opacityCorrection;
}

FrameOptions renderedFrame(const ViewState& state, Mode mode, glm::ivec2 size)
{
    FrameOptions f = state.frame;
    f.mode = mode;
    f.size = size;
    // A function in data units brings its window; once the window is moved, its points stand
    // over the moved window instead.
    if (const auto& own = f.scene.transferFunction.dataWindow()) {
        if (f.scene.window && (f.scene.window->centre != own->centre || f.scene.window->width != own->width))
            f.scene.transferFunction = core::TransferFunction(f.scene.transferFunction.points(), f.scene.transferFunction.name() + " (moved)");
        else
            f.scene.window.reset();
    }
    if (!preintegrationApplies(f))
        f.scene.classification = core::Classification::Post;
    if (f.scene.compositing == core::Compositing::Iso && !f.scene.iso && f.scene.window)
        f.scene.iso = f.scene.window->centre;
    f.scene.showGradients = f.scene.showGradients && renderer::isSlicer(mode);
    if (renderer::isSlicer(mode) && f.scene.gradientSource == renderer::GradientSource::OnTheFly)
        f.scene.gradientSource = renderer::GradientSource::Rgb16F;
    return f;
}

void resetCamera(ViewState& state, const ViewState& initial)
{
    state.frame.camera = initial.frame.camera;  // the view, the angles, the zoom and the pan
}

std::string viewStateJson(const ViewState& state) { return levers::leversJson(state, Command::View).dump(2) + "\n"; }

ViewState parseViewState(const std::string& text, const std::string& source, const ViewState& base)
{
    return levers::readLeversJson(text, source, Command::View, base);
}

void writeViewState(const std::filesystem::path& path, const ViewState& state)
{
    const std::string text = viewStateJson(state);
    core::writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << text;
        if (!out.flush())
            throw core::InputError(path.string() + ": cannot write the view state");
    });
}

ViewState readViewState(const std::filesystem::path& path, const ViewState& base)
{
    return parseViewState(core::readTextFile(path, "view state file"), path.string(), base);
}

}  // namespace cornrow::app::viewer
