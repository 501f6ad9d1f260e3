// The Viewer class under a real X server (tests/app/xvfb_run.sh starts one), driven without an
// event loop: renderFrame() is one turn of it. Files dropped on the window, the transfer-function
// editor, the TF and view-state files, the split view and the sidebar, the window screenshot,
// the layers and the 2D transfer function, and the "copy render command" line run through
// `cornrow render` against the viewer's own frame.

#include "app/viewer/viewer.h"

#include "app/viewer/layer_list.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <limits>
#include <cmath>
#include <fstream>

using namespace cornrow;
using namespace cornrow::app;
using namespace cornrow::app::viewer;

namespace {

// A small volume with smooth structure (a ball brighter towards its centre, off-centre so that
// the views differ), fast on llvmpipe.
const char* kStartVolume = "synthetic:sphere:n=24";

ViewState options(const std::filesystem::path& screenshots)
{
    ViewState o;
    o.frame.volume = kStartVolume;
    o.frame.size = {720, 360};
    o.viewer.screenshotDir = screenshots;
    return o;
}

// Renders until the sidebar has settled (its width is measured in the first frames) and the
// frame is current.
void settle(Viewer& v)
{
    for (int i = 0; i < 3; ++i)
        v.renderFrame();
}

double difference(const core::Image& a, const core::Image& b) { return core::rmse(a, b); }

// A 20x16x12 uint8 .raw with its JSON sidecar: a bright block in one corner, a ramp elsewhere.
std::filesystem::path writeRawVolume(const std::filesystem::path& dir)
{
    const glm::ivec3 dims{20, 16, 12};
    std::vector<unsigned char> voxels;
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x)
                voxels.push_back(x > 12 && y > 8 ? 250 : static_cast<unsigned char>(8 * z));
    const auto path = dir / "block.raw";
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(voxels.data()), static_cast<std::streamsize>(voxels.size()));
    std::ofstream(path.string() + ".json") << R"({"dims": [20, 16, 12], "type": "uint8", "spacing": [1, 1, 1]})";
    return path;
}

// GLFW's registered callback, taken out and put back (GLFW has no getter): the one ImGui
// installed, which chains to the viewer's.
void drop(GLFWwindow* w, const std::string& path)
{
    const auto callback = glfwSetDropCallback(w, nullptr);
    glfwSetDropCallback(w, callback);
    REQUIRE(callback);
    const char* paths[] = {path.c_str()};
    callback(w, 1, paths);
}

void press(GLFWwindow* w, int key)
{
    const auto callback = glfwSetKeyCallback(w, nullptr);
    glfwSetKeyCallback(w, callback);
    REQUIRE(callback);
    callback(w, key, 0, GLFW_PRESS, 0);
    callback(w, key, 0, GLFW_RELEASE, 0);
}

}  // namespace

TEST_CASE("a volume dropped on the window replaces the old one; a bad file leaves it, with the error", "[viewer][gl]")
{
    test::TempDir dir;
    Viewer v(options(dir.path()));
    settle(v);
    REQUIRE(v.volume().dims() == glm::ivec3(24));
    const core::Image before = v.frameImage();
    REQUIRE(difference(before, core::Image(before.width(), before.height())) > 0.01);  // the sphere is drawn

    const auto raw = writeRawVolume(dir.path());
    drop(v.window(), raw.string());
    settle(v);
    CHECK(v.error().empty());
    CHECK(v.volume().dims() == glm::ivec3(20, 16, 12));
    CHECK(v.volume().name().find("block.raw") != std::string::npos);
    CHECK(v.state().frame.volume == raw.string());
    CHECK(v.dataRange().upper() == 250.0);  // the new volume's range, statistics and window
    CHECK(v.state().frame.scene.window->upper() <= 250.0 + 1e-9);
    CHECK(v.title().find("block.raw") != std::string::npos);
    const core::Image after = v.frameImage();
    CHECK(difference(after, before) > 0.01);

    // Not a volume: the size does not match its sidecar.
    const auto bad = dir / "bad.raw";
    std::ofstream(bad, std::ios::binary) << "not voxels";
    std::ofstream(bad.string() + ".json") << R"({"dims": [20, 16, 12], "type": "uint8"})";
    drop(v.window(), bad.string());
    settle(v);
    CHECK(v.error().find("bad.raw") != std::string::npos);
    CHECK(v.error().find('\n') == std::string::npos);  // one line
    CHECK(v.volume().dims() == glm::ivec3(20, 16, 12));
    CHECK(v.state().frame.volume == raw.string());
    CHECK(difference(v.frameImage(), after) == 0.0);
    // And the panel's way in: a spec that is no file at all.
    CHECK_FALSE(v.load((dir / "missing.nii").string()));
    CHECK(v.error().find("missing.nii") != std::string::npos);
    CHECK(v.load(kStartVolume));
    CHECK(v.error().empty());
    CHECK(v.volume().dims() == glm::ivec3(24));
}

