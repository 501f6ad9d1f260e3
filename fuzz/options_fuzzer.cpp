// The command-line option parser of render, bench and cornrow-view: the input's first byte picks
// the command, the rest is the arguments, separated by NUL bytes. What parses is also asked which
// flags each mode ignores, as render does before it warns.
#include "app/options.h"
#include "fuzz/fuzz_input.h"
#include "renderer/mode.h"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    if (size == 0)
        return -1;
    constexpr app::Command commands[] = {app::Command::Render, app::Command::Bench, app::Command::View};
    const app::Command command = commands[data[0] % 3];
    std::vector<std::string> args;
    const std::string_view rest = fuzz::asText(data + 1, size - 1);
    for (std::size_t start = 0; start <= rest.size();) {
        const std::size_t end = std::min(rest.find('\0', start), rest.size());
        args.emplace_back(rest.substr(start, end - start));
        start = end + 1;
    }
    fuzz::expectAnswer([&] {
        const auto parsed = app::parseArgs(command, args);
        for (renderer::Mode mode : renderer::kAllModes)
            app::flagsWithoutEffect(parsed, mode);
    });
    return 0;
}
