// The one flag table (app/options.h): each flag's parser, range, default and help, and the
// parsing, warnings, refusals and help texts generated from it.

#include "app/options.h"

#include "app/number_text.h"
#include "core/scene/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <iostream>
#include <sstream>

#ifndef CORNROW_VERSION
#define CORNROW_VERSION "unknown"
#endif

namespace cornrow::app {

using core::InputError;
using core::Setting;

std::string toString(core::Compositing compositing)
{
    switch (compositing) {
    case core::Compositing::Dvr: return "dvr";
    case core::Compositing::Mip: return "mip";
    case core::Compositing::Iso: return "iso";
    }
    return "?";
}

std::string toString(core::Classification classification)
{
    return classification == core::Classification::Preintegrated ? "preintegrated" : "post";
}

bool Flag::takes(Command c) const { return std::find(commands.begin(), commands.end(), c) != commands.end(); }

namespace {

[[noreturn]] void bad(const std::string& flag, const std::string& expected, const std::string& got)
{
    throw InputError(flag + ": expected " + expected + ", got '" + got + "'");
}

// Every number on the command line: a decimal or a fraction such as 1/16.
double number(const std::string& flag, const std::string& text) { return parseNumberOrFraction(flag, text); }

double numberIn(const std::string& flag, const std::string& text, double lo, double hi, const std::string& what)
{
    const double v = number(flag, text);
    if (!(v >= lo && v <= hi))
        bad(flag, what, text);
    return v;
}

int integer(const std::string& flag, const std::string& text, int lo, int hi)
{
    static const std::regex digits(R"(-?\d{1,10})");
    const std::string expected = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!std::regex_match(text, digits))
        bad(flag, expected, text);
    const long long v = std::stoll(text);
    if (v < lo || v > hi)
        bad(flag, expected, text);
    return static_cast<int>(v);
}

template <typename E> E choice(const std::string& flag, const std::string& text,
                               const std::vector<std::pair<std::string, E>>& options)
{
    std::string list;
    for (const auto& [name, value] : options) {
        if (name == text)
            return value;
        list += (list.empty() ? "" : "|") + name;
    }
    bad(flag, list, text);
}

bool onOff(const std::string& flag, const std::string& text) { return choice<bool>(flag, text, {{"on", true}, {"off", false}}); }

std::string withExtension(const std::string& flag, const std::string& path, std::initializer_list<const char*> extensions)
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

std::vector<double> numbers(const std::string& flag, const std::string& text, std::size_t count, const std::string& what)
{
    std::vector<double> values;
    std::size_t start = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t comma = text.find(',', start);
        if ((i + 1 < count) == (comma == std::string::npos))
            bad(flag, what, text);
        values.push_back(number(flag, text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        start = comma + 1;
    }
    return values;
}

// Which modes a flag changes anything for.
bool all(Mode) { return true; }
bool compositing(Mode m) { return renderer::composites(m); }
bool slicers(Mode m) { return renderer::isSlicer(m); }
bool ray(Mode m) { return m == Mode::Ray; }
bool gpuCompositing(Mode m) { return renderer::composites(m) && renderer::onGpu(m); }
bool gpu(Mode m) { return renderer::onGpu(m); }
bool classifying(Mode m) { return renderer::composites(m) && m != Mode::Reference; }  // the reference is exact either way
bool reference(Mode m) { return m == Mode::Reference; }
bool slice(Mode m) { return m == Mode::Slice; }

constexpr auto R = Command::Render;
constexpr auto B = Command::Bench;
constexpr auto V = Command::View;

std::string modeNames(bool viewer = false)
{
    std::string names;
    for (Mode m : renderer::kAllModes)
        if (!viewer || (m != Mode::Reference && m != Mode::Slice))
            names += (names.empty() ? "" : "|") + std::string(renderer::toString(m));
    return names;
}

std::vector<Flag> makeTable()
{
    using S = Setter;
    std::vector<Flag> t;
    // The frame: what is shown.
    t.push_back({"--volume", "", "SPEC", "the volume: a .raw (with a NAME.raw.json sidecar, or named name_WxHxD_TYPE.raw), "
                 ".tif/.tiff, a folder of TIFFs, .nii/.nii.gz, or synthetic:NAME[:key=value,...] (bench: repeat for several; "
                 "cornrow-view: also the positional SPEC)",
                 datasets::kDefaultVolumeSpec, {R, B, V}, true, true, std::nullopt, all,
                 [](auto&, auto& v) -> S { return [v](Options& o) { o.frame.volume = v; }; }});
    t.push_back({"--mode", "--modes", modeNames(), "how the volume is rendered: three texture slicers, the GLSL ray caster, "
                 "the CPU reference in double precision, or one windowed slice (cornrow-view: the first four; bench: the GPU modes)",
                 "view", {R, B, V}, false, false, Setting::Mode, all,
                 [](auto& f, auto& v) -> S {
                     const auto m = renderer::modeNamed(v);
                     if (!m)
                         bad(f, modeNames(), v);
                     return [m](Options& o) { o.frame.mode = *m; };
                 }});
    t.push_back({"--compositing", "", "dvr|mip|iso", "direct volume rendering, maximum intensity projection, or the first "
                 "isosurface crossing (the ray caster and the reference)",
                 "dvr", {R, B, V}, true, false, Setting::Compositing, compositing,
                 [](auto& f, auto& v) -> S {
                     const auto c = choice<core::Compositing>(
                         f, v, {{"dvr", core::Compositing::Dvr}, {"mip", core::Compositing::Mip}, {"iso", core::Compositing::Iso}});
                     return [c](Options& o) { o.frame.scene.compositing = c; };
                 }});
    t.push_back({"--iso", "", "VALUE", "the isosurface's value, in data units", "the window's centre", {R, B, V}, true, false,
                 Setting::Iso, compositing,
                 [](auto& f, auto& v) -> S { const double x = number(f, v); return [x](Options& o) { o.frame.scene.iso = x; }; }});
    t.push_back({"--window", "", "C,W", "the intensity window: centre and width in data units (width 0: a step at C)",
                 "the 0.5th..99.5th percentile of the data (a CT preset: its own)", {R, B, V}, true, true, Setting::Window, all,
                 [](auto& f, auto& v) -> S {
                     const auto cw = numbers(f, v, 2, "C,W (centre and width in data units)");
                     if (cw[1] < 0.0)
                         bad(f, "a width of 0 or more", v);
                     return [w = core::IntensityWindow{cw[0], cw[1]}](Options& o) { o.frame.scene.window = w; };
                 }});
    std::string presets, ctPresets;
    for (const auto& n : core::TransferFunction::presetNames())
        (core::TransferFunction::presetInDataUnits(n) ? ctPresets : presets) +=
            ((core::TransferFunction::presetInDataUnits(n) ? ctPresets : presets).empty() ? "" : " ") + n;
    t.push_back({"--tf", "", "PRESET|FILE.json", "the transfer function, piecewise linear RGBA: a preset over the window (" +
                 presets + "), a CT preset in Hounsfield units with its own window (" + ctPresets + "), or a file {\"points\": "
                 "[[t, r, g, b, a], ...]} with t in [0, 1] over the window, or with \"units\": \"data\" and t in data units; "
                 "opacities hold for one voxel of the smallest spacing",
                 "ramp", {R, B, V}, true, false, Setting::TransferFunction, compositing,
                 [](auto&, auto& v) -> S {
                     // Read once, here: the error names the file, and no later step reads it again.
                     return [tf = core::TransferFunction::fromSpec(v)](Options& o) { o.frame.scene.transferFunction = tf; };
                 }});
    t.push_back({"--classification", "--classifications", "post|preintegrated", "DVR: classify each sample, or each segment "
                 "between two samples from a pre-integrated table (exact across the transfer function)",
                 "post", {R, B, V}, false, false, Setting::Classification, classifying,
                 [](auto& f, auto& v) -> S {
                     const auto c = choice<core::Classification>(
                         f, v, {{"post", core::Classification::Post}, {"preintegrated", core::Classification::Preintegrated}});
                     return [c](Options& o) { o.frame.scene.classification = c; };
                 }});
    t.push_back({"--opacity-correction", "", "on|off", "correct each sample's opacity for its real distance along the ray: "
                 "a' = 1 - (1 - a)^(ds/ds0)",
                 "on", {R, B, V}, true, false, Setting::OpacityCorrection, compositing,
                 [](auto& f, auto& v) -> S { const bool on = onOff(f, v); return [on](Options& o) { o.frame.scene.opacityCorrection = on; }; }});
    t.push_back({"--lighting", "", "", "Blinn-Phong shading from the gradients, a headlight (not for MIP)", "off", {R, B, V},
                 true, false, Setting::Lighting, compositing,
                 [](auto& f, auto& v) -> S { const bool on = onOff(f, v); return [on](Options& o) { o.frame.scene.lighting.enabled = on; }; }});
    t.push_back({"--shading", "", "A,D,S,N", "with --lighting: Blinn-Phong's ambient, diffuse and specular weights, each in "
                 "[0, 1], and the shininess N in [1, 1024]", "0.25,0.7,0.35,32", {R, B, V}, true, true, std::nullopt, compositing,
                 [](auto& f, auto& v) -> S {
                     const auto terms = numbers(f, v, 4, "A,D,S,N (ambient, diffuse, specular, shininess)");
                     for (int i = 0; i < 3; ++i)
                         if (!(terms[static_cast<std::size_t>(i)] >= 0.0 && terms[static_cast<std::size_t>(i)] <= 1.0))
                             bad(f, "weights A, D and S in [0, 1]", v);
                     if (!(terms[3] >= 1.0 && terms[3] <= 1024.0))
                         bad(f, "a shininess N in [1, 1024]", v);
                     return [terms](Options& o) {
                         core::Lighting& l = o.frame.scene.lighting;
                         l.ambient = terms[0];
                         l.diffuse = terms[1];
                         l.specular = terms[2];
                         l.shininess = terms[3];
                     };
                 }});
    t.push_back({"--gradients", "", "rgb8|rgb16f|onthefly", "where shading reads gradients: precomputed textures of 8-bit "
                 "or half-float RGB, or central differences of the scalar texture per sample (the ray caster)",
                 "rgb16f", {R, B, V}, false, false, Setting::GradientSource, compositing,
                 [](auto& f, auto& v) -> S {
                     const auto g = choice<renderer::GradientSource>(f, v, {{"rgb8", renderer::GradientSource::Rgb8},
                                                                            {"rgb16f", renderer::GradientSource::Rgb16F},
                                                                            {"onthefly", renderer::GradientSource::OnTheFly}});
                     return [g](Options& o) { o.frame.scene.gradientSource = g; };
                 }});
    t.push_back({"--gradient-filter", "", "central|sobel", "how the gradient volume is computed from the voxels", "central",
                 {R, B, V}, true, false, std::nullopt, compositing,
                 [](auto& f, auto& v) -> S {
                     const auto m = choice<gradients::GradientMethod>(f, v, {{"central", gradients::GradientMethod::CentralDifference},
                                                                             {"sobel", gradients::GradientMethod::Sobel}});
                     return [m](Options& o) { o.frame.scene.gradientFilter = m; };
                 }});
    t.push_back({"--show-gradients", "", "", "the slicers: colour by the gradient's direction instead of the transfer function",
                 "off", {R, V}, true, false, Setting::ShowGradients, compositing,
                 [](auto& f, auto& v) -> S { const bool on = onOff(f, v); return [on](Options& o) { o.frame.scene.showGradients = on; }; }});
    t.push_back({"--clip", "", "x0,y0,z0,x1,y1,z1", "the clip box in normalised box coordinates [0,1]", "0,0,0,1,1,1", {R, B, V},
                 true, true, std::nullopt, compositing,
                 [](auto& f, auto& v) -> S {
                     const auto c = numbers(f, v, 6, "x0,y0,z0,x1,y1,z1 in [0,1] (normalised box coordinates)");
                     const core::Box clip{{c[0], c[1], c[2]}, {c[3], c[4], c[5]}};
                     for (int i = 0; i < 3; ++i)
                         if (!(clip.min[i] >= 0.0 && clip.max[i] <= 1.0 && clip.min[i] < clip.max[i]))
                             bad(f, "0 <= min < max <= 1 on every axis", v);
                     return [clip](Options& o) { o.frame.scene.clip = clip; };
                 }});
    // The sampling.
    t.push_back({"--slices", "", "N", "the slicers: N planes across the clip box, instead of a step", "one per voxel (step 1)",
                 {R, B}, false, false, Setting::Sampling, slicers,
                 [](auto& f, auto& v) -> S { const int n = integer(f, v, 1, 1 << 16); return [n](Options& o) { o.frame.sampling.slices = n; }; }});
    t.push_back({"--step", "--steps", "S", "voxels of the smallest spacing between planes (slicers) or samples (ray, reference), "
                 "1/1024..64", "1 (axis2d, axis3d: one plane per voxel layer); the reference 1/16", {R, B, V}, false, false, Setting::Sampling, compositing,
                 [](auto& f, auto& v) -> S {
                     const double s = numberIn(f, v, 1.0 / 1024, 64.0, "a step between 1/1024 and 64 voxels");
                     return [s](Options& o) { o.frame.sampling.step = s; };
                 }});
    t.push_back({"--jitter", "", "", "ray: offset each ray's first sample by a per-pixel hash (noise for wood-grain rings)", "off",
                 {R, B, V}, false, false, std::nullopt, ray,
                 [](auto& f, auto& v) -> S { const bool on = onOff(f, v); return [on](Options& o) { o.frame.sampling.jitter = on; }; }});
    t.push_back({"--early-exit", "", "A", "DVR: stop compositing a pixel once its opacity reaches A, in (0, 1] (1: never); "
                 "rays stop, slicers stop drawing planes there (checked every 16 planes)", "0.998", {R, B, V},
                 false, false, std::nullopt, gpuCompositing,
                 [](auto& f, auto& v) -> S {
                     const double a = number(f, v);
                     if (!(a > 0.0 && a <= 1.0))
                         bad(f, "an opacity in (0, 1]", v);
                     return [a](Options& o) { o.frame.sampling.earlyExit = a; };
                 }});
    t.push_back({"--empty-space", "", "skip|sample", "no sample is taken in bricks that cannot show (DVR: the classifier makes them "
                 "transparent; MIP: the window maps them to 0): rays start at the first visible brick, slices are cut to "
                 "the visible bricks; or every sample is taken", "skip", {R, B, V}, false, false, std::nullopt, gpuCompositing,
                 [](auto& f, auto& v) -> S {
                     const bool skip = choice<bool>(f, v, {{"skip", true}, {"sample", false}});
                     return [skip](Options& o) { o.frame.sampling.skipEmptySpace = skip; };
                 }});
    t.push_back({"--brick-size", "--brick-sizes", "N", "bricks of N voxels an edge (2..4096), each its own texture with a "
                 "voxel apron, drawn front to back with the same samples; without it only a volume beyond the texture "
                 "limit or the GPU budget, or lit with a gradient volume beyond the memory, is bricked, at 128 "
                 "(bench: each size after an unbricked baseline)", "whole volume", {R, B, V}, false, false,
                 std::nullopt, gpuCompositing,
                 [](auto& f, auto& v) -> S { const int n = integer(f, v, 2, 4096); return [n](Options& o) { o.frame.sampling.brickSize = n; }; }});
    t.push_back({"--gpu-budget", "", "MiB", "the texture memory bricks may take; a frame whose visible bricks exceed it "
                 "streams them, least recently used out first", "the driver's memory less a quarter, else 2048",
                 {R, B, V}, false, false, std::nullopt, gpuCompositing,
                 [](auto& f, auto& v) -> S {
                     const double m = numberIn(f, v, 1.0 / 16, 1 << 24, "MiB in 1/16..16777216");
                     return [m](Options& o) { o.frame.sampling.gpuBudgetMiB = m; };
                 }});
    t.push_back({"--render-scale", "--render-scales", "S|auto", "draw at S of the resolution, in (0, 1], and upsample (auto: a "
                 "pixel a voxel)", "1", {R, B, V}, false, false, std::nullopt, gpuCompositing,
                 [](auto& f, auto& v) -> S { const auto s = parseRenderScale(f, v); return [s](Options& o) { o.frame.sampling.renderScale = s; }; }});
    t.push_back({"--reference-source", "", "grid|analytic", "the reference: trilinear on the voxels, or the synthetic volume's "
                 "own function", "grid", {R}, false, false, Setting::ReferenceSource, reference,
                 [](auto& f, auto& v) -> S {
                     const auto s = choice<reference::ReferenceSource>(f, v, {{"grid", reference::ReferenceSource::Grid},
                                                                              {"analytic", reference::ReferenceSource::Analytic}});
                     return [s](Options& o) { o.frame.sampling.referenceSource = s; };
                 }});
    t.push_back({"--slice-axis", "", "axial|coronal|sagittal", "--mode slice: the plane, in world (RAS) space; x, y and z name "
                 "the sagittal, coronal and axial planes", "axial", {R}, false, false, std::nullopt, slice,
                 [](auto& f, auto& v) -> S {
                     const auto p = choice<core::SlicePlane>(f, v, {{"axial", core::SlicePlane::Axial}, {"coronal", core::SlicePlane::Coronal},
                                                                    {"sagittal", core::SlicePlane::Sagittal}, {"x", core::SlicePlane::Sagittal},
                                                                    {"y", core::SlicePlane::Coronal}, {"z", core::SlicePlane::Axial}});
                     return [p](Options& o) { o.frame.sampling.slicePlane = p; };
                 }});
    t.push_back({"--slice-position", "", "F", "--mode slice: where along the plane's axis, in [0, 1] from left, posterior or "
                 "inferior", "0.5", {R}, false, false, std::nullopt, slice,
                 [](auto& f, auto& v) -> S {
                     const double p = numberIn(f, v, 0.0, 1.0, "a position in [0, 1]");
                     return [p](Options& o) { o.frame.sampling.slicePosition = p; };
                 }});
    t.push_back({"--convention", "", "radiological|neurological", "--mode slice: the subject's right on the image's left "
                 "(radiological) or right (neurological) in axial and coronal slices", "radiological", {R}, false, false,
                 std::nullopt, slice,
                 [](auto& f, auto& v) -> S {
                     const auto c = choice<core::Convention>(f, v, {{"radiological", core::Convention::Radiological},
                                                                    {"neurological", core::Convention::Neurological}});
                     return [c](Options& o) { o.frame.sampling.convention = c; };
                 }});
    t.push_back({"--labels", "", "", "the orientation letters (R/L, A/P, S/I) at the image's edges", "on for --mode slice, off "
                 "otherwise", {R}, false, false, std::nullopt, all,
                 [](auto& f, auto& v) -> S { const bool on = onOff(f, v); return [on](Options& o) { o.labels = on; }; }});
    // The view.
    t.push_back({"--projection", "", "perspective|ortho", "perspective fits the box at zoom 1; ortho fits the projected box with "
                 "square pixels", "perspective", {R, B, V}, true, false, std::nullopt, compositing,
                 [](auto& f, auto& v) -> S {
                     const auto p = choice<core::Projection>(f, v, {{"perspective", core::Projection::Perspective},
                                                                    {"ortho", core::Projection::Ortho}});
                     return [p](Options& o) { o.frame.camera.projection = p; };
                 }});
    t.push_back({"--view", "", "anterior|posterior|left|right|superior|inferior", "where the camera starts, in world (RAS) "
                 "space: anterior faces the subject, head up; superior looks down from above, anterior up", "anterior",
                 {R, B, V}, true, false, std::nullopt, compositing,
                 [](auto& f, auto& v) -> S {
                     std::vector<std::pair<std::string, core::View>> views;
                     for (const core::View view : core::kAllViews)
                         views.emplace_back(core::toString(view), view);
                     const auto w = choice<core::View>(f, v, views);
                     return [w](Options& o) { o.frame.camera.view = w; };
                 }});
    t.push_back({"--azimuth", "--azimuths", "DEG", "the camera's rotation from the view about the view's up", "0", {R, B, V}, true, false,
                 std::nullopt, compositing,
                 [](auto& f, auto& v) -> S { const double a = number(f, v); return [a](Options& o) { o.frame.camera.azimuth = a; }; }});
    t.push_back({"--elevation", "", "DEG", "the camera's rotation about its right, after the azimuth", "0", {R, B, V}, true, false, std::nullopt,
                 compositing,
                 [](auto& f, auto& v) -> S { const double e = number(f, v); return [e](Options& o) { o.frame.camera.elevation = e; }; }});
    t.push_back({"--zoom", "", "Z", "perspective: the camera at the fitting distance / Z (a large Z goes inside); ortho: the "
                 "image scaled by Z", "1", {R, B, V}, true, false, std::nullopt, compositing,
                 [](auto& f, auto& v) -> S {
                     const double z = number(f, v);
                     if (!(z > 0.0))
                         bad(f, "a positive number", v);
                     return [z](Options& o) { o.frame.camera.zoom = z; };
                 }});
    t.push_back({"--pan", "", "X,Y", "shifts the image by X of its width to the right and Y of its height up", "0,0", {R, V},
                 true, true, std::nullopt, compositing,
                 [](auto& f, auto& v) -> S {
                     const auto xy = numbers(f, v, 2, "X,Y (fractions of the image's width and height)");
                     return [p = glm::dvec2(xy[0], xy[1])](Options& o) { o.frame.camera.pan = p; };
                 }});
    t.push_back({"--size", "", "WxH", "the image (cornrow-view: the window) in pixels, 1..16384 each", "512x512", {R, B, V}, true,
                 false, Setting::Size, all,
                 [](auto& f, auto& v) -> S {
                     std::smatch m;
                     if (!std::regex_match(v, m, std::regex(R"((\d{1,6})x(\d{1,6}))")))
                         bad(f, "WxH", v);
                     const glm::ivec2 size{integer(f, m[1].str(), 1, 16384), integer(f, m[2].str(), 1, 16384)};
                     return [size](Options& o) { o.frame.size = size; };
                 }});
    t.push_back({"--target", "", "rgba32f|rgba16f|rgba8", "the GPU modes' render target", "rgba32f", {R, B}, false, false,
                 std::nullopt, gpu,
                 [](auto& f, auto& v) -> S {
                     const auto c = choice<core::gl::ColorFormat>(f, v, {{"rgba32f", core::gl::ColorFormat::RGBA32F},
                                                                         {"rgba16f", core::gl::ColorFormat::RGBA16F},
                                                                         {"rgba8", core::gl::ColorFormat::RGBA8}});
                     return [c](Options& o) { o.frame.target = c; };
                 }});
    t.push_back({"--frames", "", "N", "timed frames, after one untimed warm-up frame (the reference: N renders, no warm-up)", "1",
                 {R, B}, false, false, std::nullopt, all,
                 [](auto& f, auto& v) -> S { const int n = integer(f, v, 1, 100000); return [n](Options& o) { o.frame.frames = n; }; }});
    // Outputs and the commands' own.
    t.push_back({"--out", "", "FILE.png", "the 8-bit picture (colour over black)", "", {R}, false, false, std::nullopt, all,
                 [](auto& f, auto& v) -> S { const auto p = withExtension(f, v, {".png"}); return [p](Options& o) { o.out = p; }; }});
    t.push_back({"--out-float", "", "FILE.tif", "the composited image as 32-bit float RGBA TIFF (linear, premultiplied)", "", {R},
                 false, false, std::nullopt, all,
                 [](auto& f, auto& v) -> S { const auto p = withExtension(f, v, {".tif", ".tiff"}); return [p](Options& o) { o.outFloat = p; }; }});
    t.push_back({"--stats", "", "FILE.json", "frame times, planes, distances, GL renderer; the reference's own error", "", {R},
                 false, false, std::nullopt, all,
                 [](auto& f, auto& v) -> S { const auto p = withExtension(f, v, {".json"}); return [p](Options& o) { o.stats = p; }; }});
    t.push_back({"--out", "", "DIR", "bench: the folder for results.csv, results.json, REPORT.md, error_vs_time.png (with "
                 "--brick-sizes also time_vs_bricks.png) and the reference cache", "", {B}, false, false, std::nullopt, all,
                 [](auto&, auto& v) -> S { return [v](Options& o) { o.benchOut = v; }; }});
    t.push_back({"--reference-step", "", "S", "bench: the reference's step in voxels, 1/256..1", "1/16", {B}, false, false,
                 std::nullopt, all,
                 [](auto& f, auto& v) -> S {
                     const double s = numberIn(f, v, 1.0 / 256, 1.0, "a step between 1/256 and 1 voxel");
                     return [s](Options& o) { o.referenceStep = s; };
                 }});
    t.push_back({"--images", "", "", "bench: also write each row's image as DIR/images/ROW.tif (float RGBA)", "off", {B}, false,
                 false, std::nullopt, all,
                 [](auto& f, auto& v) -> S { const bool on = onOff(f, v); return [on](Options& o) { o.benchImages = on; }; }});
    t.push_back({"--screenshot-dir", "", "DIR", "cornrow-view: where S (the frame) and W (the whole window) write numbered "
                 "PNGs, and C the copied command's image and transfer function; the panel's files start there", ".", {V},
                 false, false,
                 std::nullopt, all,
                 [](auto& f, auto& v) -> S {
                     std::error_code error;  // a name too long or unreadable is not a folder either
                     if (!std::filesystem::is_directory(v, error))
                         throw InputError(f + ": '" + v + "' is not a folder" + (error ? " (" + error.message() + ")" : ""));
                     return [v](Options& o) { o.screenshotDir = v; };
                 }});
    for (Flag& f : t) {
        f.single = f.name == "--frames" || f.name == "--reference-step" || f.name == "--images" || f.name == "--gpu-budget" ||
                   (f.name == "--out" && f.syntax == "DIR");
        f.benchDefault = f.name == "--mode" ? "axis2d,axis3d,view,ray" : f.name == "--step" ? "2,1,0.5"
                         : f.name == "--azimuth" ? "0,22.5,45" : "";
    }
    return t;
}

// The list items of one bench value: comma-separated, unless the value holds commas itself.
std::vector<std::string> listItems(const Flag& flag, const std::string& name, const std::string& text)
{
    if (flag.compound)
        return {text};
    std::vector<std::string> items;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');)
        if (!item.empty())
            items.push_back(item);
    if (items.empty())
        throw InputError(name + ": expected a comma-separated list, got '" + text + "'");
    return items;
}

// `text` in lines of at most `width` columns, each starting with `indent`.
std::string wrapped(const std::string& text, const std::string& indent, std::size_t width)
{
    std::string out, line;
    std::istringstream words(text);
    for (std::string word; words >> word;) {
        if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
            out += indent + line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
    }
    return line.empty() ? out : out + indent + line + "\n";
}

// Markdown table cells: a | is a column break unless escaped.
std::string escapePipes(std::string text)
{
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2)
        text.replace(at, 1, "\\|");
    return text;
}

// A flag's parser, its errors led by the flag's name (the library's own, such as an unknown
// preset, name only the value).
Setter parseNamed(const Flag& flag, const std::string& name, const std::string& value)
{
    try {
        return flag.parse(name, value);
    } catch (const InputError& e) {
        const std::string message = e.what();
        if (message.starts_with(name))
            throw;
        throw InputError(name + ": " + message);
    }
}

std::string commandName(Command c) { return c == Command::Render ? "render" : c == Command::Bench ? "bench" : "cornrow-view"; }

}  // namespace

