// The volume spec of the command line: `synthetic:NAME[:key=value,...]` and the path forms. The
// input is the spec's text; the generators run under the fuzzers' memory budget.
#include "datasets/volume_spec.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    const std::string spec(fuzz::asText(data, size));
    // Only the synthetic forms: a fuzzed path would wander the file system.
    if (!spec.starts_with("synthetic:") || spec.find('\n') != std::string::npos)
        return -1;
    fuzz::expectAnswer([&] { datasets::loadVolume(spec); });
    return 0;
}
