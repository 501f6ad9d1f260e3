#include "core/image/image_io.h"

#include "core/error.h"
#include "support/bad_files.h"
#include "support/temp_dir.h"

#include <catch2/catch.hpp>
#include <tiffio.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <vector>

using namespace cornrow::core;

namespace {

Image gradientImage()
{
    Image image(7, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x)
            image.at(x, y) = glm::vec4(x / 6.0f, y / 4.0f, 0.3f, 0.25f + 0.1f * x);
    return image;
}

}  // namespace

TEST_CASE("the float TIFF round-trips exactly, alpha and orientation included", "[core]")
{
    cornrow::test::TempDir dir;
    Image image = gradientImage();
    image.at(0, 0) = glm::vec4(1e-7f, 123.5f, -0.0f, 1.0f);  // values an 8-bit file would lose
    writeFloatTiff(dir / "a.tif", image);
    const Image back = readImage(dir / "a.tif");
    REQUIRE(back.width() == 7);
    REQUIRE(back.height() == 5);
    CHECK(back.pixels() == image.pixels());
}

TEST_CASE("the PNG holds the colour over black, rounded to 8 bits, row 0 on top", "[core]")
{
    cornrow::test::TempDir dir;
    const Image image = gradientImage();
    writePng(dir / "a.png", image);
    const Image back = readImage(dir / "a.png");
    REQUIRE(back.width() == 7);
    REQUIRE(back.height() == 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
            for (int c = 0; c < 3; ++c)
                CHECK(std::abs(back.at(x, y)[c] - image.at(x, y)[c]) <= 0.5f / 255.0f + 1e-6f);
            CHECK(back.at(x, y).a == 1.0f);
        }
}

TEST_CASE("out-of-range and NaN values clamp in the PNG", "[core][stability]")
{
    cornrow::test::TempDir dir;
    Image image(2, 1);
    image.at(0, 0) = glm::vec4(2.0f, -1.0f, std::nanf(""), 1.0f);
    writePng(dir / "c.png", image);
    const Image back = readImage(dir / "c.png");
    CHECK(back.at(0, 0).r == 1.0f);
    CHECK(back.at(0, 0).g == 0.0f);
    CHECK(back.at(0, 0).b == 0.0f);
}

TEST_CASE("a failed write leaves no file; unreadable images are input errors", "[core]")
{
    cornrow::test::TempDir dir;
    const Image image = gradientImage();
    CHECK_THROWS_WITH(writePng(dir / "missing" / "a.png", image), Catch::Contains("does not exist"));
    CHECK_FALSE(std::filesystem::exists(dir / "missing"));
    std::ofstream(dir / "junk.png") << "not a png";
    std::ofstream(dir / "junk.tif") << "not a tiff";
    CHECK_THROWS_WITH(readImage(dir / "junk.png"), Catch::Contains("junk.png"));
    CHECK_THROWS_WITH(readImage(dir / "junk.tif"), Catch::Contains("junk.tif"));
    CHECK_THROWS_WITH(readImage(dir / "none.png"), Catch::Contains("no such file"));
    CHECK_THROWS_WITH(readImage(dir / "a.bmp"), Catch::Contains("a.bmp"));
    // Nothing but the two junk files was left in the folder.
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path()))
        ++files;
    CHECK(files == 2);
}

TEST_CASE("image headers that claim more than their files hold are refused before allocation", "[core]")
{
    cornrow::test::TempDir dir;
    // A PNG of about 80 bytes declaring 30000 x 30000 RGBA: 3.6 GB it cannot hold.
    cornrow::test::writeOverclaimingPng(dir / "huge.png");
    CHECK_THROWS_WITH(readImage(dir / "huge.png"), Catch::Contains("bytes of 30000x30000 pixels") && Catch::Contains("can hold"));
    // A TIFF declaring 65536 x 65536 with one short strip.
    cornrow::test::writeOverclaimingTiff(dir / "huge.tif");
    CHECK_THROWS_WITH(readImage(dir / "huge.tif"), Catch::Contains("bytes of 65536x65536 pixels"));
    // A PNG cut before its IEND chunk.
    writePng(dir / "cut.png", gradientImage());
    std::filesystem::resize_file(dir / "cut.png", std::filesystem::file_size(dir / "cut.png") - 12);
    CHECK_THROWS_WITH(readImage(dir / "cut.png"), Catch::Contains("truncated PNG"));
}

TEST_CASE("a YCbCr TIFF with chroma subsampling is refused, not read past its rows", "[core]")
{
    cornrow::test::TempDir dir;
    cornrow::test::writeSubsampledYCbCrTiff(dir / "ycbcr.tif");
    CHECK_THROWS_WITH(readImage(dir / "ycbcr.tif"), Catch::Contains("unsupported TIFF image"));
}
