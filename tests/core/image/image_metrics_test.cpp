#include "core/image/image_metrics.h"

#include "core/error.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace cornrow::core;

namespace {

Image pattern(int w, int h, float amplitude, int period, bool vertical)
{
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int k = vertical ? x : y;
            image.at(x, y) = glm::vec4(glm::vec3(0.5f + amplitude * ((k / period) % 2 ? 1.0f : -1.0f)), 1.0f);
        }
    return image;
}

}  // namespace

TEST_CASE("RMSE, PSNR and max abs of known differences", "[core]")
{
    const Image a(8, 8, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    Image b = a;
    for (auto& p : b.pixels())
        p += glm::vec4(0.1f, 0.1f, 0.1f, 0.0f);
    const auto c = compareImages(b, a);
    CHECK(c.rmse == Approx(0.1).epsilon(1e-5));
    CHECK(c.psnr == Approx(20.0).epsilon(1e-4));
    CHECK(c.maxAbs == Approx(0.1).epsilon(1e-5));
    const auto same = compareImages(a, a);
    CHECK(same.rmse == 0.0);
    CHECK(std::isinf(same.psnr));
    CHECK(same.ssim == Approx(1.0));
    // A mask restricts the pixels that count.
    Image one = a;
    one.at(0, 0) = glm::vec4(1.0f);
    std::vector<bool> mask(64, true);
    mask[0] = false;
    CHECK(rmse(one, a, mask) == 0.0);
    CHECK(rmse(one, a) > 0.0);
    CHECK_THROWS_AS(compareImages(Image(4, 4), Image(4, 5)), InputError);
}

TEST_CASE("SSIM falls with structure lost, not with a constant offset alone", "[core]")
{
    const Image stripes = pattern(32, 32, 0.3f, 2, true);
    const Image flat(32, 32, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    Image shifted = stripes;
    for (auto& p : shifted.pixels())
        p += glm::vec4(0.02f, 0.02f, 0.02f, 0.0f);
    CHECK(ssim(flat, stripes) < 0.2);
    CHECK(ssim(shifted, stripes) > 0.95);
}

TEST_CASE("the cornrow measure sees stripes and ignores smooth error", "[core]")
{
    const Image reference(64, 64, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    // Stripes 2 px wide (slice edges): high-frequency error.
    const Image striped = pattern(64, 64, 0.05f, 2, false);
    // A smooth ramp of comparable RMS error (opacity bias, blur): low-frequency.
    Image ramp = reference;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            ramp.at(x, y) += glm::vec4(glm::vec3(0.1f * (x / 63.0f - 0.5f) * 1.7f), 0.0f);
    CHECK(rmse(striped, reference) == Approx(0.05).epsilon(1e-4));
    CHECK(rmse(ramp, reference) > 0.04);
    CHECK(cornrowMeasure(striped, reference) > 0.04);
    CHECK(cornrowMeasure(ramp, reference) < 0.005);
}
