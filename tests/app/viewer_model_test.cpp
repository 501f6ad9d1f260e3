// The viewer's GL-free parts, without a display: the transfer-function editor's model, the 2D
// function's box editor and its histogram, the layer list, the view state's frames and JSON, the
// layout, the split view's difference.

#include "app/viewer/box_editor.h"
#include "app/viewer/histogram_2d.h"
#include "app/viewer/layer_list.h"
#include "app/viewer/split_view.h"
#include "app/viewer/transfer_editor.h"
#include "app/viewer/view_layout.h"
#include "app/viewer/view_state.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"

#include "support/input_error.h"
#include "support/temp_dir.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>

using namespace cornrow;
using namespace cornrow::app;
using namespace cornrow::app::viewer;

namespace {

const glm::dvec2 kRadius{0.02, 0.05};

TransferEditor::Points ramp() { return core::TransferFunction::preset("ramp").points(); }

core::TransferBox box(glm::dvec2 t, glm::dvec2 g)
{
    core::TransferBox b;
    b.t = t;
    b.g = g;
    b.rgba = glm::dvec4(0.5);
    return b;
}

// Inside the canvas, in order, at least the smallest size: what TransferFunction2D takes.
void checkValid(const BoxEditor::Boxes& boxes)
{
    for (const core::TransferBox& b : boxes) {
        CHECK(b.t.x >= 0.0);
        CHECK(b.t.y <= 1.0);
        CHECK(b.g.x >= 0.0);
        CHECK(b.g.y <= 1.0);
        CHECK(b.t.y - b.t.x >= BoxEditor::kMinBoxSize - 1e-12);
        CHECK(b.g.y - b.g.x >= BoxEditor::kMinBoxSize - 1e-12);
    }
    CHECK_NOTHROW(core::TransferFunction2D(boxes, "edited"));
}

// The counts of a 2D histogram, back from their log1p.
double countAt(const Histogram2D& h, int t, int g) { return std::expm1(static_cast<double>(h.at(t, g))); }

double total(const Histogram2D& h)
{
    double sum = 0.0;
    for (int g = 0; g < h.bins; ++g)
        for (int t = 0; t < h.bins; ++t)
            sum += countAt(h, t, g);
    return sum;
}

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

TEST_CASE("box editor: a press on empty canvas adds a small white box there, and a drag pulls its far corner", "[viewer]")
{
    BoxEditor editor;
    BoxEditor::Boxes boxes;
    REQUIRE(editor.press(boxes, {0.2, 0.3}, kRadius));
    REQUIRE(boxes.size() == 1);
    CHECK(boxes[0].t.x == 0.2);
    CHECK(boxes[0].t.y == Approx(0.2 + BoxEditor::kNewBoxSize));
    CHECK(boxes[0].g.x == 0.3);
    CHECK(boxes[0].g.y == Approx(0.3 + BoxEditor::kNewBoxSize));
    CHECK(boxes[0].rgba == glm::dvec4(1.0, 1.0, 1.0, 0.5));
    CHECK(boxes[0].soft == 0.3);
    CHECK(editor.selected() == 0u);
    CHECK(editor.dragging());
    CHECK(editor.drag(boxes, {0.5, 0.6}));  // the far corner follows the mouse's offset
    CHECK(boxes[0].t.x == 0.2);
    CHECK(boxes[0].t.y == Approx(0.6));
    CHECK(boxes[0].g.x == 0.3);
    CHECK(boxes[0].g.y == Approx(0.7));
    checkValid(boxes);
    editor.release();
    CHECK_FALSE(editor.drag(boxes, {0.1, 0.1}));  // no drag without a press
    // Near the top right it is placed to fit.
    REQUIRE(editor.press(boxes, {0.97, 0.99}, kRadius));
    CHECK(boxes[1].t == glm::dvec2(1.0 - BoxEditor::kNewBoxSize, 1.0));
    CHECK(boxes[1].g == glm::dvec2(1.0 - BoxEditor::kNewBoxSize, 1.0));
    checkValid(boxes);
}

TEST_CASE("box editor: a box dragged from inside moves as the mouse does and stays inside the canvas, its size kept", "[viewer]")
{
    BoxEditor editor;
    BoxEditor::Boxes boxes{box({0.2, 0.4}, {0.5, 0.7})};
    CHECK_FALSE(editor.press(boxes, {0.3, 0.6}, kRadius));  // inside, away from its corners: selects, adds nothing
    REQUIRE(boxes.size() == 1);
    CHECK(editor.selected() == 0u);
    CHECK(editor.drag(boxes, {0.35, 0.5}));
    CHECK(boxes[0].t.x == Approx(0.25));
    CHECK(boxes[0].t.y == Approx(0.45));
    CHECK(boxes[0].g.x == Approx(0.4));
    CHECK(boxes[0].g.y == Approx(0.6));
    CHECK(editor.drag(boxes, {5.0, -5.0}));  // far outside: against the right and bottom edges
    CHECK(boxes[0].t.x == Approx(0.8));
    CHECK(boxes[0].t.y == 1.0);
    CHECK(boxes[0].g.x == 0.0);
    CHECK(boxes[0].g.y == Approx(0.2));
    checkValid(boxes);
    CHECK(editor.drag(boxes, {-5.0, 5.0}));
    CHECK(boxes[0].t.x == 0.0);
    CHECK(boxes[0].t.y == Approx(0.2));
    CHECK(boxes[0].g.x == Approx(0.8));
    CHECK(boxes[0].g.y == 1.0);
    checkValid(boxes);
}

TEST_CASE("box editor: a corner resizes its box, keeping t0 < t1 and g0 < g1 past the opposite corner", "[viewer]")
{
    BoxEditor editor;
    BoxEditor::Boxes boxes{box({0.2, 0.4}, {0.5, 0.7})};
    const auto grip = BoxEditor::hit(boxes, {0.405, 0.69}, kRadius);
    REQUIRE(grip);
    CHECK(grip->corner == glm::ivec2(1, 1));
    CHECK_FALSE(editor.press(boxes, {0.4, 0.7}, kRadius));
    CHECK(editor.drag(boxes, {0.5, 0.9}));  // the (t1, g1) corner out; (t0, g0) stays
    CHECK(boxes[0].t.x == 0.2);
    CHECK(boxes[0].t.y == Approx(0.5));
    CHECK(boxes[0].g.x == 0.5);
    CHECK(boxes[0].g.y == Approx(0.9));
    CHECK(editor.drag(boxes, {0.1, 0.3}));  // past the corner that stays: the box turns over
    CHECK(boxes[0].t.x == Approx(0.1));
    CHECK(boxes[0].t.y == 0.2);
    CHECK(boxes[0].g.x == Approx(0.3));
    CHECK(boxes[0].g.y == 0.5);
    checkValid(boxes);
    CHECK(editor.drag(boxes, {0.2, 0.5}));  // onto it: the smallest box
    CHECK(boxes[0].t.x == 0.2);
    CHECK(boxes[0].t.y == Approx(0.2 + BoxEditor::kMinBoxSize));
    CHECK(boxes[0].g.y == Approx(0.5 + BoxEditor::kMinBoxSize));
    checkValid(boxes);
    CHECK(editor.drag(boxes, {3.0, 3.0}));  // beyond the canvas: up to its edges
    CHECK(boxes[0].t == glm::dvec2(0.2, 1.0));
    CHECK(boxes[0].g == glm::dvec2(0.5, 1.0));
    checkValid(boxes);
    // A box against an edge resized onto it keeps the smallest size inside.
    BoxEditor::Boxes edge{box({0.5, 1.0}, {0.0, 0.5})};
    editor.press(edge, {0.5, 0.5}, kRadius);  // its (t0, g1) corner
    CHECK(editor.drag(edge, {1.0, 0.0}));
    checkValid(edge);
}

TEST_CASE("box editor: a corner wins over the inside, the box on top over the one under it", "[viewer]")
{
    const BoxEditor::Boxes boxes{box({0.1, 0.6}, {0.1, 0.6}), box({0.4, 0.9}, {0.4, 0.9})};
    const auto corner = BoxEditor::hit(boxes, {0.6, 0.6}, kRadius);  // the first's corner, inside the second
    REQUIRE(corner);
    CHECK(corner->box == 0u);
    CHECK(corner->corner == glm::ivec2(1, 1));
    const auto overlap = BoxEditor::hit(boxes, {0.5, 0.5}, kRadius);
    REQUIRE(overlap);
    CHECK(overlap->box == 1u);
    CHECK_FALSE(overlap->corner);
    CHECK_FALSE(BoxEditor::hit(boxes, {0.95, 0.05}, kRadius));
}

TEST_CASE("box editor: no more than kMaxTransferBoxes boxes are added", "[viewer]")
{
    BoxEditor editor;
    BoxEditor::Boxes boxes;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            CHECK(editor.press(boxes, {0.05 + 0.25 * i, 0.05 + 0.25 * j}, kRadius));
            editor.release();
        }
    REQUIRE(boxes.size() == core::kMaxTransferBoxes);
    CHECK_FALSE(editor.press(boxes, {0.2, 0.2}, kRadius));  // empty canvas, but the function is full
    CHECK(boxes.size() == core::kMaxTransferBoxes);
    CHECK_FALSE(editor.selected());
    CHECK_FALSE(editor.dragging());
    checkValid(boxes);
    CHECK_FALSE(editor.press(boxes, {0.1, 0.1}, kRadius));  // a box still selects
    CHECK(editor.selected() == 0u);
}

