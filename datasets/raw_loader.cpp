#include "datasets/raw_loader.h"

#include "core/error.h"
#include "core/input_path.h"
#include "core/json_text.h"
#include "core/text_file.h"
#include "datasets/byte_order.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <limits>
#include <regex>
#include <sstream>

namespace cornrow::datasets {

namespace {

struct RawLayout {
    glm::ivec3 dims{0};
    core::VoxelType type = core::VoxelType::UInt8;
    glm::dvec3 spacing{1.0};
    bool bigEndian = false;
    std::uint64_t headerBytes = 0;
    std::optional<glm::dmat4> indexToWorld;
};

RawLayout layoutFromSidecar(const std::filesystem::path& sidecar)
{
    const std::string name = sidecar.string();
    const std::string text = core::readTextFile(sidecar, "sidecar");
    nlohmann::json json = core::parseJsonText(text, name);
    if (!json.is_object())
        throw core::InputError(name + ": expected a JSON object with dims and type");
    RawLayout layout;
    const auto triple = [&](const char* key, auto& out, bool required) {
        if (!json.contains(key)) {
            if (required)
                throw core::InputError(name + ": missing \"" + key + "\"");
            return;
        }
        const auto& v = json[key];
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
            !v[2].is_number())
            throw core::InputError(name + ": \"" + key + "\" must be an array of three numbers");
        for (int i = 0; i < 3; ++i) {
            const double d = v[static_cast<std::size_t>(i)].template get<double>();
            if constexpr (std::is_same_v<std::decay_t<decltype(out)>, glm::ivec3>) {
                if (d != std::floor(d) || d < 1 || d > std::numeric_limits<int>::max())
                    throw core::InputError(name + ": dims must be positive integers");
                out[i] = static_cast<int>(d);
            } else {
                out[i] = d;
            }
        }
    };
    triple("dims", layout.dims, true);
    triple("spacing", layout.spacing, false);
    if (!json.contains("type") || !json["type"].is_string())
        throw core::InputError(name + ": missing \"type\" (uint8, uint16, int16 or float32)");
    const auto typeName = json["type"].get<std::string>();
    const auto type = core::parseVoxelType(typeName);
    if (!type)
        throw core::InputError(name + ": unsupported voxel type \"" + typeName +
                               "\" (uint8, uint16, int16 or float32)");
    layout.type = *type;
    if (json.contains("endian")) {
        const auto endian = json["endian"].is_string() ? json["endian"].get<std::string>() : "";
        if (endian != "little" && endian != "big")
            throw core::InputError(name + ": \"endian\" must be \"little\" or \"big\"");
        layout.bigEndian = endian == "big";
    }
    if (json.contains("header_bytes")) {
        if (!json["header_bytes"].is_number_unsigned())
            throw core::InputError(name + ": \"header_bytes\" must be a non-negative integer");
        layout.headerBytes = json["header_bytes"].get<std::uint64_t>();
    }
    if (json.contains("index_to_world")) {
        // Rows of voxel index (i, j, k, 1) -> world (RAS) mm, as NIfTI's srow; a fourth row
        // must be 0, 0, 0, 1.
        const auto& rows = json["index_to_world"];
        const auto bad = [&] {
            throw core::InputError(name + ": \"index_to_world\" must be 3 or 4 rows of 4 numbers whose first three "
                                          "columns are independent");
        };
        if (!rows.is_array() || (rows.size() != 3 && rows.size() != 4))
            bad();
        glm::dmat4 m(1.0);
        for (std::size_t r = 0; r < rows.size(); ++r) {
            if (!rows[r].is_array() || rows[r].size() != 4)
                bad();
            for (std::size_t c = 0; c < 4; ++c) {
                if (!rows[r][c].is_number() || !std::isfinite(rows[r][c].get<double>()))
                    bad();
                m[static_cast<int>(c)][static_cast<int>(r)] = rows[r][c].get<double>();
            }
        }
        if (rows.size() == 4 && (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0))
            bad();
        if (!(std::abs(glm::determinant(glm::dmat3(m))) > 1e-12))
            bad();
        const glm::dvec3 fromMatrix(glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])), glm::length(glm::dvec3(m[2])));
        if (json.contains("spacing") && glm::any(glm::greaterThan(glm::abs(fromMatrix - layout.spacing), 1e-6 * fromMatrix)))
            throw core::InputError(name + ": \"spacing\" disagrees with the column lengths of \"index_to_world\"");
        layout.spacing = fromMatrix;
        layout.indexToWorld = m;
    }
    return layout;
}

