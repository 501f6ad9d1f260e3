#pragma once
// Image-quality measures on float RGBA images (linear, premultiplied, so the colour is the
// picture over black): RMSE, PSNR, largest absolute error and SSIM over the RGB channels, each
// optionally inside a mask; and the cornrow measure, which isolates slice artifacts.
//
// The cornrow measure is the RMS of the high-pass part of the luminance error: the error image
// minus its Gaussian blur (sigma 2 px). Slice artifacts, cornrows at oblique views and the
// wood-grain rings of coarse sampling, are stripes a few pixels apart; the other errors of a mode
// (opacity or classification bias, blur from reconstruction) vary smoothly across the image and
// the blur removes them. Noise (jitter) is high-frequency too and counts: that is the trade jitter
// makes, visible in the measure.

#include "core/image/image.h"

#include <limits>
#include <vector>

namespace cornrow::core {

struct ImageComparison {
    double rmse = 0.0;
    double psnr = std::numeric_limits<double>::infinity();  // dB, peak 1; infinite when equal
    double maxAbs = 0.0;
    double ssim = 1.0;
};

// Throws InputError if the sizes differ. `mask` (one entry per pixel, row 0 first) selects the
// pixels that count; empty means all.
ImageComparison compareImages(const Image& a, const Image& reference, const std::vector<bool>& mask = {});

// The channels a measure counts: the picture over black (RGB, the default of every measure),
// with the coverage too (RGBA, for images that must match exactly), or one channel.
enum class Channels { Rgb, Rgba, Red, Alpha };

double rmse(const Image& a, const Image& reference, const std::vector<bool>& mask = {});
double rmse(const Image& a, const Image& reference, Channels channels, const std::vector<bool>& mask = {});
double psnr(double rmse);
// Mean SSIM of the luminance (Wang et al. 2004: 11x11 Gaussian window, sigma 1.5, K1 0.01,
// K2 0.03, dynamic range 1).
double ssim(const Image& a, const Image& reference, const std::vector<bool>& mask = {});
double cornrowMeasure(const Image& a, const Image& reference);

}  // namespace cornrow::core
