#include "renderer/mode.h"

namespace cornrow::renderer {

std::string_view toString(Mode mode)
{
    switch (mode) {
    case Mode::Axis2D: return "axis2d";
    case Mode::Axis3D: return "axis3d";
    case Mode::ViewAligned: return "view";
    case Mode::Ray: return "ray";
    case Mode::Reference: return "reference";
    case Mode::Slice: return "slice";
    }
    return "?";
}

std::optional<Mode> modeNamed(std::string_view name)
{
    for (Mode m : kAllModes)
        if (toString(m) == name)
            return m;
    return std::nullopt;
}

}  // namespace cornrow::renderer
