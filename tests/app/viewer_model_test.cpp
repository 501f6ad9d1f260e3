// The viewer's GL-free parts, without a display: the transfer-function editor's model, the view
// state's frames and JSON, the layout, the split view's difference.

#include "app/viewer/split_view.h"
#include "app/viewer/transfer_editor.h"
#include "app/viewer/view_layout.h"
#include "app/viewer/view_state.h"

#include "support/input_error.h"
#include "support/temp_dir.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace cornrow;
using namespace cornrow::app;
using namespace cornrow::app::viewer;

namespace {

const glm::dvec2 kRadius{0.02, 0.05};

TransferEditor::Points ramp() { return core::TransferFunction::preset("ramp").points(); }

}  // namespace

TEST_CASE("editor: a press on empty canvas adds a point there, coloured as the function is", "[viewer]")
{
    TransferEditor editor;
    auto points = ramp();
    REQUIRE(editor.press(points, {0.25, 0.8}, kRadius));
    REQUIRE(points.size() == 3);
    CHECK(points[1].t == 0.25);
    CHECK(points[1].rgba.a == 0.8);
    CHECK(points[1].rgba.r == Approx(0.25));  // the ramp's colour at t = 0.25
    CHECK(editor.selected() == 1u);
    CHECK(editor.dragging());
    // The points stay valid for a transfer function (ascending t).
    CHECK_NOTHROW(core::TransferFunction(points, "edited"));
}

TEST_CASE("editor: a press on a point selects it, a drag moves it in t and opacity, never past a neighbour", "[viewer]")
{
    TransferEditor editor;
    auto points = ramp();
    editor.press(points, {0.5, 0.5}, kRadius);  // a third point in the middle
    editor.release();
    CHECK_FALSE(editor.press(points, {0.51, 0.52}, kRadius));  // on it: selects, adds nothing
    REQUIRE(points.size() == 3);
    CHECK(editor.selected() == 1u);
    CHECK(editor.drag(points, {0.7, 0.2}));
    CHECK(points[1].t == 0.7);
    CHECK(points[1].rgba.a == 0.2);
    CHECK(editor.drag(points, {1.5, -3.0}));  // past the last point and below the canvas
    CHECK(points[1].t == 1.0);
    CHECK(points[1].rgba.a == 0.0);
    CHECK_NOTHROW(core::TransferFunction(points, "edited"));
    editor.release();
    CHECK_FALSE(editor.drag(points, {0.3, 0.3}));  // no drag without a press
}

TEST_CASE("editor: a right-click deletes the point under it, and the last point stays", "[viewer]")
{
    TransferEditor editor;
    auto points = ramp();
    CHECK_FALSE(editor.remove(points, {0.5, 0.5}, kRadius));  // nothing there
    CHECK(editor.remove(points, {0.0, 0.0}, kRadius));
    REQUIRE(points.size() == 1);
    CHECK(points[0].t == 1.0);
    CHECK_FALSE(editor.remove(points, {1.0, 1.0}, kRadius));
    CHECK(points.size() == 1);
}

TEST_CASE("editor: the selected point's colour is set, its opacity kept, and the hit is the nearest within the radius", "[viewer]")
{
    TransferEditor editor;
    auto points = ramp();
    CHECK_FALSE(editor.setColour(points, {1, 0, 0}));  // nothing selected
    editor.press(points, {1.0, 1.0}, kRadius);
    CHECK(editor.setColour(points, {1, 0, 0}));
    CHECK(points[1].rgba == glm::dvec4(1, 0, 0, 1));
    // An ellipse: 0.015 off in t is inside a radius of 0.02, 0.06 off in opacity is outside 0.05.
    CHECK(TransferEditor::hit(points, {0.015, 0.0}, kRadius) == 0u);
    CHECK_FALSE(TransferEditor::hit(points, {0.0, 0.06}, kRadius));
}

TEST_CASE("view state: the split view's second mode differs from the first by default, and equal modes are said", "[viewer]")
{
    ViewState s;
    s.frame.mode = Mode::Axis2D;
    CHECK(secondMode(s) == Mode::Ray);
    s.frame.mode = Mode::Ray;
    CHECK(secondMode(s) == Mode::Axis2D);
    CHECK(splitRefusal(s).empty());
    s.viewer.second = Mode::Ray;
    CHECK(splitRefusal(s).find("second mode is the first") != std::string::npos);
    s.viewer.second.reset();
    s.frame.scene.compositing = core::Compositing::Iso;
    CHECK(splitRefusal(s).find("isosurfaces") != std::string::npos);
}

