#include "core/atomic_file.h"

#include "core/error.h"

#include <unistd.h>

#include <string>
#include <system_error>

namespace cornrow::core {

void writeAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path&)>& write)
{
    namespace fs = std::filesystem;
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError(target.string() + ": folder '" + folder.string() + "' does not exist");
    if (fs::is_directory(target, ec))
        throw InputError(target.string() + ": is a folder, not a file to write");
    // The temporary keeps the extension last so that libraries choosing a codec by name agree.
    const fs::path temp = folder / ("." + target.stem().string() + ".partial-" +
                                    std::to_string(getpid()) + target.extension().string());
    try {
        write(temp);
    } catch (...) {
        fs::remove(temp, ec);
        throw;
    }
    fs::rename(temp, target, ec);
    if (ec) {
        // The reason first: removing the temporary overwrites the error code.
        const std::string reason = ec.message();
        fs::remove(temp, ec);
        throw InputError(target.string() + ": cannot write (" + reason + ")");
    }
}

}  // namespace cornrow::core
