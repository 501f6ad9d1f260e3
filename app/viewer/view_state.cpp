// The viewer's state (app/viewer/view_state.h): the frames it draws and its JSON file.

#include "app/viewer/view_state.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace cornrow::app::viewer {

using nlohmann::json;

Mode secondMode(const ViewState& state)
{
    if (state.frame.scene.compositing == core::Compositing::Iso)
        return Mode::Ray;  // isosurfaces are the ray caster's
    return state.second.value_or(state.frame.mode == Mode::Ray ? Mode::Axis2D : Mode::Ray);
}

std::string splitRefusal(const ViewState& state)
{
    if (secondMode(state) != state.frame.mode)
        return "";
    if (state.frame.scene.compositing == core::Compositing::Iso)
        return "isosurfaces: only the ray caster draws them, so there is no second mode to compare";
    return "the second mode is the first (" + std::string(renderer::toString(state.frame.mode)) +
           "): choose another to see a difference";
}

bool preintegrationApplies(const FrameOptions& frame)
{
    return frame.scene.classification == core::Classification::Preintegrated &&
           frame.scene.compositing == core::Compositing::Dvr && frame.scene.opacityCorrection;
}

FrameOptions renderedFrame(const ViewState& state, Mode mode, glm::ivec2 size)
{
    FrameOptions f = state.frame;
    f.mode = mode;
    f.size = size;
    // A function in data units brings its window; once the window is moved, its points stand
    // over the moved window instead.
    if (const auto& own = f.scene.transferFunction.dataWindow()) {
        if (f.scene.window && (f.scene.window->centre != own->centre || f.scene.window->width != own->width))
            f.scene.transferFunction = core::TransferFunction(f.scene.transferFunction.points(), f.scene.transferFunction.name() + " (moved)");
        else
            f.scene.window.reset();
    }
    if (!preintegrationApplies(f))
        f.scene.classification = core::Classification::Post;
    if (f.scene.compositing == core::Compositing::Iso && !f.scene.iso && f.scene.window)
        f.scene.iso = f.scene.window->centre;
    f.scene.showGradients = f.scene.showGradients && renderer::isSlicer(mode);
    if (renderer::isSlicer(mode) && f.scene.gradientSource == renderer::GradientSource::OnTheFly)
        f.scene.gradientSource = renderer::GradientSource::Rgb16F;
    return f;
}

void resetCamera(ViewState& state, const ViewState& initial)
{
    state.frame.camera = initial.frame.camera;  // the view, the angles, the zoom and the pan
}

namespace {

template <typename E> const std::vector<std::pair<E, std::string>>& names();

template <> const std::vector<std::pair<Mode, std::string>>& names()
{
    static const std::vector<std::pair<Mode, std::string>> n = [] {
        std::vector<std::pair<Mode, std::string>> list;
        for (Mode m : renderer::kAllModes)
            list.emplace_back(m, std::string(renderer::toString(m)));
        return list;
    }();
    return n;
}
template <> const std::vector<std::pair<core::Compositing, std::string>>& names()
{
    static const std::vector<std::pair<core::Compositing, std::string>> n{
        {core::Compositing::Dvr, "dvr"}, {core::Compositing::Mip, "mip"}, {core::Compositing::Iso, "iso"}};
    return n;
}
template <> const std::vector<std::pair<core::Classification, std::string>>& names()
{
    static const std::vector<std::pair<core::Classification, std::string>> n{
        {core::Classification::Post, "post"}, {core::Classification::Preintegrated, "preintegrated"}};
    return n;
}
template <> const std::vector<std::pair<renderer::GradientSource, std::string>>& names()
{
    static const std::vector<std::pair<renderer::GradientSource, std::string>> n{{renderer::GradientSource::Rgb8, "rgb8"},
                                                                                  {renderer::GradientSource::Rgb16F, "rgb16f"},
                                                                                  {renderer::GradientSource::OnTheFly, "onthefly"}};
    return n;
}
template <> const std::vector<std::pair<gradients::GradientMethod, std::string>>& names()
{
    static const std::vector<std::pair<gradients::GradientMethod, std::string>> n{
        {gradients::GradientMethod::CentralDifference, "central"}, {gradients::GradientMethod::Sobel, "sobel"}};
    return n;
}
template <> const std::vector<std::pair<core::View, std::string>>& names()
{
    static const auto n = [] {
        std::vector<std::pair<core::View, std::string>> views;
        for (const core::View view : core::kAllViews)
            views.emplace_back(view, core::toString(view));
        return views;
    }();
    return n;
}

template <> const std::vector<std::pair<core::Projection, std::string>>& names()
{
    static const std::vector<std::pair<core::Projection, std::string>> n{{core::Projection::Perspective, "perspective"},
                                                                          {core::Projection::Ortho, "ortho"}};
    return n;
}

template <typename E> std::string nameOf(E value)
{
    for (const auto& [v, name] : names<E>())
        if (v == value)
            return name;
    return "?";
}

// Reads the keys of one JSON object into a state, each error naming the file and the key.
class Reader {
public:
    Reader(const json& object, std::string source, std::string path) : object_(object), source_(std::move(source)), path_(std::move(path))
    {
        if (!object_.is_object())
            fail(path_.empty() ? "the file" : path_, "an object");
    }

