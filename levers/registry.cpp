// Every lever, declared once: its words (Declaration), its codec, its field. A lever added later
// is one entry here plus the code that uses its field.

#include "levers/registry.h"

#include "levers/codecs.h"

#include <algorithm>

namespace cornrow::levers {

namespace {

using core::Setting;

// Which modes a lever changes anything for.
bool all(Mode) { return true; }
bool compositing(Mode m) { return renderer::composites(m); }
bool slicers(Mode m) { return renderer::isSlicer(m); }
bool ray(Mode m) { return m == Mode::Ray; }
bool gpuCompositing(Mode m) { return renderer::compositesOnGpu(m); }
bool gpu(Mode m) { return renderer::onGpu(m); }
bool classifying(Mode m) { return renderer::composites(m) && m != Mode::Reference; }  // the reference is exact either way
bool reference(Mode m) { return m == Mode::Reference; }
bool slice(Mode m) { return m == Mode::Slice; }

constexpr auto R = Command::Render;
constexpr auto B = Command::Bench;
constexpr auto V = Command::View;

template <typename Modes> std::vector<std::pair<std::string, Mode>> modeNames(const Modes& modes)
{
    std::vector<std::pair<std::string, Mode>> names;
    for (Mode m : modes)
        names.emplace_back(renderer::toString(m), m);
    return names;
}

std::vector<std::string> gpuModeNames()
{
    std::vector<std::string> names;
    for (const auto& [name, mode] : modeNames(renderer::kGpuVolumeModes))
        names.push_back(name);
    return names;
}

std::string presetList(bool dataUnits)
{
    std::string list;
    for (const auto& n : core::TransferFunction::presetNames())
        if (core::TransferFunction::presetInDataUnits(n) == dataUnits)
            list += (list.empty() ? "" : " ") + n;
    return list;
}

// The four terms of Blinn-Phong as one value.
Field<std::vector<double>> shadingTerms()
{
    return {[](const Options& o) {
                const core::Lighting& l = o.frame.scene.lighting;
                return std::vector<double>{l.ambient, l.diffuse, l.specular, l.shininess};
            },
            [](Options& o, std::vector<double> t) {
                core::Lighting& l = o.frame.scene.lighting;
                l.ambient = t[0];
                l.diffuse = t[1];
                l.specular = t[2];
                l.shininess = t[3];
            }};
}

void addScene(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--volume", .help = "the volume: a .raw (with a NAME.raw.json sidecar, or named "
                               "name_WxHxD_TYPE.raw), .tif/.tiff, a folder of TIFFs, .nii/.nii.gz (NIfTI-1 or 2, or a .hdr/.img pair), "
                               ".nrrd/.nhdr, .mha/.mhd, a DICOM series (its folder or one of its files), or synthetic:NAME[:key=value,...] "
                               "(bench: repeat for several; cornrow-view: also the positional SPEC)",
                               .defaultText = datasets::kDefaultVolumeSpec, .commands = {R, B, V}, .usedBy = all,
                               .picture = true, .copy = Copy::Always, .example = "synthetic:sphere:n=16",
                               .ownCommas = true},  // synthetic:NAME:key=value,...: bench takes it repeated
                   text("SPEC"), ref([](Options& o) -> auto& { return o.frame.volume; }));
    r.emplace_back(Declaration{.name = "--frame", .help = "the volume of a 4D NIfTI (fMRI, diffusion) to render, from 0; "
                               "`cornrow info` lists them",
                               .defaultText = "0", .commands = {R, B, V}, .usedBy = all, .picture = true, .single = true,
                               .example = "2"},
                   optional(integer("N", 0, (1 << 30))), ref([](Options& o) -> auto& { return o.frame.volumeFrame; }));
    r.emplace_back(Declaration{.name = "--mode", .benchName = "--modes", .help = "how the volume is rendered: three texture "
                               "slicers, the GLSL ray caster, the CPU reference in double precision, or one windowed slice "
                               "(cornrow-view and bench: the first four)",
                               .defaultText = "view", .commands = {R, B, V}, .usedBy = all, .copy = Copy::Always,
                               .setting = Setting::Mode, .benchDefault = "axis2d,axis3d,view,ray", .example = "ray",
                               .onlyChoices = {{B, gpuModeNames()}, {V, gpuModeNames()}}},
                   choice(modeNames(renderer::kAllModes)), ref([](Options& o) -> auto& { return o.frame.mode; }));
    r.emplace_back(Declaration{.name = "--compositing", .help = "direct volume rendering, maximum intensity projection, or "
                               "the first isosurface crossing (the ray caster and the reference)",
                               .defaultText = "dvr", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .copy = Copy::Always, .setting = Setting::Compositing, .example = "mip"},
                   choice<core::Compositing>({{"dvr", core::Compositing::Dvr}, {"mip", core::Compositing::Mip},
                                              {"iso", core::Compositing::Iso}}),
                   ref([](Options& o) -> auto& { return o.frame.scene.compositing; }));
    r.emplace_back(Declaration{.name = "--iso", .help = "the isosurface's value, in data units", .defaultText = "the window's centre",
                               .commands = {R, B, V}, .usedBy = compositing, .picture = true, .setting = Setting::Iso,
                               .example = "0.25"},
                   optional(number("VALUE", -kFloatMax, kFloatMax, "a value within float's range (3.4e38)")),
                   ref([](Options& o) -> auto& { return o.frame.scene.iso; }));
    r.emplace_back(Declaration{.name = "--window", .help = "the intensity window: centre and width in data units (width 0: a step at C)",
                               .defaultText = "the 0.5th..99.5th percentile of the data (a CT preset: its own)",
                               .commands = {R, B, V}, .usedBy = all, .picture = true, .setting = Setting::Window,
                               .example = "0.5,0.25"},
                   optional(window()), ref([](Options& o) -> auto& { return o.frame.scene.window; }));
    r.emplace_back(Declaration{.name = "--tf", .help = "the transfer function, piecewise linear RGBA: a preset over the window (" +
                               presetList(false) + "), a CT preset in Hounsfield units with its own window (" + presetList(true) +
                               "), or a file {\"points\": [[t, r, g, b, a], ...]} with t in [0, 1] over the window, or with "
                               "\"units\": \"data\" and t in data units; opacities hold for one voxel of the smallest spacing",
                               .defaultText = "ramp", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .copy = Copy::Always, .setting = Setting::TransferFunction, .example = "mid-band"},
                   transferFunction("PRESET|FILE.json"), ref([](Options& o) -> auto& { return o.frame.scene.transferFunction; }));
    r.emplace_back(Declaration{.name = "--classification", .benchName = "--classifications", .help = "DVR: classify each "
                               "sample, or each segment between two samples from a pre-integrated table (exact across the "
                               "transfer function)",
                               .defaultText = "post", .commands = {R, B, V}, .usedBy = classifying,
                               .setting = Setting::Classification, .example = "preintegrated"},
                   choice<core::Classification>({{"post", core::Classification::Post},
                                                 {"preintegrated", core::Classification::Preintegrated}}),
                   ref([](Options& o) -> auto& { return o.frame.scene.classification; }));
    r.emplace_back(Declaration{.name = "--filter", .benchName = "--filters", .help = "how the GPU modes interpolate the "
                               "scalar between voxels: the texture unit (8-bit weights), exactly (float weights; "
                               "pre-integrated segments cut at the planes of voxel centres and following the field's "
                               "bow), or auto: exact where one 1/256 of the texture's range changes the classification "
                               "by more than 0.05 (the frame's stats say which and why)",
                               .defaultText = "auto", .commands = {R, B, V}, .usedBy = classifying,
                               .example = "exact"},
                   choice<core::Filter>({{"auto", core::Filter::Auto}, {"hardware", core::Filter::Hardware},
                                         {"exact", core::Filter::Exact}}),
                   ref([](Options& o) -> auto& { return o.frame.scene.filter; }));
    r.emplace_back(Declaration{.name = "--opacity-correction", .help = "correct each sample's opacity for its real distance "
                               "along the ray: a' = 1 - (1 - a)^(ds/ds0)",
                               .defaultText = "on", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .setting = Setting::OpacityCorrection, .example = "off"},
                   twoNames("on", "off"), ref([](Options& o) -> auto& { return o.frame.scene.opacityCorrection; }));
}

bool composited(Mode m) { return renderer::composites(m) || m == Mode::Slice; }

void addLabels(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--labelmap", .help = "a label volume (an atlas, a segmentation: whole numbers, 0 the "
                               "background) on its own grid, placed by its own orientation; any format --volume takes. "
                               "Default: the volume itself where it says it holds labels (NIfTI intent label); none: no "
                               "label layer",
                               .defaultText = "none (the volume's own labels where it holds them)", .commands = {R, B, V},
                               .usedBy = composited, .picture = true, .setting = Setting::Labels, .single = true,
                               .example = "synthetic:sphere:n=16", .ownCommas = true},
                   optional(text("FILE|none")), ref([](Options& o) -> auto& { return o.frame.labelmap; }));
    r.emplace_back(Declaration{.name = "--lut", .help = "the label volume's colour table: MRIcron .lut (768 bytes) with its "
                               ".txt names, FSL, FreeSurfer / 3D Slicer or ITK-SNAP text, or JSON {\"labels\": [{\"id\", "
                               "\"name\", \"colour\", \"opacity\"}]}",
                               .defaultText = "found beside the label volume (aal.nii.gz: aal.nii.lut, aal.nii.txt), else a "
                               "colour per id",
                               .commands = {R, B, V}, .usedBy = composited, .picture = true, .single = true,
                               .example = "labels.txt"},
                   optional(text("FILE")), ref([](Options& o) -> auto& { return o.frame.labelTable; }));
    r.emplace_back(Declaration{.name = "--show-labels", .help = "the labels shown: ids, names and shell patterns, comma "
                               "separated ('Cerebelum*,Vermis*'); * all; !ITEM hides again ('*,!Vermis*')",
                               .defaultText = "*", .commands = {R, B, V}, .usedBy = composited, .picture = true,
                               .setting = Setting::LabelSelection, .example = "1", .ownCommas = true},
                   text("LIST"), ref([](Options& o) -> auto& { return o.frame.scene.labels.show; }));
    r.emplace_back(Declaration{.name = "--label-style", .help = "surface: the shown regions as lit surfaces (smooth, from "
                               "their interpolated indicator) within the intensity; tint: the intensity's transfer "
                               "function coloured by region; mask: the intensity's transfer function only within the shown regions",
                               .defaultText = "surface", .commands = {R, B, V}, .usedBy = composited, .picture = true,
                               .example = "tint"},
                   choice<core::LabelStyle>({{"surface", core::LabelStyle::Surface}, {"tint", core::LabelStyle::Tint},
                                             {"mask", core::LabelStyle::Mask}}),
                   ref([](Options& o) -> auto& { return o.frame.scene.labels.style; }));
    r.emplace_back(Declaration{.name = "--label-opacity", .help = "per-label opacities over the table's: NAME=A, comma "
                               "separated, NAME an id, name or pattern ('Cerebelum*=0.5')",
                               .defaultText = "the table's", .commands = {R, B, V}, .usedBy = composited, .picture = true,
                               .setting = Setting::LabelOpacity, .example = "1=0.5", .ownCommas = true},
                   text("NAME=A,..."), ref([](Options& o) -> auto& { return o.frame.scene.labels.opacity; }));
    r.emplace_back(Declaration{.name = "--label-context", .help = "--label-style surface: the intensity around the regions, "
                               "its transfer function's opacity times F in [0, 1]",
                               .defaultText = "0.02", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .example = "0.5"},
                   number("F", 0.0, 1.0, "a fraction in [0, 1]", {{"context", 0.0, 1.0}}),
                   ref([](Options& o) -> auto& { return o.frame.scene.labels.context; }));
}

