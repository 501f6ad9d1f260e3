#include "core/scene/transfer_function.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_text.h"
#include "core/text_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace cornrow::core {

namespace {

// The CT presets, in Hounsfield units (air -1000, water 0, soft tissue 20..80, bone 300 and
// up), spanning -1000..3000 so that they mean the same on every scanner's data.
std::vector<TransferPoint> hounsfieldPresetPoints(std::string_view name)
{
    if (name == "ct-bone")  // air and soft tissue clear, bone ivory to white
        return {{-1000, {0, 0, 0, 0}},
                {150, {0.55, 0.25, 0.15, 0.0}},
                {300, {0.9, 0.75, 0.6, 0.15}},
                {700, {1.0, 0.95, 0.85, 0.5}},
                {1500, {1.0, 1.0, 1.0, 0.7}},
                {3000, {1.0, 1.0, 1.0, 0.7}}};
    if (name == "ct-soft-tissue")  // fat faint yellow, muscle and organs red, bone pale
        return {{-1000, {0, 0, 0, 0}},
                {-200, {0.5, 0.3, 0.2, 0.0}},
                {-80, {0.9, 0.75, 0.45, 0.02}},
                {40, {0.85, 0.35, 0.3, 0.08}},
                {120, {0.95, 0.6, 0.5, 0.1}},
                {400, {1.0, 0.95, 0.85, 0.3}},
                {3000, {1.0, 1.0, 1.0, 0.4}}};
    if (name == "ct-lung")  // the lung's parenchyma and airways walls; tissue and bone clear
        return {{-1000, {0, 0, 0, 0}},
                {-900, {0.8, 0.5, 0.45, 0.0}},
                {-750, {0.9, 0.6, 0.55, 0.05}},
                {-500, {0.95, 0.75, 0.7, 0.0}},
                {3000, {0, 0, 0, 0}}};
    if (name == "ct-skin")  // the skin surface opaque, bone brighter beneath
        return {{-1000, {0, 0, 0, 0}},
                {-500, {0.8, 0.55, 0.45, 0.0}},
                {-100, {0.9, 0.65, 0.55, 0.3}},
                {200, {0.95, 0.85, 0.75, 0.1}},
                {700, {1.0, 1.0, 0.95, 0.5}},
                {3000, {1.0, 1.0, 1.0, 0.8}}};
    return {};
}

// Presets, in window units t. Opacities are per voxel at the reference distance: small values,
// since a ray crosses tens to hundreds of voxels.
std::vector<TransferPoint> presetPoints(std::string_view name)
{
    if (name == "ramp")
        return {{0.0, {0, 0, 0, 0}}, {1.0, {1, 1, 1, 1}}};
    if (name == "mid-band")  // a soft band at the middle of the window: the half-value surface
        return {{0.0, {0, 0, 0, 0}},
                {0.42, {0.9, 0.7, 0.4, 0.0}},
                {0.5, {0.9, 0.7, 0.4, 0.5}},
                {0.58, {0.9, 0.7, 0.4, 0.0}},
                {1.0, {0, 0, 0, 0}}};
    if (name == "mr-default")  // a T1 head: tissue faint, the brightest structures whiter and denser
        return {{0.0, {0, 0, 0, 0}},
                {0.2, {0.3, 0.2, 0.2, 0.0}},
                {0.5, {0.8, 0.6, 0.5, 0.04}},
                {0.8, {1.0, 0.9, 0.8, 0.15}},
                {1.0, {1.0, 1.0, 1.0, 0.3}}};
    if (name == "mr-angio")  // time-of-flight: stationary tissue clear, bright vessels red to white
        return {{0.0, {0, 0, 0, 0}},
                {0.6, {0.6, 0.1, 0.1, 0.0}},
                {0.75, {0.85, 0.3, 0.2, 0.15}},
                {1.0, {1.0, 0.9, 0.8, 0.7}}};
    if (name == "mr-t2-brain")  // T2: tissue clear, CSF (bright) bluish and translucent
        return {{0.0, {0, 0, 0, 0}},
                {0.35, {0.3, 0.3, 0.5, 0.0}},
                {0.6, {0.6, 0.6, 0.8, 0.02}},
                {0.85, {0.8, 0.85, 1.0, 0.08}},
                {1.0, {0.9, 0.95, 1.0, 0.15}}};
    if (name == "mri-brain")  // T1: CSF dark and clear, grey matter faint, white matter brighter
        return {{0.0, {0, 0, 0, 0}},
                {0.25, {0.3, 0.2, 0.2, 0.0}},
                {0.45, {0.75, 0.5, 0.45, 0.03}},
                {0.7, {0.95, 0.85, 0.75, 0.12}},
                {1.0, {1.0, 1.0, 1.0, 0.3}}};
    if (name == "brain-surface")  // a brain-extracted T1 (ch2bet): cortex opaque, sulcal CSF clear
        return {{0.0, {0, 0, 0, 0}},
                {0.35, {0.8, 0.55, 0.45, 0.0}},
                {0.5, {0.95, 0.78, 0.68, 0.35}},
                {0.7, {1.0, 0.92, 0.85, 0.5}},
                {1.0, {1.0, 1.0, 1.0, 0.6}}};
    if (name == "heat")  // an overlay's statistical map: clear at the window's floor, red to yellow as it rises
        return {{0.0, {0.5, 0.0, 0.0, 0.0}},
                {0.25, {0.85, 0.1, 0.0, 0.3}},
                {0.6, {1.0, 0.55, 0.0, 0.6}},
                {1.0, {1.0, 1.0, 0.4, 0.9}}};
    // Stiff functions, where post-classification misses what lies between its samples.
    if (name == "narrow-band")  // a tent 0.04 of the window wide, opacity 0.6 per voxel at its peak
        return {{0.0, {1, 0.95, 0.85, 0}}, {0.40, {1, 0.95, 0.85, 0}}, {0.42, {1, 0.95, 0.85, 0.6}},
                {0.44, {1, 0.95, 0.85, 0}}, {1.0, {1, 0.95, 0.85, 0}}};
    if (name == "step")  // opacity 0 to 1 within 1/256 of the window: a surface at t = 0.5
        return {{0.0, {0.9, 0.8, 0.7, 0}}, {0.5, {0.9, 0.8, 0.7, 0}}, {0.5 + 1.0 / 256, {0.9, 0.8, 0.7, 1}},
                {1.0, {0.9, 0.8, 0.7, 1}}};
    if (name == "surface-band")  // a high-opacity band 0.06 wide, colour across it
        return {{0.0, {0, 0, 0, 0}}, {0.47, {0.9, 0.4, 0.2, 0}}, {0.5, {1.0, 0.85, 0.6, 0.95}},
                {0.53, {0.6, 0.7, 1.0, 0}}, {1.0, {0, 0, 0, 0}}};
    return {};
}

}  // namespace