TEST_CASE("view state: the frame a mode draws is what render would be given", "[viewer]")
{
    ViewState s;
    s.frame.scene.window = core::IntensityWindow{0.4, 0.2};
    s.frame.scene.classification = core::Classification::Preintegrated;
    s.frame.scene.showGradients = true;
    s.frame.scene.gradientSource = renderer::GradientSource::OnTheFly;
    const auto ray = renderedFrame(s, Mode::Ray, {10, 20});
    CHECK(ray.size == glm::ivec2(10, 20));
    CHECK(ray.scene.classification == core::Classification::Preintegrated);
    CHECK_FALSE(ray.scene.showGradients);  // the ray caster shades
    CHECK(ray.scene.gradientSource == renderer::GradientSource::OnTheFly);
    const auto slicer = renderedFrame(s, Mode::Axis3D, {10, 20});
    CHECK(slicer.scene.showGradients);
    CHECK(slicer.scene.gradientSource == renderer::GradientSource::Rgb16F);
    s.frame.scene.compositing = core::Compositing::Mip;
    CHECK(renderedFrame(s, Mode::Ray, {1, 1}).scene.classification == core::Classification::Post);
    s.frame.scene.compositing = core::Compositing::Iso;
    CHECK(renderedFrame(s, Mode::Ray, {1, 1}).scene.iso == 0.4);
}

TEST_CASE("view state: R's reset restores the camera and the pan only", "[viewer]")
{
    ViewState initial, s;
    s.frame.camera = {core::Projection::Ortho, 30, 20, 2};
    s.frame.camera.pan = {0.1, 0.2};
    s.frame.mode = Mode::Ray;
    s.frame.scene.window = core::IntensityWindow{3, 4};
    resetCamera(s, initial);
    CHECK(s.frame.camera.azimuth == 0.0);
    CHECK(s.frame.camera.zoom == 1.0);
    CHECK(s.frame.camera.projection == core::Projection::Perspective);
    CHECK(s.frame.camera.pan == glm::dvec2(0.0));
    CHECK(s.frame.mode == Mode::Ray);
    CHECK(s.frame.scene.window->centre == 3.0);
}

TEST_CASE("view state: the JSON file reads back to the same state, every field", "[viewer]")
{
    ViewState s;
    s.frame.volume = "synthetic:sphere:n=20";
    s.frame.mode = Mode::ViewAligned;
    s.frame.scene.compositing = core::Compositing::Mip;
    s.frame.scene.iso = 0.25;
    s.frame.scene.window = core::IntensityWindow{-1.0 / 3, 0.7};
    s.frame.scene.transferFunction = core::TransferFunction({{0.0, {0.1, 0.2, 0.3, 0}}, {0.6, {1, 0.5, 1.0 / 3, 0.25}}}, "edited");
    s.frame.scene.classification = core::Classification::Preintegrated;
    s.frame.scene.opacityCorrection = false;
    s.frame.scene.lighting = {true, 0.1, 0.2, 0.3, 7.0, 0.05};
    s.frame.scene.gradientSource = renderer::GradientSource::Rgb8;
    s.frame.scene.gradientFilter = gradients::GradientMethod::Sobel;
    s.frame.scene.showGradients = true;
    s.frame.scene.clip = {{0.1, 0.2, 0.3}, {0.9, 0.8, 0.7}};
    s.frame.sampling.step = 0.375;
    s.frame.sampling.jitter = true;
    s.frame.sampling.earlyExit = 0.9;
    s.frame.sampling.skipEmptySpace = false;
    s.frame.sampling.renderScale = {true, 1.0};
    s.frame.sampling.bricking.size = 40;
    s.frame.sampling.bricking.gpuBudgetMiB = 96;
    s.frame.camera = {core::Projection::Ortho, -12.5, 33.0, 1.75};
    s.frame.size = {300, 200};
    s.frame.camera.pan = {0.125, -0.5};
    s.frame.camera.view = core::View::Posterior;
    s.viewer.split = true;
    s.viewer.second = Mode::Axis2D;
    s.viewer.panelCollapsed = true;
    s.viewer.help = true;
    test::TempDir dir;
    writeViewState(dir / "view.json", s);
    // Read onto a default state: every field set above must come from the file (the structs'
    // defaulted ==, which sees every field); the screenshot folder is not the file's.
    const ViewState r = readViewState(dir / "view.json", ViewState{});
    CHECK(r == s);
    CHECK(r.frame.scene.window->centre == -1.0 / 3);
    CHECK(r.frame.scene.transferFunction.points()[1].rgba.b == 1.0 / 3);
    CHECK(r.frame.sampling.bricking.size == 40);
    CHECK(r.frame.sampling.bricking.gpuBudgetMiB == 96.0);
    CHECK(r.frame.scene.lighting.gradientThreshold == 0.05);
    ViewState elsewhere;
    elsewhere.viewer.screenshotDir = "/tmp";
    CHECK(readViewState(dir / "view.json", elsewhere).viewer.screenshotDir == "/tmp");
}

