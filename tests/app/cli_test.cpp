// The command line as a user meets it: exit codes, one-line messages naming the input, output
// files that are complete or absent. Runs the built executables.
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "renderer/mode.h"
#include "support/mricron_data.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/volume_writers.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace test = cornrow::test;
using cornrow::core::VoxelType;

namespace {

using Result = test::CommandResult;
using test::slurp;

Result run(const std::string& exe, const std::string& args) { return test::runCommand(exe, args); }

Result runCornrow(const std::string& args) { return run(CORNROW_EXE, args); }

// Exit 2, nothing on stdout, one line on stderr that contains `needle`.
void checkBadInput(const std::string& args, const std::string& needle)
{
    INFO("cornrow " << args);
    const Result r = runCornrow(args);
    INFO("stderr: " << r.err);
    CHECK_FALSE(r.signalled);
    CHECK(r.exitCode == 2);
    CHECK(r.err.find(needle) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

}  // namespace

TEST_CASE("usage, help and unknown commands", "[app]")
{
    CHECK(runCornrow("").exitCode == 2);
    const Result help = runCornrow("help");
    CHECK(help.exitCode == 0);
    CHECK(help.out.find("render") != std::string::npos);
    checkBadInput("frobnicate", "frobnicate");
}

TEST_CASE("info on the Marschner-Lobb volume prints its facts", "[app]")
{
    const Result r = runCornrow("info synthetic:marschner-lobb:n=64");
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("64 x 64 x 64") != std::string::npos);
    CHECK(r.out.find("float32") != std::string::npos);
    CHECK(r.out.find("histogram") != std::string::npos);
    CHECK(r.out.find("3D texture R32F: 1.00 MiB") != std::string::npos);
    const Result j = runCornrow("info synthetic:marschner-lobb:n=64 --json");
    REQUIRE(j.exitCode == 0);
    const auto json = nlohmann::json::parse(j.out);
    CHECK(json["dims"] == nlohmann::json({64, 64, 64}));
    CHECK(json["range"][0].get<double>() >= 0.0);
    CHECK(json["range"][1].get<double>() <= 1.0);
    CHECK(json["range"][1].get<double>() > 0.99);
    CHECK(json["analytic"] == true);
}

TEST_CASE("info on the Colin27 MRI from mricron-data", "[app][data]")
{
    const std::string path = test::mricronFile("ch2.nii.gz");
    const Result r = runCornrow(std::string("info ") + path + " --json");
    REQUIRE(r.exitCode == 0);
    const auto json = nlohmann::json::parse(r.out);
    CHECK(json["dims"] == nlohmann::json({181, 217, 181}));
    CHECK(json["spacing"] == nlohmann::json({1.0, 1.0, 1.0}));
    CHECK(json["type"] == "uint8");
    CHECK(json["orientation_source"] == "nifti sform");
    CHECK(json["range"][1].get<double>() > 100.0);
    // It renders: the mid-axial slice has brain in the middle and air in the corner.
    test::TempDir dir;
    const auto png = (dir / "ch2.png").string();
    REQUIRE(runCornrow(std::string("render --mode slice --volume ") + path + " --size 128x128 --out-float " + png + ".tif").exitCode == 0);
    const auto image = cornrow::core::readImage(png + ".tif");
    CHECK(image.at(64, 64).r > 0.1f);
    CHECK(image.at(2, 2).r < 0.05f);
}

TEST_CASE("render writes PNG, float TIFF and stats JSON", "[app]")
{
    test::TempDir dir;
    const auto png = (dir / "a.png").string(), tif = (dir / "a.tif").string(), stats = (dir / "a.json").string();
    const Result r = runCornrow("render --mode slice --volume synthetic:sphere:n=32 --size 64x48 --frames 3 --out " + png +
                             " --out-float " + tif + " --stats " + stats);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const auto image = cornrow::core::readImage(tif);
    CHECK(image.width() == 64);
    CHECK(image.height() == 48);
    CHECK(image.at(32, 24).r == Approx(1.0f));  // inside the sphere, window = data range
    CHECK(image.at(32, 1).r == 0.0f);
    CHECK(cornrow::core::readImage(png).width() == 64);
    const auto json = nlohmann::json::parse(slurp(stats));
    for (const char* key : {"mode", "compositing", "slices", "step", "sample_distance", "width", "height",
                            "frames", "frame_ms", "gpu_ms", "gl_renderer", "volume"})
        CHECK(json.contains(key));
    CHECK(json["frames"] == 3);
    CHECK(json["frame_ms"]["median"].get<double>() > 0.0);
    CHECK(json["volume"]["dims"] == nlohmann::json({32, 32, 32}));
    if (json["gl_renderer"].get<std::string>().find("llvmpipe") != std::string::npos)
        CHECK(json["gpu_ms"]["median"].is_null());
}

TEST_CASE("render's stats say which filter a frame used and why; auto takes the exact one for a narrow band", "[app]")
{
    test::TempDir dir;
    const auto stats = (dir / "a.json").string();
    struct Case {
        const char* flags;
        const char* used;
    };
    for (const Case& c : {Case{"--tf narrow-band", "exact"}, Case{"--tf mid-band", "hardware"},
                          Case{"--tf narrow-band --filter hardware", "hardware"}, Case{"--tf ramp --filter exact", "exact"}}) {
        const Result r = runCornrow(std::string("render --mode ray --volume synthetic:sphere:n=16 --size 16x16 --frames 1 ") +
                                    c.flags + " --stats " + stats);
        INFO(c.flags << "\n" << r.err);
        REQUIRE(r.exitCode == 0);
        const auto json = nlohmann::json::parse(slurp(stats));
        CHECK(json["filter"]["used"] == c.used);
        CHECK(!json["filter"]["reason"].get<std::string>().empty());
        CHECK((r.out.find("exact filter") != std::string::npos) == (std::string(c.used) == "exact"));
    }
    // The reference reads the field itself: no filter.
    REQUIRE(runCornrow("render --mode reference --volume synthetic:sphere:n=16 --size 16x16 --stats " + stats).exitCode == 0);
    CHECK(nlohmann::json::parse(slurp(stats))["filter"].is_null());
}

TEST_CASE("the slicer modes render the MRI lit and unlit and report their planes", "[app][data]")
{
    const std::string path = test::mricronFile("ch2.nii.gz");
    test::TempDir dir;
    for (const cornrow::renderer::Mode m : cornrow::renderer::kSlicerModes)
        for (const std::string extra : {" --azimuth 0", " --azimuth 45 --elevation 15 --lighting"}) {
            const std::string mode(cornrow::renderer::toString(m));
            INFO(mode << extra);
            const auto tif = (dir / "a.tif").string(), stats = (dir / "a.json").string();
            const Result r = runCornrow("render --volume " + std::string(path) + " --mode " + mode + extra +
                                        " --tf mri-brain --size 96x96 --out-float " + tif + " --stats " + stats);
            INFO(r.err);
            REQUIRE(r.exitCode == 0);
            const auto image = cornrow::core::readImage(tif);
            CHECK(image.at(48, 48).a > 0.3f);  // the head
            CHECK(image.at(1, 1).a < 0.01f);   // air around it
            const auto json = nlohmann::json::parse(slurp(stats));
            CHECK(json["mode"] == mode);
            CHECK(json["slices"].get<int>() > 100);
            CHECK(json["sample_distance"].get<double>() >= 1.0);
        }
}

TEST_CASE("the ray caster renders DVR, MIP and isosurfaces and reports its samples", "[app]")
{
    test::TempDir dir;
    const auto stats = (dir / "a.json").string();
    for (const std::string extra : {"--tf mid-band --lighting", "--compositing mip", "--compositing iso --iso 0.5 --lighting",
                                   "--tf mid-band --lighting --gradients onthefly --jitter --step 1/2"}) {
        INFO(extra);
        const Result r = runCornrow("render --mode ray --size 48x48 --azimuth 30 " + extra + " --stats " + stats);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const auto json = nlohmann::json::parse(slurp(stats));
        CHECK(json["mode"] == "ray");
        CHECK(json["samples_per_ray"].get<double>() > 1.0);
        CHECK(json["slices"].is_null());
    }
}

TEST_CASE("compare measures a render against the reference", "[app]")
{
    test::TempDir dir;
    const auto ref = (dir / "ref.tif").string(), ray = (dir / "ray.tif").string(), small = (dir / "small.png").string();
    const std::string scene = " --size 40x40 --azimuth 30 --tf mid-band --lighting";
    REQUIRE(runCornrow("render --mode reference" + scene + " --out-float " + ref).exitCode == 0);
    REQUIRE(runCornrow("render --mode ray" + scene + " --out-float " + ray).exitCode == 0);
    const Result r = runCornrow("compare " + ray + " " + ref + " --json");
    REQUIRE(r.exitCode == 0);
    const auto json = nlohmann::json::parse(r.out);
    for (const char* key : {"rmse", "psnr", "max_abs", "ssim", "cornrow"})
        CHECK(json.contains(key));
    CHECK(json["rmse"].get<double>() > 0.0);
    CHECK(json["psnr"].get<double>() > 30.0);
    CHECK(json["ssim"].get<double>() > 0.9);
    const Result self = runCornrow("compare " + ref + " " + ref);
    CHECK(self.exitCode == 0);
    CHECK(self.out.find("PSNR inf") != std::string::npos);
    REQUIRE(runCornrow("render --mode slice --size 20x20 --out " + small).exitCode == 0);
    checkBadInput("compare " + small + " " + ref, "sizes must match");
}

TEST_CASE("cornrow-egl renders the same picture through EGL", "[app][gl]")
{
    const std::string egl = CORNROW_EGL_EXE;
    if (egl.empty()) {
        WARN("built without EGL");
        return;
    }
    test::TempDir dir;
    const auto a = (dir / "a.tif").string(), b = (dir / "b.tif").string();
    REQUIRE(runCornrow("render --size 32x32 --out-float " + a).exitCode == 0);
    const Result r = run(egl, "render --size 32x32 --out-float " + b + " --stats " + (dir / "s.json").string());
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(cornrow::core::readImage(a).pixels() == cornrow::core::readImage(b).pixels());
    CHECK(nlohmann::json::parse(slurp(dir / "s.json"))["gl_backend"] == "egl");
}

TEST_CASE("every bad input is exit 2 with one line naming it", "[app]")
{
    test::TempDir dir;
    const auto d = [&](const std::string& name) { return (dir / name).string(); };
    const auto volume = test::makeTestVolume(VoxelType::UInt8, {4, 4, 4});
    const auto raw = [&](const std::string& name, const std::string& sidecar) {
        test::writeRaw(dir / name, volume);
        if (!sidecar.empty())
            std::ofstream(d(name) + ".json") << sidecar;
        return d(name);
    };
    checkBadInput("info " + d("missing.nii"), "missing.nii");
    checkBadInput("info " + raw("trunc.raw", R"({"dims": [4, 4, 8], "type": "uint8"})"), "truncated");
    checkBadInput("info " + raw("size.raw", R"({"dims": [4, 4, 2], "type": "uint8"})"), "size.raw");
    checkBadInput("info " + raw("type.raw", R"({"dims": [4, 4, 4], "type": "float64"})"), "float64");
    checkBadInput("info " + raw("zero.raw", R"({"dims": [0, 4, 4], "type": "uint8"})"), "zero.raw");
    checkBadInput("info " + raw("neg.raw", R"({"dims": [4, -4, 4], "type": "uint8"})"), "neg.raw");
    checkBadInput("info " + raw("ovf.raw", R"({"dims": [2000000000, 2000000000, 2000000000], "type": "float32"})"), "overflow");
    // Mapped, not read: a claim beyond the memory is first one beyond the file.
    checkBadInput("info " + raw("mem.raw", R"({"dims": [100000, 100000, 100000], "type": "uint8"})"), "(truncated?)");
    checkBadInput("info synthetic:teapot", "teapot");
    checkBadInput("info synthetic:sphere:n=0", "n=0");
    std::ofstream(d("junk.tif")) << "II*\0garbage";
    checkBadInput("info " + d("junk.tif"), "junk.tif");
    std::ofstream(d("junk.nii")) << std::string(400, 'x');
    checkBadInput("info " + d("junk.nii"), "junk.nii");
    std::ofstream(d("short.nii")) << "short";
    checkBadInput("info " + d("short.nii"), "short.nii");
    // GL limits: the renderers brick a volume beyond GL_MAX_3D_TEXTURE_SIZE, the 2D slice view
    // takes its two layers as 2D textures, which stop at GL_MAX_TEXTURE_SIZE (llvmpipe: 16384).
    checkBadInput("render --mode slice --volume synthetic:constant:dims=17000x1x1", "2D texture stacks");
    checkBadInput("render --bogus", "--bogus");
    checkBadInput("render --slices many", "--slices");
    checkBadInput("render --size", "--size");
    checkBadInput("render --tf " + d("none.json"), "none.json");
    checkBadInput("render --mode reference --reference-source analytic --volume " +
                      raw("v_4x4x4_uint8.raw", ""), "needs a synthetic volume");
    checkBadInput("compare " + d("none.png") + " " + d("none.tif"), "none.png");
    checkBadInput("compare " + d("junk.tif"), "two images");
    checkBadInput("render --mode ray --slices 10", "--slices");
    checkBadInput("render --mode view --compositing iso --iso 0.5", "--compositing iso");
    checkBadInput("render --mode view --lighting --gradients onthefly", "onthefly");
    checkBadInput("render --classification pre", "--classification");
    checkBadInput("render --mode ray --classification preintegrated --compositing mip", "--compositing mip");
    checkBadInput("render --mode view --classification preintegrated --opacity-correction off", "--opacity-correction off");
}

TEST_CASE("pre-integrated classification renders in every GPU mode; the reference reports its own error", "[app]")
{
    test::TempDir dir;
    const auto stats = (dir / "a.json").string(), tif = (dir / "a.tif").string();
    for (const cornrow::renderer::Mode m : cornrow::renderer::kGpuVolumeModes) {
        const std::string mode(cornrow::renderer::toString(m));
        INFO(mode);
        const Result r = runCornrow(std::string("render --mode ") + mode + " --classification preintegrated --tf narrow-band "
                                    "--lighting --size 32x32 --volume synthetic:marschner-lobb:n=16 --out-float " + tif +
                                    " --stats " + stats);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const auto json = nlohmann::json::parse(slurp(stats));
        CHECK(json["classification"] == "preintegrated");
        CHECK(json["reference_error"].is_null());
        const auto image = cornrow::core::readImage(tif);
        CHECK(image.at(16, 16).a > 0.0f);
    }
    const Result r = runCornrow("render --mode reference --tf narrow-band --size 24x24 --volume synthetic:marschner-lobb:n=16 "
                                "--stats " + stats);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("own error") != std::string::npos);
    const auto json = nlohmann::json::parse(slurp(stats));
    CHECK(json["classification"].is_null());
    CHECK(json["reference_error"]["compared_step"] == Approx(0.125));
    CHECK(json["reference_error"]["rmse"].get<double>() >= 0.0);
    CHECK(json["reference_error"]["rmse"].get<double>() < 0.01);
    // The reference integrates exactly whatever the classification: the flag has no effect there.
    const Result warned = runCornrow("render --mode reference --classification preintegrated --size 8x8 "
                                     "--volume synthetic:sphere:n=8");
    CHECK(warned.exitCode == 0);
    CHECK(warned.err.find("ignores --classification") != std::string::npos);
}

