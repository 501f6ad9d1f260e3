#pragma once
// SliceView: one planar slice through the volume texture, perpendicular to an axis, windowed to
// grey and fitted into the image with the box's physical aspect (`cornrow render --mode slice`).
// Supports: any axis and position, any window (width 0 is a step). Leaves out: the transfer
// function, lighting and compositing, which belong to the volume renderers of this folder.

#include "core/gl/framebuffer.h"
#include "core/gl/objects.h"
#include "core/gl/program_cache.h"
#include "core/gl/volume_texture.h"
#include "core/intensity_window.h"

namespace cornrow::slicer {

struct SliceViewSettings {
    int axis = 2;           // 0 x, 1 y, 2 z: the axis the slice is perpendicular to
    double position = 0.5;  // along that axis, normalised box coordinate in [0,1]
    core::IntensityWindow window;  // data units
};

// Image uv -> slice-plane uv: (scale.xy, offset.xy), letterboxing the slice's physical aspect.
glm::vec4 fitSliceIntoImage(glm::dvec2 slicePhysicalSize, glm::ivec2 imageSize);

class SliceView {
public:
    explicit SliceView(core::gl::ProgramCache& programs) : programs_(programs) {}

    // Draws into `target` (cleared first). `extent` is the volume's physical size.
    void draw(const core::gl::VolumeTexture& volume, glm::dvec3 extent,
              const SliceViewSettings& settings, const core::gl::Framebuffer& target);

private:
    core::gl::ProgramCache& programs_;
    core::gl::VertexArrayName emptyVertexArray_ = core::gl::makeVertexArray();
};

}  // namespace cornrow::slicer
