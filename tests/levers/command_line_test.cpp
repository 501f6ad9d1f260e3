#include "levers/codecs.h"
#include "levers/command_line.h"
#include "levers/parse.h"

#include "support/input_error.h"
#include "support/temp_dir.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace cornrow;
using namespace cornrow::levers;

namespace {

FrameOptions roundTrip(const FrameOptions& f) { return parseArgs(Command::Render, renderCommandLine(f)).options.frame; }

}  // namespace

TEST_CASE("the default frame's line parses back to the default frame", "[app]")
{
    const FrameOptions f;
    CHECK(roundTrip(f) == f);
}

TEST_CASE("a ray frame with every lever away from its default parses back to itself", "[app]")
{
    test::TempDir dir;
    const auto tfPath = (dir / "edited tf.json").string();  // a space: the shell line quotes it
    core::TransferFunction({{0.0, {0, 0, 0, 0}}, {0.3, {0.1, 0.2, 0.3, 0.4}}, {1.0 / 3, {1, 0.5, 0.25, 1.0 / 7}}}, "x")
        .writeJsonFile(tfPath);
    FrameOptions f;
    f.volume = "synthetic:sphere:n=24";
    f.mode = Mode::Ray;
    f.scene.window = core::IntensityWindow{-0.1 / 3, 2.0 / 3};  // values without a short decimal
    f.scene.transferFunction = core::TransferFunction::fromJsonFile(tfPath);
    f.scene.classification = core::Classification::Preintegrated;
    f.scene.lighting.enabled = true;
    f.scene.gradientSource = renderer::GradientSource::OnTheFly;
    f.scene.gradientFilter = gradients::GradientMethod::Sobel;
    f.scene.clip = {{0.1, 0.0, 0.25}, {1.0, 0.9, 0.75}};
    f.sampling.step = 1.0 / 3;
    f.sampling.jitter = true;
    f.sampling.earlyExit = 0.95;
    f.sampling.skipEmptySpace = false;
    f.sampling.renderScale = {false, 0.5};
    f.camera = {core::Projection::Ortho, -37.25, 12.0 / 7, 1.8, core::View::Left, {0.125, -1.0 / 3}};
    f.size = {321, 123};
    CHECK(roundTrip(f) == f);
    CHECK(shellLine(renderCommandLine(f)).find("'" + tfPath + "'") != std::string::npos);
}

TEST_CASE("an isosurface, MIP and a slicer frame parse back to themselves", "[app]")
{
    FrameOptions iso;
    iso.mode = Mode::Ray;
    iso.scene.compositing = core::Compositing::Iso;
    iso.scene.iso = 0.37;
    iso.scene.window = core::IntensityWindow{0.5, 0.25};
    iso.scene.transferFunction = core::TransferFunction::preset("mri-brain");
    iso.scene.lighting.enabled = true;
    iso.camera.azimuth = 200;
    iso.camera.view = core::View::Inferior;
    CHECK(roundTrip(iso) == iso);

    // A CT preset brings its window: the line names the preset and no --window.
    FrameOptions ct;
    ct.mode = Mode::Ray;
    ct.scene.transferFunction = core::TransferFunction::preset("ct-bone");
    const auto ctLine = renderCommandLine(ct);
    CHECK(std::find(ctLine.begin(), ctLine.end(), "--window") == ctLine.end());
    CHECK(parseArgs(Command::Render, ctLine).options.frame.scene.transferFunction.dataWindow());
    CHECK(roundTrip(ct) == ct);

    FrameOptions slice;
    slice.mode = Mode::Slice;
    slice.sampling.slice.plane = core::SlicePlane::Sagittal;
    slice.sampling.slice.position = 0.25;
    slice.sampling.slice.convention = core::Convention::Neurological;
    slice.scene.window = core::IntensityWindow{40, 80};
    CHECK(roundTrip(slice) == slice);

    FrameOptions mip;
    mip.mode = Mode::Axis3D;
    mip.scene.compositing = core::Compositing::Mip;
    mip.scene.opacityCorrection = false;
    mip.sampling.step = 0.5;
    mip.sampling.renderScale = {true, 1.0};
    mip.camera.zoom = 0.25;
    CHECK(roundTrip(mip) == mip);

    FrameOptions slicer;
    slicer.mode = Mode::Axis2D;
    slicer.scene.showGradients = true;
    slicer.scene.gradientSource = renderer::GradientSource::Rgb8;
    slicer.scene.window = core::IntensityWindow{1e-7, 3e9};
    slicer.camera.elevation = -89;
    CHECK(roundTrip(slicer) == slicer);
}

TEST_CASE("levers the mode ignores are left out, so render does not warn about them", "[app]")
{
    FrameOptions f;
    f.mode = Mode::Axis2D;
    f.sampling.jitter = true;  // the ray caster's
    const auto line = shellLine(renderCommandLine(f));
    CHECK(line.find("--jitter") == std::string::npos);
    CHECK(line.find("--mode axis2d") != std::string::npos);
    CHECK(flagsWithoutEffect(parseArgs(Command::Render, renderCommandLine(f)), f.mode).empty());
}

TEST_CASE("a transfer function no --tf can name is refused, naming it", "[app]")
{
    FrameOptions f;
    f.scene.transferFunction = core::TransferFunction({{0.0, {1, 1, 1, 0.5}}}, "edited");
    CHECK(test::inputErrorText([&] { renderCommandLine(f); }).find("'edited'") != std::string::npos);
    // A preset's name with other points is not that preset.
    f.scene.transferFunction = core::TransferFunction({{0.0, {1, 1, 1, 0.5}}}, "ramp");
    CHECK_THROWS_AS(renderCommandLine(f), core::InputError);
}

TEST_CASE("the lighting terms travel as --shading, the gradient threshold as --gradient-threshold", "[app]")
{
    FrameOptions f;
    f.scene.lighting.enabled = true;
    f.scene.lighting.specular = 0.5;
    f.scene.lighting.shininess = 7.5;
    f.scene.lighting.gradientThreshold = 0.1;
    CHECK(roundTrip(f) == f);
    const core::Lighting l = roundTrip(f).scene.lighting;
    CHECK(l.specular == 0.5);
    CHECK(l.shininess == 7.5);
    CHECK(l.gradientThreshold == 0.1);
    CHECK_THROWS_AS(parseArgs(Command::Render, {"--shading", "0.2,0.7,1.5,32"}), core::InputError);
    CHECK_THROWS_AS(parseArgs(Command::Render, {"--shading", "0.2,0.7,0.5"}), core::InputError);
    CHECK_THROWS_AS(parseArgs(Command::Render, {"--gradient-threshold", "1.5"}), core::InputError);
}

TEST_CASE("numbers are written in the shortest text that reads back exactly", "[app]")
{
    for (double v : {0.0, 1.0, -37.25, 1.0 / 3, 1e-300, 123456789.125, -0.1 / 3})
        CHECK(std::stod(exactNumber(v)) == v);
    CHECK(exactNumber(0.5) == "0.5");
    CHECK(shellLine({"a", "b c", "it's"}) == "a 'b c' 'it'\\''s'");
}
