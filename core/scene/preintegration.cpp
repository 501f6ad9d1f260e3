#include "core/scene/preintegration.h"

#include "core/parallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace cornrow::core {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// H(a) = integral_0^a -ln(1 - s) ds = (1 - a) ln(1 - a) + a, accurate near 0 through log1p; H(1) = 1.
double depthIntegral(double a)
{
    return a >= 1.0 ? 1.0 : (1.0 - a) * std::log1p(-a) + a;
}

// Mean extinction -ln(1 - a) over a linear from a0 to a1 (both in [0, 1], not both 1), given
// also their transparencies u = 1 - a, which near an opaque end are exact where a rounds to 1
// (seen: a pre-integration table's row from t = 1 came out NaN). Below a = 1/2 from the depth
// integral H(a), accurate near 0; above from K(u) = integral_u^1 -ln(s) ds = u - u ln(u) (less a
// constant), accurate near u = 0.
double meanExtinction(double a0, double a1, double u0, double u1)
{
    const double d = a1 - a0;
    if (std::abs(d) <= 1e-6 * std::min(u0, u1)) {
        // The mean of a nearly constant function: its midpoint.
        const double a = 0.5 * (a0 + a1);
        return a <= 0.5 ? -std::log1p(-a) : -std::log(0.5 * (u0 + u1));
    }
    if (std::max(a0, a1) <= 0.5)
        return (depthIntegral(a1) - depthIntegral(a0)) / d;
    const auto k = [](double u) { return u > 0.0 ? u - u * std::log(u) : 0.0; };
    return (k(u0) - k(u1)) / (u0 - u1);
}

// Gauss-Legendre, 8 points on [0, 1].
constexpr std::array<double, 8> kNodes{0.0198550717512319, 0.1016667612931866, 0.2372337950418355, 0.4082826787521751,
                                       0.5917173212478249, 0.7627662049581645, 0.8983332387068134, 0.9801449282487681};
constexpr std::array<double, 8> kWeights{0.0506142681451881, 0.1111905172266872, 0.1568533229389436, 0.1813418916891810,
                                         0.1813418916891810, 0.1568533229389436, 0.1111905172266872, 0.0506142681451881};

glm::dvec4 under(const glm::dvec4& front, const glm::dvec4& back)
{
    return front + (1.0 - front.a) * back;
}

}  // namespace

glm::dvec4 integratePiece(const glm::dvec4& rgba0, const glm::dvec4& rgba1, double length)
{
    if (!(length > 0.0))
        return glm::dvec4(0.0);
    const double a0 = std::clamp(rgba0.a, 0.0, 1.0), a1 = std::clamp(rgba1.a, 0.0, 1.0);
    const glm::dvec3 c0(rgba0), c1(rgba1);
    if (a0 <= 0.0 && a1 <= 0.0)
        return glm::dvec4(0.0);
    if (a0 >= 1.0 && a1 >= 1.0)
        return glm::dvec4(c0, 1.0);  // opaque from the front: only the front colour is seen
    // (An opacity of 1 at one end only is a point: its optical depth stays finite.)
    // Optical depth from 0 to x, where a(x) = a0 + (a1 - a0) x / L.
    const double slope = (a1 - a0) / length;
    const double transparency = 1.0 - a0;  // u = 1 - a, which runs linearly too
    const auto depth = [&](double x) {
        const double u = std::clamp(transparency - slope * x, 0.0, 1.0);
        return x * meanExtinction(a0, std::clamp(a0 + slope * x, 0.0, 1.0), transparency, u);
    };
    const double total = depth(length);
    const double alpha = -std::expm1(-total);
    if (c0 == c1)
        return glm::dvec4(c0 * alpha, alpha);
    // C = c0 alpha + c' integral_0^L (T(x) - T(L)) dx, with T(x) - T(L) = T(x) (1 - exp(G(x) - G(L))).
    // The integrand is smooth but for the pole of -ln(1 - a) where a would reach 1: the parts are
    // graded towards it so that 1 - a changes by at most a factor 2 across each (Gauss-Legendre
    // then converges fast), and cut so that none holds an optical depth above 1. Past optical
    // depth 36 the integrand is below e^-36 of the rest: the range ends there.
    double end = length;
    if (total > 36.0) {
        double lo = 0.0, hi = length;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (depth(mid) > 36.0 ? hi : lo) = mid;
        }
        end = hi;
    }
    // Breakpoints in x: where 1 - a halves, from the end with the larger 1 - a towards the other.
    std::array<double, 48> cuts{};
    std::size_t count = 0;
    cuts[count++] = 0.0;
    const double u0 = 1.0 - a0, uEnd = 1.0 - std::clamp(a0 + slope * end, 0.0, 1.0);
    if (std::max(u0, uEnd) > 2.0 * std::min(u0, uEnd)) {
        const bool falling = uEnd < u0;  // 1 - a falls along the ray: grade towards the end
        const double big = std::max(u0, uEnd), small = std::max(std::min(u0, uEnd), big * 1e-12);
        std::array<double, 46> grade{};
        std::size_t n = 0;
        for (double u = big / 2.0; u > small && n < grade.size(); u /= 2.0)
            grade[n++] = (u0 - u) / (u0 - uEnd) * end;  // x where 1 - a(x) = u
        if (!falling)
            std::reverse(grade.begin(), grade.begin() + static_cast<std::ptrdiff_t>(n));
        for (std::size_t i = 0; i < n; ++i)
            cuts[count++] = grade[i];
    }
    cuts[count++] = end;
    double integral = 0.0;
    for (std::size_t c = 0; c + 1 < count; ++c) {
        const double x0 = cuts[c], x1 = cuts[c + 1];
        if (!(x1 > x0))
            continue;
        // Where a reaches 1 the depth is infinite (or 0 * inf at x = 0): the most parts.
        const double span = depth(x1) - depth(x0);
        const int parts = std::isfinite(span) ? std::clamp(static_cast<int>(std::ceil(span)), 1, 40) : 40;
        const double h = (x1 - x0) / parts;
        double sum = 0.0;
        for (int p = 0; p < parts; ++p)
            for (std::size_t q = 0; q < kNodes.size(); ++q) {
                const double g = depth(x0 + (p + kNodes[q]) * h);
                sum += kWeights[q] * std::exp(-g) * -std::expm1(g - total);
            }
        integral += sum * h;
    }
    const glm::dvec3 colour = c0 * alpha + (c1 - c0) / length * integral;
    return glm::dvec4(colour, alpha);
}

