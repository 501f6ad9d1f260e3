#pragma once
// Errors at the boundary (files, flags, GL limits). Each carries one line that names the input
// and the problem; app/ maps InputError to exit code 2. Bugs are InternalError (exit code 1).

#include <stdexcept>
#include <string>

namespace cornrow::core {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

class InternalError : public std::logic_error {
public:
    explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace cornrow::core
