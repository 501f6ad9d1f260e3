#pragma once
// The ceilings against which the bench states each mode's samples per second: a trivial shader
// that does nothing but `fetches` trilinear 3D-texture samples per pixel in a loop
// (app/bench/shaders/bench_roofline.frag), for the ray caster; and `fetches` full-screen slices in one draw
// call, one trilinear fetch a fragment blended into the target's format as the slicers blend
// (bench_roofline_slices.*), for the slicers, whose samples also pay rasterisation and blending.

#include "core/gl/frame_timer.h"
#include "core/gl/program_cache.h"
#include "core/gl/volume_texture.h"

namespace cornrow::app::bench {

using core::gl::FrameTimes;
using core::gl::ProgramCache;
using core::gl::VolumeTexture;

struct Roofline {
    int fetchesPerPixel = 0;
    FrameTimes times;
    double samplesPerSecond = 0.0;  // width * height * fetches / median frame time
};

Roofline measureSamplingRoofline(ProgramCache& programs, const VolumeTexture& texture, glm::ivec2 size, int fetches,
                                 int frames, bool gpuTimer);
Roofline measureSlicingRoofline(ProgramCache& programs, const VolumeTexture& texture, glm::ivec2 size, int slices,
                                int frames, bool gpuTimer);

}  // namespace cornrow::app::bench