TEST_CASE("a failing render leaves no output file behind", "[app]")
{
    test::TempDir dir;
    const auto png = (dir / "a.png").string();
    checkBadInput("render --volume synthetic:nope --out " + png, "nope");
    checkBadInput("render --mode slice --volume synthetic:constant:dims=17000x1x1 --out " + png, "2D texture stacks");
    checkBadInput("render --out " + (dir / "no" / "a.png").string(), "does not exist");
    CHECK(std::filesystem::is_empty(dir.path()));
}

TEST_CASE("every combination of mode, compositing, lighting and gradient source renders or is refused", "[app][product]")
{
    // The whole product: a frame either renders (exit 0, an image) or is refused with exit 2 and
    // one line naming the flags in conflict; never exit 1 (a bug) or a signal.
    int rendered = 0, refused = 0;
    test::TempDir dir;
    for (const cornrow::renderer::Mode m : cornrow::renderer::kAllModes)
        for (const char* compositing : {"dvr", "mip", "iso"})
            for (const char* lighting : {"off", "on"})
                for (const char* gradients : {"rgb8", "rgb16f", "onthefly"}) {
                    const auto tif = (dir / "p.tif").string();
                    std::filesystem::remove(tif);
                    const std::string args = std::string("render --volume synthetic:marschner-lobb:n=8 --size 8x8 --step 1/2 --mode ") +
                                             std::string(cornrow::renderer::toString(m)) + " --compositing " + compositing + " --lighting " + lighting +
                                             " --gradients " + gradients + " --out-float " + tif;
                    INFO("cornrow " << args);
                    const Result r = runCornrow(args);
                    INFO("stderr: " << r.err);
                    CHECK_FALSE(r.signalled);
                    REQUIRE((r.exitCode == 0 || r.exitCode == 2));
                    if (r.exitCode == 0) {
                        ++rendered;
                        CHECK(std::filesystem::exists(tif));
                    } else {
                        ++refused;
                        CHECK_FALSE(std::filesystem::exists(tif));
                        CHECK(r.err.find("--mode") != std::string::npos);  // the flags in conflict are named
                        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
                    }
                }
    // What is refused, by kind: slicers and isosurfaces (3 x 2 x 3), slicers lit on the fly
    // (3 x dvr), and nothing else.
    CHECK(refused == 18 + 3);
    CHECK(rendered == 108 - refused);
}

