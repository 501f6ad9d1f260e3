// The README's table of bad input, row by row: each row's files are made in a fresh folder, its
// example runs there as a user would type it (through bash, with `cornrow` the built executable),
// and the answer must be exit 2, nothing on stdout, one line on stderr that holds the row's
// answer, no output file left behind, and a peak resident memory far below what the input claims
// (the whole process, from wait4). The table in the README is generated from these rows
// (scripts/bad_input_table.sh writes it; this test requires the two equal).

#include "support/bad_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/volume_writers.h"

#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace test = cornrow::test;
using cornrow::core::VoxelType;

namespace {

struct Row {
    std::string group;    // the table's section: files, JSON, flags, sizes, GL, outputs, compare
    std::string input;    // what is wrong, in a user's words
    std::string example;  // the command, as typed in the folder `make` fills ("cornrow ..." with env first)
    std::string answer;   // what stderr must contain
    std::function<void(const fs::path&)> make = nullptr;  // fills the folder (none: nothing to make)
    std::vector<std::string> mustNotExist = {};  // outputs the command named
};

void text(const fs::path& path, const std::string& content) { std::ofstream(path, std::ios::binary) << content; }

void rawWithSidecar(const fs::path& dir, const std::string& name, const std::string& sidecar)
{
    test::writeRaw(dir / name, test::makeTestVolume(VoxelType::UInt8, {4, 4, 4}));
    text(dir / (name + ".json"), sidecar);
}

// A label volume of ids 0 to 3 (4 x 4 x 4, uint8), as NIfTI.
// A 4D NIfTI of two 4x4x4 frames.
void twoFrames(const fs::path& path)
{
    const auto v = test::makeTestVolume(VoxelType::UInt8, {4, 4, 4});
    test::NiftiHeader h = test::niftiHeaderFor(v);
    h.dim[0] = 4;
    h.dim[4] = 2;
    std::vector<std::byte> two(128, std::byte{7});
    test::writeNiftiFile(path, h, two, false, false);
}

void labelVolume(const fs::path& path)
{
    cornrow::core::Volume v("labels", {4, 4, 4}, {1, 1, 1}, VoxelType::UInt8);
    for (std::size_t i = 0; i < v.voxelCount(); ++i)
        v.setValue(i, static_cast<double>(i % 4));
    test::writeNifti(path, v, false, false);
}

std::string manyPoints(int n)
{
    std::string points;
    for (int i = 0; i < n; ++i)
        points += (i ? "," : "") + std::string("[") + std::to_string(static_cast<double>(i) / (n - 1)) + ",1,1,1,0.5]";
    return R"({"points": [)" + points + "]}";
}

void twoPngs(const fs::path& dir)
{
    const std::string cornrow = CORNROW_EXE;
    REQUIRE(test::runCommand(cornrow, "render --size 32x32 --out " + (dir / "a.png").string()).exitCode == 0);
    REQUIRE(test::runCommand(cornrow, "render --size 16x16 --out " + (dir / "b.png").string()).exitCode == 0);
}

const std::vector<Row>& rows()
{
    static const std::vector<Row> table = {
        // Files
        {"files", "a volume file that does not exist", "cornrow info missing.nii", "missing.nii: no such file or folder"},
        {"files", "a FIFO, or a link to a device, named as a volume", "cornrow info fifo.nii", "fifo.nii: not a regular file (a FIFO, a device",
         [](const fs::path& d) { REQUIRE(mkfifo((d / "fifo.nii").c_str(), 0600) == 0); }},
        {"files", "NIfTI: not a NIfTI-1 file", "cornrow info junk.nii", "junk.nii: not a NIfTI file (sizeof_hdr is 2021161080, expected 348 or 540)",
         [](const fs::path& d) { text(d / "junk.nii", std::string(400, 'x')); }},
        {"files", "NIfTI: a header claiming 9 GB of voxels in a file of 608 bytes", "cornrow info claims.nii",
         "truncated: expected 9000000000 bytes of voxel data, found 256",
         [](const fs::path& d) { test::writeOverclaimingNifti(d / "claims.nii", false); }},
        {"files", "NIfTI: a gzip stream claiming more than 1032 times its size (deflate's most)", "cornrow info claims.nii.gz",
         "claims.nii.gz: declares 9000000352 bytes of voxels, more than its",
         [](const fs::path& d) { test::writeOverclaimingNifti(d / "claims.nii.gz", true); }},
        {"files", "NIfTI: a .nii.gz cut before its gzip trailer", "cornrow info cut.nii.gz",
         "truncated: the gzip stream ends before its trailer",
         [](const fs::path& d) { test::writeNiftiWithoutGzipTrailer(d / "cut.nii.gz"); }},
        {"files", "TIFF: not a TIFF", "cornrow info junk.tif", "junk.tif: not a TIFF file",
         [](const fs::path& d) { text(d / "junk.tif", std::string("II*\0garbage", 11)); }},
        {"files", "TIFF: a page claiming 65536 x 65536 pixels in a few hundred bytes", "cornrow info huge.tif",
         "huge.tif: declares 4294967296 bytes of pixels, more than its", [](const fs::path& d) { test::writeOverclaimingTiff(d / "huge.tif"); }},
        {"files", "TIFF: tiles of 16 x 2^28 pixels for an 8 x 8 page", "cornrow info tiles.tif",
         "tiles.tif: page 1: one tile: declares 4294967296 bytes",
         [](const fs::path& d) { test::writeOverclaimingTileTiff(d / "tiles.tif"); }},
        {"files", "RAW: no sidecar, and a name without its dims and type", "cornrow info data.raw",
         "no sidecar data.raw.json and the name does not follow name_WxHxD_TYPE.raw",
         [](const fs::path& d) { text(d / "data.raw", std::string(64, '\0')); }},
        {"files", "RAW: fewer bytes than the sidecar's dims need", "cornrow info short.raw",
         "short.raw: file has 64 bytes, but dims 4x4x8 of uint8",
         [](const fs::path& d) { rawWithSidecar(d, "short.raw", R"({"dims": [4, 4, 8], "type": "uint8"})"); }},
        {"files", "RAW: a header_bytes near 2^64", "cornrow info wrap.raw",
         "\"header_bytes\" 18446744073709551600 is more than the file's 64 bytes",
         [](const fs::path& d) {
             rawWithSidecar(d, "wrap.raw", R"({"dims": [4, 4, 4], "type": "uint8", "header_bytes": 18446744073709551600})");
         }},
        {"files", "RAW: a voxel type cornrow does not read", "cornrow info type.raw",
         "type.raw.json: unsupported voxel type \"float64\"",
         [](const fs::path& d) { rawWithSidecar(d, "type.raw", R"({"dims": [4, 4, 4], "type": "float64"})"); }},
        {"files", "DICOM: a series with a slice missing (pydicom's CT2)",
         "cornrow info /usr/lib/python3/dist-packages/pydicom/data/test_files/dicomdirtests/77654033/CT2",
         "CT2: irregular gaps between slices: 202.5 mm between 17106 and 17136"},
        {"files", "DICOM: localizers in turning orientations (pydicom's MR700)",
         "cornrow info /usr/lib/python3/dist-packages/pydicom/data/test_files/dicomdirtests/98892003/MR700",
         "MR700: slices in different orientations (6 of 7 differ from 4467's ImageOrientationPatient"},
        {"files", "DICOM: a file on which GDCM aborts (pydicom's DICOMDIR-nooffset; Debian's GDCM keeps its assertions)",
         "cornrow info /usr/lib/python3/dist-packages/pydicom/data/test_files/dicomdirtests/DICOMDIR-nooffset",
         "DICOMDIR-nooffset: GDCM could not read it (it stopped with signal 6, SIGABRT"},
        {"files", "NRRD: a gzip stream claiming more than 1032 times its size", "cornrow info claims.nrrd",
         "claims.nrrd: declares 9000000000 bytes of voxels, more than its 6 bytes can hold",
         [](const fs::path& d) {
             text(d / "claims.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3000 3000 1000\nencoding: gzip\n\nabcdef");
         }},
        {"files", "MetaImage: a header claiming 18 GB in a file of 106 bytes", "cornrow info claims.mha",
         "claims.mha: truncated: expected 18000000000 bytes of voxel data after byte 103, found 3",
         [](const fs::path& d) {
             text(d / "claims.mha", "ObjectType = Image\nNDims = 3\nDimSize = 3000 3000 1000\nElementType = MET_USHORT\n"
                                    "ElementDataFile = LOCAL\nabc");
         }},
        {"files", "MetaImage: data in several files", "cornrow info list.mhd",
         "list.mhd: data in several files (ElementDataFile = LIST) is not supported",
         [](const fs::path& d) {
             text(d / "list.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nElementDataFile = LIST\n");
         }},
        {"files", "NIfTI: a frame past a 4D file's last", "cornrow info bold.nii --frame 3",
         "bold.nii: --frame 3: the file holds 2 volumes (frames 0 to 1)",
         [](const fs::path& d) { twoFrames(d / "bold.nii"); }},
        {"files", "label table: an MRIcron .lut of the wrong size", "cornrow render --labelmap labels.nii --lut short.lut --out a.png",
         "short.lut: an MRIcron colour table is 768 bytes (256 red, then green, then blue), this one is 700",
         [](const fs::path& d) {
             labelVolume(d / "labels.nii");
             text(d / "short.lut", std::string(700, '\x01'));
         },
         {"a.png"}},
        {"files", "label table: the volume holds a label its table lacks", "cornrow render --labelmap labels.nii --lut two.txt --out a.png",
         "labels.nii: label 3 is not in its table two.txt (ids up to 2)",
         [](const fs::path& d) {
             labelVolume(d / "labels.nii");
             text(d / "two.txt", "1 One\n2 Two\n");
         },
         {"a.png"}},
        {"files", "label volume: a float volume of values that are not whole numbers", "cornrow render --labelmap float.nii --out a.png",
         "float.nii: voxel (1, 0, 0) holds 0.5; a label volume holds whole numbers from 0 to 65535",
         [](const fs::path& d) {
             cornrow::core::Volume v("float", {4, 4, 4}, {1, 1, 1}, VoxelType::Float32);
             v.setValue(1, 0.5);
             test::writeNifti(d / "float.nii", v, false, false);
         },
         {"a.png"}},
        {"files", "overlay: a volume with a dimension of 0", "cornrow render --overlay empty.nii --out a.png",
         "--overlay empty.nii: ",
         [](const fs::path& d) {
             const auto v = test::makeTestVolume(VoxelType::UInt8, {4, 4, 4});
             test::NiftiHeader h = test::niftiHeaderFor(v);
             h.dim[2] = 0;
             test::writeNiftiFile(d / "empty.nii", h, {}, false, false);
         },
         {"a.png"}},
        {"files", "overlay: a 4D file (an overlay is one volume)", "cornrow render --overlay bold.nii --out a.png",
         "--overlay bold.nii: holds 2 volumes (a 4D file); an overlay is one volume",
         [](const fs::path& d) { twoFrames(d / "bold.nii"); },
         {"a.png"}},
        {"files", "overlay: a label volume (ids are never interpolated)",
         "cornrow render --overlay /usr/share/mricron/templates/aal.nii.gz --out a.png",
         "--overlay /usr/share/mricron/templates/aal.nii.gz: holds labels (NIfTI intent label), ids that are never interpolated: "
         "give it as --labelmap",
         {}, {"a.png"}},
        {"files", "RAW: the file shrinks while it is read (another program truncates it, a share drops it)",
         "cornrow render --volume v_1024x1024x1024_uint16.raw --mode ray --brick-size 32 --gpu-budget 2 --out a.png & sleep 0.5; "
         "truncate -s 1000 v_1024x1024x1024_uint16.raw; wait $!",
         "v_1024x1024x1024_uint16.raw: the file shrank while it was read (now 1000 bytes",
         // 2 GiB of holes: no disk, and a first pass over them of some seconds, well past the cut.
         [](const fs::path& d) {
             std::ofstream(d / "v_1024x1024x1024_uint16.raw").close();
             fs::resize_file(d / "v_1024x1024x1024_uint16.raw", std::uintmax_t{2} << 30);
         },
         {"a.png"}},
        {"files", "RAW: a sidecar spacing of 1e308 (the box's extent overflows)", "cornrow render --volume wide.raw --mode reference --out a.png",
         "wide.raw: spacing 1e+308,1e+308,1e+308 is outside 1e-12 to 1e+09 mm",
         [](const fs::path& d) { rawWithSidecar(d, "wide.raw", R"({"dims": [4, 4, 4], "type": "uint8", "spacing": [1e308, 1e308, 1e308]})"); },
         {"a.png"}},
        {"files", "a symbolic link loop named as a volume", "cornrow info loop.nii", "loop.nii: a loop of symbolic links",
         [](const fs::path& d) {
             fs::create_symlink("loop2.nii", d / "loop.nii");
             fs::create_symlink("loop.nii", d / "loop2.nii");
         }},
        {"files", "a symbolic link to nothing", "cornrow info dangling.nii", "dangling.nii: a symbolic link to 'gone.nii', which does not exist",
         [](const fs::path& d) { fs::create_symlink("gone.nii", d / "dangling.nii"); }},
        // JSON
        {"JSON", "a sidecar with text after its JSON object", "cornrow info trailing.raw", "not valid JSON",
         [](const fs::path& d) { rawWithSidecar(d, "trailing.raw", R"({"dims": [4, 4, 4], "type": "uint8"} garbage)"); }},
        {"JSON", "a sidecar that is a folder", "cornrow info folder.raw", "the sidecar is not a regular file",
         [](const fs::path& d) {
             test::writeRaw(d / "folder.raw", test::makeTestVolume(VoxelType::UInt8, {4, 4, 4}));
             fs::create_directory(d / "folder.raw.json");
         }},
        {"JSON", "a sidecar of 10 MB nested 5 million deep", "cornrow info deep.raw", "deep.raw.json: JSON nested deeper than 64 levels",
         [](const fs::path& d) { rawWithSidecar(d, "deep.raw", std::string(5'000'000, '[') + std::string(5'000'000, ']')); }},
        {"JSON", "a transfer function that is not JSON", "cornrow render --tf broken.json --out a.png", "not valid JSON",
         [](const fs::path& d) { text(d / "broken.json", R"({"points": [[0, 1, 1, 1, 1]})"); }, {"a.png"}},
        {"JSON", "a transfer function whose points do not ascend", "cornrow render --tf descending.json --out a.png",
         "descending.json: transfer function point 1 has t smaller than the point before",
         [](const fs::path& d) { text(d / "descending.json", R"({"points": [[0.5, 0, 0, 0, 0], [0.2, 1, 1, 1, 1]]})"); },
         {"a.png"}},
        {"JSON", "a transfer function of more than 65536 points", "cornrow render --tf many.json --out a.png",
         "more than the 65536 cornrow takes", [](const fs::path& d) { text(d / "many.json", manyPoints(70000)); }, {"a.png"}},
        {"JSON", "a transfer-function file over 16 MiB", "cornrow render --tf huge.json --out a.png",
         "more than the 16 MiB such a file may have",
         [](const fs::path& d) { text(d / "huge.json", R"({"points": [[0, 1, 1, 1, 1]]})" + std::string(17u << 20, ' ')); },
         {"a.png"}},
        {"JSON", "a 2D transfer function with a box outside its axes", "cornrow render --tf2d box.json --out a.png",
         "box.json: box 0 spans t [0.5, 1.5], outside its axis: expected 0 <= t0 < t1 <= 1",
         [](const fs::path& d) { text(d / "box.json", R"({"boxes": [{"t": [0.5, 1.5], "g": [0, 1], "rgba": [1, 1, 1, 1]}]})"); },
         {"a.png"}},
        {"JSON", "a 2D transfer function without boxes", "cornrow render --tf2d '{\"boxes\": []}' --out a.png",
         "--tf2d: a 2D transfer function needs at least one box", {}, {"a.png"}},
        {"JSON", "a transfer-function preset that does not exist", "cornrow render --tf rainbow",
         "'rainbow': unknown transfer-function preset"},
        // Flags and specs
        {"flags", "an unknown flag", "cornrow render --bogus", "--bogus: unknown flag for render"},
        {"flags", "a value outside its range", "cornrow render --size 0x10", "--size: expected an integer in 1..16384, got '0'"},
        {"flags", "a flag given twice", "cornrow render --frames 2 --frames 3", "--frames: given twice"},
        {"flags", "--show-labels: a name or pattern no label has", "cornrow render --labelmap labels.nii --show-labels 'Cerebelum*' --out a.png",
         "--show-labels Cerebelum*: no label of generated is named 'Cerebelum*'",
         [](const fs::path& d) { labelVolume(d / "labels.nii"); },
         {"a.png"}},
        {"flags", "--lut without a label volume", "cornrow render --lut two.txt --out a.png",
         "--lut two.txt: a colour table needs a label volume (--labelmap FILE)",
         [](const fs::path& d) { text(d / "two.txt", "1 One\n2 Two\n"); },
         {"a.png"}},
        {"flags", "--overlay-op before any --overlay", "cornrow render --overlay-op max --out a.png",
         "--overlay-op: qualifies the --overlay given before it, and none was", {}, {"a.png"}},
        {"flags", "an operator a mode cannot do: overlays in MIP", "cornrow render --overlay synthetic:sphere:n=8 --compositing mip --out a.png",
         "--overlay synthetic:sphere:n=8 with --compositing mip: overlays and gradient-magnitude classification are drawn in DVR", {},
         {"a.png"}},
        {"flags", "a 2D transfer function pre-integrated", "cornrow render --tf2d '{\"boxes\": [{\"t\": [0, 1], \"g\": [0, 1], "
         "\"rgba\": [1, 1, 1, 1]}]}' --classification preintegrated --out a.png",
         "with --classification preintegrated: overlays and gradient-magnitude classification classify each sample", {}, {"a.png"}},
        {"flags", "more overlays than a frame takes", "cornrow render --overlay synthetic:sphere:n=4 --overlay synthetic:sphere:n=4 "
         "--overlay synthetic:sphere:n=4 --overlay synthetic:sphere:n=4 --overlay synthetic:sphere:n=4 --overlay synthetic:sphere:n=4 "
         "--overlay synthetic:sphere:n=4 --overlay synthetic:sphere:n=4 --overlay synthetic:sphere:n=4 --out a.png",
         "9 overlays shown, more than the 8 a frame takes", {}, {"a.png"}},
        {"flags", "an argument holding control characters (written escaped, on one line)", "cornrow render $'--fr\\names'",
         "--fr\\names: unknown flag"},
        {"flags", "a combination a mode cannot render", "cornrow render --mode axis2d --compositing iso",
         "--mode axis2d with --compositing iso"},
        {"flags", "an unknown generator", "cornrow info synthetic:teapot", "unknown synthetic volume 'teapot'"},
        {"flags", "a number no double holds", "cornrow info synthetic:sphere:spacing=1e400,1,1", "positive, finite numbers"},
        {"flags", "a fraction whose quotient no double holds", "cornrow render --azimuth 1e308/1e-300 --out a.png",
         "--azimuth: expected a fraction whose value is finite", {}, {"a.png"}},
        {"flags", "a window beyond float's range (the shaders' numbers)", "cornrow render --window 0,1e39 --out a.png",
         "--window: expected a centre and width within float's range", {}, {"a.png"}},
        {"flags", "a pan of 10^300 image widths", "cornrow render --pan 1e300,1e300 --out a.png",
         "--pan: expected X,Y within -1000 to 1000", {}, {"a.png"}},
        {"flags", "a zoom of 0", "cornrow render --zoom 0 --out a.png", "--zoom: expected a zoom from 1e-6 to 1e6", {}, {"a.png"}},
        {"flags", "spacings 10^600 apart", "cornrow render --mode axis3d --volume synthetic:sphere:spacing=1e-300,1,1e300 --out a.png",
         "spacing 1e-300,1,1e+300 is outside 1e-12 to 1e+09 mm", {}, {"a.png"}},
        {"flags", "one spacing 10^5 times another", "cornrow render --volume synthetic:sphere:spacing=1,1,1e5 --out a.png",
         "spacing 1,1,100000 has one axis more than 10000 times another", {}, {"a.png"}},
        {"flags", "a memory limit that is not a number", "CORNROW_MEMORY_LIMIT=garbage cornrow info synthetic:sphere",
         "CORNROW_MEMORY_LIMIT: expected a whole number of MiB, 1 or more, got 'garbage'"},
        {"flags", "a help topic that does not exist", "cornrow help nosuchtopic", "'nosuchtopic': no such help topic"},
        // Sizes
        {"sizes", "dims beyond the memory", "cornrow info synthetic:sphere:n=100000",
         "needs 3814697265 MiB, more than this machine allows"},
        {"sizes", "an image beyond the memory budget", "CORNROW_MEMORY_LIMIT=2 cornrow render --size 1024x1024 --out a.png",
         "an image of 1024x1024 needs 16 MiB, more than this machine allows (2 MiB: CORNROW_MEMORY_LIMIT)", {}, {"a.png"}},
        {"sizes", "a lit reference whose gradient volume is beyond the memory budget (the GPU modes brick it)",
         "CORNROW_MEMORY_LIMIT=2 cornrow render --mode reference --size 64x64 --lighting --out a.png",
         "its gradient volume needs 4 MiB, more than this machine allows (2 MiB: CORNROW_MEMORY_LIMIT); the GPU modes make "
         "them brick by brick", {}, {"a.png"}},
        {"sizes", "more planes than the slicers take",
         "cornrow render --volume synthetic:constant:dims=2x2x2,spacing=1000,1000,1 --step 1/1024",
         "2048000 planes, more than the slicers' 65536"},
        {"sizes", "bricks of 2 voxels over 256^3 (two million textures)",
         "cornrow render --mode ray --brick-size 2 --volume synthetic:sphere:n=256 --size 32x32 --out a.png",
         "--brick-size 2: 2097152 bricks of 256x256x256 voxels, more than the 32768 a frame may draw (take 8 or more)", {}, {"a.png"}},
        {"sizes", "a bench of 64 steps by 100 azimuths", "cornrow bench --out results --steps $(seq -s, 64) --azimuths $(seq -s, 0 99)",
         "more than --max-rows 2000", {}, {"results"}},
        {"sizes", "bench volumes beyond the memory together, each within it",
         "CORNROW_MEMORY_LIMIT=100 cornrow bench --out results --volume synthetic:sphere:n=300,type=uint16 --volume "
         "synthetic:shells:n=300,type=uint16",
         "synthetic:shells:n=300,type=uint16 with the 1 volume loaded before it needs 102 MiB, more than this machine allows", {}, {"results"}},
        // GL
        {"GL", "a slice wider than GL_MAX_TEXTURE_SIZE (llvmpipe: 16384; the 2D slice view uploads only its two voxel layers)",
         "cornrow render --volume synthetic:constant:dims=17000x1x1 --mode slice --out a.png",
         "dims 17000x1x1 exceed this GL's 2D texture stacks (2048 layers of at most 16384)", {}, {"a.png"}},
        {"GL", "a brick size below 2", "cornrow render --mode ray --brick-size 1 --out a.png",
         "--brick-size: expected an integer in 2..4096, got '1'", {}, {"a.png"}},
        {"GL", "a GPU budget smaller than one brick", "cornrow render --mode ray --brick-size 64 --gpu-budget 0.5 --out a.png",
         "--gpu-budget 0.50 MiB: smaller than one brick's textures (1.00 MiB at --brick-size 64)", {}, {"a.png"}},
        {"GL", "an image the GL driver has no memory for (llvmpipe: 16384 x 16384 RGBA32F)",
         "cornrow render --size 16384x16384 --out a.png", "the GL driver has no memory for its framebuffer", {}, {"a.png"}},
        {"GL", "no OpenGL 3.3 core context", "MESA_GL_VERSION_OVERRIDE=3.0 cornrow render --out a.png",
         "osmesa: cannot create an OpenGL 3.3 core context", {}, {"a.png"}},
        {"GL", "a Gallium driver OSMesa does not have (Mesa would crash)", "GALLIUM_DRIVER=zink cornrow render --out a.png",
         "GALLIUM_DRIVER=zink is not a rasterizer OSMesa has", {}, {"a.png"}},
        {"GL", "no EGL display with an OpenGL 3.3 core context (`cornrow-egl`)",
         "__EGL_VENDOR_LIBRARY_FILENAMES=/none.json cornrow-egl render --out a.png",
         "egl: no EGL display gives an OpenGL 3.3 core surfaceless context", {}, {"a.png"}},
        // Outputs
        {"outputs", "an output in a folder that does not exist", "cornrow render --out nowhere/a.png",
         "folder 'nowhere' does not exist"},
        {"outputs", "one output a folder: no output is written", "cornrow render --out a.png --out-float folder.tif",
         "folder.tif: is a folder, not a file to write", [](const fs::path& d) { fs::create_directory(d / "folder.tif"); }, {"a.png"}},
        {"outputs", "a folder name longer than the file system allows", "cornrow render --out $(printf 'x%.0s' {1..300})/a.png",
         "does not exist"},
        {"outputs", "a bench whose volume does not load: no folder is made", "cornrow bench --out results --volume missing.nii",
         "missing.nii: no such file or folder", {}, {"results"}},
        {"outputs", "the float image over the TIFF stack read", "cornrow render --volume stack.tif --out-float stack.tif",
         "stack.tif: is also an input; writing it would replace what was read",
         [](const fs::path& d) { test::writeTiffStack(d / "stack.tif", test::makeTestVolume(VoxelType::UInt8, {8, 8, 4})); }},
        {"outputs", "the stats over the RAW's sidecar", "cornrow render --volume v.raw --stats v.raw.json",
         "v.raw.json: is also an input",
         [](const fs::path& d) { rawWithSidecar(d, "v.raw", R"({"dims": [4, 4, 4], "type": "uint8"})"); }},
        {"outputs", "the stats over the transfer function read, through a link", "cornrow render --tf tf.json --stats link.json",
         "link.json: is the same file as the input tf.json",
         [](const fs::path& d) {
             text(d / "tf.json", R"({"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]})");
             fs::create_symlink("tf.json", d / "link.json");
         }},
        {"outputs", "a full disk at the second output: none is written", "(ulimit -f 64; trap '' XFSZ; cornrow render --size 256x256 "
         "--out a.png --out-float a.tif --stats a.json)", "a.tif: cannot write TIFF", {}, {"a.png", "a.tif", "a.json"}},
        {"outputs", "a bench on a full disk: its folder is taken away", "(ulimit -f 32; trap '' XFSZ; cornrow bench --out results "
         "--volume synthetic:sphere:n=16 --size 64x64 --modes ray --steps 1 --azimuths 0 --reference-step 1)",
         "cannot write", {}, {"results"}},
        // compare
        {"compare", "a device named as an image", "cornrow compare /dev/zero a.png", "/dev/zero: not a regular file (a FIFO, a device"},
        {"compare", "images of different sizes", "cornrow compare a.png b.png",
         "a.png is 32x32, b.png is 16x16: sizes must match", twoPngs},
        {"compare", "a PNG claiming 30000 x 30000 pixels in 80 bytes", "cornrow compare huge.png huge.png",
         "huge.png: declares 3600000000 bytes of 30000x30000 pixels", [](const fs::path& d) { test::writeOverclaimingPng(d / "huge.png"); }},
        {"compare", "a PNG without its IEND chunk", "cornrow compare cut.png cut.png",
         "cut.png: truncated PNG (it does not end with an IEND",
         [](const fs::path& d) {
             twoPngs(d);
             fs::copy_file(d / "a.png", d / "cut.png");
             fs::resize_file(d / "cut.png", fs::file_size(d / "cut.png") - 12);
         }},
        {"compare", "a file too short for a TIFF header (libtiff's reason, without the name it repeats)",
         "cornrow compare short.tif short.tif", "short.tif: not a readable TIFF (Cannot read TIFF header)",
         [](const fs::path& d) { text(d / "short.tif", "II"); }},
        {"compare", "a YCbCr TIFF with subsampled chroma", "cornrow compare ycbcr.tif ycbcr.tif",
         "ycbcr.tif: unsupported TIFF image",
         [](const fs::path& d) { test::writeSubsampledYCbCrTiff(d / "ycbcr.tif"); }},
    };
    return table;
}

