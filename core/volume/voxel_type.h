#pragma once
// The voxel types a volume can hold on the GPU side. Loaders convert anything else (for example
// NIfTI int8 or float64) to the nearest of these, or refuse it.

#include <cstddef>
#include <optional>
#include <string_view>

namespace cornrow::core {

enum class VoxelType { UInt8, UInt16, Int16, Float32 };

constexpr std::size_t bytesPerVoxel(VoxelType type)
{
    switch (type) {
    case VoxelType::UInt8: return 1;
    case VoxelType::UInt16:
    case VoxelType::Int16: return 2;
    case VoxelType::Float32: return 4;
    }
    return 0;
}

constexpr std::string_view toString(VoxelType type)
{
    switch (type) {
    case VoxelType::UInt8: return "uint8";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Int16: return "int16";
    case VoxelType::Float32: return "float32";
    }
    return "?";
}

// Accepts the names of docs/cli.md (uint8 uint16 int16 float32).
std::optional<VoxelType> parseVoxelType(std::string_view name);

}  // namespace cornrow::core
