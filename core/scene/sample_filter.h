#pragma once
// How the GPU renderers read the scalar field between voxels (`--filter`): the texture unit's
// trilinear filter, or the trilinear field computed exactly. A texture unit weighs its texels with
// fixed-point weights (8 bits of sub-texel position on llvmpipe and on common GPUs; llvmpipe also
// rounds an 8-bit texture's result to 8 bits), so a filtered value is off by up to about 1/256 of
// the texture's range. A steep classification magnifies that: a narrow band or a step turns it
// into speckle that no finer step removes. The exact filter interpolates eight texels with float
// weights in the shader (shaders/common_box.glsl) and, pre-integrated, follows the field along
// each segment (shaders/common_preintegrate.glsl) as the reference does. `auto` takes it where
// the classification would change by more than kFilterErrorBudget within one filter quantum.

#include "core/scene/classifier.h"
#include "core/volume/texture_data.h"

#include <string>

namespace cornrow::core {

struct Scene;

enum class Filter { Auto, Hardware, Exact };

// The filter's resolution in texture units: 8-bit weights times a neighbour difference up to the
// whole range, or an 8-bit texture's rounded result.
inline constexpr double kFilterQuantum = 1.0 / 256.0;
// The largest change of a sample's classification (opacity, premultiplied colour) one filter
// quantum may cause before `auto` takes the exact filter. Between the smooth and the stiff presets
// over a default window: mid-band changes by 0.024 to 0.03 (56 dB at step 1/4 on the MRI with the
// hardware filter), narrow-band and surface-band by 0.12 or more (narrow-band along z, hardware
// filter: 31 dB at step 1/2), step by 1.
inline constexpr double kFilterErrorBudget = 0.05;

// The largest change of the classification per texture unit of the scalar: the steepest part of
// the transfer function (its opacity and premultiplied colour; a 2D function's boxes along t) over
// the window's width in texture units. Infinite for a zero-width window or a jump.
double classificationSlope(const Classifier& classifier, const TextureMapping& mapping);

// The texture values between which a sample's classification changes at all (MIP: the window),
// widened by the filter's error: outside it the function is constant, so the texture unit's value
// classifies as the exact one would, and the exact filter reads only what lies within. Empty
// (x > y) where nothing changes.
glm::dvec2 steepRange(const Scene& scene, const TextureMapping& mapping);
// The texture unit's error bound in texture units: three axes' weights, each within 1/512 of its
// value, and an 8-bit result rounded to 1/510.
inline constexpr double kFilterError = 3.0 / 256.0;

struct FilterChoice {
    Filter requested = Filter::Auto;
    bool exact = false;
    double slope = 0.0;        // classificationSlope, per texture unit (MIP: the window's)
    double sensitivity = 0.0;  // slope times kFilterQuantum: what one quantum may change
    glm::dvec2 steepRange{1.0, 0.0};  // with exact: core::steepRange, the values it reads exactly
    std::string reason;        // one line: why this filter
};

// The filter a frame of this scene uses. DVR and MIP weigh the classification's (MIP: the
// window's) sensitivity against kFilterErrorBudget; an isosurface, whose filter error only moves
// the surface by a fraction of a voxel, takes the hardware filter unless told.
FilterChoice chooseFilter(const Scene& scene, const TextureMapping& mapping);

}  // namespace cornrow::core