// The field of overlay i's settings that `access` names.
template <typename T, typename F> Indexed<T> overlayField(F access)
{
    return {[](const Options& o) { return o.frame.overlays.size(); },
            [access](const Options& o, std::size_t i) { return access(const_cast<Options&>(o).frame.scene.overlays[i]); },
            [access](Options& o, std::size_t i, T v) { access(o.frame.scene.overlays[i]) = std::move(v); }, {},
            [access] {
                renderer::OverlaySettings defaults;
                return T(access(defaults));
            }()};
}

void addLayers(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--overlay", .help = "a further volume drawn with this one, on its own grid placed by "
                               "its own orientation (a 2 mm map over a 1 mm T1), classified by its own window and transfer "
                               "function and combined per sample by --overlay-op (--mode slice: painted over the grey by its "
                               "opacity, a mask keeping the grey where it passes); repeat for several (up to 8), each "
                               "followed by its own --overlay-* flags; any format --volume takes",
                               .defaultText = "none", .commands = {R, B, V}, .usedBy = composited, .picture = true,
                               .copy = Copy::Always, .setting = Setting::Overlays, .example = "synthetic:sphere:n=8",
                               .ownCommas = true},
                   text("FILE"),
                   Indexed<std::string>{[](const Options& o) { return o.frame.overlays.size(); },
                                        [](const Options& o, std::size_t i) { return o.frame.overlays[i]; },
                                        [](Options& o, std::size_t i, std::string v) { o.frame.overlays[i] = std::move(v); },
                                        [](Options& o, std::size_t n) {
                                            o.frame.overlays.resize(n);
                                            o.frame.scene.overlays.resize(n);
                                        }});
    const auto after = [](Declaration d) {
        d.after = "--overlay";
        d.commands = {R, B, V};
        d.usedBy = composited;
        d.picture = true;
        d.setting = Setting::Overlays;
        return d;
    };
    r.emplace_back(after({.name = "--overlay-window", .help = "the overlay given before it: its window, centre and width in its "
                          "data units", .defaultText = "the 0.5th..99.5th percentile of the overlay", .example = "0.5,0.25"}),
                   optional(window()), overlayField<std::optional<core::IntensityWindow>>([](auto& s) -> auto& { return s.window; }));
    r.emplace_back(after({.name = "--overlay-tf", .help = "the overlay given before it: its transfer function (as --tf; heat: "
                          "clear at the window's floor, red to yellow)", .defaultText = "heat", .example = "ramp"}),
                   transferFunction("PRESET|FILE.json"),
                   overlayField<core::TransferFunction>([](auto& s) -> auto& { return s.transferFunction; }));
    r.emplace_back(after({.name = "--overlay-op", .help = "how the overlay given before it combines with what is below it, per "
                          "sample: mix (emission-absorption: extinctions add, colours weighted by extinction), max (the "
                          "larger, per premultiplied component), mask (what is below only where the overlay reaches "
                          "--overlay-threshold), sum (plus --overlay-weight times the overlay), over (the overlay over it)",
                          .defaultText = "mix", .example = "max"}),
                   choice<core::OverlayOperator>({{"mix", core::OverlayOperator::Mix}, {"max", core::OverlayOperator::Max},
                                                  {"mask", core::OverlayOperator::Mask}, {"sum", core::OverlayOperator::Sum},
                                                  {"over", core::OverlayOperator::Over}}),
                   overlayField<core::OverlayOperator>([](auto& s) -> auto& { return s.op; }));
    r.emplace_back(after({.name = "--overlay-threshold", .help = "--overlay-op mask: the overlay's value (its data units) a "
                          "sample must reach to be kept", .defaultText = "the overlay window's centre", .example = "0.25"}),
                   optional(number("VALUE", -kFloatMax, kFloatMax, "a value within float's range (3.4e38)")),
                   overlayField<std::optional<double>>([](auto& s) -> auto& { return s.threshold; }));
    r.emplace_back(after({.name = "--overlay-weight", .help = "--overlay-op sum: the overlay's weight", .defaultText = "1",
                          .example = "0.5"}),
                   number("W", 0.0, 16.0, "a weight in [0, 16]", {{"weight", 0.0, 4.0}}),
                   overlayField<double>([](auto& s) -> auto& { return s.weight; }));
    r.emplace_back(after({.name = "--overlay-visible", .help = "the overlay given before it is drawn (off: loaded but left out "
                          "of the frame, as the viewer's layer list hides it)", .defaultText = "on", .example = "off"}),
                   onOff(), overlayField<bool>([](auto& s) -> auto& { return s.visible; }));
    r.emplace_back(Declaration{.name = "--tf2d", .help = "DVR: a transfer function over the windowed value t and the gradient "
                               "magnitude g (over its largest), both in [0, 1], in place of --tf: a file or inline JSON "
                               "{\"boxes\": [{\"t\": [t0, t1], \"g\": [g0, g1], \"rgba\": [r, g, b, a], \"soft\": s}, ...]} (s in [0, 1]: "
                               "the share of each box's width over which its weight falls to 0 at the edges); opacities hold "
                               "for one voxel of the smallest spacing",
                               .defaultText = "none (--tf)", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .setting = Setting::TransferFunction2D,
                               .example = R"({"boxes": [{"t": [0.3, 0.9], "g": [0.2, 1], "rgba": [1, 0.9, 0.8, 0.6], "soft": 0.5}]})",
                               .ownCommas = true},
                   optional(transferFunction2D("FILE.json|JSON")),
                   ref([](Options& o) -> auto& { return o.frame.scene.transferFunction2D; }));
    r.emplace_back(Declaration{.name = "--gradient-opacity", .help = "DVR: each sample's opacity times its gradient magnitude "
                               "over the largest (Levoy 1988): boundaries kept, homogeneous tissue cleared",
                               .defaultText = "off", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .setting = Setting::GradientOpacity, .example = "on"},
                   onOff(), ref([](Options& o) -> auto& { return o.frame.scene.gradientOpacity; }));
}

