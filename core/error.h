#pragma once
// Errors at the boundary (files, flags, GL limits). Each carries one line that names the input
// and the problem; app/ maps InputError to exit code 2. Bugs are InternalError (exit code 1).

#include <stdexcept>
#include <string>
#include <vector>

namespace cornrow::core {

// `text` with its control characters written as escapes (\n, \t, \xNN), so that a message quoting
// what a user or a file gave stays one line.
inline std::string oneLine(const std::string& text)
{
    static constexpr char kHex[] = "0123456789abcdef";
    std::string line;
    line.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n')
            line += "\\n";
        else if (c == '\t')
            line += "\\t";
        else if (c == '\r')
            line += "\\r";
        else if (u < 0x20 || u == 0x7f)
            line += std::string("\\x") + kHex[u >> 4] + kHex[u & 15];
        else
            line += c;
    }
    return line;
}

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(oneLine(message)) {}
};

// The settings of a frame that a refusal can name. The renderers speak of these concepts; app/
// knows which flag sets each, and names it.
enum class Setting {
    Mode, Compositing, Iso, Lighting, GradientSource, ShowGradients, Classification, OpacityCorrection,
    Sampling, ReferenceSource, Size, Window, TransferFunction, Labels, LabelSelection, LabelOpacity,
    Overlays, OverlayOperator, TransferFunction2D, GradientOpacity,
};

// A frame the renderers cannot draw (an isosurface asked of a slicer, a gradient display asked of
// the ray caster, too many planes): what conflicts, and why, in the library's words.
class SceneError : public InputError {
public:
    SceneError(std::vector<Setting> settings, const std::string& message)
        : InputError(message), settings_(std::move(settings))
    {
    }
    const std::vector<Setting>& settings() const { return settings_; }

private:
    std::vector<Setting> settings_;
};

class InternalError : public std::logic_error {
public:
    explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace cornrow::core
