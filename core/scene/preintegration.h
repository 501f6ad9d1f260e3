#pragma once
// Emission-absorption over a segment whose scalar runs linearly from a front to a back value, for
// the piecewise-linear transfer function of docs/cli.md, integrated exactly across its breakpoints
// (and across the window's clamp and a zero-width window's step), GL-free. One definition for the
// reference renderer (which integrates every 1/16-voxel sub-interval this way) and for the
// pre-integration table of the GPU modes (Engel, Kraus, Ertl 2001, "High-quality pre-integrated
// volume rendering using hardware-accelerated pixel shading").
//
// The model: a transfer-function opacity a is the opacity of one sample at the reference
// distance ds0, so the extinction per ds0 is tau = -ln(1 - a) and a stretch of length d (in ds0)
// at constant a has opacity 1 - (1 - a)^d: opacity correction is the constant case. Colour is
// emitted as c tau (premultiplied), so over a segment of length L
//     C = integral_0^L c(x) tau(x) T(x) dx,   T(x) = exp(-integral_0^x tau),   alpha = 1 - T(L).
// Within one piece of the transfer function a and c are linear in x. The optical depth of such a
// piece has a closed form; the colour follows by parts, C = c0 alpha + c' integral_0^L (T(x) - T(L)) dx,
// whose integrand is smooth and bounded, by 8-point Gauss-Legendre quadrature on parts graded
// towards the pole of -ln(1 - a) and of optical depth at most 1 (error below 1e-7 against brute force). An opacity of 1 over a stretch makes the segment
// opaque there; an opacity of 1 at one point only has finite optical depth (-ln is integrable).

#include "core/scene/intensity_window.h"
#include "core/scene/lighting.h"
#include "core/scene/transfer_function.h"

#include <glm/glm.hpp>

#include <vector>

namespace cornrow::core {

// Blinn-Phong at a point: the straight colour c becomes c * diffuse + specular (diffuse includes
// the ambient term). Unlit: (1, 0).
// Shading along a segment: given at its front and back and taken as linear between them, so a
// thin surface anywhere inside is lit as at its own position, to second order.
struct SegmentShading {
    Shade front, back;

    static SegmentShading constant(const Shade& shade) { return {shade, shade}; }
    // The shading over the part [u0, u1] (fractions of the segment).
    SegmentShading part(double u0, double u1) const;
    glm::dvec4 lit(const glm::dvec4& rgba, double u) const;  // straight colour at fraction u
};

class SegmentIntegrator {
public:
    explicit SegmentIntegrator(const TransferFunction& tf);

    // Premultiplied colour and opacity of a segment of `length` (in ds0) over which the window
    // coordinate t runs linearly from t0 to t1 (outside [0,1] the function is constant).
    glm::dvec4 integrate(double t0, double t1, double length, const SegmentShading& shading = {}) const;

    // The same for data values v0 -> v1 through `window`: the window's clamp makes t piecewise
    // linear along the segment, and a zero width a step at the centre; both are integrated exactly.
    glm::dvec4 integrateValues(const IntensityWindow& window, double v0, double v1, double length,
                               const SegmentShading& shading = {}) const;

private:
    // One stretch of the function between consecutive points, or a constant end (t0 or t1
    // infinite), with its straight colour and opacity at both ends.
    struct Piece {
        double t0, t1;
        glm::dvec4 rgba0, rgba1;
    };
    std::vector<Piece> pieces_;
};

// A segment of `length` in ds0 whose straight colour and opacity go linearly from rgba0 to rgba1
// (one piece): premultiplied colour and opacity, exact up to the quadrature of the colour.
glm::dvec4 integratePiece(const glm::dvec4& rgba0, const glm::dvec4& rgba1, double length);

// The largest extinction (per ds0) the table stores: an opaque stretch. Any segment longer than
// 1/200 of ds0 through it has opacity 1 in float precision.
inline constexpr double kMaxExtinction = 1.0e4;

// The 2D pre-integration table of the GPU modes: `size` x `size` entries, front t = i / (size - 1)
// along x (fastest), back t = j / (size - 1) along y, sampled at (t (size - 1) + 0.5) / size.
// Each entry holds the straight colour (rgb) and the mean extinction per ds0 (a) of a segment of
// `length` ds0 from the front to the back t, so that a segment of any length d reads
//     alpha = 1 - exp(-a d),   colour = rgb * alpha.
// The opacity is exact for every d (the optical depth of a linear segment is proportional to its
// length); the colour is exact at d = length and off by the change of self-attenuation
// elsewhere. Entries whose ends are closer than one texel integrate the texel's width around their
// midpoint instead, so a feature narrower than a texel keeps its integral instead of vanishing
// between two entries.
std::vector<glm::vec4> preintegrationTable(const TransferFunction& tf, int size, double length);

// The same pair for the constant function outside the window (t = 0 below it, t = 1 above): the
// straight colour and the extinction per ds0 at `t`.
glm::vec4 constantSegment(const TransferFunction& tf, double t);

// The table's resolution in the GPU modes, and how far (in t) a table of `size` entries reaches
// beyond a feature through its interpolation and texel-wide diagonal: what empty-space skipping
// must widen a brick's range by.
inline constexpr int kPreintegrationTableSize = 256;
// With the exact filter (core/scene/sample_filter.h): 8 MiB in RGBA16F. Measured on the MRI with
// the narrow band along z, ray caster at steps 1, 1/2 and 1/4: 63.9, 62.9 and 62.6 dB at 256
// entries, 79.5, 79.8 and 80.1 at 1024.
inline constexpr int kFinePreintegrationTableSize = 1024;
inline double preintegrationMargin(int size = kPreintegrationTableSize) { return 2.0 / (size - 1); }

}  // namespace cornrow::core