TransferFunction::TransferFunction(std::vector<TransferPoint> points, const std::string& source)
    : points_(std::move(points)), name_(source)
{
    if (points_.empty())
        throw InputError(source + ": transfer function has no points");
    if (points_.size() > kMaxTransferPoints)
        throw InputError(source + ": a transfer function of " + std::to_string(points_.size()) + " points, more than the " +
                         std::to_string(kMaxTransferPoints) + " cornrow takes");
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const TransferPoint& p = points_[i];
        const auto bad = [&](const std::string& what) {
            std::ostringstream s;
            s << source << ": transfer function point " << i << " " << what;
            throw InputError(s.str());
        };
        if (!std::isfinite(p.t) || p.t < 0.0 || p.t > 1.0)
            bad("has t outside [0,1]");
        if (i > 0 && p.t < points_[i - 1].t)
            bad("has t smaller than the point before (t must ascend)");
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(p.rgba[c]) || p.rgba[c] < 0.0 || p.rgba[c] > 1.0)
                bad("has a colour or opacity outside [0,1]");
    }
}

bool samePoints(const std::vector<TransferPoint>& a, const std::vector<TransferPoint>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].t != b[i].t || a[i].rgba != b[i].rgba)
            return false;
    return true;
}

TransferFunction TransferFunction::preset(std::string_view name)
{
    if (auto hounsfield = hounsfieldPresetPoints(name); !hounsfield.empty()) {
        TransferFunction tf = inDataUnits(std::move(hounsfield), std::string(name));
        tf.name_ = std::string(name);
        return tf;
    }
    auto points = presetPoints(name);
    if (points.empty()) {
        std::string known;
        for (const auto& n : presetNames())
            known += (known.empty() ? "" : ", ") + n;
        throw InputError("'" + std::string(name) + "': unknown transfer-function preset (known: " + known +
                         "; or a .json file)");
    }
    return TransferFunction(std::move(points), std::string(name));
}

std::vector<std::string> TransferFunction::presetNames()
{
    return {"ramp",        "mid-band",   "mr-default", "mr-angio", "mr-t2-brain", "mri-brain",    "brain-surface",
            "ct-bone",     "ct-soft-tissue", "ct-lung",  "ct-skin",  "narrow-band", "step",         "surface-band", "heat"};
}

bool TransferFunction::presetInDataUnits(std::string_view name) { return !hounsfieldPresetPoints(name).empty(); }