TEST_CASE("the transfer-function editor adds, drags and deletes points, and the frame follows", "[viewer][gl]")
{
    test::TempDir dir;
    Viewer v(options(dir.path()));
    settle(v);
    const auto points = [&] { return v.state().frame.scene.transferFunction.points(); };
    REQUIRE(points().size() == 2);  // the ramp
    const core::Image ramp = v.frameImage();
    const glm::dvec2 radius{0.02, 0.05};

    // A point at t 0.5 with full opacity: a much more opaque function.
    CHECK(v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.press(p, {0.5, 1.0}, radius); }));
    v.editTransferFunction([&](TransferEditor& e, auto&) { e.release(); return false; });
    REQUIRE(points().size() == 3);
    CHECK(points()[1].t == 0.5);
    settle(v);
    const core::Image added = v.frameImage();
    CHECK(difference(added, ramp) > 0.01);

    // Drag it (press on it, then move) to t 0.8, opacity 0.1.
    CHECK_FALSE(v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.press(p, {0.5, 0.99}, radius); }));
    CHECK(v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.drag(p, {0.8, 0.1}); }));
    v.editTransferFunction([&](TransferEditor& e, auto&) { e.release(); return false; });
    REQUIRE(points().size() == 3);
    CHECK(points()[1].t == 0.8);
    CHECK(points()[1].rgba.a == 0.1);
    settle(v);
    const core::Image dragged = v.frameImage();
    CHECK(difference(dragged, added) > 0.01);

    // Its colour, then delete it: the ramp's picture again.
    CHECK(v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.setColour(p, {1, 0, 0}); }));
    settle(v);
    CHECK(difference(v.frameImage(), dragged) > 1e-4);
    CHECK(v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.remove(p, {0.8, 0.1}, radius); }));
    REQUIRE(points().size() == 2);
    settle(v);
    CHECK(difference(v.frameImage(), ramp) < 1e-6);
}

TEST_CASE("the transfer function and the view state are saved and loaded back", "[viewer][gl]")
{
    test::TempDir dir;
    Viewer v(options(dir.path()));
    settle(v);
    v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.press(p, {0.3, 0.6}, {0.02, 0.05}); });
    const auto edited = v.state().frame.scene.transferFunction.points();
    v.saveTransferFunction(dir / "tf.json");
    // The file is what `cornrow render --tf` reads.
    CHECK(core::TransferFunction::fromSpec((dir / "tf.json").string()).points().size() == 3);

    ViewState s = v.state();
    s.frame.scene.transferFunction = core::TransferFunction::preset("ct-bone");
    v.setState(s);
    v.loadTransferFunction(dir / "tf.json");
    REQUIRE(v.state().frame.scene.transferFunction.points().size() == edited.size());
    for (std::size_t i = 0; i < edited.size(); ++i) {
        CHECK(v.state().frame.scene.transferFunction.points()[i].t == edited[i].t);
        CHECK(v.state().frame.scene.transferFunction.points()[i].rgba == edited[i].rgba);
    }

    s = v.state();
    s.frame.mode = Mode::Axis3D;
    s.frame.scene.compositing = core::Compositing::Mip;
    s.frame.scene.window = core::IntensityWindow{0.3, 0.4};
    s.frame.camera = {core::Projection::Perspective, 31.5, -12.0, 1.4, core::View::Left, {0.1, -0.05}};
    s.frame.scene.lighting.specular = 0.6;
    s.viewer.split = true;
    s.viewer.second = Mode::ViewAligned;
    s.viewer.panelCollapsed = true;
    v.setState(s);
    settle(v);
    const core::Image saved = v.frameImage();
    v.saveViewState(dir / "view.json");
    ViewState back = v.state();  // pan, split, panel back
    back.viewer = {};
    back.viewer.screenshotDir = dir.path();
    back.frame.camera.pan = glm::dvec2(0.0);
    v.setState(back);
    ViewState other = v.state();
    other.frame.mode = Mode::Ray;
    other.frame.camera = {};
    v.setState(other);
    settle(v);
    v.loadViewState(dir / "view.json");
    const ViewState& r = v.state();
    CHECK(r.frame.mode == Mode::Axis3D);
    CHECK(r.frame.scene.compositing == core::Compositing::Mip);
    CHECK(r.frame.scene.window->centre == 0.3);
    CHECK(r.frame.camera.azimuth == 31.5);
    CHECK(r.frame.camera.elevation == -12.0);
    CHECK(r.frame.camera.zoom == 1.4);
    CHECK(r.frame.scene.lighting.specular == 0.6);
    CHECK(r.frame.camera.pan == glm::dvec2(0.1, -0.05));
    CHECK(r.frame.camera.view == core::View::Left);
    CHECK(r.viewer.split);
    CHECK(r.viewer.second == Mode::ViewAligned);
    CHECK(r.viewer.panelCollapsed);
    settle(v);
    CHECK(difference(v.frameImage(), saved) < 1e-6);

    // A view of another volume opens that volume; a file that is not a view state changes nothing.
    ViewState elsewhere = v.state();
    elsewhere.frame.volume = "synthetic:marschner-lobb:n=20";
    writeViewState(dir / "other.json", elsewhere);
    v.loadViewState(dir / "other.json");
    CHECK(v.volume().dims() == glm::ivec3(20));
    std::ofstream(dir / "broken.json") << R"({"frame": {"mode": 3}})";
    CHECK_THROWS_AS(v.loadViewState(dir / "broken.json"), core::InputError);
    CHECK(v.volume().dims() == glm::ivec3(20));
}