TEST_CASE("box editor: a right-click deletes the box under it, down to none", "[viewer]")
{
    BoxEditor editor;
    BoxEditor::Boxes boxes{box({0.1, 0.3}, {0.1, 0.3}), box({0.5, 0.7}, {0.5, 0.7})};
    editor.press(boxes, {0.6, 0.6}, kRadius);
    editor.release();
    CHECK_FALSE(editor.remove(boxes, {0.4, 0.4}));  // nothing there
    CHECK(editor.remove(boxes, {0.2, 0.2}));
    REQUIRE(boxes.size() == 1);
    CHECK(boxes[0].t == glm::dvec2(0.5, 0.7));
    CHECK(editor.selected() == 0u);  // the selection follows its box
    CHECK(editor.remove(boxes, {0.6, 0.6}));
    CHECK(boxes.empty());  // the viewer then drops the 2D function
    CHECK_FALSE(editor.selected());
}

TEST_CASE("box editor: the selected box's colour, opacity and softness are set, clamped", "[viewer]")
{
    BoxEditor editor;
    BoxEditor::Boxes boxes{box({0.1, 0.5}, {0.1, 0.5})};
    CHECK_FALSE(editor.setColour(boxes, {1, 0, 0}));  // nothing selected
    CHECK_FALSE(editor.setOpacity(boxes, 0.2));
    editor.press(boxes, {0.3, 0.3}, kRadius);
    CHECK(editor.setColour(boxes, {1, 0, 2}));
    CHECK(boxes[0].rgba == glm::dvec4(1, 0, 1, 0.5));
    CHECK(editor.setOpacity(boxes, 1.5));
    CHECK(boxes[0].rgba.a == 1.0);
    CHECK(editor.setSoft(boxes, 0.25));
    CHECK(boxes[0].soft == 0.25);
    CHECK_FALSE(editor.setSoft(boxes, 0.25));  // unchanged
    checkValid(boxes);
}