TEST_CASE("view state: a missing key keeps the base's value, a wrong one is named with the file", "[viewer]")
{
    ViewState base;
    base.frame.mode = Mode::Ray;
    base.viewer.split = true;
    const ViewState r = parseViewState(R"({"version": 2, "frame": {"zoom": 3}})", "v.json", base);
    CHECK(r.frame.mode == Mode::Ray);
    CHECK(r.viewer.split);
    CHECK(r.frame.camera.zoom == 3.0);
    const auto error = [&](const std::string& json) { return test::inputErrorText([&] { parseViewState(json, "v.json", base); }); };
    CHECK(error(R"({"version": 2, "frame": {"mode": "sideways"}})") ==
          "v.json: view state key 'frame.mode': expected axis2d|axis3d|view|ray|reference|slice, got 'sideways'");
    CHECK(error(R"({"version": 2, "frame": {"mode": "slice"}})").find("axis2d|axis3d|view|ray (what cornrow-view takes)") !=
          std::string::npos);
    CHECK(error(R"({"version": 2, "frame": {"zoom": "near"}})") == "v.json: view state key 'frame.zoom': expected a number, got 'near'");
    CHECK(error(R"({"version": 2, "frame": {"pan": [1]}})").starts_with("v.json: view state key 'frame.pan': expected X,Y"));
    CHECK(error(R"({"version": 2, "frame": {"tf": {"points": [[0.5, 1, 1, 1, 1], [0.2, 1, 1, 1, 1]]}}})").find("frame.tf") !=
          std::string::npos);
    CHECK(error("{").starts_with("v.json: not valid JSON"));
    // A file of the older form, whose keys were not the flags' names, is said to be one.
    CHECK(error(R"({"frame": {"camera": {"zoom": 3}}})").find("older cornrow-view") != std::string::npos);
    CHECK(test::inputErrorText([] { readViewState("/nonexistent/v.json", {}); }).find("/nonexistent/v.json") == 0);
}

TEST_CASE("transfer function files: the writer's file is what --tf reads, to the last bit", "[viewer]")
{
    test::TempDir dir;
    const core::TransferFunction tf({{0.0, {0, 0, 0, 0}}, {1.0 / 3, {0.1, 0.7, 1.0 / 7, 0.3}}, {1.0, {1, 1, 1, 1}}}, "edited");
    tf.writeJsonFile(dir / "tf.json");
    const auto back = core::TransferFunction::fromSpec((dir / "tf.json").string());
    REQUIRE(back.points().size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(back.points()[i].t == tf.points()[i].t);
        CHECK(back.points()[i].rgba == tf.points()[i].rgba);
    }
    CHECK(test::inputErrorText([&] { tf.writeJsonFile("/nonexistent/tf.json"); }).find("/nonexistent") != std::string::npos);
}

TEST_CASE("layout: the sidebar fits its widest label at every window width, and the picture is beside it", "[viewer]")
{
    SidebarMetrics m;
    m.widestItemLabel = 91.0f;  // "window centre" in ImGui's 13 px font
    m.widestRow = 177.0f;
    for (float window : {100.0f, 320.0f, 640.0f, 1024.0f, 4000.0f}) {
        const SidebarSize s = sidebarSize(m, window);
        CHECK(s.itemWidth >= kMinItemWidth);
        CHECK(s.itemWidth <= kMaxItemWidth);
        // Padding, item, spacing and label, and the widest row, all inside.
        CHECK(s.width >= 2 * m.windowPadding + m.scrollbar + s.itemWidth + m.itemInnerSpacing + m.widestItemLabel);
        CHECK(s.width >= 2 * m.windowPadding + m.scrollbar + m.widestRow);
    }
    const ViewLayout open = layoutView({800, 600}, 250.0f, false, false);
    CHECK(open.sidebar.size == glm::ivec2(250, 600));
    CHECK(open.picture.origin == glm::ivec2(250, 0));
    CHECK(open.picture.size == glm::ivec2(550, 600));
    REQUIRE(open.panes.size() == 1);
    CHECK(open.panes[0].origin.x == 250);
    const ViewLayout collapsed = layoutView({800, 600}, 250.0f, true, false);
    CHECK(collapsed.picture.origin == glm::ivec2(0, 0));
    CHECK(collapsed.picture.size == glm::ivec2(800, 600));
    const ViewLayout split = layoutView({800, 600}, 200.0f, false, true);
    REQUIRE(split.panes.size() == 3);
    for (int i = 0; i < 3; ++i) {
        CHECK(split.panes[static_cast<std::size_t>(i)].origin.x == 200 + 200 * i);
        CHECK(split.panes[static_cast<std::size_t>(i)].size == glm::ivec2(200, 600));
    }
    // A window narrower than the sidebar still leaves a picture of a pixel, never a negative one.
    CHECK(layoutView({100, 50}, 250.0f, false, true).picture.size.x >= 1);
}

TEST_CASE("split view: the heat map is black where the frames agree and saturates at 1/gain", "[viewer]")
{
    core::Image a(2, 1), b(2, 1);
    b.at(1, 0) = glm::vec4(1.0f / kDifferenceGain, 1.0f / kDifferenceGain, 1.0f / kDifferenceGain, 1.0f);
    const core::Image map = differenceHeatMap(a, b);
    CHECK(map.at(0, 0) == glm::vec4(0, 0, 0, 1));
    CHECK(map.at(1, 0).r == Approx(1.0f));
    CHECK(map.at(1, 0).b == Approx(1.0f));
    CHECK(heatColour(1.0f / 3) == glm::vec3(1, 0, 0));
    CHECK(std::isinf(framePsnr(a, a)));
    CHECK(framePsnr(a, b) < 30.0);
}
