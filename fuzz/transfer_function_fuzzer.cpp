// A transfer-function JSON file (--tf): the input is the file. What parses must also build the
// lookup table the renderers upload, and write back to a file that reads to the same points.
#include "core/scene/transfer_function.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    const auto path = fuzz::writeScratch("input.json", fuzz::asText(data, size));
    fuzz::expectAnswer([&] {
        const auto tf = core::TransferFunction::fromJsonFile(path);
        const auto again = fuzz::scratchFolder() / "again.json";
        tf.writeJsonFile(again);
        if (!core::samePoints(tf.points(), core::TransferFunction::fromJsonFile(again).points()))
            std::abort();
    });
    return 0;
}
