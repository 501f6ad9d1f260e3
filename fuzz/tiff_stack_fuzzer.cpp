// A TIFF stack (multi-page, strips or tiles, any codec libtiff reads): the input is the file.
#include "datasets/volume_spec.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    const auto path = fuzz::writeScratch("input.tif", fuzz::asText(data, size));
    fuzz::expectAnswer([&] { datasets::loadVolume(path.string()); });
    return 0;
}
