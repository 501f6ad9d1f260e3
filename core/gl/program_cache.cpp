#include "core/gl/program_cache.h"

namespace cornrow::core::gl {

std::string ProgramDescription::key() const
{
    std::string key = vertexStage + "|" + fragmentStage + "|";
    for (const auto& chunk : chunks)
        key += chunk + ",";
    return key + "|" + features.key();
}

const Program& ProgramCache::get(const ProgramDescription& d)
{
    const std::string key = d.key();
    auto it = programs_.find(key);
    if (it == programs_.end()) {
        const auto vertex = composeShader(d.vertexStage, d.chunks, d.features);
        const auto fragment = composeShader(d.fragmentStage, d.chunks, d.features);
        it = programs_.emplace(key, std::make_unique<Program>(vertex, fragment, d.fragmentStage + " [" + d.features.key() + "]")).first;
    }
    return *it->second;
}

}  // namespace cornrow::core::gl
