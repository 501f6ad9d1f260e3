// Out of core: a RAW file twice the GPU budget and larger than any texture renders
// bricked from its memory mapping, while the process's peak resident memory stays within the
// budget plus 1 GiB. Minutes on two cores and 2 GiB of temporary disk: labelled long.
#include "support/run_command.h"
#include "support/temp_dir.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <vector>

using namespace cornrow;

namespace {

// Concentric shells in a ball (Marschner-Lobb-like rings), written a slice at a time.
void writeShells(const std::filesystem::path& path, int n)
{
    std::ofstream out(path, std::ios::binary);
    std::vector<std::uint16_t> slice(static_cast<std::size_t>(n) * n);
    const double centre = 0.5 * (n - 1);
    for (int z = 0; z < n; ++z) {
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double r = std::sqrt((x - centre) * (x - centre) + (y - centre) * (y - centre) + (z - centre) * (z - centre));
                const double v = r < 0.48 * n ? 0.5 + 0.5 * std::cos(r * 0.08) : 0.0;
                slice[static_cast<std::size_t>(y) * n + x] = static_cast<std::uint16_t>(std::lround(v * 65535.0));
            }
        out.write(reinterpret_cast<const char*>(slice.data()), static_cast<std::streamsize>(slice.size() * 2));
    }
    REQUIRE(out.good());
}

}  // namespace

TEST_CASE("a 1024^3 uint16 RAW file renders through a 512 MiB GPU budget, resident within 1 GiB beyond it", "[long]")
{
    test::TempDir dir;
    const auto raw = dir / "shells_1024x1024x1024_uint16.raw";
    writeShells(raw, 1024);
    const auto stats = dir / "stats.json";
    const auto png = dir / "a.png";
    // Lit, the gradients do not fit memory either (16 GiB as floats): each brick makes its own.
    for (const std::string mode : {"ray", "view", "ray --lighting", "view --lighting"}) {
        INFO("--mode " << mode);
        const auto r = test::runCommand(CORNROW_EXE, "render --volume '" + raw.string() + "' --mode " + mode +
                                                         " --gpu-budget 512 --size 256x256 --elevation 30 --azimuth 20 --stats '" +
                                                         stats.string() + "' --out '" + png.string() + "'");
        INFO(r.out << r.err);
        REQUIRE(r.exitCode == 0);
        CHECK(r.err.find("black") == std::string::npos);
        const auto json = nlohmann::json::parse(test::slurp(stats));
        const auto& memory = json.at("memory");
        CHECK(memory.at("volume_mapped").get<bool>());
        CHECK(memory.at("brick_size").get<int>() == 128);
        const double mib = 1 << 20;
        CHECK(memory.at("brick_peak_gpu_bytes").get<double>() <= 512 * mib);
        CHECK(memory.at("brick_uploads").get<int>() > 0);
        // The volume is 2 GiB; the budget's textures live in the driver's (llvmpipe: host) memory.
        CHECK(memory.at("peak_resident_bytes").get<double>() < (512 + 1024) * mib);
        std::cout << "--mode " << mode << ": frame " << json.at("frame_ms").at("median").get<double>() << " ms, peak resident "
                  << memory.at("peak_resident_bytes").get<double>() / 1e9 << " GB\n";
    }
}
