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
        Entry entry{d, shaders::compose(d.vertexStage, d.chunks, d.features, d.sources),
                    shaders::compose(d.fragmentStage, d.chunks, d.features, d.sources), nullptr};
        entry.program = std::make_unique<Program>(entry.vertex, entry.fragment, d.fragmentStage + " [" + d.features.key() + "]");
        it = programs_.emplace(key, std::move(entry)).first;
    }
    return *it->second.program;
}

}  // namespace cornrow::core::gl
