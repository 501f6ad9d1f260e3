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
    ViewAligned,  // view-aligned planes through the 3D texture (`--mode view`)
    Ray,        // the GLSL ray caster (raycaster/)
    Reference,  // the CPU reference in double precision (reference/)
    Slice,      // one windowed plane through the volume, no compositing
};

inline constexpr std::array kAllModes{Mode::Axis2D, Mode::Axis3D, Mode::ViewAligned, Mode::Ray, Mode::Reference, Mode::Slice};

std::string_view toString(Mode mode);
std::optional<Mode> modeNamed(std::string_view name);

// The three texture slicers.
constexpr bool isSlicer(Mode mode) { return mode == Mode::Axis2D || mode == Mode::Axis3D || mode == Mode::ViewAligned; }
// The modes that composite a volume (all but the single slice).
constexpr bool composites(Mode mode) { return mode != Mode::Slice; }
// The modes drawn with GL (all but the CPU reference).
constexpr bool onGpu(Mode mode) { return mode != Mode::Reference; }
// The GPU modes that composite a volume: the slicers and the ray caster, the modes the viewer
// shows and bench measures.
constexpr bool compositesOnGpu(Mode mode) { return composites(mode) && onGpu(mode); }

// The modes of kAllModes for which `Keep` holds, in its order: every subset of the list is made
// from it, never written again.
template <bool (*Keep)(Mode)> constexpr auto modesWhere()
{
    constexpr std::size_t count = [] {
        std::size_t n = 0;
        for (Mode m : kAllModes)
            n += Keep(m) ? 1 : 0;
        return n;
    }();
    std::array<Mode, count> modes{};
    std::size_t i = 0;
    for (Mode m : kAllModes)
        if (Keep(m))
            modes[i++] = m;
    return modes;
}

inline constexpr auto kGpuVolumeModes = modesWhere<compositesOnGpu>();
inline constexpr auto kCompositingModes = modesWhere<composites>();
inline constexpr auto kSlicerModes = modesWhere<isSlicer>();

}  // namespace cornrow::renderer