void addShading(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--lighting", .help = "Blinn-Phong shading from the gradients, a headlight (not for MIP)",
                               .defaultText = "off", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .setting = Setting::Lighting, .example = "on"},
                   onOff(), ref([](Options& o) -> auto& { return o.frame.scene.lighting.enabled; }));
    r.emplace_back(Declaration{.name = "--shading", .help = "with --lighting: Blinn-Phong's ambient, diffuse and specular "
                               "weights, each in [0, 1], and the shininess N in [1, 1024]",
                               .defaultText = "0.25,0.7,0.35,32", .commands = {R, B, V}, .usedBy = compositing,
                               .picture = true, .example = "0.5,0.5,0.5,8"},
                   numbers("A,D,S,N", 4, "A,D,S,N (ambient, diffuse, specular, shininess)",
                           [](const std::string& flag, const std::string& t, const std::vector<double>& terms) {
                               for (std::size_t i = 0; i < 3; ++i)
                                   if (!(terms[i] >= 0.0 && terms[i] <= 1.0))
                                       refuse(flag, "weights A, D and S in [0, 1]", t);
                               if (!(terms[3] >= 1.0 && terms[3] <= 1024.0))
                                   refuse(flag, "a shininess N in [1, 1024]", t);
                           },
                           {{"ambient", 0.0, 1.0}, {"diffuse", 0.0, 1.0}, {"specular", 0.0, 1.0}, {"shininess", 1.0, 128.0, true}}),
                   shadingTerms());
    r.emplace_back(Declaration{.name = "--gradient-threshold", .help = "with --lighting: a sample whose gradient is shorter "
                               "than this fraction of the volume's longest stays unlit (its classified colour), in [0, 1]",
                               .defaultText = "0.02", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .example = "0.05"},
                   number("F", 0.0, 1.0, "a fraction in [0, 1]"),
                   ref([](Options& o) -> auto& { return o.frame.scene.lighting.gradientThreshold; }));
    r.emplace_back(Declaration{.name = "--gradients", .help = "where shading reads gradients: precomputed textures of 8-bit "
                               "or half-float RGB, or central differences of the scalar texture per sample (the ray caster)",
                               .defaultText = "rgb16f", .commands = {R, B, V}, .usedBy = compositing,
                               .setting = Setting::GradientSource, .example = "rgb8"},
                   choice<renderer::GradientSource>({{"rgb8", renderer::GradientSource::Rgb8},
                                                     {"rgb16f", renderer::GradientSource::Rgb16F},
                                                     {"onthefly", renderer::GradientSource::OnTheFly}}),
                   ref([](Options& o) -> auto& { return o.frame.scene.gradientSource; }));
    r.emplace_back(Declaration{.name = "--gradient-filter", .help = "how the gradient volume is computed from the voxels",
                               .defaultText = "central", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .example = "sobel"},
                   choice<gradients::GradientMethod>({{"central", gradients::GradientMethod::CentralDifference},
                                                      {"sobel", gradients::GradientMethod::Sobel}}),
                   ref([](Options& o) -> auto& { return o.frame.scene.gradientFilter; }));
    r.emplace_back(Declaration{.name = "--show-gradients", .help = "the slicers: colour by the gradient's direction instead "
                               "of the transfer function",
                               .defaultText = "off", .commands = {R, V}, .usedBy = compositing, .picture = true,
                               .setting = Setting::ShowGradients, .example = "on"},
                   onOff(), ref([](Options& o) -> auto& { return o.frame.scene.showGradients; }));
    r.emplace_back(Declaration{.name = "--clip", .help = "the clip box in normalised box coordinates [0,1]",
                               .defaultText = "0,0,0,1,1,1", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .example = "0.25,0,0,1,1,0.75"},
                   clipBox(), ref([](Options& o) -> auto& { return o.frame.scene.clip; }));
}

