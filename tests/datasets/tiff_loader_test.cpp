// datasets::loadTiff: round trips through the test writers for every voxel type and layout
// (strips, tiles, deflate, either byte order, folders in natural order), the spacing rules, and
// each refused input, whose message must be one line naming the path.

#include "datasets/tiff_loader.h"

#include "core/error.h"
#include "core/image/tiff_errors.h"
#include "support/bad_files.h"
#include "support/temp_dir.h"
#include "support/input_error.h"
#include "support/volume_writers.h"

#include <catch2/catch.hpp>
#include <tiffio.h>

#include <fstream>
#include <memory>
#include <vector>

namespace cornrow {
namespace {

namespace fs = std::filesystem;
using datasets::loadTiff;
using test::TempDir;

constexpr glm::dvec3 kSpacing{0.5, 0.75, 1.25};

void checkSpacing(const core::Volume& v, glm::dvec3 expected)
{
    // Resolution is stored as a RATIONAL of 32-bit parts and read back as float: 1e-6 relative.
    CHECK(v.spacing().x == Approx(expected.x).epsilon(1e-6));
    CHECK(v.spacing().y == Approx(expected.y).epsilon(1e-6));
    CHECK(v.spacing().z == Approx(expected.z).epsilon(1e-6));
}

// The load must fail with one line that names `path` and contains `fragment`.
void requireInputError(const fs::path& path, const std::string& fragment,
                       const fs::path& named = {})
{
    const auto message = test::inputErrorMessage([&] { loadTiff(path); });
    REQUIRE(message);
    INFO("message: " << *message);
    CHECK(message->find((named.empty() ? path : named).string()) != std::string::npos);
    CHECK(message->find('\n') == std::string::npos);
    CHECK(message->find(fragment) != std::string::npos);
}

struct Page {
    std::uint32_t width = 32;
    std::uint32_t height = 32;
    std::uint16_t bits = 8;
    std::uint16_t sampleFormat = SAMPLEFORMAT_UINT;
    std::uint16_t samples = 1;
    std::uint16_t photometric = PHOTOMETRIC_MINISBLACK;
};

// Pages of zeros with whatever header the test needs, written with libtiff directly.
void writePages(const fs::path& path, const std::vector<Page>& pages)
{
    const core::TiffErrorCapture capture;
    std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpen(path.c_str(), "w"), TIFFClose);
    REQUIRE(tif);
    for (const Page& p : pages) {
        TIFF* t = tif.get();
        TIFFSetField(t, TIFFTAG_IMAGEWIDTH, p.width);
        TIFFSetField(t, TIFFTAG_IMAGELENGTH, p.height);
        TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, p.bits);
        TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, p.sampleFormat);
        TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, p.samples);
        TIFFSetField(t, TIFFTAG_PHOTOMETRIC, p.photometric);
        TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
        TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, p.height);
        if (p.photometric == PHOTOMETRIC_PALETTE) {
            std::vector<std::uint16_t> map(std::size_t{1} << p.bits, 0);
            TIFFSetField(t, TIFFTAG_COLORMAP, map.data(), map.data(), map.data());
        }
        std::vector<std::byte> row(TIFFScanlineSize(t));
        for (std::uint32_t y = 0; y < p.height; ++y)
            REQUIRE(TIFFWriteScanline(t, row.data(), y, 0) >= 0);
        REQUIRE(TIFFWriteDirectory(t));
    }
}

void writeText(const fs::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

const auto kAllTypes = {core::VoxelType::UInt8, core::VoxelType::UInt16, core::VoxelType::Int16,
                        core::VoxelType::Float32};

}  // namespace

TEST_CASE("loadTiff reads a multi-page stack of every voxel type", "[datasets]")
{
    const core::VoxelType type = GENERATE(values(kAllTypes));
    INFO("type " << core::toString(type));
    const TempDir dir;
    const fs::path path = dir / "stack.tif";
    const core::Volume written = test::makeTestVolume(type, {37, 21, 5}, kSpacing);
    test::writeTiffStack(path, written);

    const core::Volume loaded = loadTiff(path);
    CHECK(loaded.name() == path.string());
    CHECK(loaded.type() == type);
    CHECK(loaded.dims() == glm::ivec3(37, 21, 5));
    CHECK(test::sameVoxels(loaded, written));
    checkSpacing(loaded, kSpacing);
    CHECK(loaded.orientationSource() == "tiff resolution");
    CHECK(loaded.rescale().isIdentity());
}

TEST_CASE("loadTiff reads tiles, deflate and big-endian files", "[datasets]")
{
    const core::VoxelType type = GENERATE(values(kAllTypes));
    test::TiffOptions options;
    options.tiled = GENERATE(false, true);
    options.deflate = GENERATE(false, true);
    options.bigEndian = GENERATE(false, true);
    INFO("type " << core::toString(type) << " tiled " << options.tiled << " deflate "
                 << options.deflate << " big-endian " << options.bigEndian);
    const TempDir dir;
    const fs::path path = dir / "stack.tiff";
    // 37x21 is not a multiple of the 16x16 tiles: edge tiles are partly padding.
    const core::Volume written = test::makeTestVolume(type, {37, 21, 3}, kSpacing);
    test::writeTiffStack(path, written, options);

    const core::Volume loaded = loadTiff(path);
    CHECK(test::sameVoxels(loaded, written));
    checkSpacing(loaded, kSpacing);
}

