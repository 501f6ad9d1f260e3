// The `cornrow render` arguments of a frame (app/render_command_line.h), written in the table's
// own flag names so that parseArgs reads them back.

#include "app/render_command_line.h"

#include "core/error.h"
#include "core/scene/transfer_function.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string_view>

namespace cornrow::app {

namespace {

// The --tf value that names exactly these points.
std::string transferSpec(const core::TransferFunction& tf)
{
    const std::string& name = tf.name();
    const auto presets = core::TransferFunction::presetNames();
    if (std::find(presets.begin(), presets.end(), name) != presets.end() &&
        core::samePoints(core::TransferFunction::preset(name).points(), tf.points()) &&
        core::TransferFunction::presetInDataUnits(name) == tf.dataWindow().has_value())
        return name;
    if (name.size() > 5 && name.ends_with(".json"))
        return name;
    throw core::InputError("transfer function '" + name + "': neither a preset's points nor a .json file, so no --tf names it "
                           "(write it to a file first)");
}

std::string gradientSourceName(renderer::GradientSource g)
{
    switch (g) {
    case renderer::GradientSource::Rgb8: return "rgb8";
    case renderer::GradientSource::Rgb16F: return "rgb16f";
    case renderer::GradientSource::OnTheFly: return "onthefly";
    }
    return "?";
}

std::string targetName(core::gl::ColorFormat c)
{
    switch (c) {
    case core::gl::ColorFormat::RGBA32F: return "rgba32f";
    case core::gl::ColorFormat::RGBA16F: return "rgba16f";
    case core::gl::ColorFormat::RGBA8: return "rgba8";
    }
    return "?";
}

}  // namespace

std::string exactNumber(double value)
{
    char text[64];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

std::vector<std::string> renderCommandLine(const FrameOptions& f)
{
    const FrameOptions defaults;
    std::vector<std::string> args;
    // A flag the mode ignores is left out: render would only warn about it.
    const auto add = [&](const std::string& name, std::optional<std::string> value = std::nullopt) {
        const Flag* flag = findFlag(Command::Render, name);
        if (!flag || !flag->usedBy(f.mode))
            return;
        args.push_back(name);
        if (value)
            args.push_back(*value);
    };
    args.insert(args.end(), {"--volume", f.volume, "--mode", std::string(renderer::toString(f.mode))});
    const auto& s = f.scene;
    add("--compositing", toString(s.compositing));
    if (s.iso && s.compositing == core::Compositing::Iso)
        add("--iso", exactNumber(*s.iso));
    // A transfer function in data units brings its window, and render refuses a second one.
    if (s.window && !(f.mode != Mode::Slice && s.transferFunction.dataWindow()))
        add("--window", exactNumber(s.window->centre) + "," + exactNumber(s.window->width));
    if (f.mode != Mode::Slice)
        add("--tf", transferSpec(s.transferFunction));
    if (s.classification != defaults.scene.classification)
        add("--classification", toString(s.classification));
    if (s.opacityCorrection != defaults.scene.opacityCorrection)
        add("--opacity-correction", s.opacityCorrection ? "on" : "off");
    if (s.lighting.enabled)
        add("--lighting");
    const core::Lighting plain;
    if (s.lighting.enabled && (s.lighting.ambient != plain.ambient || s.lighting.diffuse != plain.diffuse ||
                               s.lighting.specular != plain.specular || s.lighting.shininess != plain.shininess))
        add("--shading", exactNumber(s.lighting.ambient) + "," + exactNumber(s.lighting.diffuse) + "," +
                             exactNumber(s.lighting.specular) + "," + exactNumber(s.lighting.shininess));
    if (s.gradientSource != defaults.scene.gradientSource)
        add("--gradients", gradientSourceName(s.gradientSource));
    if (s.gradientFilter != defaults.scene.gradientFilter)
        add("--gradient-filter", s.gradientFilter == gradients::GradientMethod::Sobel ? "sobel" : "central");
    if (s.showGradients)
        add("--show-gradients");
    if (s.clip.min != defaults.scene.clip.min || s.clip.max != defaults.scene.clip.max) {
        std::string clip;
        for (const glm::dvec3& corner : {s.clip.min, s.clip.max})
            for (int i = 0; i < 3; ++i)
                clip += (clip.empty() ? "" : ",") + exactNumber(corner[i]);
        add("--clip", clip);
    }
    const auto& sampling = f.sampling;
    if (sampling.slices)
        add("--slices", std::to_string(*sampling.slices));
    if (sampling.step)
        add("--step", exactNumber(*sampling.step));
    if (sampling.jitter)
        add("--jitter");
    if (sampling.earlyExit != defaults.sampling.earlyExit)
        add("--early-exit", exactNumber(sampling.earlyExit));
    if (sampling.skipEmptySpace != defaults.sampling.skipEmptySpace)
        add("--empty-space", sampling.skipEmptySpace ? "skip" : "sample");
    if (sampling.brickSize)
        add("--brick-size", std::to_string(*sampling.brickSize));
    if (sampling.gpuBudgetMiB)
        add("--gpu-budget", exactNumber(*sampling.gpuBudgetMiB));
    if (sampling.renderScale.automatic || sampling.renderScale.fixed != 1.0)
        add("--render-scale", sampling.renderScale.automatic ? "auto" : exactNumber(sampling.renderScale.fixed));
    if (sampling.referenceSource != defaults.sampling.referenceSource)
        add("--reference-source", "analytic");
    if (sampling.slicePlane != defaults.sampling.slicePlane)
        add("--slice-axis", core::toString(sampling.slicePlane));
    if (sampling.convention != defaults.sampling.convention)
        add("--convention", sampling.convention == core::Convention::Radiological ? "radiological" : "neurological");
    if (sampling.slicePosition != defaults.sampling.slicePosition)
        add("--slice-position", exactNumber(sampling.slicePosition));
    if (f.camera.projection != defaults.camera.projection)
        add("--projection", "ortho");
    add("--view", core::toString(f.camera.view));
    add("--azimuth", exactNumber(f.camera.azimuth));
    add("--elevation", exactNumber(f.camera.elevation));
    add("--zoom", exactNumber(f.camera.zoom));
    if (f.camera.pan != defaults.camera.pan)
        add("--pan", exactNumber(f.camera.pan.x) + "," + exactNumber(f.camera.pan.y));
    args.insert(args.end(), {"--size", std::to_string(f.size.x) + "x" + std::to_string(f.size.y)});
    if (f.target != defaults.target)
        add("--target", targetName(f.target));
    if (f.frames != defaults.frames)
        add("--frames", std::to_string(f.frames));
    return args;
}

std::vector<std::string> unreproducedSettings(const FrameOptions& f)
{
    std::vector<std::string> missing;
    const core::Lighting& l = f.scene.lighting;
    const core::Lighting defaults;
    if (l.enabled && f.scene.compositing != core::Compositing::Mip && f.mode != Mode::Slice) {
        const struct {
            const char* name;
            double value, fallback;
        } terms[] = {{"gradient threshold", l.gradientThreshold, defaults.gradientThreshold}};
        for (const auto& term : terms)
            if (term.value != term.fallback)
                missing.push_back(std::string("lighting ") + term.name + " " + exactNumber(term.value) +
                                  " (no flag yet: render would use " + exactNumber(term.fallback) + ")");
    }
    return missing;
}

std::string shellLine(const std::vector<std::string>& args)
{
    std::string line;
    for (const std::string& a : args) {
        const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](unsigned char c) {
            return std::isalnum(c) || std::string_view("_./:=,+-@%").find(static_cast<char>(c)) != std::string_view::npos;
        });
        std::string quoted = "'";
        for (char c : a)
            quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        line += (line.empty() ? "" : " ") + (plain ? a : quoted + "'");
    }
    return line;
}

}  // namespace cornrow::app
