// The codecs (levers/codecs.h) and the type-erased lever's operations (levers/lever.h).

#include "levers/codecs.h"

#include "levers/number_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <regex>

namespace cornrow::levers {

void refuse(const std::string& flag, const std::string& expected, const std::string& got)
{
    throw core::InputError(flag + ": expected " + expected + ", got '" + got + "'");
}

std::string exactNumber(double value)
{
    char text[64];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

std::string jsonText(const Json& value, const std::string& flag)
{
    if (value.is_boolean())
        return value.get<bool>() ? "on" : "off";
    if (value.is_number_integer())
        return std::to_string(value.get<long long>());
    if (value.is_number())
        return exactNumber(value.get<double>());
    if (value.is_string())
        return value.get<std::string>();
    if (value.is_array() && std::all_of(value.begin(), value.end(), [](const Json& v) { return v.is_number(); })) {
        std::string joined;
        for (const Json& v : value)
            joined += (joined.empty() ? "" : ",") + jsonText(v, flag);
        return joined;
    }
    throw core::InputError(flag + ": expected a number, a string, true or false, or a list of numbers, got " + value.dump());
}

bool Lever::takes(Command c) const { return std::find(d_.commands.begin(), d_.commands.end(), c) != d_.commands.end(); }

std::vector<std::string> Lever::choicesFor(Command command) const
{
    for (const auto& [c, names] : d_.onlyChoices)
        if (c == command)
            return names;
    return choices_;
}

std::string Lever::syntaxFor(Command command) const
{
    for (const auto& [c, names] : d_.onlyChoices)
        if (c == command) {
            std::string list;
            for (const auto& n : names)
                list += (list.empty() ? "" : "|") + n;
            return list;
        }
    return syntax_;
}

void Lever::checkChoice(Command command, const std::string& flag, const std::string& text) const
{
    for (const auto& [c, names] : d_.onlyChoices) {
        if (c != command || std::find(names.begin(), names.end(), text) != names.end())
            continue;
        std::string list;
        for (const auto& n : names)
            list += (list.empty() ? "" : "|") + n;
        const char* who = command == Command::Render ? "render" : command == Command::Bench ? "bench" : "cornrow-view";
        refuse(flag, list + " (what " + who + " takes)", text);
    }
}

Setter Lever::parse(Command command, const std::string& flag, const std::string& text) const
{
    try {
        Setter set = parse_(flag, text);
        checkChoice(command, flag, text);
        return set;
    } catch (const core::InputError& e) {
        // The library's own refusals (an unknown preset, a file that does not read) name only
        // the value: led by the flag here.
        if (std::string(e.what()).starts_with(flag))
            throw;
        throw core::InputError(flag + ": " + e.what());
    }
}

std::optional<std::string> Lever::text(const Options& options) const { return text_(options); }

Codec<double> number(std::string syntax, double lo, double hi, std::string expected, std::vector<Slider> sliders)
{
    Codec<double> c;
    c.syntax = std::move(syntax);
    c.sliders = std::move(sliders);
    c.parse = [lo, hi, expected](const std::string& flag, const std::string& t) {
        const double v = parseNumberOrFraction(flag, t);
        if (!(v >= lo && v <= hi))
            refuse(flag, expected, t);
        return v;
    };
    c.format = exactNumber;
    c.toJson = [](const double& v) { return Json(v); };
    return c;
}

Codec<double> anyNumber(std::string syntax, std::vector<Slider> sliders)
{
    Codec<double> c = number(std::move(syntax), 0.0, 0.0, "", std::move(sliders));
    c.parse = [](const std::string& flag, const std::string& t) { return parseNumberOrFraction(flag, t); };
    return c;
}

Codec<int> integer(std::string syntax, int lo, int hi)
{
    Codec<int> c;
    c.syntax = std::move(syntax);
    c.parse = [lo, hi](const std::string& flag, const std::string& t) {
        static const std::regex digits(R"(-?\d{1,10})");
        const std::string expected = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
        if (!std::regex_match(t, digits))
            refuse(flag, expected, t);
        const long long v = std::stoll(t);
        if (v < lo || v > hi)
            refuse(flag, expected, t);
        return static_cast<int>(v);
    };
    c.format = [](const int& v) { return std::to_string(v); };
    c.toJson = [](const int& v) { return Json(v); };
    return c;
}

Codec<bool> twoNames(const std::string& whenTrue, const std::string& whenFalse)
{
    return choice<bool>({{whenTrue, true}, {whenFalse, false}});
}

Codec<bool> onOff()
{
    Codec<bool> c = twoNames("on", "off");
    c.syntax.clear();  // a switch
    c.toJson = [](const bool& v) { return Json(v); };
    return c;
}

Codec<std::vector<double>> numbers(std::string syntax, std::size_t count, std::string expected,
                                   std::function<void(const std::string&, const std::string&, const std::vector<double>&)> check,
                                   std::vector<Slider> sliders)
{
    Codec<std::vector<double>> c;
    c.syntax = std::move(syntax);
    c.sliders = std::move(sliders);
    c.parse = [count, expected, check](const std::string& flag, const std::string& t) {
        std::vector<double> values;
        std::size_t start = 0;
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t comma = t.find(',', start);
            if ((i + 1 < count) == (comma == std::string::npos))
                refuse(flag, expected, t);
            values.push_back(parseNumberOrFraction(flag, t.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
            start = comma + 1;
        }
        if (check)
            check(flag, t, values);
        return values;
    };
    c.format = [](const std::vector<double>& v) {
        std::string joined;
        for (double x : v)
            joined += (joined.empty() ? "" : ",") + exactNumber(x);
        return joined;
    };
    c.toJson = [](const std::vector<double>& v) { return Json(v); };
    return c;
}

Codec<std::string> text(std::string syntax, std::function<void(const std::string&, const std::string&)> check)
{
    Codec<std::string> c;
    c.syntax = std::move(syntax);
    c.parse = [check](const std::string& flag, const std::string& t) {
        if (check)
            check(flag, t);
        return t;
    };
    c.format = [](const std::string& v) { return v; };
    c.toJson = [](const std::string& v) { return Json(v); };
    return c;
}

Codec<std::string> fileName(std::string syntax, std::initializer_list<const char*> extensions)
{
    std::vector<std::string> endings(extensions.begin(), extensions.end());
    return text(std::move(syntax), [endings](const std::string& flag, const std::string& path) {
        std::string lower = path;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
        std::string list;
        for (const auto& e : endings) {
            if (lower.size() > e.size() && lower.ends_with(e))
                return;
            list += (list.empty() ? "" : " or ") + e;
        }
        refuse(flag, "a file name ending in " + list, path);
    });
}

Codec<core::IntensityWindow> window()
{
    return as<core::IntensityWindow, std::vector<double>>(
        numbers("C,W", 2, "C,W (centre and width in data units)",
                [](const std::string& flag, const std::string& t, const std::vector<double>& cw) {
                    if (cw[1] < 0.0)
                        refuse(flag, "a width of 0 or more", t);
                    // The window reaches the shaders in float: beyond float's range it is infinite.
                    if (std::abs(cw[0]) > kFloatMax || cw[1] > kFloatMax)
                        refuse(flag, "a centre and width within float's range (3.4e38)", t);
                }),
        [](const std::vector<double>& cw) { return core::IntensityWindow{cw[0], cw[1]}; },
        [](const core::IntensityWindow& w) { return std::vector<double>{w.centre, w.width}; });
}

Codec<core::Box> clipBox()
{
    return as<core::Box, std::vector<double>>(
        numbers("x0,y0,z0,x1,y1,z1", 6, "x0,y0,z0,x1,y1,z1 in [0,1] (normalised box coordinates)",
                [](const std::string& flag, const std::string& t, const std::vector<double>& c) {
                    for (std::size_t i = 0; i < 3; ++i)
                        if (!(c[i] >= 0.0 && c[i + 3] <= 1.0 && c[i] < c[i + 3]))
                            refuse(flag, "0 <= min < max <= 1 on every axis", t);
                }),
        [](const std::vector<double>& c) { return core::Box{{c[0], c[1], c[2]}, {c[3], c[4], c[5]}}; },
        [](const core::Box& b) { return std::vector<double>{b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z}; });
}

Codec<glm::dvec2> pan()
{
    const auto withinReach = [](const std::string& flag, const std::string& t, const std::vector<double>& xy) {
        if (std::abs(xy[0]) > kMaxPan || std::abs(xy[1]) > kMaxPan)
            refuse(flag, "X,Y within -1000 to 1000 (fractions of the image's width and height)", t);
    };
    return as<glm::dvec2, std::vector<double>>(numbers("X,Y", 2, "X,Y (fractions of the image's width and height)", withinReach),
                                               [](const std::vector<double>& xy) { return glm::dvec2(xy[0], xy[1]); },
                                               [](const glm::dvec2& p) { return std::vector<double>{p.x, p.y}; });
}

Codec<glm::ivec2> imageSize()
{
    Codec<glm::ivec2> c;
    c.syntax = "WxH";
    c.parse = [](const std::string& flag, const std::string& t) {
        std::smatch m;
        if (!std::regex_match(t, m, std::regex(R"((\d{1,6})x(\d{1,6}))")))
            refuse(flag, "WxH", t);
        const Codec<int> side = integer("", 1, 16384);
        return glm::ivec2(side.parse(flag, m[1].str()), side.parse(flag, m[2].str()));
    };
    c.format = [](const glm::ivec2& s) { return std::to_string(s.x) + "x" + std::to_string(s.y); };
    c.toJson = [](const glm::ivec2& s) { return Json{s.x, s.y}; };
    c.fromJson = [parse = c.parse](const Json& v, const std::string& flag) {
        if (!(v.is_array() && v.size() == 2 && v[0].is_number_integer() && v[1].is_number_integer()))
            refuse(flag, "[width, height]", v.dump());
        return parse(flag, std::to_string(v[0].get<long long>()) + "x" + std::to_string(v[1].get<long long>()));
    };
    return c;
}

Codec<core::RenderScale> renderScale()
{
    Codec<core::RenderScale> c;
    c.syntax = "S|auto";
    c.parse = parseRenderScale;
    c.format = [](const core::RenderScale& s) { return s.automatic ? std::string("auto") : exactNumber(s.fixed); };
    c.toJson = [](const core::RenderScale& s) { return s.automatic ? Json("auto") : Json(s.fixed); };
    return c;
}

Codec<core::TransferFunction> transferFunction(std::string syntax)
{
    Codec<core::TransferFunction> c;
    c.syntax = std::move(syntax);
    // Read once, here: the error names the file, and no later step reads it again.
    c.parse = [](const std::string&, const std::string& spec) { return core::TransferFunction::fromSpec(spec); };
    // The --tf value that names exactly these points: a preset's name, or the file they came from.
    c.format = [](const core::TransferFunction& tf) {
        const std::string& name = tf.name();
        const auto presets = core::TransferFunction::presetNames();
        if (std::find(presets.begin(), presets.end(), name) != presets.end() && core::TransferFunction::preset(name) == tf)
            return name;
        if (name.size() > 5 && name.ends_with(".json"))
            return name;
        throw core::InputError("transfer function '" + name + "': neither a preset's points nor a .json file, so no --tf "
                               "names it (write it to a file first)");
    };
    // In JSON the points themselves, so that an edited function survives the file.
    c.toJson = [](const core::TransferFunction& tf) { return Json::parse(tf.toJson()); };
    c.fromJson = [](const Json& v, const std::string& flag) {
        if (!v.is_string())
            return core::TransferFunction::fromJson(v.dump(), flag);
        try {
            return core::TransferFunction::fromSpec(v.get<std::string>());
        } catch (const core::InputError& e) {
            throw core::InputError(flag + ": " + e.what());
        }
    };
    return c;
}

Codec<core::TransferFunction2D> transferFunction2D(std::string syntax)
{
    Codec<core::TransferFunction2D> c;
    c.syntax = std::move(syntax);
    c.parse = [](const std::string& flag, const std::string& spec) {
        if (spec.starts_with("{"))
            return core::TransferFunction2D::fromJson(spec, flag);
        return core::TransferFunction2D::fromJsonFile(spec);
    };
    c.format = [](const core::TransferFunction2D& tf) { return tf.name().empty() ? tf.toJson() : tf.name(); };
    c.toJson = [](const core::TransferFunction2D& tf) { return tf.name().empty() ? Json::parse(tf.toJson()) : Json(tf.name()); };
    c.fromJson = [](const Json& v, const std::string& flag) {
        return v.is_string() ? core::TransferFunction2D::fromJsonFile(v.get<std::string>())
                             : core::TransferFunction2D::fromJson(v.dump(), flag);
    };
    return c;
}

}  // namespace cornrow::levers