const std::vector<Flag>& flagTable()
{
    static const std::vector<Flag> table = makeTable();
    return table;
}

const Flag* findFlag(Command command, const std::string& name)
{
    for (const Flag& f : flagTable())
        if (f.takes(command) && (f.name == name || (command == Command::Bench && !f.benchName.empty() && f.benchName == name)))
            return &f;
    return nullptr;
}

ParsedArgs parseArgs(Command command, const std::vector<std::string>& args)
{
    ParsedArgs p;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string name = args[i];
        if (name == "--help" || name == "-h") {
            p.help = true;
            continue;
        }
        if (name == "--version") {
            p.version = true;
            continue;
        }
        std::optional<std::string> value;
        if (const auto eq = name.find('='); name.starts_with("--") && eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (!name.starts_with("-")) {
            if (command != Command::View)
                throw InputError("'" + name + "': unexpected argument (flags start with --)");
            p.positional.push_back(name);
            continue;
        }
        const Flag* flag = findFlag(command, name);
        if (!flag)
            throw InputError(name + ": unknown flag for " + commandName(command) + " (see --help)");
        const bool list = command == Command::Bench && !flag->single;
        if (!list && p.given.contains(flag->name))
            throw InputError(name + ": given twice");
        if (!value) {
            if (flag->isSwitch()) {
                // A switch: bare means on; "on" or "off" may follow (bench: a list of them).
                static const std::regex onOffList("(on|off)(,(on|off))*");
                const bool valueFollows = i + 1 < args.size() && (list ? std::regex_match(args[i + 1], onOffList)
                                                                       : args[i + 1] == "on" || args[i + 1] == "off");
                value = valueFollows ? args[++i] : "on";
            } else {
                if (i + 1 >= args.size())
                    throw InputError(name + ": needs a value");
                value = args[++i];
            }
        }
        if (list) {
            auto values = std::find_if(p.lists.begin(), p.lists.end(), [&](const auto& l) { return l.first == flag; });
            if (values == p.lists.end()) {
                p.lists.emplace_back(flag, std::vector<ParsedArgs::Value>{});
                values = p.lists.end() - 1;
            }
            for (const auto& item : listItems(*flag, name, *value))
                values->second.push_back({item, parseNamed(*flag, name, item)});
        } else {
            parseNamed(*flag, name, *value)(p.options);  // render, view, and bench's single flags
            p.text[flag->name] = *value;
        }
        p.given.insert(flag->name);
    }
    return p;
}

