#pragma once
// Assembles one GLSL stage as: `#version 330 core`, one `#define` per enabled feature, the shared
// chunks in order, the stage file (STYLE.md, after Magnum). A scene's features become #defines,
// never runtime branches; what a scene does not use is not compiled. `#line` directives number
// each part so a compiler message can be traced to its file. GL-free, tested without a context.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace cornrow::core {

// Feature defines: name -> value ("" for a plain flag). Ordered, so equal sets give equal keys.
class ShaderFeatures {
public:
    ShaderFeatures& enable(const std::string& name, const std::string& value = "");
    bool has(const std::string& name) const { return defines_.contains(name); }
    const std::map<std::string, std::string>& defines() const { return defines_; }
    std::string key() const;

private:
    std::map<std::string, std::string> defines_;
};

struct ComposedShader {
    std::string text;
    std::vector<std::string> parts;  // part i is source-string number i in #line directives
    // Rewrites "i:LINE" and "i(LINE)" references in a compiler log into "FILE:LINE".
    std::string annotateLog(const std::string& log) const;
};

// `chunks` and `stage` are names of files in shaders/ (embedded at build time).
ComposedShader composeShader(std::string_view stage, const std::vector<std::string>& chunks,
                             const ShaderFeatures& features);

}  // namespace cornrow::core
