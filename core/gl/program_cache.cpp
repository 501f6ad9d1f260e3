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
        // The chunks are the fragment stage's: a chunk may call a function its stage defines after
        // it (common_layers.glsl: sampleGradient), which no vertex stage does.
        Entry entry{d, shaders::compose(d.vertexStage, {}, d.features, d.sources),
                    shaders::compose(d.fragmentStage, d.chunks, d.features, d.sources), nullptr};
        entry.program = std::make_unique<Program>(entry.vertex, entry.fragment, d.fragmentStage + " [" + d.features.key() + "]");
        it = programs_.emplace(key, std::move(entry)).first;
    }
    return *it->second.program;
}

}  // namespace cornrow::core::gl