TEST_CASE("the same flags give the same image from render and from bench", "[app][bench]")
{
    test::TempDir dir;
    const std::string frame = "--volume synthetic:marschner-lobb:n=16 --size 40x32 --tf mid-band --lighting --elevation 20 "
                              "--clip 0,0,0,1,0.8,1 --empty-space sample --frames 1";
    for (const char* mode : {"axis2d", "view", "ray"}) {
        INFO(mode);
        const auto benchDir = dir / (std::string("bench-") + mode);
        const Result b = runCornrow("bench " + frame + " --modes " + mode + " --steps 1/2 --azimuths 30 --images --out " +
                                    benchDir.string());
        INFO(b.err);
        REQUIRE(b.exitCode == 0);
        const auto json = nlohmann::json::parse(slurp(benchDir / "results.json"));
        REQUIRE(json["rows"].size() == 1);
        const auto tif = (dir / (std::string(mode) + ".tif")).string();
        REQUIRE(runCornrow("render " + frame + " --mode " + mode + " --step 1/2 --azimuth 30 --out-float " + tif).exitCode == 0);
        const auto fromBench = cornrow::core::readImage(benchDir / json["rows"][0]["image"].get<std::string>());
        const auto fromRender = cornrow::core::readImage(tif);
        CHECK(cornrow::core::rmse(fromBench, fromRender, cornrow::core::Channels::Rgba) < 1e-6);
        CHECK(cornrow::core::rmse(fromRender, cornrow::core::Image(40, 32)) > 0.01);  // a picture, not a blank
    }
}

