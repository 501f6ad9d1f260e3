#pragma once
// Assembles one GLSL stage as: `#version 330 core`, one `#define` per enabled feature, the shared
// chunks in order, the stage file (STYLE.md, after Magnum). A scene's features become #defines,
// never runtime branches; what a scene does not use is not compiled. The composer remembers where
// each part starts so a compiler message can be traced to its file and line (Mesa ignores the
// source-string number of `#line`, so one global numbering is used). GL-free, tested without a
// context.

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

struct ShaderPart {
    std::string name;
    int firstLine;  // 1-based line of the composed text where this part begins
};

struct ComposedShader {
    std::string text;
    std::vector<ShaderPart> parts;  // in order
    // Rewrites "0:LINE(COL)" (Mesa) and "0(LINE)" (NVIDIA) references in a compiler log into
    // "FILE:LINE(COL)", LINE counted within that file.
    std::string annotateLog(const std::string& log) const;
};

// `chunks` and `stage` are names of files in shaders/ (embedded at build time).
ComposedShader composeShader(std::string_view stage, const std::vector<std::string>& chunks,
                             const ShaderFeatures& features);

}  // namespace cornrow::core