void addSampling(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--slices", .help = "the slicers: N planes across the clip box, instead of a step",
                               .defaultText = "one per voxel (step 1)", .commands = {R, B}, .usedBy = slicers,
                               .setting = Setting::Sampling, .example = "40"},
                   optional(integer("N", 1, 1 << 16)), ref([](Options& o) -> auto& { return o.frame.sampling.slices; }));
    r.emplace_back(Declaration{.name = "--step", .benchName = "--steps", .help = "voxels of the smallest spacing between "
                               "planes (slicers) or samples (ray, reference), 1/1024..64",
                               .defaultText = "1 (axis2d, axis3d: one plane per voxel layer); the reference 1/16",
                               .commands = {R, B, V}, .usedBy = compositing, .copy = Copy::Always,
                               .setting = Setting::Sampling, .benchDefault = "2,1,0.5", .example = "1/4"},
                   optional(number("S", 1.0 / 1024, 64.0, "a step between 1/1024 and 64 voxels",
                                   {{"step (voxels)", 1.0 / 16, 4.0, true}})),
                   ref([](Options& o) -> auto& { return o.frame.sampling.step; }));
    r.emplace_back(Declaration{.name = "--jitter", .help = "ray: offset each ray's first sample by a per-pixel hash (noise "
                               "for wood-grain rings)",
                               .defaultText = "off", .commands = {R, B, V}, .usedBy = ray, .example = "on"},
                   onOff(), ref([](Options& o) -> auto& { return o.frame.sampling.jitter; }));
    r.emplace_back(Declaration{.name = "--early-exit", .help = "DVR: stop compositing a pixel once its opacity reaches A, in "
                               "(0, 1] (1: never); rays stop, slicers stop drawing planes there (checked every 16 planes)",
                               .defaultText = "0.998", .commands = {R, B, V}, .usedBy = gpuCompositing, .example = "0.9"},
                   number("A", 0x1p-1074, 1.0, "an opacity in (0, 1]"),
                   ref([](Options& o) -> auto& { return o.frame.sampling.earlyExit; }));
    r.emplace_back(Declaration{.name = "--empty-space", .help = "no sample is taken in bricks that cannot show (DVR: the "
                               "classifier makes them transparent; MIP: the window maps them to 0): rays start at the first "
                               "visible brick, slices are cut to the visible bricks; or every sample is taken",
                               .defaultText = "skip", .commands = {R, B, V}, .usedBy = gpuCompositing, .example = "sample"},
                   twoNames("skip", "sample"), ref([](Options& o) -> auto& { return o.frame.sampling.skipEmptySpace; }));
    r.emplace_back(Declaration{.name = "--brick-size", .benchName = "--brick-sizes", .help = "bricks of N voxels an edge "
                               "(2..4096), each its own texture with a voxel apron, drawn front to back with the same samples; "
                               "without it only a volume beyond the texture limit or the GPU budget, or lit with a gradient "
                               "volume beyond the memory, is bricked, at 128 (bench: each size after an unbricked baseline)",
                               .defaultText = "whole volume", .commands = {R, B, V}, .usedBy = gpuCompositing, .example = "32"},
                   optional(integer("N", 2, 4096)), ref([](Options& o) -> auto& { return o.frame.sampling.bricking.size; }));
    r.emplace_back(Declaration{.name = "--gpu-budget", .help = "the texture memory bricks may take; a frame whose visible "
                               "bricks exceed it streams them, least recently used out first",
                               .defaultText = "the driver's memory less a quarter, else 2048", .commands = {R, B, V},
                               .usedBy = gpuCompositing, .single = true, .example = "512"},
                   optional(number("MiB", 1.0 / 16, 1 << 24, "MiB in 1/16..16777216")),
                   ref([](Options& o) -> auto& { return o.frame.sampling.bricking.gpuBudgetMiB; }));
    r.emplace_back(Declaration{.name = "--render-scale", .benchName = "--render-scales", .help = "draw at S of the "
                               "resolution, in (0, 1], and upsample (auto: a pixel a voxel)",
                               .defaultText = "1", .commands = {R, B, V}, .usedBy = gpuCompositing, .example = "0.5"},
                   renderScale(), ref([](Options& o) -> auto& { return o.frame.sampling.renderScale; }));
    r.emplace_back(Declaration{.name = "--reference-source", .help = "the reference: trilinear on the voxels, or the "
                               "synthetic volume's own function",
                               .defaultText = "grid", .commands = {R}, .usedBy = reference,
                               .setting = Setting::ReferenceSource, .example = "analytic"},
                   choice<reference::ReferenceSource>({{"grid", reference::ReferenceSource::Grid},
                                                       {"analytic", reference::ReferenceSource::Analytic}}),
                   ref([](Options& o) -> auto& { return o.frame.sampling.referenceSource; }));
}