SegmentIntegrator::SegmentIntegrator(const TransferFunction& tf)
{
    const auto& points = tf.points();
    pieces_.push_back({-kInfinity, points.front().t, points.front().rgba, points.front().rgba});
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
        if (points[k + 1].t > points[k].t)
            pieces_.push_back({points[k].t, points[k + 1].t, points[k].rgba, points[k + 1].rgba});
    pieces_.push_back({points.back().t, kInfinity, points.back().rgba, points.back().rgba});
}

namespace {

Shade shadeAt(const SegmentShading& s, double u)
{
    return {s.front.diffuse + (s.back.diffuse - s.front.diffuse) * u,
            s.front.specular + (s.back.specular - s.front.specular) * u};
}

}  // namespace

SegmentShading SegmentShading::part(double u0, double u1) const
{
    return {shadeAt(*this, u0), shadeAt(*this, u1)};
}

glm::dvec4 SegmentShading::lit(const glm::dvec4& rgba, double u) const
{
    const Shade s = shadeAt(*this, u);
    return glm::dvec4(glm::dvec3(rgba) * s.diffuse + s.specular, rgba.a);
}

glm::dvec4 SegmentIntegrator::integrate(double t0, double t1, double length, const SegmentShading& shading) const
{
    if (!(length > 0.0))
        return glm::dvec4(0.0);
    const auto inside = [](const Piece& p, double t) {
        if (!std::isfinite(p.t0) || !std::isfinite(p.t1))
            return p.rgba0;
        return p.rgba0 + (p.rgba1 - p.rgba0) * ((t - p.t0) / (p.t1 - p.t0));
    };
    if (t0 == t1) {
        // Constant along the segment: the piece that holds t (the later one at a jump).
        const Piece* holder = &pieces_.front();
        for (const Piece& p : pieces_)
            if (p.t0 <= t0)
                holder = &p;
        const glm::dvec4 rgba = inside(*holder, t0);
        return integratePiece(shading.lit(rgba, 0.0), shading.lit(rgba, 1.0), length);
    }
    const bool ascending = t1 > t0;
    glm::dvec4 sum(0.0);
    // The pieces the segment crosses, in the order the segment meets them; u: fraction along it.
    const auto visit = [&](const Piece& p) {
        const double lo = std::max(std::min(t0, t1), p.t0), hi = std::min(std::max(t0, t1), p.t1);
        if (!(hi > lo) || sum.a >= 1.0)
            return;
        const double front = ascending ? lo : hi, back = ascending ? hi : lo;
        const double u0 = (front - t0) / (t1 - t0), u1 = (back - t0) / (t1 - t0);
        sum = under(sum, integratePiece(shading.lit(inside(p, front), u0), shading.lit(inside(p, back), u1),
                                        (u1 - u0) * length));
    };
    if (ascending)
        std::for_each(pieces_.begin(), pieces_.end(), visit);
    else
        std::for_each(pieces_.rbegin(), pieces_.rend(), visit);
    return sum;
}

