#include "levers/number_text.h"

#include "core/error.h"

#include <cmath>

namespace cornrow::levers {

namespace {

[[noreturn]] void bad(const std::string& flag, const std::string& expected, const std::string& text)
{
    throw core::InputError(flag + ": expected " + expected + ", got '" + text + "'");
}

}  // namespace

double parseNumber(const std::string& flag, const std::string& text)
{
    std::size_t used = 0;
    double v = 0.0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        bad(flag, "a number", text);
    }
    if (used != text.size() || !std::isfinite(v))
        bad(flag, "a number", text);
    return v;
}

double parseNumberOrFraction(const std::string& flag, const std::string& text)
{
    const auto slash = text.find('/');
    if (slash == std::string::npos)
        return parseNumber(flag, text);
    const double numerator = parseNumber(flag, text.substr(0, slash));
    const double denominator = parseNumber(flag, text.substr(slash + 1));
    if (denominator == 0.0)
        bad(flag, "a number or a fraction", text);
    return numerator / denominator;
}

core::RenderScale parseRenderScale(const std::string& flag, const std::string& text)
{
    if (text == "auto")
        return {true, 1.0};
    double v = 0.0;
    try {
        v = parseNumberOrFraction(flag, text);
    } catch (const core::InputError&) {
        v = -1.0;  // said below, with what is expected here
    }
    if (!(v > 0.0 && v <= 1.0))
        bad(flag, "auto or a scale in (0, 1]", text);
    return {false, v};
}

}  // namespace cornrow::levers
