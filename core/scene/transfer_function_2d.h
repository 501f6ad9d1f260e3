#pragma once
// A transfer function over two axes, the windowed value t and the gradient magnitude g, both in
// [0, 1] (g is |grad f| over the gradient volume's largest magnitude): boundaries are where g is
// high (Levoy 1988), so a box over (t, g) picks a boundary out of tissue of similar value (Kniss
// et al. 2002). The JSON of the command-line contract:
//   {"boxes": [{"t": [t0, t1], "g": [g0, g1], "rgba": [r, g, b, a], "soft": s}, ...]}
// A box's weight is 1 inside and falls linearly to 0 over the outer s/2 of its width along each
// axis (s = 0 a hard box, s = 1 a tent); boxes combine as emission-absorption layers: opacities
// as 1 - prod(1 - a_i), colour weighted by each box's opacity. `a` holds at the reference distance
// (opacity correction rescales it, as the 1D function's). The GLSL twin is common_layers.glsl.

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace cornrow::core {

struct TransferBox {
    glm::dvec2 t{0.0, 1.0}, g{0.0, 1.0};
    glm::dvec4 rgba{1.0};
    double soft = 0.0;
    bool operator==(const TransferBox&) const = default;
};

// Uniform arrays of the GPU twin hold this many.
inline constexpr std::size_t kMaxTransferBoxes = 16;

class TransferFunction2D {
public:
    // Throws InputError naming `source` for no boxes, more than kMaxTransferBoxes, a range that is
    // empty or outside [0, 1] (a box outside its axes), or a colour, opacity or softness outside
    // [0, 1] or not finite.
    TransferFunction2D(std::vector<TransferBox> boxes, const std::string& source);
    // The file of the contract; named by its path.
    static TransferFunction2D fromJsonFile(const std::filesystem::path& path);
    static TransferFunction2D fromJson(const std::string& text, const std::string& source);
    std::string toJson() const;

    // Straight colour and opacity at (t, g).
    glm::dvec4 evaluate(double t, double g) const;
    // The largest opacity over t in [t0, t1], whatever g (empty space: a brick is transparent
    // where no box reaches its range of values).
    double maxOpacity(double t0, double t1) const;
    const std::vector<TransferBox>& boxes() const { return boxes_; }
    // The file it was read from; empty for one given inline or made in code.
    const std::string& name() const { return name_; }
    bool operator==(const TransferFunction2D&) const = default;

private:
    std::vector<TransferBox> boxes_;
    std::string name_;
};

// A box's weight along one axis at x (range [lo, hi], softness s): the twin of boxWeight in
// common_layers.glsl.
inline double boxWeight(double x, const glm::dvec2& range, double soft)
{
    if (!(x >= range.x && x <= range.y))
        return 0.0;
    if (!(soft > 0.0))
        return 1.0;
    const double margin = 0.5 * soft * (range.y - range.x);
    const double inside = std::min(x - range.x, range.y - x) / margin;
    return inside < 1.0 ? inside : 1.0;
}

}  // namespace cornrow::core
