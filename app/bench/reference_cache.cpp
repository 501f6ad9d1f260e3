#include "app/bench/reference_cache.h"

#include "app/bench/bench_rows.h"
#include "core/image/image_io.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

namespace cornrow::app::bench {

namespace fs = std::filesystem;

std::string hexHash(const std::string& key)
{
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : key) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

CachedReference cachedReference(const fs::path& cacheDir, const std::string& key, const core::Scene& scene,
                                const core::Camera& camera, glm::ivec2 size, const reference::ReferenceSettings& settings)
{
    const fs::path image = cacheDir / (hexHash(key) + ".tif");
    fs::path error = image;
    error.replace_extension(".json");
    std::error_code ec;
    CachedReference r;
    if (fs::exists(image, ec) && fs::exists(error, ec)) {
        // A damaged entry (a truncated file, a hand edit) is rendered again, not trusted.
        try {
            r.image = core::readImage(image);
            const auto e = nlohmann::json::parse(std::ifstream(error));
            r.error = {e.at("step").get<double>(), e.at("compared_step").get<double>(), e.at("rmse").get<double>(),
                       e.at("max_abs").get<double>()};
            if (r.image.width() == size.x && r.image.height() == size.y) {
                r.fromCache = true;
                return r;
            }
        } catch (const std::exception&) {
        }
    }
    auto rendered = reference::renderReferenceWithError(scene, camera, size, settings);
    r.image = std::move(rendered.image);
    r.error = rendered.error;
    core::writeFloatTiff(image, r.image);
    writeText(error, nlohmann::json{{"step", r.error.step},
                                    {"compared_step", r.error.comparedStep},
                                    {"rmse", r.error.rmse},
                                    {"max_abs", r.error.maxAbs}}
                             .dump() + "\n");
    return r;
}

}  // namespace cornrow::app::bench
