// `cornrow render`: loads the volume, renders it headless into a float target, and writes the PNG,
// the float TIFF and the stats JSON. The only place where options, files and renderers meet.

#include "app/commands.h"
#include "app/render_options.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/gl/frame_timer.h"
#include "core/gl/framebuffer.h"
#include "core/gl/headless_context.h"
#include "core/gl/program_cache.h"
#include "core/gl/volume_texture.h"
#include "core/image_io.h"
#include "core/volume_statistics.h"
#include "datasets/volume_spec.h"
#include "slicer/slice_view.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

namespace cornrow::app {

namespace {

nlohmann::json statsJson(const RenderOptions& o, const core::Volume& volume,
                         const core::gl::FrameTimes& times, const core::gl::GlInfo& gl,
                         std::string_view backend, const core::IntensityWindow& window)
{
    nlohmann::json j;
    j["mode"] = toString(o.mode);
    j["compositing"] = o.mode == Mode::Slice ? nlohmann::json(nullptr) : nlohmann::json(toString(o.compositing));
    // A slice view samples one plane: no slice spacing, no sample distance along a ray.
    j["slices"] = 1;
    j["step"] = nullptr;
    j["sample_distance"] = nullptr;
    j["width"] = o.size.x;
    j["height"] = o.size.y;
    j["frames"] = o.frames;
    j["frame_ms"] = {{"median", times.medianMs}, {"p90", times.p90Ms}, {"min", times.minMs}, {"max", times.maxMs}};
    j["gpu_ms"] = {{"median", times.gpuMedianMs ? nlohmann::json(*times.gpuMedianMs) : nlohmann::json(nullptr)}};
    j["gl_renderer"] = gl.renderer;
    j["gl_version"] = gl.version;
    j["gl_backend"] = backend;
    j["window"] = {{"centre", window.centre}, {"width", window.width}};
    j["volume"] = {{"name", volume.name()},
                   {"dims", {volume.dims().x, volume.dims().y, volume.dims().z}},
                   {"spacing", {volume.spacing().x, volume.spacing().y, volume.spacing().z}},
                   {"type", core::toString(volume.type())}};
    return j;
}

void writeJson(const std::string& path, const nlohmann::json& json)
{
    core::writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << json.dump(2) << "\n";
        if (!out.flush())
            throw core::InputError(path + ": cannot write");
    });
}

}  // namespace

int runRender(const std::vector<std::string>& args)
{
    const RenderOptions o = parseRenderOptions(args);
    if (o.mode != Mode::Slice)
        throw core::InputError("--mode " + toString(o.mode) +
                               ": not in this build yet (available: slice; the slicer and the ray "
                               "caster are being built)");
    // Check the output folders before the work, not after it.
    for (const auto& path : {o.out, o.outFloat, o.stats})
        if (path) {
            const std::filesystem::path folder = std::filesystem::path(*path).parent_path();
            std::error_code ec;
            if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
                throw core::InputError(*path + ": folder '" + folder.string() + "' does not exist");
        }
    if (const auto unused = flagsWithoutEffect(o); !unused.empty()) {
        std::string list;
        for (const auto& flag : unused)
            list += (list.empty() ? "" : ", ") + flag;
        std::cerr << "cornrow render: warning: --mode " << toString(o.mode) << " ignores " << list << "\n";
    }

    const core::Volume volume = datasets::loadVolume(o.volume);
    core::IntensityWindow window;
    if (o.window) {
        window = *o.window;
    } else {
        const auto stats = core::computeStatistics(volume, 1);
        window = core::IntensityWindow::fromRange(stats.min, stats.max);
    }

    const auto context = core::gl::HeadlessContext::create();
    const core::gl::VolumeTexture texture(volume);
    const core::gl::Framebuffer target(o.size, core::gl::ColorFormat::RGBA32F);
    core::gl::ProgramCache programs;
    slicer::SliceView view(programs);
    const slicer::SliceViewSettings settings{o.sliceAxis, o.slicePosition, window};
    const auto times = core::gl::timeFrames(o.frames, context->info().timerQueriesTrusted,
                                            [&] { view.draw(texture, volume.extent(), settings, target); });
    const core::Image image = target.read();

    if (o.out)
        core::writePng(*o.out, image);
    if (o.outFloat)
        core::writeFloatTiff(*o.outFloat, image);
    if (o.stats)
        writeJson(*o.stats, statsJson(o, volume, times, context->info(), context->backend(), window));
    std::cout << "rendered " << toString(o.mode) << " of " << volume.name() << " at " << o.size.x << "x"
              << o.size.y << ": " << times.medianMs << " ms median of " << o.frames << " frame"
              << (o.frames == 1 ? "" : "s") << " on " << context->info().renderer;
    if (o.out)
        std::cout << " -> " << *o.out;
    std::cout << "\n";
    return 0;
}

}  // namespace cornrow::app
