#include "core/shader_composer.h"

#include "shaders/shader_sources.h"

#include <regex>
#include <sstream>

namespace cornrow::core {

ShaderFeatures& ShaderFeatures::enable(const std::string& name, const std::string& value)
{
    defines_[name] = value;
    return *this;
}

std::string ShaderFeatures::key() const
{
    std::string key;
    for (const auto& [name, value] : defines_)
        key += name + (value.empty() ? "" : "=" + value) + ";";
    return key;
}

ComposedShader composeShader(std::string_view stage, const std::vector<std::string>& chunks,
                             const ShaderFeatures& features)
{
    ComposedShader shader;
    std::ostringstream text;
    text << "#version 330 core\n";
    shader.parts.emplace_back("<defines>");
    for (const auto& [name, value] : features.defines())
        text << "#define " << name << (value.empty() ? "" : " " + value) << "\n";
    const auto append = [&](std::string_view name) {
        text << "#line 1 " << shader.parts.size() << "\n" << shaders::source(name) << "\n";
        shader.parts.emplace_back(name);
    };
    for (const auto& chunk : chunks)
        append(chunk);
    append(stage);
    shader.text = text.str();
    return shader;
}

std::string ComposedShader::annotateLog(const std::string& log) const
{
    // Mesa writes "2:14(3): error: ...", NVIDIA "2(14) : error ...".
    static const std::regex reference(R"((\d+)[:(](\d+)\)?)");
    std::string out;
    std::sregex_iterator it(log.begin(), log.end(), reference), end;
    std::size_t last = 0;
    for (; it != end; ++it) {
        const auto& m = *it;
        const auto part = std::stoul(m[1].str());
        out += log.substr(last, static_cast<std::size_t>(m.position()) - last);
        out += part < parts.size() ? parts[part] + ":" + m[2].str() : m.str();
        last = static_cast<std::size_t>(m.position() + m.length());
    }
    return out + log.substr(last);
}

}  // namespace cornrow::core