TEST_CASE("loadTiff reads a single-page file as a one-slice volume", "[datasets]")
{
    const TempDir dir;
    const fs::path path = dir / "one.tif";
    const core::Volume written = test::makeTestVolume(core::VoxelType::UInt16, {9, 7, 1}, kSpacing);
    test::writeTiffStack(path, written);
    const core::Volume loaded = loadTiff(path);
    CHECK(loaded.dims() == glm::ivec3(9, 7, 1));
    CHECK(test::sameVoxels(loaded, written));
}

TEST_CASE("loadTiff reads a folder of pages in natural name order", "[datasets]")
{
    const core::VoxelType type = GENERATE(values(kAllTypes));
    INFO("type " << core::toString(type));
    const TempDir dir;
    const fs::path folder = dir / "slices";
    // 12 slices: slice_10.tif .. slice_12.tif sort before slice_2.tif as plain strings.
    const core::Volume written = test::makeTestVolume(type, {11, 6, 12}, kSpacing);
    test::writeTiffFolder(folder, written);
    // Things the loader must pass over: other files, a macOS resource fork, a folder named .tif.
    writeText(folder / "notes.txt", "not a slice");
    writeText(folder / "._slice_1.tif", "AppleDouble junk");
    fs::create_directory(folder / "extra.tif");

    const core::Volume loaded = loadTiff(folder);
    CHECK(loaded.name() == folder.string());
    CHECK(loaded.dims() == glm::ivec3(11, 6, 12));
    CHECK(test::sameVoxels(loaded, written));
    checkSpacing(loaded, kSpacing);
    CHECK(loaded.orientationSource() == "tiff resolution");
}

TEST_CASE("loadTiff takes .TIFF names in any case from a folder", "[datasets]")
{
    const TempDir dir;
    test::writeTiffStack(dir / "b.TIFF", test::makeTestVolume(core::VoxelType::UInt8, {5, 4, 1}));
    test::writeTiffStack(dir / "a.Tif", test::makeTestVolume(core::VoxelType::UInt8, {5, 4, 1}));
    const core::Volume loaded = loadTiff(dir.path());
    CHECK(loaded.dims() == glm::ivec3(5, 4, 2));
}

TEST_CASE("loadTiff spacing rules", "[datasets]")
{
    const TempDir dir;
    const fs::path path = dir / "s.tif";
    const core::Volume written = test::makeTestVolume(core::VoxelType::UInt8, {8, 8, 3}, kSpacing);
    test::TiffOptions options;

    SECTION("no resolution and no description: unit spacing")
    {
        options.resolution = false;
        options.imagejDescription = false;
        test::writeTiffStack(path, written, options);
        const core::Volume loaded = loadTiff(path);
        checkSpacing(loaded, {1.0, 1.0, 1.0});
        CHECK(loaded.orientationSource() == "spacing");
    }
    SECTION("resolution without a description: z follows x")
    {
        options.imagejDescription = false;
        test::writeTiffStack(path, written, options);
        checkSpacing(loadTiff(path), {0.5, 0.75, 0.5});
    }
    SECTION("resolution in inches")
    {
        options.unit = test::TiffUnit::Inch;
        test::writeTiffStack(path, written, options);
        checkSpacing(loadTiff(path), kSpacing);
    }
    SECTION("ResolutionUnit none: 1/res in the file's own unit")
    {
        options.unit = test::TiffUnit::None;
        options.imagejUnit = "micron";
        test::writeTiffStack(path, written, options);
        // x and y are 1/res as they stand; z stays in microns alongside them, as the file says.
        checkSpacing(loadTiff(path), {0.5, 0.75, 1250.0});
    }
    SECTION("ImageJ spacing in cm with resolution in cm is converted to mm")
    {
        options.imagejUnit = "cm";
        test::writeTiffStack(path, written, options);
        checkSpacing(loadTiff(path), kSpacing);
    }
    SECTION("ImageJ spacing alone")
    {
        options.resolution = false;
        test::writeTiffStack(path, written, options);
        const core::Volume loaded = loadTiff(path);
        checkSpacing(loaded, {1.0, 1.0, 1.25});
        CHECK(loaded.orientationSource() == "tiff resolution");
    }
    SECTION("a folder without descriptions: z follows x")
    {
        options.imagejDescription = false;
        test::writeTiffFolder(dir / "f", written, options);
        checkSpacing(loadTiff(dir / "f"), {0.5, 0.75, 0.5});
    }
}