TEST_CASE("help and --version come from the one flag table, and the README and docs/cli.md hold it", "[app]")
{
    const Result render = runCornrow("render --help"), bench = runCornrow("bench --help");
    REQUIRE(render.exitCode == 0);
    REQUIRE(bench.exitCode == 0);
    CHECK(render.out.find("--classification post|preintegrated") != std::string::npos);
    // The help wraps at 100 columns: read it as one line.
    const std::string renderLine = std::regex_replace(render.out, std::regex("\\s+"), " ");
    CHECK(renderLine.find("(default ramp)") != std::string::npos);
    CHECK(renderLine.find("--view anterior|posterior|left|right|superior|inferior") != std::string::npos);
    CHECK(bench.out.find("--modes (or --mode)") != std::string::npos);
    CHECK(bench.out.find("(default 0,22.5,45)") != std::string::npos);
    CHECK(bench.out.find("--empty-space skip|sample,...") != std::string::npos);
    CHECK(runCornrow("--version").out.rfind("cornrow ", 0) == 0);
    // The README's flag table is the table's own Markdown, unchanged.
    const Result table = runCornrow("help --markdown");
    REQUIRE(table.exitCode == 0);
    for (const char* doc : {"/README.md", "/docs/cli.md"}) {
        INFO(doc);
        CHECK(slurp(std::string(CORNROW_SOURCE_DIR) + doc).find(table.out) != std::string::npos);
    }
    for (const char* command : {"info --help", "compare --help", "render --help", "bench --help"}) {
        INFO(command);
        CHECK(runCornrow(command).exitCode == 0);
    }
}