TEST_CASE("copy render command: cornrow render with that line draws the viewer's frame", "[viewer][gl]")
{
    test::TempDir dir;
    Viewer v(options(dir.path()));
    settle(v);
    // Views away from the defaults: an edited function, lighting, the camera moved from a named
    // view and panned.
    v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.press(p, {0.55, 0.7}, {0.02, 0.05}); });
    v.editTransferFunction([&](TransferEditor& e, auto& p) { return e.setColour(p, {1.0, 0.6, 0.2}); });
    struct Case {
        Mode mode;
        bool lighting, jitter;
        core::Compositing compositing;
    };
    for (const Case c : {Case{Mode::Ray, true, true, core::Compositing::Dvr}, Case{Mode::Axis2D, false, false, core::Compositing::Dvr},
                         Case{Mode::ViewAligned, true, false, core::Compositing::Mip}}) {
        ViewState s = v.state();
        s.frame.mode = c.mode;
        s.frame.scene.compositing = c.compositing;
        s.frame.scene.lighting.enabled = c.lighting;
        s.frame.scene.lighting.specular = 0.6;  // through --shading
        s.frame.scene.lighting.shininess = 12.0;
        s.frame.sampling.jitter = c.jitter;
        s.frame.sampling.step = 0.75;
        s.frame.scene.window = core::IntensityWindow{0.45, 0.8};
        s.frame.camera = {core::Projection::Perspective, 35.0, 20.0, 1.3, core::View::Left, {0.08, -0.05}};
        v.setState(s);
        settle(v);
        CAPTURE(renderer::toString(c.mode));
        const auto args = v.copyRenderCommand();
        const std::string line = levers::shellLine(args);
        CAPTURE(line);
        CHECK(std::string(glfwGetClipboardString(v.window())) == "cornrow render " + line);
        CHECK(line.find("--size " + std::to_string(v.renderSize().x) + "x" + std::to_string(v.renderSize().y)) != std::string::npos);
        CHECK(line.find("--tf ") != std::string::npos);
        const auto out = std::find(args.begin(), args.end(), "--out");
        REQUIRE(out + 1 < args.end());
        const auto result = test::runCommand(CORNROW_EXE, "render " + line);
        INFO(result.err);
        REQUIRE(result.exitCode == 0);
        const core::Image rendered = core::readImage(*(out + 1));
        // The viewer's frame through the same 8-bit PNG, so that only the renderers differ.
        core::writePng(dir / "viewer.png", v.frameImage());
        const core::Image shown = core::readImage(dir / "viewer.png");
        REQUIRE(rendered.width() == shown.width());
        REQUIRE(rendered.height() == shown.height());
        // Both are llvmpipe (GLX here, OSMesa there) running the same shaders: equal but for an
        // 8-bit level in a few pixels.
        const double error = core::rmse(rendered, shown);
        INFO("rmse " << error);
        CHECK(error < 1e-3);
    }
    // The pan and the lighting terms have their flags.
    ViewState s = v.state();
    s.frame.camera.pan = {0.2, 0.0};
    s.frame.scene.compositing = core::Compositing::Dvr;  // MIP is not lit: its terms would not matter
    s.frame.scene.lighting.enabled = true;
    s.frame.scene.lighting.ambient = 0.5;
    s.frame.scene.lighting.gradientThreshold = 0.04;
    v.setState(s);
    const std::string line = levers::shellLine(v.copyRenderCommand());
    CHECK(line.find("--shading 0.5,") != std::string::npos);
    CHECK(line.find("--gradient-threshold 0.04") != std::string::npos);
}

