// compare's image readers: PNG (any bit depth and colour type) and TIFF (float or integer). The
// input is the file; a PNG signature names it .png, anything else .tif.
#include "core/image/image_io.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    const bool png = size >= 8 && std::string_view(reinterpret_cast<const char*>(data), 8) == "\x89PNG\r\n\x1a\n";
    const auto path = fuzz::writeScratch(png ? "input.png" : "input.tif", fuzz::asText(data, size));
    fuzz::expectAnswer([&] { core::readImage(path); });
    return 0;
}
