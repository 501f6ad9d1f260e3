// A RAW volume and its JSON sidecar: the input is the sidecar's text, a line "--RAW--", and the
// voxel bytes (no separator: the whole input is the sidecar and the RAW file is empty).
#include "datasets/volume_spec.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    const std::string_view input = fuzz::asText(data, size);
    constexpr std::string_view separator = "\n--RAW--\n";
    const std::size_t at = input.find(separator);
    const std::string_view sidecar = input.substr(0, at);
    const std::string_view voxels = at == std::string_view::npos ? std::string_view{} : input.substr(at + separator.size());
    const auto raw = fuzz::writeScratch("input.raw", voxels);
    fuzz::writeScratch("input.raw.json", sidecar);
    fuzz::expectAnswer([&] { datasets::loadVolume(raw.string()); });
    return 0;
}
