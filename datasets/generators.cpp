#include "datasets/generators.h"

#include "core/error.h"
#include "core/parallel.h"

#include <array>
#include <sstream>
#include <cmath>
#include <numbers>
#include <set>

namespace cornrow::datasets {

namespace {

using core::AnalyticField;
using core::InputError;

// Reads the generator-specific keys, refusing unknown ones and malformed numbers.
class KeyReader {
public:
    KeyReader(const std::string& spec, const std::map<std::string, std::string>& keys)
        : spec_(spec), keys_(keys)
    {
    }

    double number(const std::string& key, double fallback, double lo, double hi)
    {
        known_.insert(key);
        const auto it = keys_.find(key);
        if (it == keys_.end())
            return fallback;
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(it->second, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != it->second.size() || !std::isfinite(v))
            throw InputError(spec_ + ": key '" + key + "' expects a number, got '" + it->second + "'");
        if (v < lo || v > hi)
            throw InputError(spec_ + ": key '" + key + "' = " + it->second + " is outside [" +
                             trim(lo) + ", " + trim(hi) + "]");
        return v;
    }

    // Comma-separated numbers, a multiple of `group` of them; empty when the key is absent.
    std::vector<double> numbers(const std::string& key, std::size_t group)
    {
        known_.insert(key);
        const auto it = keys_.find(key);
        std::vector<double> values;
        if (it == keys_.end())
            return values;
        std::stringstream text(it->second);
        for (std::string item; std::getline(text, item, ',');) {
            std::size_t used = 0;
            double v = 0.0;
            try {
                v = std::stod(item, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != item.size() || !std::isfinite(v) || std::abs(v) > 1e6)
                throw InputError(spec_ + ": key '" + key + "' expects numbers within 1e6, got '" + it->second + "'");
            values.push_back(v);
        }
        if (values.empty() || values.size() % group != 0)
            throw InputError(spec_ + ": key '" + key + "' expects numbers in groups of " + std::to_string(group) + ", got '" +
                             it->second + "'");
        return values;
    }

    int axis(const std::string& key, int fallback)
    {
        known_.insert(key);
        const auto it = keys_.find(key);
        if (it == keys_.end())
            return fallback;
        if (it->second == "x")
            return 0;
        if (it->second == "y")
            return 1;
        if (it->second == "z")
            return 2;
        throw InputError(spec_ + ": key '" + key + "' expects x, y or z, got '" + it->second + "'");
    }

    void rejectUnknown() const
    {
        for (const auto& [key, value] : keys_)
            if (!known_.contains(key)) {
                std::string list;
                for (const auto& k : known_)
                    list += (list.empty() ? "" : ", ") + k;
                throw InputError(spec_ + ": unknown key '" + key + "' (this generator takes: n, dims, spacing, type" +
                                 (list.empty() ? "" : ", " + list) + ")");
            }
    }

private:
    static std::string trim(double v)
    {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.')
            s.pop_back();
        return s;
    }

    const std::string& spec_;
    const std::map<std::string, std::string>& keys_;
    std::set<std::string> known_;
};

// Linear falloff over `edge` (in normalised units) centred on the boundary, so that the
// half-value iso-surface of the sampled field lies on the analytic boundary.
double smoothInside(double signedDistance, double edge)
{
    if (edge <= 0.0)
        return signedDistance <= 0.0 ? 1.0 : 0.0;
    return std::clamp(0.5 - signedDistance / edge, 0.0, 1.0);
}

AnalyticField sphereField(double radius, double value, double edge)
{
    return [=](const glm::dvec3& p) {
        return value * smoothInside(glm::length(p - glm::dvec3(0.5)) - radius, edge);
    };
}

AnalyticField shellsField(int count, double edge)
{
    return [=](const glm::dvec3& p) {
        const double d = glm::length(p - glm::dvec3(0.5));
        const double thickness = 0.45 / count * 0.45;
        double v = 0.0;
        for (int k = 0; k < count; ++k) {
            const double radius = 0.45 * (k + 1) / count;
            const double shell = smoothInside(std::abs(d - (radius - 0.5 * thickness)) - 0.5 * thickness, edge);
            v = std::max(v, shell * (k + 1) / count);
        }
        return v;
    };
}

// 3D Shepp-Logan, higher-contrast variant (after Toft, as in Schabel's phantom3d): ten
// ellipsoids over [-1,1]^3, values added where they overlap.
struct Ellipsoid {
    double value, a, b, c, x0, y0, z0, phiDeg, thetaDeg, psiDeg;
};
constexpr std::array<Ellipsoid, 10> kSheppLogan{{
    {1.0, 0.6900, 0.920, 0.810, 0.0, 0.0, 0.0, 0, 0, 0},
    {-0.8, 0.6624, 0.874, 0.780, 0.0, -0.0184, 0.0, 0, 0, 0},
    {-0.2, 0.1100, 0.310, 0.220, 0.22, 0.0, 0.0, -18, 0, 10},
    {-0.2, 0.1600, 0.410, 0.280, -0.22, 0.0, 0.0, 18, 0, 10},
    {0.1, 0.2100, 0.250, 0.410, 0.0, 0.35, -0.15, 0, 0, 0},
    {0.1, 0.0460, 0.046, 0.050, 0.0, 0.1, 0.25, 0, 0, 0},
    {0.1, 0.0460, 0.046, 0.050, 0.0, -0.1, 0.25, 0, 0, 0},
    {0.1, 0.0460, 0.023, 0.050, -0.08, -0.605, 0.0, 0, 0, 0},
    {0.1, 0.0230, 0.023, 0.020, 0.0, -0.606, 0.0, 0, 0, 0},
    {0.1, 0.0230, 0.046, 0.020, 0.06, -0.605, 0.0, 0, 0, 0},
}};

AnalyticField sheppLoganField()
{
    struct Prepared {
        glm::dmat3 rotation;
        glm::dvec3 centre, inverseAxes;
        double value;
    };
    std::vector<Prepared> prepared;
    for (const Ellipsoid& e : kSheppLogan) {
        const double deg = std::numbers::pi / 180.0;
        const double phi = e.phiDeg * deg, theta = e.thetaDeg * deg, psi = e.psiDeg * deg;
        const double cphi = std::cos(phi), sphi = std::sin(phi);
        const double cth = std::cos(theta), sth = std::sin(theta);
        const double cpsi = std::cos(psi), spsi = std::sin(psi);
        // Z-X-Z Euler rotation (rows written out, glm is column-major so transpose).
        const glm::dmat3 rows(cpsi * cphi - cth * sphi * spsi, cpsi * sphi + cth * cphi * spsi, spsi * sth,
                              -spsi * cphi - cth * sphi * cpsi, -spsi * sphi + cth * cphi * cpsi, cpsi * sth,
                              sth * sphi, -sth * cphi, cth);
        prepared.push_back({glm::transpose(rows), {e.x0, e.y0, e.z0},
                            {1.0 / e.a, 1.0 / e.b, 1.0 / e.c}, e.value});
    }
    return [prepared](const glm::dvec3& p) {
        const glm::dvec3 x = 2.0 * p - 1.0;
        double v = 0.0;
        for (const Prepared& e : prepared) {
            const glm::dvec3 q = (e.rotation * (x - e.centre)) * e.inverseAxes;
            if (glm::dot(q, q) <= 1.0)
                v += e.value;
        }
        return std::clamp(v, 0.0, 1.0);
    };
}

// Samples `field` at voxel centres, in parallel over slices; the first voxel's centre at
// `origin` (world millimetres, the voxel axes along R, A, S).
core::Volume sample(const std::string& spec, const GeneratorSettings& s, const AnalyticField& field, const glm::dmat4& indexToWorld)
{
    core::Volume volume(spec, s.dims, s.spacing, s.type);
    volume.setIndexToWorld(indexToWorld);
    const double scale = s.type == core::VoxelType::UInt8    ? 255.0
                         : s.type == core::VoxelType::UInt16 ? 65535.0
                         : s.type == core::VoxelType::Int16  ? 32767.0
                                                             : 1.0;
    const glm::dvec3 dims(s.dims);
    core::parallelFor(0, s.dims.z, [&](int z) {
        for (int y = 0; y < s.dims.y; ++y)
            for (int x = 0; x < s.dims.x; ++x) {
                const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / dims;
                volume.setValue(volume.index(x, y, z), scale * field(p));
            }
    });
    volume.setAnalytic(scale == 1.0 ? field : AnalyticField([field, scale](const glm::dvec3& p) {
        return scale * field(p);
    }));
    volume.setOrientationSource("synthetic");
    return volume;
}

}  // namespace

double marschnerLobb(const glm::dvec3& x, double fm, double alpha)
{
    const double pi = std::numbers::pi;
    const double r = std::sqrt(x.x * x.x + x.y * x.y);
    const double rhoR = std::cos(2.0 * pi * fm * std::cos(pi * r / 2.0));
    return (1.0 - std::sin(pi * x.z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}

std::vector<std::string> generatorNames()
{
    return {"marschner-lobb", "sphere", "shells", "shepp-logan", "constant", "step", "slab", "ramp", "blobs"};
}

core::Volume generate(const std::string& spec, const std::string& generator,
                      const GeneratorSettings& settings)
{
    KeyReader keys(spec, settings.keys);
    // Boundary blur in normalised units: `edge` voxels of the longest axis.
    const auto edgeWidth = [&] {
        return keys.number("edge", 1.0, 0.0, 64.0) / std::max({settings.dims.x, settings.dims.y, settings.dims.z});
    };
    // Any generator's grid may be placed in the world: its first voxel's centre at origin=X,Y,Z mm.
    glm::dmat4 indexToWorld(1.0);
    for (int a = 0; a < 3; ++a)
        indexToWorld[a][a] = settings.spacing[a];
    if (const auto origin = keys.numbers("origin", 3); !origin.empty()) {
        if (origin.size() != 3)
            throw InputError(spec + ": key 'origin' expects X,Y,Z");
        indexToWorld[3] = glm::dvec4(origin[0], origin[1], origin[2], 1.0);
    }
    AnalyticField field;
    if (generator == "blobs") {
        // Gaussian blobs at world positions (an activation map): at=X,Y,Z[,X,Y,Z...] mm, each of
        // peak `value` and falling to 1/e^2 of it at `radius` mm.
        const std::vector<double> at = keys.numbers("at", 3);
        const double radius = keys.number("radius", 8.0, 1e-3, 1e4);
        const double value = keys.number("value", 1.0, -1e30, 1e30);
        std::vector<glm::dvec3> centres;
        for (std::size_t i = 0; i < at.size(); i += 3)
            centres.emplace_back(at[i], at[i + 1], at[i + 2]);
        if (centres.empty())
            centres.push_back(glm::dvec3(indexToWorld * glm::dvec4(glm::dvec3(settings.dims) * 0.5 - 0.5, 1.0)));
        const glm::dvec3 dims(settings.dims);
        field = [centres, radius, value, indexToWorld, dims](const glm::dvec3& p) {
            const glm::dvec3 world(indexToWorld * glm::dvec4(p * dims - 0.5, 1.0));
            double v = 0.0;
            for (const glm::dvec3& c : centres) {
                const glm::dvec3 d = world - c;
                v += std::exp(-2.0 * glm::dot(d, d) / (radius * radius));
            }
            return value * v;
        };
    } else if (generator == "marschner-lobb") {
        const double fm = keys.number("fm", 6.0, 0.0, 1e3);
        const double alpha = keys.number("alpha", 0.25, 0.0, 1e3);
        field = [fm, alpha](const glm::dvec3& p) { return marschnerLobb(2.0 * p - 1.0, fm, alpha); };
    } else if (generator == "sphere") {
        const double radius = keys.number("radius", 0.35, 0.0, 1.0);
        const double value = keys.number("value", 1.0, -1e30, 1e30);
        field = sphereField(radius, value, edgeWidth());
    } else if (generator == "shells") {
        const int count = static_cast<int>(keys.number("count", 3, 1, 64));
        field = shellsField(count, edgeWidth());
    } else if (generator == "shepp-logan") {
        field = sheppLoganField();
    } else if (generator == "constant") {
        const double value = keys.number("value", 1.0, -1e30, 1e30);
        field = [value](const glm::dvec3&) { return value; };
    } else if (generator == "step") {
        const int axis = keys.axis("axis", 0);
        const double at = keys.number("at", 0.5, 0.0, 1.0);
        field = [axis, at](const glm::dvec3& p) { return p[axis] >= at ? 1.0 : 0.0; };
    } else if (generator == "slab") {
        // One voxel layer of value 1, perpendicular to `axis`, at the middle layer.
        const int axis = keys.axis("axis", 2);
        const int n = settings.dims[axis];
        const int layer = n / 2;
        field = [axis, n, layer](const glm::dvec3& p) {
            return static_cast<int>(std::floor(p[axis] * n)) == layer ? 1.0 : 0.0;
        };
    } else if (generator == "ramp") {
        const int axis = keys.axis("axis", 0);
        field = [axis](const glm::dvec3& p) { return p[axis]; };
    } else {
        std::string known;
        for (const auto& n : generatorNames())
            known += (known.empty() ? "" : ", ") + n;
        throw InputError(spec + ": unknown synthetic volume '" + generator + "' (known: " + known + ")");
    }
    keys.rejectUnknown();
    return sample(spec, settings, field, indexToWorld);
}

}  // namespace cornrow::datasets