TEST_CASE("an overlay and the 2D function are drawn, and the copied render command carries them", "[viewer][gl]")
{
    test::TempDir dir;
    Viewer v(options(dir.path()));
    settle(v);
    const core::Image plain = v.frameImage();
    ViewState s = v.state();
    REQUIRE(addOverlay(s.frame, "synthetic:sphere:n=8"));
    REQUIRE(setOverlayOperator(s.frame, 0, core::OverlayOperator::Max));
    s.frame.scene.overlays[0].transferFunction = core::TransferFunction::preset("ramp");
    v.setState(s);
    v.useTransferFunction2D(true);
    REQUIRE(v.state().frame.scene.transferFunction2D);
    // An edited overlay function (no preset names it) and a second box.
    CHECK(v.editOverlayTransferFunction(0, [&](TransferEditor& e, auto& p) { return e.press(p, {0.5, 0.8}, {0.02, 0.05}); }));
    CHECK(v.editTransferFunction2D([&](BoxEditor& e, auto& b) { return e.press(b, {0.05, 0.05}, {0.02, 0.05}); }));
    REQUIRE(v.state().frame.scene.transferFunction2D->boxes().size() == 2);
    settle(v);
    CHECK(v.error().empty());
    CHECK(difference(v.frameImage(), plain) > 0.001);

    const auto args = v.copyRenderCommand();
    const std::string line = levers::shellLine(args);
    CAPTURE(line);
    CHECK(line.find("--overlay synthetic:sphere:n=8") != std::string::npos);
    CHECK(line.find("--overlay-op max") != std::string::npos);
    CHECK(line.find("--tf2d ") != std::string::npos);
    const auto overlayTf = std::find(args.begin(), args.end(), "--overlay-tf");
    REQUIRE(overlayTf + 1 < args.end());
    CHECK((overlayTf + 1)->ends_with("-overlay-1.json"));
    CHECK(std::filesystem::exists(*(overlayTf + 1)));
    // The line parses back to the frame shown, its edited function named by the file it went to.
    FrameOptions expected = renderedFrame(v.state(), v.state().frame.mode, v.renderSize());
    expected.scene.overlays[0].transferFunction =
        core::TransferFunction(expected.scene.overlays[0].transferFunction.points(), *(overlayTf + 1));
    const FrameOptions parsed = levers::parseArgs(Command::Render, args).options.frame;
    CHECK(parsed.overlays == expected.overlays);
    CHECK(parsed.scene.overlays == expected.scene.overlays);
    CHECK(parsed.scene.transferFunction2D == expected.scene.transferFunction2D);
    CHECK(parsed == expected);
    // And render draws it as the viewer did (both llvmpipe, the same shaders: see above).
    const auto out = std::find(args.begin(), args.end(), "--out");
    REQUIRE(out + 1 < args.end());
    const auto result = test::runCommand(CORNROW_EXE, "render " + line);
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    core::writePng(dir / "viewer.png", v.frameImage());
    CHECK(core::rmse(core::readImage(*(out + 1)), core::readImage(dir / "viewer.png")) < 1e-3);

    // The last box deleted: the frame's 1D function again; the view file keeps the rest.
    for (const glm::dvec2 at : {glm::dvec2(0.07, 0.07), glm::dvec2(0.9, 0.9)})
        CHECK(v.editTransferFunction2D([&](BoxEditor& e, auto& b) { return e.remove(b, at); }));
    CHECK_FALSE(v.state().frame.scene.transferFunction2D);
    v.saveViewState(dir / "view.json");
    CHECK(readViewState(dir / "view.json", ViewState{}).frame.scene.overlays == v.state().frame.scene.overlays);
}