std::vector<std::string> flagsWithoutEffect(const ParsedArgs& parsed, Mode mode)
{
    std::vector<std::string> unused;
    for (const Flag& f : flagTable())
        if (parsed.given.contains(f.name) && !f.usedBy(mode))
            unused.push_back(f.name);
    return unused;
}

std::string describeRefusal(const core::SceneError& error, const ParsedArgs& parsed)
{
    std::string flags;
    for (const Setting s : error.settings())
        for (const Flag& f : flagTable())
            if (f.setting == s && (parsed.given.contains(f.name) || f.name == "--mode")) {
                const auto given = parsed.text.find(f.name);
                const std::string value = given != parsed.text.end() ? given->second : f.defaultText;
                flags += (flags.empty() ? "" : " with ") + f.name + (f.isSwitch() && value == "on" ? "" : " " + value);
                break;
            }
    return (flags.empty() ? std::string() : flags + ": ") + error.what();
}

std::string helpText(Command command)
{
    std::ostringstream s;
    if (command == Command::Render)
        s << "usage: cornrow render [FLAGS]\n\n" << wrapped("Renders one frame headless into PNG, float TIFF and stats JSON.", "", 100);
    else if (command == Command::Bench)
        s << "usage: cornrow bench --out DIR [FLAGS]\n\n"
          << wrapped("Frame time and error against the CPU reference for every combination of the values given. Each lever "
                     "takes a comma list or is repeated; a value with commas of its own (--window, --clip, --volume) is one "
                     "item, so repeat the flag. Slicers take --slices when given, else --steps; a combination a mode cannot "
                     "render is refused and listed.", "", 100);
    else
        s << "usage: cornrow-view [SPEC] [FLAGS]\n\n" << wrapped("The desktop viewer, opened on the frame the flags describe.", "", 100);
    s << "\nflags (switches take no value, or on|off):\n";
    for (const Flag& f : flagTable()) {
        if (!f.takes(command))
            continue;
        std::string name = f.name;
        if (command == Command::Bench && !f.benchName.empty())
            name = f.benchName + " (or " + f.name + ")";
        const bool list = command == Command::Bench && !f.single;
        const std::string more = !list ? "" : f.compound ? " (repeatable)" : ",...";
        const std::string syntax = f.isSwitch() ? (list ? " [on|off,...]" : "") : " " + f.syntax + more;
        std::string text = f.help;
        if (command == Command::Bench && !f.benchDefault.empty())
            text += " (default " + f.benchDefault + ")";
        else if (!f.defaultText.empty())
            text += " (default " + f.defaultText + ")";
        s << "  " << name << syntax << "\n" << wrapped(text, "      ", 100);
    }
    s << "\nexit codes: 0 success, 2 bad input or usage, 1 internal error\n";
    return s.str();
}

std::string flagTableMarkdown()
{
    std::ostringstream s;
    s << "| flag | value | default | render | bench | view | meaning |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const Flag& f : flagTable()) {
        const auto mark = [&](Command c) { return f.takes(c) ? "yes" : ""; };
        const std::string syntax = f.isSwitch() ? "on|off" : f.syntax;
        s << "| `" << f.name << "`" << (f.benchName.empty() ? "" : " (bench: `" + f.benchName + "`)") << " | " << escapePipes(syntax) << " | "
          << f.defaultText << (f.benchDefault.empty() ? "" : "; bench: " + f.benchDefault) << " | " << mark(Command::Render) << " | " << mark(Command::Bench) << " | " << mark(Command::View)
          << " | " << escapePipes(f.help) << " |\n";
    }
    return s.str();
}

std::string versionText() { return std::string("cornrow ") + CORNROW_VERSION + "\n"; }

bool answeredHelp(const ParsedArgs& parsed, Command command)
{
    if (parsed.help || parsed.version)
        std::cout << (parsed.help ? helpText(command) : versionText());
    return parsed.help || parsed.version;
}

}  // namespace cornrow::app