void addSlice(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--slice-axis", .help = "--mode slice: the plane, in world (RAS) space; x, y and z name "
                               "the sagittal, coronal and axial planes",
                               .defaultText = "axial", .commands = {R}, .usedBy = slice, .example = "coronal"},
                   choice<core::SlicePlane>({{"axial", core::SlicePlane::Axial}, {"coronal", core::SlicePlane::Coronal},
                                             {"sagittal", core::SlicePlane::Sagittal}},
                                            {{"x", core::SlicePlane::Sagittal}, {"y", core::SlicePlane::Coronal},
                                             {"z", core::SlicePlane::Axial}}),
                   ref([](Options& o) -> auto& { return o.frame.sampling.slice.plane; }));
    r.emplace_back(Declaration{.name = "--slice-position", .help = "--mode slice: where along the plane's axis, in [0, 1] from "
                               "left, posterior or inferior",
                               .defaultText = "0.5", .commands = {R}, .usedBy = slice, .example = "0.25"},
                   number("F", 0.0, 1.0, "a position in [0, 1]"),
                   ref([](Options& o) -> auto& { return o.frame.sampling.slice.position; }));
    r.emplace_back(Declaration{.name = "--convention", .help = "--mode slice: the subject's right on the image's left "
                               "(radiological) or right (neurological) in axial and coronal slices",
                               .defaultText = "radiological", .commands = {R}, .usedBy = slice, .example = "neurological"},
                   choice<core::Convention>({{"radiological", core::Convention::Radiological},
                                             {"neurological", core::Convention::Neurological}}),
                   ref([](Options& o) -> auto& { return o.frame.sampling.slice.convention; }));
    r.emplace_back(Declaration{.name = "--labels", .help = "the orientation letters (R/L, A/P, S/I) at the image's edges",
                               .defaultText = "on for --mode slice, off otherwise", .commands = {R}, .usedBy = all,
                               .scope = Scope::Output, .example = "on"},
                   as<std::optional<bool>, bool>(onOff(), [](const bool& b) { return std::optional<bool>(b); },
                                                 [](const std::optional<bool>& b) { return b.value_or(false); }),
                   ref([](Options& o) -> auto& { return o.render.labels; }));
}