RawLayout layoutFromName(const std::filesystem::path& path)
{
    static const std::regex pattern(R"(.*_(\d+)x(\d+)x(\d+)_([a-z0-9]+))");
    std::smatch m;
    const std::string stem = path.stem().string();
    if (!std::regex_match(stem, m, pattern))
        throw core::InputError(path.string() +
                               ": no sidecar " + path.filename().string() +
                               ".json and the name does not follow name_WxHxD_TYPE.raw");
    RawLayout layout;
    for (int i = 0; i < 3; ++i) {
        const std::string digits = m[i + 1].str();
        if (digits.size() > 9 || std::stol(digits) < 1)
            throw core::InputError(path.string() + ": dims in the name must be positive integers");
        layout.dims[i] = std::stoi(digits);
    }
    const auto type = core::parseVoxelType(m[4].str());
    if (!type)
        throw core::InputError(path.string() + ": unsupported voxel type \"" + m[4].str() +
                               "\" in the name (uint8, uint16, int16 or float32)");
    layout.type = *type;
    return layout;
}

}  // namespace

core::Volume loadRaw(const std::filesystem::path& path)
{
    const std::string name = path.string();
    core::checkInputPath(path);
    std::error_code ec;
    const std::filesystem::path sidecar = path.string() + ".json";
    const RawLayout layout = std::filesystem::exists(sidecar, ec) ? layoutFromSidecar(sidecar)
                                                                  : layoutFromName(path);
    const std::uint64_t actual = std::filesystem::file_size(path, ec);
    // Before the sum below, which a header near 2^64 bytes would wrap.
    if (layout.headerBytes > actual)
        throw core::InputError(name + ": \"header_bytes\" " + std::to_string(layout.headerBytes) + " is more than the file's " +
                               std::to_string(actual) + " bytes");
    const std::size_t count = core::checkedMappedVoxelCount(name, layout.dims, layout.type);
    const std::uint64_t expected = count * core::bytesPerVoxel(layout.type) + layout.headerBytes;
    if (actual != expected) {
        std::ostringstream s;
        s << name << ": file has " << actual << " bytes, but dims " << layout.dims.x << "x"
          << layout.dims.y << "x" << layout.dims.z << " of " << core::toString(layout.type);
        if (layout.headerBytes)
            s << " after a " << layout.headerBytes << "-byte header";
        s << " need " << expected << (actual < expected ? " (truncated?)" : "");
        throw core::InputError(s.str());
    }
    const bool swapped = core::bytesPerVoxel(layout.type) > 1 && layout.bigEndian == hostIsLittleEndian();
    const auto placed = [&](core::Volume volume) {
        volume.addSourceFile(path);
        if (std::filesystem::exists(sidecar, ec))
            volume.addSourceFile(sidecar);
        if (layout.indexToWorld) {
            volume.setIndexToWorld(*layout.indexToWorld);
            volume.setOrientationSource("raw sidecar");
        }
        return volume;
    };
    // In the host's byte order, and aligned for its type, the file is the volume: mapped, not read
    // (out of core).
    if (!swapped && layout.headerBytes % core::bytesPerVoxel(layout.type) == 0)
        return placed(core::Volume(name, layout.dims, layout.spacing, layout.type,
                                   core::MappedFile::open(path, layout.headerBytes, count * core::bytesPerVoxel(layout.type))));
    core::Volume volume(name, layout.dims, layout.spacing, layout.type);
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(layout.headerBytes));
    const auto bytes = volume.bytes();
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
        throw core::InputError(name + ": read failed");
    if (swapped)
        swapBytesInPlace(bytes, core::bytesPerVoxel(layout.type));
    return placed(std::move(volume));
}

}  // namespace cornrow::datasets
