// Every shader feature a renderer sets is read by a stage of the program it is set for: a feature
// that no stage reads would be a switch that silently does nothing (a misspelt #ifdef, a branch
// removed from the shader but not from the C++). Renders a frame of every mode in the scenes that
// set every feature, then reads each compiled program's composed text.
#include "renderer/renderer.h"

#include "core/gl/headless_context.h"
#include "datasets/label_volume.h"
#include "datasets/volume_spec.h"
#include "renderer/scene_builder.h"

#include <catch2/catch.hpp>

#include <regex>
#include <set>

using namespace cornrow;

namespace {

// The composed text without the #define lines and the comments: what a stage reads.
std::string readText(const shaders::ComposedShader& shader)
{
    std::string text;
    std::size_t from = 0;
    while (from < shader.text.size()) {
        const std::size_t end = std::min(shader.text.find('\n', from), shader.text.size());
        const std::string l = shader.text.substr(from, end - from);
        if (!l.starts_with("#define "))
            text += l + "\n";
        from = end + 1;
    }
    text = std::regex_replace(text, std::regex(R"(/\*[\s\S]*?\*/)"), " ");
    return std::regex_replace(text, std::regex(R"(//[^\n]*)"), " ");
}

bool reads(const std::string& text, std::string_view define)
{
    return std::regex_search(text, std::regex("\\b" + std::string(define) + "\\b"));
}

}  // namespace

