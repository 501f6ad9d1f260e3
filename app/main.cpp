// `cornrow` and `cornrow-egl`: one program, two GL providers (chosen at link time). Maps errors to
// the exit codes of ../shared/CLI.md: 0 success, 2 bad input or usage, 1 internal failure.

#include "app/commands.h"

#include "core/error.h"

#include <iostream>
#include <new>

namespace {

constexpr const char* kUsage = R"(usage: cornrow COMMAND [ARGS]

commands:
  info [SPEC] [--json]       dims, type, spacing, value range, histogram, GPU memory of a volume
  render [FLAGS]             render headless to PNG / float TIFF / stats JSON (see render flags)
  compare A B [--json]       RMSE, PSNR, max abs error, SSIM and cornrow measure of A against B
  bench --out DIR [FLAGS]    frame time and error against the reference for every mode:
                             --volume SPEC (repeatable) --modes axis2d,axis3d,view,ray
                             --slices LIST | --steps LIST (default 2,1,0.5) --azimuths LIST
                             (default 0,22.5,45) --frames N --size WxH (default 256x256)
                             --tf PRESET --lighting on|off --elevation DEG --projection P
                             --reference-step S (default 1/16) --window C,W
                             --early-exit A --render-scales LIST (default 1; e.g. 1,auto)
                             --classifications LIST (post, preintegrated; default post)
                             The report marks a PSNR the reference cannot back as "> X".
  help                       this text

volume SPEC: a .raw (with NAME.raw.json sidecar, or named name_WxHxD_TYPE.raw), .tif/.tiff,
  a folder of TIFFs, .nii/.nii.gz, or synthetic:NAME[:key=value,...] with NAME one of
  marschner-lobb sphere shells shepp-logan constant step slab ramp, keys n, dims=WxHxD,
  spacing=X,Y,Z, type, and per generator fm, alpha, radius, value, edge, count, axis, at.
  Without SPEC: the built-in default scene, synthetic:marschner-lobb:n=64.

render flags:
  --volume SPEC --mode axis2d|axis3d|view|ray|reference|slice (default view)
  --compositing dvr|mip|iso --iso VALUE --slices N --step S --window C,W
  --tf PRESET|FILE.json (ramp mid-band ct-bone ct-skin mri-brain brain-surface, and the stiff
                             narrow-band step surface-band)
  --classification post|preintegrated   DVR: classify samples (default), or each segment
                             between two samples from a pre-integrated 2D table
  --lighting
  --gradients rgb8|rgb16f|onthefly --gradient-filter central|sobel --show-gradients
  --target rgba32f|rgba16f|rgba8 --clip x0,y0,z0,x1,y1,z1 (normalised box)
  --opacity-correction on|off --jitter --early-exit A (default 0.998)
  --render-scale S|auto      draw at S of the resolution and upsample (auto: a pixel a voxel)
  --empty-space skip|sample  DVR: rays start at the first visible brick, slices are cut to the
                             visible bricks' bounds (default skip)
  --projection perspective|ortho --azimuth DEG --elevation DEG --zoom Z
  --size WxH --frames N --out FILE.png --out-float FILE.tif --stats FILE.json
  --reference-source grid|analytic           (--mode reference; step default 1/16; its own
                             error, against a render at twice the step, in --stats)
  --slice-axis x|y|z --slice-position F     (--mode slice)

exit codes: 0 success, 2 bad input or usage, 1 internal error
)";

}  // namespace

int main(int argc, char** argv)
{
    const std::vector<std::string> all(argv + 1, argv + argc);
    if (all.empty()) {
        std::cerr << kUsage;
        return 2;
    }
    const std::string command = all.front();
    const std::vector<std::string> args(all.begin() + 1, all.end());
    try {
        if (command == "help" || command == "--help" || command == "-h") {
            std::cout << kUsage;
            return 0;
        }
        if (command == "info")
            return cornrow::app::runInfo(args);
        if (command == "render")
            return cornrow::app::runRender(args);
        if (command == "compare")
            return cornrow::app::runCompare(args);
        if (command == "bench")
            return cornrow::app::runBench(args);
        throw cornrow::core::InputError("'" + command + "': unknown command (info, render, compare, bench, help)");
    } catch (const cornrow::core::InputError& e) {
        std::cerr << "cornrow " << command << ": " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << "cornrow " << command << ": out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "cornrow " << command << ": internal error (a bug, please report): " << e.what() << "\n";
        return 1;
    }
}