TEST_CASE("loadTiff refuses bad input with one line naming the file", "[datasets]")
{
    const TempDir dir;

    SECTION("missing file")
    {
        requireInputError(dir / "missing.tif", "no such file");
    }
    SECTION("not a TIFF")
    {
        writeText(dir / "x.tif", "this is plain text, not a TIFF at all");
        requireInputError(dir / "x.tif", "not a TIFF file");
    }
    SECTION("empty file")
    {
        writeText(dir / "empty.tif", "");
        requireInputError(dir / "empty.tif", "not a TIFF file");
    }
    SECTION("a page of another size")
    {
        writePages(dir / "m.tif", {Page{}, Page{}, Page{64, 64}});
        requireInputError(dir / "m.tif", "page 3 is 64x64 uint8, page 1 is 32x32 uint8");
    }
    SECTION("a page of another type")
    {
        Page wide;
        wide.bits = 16;
        writePages(dir / "m.tif", {Page{}, wide});
        requireInputError(dir / "m.tif", "page 2 is 32x32 uint16, page 1 is 32x32 uint8");
    }
    SECTION("RGB")
    {
        Page rgb;
        rgb.samples = 3;
        rgb.photometric = PHOTOMETRIC_RGB;
        writePages(dir / "rgb.tif", {rgb});
        requireInputError(dir / "rgb.tif", "3 samples per pixel");
    }
    SECTION("palette colour")
    {
        Page palette;
        palette.photometric = PHOTOMETRIC_PALETTE;
        writePages(dir / "p.tif", {palette});
        requireInputError(dir / "p.tif", "palette");
    }
    SECTION("32-bit unsigned samples")
    {
        Page u32;
        u32.bits = 32;
        writePages(dir / "u32.tif", {u32});
        requireInputError(dir / "u32.tif", "32-bit unsigned integer samples");
    }
    SECTION("8-bit signed samples")
    {
        Page s8;
        s8.sampleFormat = SAMPLEFORMAT_INT;
        writePages(dir / "s8.tif", {s8});
        requireInputError(dir / "s8.tif", "8-bit signed integer samples");
    }
    SECTION("a truncated stack")
    {
        const fs::path path = dir / "cut.tif";
        test::writeTiffStack(path, test::makeTestVolume(core::VoxelType::UInt16, {37, 21, 5}));
        fs::resize_file(path, fs::file_size(path) / 2);
        requireInputError(path, "");
    }
    SECTION("damaged compressed pixels")
    {
        const fs::path path = dir / "z.tif";
        test::TiffOptions options;
        options.deflate = true;
        options.tiled = GENERATE(false, true);
        test::writeTiffStack(path, test::makeTestVolume(core::VoxelType::UInt16, {37, 21, 5}),
                             options);
        // Page 1's pixel data follows the 8-byte header; its directory comes after it.
        std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(40);
        for (int i = 0; i < 64; ++i)
            file.put('\x55');
        file.close();
        requireInputError(path, options.tiled ? "page 1: cannot read the tile at 0,0"
                                              : "page 1: cannot read row");
    }
    SECTION("an empty folder")
    {
        fs::create_directory(dir / "empty");
        requireInputError(dir / "empty", "no .tif files in folder");
    }
    SECTION("a folder without TIFF files")
    {
        fs::create_directory(dir / "other");
        writeText(dir / "other" / "readme.txt", "hello");
        requireInputError(dir / "other", "no .tif files in folder");
    }
    SECTION("a folder with a page of another size")
    {
        const fs::path folder = dir / "f";
        test::writeTiffFolder(folder, test::makeTestVolume(core::VoxelType::UInt8, {32, 32, 3}));
        writePages(folder / "slice_10.tif", {Page{64, 64}});
        requireInputError(folder, "slice_10.tif is 64x64 uint8, slice_1.tif is 32x32 uint8");
    }
    SECTION("a folder with a file that is not a TIFF")
    {
        const fs::path folder = dir / "f";
        test::writeTiffFolder(folder, test::makeTestVolume(core::VoxelType::UInt8, {8, 8, 2}));
        writeText(folder / "slice_3.tif", "garbage");
        requireInputError(folder, "not a TIFF file", folder / "slice_3.tif");
    }
    SECTION("a folder with a multi-page file")
    {
        const fs::path folder = dir / "f";
        fs::create_directory(folder);
        writePages(folder / "a.tif", {Page{}});
        writePages(folder / "b.tif", {Page{}, Page{}});
        requireInputError(folder, "several pages", folder / "b.tif");
    }
}

}  // namespace cornrow

TEST_CASE("TIFF headers that claim more than their file holds are refused before allocation", "[datasets]")
{
    const cornrow::test::TempDir dir;
    // 65536 x 65536 (4 GiB) declared in a file of a few hundred bytes.
    cornrow::test::writeOverclaimingTiff(dir / "huge.tif");
    CHECK_THROWS_WITH(cornrow::datasets::loadTiff(dir / "huge.tif"), Catch::Contains("can hold"));
    // An 8 x 8 image in tiles of 16 x 2^28: a tile buffer of 4 GiB for 64 pixels.
    cornrow::test::writeOverclaimingTileTiff(dir / "tiles.tif");
    CHECK_THROWS_WITH(cornrow::datasets::loadTiff(dir / "tiles.tif"), Catch::Contains("one tile"));
}