TEST_CASE("the split view: three labelled panes, a PSNR between two different modes, and equal modes said", "[viewer][gl]")
{
    test::TempDir dir;
    Viewer v(options(dir.path()));
    settle(v);
    press(v.window(), GLFW_KEY_D);
    settle(v);
    REQUIRE(v.state().viewer.split);
    CHECK(v.title().find("(split)") != std::string::npos);
    CHECK(secondMode(v.state()) != v.state().frame.mode);
    REQUIRE(v.splitPsnr());
    CHECK(std::isfinite(*v.splitPsnr()));
    CHECK(*v.splitPsnr() > 10.0);
    const ViewLayout layout = v.layout();
    REQUIRE(layout.panes.size() == 3);
    CHECK(v.renderSize().x == layout.panes[0].size.x);
    ViewState s = v.state();
    s.viewer.second = s.frame.mode;
    v.setState(s);
    settle(v);
    CHECK_FALSE(v.splitPsnr());
    CHECK_FALSE(splitRefusal(v.state()).empty());

    // The whole window as shown: the panes, the labels and the sidebar.
    v.requestWindowScreenshot();
    v.renderFrame();
    REQUIRE(v.lastWindowScreenshot());
    const core::Image window = core::readImage(*v.lastWindowScreenshot());
    int width = 0, height = 0;
    glfwGetFramebufferSize(v.window(), &width, &height);
    CHECK(window.width() == width);
    CHECK(window.height() == height);
    // The sidebar is not the picture's black.
    double sidebar = 0.0;
    for (int y = 0; y < window.height(); ++y)
        for (int x = 0; x < static_cast<int>(v.sidebarWidth()); ++x)
            sidebar += window.at(x, y).r;
    CHECK(sidebar / (window.height() * v.sidebarWidth()) > 0.02);
}

TEST_CASE("the sidebar fits its labels and the picture is beside it; Tab hides it; R resets the camera only", "[viewer][gl]")
{
    test::TempDir dir;
    for (const glm::ivec2 size : {glm::ivec2(400, 300), glm::ivec2(1000, 700)}) {
        ViewState o = options(dir.path());
        o.frame.size = size;
        Viewer v(o);
        settle(v);
        const float label = std::max(ImGui::CalcTextSize("window centre").x, ImGui::CalcTextSize("compositing").x);
        const ImGuiStyle& style = ImGui::GetStyle();
        // Item, spacing, label and padding fit in the sidebar.
        CHECK(v.sidebarWidth() >= kMinItemWidth + style.ItemInnerSpacing.x + label + 2 * style.WindowPadding.x);
        const ViewLayout layout = v.layout();
        CHECK(layout.picture.origin.x == static_cast<int>(std::ceil(v.sidebarWidth())));
        CHECK(layout.picture.origin.x + layout.picture.size.x == size.x);
        CHECK(v.renderSize() == glm::ivec2(size.x - layout.picture.origin.x, size.y));

        press(v.window(), GLFW_KEY_TAB);
        settle(v);
        CHECK(v.state().viewer.panelCollapsed);
        CHECK(v.renderSize() == size);  // the whole window
        press(v.window(), GLFW_KEY_TAB);
        settle(v);
        CHECK(v.renderSize().x < size.x);
    }

    Viewer v(options(dir.path()));
    settle(v);
    ViewState s = v.state();
    s.frame.mode = Mode::Axis3D;
    s.frame.camera = {core::Projection::Perspective, 40.0, 10.0, 2.0, core::View::Anterior, {0.3, 0.1}};
    s.frame.scene.window = core::IntensityWindow{0.2, 0.3};
    s.frame.scene.transferFunction = core::TransferFunction::preset("mid-band");
    v.setState(s);
    settle(v);
    const core::Image moved = v.frameImage();
    press(v.window(), GLFW_KEY_R);
    settle(v);
    CHECK(v.state().frame.camera.azimuth == 0.0);
    CHECK(v.state().frame.camera.zoom == 1.0);
    CHECK(v.state().frame.camera.pan == glm::dvec2(0.0));
    CHECK(v.state().frame.mode == Mode::Axis3D);
    CHECK(v.state().frame.scene.window->centre == 0.2);
    CHECK(v.state().frame.scene.transferFunction.name() == "mid-band");
    CHECK(difference(v.frameImage(), moved) > 1e-3);
}

