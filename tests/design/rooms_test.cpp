// The rooms' build check: the GL-free libraries reach no GL header, however deep in their
// includes, and each room of the model includes only the rooms below it (data flows one way:
// volume -> scene -> bricks, images beside; GL above them all). Reads the sources themselves
// (CORNROW_SOURCE_DIR) and follows every quoted include of the project's.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = CORNROW_SOURCE_DIR;

// The GL-free libraries' sources, as folders (every file in them) or files.
const std::vector<std::string> kGlFree = {
    "core/atomic_file", "core/box.h", "core/error.h", "core/input_limits", "core/mapped_file", "core/parallel.h",
    "core/text_file", "core/volume/", "core/scene/", "core/image/", "core/bricks/", "shaders/shader_composer",
    "shaders/shader_sources.h", "datasets/", "gradients/", "reference/", "levers/", "slicer/slice_geometry",
    "slicer/slice_plan", "raycaster/brick_proxy", "raycaster/ray_scene_check", "renderer/mode", "renderer/sampling.h",
    "renderer/scene_builder", "app/viewer/view_state", "app/viewer/view_layout", "app/viewer/transfer_editor",
    "app/viewer/split_view"};

bool isGlHeader(const std::string& include)
{
    static const std::regex gl(R"(^(GL/|EGL/|GLFW/|imgui|backends/|core/gl/|slicer/slice_renderer|slicer/slice_view|)"
                               R"(raycaster/ray_caster\.h|renderer/renderer\.h))");
    return std::regex_search(include, gl);
}

std::vector<std::string> includesOf(const fs::path& file)
{
    static const std::regex include(R"(^\s*#\s*include\s*["<]([^">]+)[">])");
    std::vector<std::string> found;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, include))
            found.push_back(m[1].str());
    }
    return found;
}

// The chain of includes from `file` to the first GL header it reaches, or empty.
std::vector<std::string> glChain(const std::string& file, std::set<std::string>& seen)
{
    if (!seen.insert(file).second)
        return {};
    for (const std::string& include : includesOf(kRoot / file)) {
        if (isGlHeader(include))
            return {file, include};
        if (fs::exists(kRoot / include)) {
            auto chain = glChain(include, seen);
            if (!chain.empty()) {
                chain.insert(chain.begin(), file);
                return chain;
            }
        }
    }
    return {};
}

std::vector<std::string> sourcesUnder(const std::string& prefix)
{
    std::vector<std::string> files;
    const fs::path start = kRoot / fs::path(prefix).parent_path();
    for (const auto& entry : fs::recursive_directory_iterator(start)) {
        const std::string relative = fs::relative(entry.path(), kRoot).string();
        const std::string extension = entry.path().extension().string();
        if (entry.is_regular_file() && (extension == ".h" || extension == ".cpp") && relative.starts_with(prefix))
            files.push_back(relative);
    }
    return files;
}

}  // namespace

TEST_CASE("the GL-free libraries reach no GL header through any include", "[design]")
{
    std::size_t files = 0;
    for (const std::string& prefix : kGlFree)
        for (const std::string& file : sourcesUnder(prefix)) {
            std::set<std::string> seen;
            const std::vector<std::string> chain = glChain(file, seen);
            std::string path;
            for (const auto& step : chain)
                path += (path.empty() ? "" : " -> ") + step;
            INFO(path);
            CHECK(chain.empty());
            ++files;
        }
    CHECK(files > 80);
}

TEST_CASE("each room of the model includes only the rooms below it", "[design]")
{
    // Room -> the project folders its files may include.
    const std::map<std::string, std::set<std::string>> allowed{
        {"core/volume/", {"core/volume/"}},
        {"core/scene/", {"core/volume/", "core/scene/"}},
        {"core/image/", {"core/volume/", "core/image/"}},
        {"core/bricks/", {"core/volume/", "core/scene/", "core/bricks/"}},
    };
    const std::set<std::string> rooms{"core/volume/", "core/scene/", "core/image/", "core/bricks/", "core/gl/"};
    for (const auto& [room, may] : allowed)
        for (const std::string& file : sourcesUnder(room))
            for (const std::string& include : includesOf(kRoot / file)) {
                for (const std::string& other : rooms)
                    if (include.starts_with(other)) {
                        INFO(file << " includes " << include);
                        CHECK(may.contains(other));
                    }
            }
}

TEST_CASE("shaders/README.md names every file of the folder", "[design]")
{
    std::ifstream in(kRoot / "shaders" / "README.md");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(kRoot / "shaders")) {
        const std::string name = entry.path().filename().string();
        if (name == "README.md")
            continue;
        INFO(name);
        CHECK(text.find("`" + name + "`") != std::string::npos);
        ++files;
    }
    CHECK(files >= 18);
}
