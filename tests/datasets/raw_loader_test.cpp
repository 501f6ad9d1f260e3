#include "datasets/raw_loader.h"

#include "core/error.h"
#include "support/input_error.h"
#include "support/temp_dir.h"
#include "support/volume_writers.h"

#include <catch2/catch.hpp>

#include <fstream>

using cornrow::core::VoxelType;
using cornrow::datasets::loadRaw;
namespace test = cornrow::test;

namespace {

std::string errorOf(const std::filesystem::path& path)
{
    return test::inputErrorText([&] { loadRaw(path); });
}

}  // namespace

TEST_CASE("RAW with a sidecar round-trips every type in both byte orders", "[datasets]")
{
    test::TempDir dir;
    for (auto type : {VoxelType::UInt8, VoxelType::UInt16, VoxelType::Int16, VoxelType::Float32})
        for (bool big : {false, true}) {
            CAPTURE(cornrow::core::toString(type), big);
            const auto volume = test::makeTestVolume(type);
            const auto path = dir / (std::string(cornrow::core::toString(type)) + (big ? "_be" : "_le") + ".raw");
            test::writeRaw(path, volume, big);
            test::writeRawSidecar(path, volume, big);
            const auto loaded = loadRaw(path);
            CHECK(test::sameVoxels(loaded, volume));
            CHECK(loaded.spacing() == volume.spacing());
            CHECK(loaded.name() == path.string());
        }
}

TEST_CASE("RAW in the host's byte order is mapped, not read: the same voxels, read-only", "[datasets]")
{
    test::TempDir dir;
    const auto volume = test::makeTestVolume(VoxelType::UInt16);
    const auto path = dir / "mapped.raw";
    test::writeRaw(path, volume, false);
    test::writeRawSidecar(path, volume, false);
    auto loaded = loadRaw(path);
    CHECK(loaded.mapped());
    CHECK(test::sameVoxels(loaded, volume));
    CHECK_THROWS_AS(loaded.bytes(), cornrow::core::InternalError);  // the writable span
    // Released pages come back from the file when touched again.
    loaded.releaseVoxels(0, loaded.voxelCount());
    CHECK(test::sameVoxels(loaded, volume));
    // The other byte order is swapped into memory.
    const auto swappedPath = dir / "swapped.raw";
    test::writeRaw(swappedPath, volume, true);
    test::writeRawSidecar(swappedPath, volume, true);
    const auto swapped = loadRaw(swappedPath);
    CHECK(!swapped.mapped());
    CHECK(test::sameVoxels(swapped, volume));
    // A header that leaves the voxels misaligned for their type: read, not mapped.
    const auto oddPath = dir / "odd.raw";
    {
        std::ofstream out(oddPath, std::ios::binary);
        out << "HDR";
        out.write(reinterpret_cast<const char*>(volume.bytes().data()), static_cast<std::streamsize>(volume.byteSize()));
    }
    const glm::ivec3 d = volume.dims();
    std::ofstream(oddPath.string() + ".json") << R"({"dims": [)" << d.x << ", " << d.y << ", " << d.z
                                                << R"(], "type": "uint16", "header_bytes": 3})";
    const auto odd = loadRaw(oddPath);
    CHECK(!odd.mapped());
    CHECK(test::sameVoxels(odd, volume));
}

TEST_CASE("RAW without a sidecar takes its layout from name_WxHxD_TYPE.raw", "[datasets]")
{
    test::TempDir dir;
    const auto volume = test::makeTestVolume(VoxelType::UInt16, {6, 5, 4}, glm::dvec3(1.0));
    const auto path = dir / "bonsai_6x5x4_uint16.raw";
    test::writeRaw(path, volume);
    const auto loaded = loadRaw(path);
    CHECK(loaded.dims() == glm::ivec3(6, 5, 4));
    CHECK(loaded.type() == VoxelType::UInt16);
    CHECK(test::sameVoxels(loaded, volume));
}

TEST_CASE("RAW sidecar can skip a header", "[datasets]")
{
    test::TempDir dir;
    const auto path = dir / "h.raw";
    {
        std::ofstream out(path, std::ios::binary);
        out << "HDR!" << '\x01' << '\x02';
    }
    std::ofstream(path.string() + ".json") << R"({"dims": [2, 1, 1], "type": "uint8", "header_bytes": 4})";
    const auto loaded = loadRaw(path);
    CHECK(loaded.value(0) == 1.0);
    CHECK(loaded.value(1) == 2.0);
}

