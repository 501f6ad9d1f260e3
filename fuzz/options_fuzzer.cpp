// The levers' readers of user input: the command-line parser of render, bench and cornrow-view,
// and the viewer's state file. The input's first byte picks the reader; for the command line the
// rest is the arguments, separated by NUL bytes (what parses is also asked which flags each mode
// ignores, as render does before it warns), for the state file the rest is its text.
#include "fuzz/fuzz_input.h"
#include "levers/parse.h"
#include "levers/state_json.h"
#include "renderer/mode.h"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    if (size == 0)
        return -1;
    const std::string_view rest = fuzz::asText(data + 1, size - 1);
    if (data[0] % 4 == 3) {
        fuzz::expectAnswer([&] { levers::readLeversJson(std::string(rest), "state.json", levers::Command::View, {}); });
        return 0;
    }
    constexpr levers::Command commands[] = {levers::Command::Render, levers::Command::Bench, levers::Command::View};
    const levers::Command command = commands[data[0] % 4];
    std::vector<std::string> args;
    for (std::size_t start = 0; start <= rest.size();) {
        const std::size_t end = std::min(rest.find('\0', start), rest.size());
        args.emplace_back(rest.substr(start, end - start));
        start = end + 1;
    }
    fuzz::expectAnswer([&] {
        const auto parsed = levers::parseArgs(command, args);
        for (renderer::Mode mode : renderer::kAllModes)
            levers::flagsWithoutEffect(parsed, mode);
    });
    return 0;
}
