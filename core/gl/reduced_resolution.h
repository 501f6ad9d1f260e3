#pragma once
// Rendering at a fraction of the target's resolution, stretched back over the target with
// bilinear filtering: where the image oversamples the volume (as at four pixels per voxel face) the renderers draw at the volume's projected resolution (voxelMatchedScale) and
// the upsampling adds the few pixels' error that interpolating a smooth image makes. Premultiplied
// colour and alpha interpolate correctly. Scale 1 draws straight into the target.

#include "core/gl/framebuffer.h"
#include "core/gl/objects.h"
#include "core/gl/program_cache.h"
#include "core/gl/stage_clock.h"

#include <functional>
#include <memory>

namespace cornrow::core::gl {

// The reduced size for `size` at `scale` in (0, 1]: each axis rounded, at least one pixel.
glm::ivec2 reducedSize(glm::ivec2 size, double scale);

class ReducedResolution {
public:
    explicit ReducedResolution(ProgramCache& programs) : programs_(programs) {}

    // Calls draw with the framebuffer to render into (the target itself at scale 1, else one of
    // the target's format at reducedSize), then upsamples into the target (booked to `clock`).
    void render(const Framebuffer& target, double scale, const std::function<void(const Framebuffer&)>& draw,
                StageClock* clock = nullptr);

private:
    ProgramCache& programs_;
    std::unique_ptr<Framebuffer> reduced_;  // kept between frames of one size and format
    VertexArrayName emptyArray_ = makeVertexArray();
};

}  // namespace cornrow::core::gl