TEST_CASE("every feature a program is compiled with is read by one of its stages", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    // Marschner-Lobb fills its box; the sphere leaves empty space around it, so that some slice
    // polygons lie away from the clip box's faces (KNOWN_LENGTH).
    const core::Volume ml = datasets::loadVolume("synthetic:marschner-lobb:n=24");
    const core::Volume sphere = datasets::loadVolume("synthetic:sphere:n=32,radius=0.2");
    using core::Compositing;
    struct Variant {
        Compositing compositing;
        bool lit;
        renderer::GradientSource gradients;
        core::Classification classification;
        bool showGradients;
        core::Projection projection;
        bool skipEmptySpace, jitter, bricked;
    };
    const auto G = renderer::GradientSource::Rgb16F;
    const auto post = core::Classification::Post, pre = core::Classification::Preintegrated;
    const auto persp = core::Projection::Perspective, ortho = core::Projection::Ortho;
    const std::vector<Variant> variants{
        {Compositing::Dvr, true, G, post, false, persp, true, false, false},
        {Compositing::Dvr, true, renderer::GradientSource::Rgb8, post, false, ortho, true, true, true},
        {Compositing::Dvr, true, renderer::GradientSource::OnTheFly, post, false, persp, false, true, false},
        {Compositing::Dvr, false, G, pre, false, ortho, true, false, false},
        {Compositing::Dvr, false, G, pre, false, persp, true, false, true},
        {Compositing::Mip, false, G, post, false, persp, true, false, false},
        {Compositing::Iso, true, G, post, false, persp, true, false, false},
        {Compositing::Dvr, false, G, post, true, ortho, false, false, false},
    };
    std::size_t frames = 0;
    std::set<shaders::Feature> used;
    // Each feature a program of `renderer` was compiled with is read by one of its stages.
    const auto checkPrograms = [&used](renderer::Renderer& renderer) {
        for (const auto& [key, entry] : renderer.programs().entries()) {
            const std::string text = readText(entry.vertex) + readText(entry.fragment);
            for (const auto& [feature, value] : entry.description.features.defines()) {
                INFO(shaders::defineName(feature) << " in " << entry.description.fragmentStage << " ["
                                                  << entry.description.features.key() << "]");
                CHECK(reads(text, shaders::defineName(feature)));
                used.insert(feature);
            }
        }
    };
    for (const core::Volume* volume : {&ml, &sphere}) {
    renderer::SceneCache data(*volume);
    renderer::Renderer renderer(*volume);
    for (const renderer::Mode mode : renderer::kAllModes) {
        if (!renderer::onGpu(mode))
            continue;
        for (const Variant& v : variants)
            for (const bool counting : {false, true}) {
                renderer::SceneSettings s;
                s.compositing = v.compositing;
                s.lighting.enabled = v.lit;
                s.gradientSource = v.gradients;
                s.classification = v.classification;
                s.showGradients = v.showGradients;
                s.transferFunction = core::TransferFunction::preset("mid-band");
                renderer::Sampling sampling;
                sampling.skipEmptySpace = v.skipEmptySpace;
                sampling.jitter = v.jitter;
                sampling.step = 0.5;
                if (v.bricked)
                    sampling.bricking.size = 12;
                try {
                    const core::Scene scene = renderer::buildScene(data, mode, s, sampling);
                    const core::Camera camera = core::makeCamera({v.projection, 30.0, 20.0, 1.0, core::View::Superior},
                                                                 volume->extent(), {24, 24});
                    renderer.setCountSamples(counting);
                    renderer.render(mode, scene, camera, sampling, {24, 24});
                    ++frames;
                } catch (const core::SceneError&) {
                    // a combination the mode refuses compiles nothing
                }
            }
    }
    checkPrograms(renderer);
    }
    // A label layer, in each style, in every GPU mode (the slice view too).
    {
        core::Volume ids("ids", sphere.dims(), sphere.spacing(), core::VoxelType::UInt8);
        for (std::size_t i = 0; i < ids.voxelCount(); ++i)
            ids.setValue(i, sphere.value(i) > 0.5 ? 1.0 : 0.0);
        const core::LabelData labels = datasets::labelsOfVolume(ids, std::nullopt);
        renderer::SceneCache data(sphere, &labels);
        renderer::Renderer renderer(sphere);
        for (const renderer::Mode mode : renderer::kAllModes) {
            if (!renderer::onGpu(mode))
                continue;
            for (const core::LabelStyle style : {core::LabelStyle::Surface, core::LabelStyle::Tint, core::LabelStyle::Mask}) {
                renderer::SceneSettings s;
                s.labels.style = style;
                renderer::Sampling sampling;
                sampling.step = 0.5;
                const core::Scene scene = renderer::buildScene(data, mode, s, sampling);
                const core::Camera camera = core::makeCamera({persp, 30.0, 20.0, 1.0, core::View::Superior}, sphere.extent(), {24, 24});
                renderer.render(mode, scene, camera, sampling, {24, 24});
                ++frames;
            }
        }
        checkPrograms(renderer);
    }
    // Overlays (every operator) and a classification by gradient magnitude, in every GPU mode.
    {
        const core::Volume overlay = datasets::loadVolume("synthetic:blobs:n=12,spacing=2,2,2,at=10,10,10,radius=6");
        renderer::SceneCache data(sphere, nullptr, {&overlay, &overlay});
        renderer::Renderer renderer(sphere);
        for (const renderer::Mode mode : renderer::kAllModes) {
            if (!renderer::onGpu(mode) || !renderer::composites(mode))
                continue;
            for (const bool twoD : {false, true}) {
                renderer::SceneSettings s;
                s.overlays.resize(2);
                s.overlays[0].op = twoD ? core::OverlayOperator::Max : core::OverlayOperator::Mask;
                s.overlays[1].op = twoD ? core::OverlayOperator::Sum : core::OverlayOperator::Over;
                if (twoD)
                    s.transferFunction2D = core::TransferFunction2D({{{0.2, 1.0}, {0.1, 1.0}, {1, 1, 1, 0.5}, 0.5}}, "test");
                else
                    s.gradientOpacity = true;
                renderer::Sampling sampling;
                sampling.step = 0.5;
                const core::Scene scene = renderer::buildScene(data, mode, s, sampling);
                const core::Camera camera = core::makeCamera({persp, 30.0, 20.0, 1.0, core::View::Superior}, sphere.extent(), {24, 24});
                renderer.render(mode, scene, camera, sampling, {24, 24});
                ++frames;
            }
        }
        checkPrograms(renderer);
    }
    // The exact filter (a narrow band takes it), post-classified and pre-integrated, bricked and
    // whole, in every GPU mode.
    {
        renderer::SceneCache data(ml);
        renderer::Renderer renderer(ml);
        for (const renderer::Mode mode : renderer::kAllModes) {
            if (!renderer::onGpu(mode) || !renderer::composites(mode))
                continue;
            for (const auto classification : {post, pre})
                for (const bool bricked : {false, true}) {
                    renderer::SceneSettings s;
                    s.classification = classification;
                    s.transferFunction = core::TransferFunction::preset("narrow-band");
                    renderer::Sampling sampling;
                    sampling.step = 0.5;
                    if (bricked)
                        sampling.bricking.size = 12;
                    const core::Scene scene = renderer::buildScene(data, mode, s, sampling);
                    REQUIRE(core::chooseFilter(scene, renderer.textures().textureMapping()).exact);
                    const core::Camera camera = core::makeCamera({persp, 30.0, 20.0, 1.0, core::View::Superior}, ml.extent(), {24, 24});
                    renderer.render(mode, scene, camera, sampling, {24, 24});
                    ++frames;
                }
        }
        checkPrograms(renderer);
    }
    REQUIRE(frames > 80);
    // And the frames above set every feature there is, so the check covers them all.
    for (const shaders::Feature f : shaders::kAllFeatures) {
        INFO(shaders::defineName(f));
        CHECK(used.contains(f));
    }
}
