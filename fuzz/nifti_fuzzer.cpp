// NIfTI-1, plain and gzipped: the input is the whole file; a gzip magic names it .nii.gz.
#include "datasets/volume_spec.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    const bool gzip = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    const auto path = fuzz::writeScratch(gzip ? "input.nii.gz" : "input.nii", fuzz::asText(data, size));
    fuzz::expectAnswer([&] { datasets::loadVolume(path.string()); });
    return 0;
}
