// `cornrow compare A B [--json]`: image-quality measures of A against B (the reference), on PNG
// or float TIFF images of equal size.

#include "app/commands.h"

#include "core/error.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace cornrow::app {

int runCompare(const std::vector<std::string>& args)
{
    std::vector<std::string> paths;
    bool json = false;
    for (const auto& arg : args) {
        if (arg == "--help" || arg == "-h") {
            std::cout << "usage: cornrow compare A B [--json]\n\nA against B (the reference), two PNG or float TIFF images of "
                         "one size: RMSE, PSNR (dB, peak 1), largest absolute error and SSIM over RGB, and the cornrow measure "
                         "(the high-pass part of the error, where slice artifacts live). --json prints one object with the "
                         "keys rmse, psnr, max_abs, ssim, cornrow.\n";
            return 0;
        }
        if (arg == "--json")
            json = true;
        else if (arg.starts_with("--"))
            throw core::InputError(arg + ": unknown flag for compare (cornrow compare A B [--json])");
        else
            paths.push_back(arg);
    }
    if (paths.size() != 2)
        throw core::InputError("compare takes two images: cornrow compare A B [--json]");
    const core::Image a = core::readImage(paths[0]);
    const core::Image b = core::readImage(paths[1]);
    if (a.width() != b.width() || a.height() != b.height())
        throw core::InputError(paths[0] + " is " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                               ", " + paths[1] + " is " + std::to_string(b.width()) + "x" +
                               std::to_string(b.height()) + ": sizes must match");
    const core::ImageComparison c = core::compareImages(a, b);
    const double cornrow = core::cornrowMeasure(a, b);
    if (json) {
        nlohmann::json j{{"rmse", c.rmse},
                         {"psnr", std::isinf(c.psnr) ? nlohmann::json(nullptr) : nlohmann::json(c.psnr)},
                         {"max_abs", c.maxAbs},
                         {"ssim", c.ssim},
                         {"cornrow", cornrow}};
        std::cout << j.dump() << "\n";
    } else {
        char line[256];
        std::snprintf(line, sizeof line, "RMSE %.6g  PSNR %s dB  max abs %.6g  SSIM %.6f  cornrow %.6g\n", c.rmse,
                      std::isinf(c.psnr) ? "inf" : std::to_string(c.psnr).c_str(), c.maxAbs, c.ssim, cornrow);
        std::cout << line;
    }
    return 0;
}

}  // namespace cornrow::app
