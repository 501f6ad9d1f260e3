#include "core/scene/transfer_function_2d.h"

#include "core/error.h"
#include "core/json_text.h"
#include "core/text_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cornrow::core {

namespace {

bool unit(double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }

std::string rangeText(const glm::dvec2& r)
{
    std::ostringstream s;
    s << "[" << r.x << ", " << r.y << "]";
    return s.str();
}

}  // namespace

TransferFunction2D::TransferFunction2D(std::vector<TransferBox> boxes, const std::string& source)
    : boxes_(std::move(boxes))
{
    if (boxes_.empty())
        throw InputError(source + ": a 2D transfer function needs at least one box");
    if (boxes_.size() > kMaxTransferBoxes)
        throw InputError(source + ": " + std::to_string(boxes_.size()) + " boxes, more than the " +
                         std::to_string(kMaxTransferBoxes) + " cornrow takes");
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
        const TransferBox& b = boxes_[i];
        const std::string which = source + ": box " + std::to_string(i);
        for (const auto& [axis, r] : {std::pair{"t", b.t}, std::pair{"g", b.g}})
            if (!unit(r.x) || !unit(r.y) || !(r.x < r.y))
                throw InputError(which + " spans " + axis + " " + rangeText(r) + ", outside its axis: expected 0 <= " + axis +
                                 "0 < " + axis + "1 <= 1");
        for (int c = 0; c < 4; ++c)
            if (!unit(b.rgba[c]))
                throw InputError(which + ": rgba components must be in [0, 1]");
        if (!unit(b.soft))
            throw InputError(which + ": soft must be in [0, 1]");
    }
}

TransferFunction2D TransferFunction2D::fromJsonFile(const std::filesystem::path& path)
{
    TransferFunction2D tf = fromJson(readTextFile(path, "2D transfer function file"), path.string());
    tf.name_ = path.string();
    return tf;
}

TransferFunction2D TransferFunction2D::fromJson(const std::string& text, const std::string& source)
{
    nlohmann::json json = parseJsonText(text, source);
    const char* expected = R"(: expected {"boxes": [{"t": [t0, t1], "g": [g0, g1], "rgba": [r, g, b, a], "soft": s}, ...]})";
    if (!json.is_object() || !json.contains("boxes") || !json["boxes"].is_array())
        throw InputError(source + expected);
    if (json["boxes"].size() > kMaxTransferBoxes)
        throw InputError(source + ": " + std::to_string(json["boxes"].size()) + " boxes, more than the " +
                         std::to_string(kMaxTransferBoxes) + " cornrow takes");
    const auto numbers = [&](const nlohmann::json& v, std::size_t n) {
        if (!v.is_array() || v.size() != n || !std::all_of(v.begin(), v.end(), [](const auto& x) { return x.is_number(); }))
            throw InputError(source + expected);
        std::vector<double> out;
        for (const auto& x : v)
            out.push_back(x.get<double>());
        return out;
    };
    std::vector<TransferBox> boxes;
    for (const auto& b : json["boxes"]) {
        if (!b.is_object() || !b.contains("t") || !b.contains("g") || !b.contains("rgba"))
            throw InputError(source + expected);
        TransferBox box;
        const auto t = numbers(b["t"], 2), g = numbers(b["g"], 2), rgba = numbers(b["rgba"], 4);
        box.t = {t[0], t[1]};
        box.g = {g[0], g[1]};
        box.rgba = {rgba[0], rgba[1], rgba[2], rgba[3]};
        if (b.contains("soft")) {
            if (!b["soft"].is_number())
                throw InputError(source + expected);
            box.soft = b["soft"].get<double>();
        }
        boxes.push_back(box);
    }
    return TransferFunction2D(std::move(boxes), source);
}

std::string TransferFunction2D::toJson() const
{
    nlohmann::json boxes = nlohmann::json::array();
    for (const TransferBox& b : boxes_)
        boxes.push_back({{"t", {b.t.x, b.t.y}}, {"g", {b.g.x, b.g.y}}, {"rgba", {b.rgba.r, b.rgba.g, b.rgba.b, b.rgba.a}},
                         {"soft", b.soft}});
    return nlohmann::json{{"boxes", boxes}}.dump();
}

glm::dvec4 TransferFunction2D::evaluate(double t, double g) const
{
    glm::dvec3 colour(0.0);
    double weights = 0.0, clear = 1.0;
    for (const TransferBox& b : boxes_) {
        const double a = b.rgba.a * boxWeight(t, b.t, b.soft) * boxWeight(g, b.g, b.soft);
        colour += glm::dvec3(b.rgba) * a;
        weights += a;
        clear *= 1.0 - a;
    }
    return weights > 0.0 ? glm::dvec4(colour / weights, 1.0 - clear) : glm::dvec4(0.0);
}

double TransferFunction2D::maxOpacity(double t0, double t1) const
{
    double clear = 1.0;
    for (const TransferBox& b : boxes_)
        if (b.t.x <= t1 && b.t.y >= t0)
            clear *= 1.0 - b.rgba.a;
    return 1.0 - clear;
}

}  // namespace cornrow::core
