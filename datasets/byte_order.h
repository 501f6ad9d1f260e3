#pragma once
// Byte order of stored voxel data, shared by the loaders (RAW, NIfTI) and the test writers.
// Values reach memory as the file stores them; a loader swaps once, in place, when the file's
// order differs from the host's. TIFF needs none of this: libtiff swaps for us.

#include "core/error.h"

#include <bit>
#include <cstddef>
#include <span>
#include <string>
#include <type_traits>
#include <utility>

namespace cornrow::datasets {

constexpr bool hostIsLittleEndian() { return std::endian::native == std::endian::little; }

// Reverses the bytes of each bytesPerValue-sized value in data (1 is a no-op). The size of data
// must be a multiple of bytesPerValue.
inline void swapBytesInPlace(std::span<std::byte> data, std::size_t bytesPerValue)
{
    if (bytesPerValue == 0 || data.size() % bytesPerValue != 0)
        throw core::InternalError("swapBytesInPlace: " + std::to_string(data.size()) +
                                  " bytes are not a whole number of " +
                                  std::to_string(bytesPerValue) + "-byte values");
    if (bytesPerValue == 1)
        return;
    // A plain pairwise swap per value: GCC turns the fixed-size cases into bswap instructions.
    const auto swapEach = [&data](auto width) {
        constexpr std::size_t n = decltype(width)::value;
        for (std::size_t i = 0; i < data.size(); i += n)
            for (std::size_t b = 0; b < n / 2; ++b)
                std::swap(data[i + b], data[i + n - 1 - b]);
    };
    switch (bytesPerValue) {
    case 2: swapEach(std::integral_constant<std::size_t, 2>{}); return;
    case 4: swapEach(std::integral_constant<std::size_t, 4>{}); return;
    case 8: swapEach(std::integral_constant<std::size_t, 8>{}); return;
    default: break;
    }
    for (std::size_t i = 0; i < data.size(); i += bytesPerValue)
        for (std::size_t b = 0; b < bytesPerValue / 2; ++b)
            std::swap(data[i + b], data[i + bytesPerValue - 1 - b]);
}

}  // namespace cornrow::datasets