void addView(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--projection", .help = "perspective fits the box at zoom 1; ortho fits the projected "
                               "box with square pixels",
                               .defaultText = "perspective", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .example = "ortho"},
                   choice<core::Projection>({{"perspective", core::Projection::Perspective}, {"ortho", core::Projection::Ortho}}),
                   ref([](Options& o) -> auto& { return o.frame.camera.projection; }));
    std::vector<std::pair<std::string, core::View>> views;
    for (const core::View view : core::kAllViews)
        views.emplace_back(core::toString(view), view);
    r.emplace_back(Declaration{.name = "--view", .help = "where the camera starts, in world (RAS) space: anterior faces the "
                               "subject, head up; superior looks down from above, anterior up",
                               .defaultText = "anterior", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .copy = Copy::Always, .example = "superior"},
                   choice(views), ref([](Options& o) -> auto& { return o.frame.camera.view; }));
    r.emplace_back(Declaration{.name = "--azimuth", .benchName = "--azimuths", .help = "the camera's rotation from the view "
                               "about the view's up",
                               .defaultText = "0", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .copy = Copy::Always, .benchDefault = "0,22.5,45", .example = "30"},
                   anyNumber("DEG"), ref([](Options& o) -> auto& { return o.frame.camera.azimuth; }));
    r.emplace_back(Declaration{.name = "--elevation", .help = "the camera's rotation about its right, after the azimuth",
                               .defaultText = "0", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .copy = Copy::Always, .example = "15"},
                   anyNumber("DEG"), ref([](Options& o) -> auto& { return o.frame.camera.elevation; }));
    r.emplace_back(Declaration{.name = "--zoom", .help = "perspective: the camera at the fitting distance / Z (a large Z goes "
                               "inside); ortho: the image scaled by Z",
                               .defaultText = "1", .commands = {R, B, V}, .usedBy = compositing, .picture = true,
                               .copy = Copy::Always, .example = "2"},
                   number("Z", 1e-6, 1e6, "a zoom from 1e-6 to 1e6"),
                   ref([](Options& o) -> auto& { return o.frame.camera.zoom; }));
    r.emplace_back(Declaration{.name = "--pan", .help = "shifts the image by X of its width to the right and Y of its height up",
                               .defaultText = "0,0", .commands = {R, V}, .usedBy = compositing, .picture = true,
                               .example = "0.25,-0.125"},
                   pan(), ref([](Options& o) -> auto& { return o.frame.camera.pan; }));
    r.emplace_back(Declaration{.name = "--size", .help = "the image (cornrow-view: the window) in pixels, 1..16384 each",
                               .defaultText = "512x512", .commands = {R, B, V}, .usedBy = all, .picture = true,
                               .copy = Copy::Always, .setting = Setting::Size, .example = "320x240"},
                   imageSize(), ref([](Options& o) -> auto& { return o.frame.size; }));
    r.emplace_back(Declaration{.name = "--target", .help = "the GPU modes' render target", .defaultText = "rgba32f",
                               .commands = {R, B}, .usedBy = gpu, .example = "rgba16f"},
                   choice<core::ColorFormat>({{"rgba32f", core::ColorFormat::RGBA32F}, {"rgba16f", core::ColorFormat::RGBA16F},
                                              {"rgba8", core::ColorFormat::RGBA8}}),
                   ref([](Options& o) -> auto& { return o.frame.target; }));
    r.emplace_back(Declaration{.name = "--frames", .help = "timed frames, after one untimed warm-up frame (the reference: N "
                               "renders, no warm-up)",
                               .defaultText = "1", .commands = {R, B}, .usedBy = all, .single = true, .example = "3"},
                   integer("N", 1, 100000), ref([](Options& o) -> auto& { return o.frame.frames; }));
}