TEST_CASE("a bench over gradient filters shades each row with its own filter, as render does", "[app][bench]")
{
    test::TempDir dir;
    const std::string frame = "--volume synthetic:marschner-lobb:n=16 --size 32x32 --tf mid-band --lighting --elevation 20 "
                              "--frames 1 --step 1/2 --azimuth 30";
    const auto benchDir = dir / "bench";
    const Result b = runCornrow("bench " + frame + " --modes view --gradient-filter central,sobel --images --out " + benchDir.string());
    INFO(b.err);
    REQUIRE(b.exitCode == 0);
    const auto json = nlohmann::json::parse(slurp(benchDir / "results.json"));
    REQUIRE(json["rows"].size() == 2);
    std::vector<cornrow::core::Image> images;
    for (const auto& row : json["rows"]) {
        const std::string filter = row["scene"].get<std::string>().find("sobel") != std::string::npos ? "sobel" : "central";
        const auto tif = (dir / (filter + ".tif")).string();
        REQUIRE(runCornrow("render " + frame + " --mode view --gradient-filter " + filter + " --out-float " + tif).exitCode == 0);
        const auto fromBench = cornrow::core::readImage(benchDir / row["image"].get<std::string>());
        INFO(filter);
        CHECK(cornrow::core::rmse(fromBench, cornrow::core::readImage(tif), cornrow::core::Channels::Rgba) < 1e-6);
        images.push_back(fromBench);
    }
    CHECK(cornrow::core::rmse(images[0], images[1]) > 1e-4);  // the filters do shade differently
}

