#include "support/bad_files.h"

#include "support/volume_writers.h"

#include <tiffio.h>
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace cornrow::test {

namespace {

TIFF* openTiff(const std::filesystem::path& path)
{
    TIFF* tiff = TIFFOpen(path.c_str(), "w");
    if (!tiff)
        throw std::runtime_error(path.string() + ": cannot create");
    return tiff;
}

void grey8(TIFF* tiff, std::uint32_t width, std::uint32_t height)
{
    TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, width);
    TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, height);
    TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, 1);
    TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, 8);
    TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
}

// A PNG chunk: length, type, data, CRC over type and data.
void pngChunk(std::ofstream& out, const char* type, const std::vector<unsigned char>& data)
{
    const auto be32 = [&](std::uint32_t v) {
        const unsigned char b[4] = {static_cast<unsigned char>(v >> 24), static_cast<unsigned char>(v >> 16),
                                    static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
        out.write(reinterpret_cast<const char*>(b), 4);
    };
    be32(static_cast<std::uint32_t>(data.size()));
    std::vector<unsigned char> crcd(type, type + 4);
    crcd.insert(crcd.end(), data.begin(), data.end());
    out.write(reinterpret_cast<const char*>(crcd.data()), static_cast<std::streamsize>(crcd.size()));
    be32(static_cast<std::uint32_t>(crc32(0, crcd.data(), static_cast<uInt>(crcd.size()))));
}

}  // namespace

void writeOverclaimingNifti(const std::filesystem::path& path, bool gzip)
{
    const auto small = makeTestVolume(core::VoxelType::Float32, {4, 4, 4});
    NiftiHeader header = niftiHeaderFor(small);
    header.dim = {3, 1500, 1500, 1000, 1, 1, 1, 1};
    writeNiftiFile(path, header, small.bytes(), gzip, false);
}

void writeNiftiWithoutGzipTrailer(const std::filesystem::path& path)
{
    writeNifti(path, makeTestVolume(core::VoxelType::Int16, {8, 8, 8}), true, false);
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 8);
}

void writeOverclaimingTiff(const std::filesystem::path& path)
{
    TIFF* tiff = openTiff(path);
    grey8(tiff, 65536u, 65536u);
    TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, 65536u);
    unsigned char data[16] = {};
    TIFFWriteRawStrip(tiff, 0, data, sizeof data);
    TIFFClose(tiff);
}

void writeOverclaimingTileTiff(const std::filesystem::path& path)
{
    TIFF* tiff = openTiff(path);
    grey8(tiff, 8u, 8u);
    TIFFSetField(tiff, TIFFTAG_TILEWIDTH, 16u);
    TIFFSetField(tiff, TIFFTAG_TILELENGTH, 1u << 28);
    unsigned char data[16] = {};
    TIFFWriteRawTile(tiff, 0, data, sizeof data);
    TIFFClose(tiff);
}

void writeSubsampledYCbCrTiff(const std::filesystem::path& path)
{
    TIFF* tiff = openTiff(path);
    TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, 8u);
    TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, 8u);
    TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, 3);
    TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, 8);
    TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_YCBCR);
    TIFFSetField(tiff, TIFFTAG_YCBCRSUBSAMPLING, 2, 2);
    TIFFSetField(tiff, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, 8u);
    std::vector<unsigned char> data(4 * 4 * 6, 128);  // 4 x 4 blocks of 2x2 Y and one Cb, Cr
    TIFFWriteRawStrip(tiff, 0, data.data(), static_cast<tmsize_t>(data.size()));
    TIFFClose(tiff);
}

void writeOverclaimingPng(const std::filesystem::path& path)
{
    std::ofstream out(path, std::ios::binary);
    out.write("\x89PNG\r\n\x1a\n", 8);
    pngChunk(out, "IHDR", {0, 0, 0x75, 0x30, 0, 0, 0x75, 0x30, 8, 6, 0, 0, 0});
    const unsigned char zeros[16] = {};
    std::vector<unsigned char> idat(64);
    uLongf length = static_cast<uLongf>(idat.size());
    if (compress(idat.data(), &length, zeros, sizeof zeros) != Z_OK)
        throw std::runtime_error("zlib compress failed");
    idat.resize(length);
    pngChunk(out, "IDAT", idat);
    pngChunk(out, "IEND", {});
    if (!out)
        throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace cornrow::test