TEST_CASE("a bricked frame streams over several turns, shown as it fills, and ends as the frame drawn at once", "[viewer][gl][bricks]")
{
    test::TempDir dir;
    ViewState o = options(dir.path());
    o.frame.mode = renderer::Mode::Ray;
    o.frame.sampling.bricking.size = 8;  // 27 bricks of the 24^3 ball
    Viewer v(o);
    settle(v);  // each frame whole, in one turn: bricks of 8 take well under the default budget
    REQUIRE_FALSE(v.streaming());
    const core::Image atOnce = v.frameImage();

    // No time a turn: one brick each. The frame starts again, and shows what it has so far.
    v.setStreamBudgetMs(0.0);
    v.setState(v.state());
    v.renderFrame();
    REQUIRE(v.streaming());
    CHECK(v.streaming()->next == 1);
    const std::size_t bricks = v.streaming()->drawn;
    CHECK(bricks > 8);
    CHECK(v.title().find("streaming bricks 1 of " + std::to_string(bricks)) != std::string::npos);
    const core::Image partial = v.frameImage();
    CHECK(difference(partial, atOnce) > 1e-3);
    v.requestScreenshot();  // waits for the whole frame
    for (std::size_t turn = 2; turn < bricks; ++turn) {
        v.renderFrame();
        REQUIRE(v.streaming());
        CHECK(v.streaming()->next == turn);
        CHECK_FALSE(v.lastScreenshot());
    }
    // A change starts the frame again.
    ViewState turned = v.state();
    turned.frame.camera.azimuth += 10.0;
    v.setState(turned);
    v.renderFrame();
    REQUIRE(v.streaming());
    CHECK(v.streaming()->next == 1);
    v.setState(v.state());
    std::size_t turns = 0;
    do {
        v.renderFrame();
        ++turns;
    } while (v.streaming() && turns < 1000);
    CHECK(turns == bricks);
    REQUIRE(v.lastScreenshot());
    // The finished frame is the frame drawn in one turn, to the bit.
    v.setStreamBudgetMs(Viewer::kStreamBudgetMs);
    const core::Image streamed = v.frameImage();
    v.setState(v.state());
    v.renderFrame();
    REQUIRE_FALSE(v.streaming());
    CHECK(difference(streamed, v.frameImage()) == 0.0);
    CHECK(difference(streamed, atOnce) > 1e-3);  // the turned view
}

// Not in the suite (hidden): the README's measurement of a volume over the texture limit
// streaming in the viewer. Run: xvfb_run.sh test_app_viewer "[measure]"
TEST_CASE("measure: the viewer's turns while the bricks of 2304 x 2304 x 96 stream", "[.][measure]")
{
    test::TempDir dir;
    ViewState o = options(dir.path());
    o.frame.volume = "synthetic:marschner-lobb:dims=2304x2304x96,type=uint8";
    o.frame.mode = renderer::Mode::Ray;
    o.frame.size = {800, 512};
    o.frame.camera.elevation = 30.0;
    o.frame.camera.azimuth = 20.0;
    const auto loading = std::chrono::steady_clock::now();
    Viewer v(o);
    const auto ms = [](auto from) { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - from).count(); };
    std::cout << "loaded in " << ms(loading) << " ms\n";
    // The first frame uploads its bricks as it goes; the next ones find them resident.
    for (const auto& [what, budget] : {std::pair{"first frame, streaming", Viewer::kStreamBudgetMs},
                                       {"next frame, in turns", Viewer::kStreamBudgetMs},
                                       {"next frame, at once", std::numeric_limits<double>::infinity()}}) {
        v.setStreamBudgetMs(budget);
        ViewState s = v.state();
        s.frame.camera.azimuth += 5.0;
        v.setState(s);
        const auto start = std::chrono::steady_clock::now();
        double longest = 0.0, firstTurn = 0.0;
        int turns = 0;
        do {
            const auto turn = std::chrono::steady_clock::now();
            v.renderFrame();
            if (turns == 0)
                firstTurn = ms(turn);
            else
                longest = std::max(longest, ms(turn));
            ++turns;
        } while (v.streaming());
        std::cout << what << ": " << turns << " turns, the first " << firstTurn << " ms, the longest after it " << longest
                  << " ms, done in " << ms(start) << " ms (" << v.title() << ")\n";
    }
}
