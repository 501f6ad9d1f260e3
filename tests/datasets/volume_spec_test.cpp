#include "datasets/volume_spec.h"

#include "core/error.h"
#include "support/bad_files.h"
#include "support/temp_dir.h"
#include "support/volume_writers.h"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

using cornrow::core::InputError;
using cornrow::core::VoxelType;
using cornrow::datasets::loadVolume;
namespace test = cornrow::test;

TEST_CASE("synthetic specs take n, dims, spacing and type", "[datasets]")
{
    const auto a = loadVolume("synthetic:marschner-lobb");
    CHECK(a.dims() == glm::ivec3(64));
    CHECK(a.type() == VoxelType::Float32);
    CHECK(loadVolume("synthetic:sphere:n=16").dims() == glm::ivec3(16));
    const auto b = loadVolume("synthetic:shepp-logan:dims=32x16x8,spacing=1,1,100,type=uint16");
    CHECK(b.dims() == glm::ivec3(32, 16, 8));
    CHECK(b.spacing() == glm::dvec3(1, 1, 100));
    CHECK(b.type() == VoxelType::UInt16);
    const auto c = loadVolume("synthetic:marschner-lobb:n=8,fm=4,alpha=0.5,spacing=0.5,0.5,2");
    CHECK(c.spacing() == glm::dvec3(0.5, 0.5, 2));
    CHECK(c.name() == "synthetic:marschner-lobb:n=8,fm=4,alpha=0.5,spacing=0.5,0.5,2");
}

TEST_CASE("malformed synthetic specs are input errors naming the spec", "[datasets]")
{
    for (const std::string spec : {"synthetic:", "synthetic:nope", "synthetic:sphere:n=0", "synthetic:sphere:n=abc",
                                   "synthetic:sphere:dims=4x4", "synthetic:sphere:spacing=1,1",
                                   "synthetic:sphere:spacing=1,0,1", "synthetic:sphere:type=int64",
                                   "synthetic:sphere:n=4,n=5", "synthetic:sphere:=3", "synthetic:sphere:4",
                                   "synthetic:constant:dims=0x4x4"}) {
        CAPTURE(spec);
        try {
            loadVolume(spec);
            FAIL("no error");
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::Contains(spec));
        }
    }
}

TEST_CASE("paths dispatch by extension; unknown ones are named", "[datasets]")
{
    test::TempDir dir;
    const auto volume = test::makeTestVolume(VoxelType::UInt8, {4, 3, 2});
    test::writeRaw(dir / "v_4x3x2_uint8.raw", volume);
    CHECK(loadVolume((dir / "v_4x3x2_uint8.raw").string()).dims() == glm::ivec3(4, 3, 2));
    test::writeTiffStack(dir / "v.tif", volume);
    CHECK(loadVolume((dir / "v.tif").string()).dims() == glm::ivec3(4, 3, 2));
    std::filesystem::create_directories(dir / "stack");
    test::writeTiffFolder(dir / "stack", volume);
    CHECK(loadVolume((dir / "stack").string()).dims() == glm::ivec3(4, 3, 2));

    std::ofstream(dir / "v.vtk") << "x";
    CHECK_THROWS_WITH(loadVolume((dir / "v.vtk").string()), Catch::Contains("v.vtk") && Catch::Contains("unknown volume format"));
    CHECK_THROWS_WITH(loadVolume((dir / "gone.nii").string()), Catch::Contains("gone.nii") && Catch::Contains("no such file"));
    CHECK_THROWS_AS(loadVolume(""), InputError);
}

// The findings of an outside fuzzing pass, each answered with one line and no large
// allocation.
TEST_CASE("bad files found by fuzzing: headers that overclaim, FIFOs, devices, folders, wrapped sizes", "[datasets]")
{
    namespace test = cornrow::test;
    test::TempDir dir;
    const auto fails = [&](const std::string& spec, const std::string& expected) {
        INFO(spec);
        CHECK_THROWS_WITH(loadVolume(spec), Catch::Contains(expected));
    };
    // A NIfTI of a few hundred bytes declaring 1500 x 1500 x 1000 float32 (9 GB): refused at once.
    test::writeOverclaimingNifti(dir / "claims.nii", false);
    fails((dir / "claims.nii").string(), "truncated: expected 9000000000 bytes of voxel data, found 256");
    test::writeOverclaimingNifti(dir / "claims.nii.gz", true);
    fails((dir / "claims.nii.gz").string(), "bytes of voxels, more than its");
    // A .nii.gz cut before its gzip trailer (CRC and length): the stream is incomplete.
    test::writeNiftiWithoutGzipTrailer(dir / "cut.nii.gz");
    fails((dir / "cut.nii.gz").string(), "the gzip stream ends before its trailer");
    // A FIFO would block forever; a link to a device never ends.
    for (const char* name : {"fifo.nii", "fifo.nii.gz", "fifo.tif"}) {
        REQUIRE(mkfifo((dir / name).c_str(), 0600) == 0);
        fails((dir / name).string(), "not a regular file");
    }
    std::filesystem::create_symlink("/dev/zero", dir / "zero.raw");
    fails((dir / "zero.raw").string(), "not a regular file");
    // A sidecar that is a folder, or has text after its JSON; a header_bytes near 2^64.
    {
        const auto v = test::makeTestVolume(VoxelType::UInt8, {4, 4, 4});
        test::writeRaw(dir / "folder.raw", v);
        std::filesystem::create_directory(dir / "folder.raw.json");
        fails((dir / "folder.raw").string(), "not a regular file");
        test::writeRaw(dir / "trailing.raw", v);
        std::ofstream(dir / "trailing.raw.json") << R"({"dims": [4, 4, 4], "type": "uint8"} garbage)";
        fails((dir / "trailing.raw").string(), "not valid JSON");
        test::writeRaw(dir / "wrap.raw", v);
        std::ofstream(dir / "wrap.raw.json") << R"({"dims": [4, 4, 4], "type": "uint8", "header_bytes": 18446744073709551600})";
        fails((dir / "wrap.raw").string(), "\"header_bytes\" 18446744073709551600 is more than the file's 64 bytes");
    }
    // A spacing no double holds.
    fails("synthetic:sphere:spacing=1e400,1,1", "positive, finite numbers");
}
