#include "app/render_options.h"

#include "app/number_text.h"
#include "core/error.h"
#include "core/transfer_function.h"
#include "datasets/volume_spec.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <regex>

namespace cornrow::app {

using core::InputError;

std::string toString(Mode mode)
{
    switch (mode) {
    case Mode::Axis2D: return "axis2d";
    case Mode::Axis3D: return "axis3d";
    case Mode::View: return "view";
    case Mode::Ray: return "ray";
    case Mode::Reference: return "reference";
    case Mode::Slice: return "slice";
    }
    return "?";
}

std::string toString(Compositing compositing)
{
    switch (compositing) {
    case Compositing::Dvr: return "dvr";
    case Compositing::Mip: return "mip";
    case Compositing::Iso: return "iso";
    }
    return "?";
}

std::string toString(core::Classification classification)
{
    return classification == core::Classification::Preintegrated ? "preintegrated" : "post";
}

namespace {

[[noreturn]] void bad(const std::string& flag, const std::string& expected, const std::string& got)
{
    throw InputError(flag + ": expected " + expected + ", got '" + got + "'");
}

double number(const std::string& flag, const std::string& text) { return parseNumber(flag, text); }

double positiveNumberOrFraction(const std::string& flag, const std::string& text)
{
    const double v = parseNumberOrFraction(flag, text);
    if (!(v > 0.0))
        bad(flag, "a positive number or fraction", text);
    return v;
}

int integer(const std::string& flag, const std::string& text, int lo, int hi)
{
    static const std::regex digits(R"(-?\d{1,10})");
    if (!std::regex_match(text, digits))
        bad(flag, "an integer in " + std::to_string(lo) + ".." + std::to_string(hi), text);
    const long long v = std::stoll(text);
    if (v < lo || v > hi)
        bad(flag, "an integer in " + std::to_string(lo) + ".." + std::to_string(hi), text);
    return static_cast<int>(v);
}

template <typename E> E choice(const std::string& flag, const std::string& text,
                               const std::map<std::string, E>& options)
{
    const auto it = options.find(text);
    if (it != options.end())
        return it->second;
    std::string list;
    for (const auto& [name, value] : options)
        list += (list.empty() ? "" : "|") + name;
    bad(flag, list, text);
}

std::string withExtension(const std::string& flag, const std::string& path,
                          std::initializer_list<const char*> extensions)
{
    std::string lower = path;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    std::string list;
    for (const char* e : extensions) {
        if (lower.size() > std::string(e).size() && lower.ends_with(e))
            return path;
        list += (list.empty() ? "" : " or ") + std::string(e);
    }
    bad(flag, "a file name ending in " + list, path);
}

}  // namespace

RenderOptions parseRenderOptions(const std::vector<std::string>& args)
{
    RenderOptions o;
    o.volume = datasets::kDefaultVolumeSpec;
    using Handler = std::function<void(const std::string& flag, const std::string& value)>;
    const std::map<std::string, Handler> valued{
        {"--volume", [&](auto&, auto& v) { o.volume = v; }},
        {"--mode", [&](auto& f, auto& v) {
             o.mode = choice<Mode>(f, v, {{"axis2d", Mode::Axis2D}, {"axis3d", Mode::Axis3D},
                                          {"view", Mode::View}, {"ray", Mode::Ray},
                                          {"reference", Mode::Reference}, {"slice", Mode::Slice}});
         }},
        {"--compositing", [&](auto& f, auto& v) {
             o.compositing = choice<Compositing>(
                 f, v, {{"dvr", Compositing::Dvr}, {"mip", Compositing::Mip}, {"iso", Compositing::Iso}});
         }},
        {"--iso", [&](auto& f, auto& v) { o.iso = number(f, v); }},
        {"--slices", [&](auto& f, auto& v) { o.slices = integer(f, v, 1, 1 << 20); }},
        {"--step", [&](auto& f, auto& v) {
             o.step = positiveNumberOrFraction(f, v);
             if (*o.step < 1.0 / 1024 || *o.step > 64)
                 bad(f, "a step between 1/1024 and 64 voxels", v);
         }},
        {"--render-scale", [&](auto& f, auto& v) { o.renderScale = parseRenderScale(f, v); }},
        {"--empty-space", [&](auto& f, auto& v) {
             if (v != "skip" && v != "sample")
                 bad(f, "skip or sample", v);
             o.skipEmptySpace = v == "skip";
         }},
        {"--window", [&](auto& f, auto& v) {
             const auto comma = v.find(',');
             if (comma == std::string::npos)
                 bad(f, "C,W (centre and width in data units)", v);
             const double c = number(f, v.substr(0, comma));
             const double w = number(f, v.substr(comma + 1));
             if (w < 0.0)
                 bad(f, "a width of 0 or more", v);
             o.window = core::IntensityWindow{c, w};
         }},
        {"--tf", [&](auto&, auto& v) {
             core::TransferFunction::fromSpec(v);  // validates now: the error names the file
             o.transferFunction = v;
         }},
        {"--gradients", [&](auto& f, auto& v) {
             o.gradients = choice<GradientSource>(f, v, {{"rgb8", GradientSource::Rgb8},
                                                         {"rgb16f", GradientSource::Rgb16F},
                                                         {"onthefly", GradientSource::OnTheFly}});
         }},
        {"--opacity-correction", [&](auto& f, auto& v) {
             o.opacityCorrection = choice<bool>(f, v, {{"on", true}, {"off", false}});
         }},
        {"--classification", [&](auto& f, auto& v) {
             o.classification = choice<core::Classification>(
                 f, v, {{"post", core::Classification::Post}, {"preintegrated", core::Classification::Preintegrated}});
         }},
        {"--early-exit", [&](auto& f, auto& v) {
             o.earlyExit = number(f, v);
             if (!(o.earlyExit > 0.0 && o.earlyExit <= 1.0))
                 bad(f, "an opacity in (0, 1]", v);
         }},
        {"--projection", [&](auto& f, auto& v) {
             o.projection = choice<Projection>(f, v, {{"perspective", Projection::Perspective},
                                                      {"ortho", Projection::Ortho}});
         }},
        {"--azimuth", [&](auto& f, auto& v) { o.azimuth = number(f, v); }},
        {"--elevation", [&](auto& f, auto& v) { o.elevation = number(f, v); }},
        {"--zoom", [&](auto& f, auto& v) {
             o.zoom = number(f, v);
             if (!(o.zoom > 0.0))
                 bad(f, "a positive number", v);
         }},
        {"--size", [&](auto& f, auto& v) {
             std::smatch m;
             if (!std::regex_match(v, m, std::regex(R"((\d{1,6})x(\d{1,6}))")))
                 bad(f, "WxH", v);
             o.size = {integer(f, m[1].str(), 1, 16384), integer(f, m[2].str(), 1, 16384)};
         }},
        {"--frames", [&](auto& f, auto& v) { o.frames = integer(f, v, 1, 100000); }},
        {"--out", [&](auto& f, auto& v) { o.out = withExtension(f, v, {".png"}); }},
        {"--out-float", [&](auto& f, auto& v) { o.outFloat = withExtension(f, v, {".tif", ".tiff"}); }},
        {"--stats", [&](auto& f, auto& v) { o.stats = withExtension(f, v, {".json"}); }},
        {"--gradient-filter", [&](auto& f, auto& v) {
             o.gradientFilter = choice<GradientFilter>(f, v, {{"central", GradientFilter::CentralDifference},
                                                              {"sobel", GradientFilter::Sobel}});
         }},
        {"--target", [&](auto& f, auto& v) {
             o.target = choice<TargetFormat>(f, v, {{"rgba8", TargetFormat::Rgba8}, {"rgba16f", TargetFormat::Rgba16F},
                                                    {"rgba32f", TargetFormat::Rgba32F}});
         }},
        {"--clip", [&](auto& f, auto& v) {
             double c[6];
             std::size_t start = 0;
             for (int i = 0; i < 6; ++i) {
                 const std::size_t comma = v.find(',', start);
                 if ((i < 5) == (comma == std::string::npos))
                     bad(f, "x0,y0,z0,x1,y1,z1 in [0,1] (normalised box coordinates)", v);
                 c[i] = number(f, v.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
                 start = comma + 1;
             }
             o.clip = {{c[0], c[1], c[2]}, {c[3], c[4], c[5]}};
             for (int i = 0; i < 3; ++i)
                 if (!(o.clip.min[i] >= 0.0 && o.clip.max[i] <= 1.0 && o.clip.min[i] < o.clip.max[i]))
                     bad(f, "0 <= min < max <= 1 on every axis", v);
         }},
        {"--reference-source", [&](auto& f, auto& v) {
             o.analyticReference = choice<bool>(f, v, {{"grid", false}, {"analytic", true}});
         }},
        {"--slice-axis", [&](auto& f, auto& v) { o.sliceAxis = choice<int>(f, v, {{"x", 0}, {"y", 1}, {"z", 2}}); }},
        {"--slice-position", [&](auto& f, auto& v) {
             o.slicePosition = number(f, v);
             if (o.slicePosition < 0.0 || o.slicePosition > 1.0)
                 bad(f, "a position in [0, 1]", v);
         }},
    };
    const std::map<std::string, std::function<void()>> switches{
        {"--lighting", [&] { o.lighting = true; }},
        {"--jitter", [&] { o.jitter = true; }},
        {"--show-gradients", [&] { o.showGradients = true; }},
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string flag = args[i];
        std::optional<std::string> value;
        if (const auto eq = flag.find('='); flag.starts_with("--") && eq != std::string::npos) {
            value = flag.substr(eq + 1);
            flag = flag.substr(0, eq);
        }
        if (o.given.contains(flag))
            throw InputError(flag + ": given twice");
        if (const auto s = switches.find(flag); s != switches.end()) {
            if (value)
                throw InputError(flag + ": takes no value");
            s->second();
        } else if (const auto h = valued.find(flag); h != valued.end()) {
            if (!value) {
                if (i + 1 >= args.size())
                    throw InputError(flag + ": needs a value");
                value = args[++i];
            }
            h->second(flag, *value);
        } else {
            throw InputError(flag.starts_with("-") ? flag + ": unknown flag (see cornrow --help)"
                                                   : "'" + flag + "': unexpected argument (flags start with --)");
        }
        o.given.insert(flag);
    }
    if (o.slices && o.step)
        throw InputError("--slices and --step: give one or the other, not both");
    if (o.compositing == Compositing::Iso && !o.iso)
        throw InputError("--compositing iso: needs --iso VALUE (in data units)");
    if (o.classification == core::Classification::Preintegrated && o.mode != Mode::Slice) {
        if (o.compositing != Compositing::Dvr)
            throw InputError("--classification preintegrated: pre-integration classifies the segments of "
                             "--compositing dvr; MIP and isosurfaces take samples");
        if (!o.opacityCorrection)
            throw InputError("--classification preintegrated with --opacity-correction off: pre-integration "
                             "integrates each segment over its real length, so its opacity is always corrected");
    }
    return o;
}

std::vector<std::string> flagsWithoutEffect(const RenderOptions& o)
{
    std::set<std::string> used{"--volume", "--mode", "--window", "--size", "--frames", "--out",
                               "--out-float", "--stats"};
    if (o.mode == Mode::Slice) {
        used.insert({"--slice-axis", "--slice-position"});
    } else {
        used.insert({"--compositing", "--iso", "--slices", "--step", "--tf", "--lighting",
                     "--gradients", "--gradient-filter", "--show-gradients", "--opacity-correction",
                     "--classification",
                     "--projection", "--azimuth", "--elevation", "--zoom", "--clip", "--target"});
        if (o.mode != Mode::Reference)
            used.insert("--render-scale");
        if (o.mode == Mode::Ray)
            used.insert({"--jitter", "--early-exit"});
        if (o.mode != Mode::Reference)
            used.insert("--empty-space");
        if (o.mode == Mode::Reference) {
            used.insert("--reference-source");
            used.erase("--classification");  // the reference integrates exactly either way
        }
    }
    std::vector<std::string> unused;
    for (const auto& flag : o.given)
        if (!used.contains(flag))
            unused.push_back(flag);
    return unused;
}

}  // namespace cornrow::app
