#pragma once
// The bench's references, rendered once per scene and view and kept under DIR/cache by a hash of
// everything the picture depends on, with their own error (reference::renderReferenceWithError)
// in a JSON file beside each.

#include "core/scene/camera.h"
#include "core/image/image.h"
#include "core/scene/scene.h"
#include "reference/reference_renderer.h"

#include <filesystem>
#include <string>

namespace cornrow::app::bench {

struct CachedReference {
    core::Image image;
    reference::ReferenceError error;
    bool fromCache = false;
};

// `key` names the picture (any text; hashed); the reference is rendered when the cache lacks it.
CachedReference cachedReference(const std::filesystem::path& cacheDir, const std::string& key, const core::Scene& scene,
                                const core::Camera& camera, glm::ivec2 size, const reference::ReferenceSettings& settings);

// FNV-1a, 64 bits, as hex: stable across runs and builds (std::hash is not).
std::string hexHash(const std::string& key);

}  // namespace cornrow::app::bench
