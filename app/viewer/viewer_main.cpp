// cornrow-view: the desktop viewer (app/viewer/viewer.h says what it does). This file is the
// command line: the flags of app/options.h, the volume as a positional SPEC or --volume, and the
// exit codes (0 success, 2 bad input, 1 internal error).

#include "app/options.h"
#include "app/viewer/viewer.h"
#include "core/error.h"

#include <filesystem>
#include <iostream>

namespace {

using namespace cornrow;

int run(int argc, char** argv)
{
    const app::ParsedArgs parsed = levers::parseArgs(app::Command::View, {argv + 1, argv + argc});
    if (app::answeredHelp(parsed, app::Command::View))
        return 0;
    if (parsed.positional.size() > 1 || (parsed.positional.size() == 1 && parsed.given.contains("--volume")))
        throw core::InputError("'" + parsed.positional.back() + "': one volume only (SPEC or --volume SPEC)");
    app::viewer::ViewState options = parsed.options;
    if (!parsed.positional.empty())
        options.frame.volume = parsed.positional.front();
    app::viewer::Viewer viewer(options);
    return viewer.run();
}

}  // namespace

int main(int argc, char** argv)
{
    try {
        return run(argc, argv);
    } catch (const cornrow::core::InputError& e) {
        std::cerr << "cornrow-view: " << e.what() << "\n";
        return 2;
    } catch (const std::filesystem::filesystem_error& e) {
        // As in cornrow: only paths the user named reach the file system.
        std::cerr << "cornrow-view: " << cornrow::core::oneLine(e.path1().string()) << ": " << e.code().message() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "cornrow-view: internal error (a bug, please report): " << e.what() << "\n";
        return 1;
    }
}
