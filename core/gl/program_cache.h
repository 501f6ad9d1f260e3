#pragma once
// Compiled programs by feature set: a program is composed and compiled the first time a scene asks
// for its (stages, chunks, features), and reused after that. Only what a scene uses is compiled.

#include "core/gl/program.h"
#include "shaders/shader_composer.h"
#include "shaders/shader_sources.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace cornrow::core::gl {

struct ProgramDescription {
    std::string vertexStage;    // e.g. "common_fullscreen.vert"
    std::string fragmentStage;  // e.g. "slicer_slice_view.frag"
    std::vector<std::string> chunks;  // shared chunks included by the fragment stage, in order
    shaders::Features features;
    shaders::SourceLookup sources = &shaders::source;  // where the files above come from

    std::string key() const;
};

class ProgramCache {
public:
    // A program as compiled, with what it was composed from (for the tests that read the text).
    struct Entry {
        ProgramDescription description;
        shaders::ComposedShader vertex, fragment;
        std::unique_ptr<Program> program;
    };

    const Program& get(const ProgramDescription& description);
    std::size_t size() const { return programs_.size(); }
    const std::map<std::string, Entry>& entries() const { return programs_; }

private:
    std::map<std::string, Entry> programs_;
};

}  // namespace cornrow::core::gl