glm::dvec4 SegmentIntegrator::integrateValues(const IntensityWindow& window, double v0, double v1, double length,
                                              const SegmentShading& shading) const
{
    if (!(window.width > 0.0)) {
        // A step at the centre: t is 0 below it and 1 at and above it, switching where v crosses it.
        const double t0 = window.apply(v0), t1 = window.apply(v1);
        if (t0 == t1)
            return integrate(t0, t0, length, shading);
        const double cross = std::clamp((window.centre - v0) / (v1 - v0), 0.0, 1.0);
        return under(integrate(t0, t0, cross * length, shading.part(0.0, cross)),
                     integrate(t1, t1, (1.0 - cross) * length, shading.part(cross, 1.0)));
    }
    const double r0 = (v0 - window.lower()) / window.width, r1 = (v1 - window.lower()) / window.width;
    if (r0 == r1)
        return integrate(std::clamp(r0, 0.0, 1.0), std::clamp(r0, 0.0, 1.0), length, shading);
    // Where the unclamped coordinate crosses 0 and 1, as fractions of the segment.
    const double ua = std::clamp((0.0 - r0) / (r1 - r0), 0.0, 1.0), ub = std::clamp((1.0 - r0) / (r1 - r0), 0.0, 1.0);
    const double u0 = std::min(ua, ub), u1 = std::max(ua, ub);
    const double c0 = std::clamp(r0, 0.0, 1.0), c1 = std::clamp(r1, 0.0, 1.0);
    glm::dvec4 sum = integrate(c0, c0, u0 * length, shading.part(0.0, u0));
    if (sum.a < 1.0)
        sum = under(sum, integrate(c0, c1, (u1 - u0) * length, shading.part(u0, u1)));
    if (sum.a < 1.0)
        sum = under(sum, integrate(c1, c1, (1.0 - u1) * length, shading.part(u1, 1.0)));
    return sum;
}

std::vector<glm::vec4> preintegrationTable(const TransferFunction& tf, int size, double length)
{
    const SegmentIntegrator integrator(tf);
    std::vector<glm::vec4> table(static_cast<std::size_t>(size) * size);
    const double texel = 1.0 / (size - 1);
    parallelFor(0, size, [&](int j) {
        const double back = j * texel;
        for (int i = 0; i < size; ++i) {
            double front = i * texel, last = back;
            if (std::abs(last - front) < texel) {
                // Closer than a texel: the texel's width around the midpoint, in the same direction.
                const double mid = 0.5 * (front + last), half = 0.5 * texel * (last >= front ? 1.0 : -1.0);
                front = mid - half;
                last = mid + half;
            }
            const glm::dvec4 segment = integrator.integrate(front, last, length);
            glm::vec4& entry = table[static_cast<std::size_t>(j) * size + i];
            if (segment.a >= 1.0) {
                // Opaque within the segment: the colour it shows, at the largest extinction.
                entry = glm::vec4(glm::vec3(glm::dvec3(segment)), static_cast<float>(kMaxExtinction));
            } else if (segment.a > 0.0) {
                // Straight colour: a mean of the function's colours, so within [0, 1]; clamped, as
                // the division of a faint segment's rounding could leave it (seen: inf in float,
                // and NaN where the shader weighs it by an opacity of 0).
                const double extinction = std::min(-std::log1p(-segment.a) / length, kMaxExtinction);
                entry = glm::vec4(glm::vec3(glm::clamp(glm::dvec3(segment) / segment.a, 0.0, 1.0)), static_cast<float>(extinction));
            } else {
                entry = glm::vec4(glm::vec3(glm::dvec3(tf.evaluate(0.5 * (front + last)))), 0.0f);
            }
        }
    });
    return table;
}

glm::vec4 constantSegment(const TransferFunction& tf, double t)
{
    const glm::dvec4 rgba = tf.evaluate(t);
    const double a = std::clamp(rgba.a, 0.0, 1.0);
    const double extinction = a >= 1.0 ? kMaxExtinction : std::min(-std::log1p(-a), kMaxExtinction);
    return glm::vec4(glm::vec3(glm::dvec3(rgba)), static_cast<float>(extinction));
}

}  // namespace cornrow::core