TEST_CASE("render: the slicers' default planes, errors that name their flag, what the reference ignores", "[app]")
{
    test::TempDir dir;
    // One plane per voxel layer by default, whatever the spacing (16 layers of 4 mm along z).
    const auto stats = (dir / "s.json").string();
    REQUIRE(runCornrow("render --mode axis2d --volume synthetic:constant:dims=16x16x16,spacing=1,1,4 --size 16x16 "
                       "--stats " + stats).exitCode == 0);
    CHECK(nlohmann::json::parse(slurp(stats))["slices"] == 16);
    checkBadInput("render --tf nosuch", "--tf");
    // The reference integrates exactly whatever the classification: it renders, with a warning.
    const Result r = runCornrow("render --mode reference --classification preintegrated --compositing mip --size 8x8 "
                                "--volume synthetic:sphere:n=8");
    CHECK(r.exitCode == 0);
    CHECK(r.err.find("ignores --classification") != std::string::npos);
}

TEST_CASE("render warns when the image is black and names the likely cause", "[app]")
{
    const std::string base = "render --volume synthetic:sphere:n=16 --size 16x16 ";
    const Result above = runCornrow(base + "--mode slice --window 1e30,0");
    CHECK(above.exitCode == 0);
    CHECK(above.err.find("the image is black") != std::string::npos);
    CHECK(above.err.find("--window") != std::string::npos);
    const Result iso = runCornrow(base + "--mode ray --compositing iso --iso 5");
    CHECK(iso.exitCode == 0);
    CHECK(iso.err.find("--iso") != std::string::npos);
    const Result above1 = runCornrow(base + "--mode ray --window -10,1 --tf narrow-band");  // every value at t = 1
    CHECK(above1.err.find("has no opacity where the window (--window) puts the data (t 1 to 1)") != std::string::npos);
    // A speck: a sphere of radius 0.01 of the box in a 256x256 image (144 pixels show).
    const Result speck = runCornrow("render --volume synthetic:sphere:n=64,radius=0.01 --size 256x256 --mode ray --projection ortho");
    CHECK(speck.exitCode == 0);
    CHECK(speck.err.find("the image is nearly black (") != std::string::npos);
    const Result seen = runCornrow(base + "--mode ray");  // a picture: no warning
    CHECK(seen.exitCode == 0);
    CHECK(seen.err.find("black") == std::string::npos);
}

