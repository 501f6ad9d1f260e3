#include "shaders/shader_composer.h"

#include <algorithm>
#include <regex>

namespace cornrow::shaders {

std::string_view defineName(Feature feature)
{
    switch (feature) {
#define CORNROW_FEATURE_NAME(name, define) \
    case Feature::name:                     \
        return define;
        CORNROW_SHADER_FEATURES(CORNROW_FEATURE_NAME)
#undef CORNROW_FEATURE_NAME
    }
    return "?";
}

Features& Features::enable(Feature feature, std::string value)
{
    defines_[feature] = std::move(value);
    return *this;
}

std::string Features::key() const
{
    std::string key;
    for (const auto& [feature, value] : defines_)
        key += std::string(defineName(feature)) + (value.empty() ? "" : "=" + value) + ";";
    return key;
}

ComposedShader compose(std::string_view stage, const std::vector<std::string>& chunks, const Features& features,
                       SourceLookup sources)
{
    ComposedShader shader;
    std::string& text = shader.text;
    int line = 1;
    const auto append = [&](std::string_view name, std::string_view part) {
        shader.parts.push_back({std::string(name), line});
        text += part;
        if (!part.empty() && part.back() != '\n')
            text += '\n';
        line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    };
    std::string header = "#version 330 core\n";
    for (const auto& [feature, value] : features.defines())
        header += "#define " + std::string(defineName(feature)) + (value.empty() ? "" : " " + value) + "\n";
    append("<defines>", header);
    for (const auto& chunk : chunks)
        append(chunk, sources(chunk));
    append(stage, sources(stage));
    return shader;
}

std::string ComposedShader::annotateLog(const std::string& log) const
{
    static const std::regex reference(R"(\b0(?::(\d+)|\((\d+)\)))");
    std::string out;
    std::size_t last = 0;
    for (std::sregex_iterator it(log.begin(), log.end(), reference), end; it != end; ++it) {
        const auto& m = *it;
        const int globalLine = std::stoi(m[1].matched ? m[1].str() : m[2].str());
        out += log.substr(last, static_cast<std::size_t>(m.position()) - last);
        const ShaderPart* part = nullptr;
        for (const auto& p : parts)
            if (p.firstLine <= globalLine)
                part = &p;
        out += part ? part->name + ":" + std::to_string(globalLine - part->firstLine + 1) : m.str();
        last = static_cast<std::size_t>(m.position() + m.length());
    }
    return out + log.substr(last);
}

}  // namespace cornrow::shaders
