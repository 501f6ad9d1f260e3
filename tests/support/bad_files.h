#pragma once
// Files that lie, for the tests of every bad-input answer (the loaders' unit tests and the README's
// table, tests/app/bad_input_test.cpp): headers claiming far more than their files hold, streams
// cut short, layouts the readers refuse. Each is a few hundred bytes, written with the real
// libraries (libtiff, zlib) where a library can write it.

#include <filesystem>

namespace cornrow::test {

// A NIfTI-1 of 4x4x4 float32 voxels whose header claims 1500 x 1500 x 1000 (9 GB): 608 bytes
// plain, a few hundred gzipped.
void writeOverclaimingNifti(const std::filesystem::path& path, bool gzip);
// A valid .nii.gz of 8x8x8 int16 with its gzip trailer (CRC and length, 8 bytes) cut off.
void writeNiftiWithoutGzipTrailer(const std::filesystem::path& path);
// An 8-bit TIFF declaring 65536 x 65536 pixels in one strip of 16 bytes.
void writeOverclaimingTiff(const std::filesystem::path& path);
// An 8x8 TIFF in tiles of 16 x 2^28 pixels (a 4 GiB tile buffer for 64 pixels).
void writeOverclaimingTileTiff(const std::filesystem::path& path);
// An 8x8 YCbCr TIFF with 2x2 chroma subsampling (its scanlines are shorter than width x 3).
void writeSubsampledYCbCrTiff(const std::filesystem::path& path);
// A PNG declaring 30000 x 30000 RGBA with 16 bytes of deflated zeros.
void writeOverclaimingPng(const std::filesystem::path& path);

}  // namespace cornrow::test