TEST_CASE("render: a CT preset brings its window in Hounsfield units; --window beside it, or a bad --view, is refused", "[app]")
{
    const test::TempDir dir;
    const std::string base = "render --volume synthetic:sphere:n=16 --size 16x16 --mode ray ";
    const Result ct = runCornrow(base + "--tf ct-bone --stats " + (dir / "s.json").string());
    REQUIRE(ct.exitCode == 0);
    std::ifstream in(dir / "s.json");
    const auto stats = nlohmann::json::parse(in);
    CHECK(stats["window"]["centre"].get<double>() == Approx(1000.0));
    CHECK(stats["window"]["width"].get<double>() == Approx(4000.0));
    const Result both = runCornrow(base + "--tf ct-bone --window 0,100");
    CHECK(both.exitCode == 2);
    CHECK(both.err.find("--window 0,100 with --tf ct-bone") != std::string::npos);
    const Result view = runCornrow(base + "--view front");
    CHECK(view.exitCode == 2);
    CHECK(view.err.find("--view") != std::string::npos);
}

TEST_CASE("render's outputs are all or nothing: one that cannot be written stops it before any is", "[app]")
{
    const test::TempDir dir;
    std::filesystem::create_directory(dir / "dir.tif");
    const Result r = runCornrow("render --size 8x8 --out " + (dir / "a.png").string() + " --out-float " + (dir / "dir.tif").string());
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("is a folder, not a file to write") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "a.png"));
    const Result tf = runCornrow("render --size 8x8 --tf " + dir.path().string() + "/dir.tif.json");
    CHECK(tf.exitCode == 2);
}

TEST_CASE("a lit volume whose gradient volume does not fit memory renders bricked, its gradients made by brick", "[app][bricks]")
{
    test::TempDir dir;
    // ML 64^3: its gradient volume takes 4 MiB; CORNROW_MEMORY_LIMIT=2 allows 2.
    const std::string scene = "--size 64x64 --lighting --azimuth 30 --elevation 20 --early-exit 1 ";
    const auto limited = [&](const std::string& args) {
        return run("env", std::string("CORNROW_MEMORY_LIMIT=2 '") + CORNROW_EXE + "' render " + args);
    };
    for (const cornrow::renderer::Mode m : cornrow::renderer::kGpuVolumeModes) {
        const std::string mode(cornrow::renderer::toString(m));
        for (const std::string gradients : {"rgb16f", "rgb8"}) {
            INFO(mode << ", --gradients " << gradients);
            const std::string flags = scene + "--mode " + mode + " --gradients " + gradients + " ";
            const std::string whole = (dir / (mode + gradients + "_whole.tif")).string();
            REQUIRE(runCornrow("render " + flags + "--out-float " + whole).exitCode == 0);
            // Bricked on its own (at the default size), and at a size that does not divide the volume.
            for (const std::string bricks : {"", "--brick-size 17 "}) {
                INFO("bricks: '" << bricks << "'");
                const std::string out = (dir / (mode + gradients + "_limited.tif")).string();
                const std::string stats = (dir / "stats.json").string();
                const Result r = limited(flags + bricks + "--stats " + stats + " --out-float " + out);
                INFO(r.err);
                REQUIRE(r.exitCode == 0);
                const auto json = nlohmann::json::parse(slurp(stats));
                CHECK(json["memory"]["brick_size"].get<int>() == (bricks.empty() ? 128 : 17));
                CHECK(cornrow::core::rmse(cornrow::core::readImage(out), cornrow::core::readImage(whole),
                                          cornrow::core::Channels::Rgba) <= 1e-5);
            }
        }
    }
    // What needs them all at once is refused, in one line: the lit reference.
    const Result reference = limited(scene + "--mode reference --out " + (dir / "ref.png").string());
    CHECK(reference.exitCode == 2);
    CHECK(reference.err.find("its gradient volume needs 4 MiB") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "ref.png"));
}
