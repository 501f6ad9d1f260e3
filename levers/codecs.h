#pragma once
// The codecs levers are declared with (levers/lever.h): numbers with their ranges, integers,
// switches, choices, lists of numbers, file names, and the few values of their own (the transfer
// function, the render scale, the image size). Every refusal reads "FLAG: expected ..., got
// '...'", whichever form the value came from.

#include "core/box.h"
#include "core/scene/intensity_window.h"
#include "core/scene/render_scale.h"
#include "core/scene/transfer_function.h"
#include "core/scene/transfer_function_2d.h"
#include "levers/lever.h"

#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cornrow::levers {

// Values that reach the shaders as float stay within its range; a pan beyond this many image
// widths shows nothing and would overflow the screen rectangle's integers.
inline constexpr double kFloatMax = 3.4028234663852886e38;
inline constexpr double kMaxPan = 1000.0;

[[noreturn]] void refuse(const std::string& flag, const std::string& expected, const std::string& got);

// A number as the shortest text that parses back to the same double.
std::string exactNumber(double value);

// A decimal or a fraction ("1/16") in [lo, hi]; `expected` says the range in words.
Codec<double> number(std::string syntax, double lo, double hi, std::string expected, std::vector<Slider> sliders = {});
// Any finite decimal or fraction.
Codec<double> anyNumber(std::string syntax, std::vector<Slider> sliders = {});
Codec<int> integer(std::string syntax, int lo, int hi);
// A switch: bare means on, or on|off; its JSON is true or false.
Codec<bool> onOff();
// on|off as a value of its own (not a switch), or two other names for true and false.
Codec<bool> twoNames(const std::string& whenTrue, const std::string& whenFalse);
// `count` numbers joined by commas, each checked by `check` (which refuses through `refuse`).
Codec<std::vector<double>> numbers(std::string syntax, std::size_t count, std::string expected,
                                   std::function<void(const std::string& flag, const std::string& text,
                                                      const std::vector<double>&)> check = {},
                                   std::vector<Slider> sliders = {});
// Text as given; `check` may refuse it.
Codec<std::string> text(std::string syntax,
                        std::function<void(const std::string& flag, const std::string& text)> check = {});
// A file name ending in one of `extensions`.
Codec<std::string> fileName(std::string syntax, std::initializer_list<const char*> extensions);
Codec<core::IntensityWindow> window();
Codec<core::Box> clipBox();
Codec<glm::dvec2> pan();
Codec<glm::ivec2> imageSize();
Codec<core::RenderScale> renderScale();
// A preset or a .json file on the command line; in JSON the name and the points themselves.
Codec<core::TransferFunction> transferFunction(std::string syntax);
// A 2D transfer function: its file (read once, at parse) or its JSON inline; written back as the
// file it came from, else inline.
Codec<core::TransferFunction2D> transferFunction2D(std::string syntax);

// One name a value; `aliases` are taken too but not shown.
template <typename E>
Codec<E> choice(std::vector<std::pair<std::string, E>> names, std::vector<std::pair<std::string, E>> aliases = {})
{
    Codec<E> c;
    for (const auto& [name, value] : names) {
        c.syntax += (c.syntax.empty() ? "" : "|") + name;
        c.choices.push_back(name);
    }
    c.parse = [names, aliases, syntax = c.syntax](const std::string& flag, const std::string& t) {
        for (const auto* list : {&names, &aliases})
            for (const auto& [name, value] : *list)
                if (name == t)
                    return value;
        refuse(flag, syntax, t);
    };
    c.format = [names](const E& v) {
        for (const auto& [name, value] : names)
            if (value == v)
                return name;
        return std::string("?");
    };
    c.toJson = [format = c.format](const E& v) { return Json(format(v)); };
    return c;
}

// Unset (null in JSON, no flag on the command line) or a value of `inner`.
template <typename T> Codec<std::optional<T>> optional(Codec<T> inner)
{
    Codec<std::optional<T>> c;
    c.syntax = inner.syntax;
    c.choices = inner.choices;
    c.sliders = inner.sliders;
    c.parse = [parse = inner.parse](const std::string& flag, const std::string& t) { return std::optional<T>(parse(flag, t)); };
    c.format = [format = inner.format](const std::optional<T>& v) { return v ? format(*v) : std::string(); };
    c.toJson = [toJson = inner.toJson](const std::optional<T>& v) { return v ? toJson(*v) : Json(nullptr); };
    c.fromJson = [inner](const Json& v, const std::string& flag) -> std::optional<T> {
        if (v.is_null())
            return std::nullopt;
        return inner.fromJson ? inner.fromJson(v, flag) : inner.parse(flag, jsonText(v, flag));
    };
    return c;
}

// A codec of T read and written as one of U (four numbers as the lighting's terms).
template <typename T, typename U>
Codec<T> as(Codec<U> inner, std::function<T(const U&)> from, std::function<U(const T&)> to)
{
    Codec<T> c;
    c.syntax = inner.syntax;
    c.choices = inner.choices;
    c.sliders = inner.sliders;
    c.parse = [parse = inner.parse, from](const std::string& flag, const std::string& t) { return from(parse(flag, t)); };
    c.format = [format = inner.format, to](const T& v) { return format(to(v)); };
    c.toJson = [toJson = inner.toJson, to](const T& v) { return toJson(to(v)); };
    if (inner.fromJson)
        c.fromJson = [fromJson = inner.fromJson, from](const Json& v, const std::string& flag) { return from(fromJson(v, flag)); };
    return c;
}

}  // namespace cornrow::levers
