#pragma once
// Errors at the boundary (files, flags, GL limits). Each carries one line that names the input
// and the problem; app/ maps InputError to exit code 2. Bugs are InternalError (exit code 1).

#include <stdexcept>
#include <string>
#include <vector>

namespace cornrow::core {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// The settings of a frame that a refusal can name. The renderers speak of these concepts; app/
// knows which flag sets each, and names it.
enum class Setting {
    Mode, Compositing, Iso, Lighting, GradientSource, ShowGradients, Classification, OpacityCorrection,
    Sampling, ReferenceSource, Size, Window, TransferFunction,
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
