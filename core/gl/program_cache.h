#pragma once
// Compiled programs by feature set: a program is composed and compiled the first time a scene asks
// for its (stages, chunks, features), and reused after that. Only what a scene uses is compiled.

#include "core/gl/program.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace cornrow::core::gl {

struct ProgramDescription {
    std::string vertexStage;    // e.g. "common_fullscreen.vert"
    std::string fragmentStage;  // e.g. "slicer_slice_view.frag"
    std::vector<std::string> chunks;  // shared chunks included by both stages, in order
    ShaderFeatures features;

    std::string key() const;
};

class ProgramCache {
public:
    const Program& get(const ProgramDescription& description);
    std::size_t size() const { return programs_.size(); }

private:
    std::map<std::string, std::unique_ptr<Program>> programs_;
};

}  // namespace cornrow::core::gl