#ifdef CORNROW_SANITIZED
constexpr long kPeakKiB = 2048 * 1024;
#else
constexpr long kPeakKiB = 400 * 1024;
#endif

struct Run {
    int exitCode = -1;
    bool signalled = false;
    long peakKiB = 0;
    double seconds = 0.0;
    std::string out, err;
};

// The example through bash in `dir`, with `cornrow` a function calling the built executable.
Run runExample(const fs::path& dir, const std::string& example)
{
    const std::string egl = CORNROW_EGL_EXE;
    const std::string script = "cornrow() { '" + std::string(CORNROW_EXE) + "' \"$@\"; }\n" +
                               (egl.empty() ? "" : "cornrow-egl() { '" + egl + "' \"$@\"; }\n") + "cd '" + dir.string() + "' || exit 1\n" +
                               // Grouped: an example of several commands (one in the background) runs
                               // in the folder, its every command's output caught.
                               "{ " + example + "\n} >'" + (dir / ".stdout").string() + "' 2>'" + (dir / ".stderr").string() + "'";
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        // A bound on each row: a refusal is quick, so a row that starts real work fails (exit 124)
        // instead of hanging the suite.
        execl("/usr/bin/timeout", "timeout", "300", "/bin/bash", "-c", script.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    Run run;
    int status = 0;
    rusage usage{};
    REQUIRE(wait4(pid, &status, 0, &usage) == pid);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.peakKiB = usage.ru_maxrss;  // the largest of bash and what it waited for
    run.out = test::slurp(dir / ".stdout");
    run.err = test::slurp(dir / ".stderr");
    fs::remove(dir / ".stdout");
    fs::remove(dir / ".stderr");
    return run;
}

std::string escapeCell(std::string cell)
{
    std::string out;
    for (char c : cell)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string tableMarkdown()
{
    std::string md = "| input | example | answer: exit 2 and one line holding |\n| --- | --- | --- |\n";
    std::string group;
    for (const Row& row : rows()) {
        const std::string input = row.group != group ? "**" + row.group + "**: " + row.input : row.input;
        group = row.group;
        md += "| " + escapeCell(input) + " | `" + escapeCell(row.example) + "` | " + escapeCell(row.answer) + " |\n";
    }
    return md;
}

}  // namespace

TEST_CASE("every row of the README's bad-input table: exit 2, one line, no output, bounded memory", "[app]")
{
    for (const Row& row : rows()) {
        DYNAMIC_SECTION(row.example)
        {
            if (row.example.find("cornrow-egl") != std::string::npos && std::string(CORNROW_EGL_EXE).empty()) {
                WARN("built without EGL: " << row.example);
                continue;
            }
            const test::TempDir dir;
            if (row.make)
                row.make(dir.path());
            const Run run = runExample(dir.path(), row.example);
            INFO("stderr: " << run.err);
            INFO("peak " << run.peakKiB / 1024 << " MiB, " << run.seconds << " s");
            CHECK_FALSE(run.signalled);
            CHECK(run.exitCode == 2);
            CHECK(run.out.empty());
            CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
            CHECK_THAT(run.err, Catch::Contains(row.answer));
            // The line names each file once (libtiff and others repeat the name in their reasons).
            const std::regex fileName(R"([\w.-]+\.(nii\.gz|nii|tif|raw|json|png|nrrd|nhdr|mha|mhd|dcm))");
            std::vector<std::string> names;
            for (std::sregex_iterator it(run.err.begin(), run.err.end(), fileName), end; it != end; ++it)
                names.push_back(it->str());
            std::sort(names.begin(), names.end());
            CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());
            for (const auto& output : row.mustNotExist)
                CHECK_FALSE(fs::exists(dir / output));
            // Headers claim gigabytes; the answer needs what the file holds and a GL context. The
            // sanitizers' shadow memory takes several times more: a looser bound there.
            CHECK(run.peakKiB < kPeakKiB);
        }
    }
}

TEST_CASE("the README's bad-input table is generated from these rows", "[app]")
{
    const std::string md = tableMarkdown();
    std::ofstream(fs::path(CORNROW_BINARY_DIR) / "bad_input_table.md") << md;
    const std::string readme = test::slurp(fs::path(CORNROW_SOURCE_DIR) / "README.md");
    INFO("regenerate it: bash scripts/bad_input_table.sh");
    CHECK(readme.find(md) != std::string::npos);
}
