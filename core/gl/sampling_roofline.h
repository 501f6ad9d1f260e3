#pragma once
// Times a trivial shader that does nothing but `fetches` trilinear 3D-texture samples per pixel
// (shaders/bench_roofline.frag), the ceiling against which the bench states each mode's samples
// per second.

#include "core/gl/frame_timer.h"
#include "core/gl/program_cache.h"
#include "core/gl/volume_texture.h"

namespace cornrow::core::gl {

struct Roofline {
    int fetchesPerPixel = 0;
    FrameTimes times;
    double samplesPerSecond = 0.0;  // width * height * fetches / median frame time
};

Roofline measureSamplingRoofline(ProgramCache& programs, const VolumeTexture& texture, glm::ivec2 size, int fetches,
                                 int frames, bool gpuTimer);

}  // namespace cornrow::core::gl
