#include "core/text_file.h"

#include "core/error.h"

#include <fstream>
#include <iterator>

namespace cornrow::core {

std::string readTextFile(const std::filesystem::path& path, const std::string& what)
{
    const std::string name = path.string();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status))
        throw InputError(name + ": no such " + what);
    if (!std::filesystem::is_regular_file(status))
        throw InputError(name + ": the " + what + " is not a regular file (a folder, a FIFO or a device)");
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxTextFileBytes)
        throw InputError(name + ": a " + what + " of " + std::to_string(bytes >> 20) + " MiB, more than the " +
                         std::to_string(kMaxTextFileBytes >> 20) + " MiB such a file may have");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(name + ": cannot open the " + what);
    std::string text(std::istreambuf_iterator<char>(in), {});
    if (in.bad())
        throw InputError(name + ": cannot read the " + what);
    return text;
}

}  // namespace cornrow::core
