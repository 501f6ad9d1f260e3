// The viewer's layer list (app/viewer/layer_list.h).

#include "app/viewer/layer_list.h"

#include <cstddef>
#include <utility>

namespace cornrow::app::viewer {

namespace {

// Both lists hold overlay i (a frame made by the levers always does; one made in code may not).
bool holds(const FrameOptions& frame, std::size_t i)
{
    return i < frame.overlays.size() && i < frame.scene.overlays.size();
}

void swapOverlays(FrameOptions& frame, std::size_t a, std::size_t b)
{
    std::swap(frame.overlays[a], frame.overlays[b]);
    std::swap(frame.scene.overlays[a], frame.scene.overlays[b]);
}

}  // namespace

bool addOverlay(FrameOptions& frame, const std::string& file)
{
    if (file.empty() || frame.overlays.size() >= static_cast<std::size_t>(core::kMaxOverlays))
        return false;
    // A list out of step is put in step first: the new one's settings must be its own.
    frame.scene.overlays.resize(frame.overlays.size());
    frame.overlays.push_back(file);
    frame.scene.overlays.emplace_back();
    return true;
}

bool removeOverlay(FrameOptions& frame, std::size_t i)
{
    if (!holds(frame, i))
        return false;
    frame.overlays.erase(frame.overlays.begin() + static_cast<std::ptrdiff_t>(i));
    frame.scene.overlays.erase(frame.scene.overlays.begin() + static_cast<std::ptrdiff_t>(i));
    return true;
}

bool moveOverlayUp(FrameOptions& frame, std::size_t i)
{
    if (i == 0 || !holds(frame, i))
        return false;
    swapOverlays(frame, i - 1, i);
    return true;
}

bool moveOverlayDown(FrameOptions& frame, std::size_t i)
{
    if (!holds(frame, i + 1))
        return false;
    swapOverlays(frame, i, i + 1);
    return true;
}

bool setOverlayVisible(FrameOptions& frame, std::size_t i, bool visible)
{
    if (!holds(frame, i) || frame.scene.overlays[i].visible == visible)
        return false;
    frame.scene.overlays[i].visible = visible;
    return true;
}

bool setOverlayOperator(FrameOptions& frame, std::size_t i, core::OverlayOperator op)
{
    if (!holds(frame, i) || frame.scene.overlays[i].op == op)
        return false;
    frame.scene.overlays[i].op = op;
    return true;
}

}  // namespace cornrow::app::viewer