void addOutputs(std::vector<Lever>& r)
{
    r.emplace_back(Declaration{.name = "--out", .help = "the 8-bit picture (colour over black)", .commands = {R}, .usedBy = all,
                               .scope = Scope::Output, .example = "a.png"},
                   optional(fileName("FILE.png", {".png"})), ref([](Options& o) -> auto& { return o.render.out; }));
    r.emplace_back(Declaration{.name = "--out-float", .help = "the composited image as 32-bit float RGBA TIFF (linear, "
                               "premultiplied)", .commands = {R}, .usedBy = all, .scope = Scope::Output, .example = "a.tif"},
                   optional(fileName("FILE.tif", {".tif", ".tiff"})), ref([](Options& o) -> auto& { return o.render.outFloat; }));
    r.emplace_back(Declaration{.name = "--stats", .help = "frame times, planes, distances, GL renderer; the reference's own error",
                               .commands = {R}, .usedBy = all, .scope = Scope::Output, .example = "a.json"},
                   optional(fileName("FILE.json", {".json"})), ref([](Options& o) -> auto& { return o.render.stats; }));
    r.emplace_back(Declaration{.name = "--out", .help = "bench: the folder for results.csv, results.json, REPORT.md, "
                               "error_vs_time.png (with --brick-sizes also time_vs_bricks.png) and the reference cache",
                               .commands = {B}, .usedBy = all, .scope = Scope::Output, .single = true, .example = "bench-out"},
                   text("DIR"), ref([](Options& o) -> auto& { return o.bench.out; }));
    r.emplace_back(Declaration{.name = "--reference-step", .help = "bench: the reference's step in voxels, 1/256..1",
                               .defaultText = "1/16", .commands = {B}, .usedBy = all, .scope = Scope::Output, .single = true,
                               .example = "1/8"},
                   number("S", 1.0 / 256, 1.0, "a step between 1/256 and 1 voxel"),
                   ref([](Options& o) -> auto& { return o.bench.referenceStep; }));
    r.emplace_back(Declaration{.name = "--max-rows", .help = "bench: the most rows (timed renders) a run starts; more are "
                               "refused before any work, with their count",
                               .defaultText = "2000", .commands = {B}, .usedBy = all, .scope = Scope::Output, .single = true,
                               .example = "10000"},
                   integer("N", 1, 1 << 30), ref([](Options& o) -> auto& { return o.bench.maxRows; }));
    r.emplace_back(Declaration{.name = "--images", .help = "bench: also write each row's image as DIR/images/ROW.tif (float RGBA)",
                               .defaultText = "off", .commands = {B}, .usedBy = all, .scope = Scope::Output, .single = true,
                               .example = "on"},
                   onOff(), ref([](Options& o) -> auto& { return o.bench.images; }));
}

