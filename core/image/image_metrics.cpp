#include "core/image/image_metrics.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace cornrow::core {

namespace {

void checkSizes(const Image& a, const Image& b)
{
    if (a.width() != b.width() || a.height() != b.height())
        throw InputError("images differ in size: " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                         " and " + std::to_string(b.width()) + "x" + std::to_string(b.height()));
}

bool counts(const std::vector<bool>& mask, std::size_t i) { return mask.empty() || mask[i]; }

std::vector<double> luminance(const Image& image)
{
    std::vector<double> l(image.pixels().size());
    for (std::size_t i = 0; i < l.size(); ++i) {
        const glm::vec4& p = image.pixels()[i];
        l[i] = 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;  // Rec. 709
    }
    return l;
}

// Separable Gaussian blur, edges clamped.
std::vector<double> blur(const std::vector<double>& in, int width, int height, double sigma)
{
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
    double total = 0.0;
    for (int i = -radius; i <= radius; ++i)
        total += kernel[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (auto& k : kernel)
        k /= total;
    std::vector<double> tmp(in.size()), out(in.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double s = 0.0;
            for (int i = -radius; i <= radius; ++i)
                s += kernel[static_cast<std::size_t>(i + radius)] *
                     in[static_cast<std::size_t>(y) * width + std::clamp(x + i, 0, width - 1)];
            tmp[static_cast<std::size_t>(y) * width + x] = s;
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double s = 0.0;
            for (int i = -radius; i <= radius; ++i)
                s += kernel[static_cast<std::size_t>(i + radius)] *
                     tmp[static_cast<std::size_t>(std::clamp(y + i, 0, height - 1)) * width + x];
            out[static_cast<std::size_t>(y) * width + x] = s;
        }
    return out;
}

}  // namespace

double rmse(const Image& a, const Image& b, const std::vector<bool>& mask) { return rmse(a, b, Channels::Rgb, mask); }

double rmse(const Image& a, const Image& b, Channels channels, const std::vector<bool>& mask)
{
    checkSizes(a, b);
    const int first = channels == Channels::Alpha ? 3 : 0;
    const int last = channels == Channels::Rgb ? 3 : channels == Channels::Rgba || channels == Channels::Alpha ? 4 : 1;
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        if (!counts(mask, i))
            continue;
        for (int c = first; c < last; ++c) {
            const double d = static_cast<double>(a.pixels()[i][c]) - b.pixels()[i][c];
            sum += d * d;
        }
        n += static_cast<std::size_t>(last - first);
    }
    return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

double psnr(double rmse)
{
    return rmse > 0.0 ? -20.0 * std::log10(rmse) : std::numeric_limits<double>::infinity();
}

double ssim(const Image& a, const Image& b, const std::vector<bool>& mask)
{
    checkSizes(a, b);
    const int w = a.width(), h = a.height();
    const auto x = luminance(a), y = luminance(b);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const double sigma = 1.5;
    const auto mx = blur(x, w, h, sigma), my = blur(y, w, h, sigma);
    const auto mxx = blur(xx, w, h, sigma), myy = blur(yy, w, h, sigma), mxy = blur(xy, w, h, sigma);
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!counts(mask, i))
            continue;
        const double vx = mxx[i] - mx[i] * mx[i], vy = myy[i] - my[i] * my[i], cxy = mxy[i] - mx[i] * my[i];
        sum += ((2 * mx[i] * my[i] + c1) * (2 * cxy + c2)) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
        ++n;
    }
    return n ? sum / static_cast<double>(n) : 1.0;
}

double cornrowMeasure(const Image& a, const Image& b)
{
    checkSizes(a, b);
    const auto la = luminance(a), lb = luminance(b);
    std::vector<double> error(la.size());
    for (std::size_t i = 0; i < error.size(); ++i)
        error[i] = la[i] - lb[i];
    const auto smooth = blur(error, a.width(), a.height(), 2.0);
    double sum = 0.0;
    for (std::size_t i = 0; i < error.size(); ++i)
        sum += (error[i] - smooth[i]) * (error[i] - smooth[i]);
    return error.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(error.size()));
}

ImageComparison compareImages(const Image& a, const Image& b, const std::vector<bool>& mask)
{
    ImageComparison c;
    c.rmse = rmse(a, b, mask);
    c.psnr = psnr(c.rmse);
    for (std::size_t i = 0; i < a.pixels().size(); ++i)
        if (counts(mask, i))
            for (int ch = 0; ch < 3; ++ch)
                c.maxAbs = std::max(c.maxAbs, std::abs(static_cast<double>(a.pixels()[i][ch]) - b.pixels()[i][ch]));
    c.ssim = ssim(a, b, mask);
    return c;
}

}  // namespace cornrow::core
