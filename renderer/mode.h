#pragma once
// The rendering modes, the one list that `render`, `bench`, the viewer and the tests name them
// from. GL-free.

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace cornrow::renderer {

enum class Mode {
    Axis2D,     // axis-aligned planes through three stacks of 2D textures (slicer/)
    Axis3D,     // axis-aligned planes through the 3D texture
    View,       // view-aligned planes through the 3D texture
    Ray,        // the GLSL ray caster (raycaster/)
    Reference,  // the CPU reference in double precision (reference/)
    Slice,      // one windowed plane through the volume, no compositing
};

inline constexpr std::array kAllModes{Mode::Axis2D, Mode::Axis3D, Mode::View, Mode::Ray, Mode::Reference, Mode::Slice};

std::string_view toString(Mode mode);
std::optional<Mode> modeNamed(std::string_view name);

// The three texture slicers.
constexpr bool isSlicer(Mode mode) { return mode == Mode::Axis2D || mode == Mode::Axis3D || mode == Mode::View; }
// The modes that composite a volume (all but the single slice).
constexpr bool composites(Mode mode) { return mode != Mode::Slice; }
// The modes drawn with GL (all but the CPU reference).
constexpr bool onGpu(Mode mode) { return mode != Mode::Reference; }

}  // namespace cornrow::renderer