TransferFunction TransferFunction::inDataUnits(std::vector<TransferPoint> points, const std::string& source)
{
    if (points.size() < 2 || !std::isfinite(points.front().t) || !std::isfinite(points.back().t) ||
        !(points.back().t > points.front().t))
        throw InputError(source + ": a transfer function in data units needs at least two points with rising values");
    const IntensityWindow window = IntensityWindow::fromRange(points.front().t, points.back().t);
    std::vector<double> dataValues;
    dataValues.reserve(points.size());
    for (auto& p : points) {
        dataValues.push_back(p.t);
        p.t = (p.t - window.lower()) / window.width;
    }
    points.front().t = 0.0;
    points.back().t = 1.0;
    TransferFunction tf(std::move(points), source);
    tf.dataWindow_ = window;
    tf.dataValues_ = std::move(dataValues);
    return tf;
}

TransferFunction TransferFunction::fromJsonFile(const std::filesystem::path& path)
{
    // Named by its path, whatever name the file holds: a --tf that names it is its path.
    TransferFunction tf = fromJson(readTextFile(path, "transfer function file"), path.string());
    tf.name_ = path.string();
    return tf;
}

TransferFunction TransferFunction::fromJson(const std::string& text, const std::string& source)
{
    nlohmann::json json = parseJsonText(text, source);
    if (!json.is_object() || !json.contains("points") || !json["points"].is_array())
        throw InputError(source + ": expected {\"points\": [[t, r, g, b, a], ...]}");
    const std::string units = json.contains("units") && json["units"].is_string() ? json["units"].get<std::string>() : "window";
    if (units != "window" && units != "data")
        throw InputError(source + ": \"units\" must be \"window\" (t in [0, 1] over the window) or \"data\" (t in data units)");
    if (json["points"].size() > kMaxTransferPoints)
        throw InputError(source + ": a transfer function of " + std::to_string(json["points"].size()) +
                         " points, more than the " + std::to_string(kMaxTransferPoints) + " cornrow takes");
    std::vector<TransferPoint> points;
    for (const auto& p : json["points"]) {
        if (!p.is_array() || p.size() != 5)
            throw InputError(source + ": each point must be [t, r, g, b, a]");
        for (const auto& v : p)
            if (!v.is_number())
                throw InputError(source + ": point components must be numbers");
        points.push_back({p[0].get<double>(),
                          {p[1].get<double>(), p[2].get<double>(), p[3].get<double>(),
                           p[4].get<double>()}});
    }
    TransferFunction tf = units == "data" ? inDataUnits(std::move(points), source) : TransferFunction(std::move(points), source);
    if (json.contains("name") && json["name"].is_string())
        tf.name_ = json["name"].get<std::string>();
    return tf;
}

std::string TransferFunction::toJson() const
{
    // In data units where the function is (its t as they were given), so the text brings the window.
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const TransferPoint& p = points_[i];
        const double t = dataWindow_ ? dataValues_[i] : p.t;
        points.push_back({t, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a});
    }
    nlohmann::json json{{"name", name_}, {"points", points}};
    if (dataWindow_)
        json["units"] = "data";
    return json.dump();
}

void TransferFunction::writeJsonFile(const std::filesystem::path& path) const
{
    const std::string text = toJson();
    writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << text << "\n";
        if (!out.flush())
            throw InputError(path.string() + ": cannot write the transfer function");
    });
}

TransferFunction TransferFunction::fromSpec(const std::string& spec)
{
    if (spec.size() > 5 && spec.ends_with(".json"))
        return fromJsonFile(spec);
    return preset(spec);
}

glm::dvec4 TransferFunction::evaluate(double t) const
{
    // Right-continuous: at a jump (two points at one t) the later point wins.
    const auto after = std::upper_bound(points_.begin(), points_.end(), t,
                                        [](double v, const TransferPoint& p) { return v < p.t; });
    if (after == points_.begin())
        return points_.front().rgba;
    if (after == points_.end() || std::isnan(t))
        return std::isnan(t) ? points_.front().rgba : points_.back().rgba;
    const TransferPoint& a = *(after - 1);
    const TransferPoint& b = *after;
    // a.t <= t < b.t, so the span is positive.
    const double f = (t - a.t) / (b.t - a.t);
    return a.rgba + (b.rgba - a.rgba) * f;
}

double TransferFunction::maxOpacity(double t0, double t1) const
{
    double a = std::max(evaluate(t0).a, evaluate(t1).a);
    for (const TransferPoint& p : points_)
        if (p.t > t0 && p.t < t1)
            a = std::max(a, p.rgba.a);
    return a;
}

std::vector<glm::vec4> TransferFunction::lookupTable(int size) const
{
    std::vector<glm::vec4> table(static_cast<std::size_t>(size));
    for (int i = 0; i < size; ++i)
        table[static_cast<std::size_t>(i)] = glm::vec4(evaluate(size > 1 ? static_cast<double>(i) / (size - 1) : 0.0));
    return table;
}

}  // namespace cornrow::core