void addViewer(std::vector<Lever>& r)
{
    const auto viewerModes = modeNames(renderer::kGpuVolumeModes);
    r.emplace_back(Declaration{.name = "--split", .help = "cornrow-view: the split view, the mode beside a second mode and "
                               "their difference (x10, a heat map)",
                               .defaultText = "off", .commands = {V}, .usedBy = all, .scope = Scope::Viewer, .example = "on"},
                   onOff(), ref([](Options& o) -> auto& { return o.viewer.split; }));
    r.emplace_back(Declaration{.name = "--second-mode", .help = "cornrow-view: the split view's second mode", .defaultText =
                               "ray, or axis2d beside the ray caster", .commands = {V}, .usedBy = all, .scope = Scope::Viewer,
                               .example = "axis3d"},
                   optional(choice(viewerModes)), ref([](Options& o) -> auto& { return o.viewer.second; }));
    r.emplace_back(Declaration{.name = "--panel", .help = "cornrow-view: the side panel shown, or collapsed to one button (Tab)",
                               .defaultText = "shown", .commands = {V}, .usedBy = all, .scope = Scope::Viewer,
                               .example = "collapsed"},
                   twoNames("collapsed", "shown"), ref([](Options& o) -> auto& { return o.viewer.panelCollapsed; }));
    r.emplace_back(Declaration{.name = "--key-help", .help = "cornrow-view: the keys and the mouse, over the picture (H)",
                               .defaultText = "off", .commands = {V}, .usedBy = all, .scope = Scope::Viewer, .example = "on"},
                   onOff(), ref([](Options& o) -> auto& { return o.viewer.help; }));
    r.emplace_back(Declaration{.name = "--screenshot-dir", .help = "cornrow-view: where S (the frame) and W (the whole window) "
                               "write numbered PNGs, and C the copied command's image and transfer function; the panel's files "
                               "start there",
                               .defaultText = ".", .commands = {V}, .usedBy = all, .scope = Scope::Output, .example = "/"},
                   as<std::filesystem::path, std::string>(
                       text("DIR",
                            [](const std::string& flag, const std::string& dir) {
                                std::error_code error;  // a name too long or unreadable is not a folder either
                                if (!std::filesystem::is_directory(dir, error))
                                    throw core::InputError(flag + ": '" + dir + "' is not a folder" +
                                                           (error ? " (" + error.message() + ")" : ""));
                            }),
                       [](const std::string& s) { return std::filesystem::path(s); },
                       [](const std::filesystem::path& p) { return p.string(); }),
                   ref([](Options& o) -> auto& { return o.viewer.screenshotDir; }));
}

std::vector<Lever> makeRegistry()
{
    std::vector<Lever> r;
    addScene(r);
    addLabels(r);
    addLayers(r);
    addShading(r);
    addSampling(r);
    addSlice(r);
    addView(r);
    addOutputs(r);
    addViewer(r);
    return r;
}

}  // namespace

const std::vector<Lever>& registry()
{
    static const std::vector<Lever> levers = makeRegistry();
    return levers;
}

const Lever* findLever(Command command, const std::string& name)
{
    for (const Lever& l : registry())
        if (l.takes(command) &&
            (l.name() == name || (command == Command::Bench && !l.declaration().benchName.empty() && l.declaration().benchName == name)))
            return &l;
    return nullptr;
}

const Lever& lever(Command command, const std::string& name)
{
    if (const Lever* l = findLever(command, name))
        return *l;
    throw core::InternalError("no lever " + name + " in the registry");
}

std::vector<Mode> modesOf(Command command)
{
    std::vector<Mode> modes;
    for (const std::string& name : lever(command, "--mode").choicesFor(command))
        modes.push_back(*renderer::modeNamed(name));
    return modes;
}

std::string nameOf(core::Compositing compositing)
{
    Options o;
    o.frame.scene.compositing = compositing;
    return *lever(Command::Render, "--compositing").text(o);
}

std::string nameOf(core::Filter filter)
{
    Options o;
    o.frame.scene.filter = filter;
    return *lever(Command::Render, "--filter").text(o);
}

std::string nameOf(core::Classification classification)
{
    Options o;
    o.frame.scene.classification = classification;
    return *lever(Command::Render, "--classification").text(o);
}

}  // namespace cornrow::levers