TEST_CASE("box editor: the first box takes the upper values' boundaries, coloured as the 1D function there", "[viewer]")
{
    const core::TransferBox b = firstBox(core::TransferFunction::preset("ramp"));
    CHECK(b.t == glm::dvec2(0.3, 1.0));
    CHECK(b.g == glm::dvec2(0.2, 1.0));
    CHECK(b.rgba.r == Approx(0.65));  // the ramp's colour at t = 0.65
    CHECK(b.rgba.a == 0.5);
    CHECK(b.soft == 0.3);
    CHECK_NOTHROW(core::TransferFunction2D({b}, "first"));
}

TEST_CASE("layer list: overlays added, moved, shown and removed, their files and settings in step", "[viewer]")
{
    FrameOptions f;
    CHECK_FALSE(addOverlay(f, ""));
    REQUIRE(addOverlay(f, "a.nii"));
    REQUIRE(addOverlay(f, "b.nii"));
    CHECK(f.overlays == std::vector<std::string>{"a.nii", "b.nii"});
    REQUIRE(f.scene.overlays.size() == 2);
    CHECK(setOverlayOperator(f, 1, core::OverlayOperator::Max));
    CHECK_FALSE(setOverlayOperator(f, 1, core::OverlayOperator::Max));  // unchanged
    CHECK(setOverlayVisible(f, 0, false));
    CHECK_FALSE(setOverlayVisible(f, 2, false));  // no overlay 2
    CHECK_FALSE(moveOverlayUp(f, 0));
    CHECK_FALSE(moveOverlayDown(f, 1));
    REQUIRE(moveOverlayDown(f, 0));
    CHECK(f.overlays == std::vector<std::string>{"b.nii", "a.nii"});
    CHECK(f.scene.overlays[0].op == core::OverlayOperator::Max);
    CHECK(f.scene.overlays[0].visible);
    CHECK(f.scene.overlays[1].op == core::OverlayOperator::Mix);
    CHECK_FALSE(f.scene.overlays[1].visible);
    REQUIRE(moveOverlayUp(f, 1));
    CHECK(f.overlays == std::vector<std::string>{"a.nii", "b.nii"});
    CHECK_FALSE(f.scene.overlays[0].visible);
    REQUIRE(removeOverlay(f, 0));
    CHECK(f.overlays == std::vector<std::string>{"b.nii"});
    REQUIRE(f.scene.overlays.size() == 1);
    CHECK(f.scene.overlays[0].op == core::OverlayOperator::Max);
    CHECK_FALSE(removeOverlay(f, 1));
    // A frame draws at most kMaxOverlays.
    while (f.overlays.size() < static_cast<std::size_t>(core::kMaxOverlays))
        REQUIRE(addOverlay(f, "c.nii"));
    CHECK_FALSE(addOverlay(f, "d.nii"));
    CHECK(f.overlays.size() == f.scene.overlays.size());
}