    bool contains(const char* key) const { return object_.contains(key); }
    bool has(const char* key) const { return object_.contains(key) && !object_[key].is_null(); }
    Reader child(const char* key) const { return Reader(object_[key], source_, where(key)); }

    template <typename F> void read(const char* key, F&& set) const
    {
        if (!has(key))
            return;
        try {
            set(object_[key]);
        } catch (const json::exception&) {
            fail(where(key), "a value of the right type");
        }
    }
    void number(const char* key, double& out) const
    {
        read(key, [&](const json& v) {
            if (!v.is_number())
                fail(where(key), "a number");
            out = v.get<double>();
        });
    }
    void flag(const char* key, bool& out) const
    {
        read(key, [&](const json& v) {
            if (!v.is_boolean())
                fail(where(key), "true or false");
            out = v.get<bool>();
        });
    }
    template <typename E> void choice(const char* key, E& out) const
    {
        read(key, [&](const json& v) {
            std::string list;
            for (const auto& [value, name] : names<E>()) {
                if (v.is_string() && v.get<std::string>() == name) {
                    out = value;
                    return;
                }
                list += (list.empty() ? "" : "|") + name;
            }
            fail(where(key), list);
        });
    }
    std::vector<double> numbers(const char* key, std::size_t count) const
    {
        std::vector<double> out;
        read(key, [&](const json& v) {
            if (!v.is_array() || v.size() != count || !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); }))
                fail(where(key), std::to_string(count) + " numbers");
            for (const json& x : v)
                out.push_back(x.get<double>());
        });
        return out;
    }
    [[noreturn]] void fail(const std::string& key, const std::string& expected) const
    {
        throw core::InputError(source_ + ": view state key '" + key + "': expected " + expected);
    }

private:
    std::string where(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
    const json& object_;
    std::string source_, path_;
};

}  // namespace

std::string viewStateJson(const ViewState& state)
{
    const FrameOptions& f = state.frame;
    const auto& s = f.scene;
    json points = json::array();
    for (const auto& p : s.transferFunction.points())
        points.push_back({p.t, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a});
    json frame{
        {"volume", f.volume},
        {"mode", nameOf(f.mode)},
        {"compositing", nameOf(s.compositing)},
        {"iso", s.iso ? json(*s.iso) : json(nullptr)},
        {"window", s.window ? json{s.window->centre, s.window->width} : json(nullptr)},
        {"transfer_function", {{"name", s.transferFunction.name()}, {"points", points}}},
        {"classification", nameOf(s.classification)},
        {"opacity_correction", s.opacityCorrection},
        {"lighting",
         {{"enabled", s.lighting.enabled},
          {"ambient", s.lighting.ambient},
          {"diffuse", s.lighting.diffuse},
          {"specular", s.lighting.specular},
          {"shininess", s.lighting.shininess},
          {"gradient_threshold", s.lighting.gradientThreshold}}},
        {"gradients", nameOf(s.gradientSource)},
        {"gradient_filter", nameOf(s.gradientFilter)},
        {"show_gradients", s.showGradients},
        {"clip", {s.clip.min.x, s.clip.min.y, s.clip.min.z, s.clip.max.x, s.clip.max.y, s.clip.max.z}},
        {"step", f.sampling.step ? json(*f.sampling.step) : json(nullptr)},
        {"jitter", f.sampling.jitter},
        {"early_exit", f.sampling.earlyExit},
        {"skip_empty_space", f.sampling.skipEmptySpace},
        {"render_scale", f.sampling.renderScale.automatic ? json("auto") : json(f.sampling.renderScale.fixed)},
        {"camera",
         {{"projection", nameOf(f.camera.projection)},
          {"view", nameOf(f.camera.view)},
          {"azimuth", f.camera.azimuth},
          {"elevation", f.camera.elevation},
          {"zoom", f.camera.zoom},
          {"pan", {f.camera.pan.x, f.camera.pan.y}}}},
        {"size", {f.size.x, f.size.y}},
    };
    json viewer{{"split", state.split},
                {"second_mode", state.second ? json(nameOf(*state.second)) : json(nullptr)},
                {"panel_collapsed", state.panelCollapsed},
                {"help", state.help}};
    return json{{"frame", frame}, {"viewer", viewer}}.dump(2) + "\n";
}

