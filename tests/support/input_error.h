#pragma once
// The message of the core::InputError that `f` throws, or nullopt if it returns normally. Other
// exceptions pass through, so a test reports them as they are.

#include "core/error.h"

#include <functional>
#include <optional>
#include <string>

namespace cornrow::test {

inline std::optional<std::string> inputErrorMessage(const std::function<void()>& f)
{
    try {
        f();
    } catch (const core::InputError& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

// The same, for CHECK_THAT: "no error" when nothing was thrown.
inline std::string inputErrorText(const std::function<void()>& f)
{
    return inputErrorMessage(f).value_or("no error");
}

}  // namespace cornrow::test