TEST_CASE("2D histogram: a ramp's voxels fall in one row of gradient magnitude, spread over t by the window", "[viewer]")
{
    // Values (i + 0.5) / 16 along x, exact in float: the gradient is 1/16 per mm everywhere.
    const core::Volume ramp = datasets::loadVolume("synthetic:ramp:n=16");
    const core::GradientVolume g = gradients::computeGradients(ramp);
    const Histogram2D h = valueGradientHistogram(ramp, core::IntensityWindow::fromRange(0.0, 1.0), g);
    REQUIRE(h.bins == kHistogram2DBins);
    CHECK(total(h) == Approx(16 * 16 * 16));
    const int top = kHistogram2DBins - 1;
    for (int i = 0; i < 16; ++i)
        CHECK(countAt(h, 4 * i + 2, top) == Approx(16 * 16));  // t = (i + 0.5) / 16 in bin 4i + 2
    double belowTop = 0.0;
    for (int row = 0; row < top; ++row)
        for (int t = 0; t < h.bins; ++t)
            belowTop += countAt(h, t, row);
    CHECK(belowTop == 0.0);
    CHECK(h.max == Approx(std::log1p(256.0f)));
    // Through [0, 0.5]: the upper half clamped to t = 1.
    const Histogram2D half = valueGradientHistogram(ramp, core::IntensityWindow::fromRange(0.0, 0.5), g);
    CHECK(countAt(half, top, top) == Approx(8 * 16 * 16));
    CHECK(countAt(half, 4, top) == Approx(16 * 16));  // (0.5 / 16) / 0.5 = 1/16: bin 4
    CHECK(total(half) == Approx(16 * 16 * 16));
}

TEST_CASE("2D histogram: non-finite values and gradients are left out; gradients made by region give none", "[viewer]")
{
    core::Volume v("nan", glm::ivec3(4), glm::dvec3(1.0), core::VoxelType::Float32);
    auto voxels = v.voxels<float>();
    std::fill(voxels.begin(), voxels.end(), 0.25f);
    voxels[3] = std::numeric_limits<float>::quiet_NaN();
    voxels[7] = std::numeric_limits<float>::infinity();
    core::GradientVolume g;
    g.dims = v.dims();
    g.gradients.assign(v.voxelCount(), glm::vec3(0.5f, 0.0f, 0.0f));
    g.gradients[11] = glm::vec3(std::numeric_limits<float>::quiet_NaN());
    g.maxMagnitude = 0.5f;
    const Histogram2D h = valueGradientHistogram(v, core::IntensityWindow{0.5, 1.0}, g, 8);
    REQUIRE(h.bins == 8);
    CHECK(countAt(h, 2, 7) == Approx(61));  // t = 0.25, g = 1
    CHECK(total(h) == Approx(61));
    g.region = [](glm::ivec3, glm::ivec3) { return core::GradientVolume{}; };
    CHECK(valueGradientHistogram(v, core::IntensityWindow{0.5, 1.0}, g).empty());
}

TEST_CASE("view state: the overlays and the 2D function go through the JSON file and back", "[viewer]")
{
    ViewState s;
    REQUIRE(addOverlay(s.frame, "synthetic:sphere:n=8"));
    REQUIRE(addOverlay(s.frame, "synthetic:ramp:n=8"));
    renderer::OverlaySettings& o = s.frame.scene.overlays[1];
    o.window = core::IntensityWindow{0.4, 0.3};
    o.transferFunction = core::TransferFunction({{0.0, {1, 0, 0, 0}}, {0.7, {0.25, 1, 1.0 / 3, 0.5}}}, "edited");
    o.op = core::OverlayOperator::Sum;
    o.weight = 0.5;
    o.visible = false;
    s.frame.scene.overlays[0].op = core::OverlayOperator::Mask;
    s.frame.scene.overlays[0].threshold = 0.125;
    s.frame.scene.transferFunction2D =
        core::TransferFunction2D({firstBox(s.frame.scene.transferFunction), box({0.1, 0.2}, {0.0, 1.0 / 3})}, "edited");
    s.frame.scene.gradientOpacity = true;
    test::TempDir dir;
    writeViewState(dir / "view.json", s);
    const ViewState r = readViewState(dir / "view.json", ViewState{});
    CHECK(r.frame.overlays == s.frame.overlays);
    CHECK(r.frame.scene.overlays == s.frame.scene.overlays);
    CHECK(r.frame.scene.transferFunction2D == s.frame.scene.transferFunction2D);
    CHECK(r == s);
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
