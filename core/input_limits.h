#pragma once
// The one rule every loader and reader applies before allocating what a header claims: the data
// must fit in the bytes the file really holds, after at most `maxExpansion` times their size of
// decompression. Deflate expands at most 1032 times; no PNG or TIFF codec (deflate, LZW,
// PackBits) more than 4096 times. And the memory a single input may take. GL-free.

#include "core/error.h"

#include <cstdint>
#include <string>

namespace cornrow::core {

inline constexpr std::uintmax_t kDeflateMaxExpansion = 1032;
inline constexpr std::uintmax_t kImageCodecMaxExpansion = 4096;

// Throws InputError "WHERE: declares N bytes of WHAT, more than its M bytes can hold (...)".
inline void checkClaimFits(const std::string& where, const std::string& what, std::uintmax_t claimedBytes,
                           std::uintmax_t fileBytes, std::uintmax_t maxExpansion)
{
    if (claimedBytes / maxExpansion > fileBytes)
        throw InputError(where + ": declares " + std::to_string(claimedBytes) + " bytes of " + what + ", more than its " +
                         std::to_string(fileBytes) + " bytes can hold (at most " + std::to_string(maxExpansion) +
                         " times their size)");
}

// The bytes one input (a volume, an image) may take: half the physical memory (the texture copy
// and the gradient volume need room beside it), no more than the memory available now, nor than
// the process's address-space or data limit, nor CORNROW_MEMORY_LIMIT (MiB) when that is set.
// Read once per process.
std::uintmax_t memoryBudgetBytes();

// Throws InputError "SUBJECT needs N MiB, more than this machine allows (M MiB: the reason)".
void checkFitsMemory(const std::string& subject, std::uintmax_t bytes);

}  // namespace cornrow::core
