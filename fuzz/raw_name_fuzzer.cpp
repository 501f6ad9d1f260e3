// A RAW volume described by its name, `name_WxHxD_TYPE.raw`: the input's first line is the name
// (kept to the characters a file name may hold here), the rest the voxel bytes. No sidecar.
#include "datasets/volume_spec.h"
#include "fuzz/fuzz_input.h"

#include <cctype>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace cornrow;
    const std::string_view input = fuzz::asText(data, size);
    const std::size_t newline = input.find('\n');
    std::string name;
    for (char c : input.substr(0, std::min<std::size_t>(newline, 200)))
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')
            name += c;
    if (name.empty() || name.starts_with('.'))
        name = "x" + name;
    name += ".raw";
    const auto path = fuzz::writeScratch(name, newline == std::string_view::npos ? "" : input.substr(newline + 1));
    fuzz::expectAnswer([&] { datasets::loadVolume(path.string()); });
    std::filesystem::remove(path);
    return 0;
}