ViewState parseViewState(const std::string& text, const std::string& source, const ViewState& base)
{
    json parsed;
    try {
        parsed = json::parse(text);
    } catch (const json::exception& e) {
        throw core::InputError(source + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    ViewState state = base;
    const Reader root(parsed, source, "");
    if (root.has("frame")) {
        const Reader r = root.child("frame");
        FrameOptions& f = state.frame;
        auto& s = f.scene;
        r.read("volume", [&](const json& v) { f.volume = v.get<std::string>(); });
        r.choice("mode", f.mode);
        if (f.mode == Mode::Reference || f.mode == Mode::Slice)
            r.fail("frame.mode", "axis2d|axis3d|view|ray (the viewer's modes)");
        r.choice("compositing", s.compositing);
        if (r.has("iso")) {
            double iso = 0.0;
            r.number("iso", iso);
            s.iso = iso;
        }
        if (const auto w = r.numbers("window", 2); !w.empty()) {
            if (!(w[1] >= 0.0))
                r.fail("frame.window", "[centre, width] with a width of 0 or more");
            s.window = core::IntensityWindow{w[0], w[1]};
        }
        if (r.has("transfer_function")) {
            const Reader tf = r.child("transfer_function");
            std::string name = "view state";
            tf.read("name", [&](const json& v) { name = v.get<std::string>(); });
            std::vector<core::TransferPoint> points;
            tf.read("points", [&](const json& v) {
                for (const json& p : v) {
                    if (!p.is_array() || p.size() != 5 || !std::all_of(p.begin(), p.end(), [](const json& x) { return x.is_number(); }))
                        tf.fail("frame.transfer_function.points", "[[t, r, g, b, a], ...]");
                    points.push_back({p[0].get<double>(), {p[1].get<double>(), p[2].get<double>(), p[3].get<double>(), p[4].get<double>()}});
                }
            });
            try {
                s.transferFunction = core::TransferFunction(points, name);
            } catch (const core::InputError& e) {
                throw core::InputError(source + ": view state key 'frame.transfer_function': " + e.what());
            }
        }
        r.choice("classification", s.classification);
        r.flag("opacity_correction", s.opacityCorrection);
        if (r.has("lighting")) {
            const Reader l = r.child("lighting");
            l.flag("enabled", s.lighting.enabled);
            l.number("ambient", s.lighting.ambient);
            l.number("diffuse", s.lighting.diffuse);
            l.number("specular", s.lighting.specular);
            l.number("shininess", s.lighting.shininess);
            l.number("gradient_threshold", s.lighting.gradientThreshold);
        }
        r.choice("gradients", s.gradientSource);
        r.choice("gradient_filter", s.gradientFilter);
        r.flag("show_gradients", s.showGradients);
        if (const auto c = r.numbers("clip", 6); !c.empty())
            s.clip = {{c[0], c[1], c[2]}, {c[3], c[4], c[5]}};
        if (r.has("step")) {
            double step = 1.0;
            r.number("step", step);
            if (!(step >= 1.0 / 1024 && step <= 64.0))
                r.fail("frame.step", "a step between 1/1024 and 64 voxels");
            f.sampling.step = step;
        }
        r.flag("jitter", f.sampling.jitter);
        r.number("early_exit", f.sampling.earlyExit);
        r.flag("skip_empty_space", f.sampling.skipEmptySpace);
        r.read("render_scale", [&](const json& v) {
            if (v.is_string() && v.get<std::string>() == "auto")
                f.sampling.renderScale = {true, 1.0};
            else if (v.is_number() && v.get<double>() > 0.0 && v.get<double>() <= 1.0)
                f.sampling.renderScale = {false, v.get<double>()};
            else
                r.fail("frame.render_scale", "\"auto\" or a scale in (0, 1]");
        });
        if (r.has("camera")) {
            const Reader c = r.child("camera");
            c.choice("projection", f.camera.projection);
            c.choice("view", f.camera.view);
            c.number("azimuth", f.camera.azimuth);
            c.number("elevation", f.camera.elevation);
            c.number("zoom", f.camera.zoom);
            if (const auto pan = c.numbers("pan", 2); !pan.empty())
                f.camera.pan = {pan[0], pan[1]};
            if (!(f.camera.zoom > 0.0))
                c.fail("frame.camera.zoom", "a positive number");
        }
        if (const auto size = r.numbers("size", 2); !size.empty()) {
            if (!(size[0] >= 1 && size[0] <= 16384 && size[1] >= 1 && size[1] <= 16384))
                r.fail("frame.size", "[width, height], 1..16384 each");
            f.size = {static_cast<int>(size[0]), static_cast<int>(size[1])};
        }
    }
    if (root.has("viewer")) {
        const Reader r = root.child("viewer");
        r.flag("split", state.split);
        if (r.contains("second_mode"))
            state.second.reset();  // null: the default
        if (r.has("second_mode")) {
            Mode second = Mode::Ray;
            r.choice("second_mode", second);
            if (second == Mode::Reference || second == Mode::Slice)
                r.fail("viewer.second_mode", "axis2d|axis3d|view|ray (the viewer's modes)");
            state.second = second;
        }
        r.flag("panel_collapsed", state.panelCollapsed);
        r.flag("help", state.help);
    }
    return state;
}

void writeViewState(const std::filesystem::path& path, const ViewState& state)
{
    const std::string text = viewStateJson(state);
    core::writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << text;
        if (!out.flush())
            throw core::InputError(path.string() + ": cannot write the view state");
    });
}

ViewState readViewState(const std::filesystem::path& path, const ViewState& base)
{
    return parseViewState(core::readTextFile(path, "view state file"), path.string(), base);
}

}  // namespace cornrow::app::viewer
