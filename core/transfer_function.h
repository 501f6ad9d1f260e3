#pragma once
// The 1D transfer function of CLI.md: control points (t, r, g, b, a) with t ascending in [0,1],
// colour and opacity linear between points and constant outside. `a` is the opacity of one sample
// at the reference distance (one voxel of the smallest spacing); opacity correction rescales it.
// GL-free: the lookup table it builds is uploaded by the renderers.

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cornrow::core {

struct TransferPoint {
    double t;
    glm::dvec4 rgba;  // straight (not premultiplied) colour, opacity
};

class TransferFunction {
public:
    // Throws InputError naming `source` if points are empty, t is not ascending in [0,1], or a
    // component is outside [0,1] or not finite.
    TransferFunction(std::vector<TransferPoint> points, const std::string& source);

    // A preset name (see presetNames()) or a JSON file {"points": [[t, r, g, b, a], ...]}.
    static TransferFunction fromSpec(const std::string& spec);
    static TransferFunction fromJsonFile(const std::filesystem::path& path);
    // The file fromJsonFile reads back to the same points (doubles in full precision), written
    // atomically. Throws InputError naming `path` if it cannot be written.
    void writeJsonFile(const std::filesystem::path& path) const;
    static TransferFunction preset(std::string_view name);
    static std::vector<std::string> presetNames();

    glm::dvec4 evaluate(double t) const;
    // The largest opacity over [t0, t1] (piecewise linear: at the ends or at a point between).
    double maxOpacity(double t0, double t1) const;
    // `size` samples at t = i / (size - 1): both ends exact; a texture samples it at
    // (t (size - 1) + 0.5) / size.
    std::vector<glm::vec4> lookupTable(int size) const;

    const std::vector<TransferPoint>& points() const { return points_; }
    const std::string& name() const { return name_; }

private:
    std::vector<TransferPoint> points_;
    std::string name_;
};

}  // namespace cornrow::core
