#pragma once
// A small JSON file's text (core/text_file.h reads it) as one value, with the one error every
// reader gives: "SOURCE: not valid JSON (...)", and no parse of a text nested past kMaxJsonDepth.

#include "core/error.h"
#include "core/text_file.h"

#include <nlohmann/json.hpp>

#include <string>

namespace cornrow::core {

inline nlohmann::json parseJsonText(const std::string& text, const std::string& source)
{
    checkJsonDepth(text, source);
    try {
        // The whole text is one JSON value: text after it is an error, not ignored.
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(source + ": not valid JSON (" + std::string(e.what()) + ")");
    }
}

}  // namespace cornrow::core