TEST_CASE("RAW sidecar may give the voxel-to-world matrix", "[datasets]")
{
    test::TempDir dir;
    const auto path = dir / "las.raw";
    std::ofstream(path, std::ios::binary) << std::string(2 * 3 * 4, '\0');
    // Stored left to right (LAS) with 0.5 x 1 x 2 mm voxels.
    std::ofstream(path.string() + ".json")
        << R"({"dims": [2, 3, 4], "type": "uint8", "index_to_world": [[-0.5, 0, 0, 10], [0, 1, 0, -5], [0, 0, 2, 0]]})";
    const auto loaded = loadRaw(path);
    CHECK(loaded.orientationSource() == "raw sidecar");
    CHECK(cornrow::core::axisCodes(loaded.boxAxes().axes) == "LAS");
    CHECK(loaded.spacing() == glm::dvec3(0.5, 1, 2));
    CHECK(loaded.indexToWorld()[3][0] == 10.0);
    std::ofstream(path.string() + ".json")
        << R"({"dims": [2, 3, 4], "type": "uint8", "index_to_world": [[1, 0, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0]]})";
    CHECK_THROWS_WITH(loadRaw(path), Catch::Contains("index_to_world"));
    std::ofstream(path.string() + ".json")
        << R"({"dims": [2, 3, 4], "type": "uint8", "spacing": [1, 1, 1], "index_to_world": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]})";
    CHECK_THROWS_WITH(loadRaw(path), Catch::Contains("disagrees"));
}

TEST_CASE("bad RAW input names the file and the problem", "[datasets]")
{
    test::TempDir dir;
    const auto volume = test::makeTestVolume(VoxelType::UInt8, {4, 4, 4});
    const auto raw = [&](const std::string& name, const std::string& sidecar) {
        const auto path = dir / name;
        test::writeRaw(path, volume);
        if (!sidecar.empty())
            std::ofstream(path.string() + ".json") << sidecar;
        return path;
    };
    CHECK_THAT(errorOf(dir / "missing.raw"), Catch::Contains("missing.raw") && Catch::Contains("no such file"));
    CHECK_THAT(errorOf(raw("plain.raw", "")), Catch::Contains("plain.raw") && Catch::Contains("name_WxHxD_TYPE"));
    // 64 bytes on disk; dims that need more or fewer.
    CHECK_THAT(errorOf(raw("trunc.raw", R"({"dims": [4, 4, 5], "type": "uint8"})")),
               Catch::Contains("trunc.raw") && Catch::Contains("80") && Catch::Contains("truncated"));
    CHECK_THAT(errorOf(raw("long.raw", R"({"dims": [4, 4, 2], "type": "uint8"})")),
               Catch::Contains("has 64 bytes") && Catch::Contains("need 32"));
    CHECK_THAT(errorOf(raw("type.raw", R"({"dims": [4, 4, 4], "type": "complex64"})")),
               Catch::Contains("unsupported voxel type") && Catch::Contains("complex64"));
    CHECK_THAT(errorOf(raw("zero.raw", R"({"dims": [4, 0, 4], "type": "uint8"})")),
               Catch::Contains("zero.raw.json") && Catch::Contains("positive"));
    CHECK_THAT(errorOf(raw("neg.raw", R"({"dims": [4, -4, 4], "type": "uint8"})")), Catch::Contains("positive"));
    CHECK_THAT(errorOf(raw("huge.raw", R"({"dims": [2000000000, 2000000000, 2000000000], "type": "float32"})")),
               Catch::Contains("huge.raw") && Catch::Contains("overflow"));
    // Mapped, not read into memory: a claim beyond the memory is first one beyond the file.
    CHECK_THAT(errorOf(raw("big.raw", R"({"dims": [100000, 100000, 100000], "type": "uint8"})")),
               Catch::Contains("big.raw") && Catch::Contains("(truncated?)"));
    CHECK_THAT(errorOf(raw("json.raw", "{dims")), Catch::Contains("json.raw.json") && Catch::Contains("JSON"));
    CHECK_THAT(errorOf(raw("endian.raw", R"({"dims": [4, 4, 4], "type": "uint8", "endian": "middle"})")),
               Catch::Contains("endian"));
    CHECK_THAT(errorOf(raw("sp.raw", R"({"dims": [4, 4, 4], "type": "uint8", "spacing": [1, 0, 1]})")),
               Catch::Contains("spacing"));
    CHECK_THAT(errorOf(raw("vol_4x4x4_int64.raw", "")), Catch::Contains("int64"));
    // Every message is one line.
    CHECK(errorOf(raw("t2.raw", R"({"dims": [9, 9, 9], "type": "uint8"})")).find('\n') == std::string::npos);
}
