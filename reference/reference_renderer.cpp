#include "reference/reference_renderer.h"

#include "core/error.h"
#include "core/image/image_metrics.h"
#include "core/parallel.h"
#include "core/scene/preintegration.h"
#include "core/volume/volume_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace cornrow::reference {

namespace {

// Trilinear reconstruction with GL's conventions for a 3D texture with linear filtering and
// clamp-to-edge: texel centres at (i + 0.5) / n.
class GridField {
public:
    GridField(const core::Volume& volume, const core::GradientVolume* gradients)
        : dims_(volume.dims()), gradients_(gradients)
    {
        const auto stats = core::computeStatistics(volume, 1);
        values_.resize(volume.voxelCount());
        for (std::size_t i = 0; i < values_.size(); ++i) {
            const double v = volume.value(i);
            values_[i] = std::isnan(v) ? stats.min : std::isinf(v) ? (v > 0 ? stats.max : stats.min) : v;
        }
    }

    double value(const glm::dvec3& p) const
    {
        return interpolate<double>(p, [this](std::size_t i) { return values_[i]; });
    }

    glm::dvec3 gradient(const glm::dvec3& p) const
    {
        return interpolate<glm::dvec3>(p, [this](std::size_t i) { return glm::dvec3(gradients_->gradients[i]); });
    }

    // Per brick of kBrick^3 cells (x fastest): whether the classifier gives every value that
    // trilinear reconstruction takes anywhere in it (its voxels and a one-voxel apron) opacity 0.
    // Exact: the values' range in double, the transfer function's own maximum over it.
    static constexpr int kBrick = 8;
    glm::ivec3 bricks() const { return (dims_ + kBrick - 1) / kBrick; }
    std::vector<bool> transparentBricks(const core::Classifier& classifier) const
    {
        const glm::ivec3 n = bricks();
        std::vector<bool> transparent(static_cast<std::size_t>(n.x) * n.y * n.z);
        core::parallelFor(0, n.z, [&](int bz) {
            for (int by = 0; by < n.y; ++by)
                for (int bx = 0; bx < n.x; ++bx) {
                    const glm::ivec3 b(bx, by, bz);
                    const glm::ivec3 lo = glm::max(b * kBrick - 1, glm::ivec3(0));
                    const glm::ivec3 hi = glm::min((b + 1) * kBrick, dims_ - 1);
                    double low = std::numeric_limits<double>::infinity(), high = -low;
                    for (int z = lo.z; z <= hi.z; ++z)
                        for (int y = lo.y; y <= hi.y; ++y)
                            for (int x = lo.x; x <= hi.x; ++x) {
                                const double v = values_[(static_cast<std::size_t>(z) * dims_.y + y) * dims_.x + x];
                                low = std::min(low, v);
                                high = std::max(high, v);
                            }
                    const double t0 = classifier.window.apply(low), t1 = classifier.window.apply(high);
                    transparent[(static_cast<std::size_t>(bz) * n.y + by) * n.x + bx] =
                        classifier.transferFunction.maxOpacity(std::min(t0, t1), std::max(t0, t1)) == 0.0;
                }
        });
        return transparent;
    }

private:
    template <typename T, typename F> T interpolate(const glm::dvec3& p, F&& at) const
    {
        glm::dvec3 u = p * glm::dvec3(dims_) - 0.5;
        glm::ivec3 i0, i1;
        glm::dvec3 f;
        for (int a = 0; a < 3; ++a) {
            u[a] = std::clamp(u[a], 0.0, static_cast<double>(dims_[a] - 1));
            i0[a] = static_cast<int>(std::floor(u[a]));
            i1[a] = std::min(i0[a] + 1, dims_[a] - 1);
            f[a] = u[a] - i0[a];
        }
        const auto index = [this](int x, int y, int z) {
            return (static_cast<std::size_t>(z) * dims_.y + y) * dims_.x + x;
        };
        T c[2][2][2];
        for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx)
                    c[dz][dy][dx] = at(index(dx ? i1.x : i0.x, dy ? i1.y : i0.y, dz ? i1.z : i0.z));
        const auto lerp = [](const T& a, const T& b, double t) { return a + (b - a) * t; };
        const T y0 = lerp(lerp(c[0][0][0], c[0][0][1], f.x), lerp(c[0][1][0], c[0][1][1], f.x), f.y);
        const T y1 = lerp(lerp(c[1][0][0], c[1][0][1], f.x), lerp(c[1][1][0], c[1][1][1], f.x), f.y);
        return lerp(y0, y1, f.z);
    }

    glm::ivec3 dims_;
    std::vector<double> values_;
    const core::GradientVolume* gradients_;
};

struct Ray {
    glm::dvec3 origin, direction;
};

// Where a ray p(a) = start + a velocity (normalised box coordinates) crosses the planes of voxel
// centres, u = (i + 0.5) / n along each axis, in increasing a. No planes for dims 0 (an analytic
// source, smooth everywhere).
class CellCrossings {
public:
    CellCrossings(glm::ivec3 dims, const glm::dvec3& start, const glm::dvec3& velocity)
    {
        for (int axis = 0; axis < 3; ++axis) {
            const double u = start[axis] * dims[axis] - 0.5, du = velocity[axis] * dims[axis];
            if (dims[axis] < 2 || du == 0.0) {
                perUnit_[axis] = 0.0;
                continue;
            }
            // a at which the voxel coordinate reaches index j: (j - u) / du.
            start_[axis] = u;
            perUnit_[axis] = 1.0 / du;
            index_[axis] = du > 0.0 ? std::floor(u) + 1.0 : std::ceil(u) - 1.0;
            direction_[axis] = du > 0.0 ? 1.0 : -1.0;
            last_[axis] = du > 0.0 ? dims[axis] - 1.0 : 0.0;
        }
    }

    // The first crossing beyond a + tolerance (infinity when none is left).
    double next(double a, double tolerance)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int axis = 0; axis < 3; ++axis) {
            if (perUnit_[axis] == 0.0)
                continue;
            double& j = index_[axis];
            while ((j - last_[axis]) * direction_[axis] <= 0.0 && (j - start_[axis]) * perUnit_[axis] <= a + tolerance)
                j += direction_[axis];
            if ((j - last_[axis]) * direction_[axis] <= 0.0)
                best = std::min(best, (j - start_[axis]) * perUnit_[axis]);
        }
        return best;
    }

private:
    glm::dvec3 start_{0.0}, perUnit_{0.0}, index_{0.0}, direction_{0.0}, last_{0.0};
};

glm::dvec3 shade(const core::Lighting& l, const glm::dvec3& colour, const glm::dvec3& gradient,
                 const glm::dvec3& toEye, double threshold)
{
    const core::Shade s = core::blinnPhong(l, gradient, toEye, threshold);
    return colour * s.diffuse + glm::dvec3(s.specular);
}

}  // namespace

namespace {

// One scene's rays, each integrated on the CPU: what every ray of an image shares, and the two
// ways a ray is summed (exactly between its sub-interval boundaries, or at its samples).
class RayIntegrator {
public:
    RayIntegrator(const core::Scene& scene, const ReferenceSettings& settings)
        : scene_(scene), settings_(settings), volume_(*scene.volume), analytic_(settings.source == ReferenceSource::Analytic),
          lit_(scene.lit()), grid_(volume_, lit_ || scene.classifiesByGradient() ? scene.gradients : nullptr), box_(scene.worldBox()), boxSize_(box_.size()),
          classifier_(scene.classifier), ds0_(classifier_.referenceDistance), ds_(settings.step * ds0_),
          threshold_(lit_ ? scene.lighting.gradientThreshold * scene.gradients->maxMagnitude : 0.0),
          integrator_(classifier_.transferFunction), bricks_(grid_.bricks()), dims_(volume_.dims())
    {
        // Empty space: sub-intervals inside a brick the classifier makes transparent add nothing,
        // so a ray jumps from inside one to the last sub-interval boundary before it leaves (the
        // boundaries stay where they were: the image is the same to the bit, only sooner).
        if (exact() && !analytic_ && settings.skipEmptySpace)
            transparent_ = grid_.transparentBricks(classifier_);
        for (const core::OverlayLayer& o : scene.overlays)
            overlays_.emplace_back(*o.volume, nullptr);
        if (scene.classifiesByGradient())
            gradientScale_ = scene.gradients->maxMagnitude > 0.0 ? 1.0 / scene.gradients->maxMagnitude : 0.0;
    }

    // Opacity-corrected DVR is integrated exactly; MIP, isosurfaces and DVR without opacity
    // correction (whose model is the samples themselves) at their samples.
    // A layered scene's at samples too: a tinted colour, a region's boundary, an overlay and a
    // classification by gradient are not pieces of the 1D transfer function.
    bool exact() const
    {
        return scene_.compositing == core::Compositing::Dvr && classifier_.opacityCorrection && !scene_.layered();
    }
    glm::dvec4 integrate(const Ray& ray, double t0, double t1) const
    {
        if (scene_.layered())
            return integrateLayered(ray, t0, t1 - t0);
        return exact() ? integrateExactly(ray, t0, t1 - t0) : integrateSamples(ray, t0, t1 - t0);
    }

private:
    glm::dvec3 toBox(const glm::dvec3& world) const { return (world - box_.min) / boxSize_; }
    double value(const glm::dvec3& world) const
    {
        const glm::dvec3 p = toBox(world);
        return analytic_ ? volume_.analytic()(glm::clamp(p, 0.0, 1.0)) : grid_.value(p);
    }
    glm::dvec3 gradient(const glm::dvec3& world) const
    {
        if (!analytic_)
            return grid_.gradient(toBox(world));
        // Central differences of the function itself, half a voxel either side.
        const glm::dvec3 spacing = volume_.spacing();
        glm::dvec3 g;
        for (int a = 0; a < 3; ++a) {
            glm::dvec3 h(0.0);
            h[a] = 0.5 * spacing[a];
            g[a] = (value(world + h) - value(world - h)) / spacing[a];
        }
        return g;
    }
    // The ray's state along its sub-intervals: at a0 (from the clip box's entry) the value front
    // and, once a lit sub-interval needed it, the shading.
    struct Front {
        double a0 = 0.0, value = 0.0;
        std::optional<core::Shade> shading;
    };
    // The ray in cell coordinates (cell i spans [i, i + 1)): where it starts, per unit of a.
    struct CellRay {
        glm::dvec3 start, velocity;
    };
    void skipTransparent(const Ray& ray, const CellRay& cells, double t0, double length, int& k, Front& front) const;
    glm::dvec4 integrateExactly(const Ray& ray, double t0, double length) const;
    glm::dvec4 integrateSamples(const Ray& ray, double t0, double length) const;
    glm::dvec4 integrateLayered(const Ray& ray, double t0, double length) const;
    glm::dvec4 classifyLayers(const glm::dvec3& position) const;
    glm::dvec4 regionBoundary(const Ray& ray, double lo, double ilo, double hi) const;
    glm::dvec4 isosurface(const Ray& ray, double lo, double hi, double vlo) const;

    const core::Scene& scene_;
    const ReferenceSettings& settings_;
    const core::Volume& volume_;
    const bool analytic_, lit_;
    const GridField grid_;
    const core::Box box_;
    const glm::dvec3 boxSize_;
    const core::Classifier& classifier_;
    const double ds0_, ds_, threshold_;
    const core::SegmentIntegrator integrator_;
    const glm::ivec3 bricks_, dims_;
    std::vector<bool> transparent_;
    std::vector<GridField> overlays_;  // each overlay's values, as its texture reconstructs them
    double gradientScale_ = 0.0;       // 1 / the largest gradient magnitude
};

void RayIntegrator::skipTransparent(const Ray& ray, const CellRay& cells, double t0, double length, int& k, Front& front) const
{
    const glm::dvec3& start = cells.start;
    const glm::dvec3& velocity = cells.velocity;
    const glm::dvec3 c = start + front.a0 * velocity;
    const glm::ivec3 b = glm::clamp(glm::ivec3(glm::floor(c / double(GridField::kBrick))), glm::ivec3(0), bricks_ - 1);
    if (!transparent_[(static_cast<std::size_t>(b.z) * bricks_.y + b.y) * bricks_.x + b.x])
        return;
    double leave = length;  // where the ray leaves the brick
    for (int axis = 0; axis < 3; ++axis) {
        if (velocity[axis] == 0.0)
            continue;
        const double face = velocity[axis] > 0.0 ? std::min((b[axis] + 1) * GridField::kBrick, dims_[axis])
                                                 : b[axis] * GridField::kBrick;
        leave = std::min(leave, (face - start[axis]) / velocity[axis]);
    }
    const int last = static_cast<int>(std::floor(leave / ds_));
    if (last > k && last * ds_ > front.a0 && last * ds_ < length) {
        k = last;
        front.a0 = k * ds_;
        front.value = value(ray.origin + ray.direction * (t0 + front.a0));
        front.shading.reset();
    }
}

// Sub-intervals of at most ds from the entry to the exit, also cut where the ray crosses a plane
// of voxel centres (on the grid: there trilinear reconstruction has its kinks, smooth cubics
// between them); the scalar is taken as linear over each and the transfer function, the window
// and the opacity integrated exactly across it (core/scene/preintegration.h). So the error is the
// scalar's linearisation and the lighting's, O(ds^2), however steep the transfer function.
// (The stop at settings.opaqueAt: in double the sum reaches 1 exactly only some thirty optical
// depths in, far inside an opaque object, so the reference stops a hair before, its error far
// below what it measures.)
glm::dvec4 RayIntegrator::integrateExactly(const Ray& ray, double t0, double length) const
{
    const auto at = [&](double a) { return ray.origin + ray.direction * (t0 + a); };
    CellCrossings crossings(analytic_ ? glm::ivec3(0) : volume_.dims(), toBox(at(0.0)), ray.direction / boxSize_);
    // Shading: Blinn-Phong from the gradient at each sub-interval's ends, linear between.
    const auto shadingAt = [&](double a) {
        return core::blinnPhong(scene_.lighting, gradient(at(a)), -ray.direction, threshold_);
    };
    Front front{0.0, value(at(0.0)), std::nullopt};
    const CellRay cells{toBox(at(0.0)) * glm::dvec3(dims_), ray.direction / boxSize_ * glm::dvec3(dims_)};
    glm::dvec4 sum(0.0);
    for (int k = 0; front.a0 < length && sum.a < settings_.opaqueAt;) {
        if (!transparent_.empty())
            skipTransparent(ray, cells, t0, length, k, front);
        const double a0 = front.a0;
        const double grid = std::min((k + 1) * ds_, length);
        const double a1 = std::min(grid, crossings.next(a0, 1e-9 * ds_));
        if (a1 >= grid)
            ++k;
        const double back = value(at(a1));
        const double f = classifier_.window.apply(front.value), b = classifier_.window.apply(back);
        std::optional<core::Shade> backShading;
        if (classifier_.transferFunction.maxOpacity(std::min(f, b), std::max(f, b)) > 0.0) {
            core::SegmentShading light;
            if (lit_) {
                if (!front.shading)
                    front.shading = shadingAt(a0);
                backShading = shadingAt(a1);
                light = {*front.shading, *backShading};
            }
            const glm::dvec4 segment = integrator_.integrateValues(classifier_.window, front.value, back, (a1 - a0) / ds0_, light);
            sum += (1.0 - sum.a) * segment;
        }
        front = {a1, back, backShading};
    }
    return sum;
}

// The isosurface between the ray's distances lo (value vlo) and hi, refined by bisection.
glm::dvec4 RayIntegrator::isosurface(const Ray& ray, double lo, double hi, double vlo) const
{
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double vm = value(ray.origin + ray.direction * mid);
        if ((vlo - scene_.iso) * (vm - scene_.iso) <= 0.0) {
            hi = mid;
        } else {
            lo = mid;
            vlo = vm;
        }
    }
    const glm::dvec3 hit = ray.origin + ray.direction * (0.5 * (lo + hi));
    glm::dvec3 colour(classifier_.transferFunction.evaluate(classifier_.window.apply(scene_.iso)));
    if (lit_)
        colour = shade(scene_.lighting, colour, gradient(hit), -ray.direction, threshold_);
    return glm::dvec4(colour, 1.0);
}

// At the middle of each step of ds from the entry: MIP's maximum, the first crossing of the
// isosurface, or (opacity correction off: the model is the samples themselves, each of opacity a
// whatever the distance it stands for) the samples composited.
glm::dvec4 RayIntegrator::integrateSamples(const Ray& ray, double t0, double length) const
{
    const bool mip = scene_.compositing == core::Compositing::Mip;
    const bool iso = scene_.compositing == core::Compositing::Iso;
    const int steps = static_cast<int>(std::ceil(length / ds_ - 1e-4));
    glm::dvec4 sum(0.0);
    double maximum = 0.0, previous = 0.0;
    for (int k = 0; k < steps; ++k) {
        const double a0 = k * ds_, a1 = std::min(a0 + ds_, length);
        const glm::dvec3 position = ray.origin + ray.direction * (t0 + 0.5 * (a0 + a1));
        const double v = value(position);
        if (mip) {
            maximum = std::max(maximum, classifier_.window.apply(v));
            continue;
        }
        if (iso) {
            if (k > 0 && (previous - scene_.iso) * (v - scene_.iso) <= 0.0 && previous != v)
                return isosurface(ray, t0 + 0.5 * (a0 - ds_ + a0), t0 + 0.5 * (a0 + a1), previous);
            previous = v;
            continue;
        }
        const glm::dvec4 tf = classifier_.transferFunction.evaluate(classifier_.window.apply(v));
        const double alpha = std::clamp(tf.a, 0.0, 1.0);
        glm::dvec3 colour(tf);
        if (lit_ && alpha > 0.0)
            colour = shade(scene_.lighting, colour, gradient(position), -ray.direction, threshold_);
        sum += (1.0 - sum.a) * glm::dvec4(colour * alpha, alpha);
    }
    return mip ? glm::dvec4(maximum) : sum;
}

// The label layer's boundary between the ray's distances lo (indicator ilo) and hi, either side of
// 1/2: refined by bisection, the region's colour lit from the indicator's gradient (no threshold,
// as common_labels.glsl), premultiplied at the region's opacity.
glm::dvec4 RayIntegrator::regionBoundary(const Ray& ray, double lo, double ilo, double hi) const
{
    const core::LabelLayer& layer = *scene_.labels;
    const auto boxAt = [&](double t) { return toBox(ray.origin + ray.direction * t); };
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double im = layer.indicatorAt(boxAt(mid));
        if (core::crossesBoundary(ilo, im)) {
            hi = mid;
        } else {
            lo = mid;
            ilo = im;
        }
    }
    const glm::dvec3 hit = boxAt(0.5 * (lo + hi));
    const glm::dvec4 label(layer.entry(layer.idAt(hit)));
    const glm::dvec3 colour = shade(scene_.lighting, glm::dvec3(label), layer.indicatorGradient(hit), -ray.direction, 0.0);
    return glm::dvec4(colour * label.a, label.a);
}

// A layered sample's straight colour and opacity at ds0, as common_layers.glsl's classifySample
// before its opacity correction: the intensity (its 1D or 2D function, its gradient opacity), the
// label layer's tint, then each overlay in order.
glm::dvec4 RayIntegrator::classifyLayers(const glm::dvec3& position) const
{
    const glm::dvec3 p = toBox(position);
    const double g = classifier_.readsGradient() ? glm::length(gradient(position)) * gradientScale_ : 0.0;
    glm::dvec4 c = core::classifyValue(classifier_, value(position), g);
    if (scene_.labels && scene_.labels->style == core::LabelStyle::Tint) {
        const glm::dvec4 label(scene_.labels->entry(scene_.labels->idAt(p)));
        if (label.a > 0.0)
            c = glm::dvec4(glm::dvec3(label), c.a * label.a);
    }
    if (scene_.labels && scene_.labels->style == core::LabelStyle::Mask && !(scene_.labels->entry(scene_.labels->idAt(p)).a > 0.0f))
        c.a = 0.0;
    for (std::size_t i = 0; i < overlays_.size(); ++i) {
        const core::OverlayLayer& o = scene_.overlays[i];
        const glm::dvec3 q = core::overlayCoordinate(o, p);
        if (glm::any(glm::lessThan(q, glm::dvec3(0.0))) || glm::any(glm::greaterThan(q, glm::dvec3(1.0))))
            c = o.op == core::OverlayOperator::Mask ? glm::dvec4(glm::dvec3(c), 0.0) : c;
        else
            c = core::applyOverlay(o, c, overlays_[i].value(q));
    }
    return c;
}

// A layered scene: at the middle of each step of ds from the entry, the sample's classification
// (classifyLayers) with opacity correction for the step's length; a label layer's surface style's
// boundaries found between consecutive samples (and the entry and exit) and composited in their
// place. First order in ds where a tinted colour, a box's edge or a mask jumps; the reference's
// error estimate measures it.
glm::dvec4 RayIntegrator::integrateLayered(const Ray& ray, double t0, double length) const
{
    const core::LabelLayer* layer = scene_.labels;
    const bool surface = layer && layer->style == core::LabelStyle::Surface;
    const int steps = std::max(static_cast<int>(std::ceil(length / ds_ - 1e-4)), 1);
    glm::dvec4 sum(0.0);
    double tested = t0;
    double inside = surface ? layer->indicatorAt(toBox(ray.origin + ray.direction * t0)) : 0.0;
    const auto boundaryTo = [&](double t) {
        const double next = layer->indicatorAt(toBox(ray.origin + ray.direction * t));
        if (core::crossesBoundary(inside, next))
            sum += (1.0 - sum.a) * regionBoundary(ray, tested, inside, t);
        tested = t;
        inside = next;
    };
    for (int k = 0; k < steps && sum.a < settings_.opaqueAt; ++k) {
        const double a0 = k * ds_, a1 = std::min(a0 + ds_, length);
        const double t = t0 + 0.5 * (a0 + a1);
        const glm::dvec3 position = ray.origin + ray.direction * t;
        if (surface)
            boundaryTo(t);
        const glm::dvec4 c = classifyLayers(position);
        const double ratio = (a1 - a0) / ds0_;
        const double alpha = classifier_.opacityCorrection ? core::correctOpacity(c.a, ratio) : std::clamp(c.a, 0.0, 1.0);
        if (alpha > 0.0) {
            glm::dvec3 colour(c);
            if (lit_)
                colour = shade(scene_.lighting, colour, gradient(position), -ray.direction, threshold_);
            sum += (1.0 - sum.a) * glm::dvec4(colour * alpha, alpha);
        }
    }
    if (surface && sum.a < settings_.opaqueAt)
        boundaryTo(t0 + length);
    return sum;
}

}  // namespace

core::Image renderReference(const core::Scene& scene, const core::Camera& camera, glm::ivec2 size,
                            const ReferenceSettings& settings)
{
    const core::Volume& volume = *scene.volume;
    if (settings.source == ReferenceSource::Analytic && !volume.analytic())
        throw core::SceneError({core::Setting::ReferenceSource},
                               volume.name() + ": the analytic source needs a synthetic volume with a known function");
    if (scene.lit() && !scene.gradients)
        throw core::InternalError("the reference of a lit scene needs its gradient volume");
    if (scene.lit() && !scene.gradients->whole())
        throw core::InputError(scene.gradients->refusal);  // it reads them all
    const RayIntegrator integrator(scene, settings);
    const core::Box clip = scene.worldClipBox();
    const glm::dmat4 inverse = glm::inverse(camera.viewProjection());
    core::Image image(size.x, size.y);
    core::parallelFor(0, size.y, [&](int row) {
        for (int column = 0; column < size.x; ++column) {
            // Row 0 is the top of the picture.
            const glm::dvec2 ndc((column + 0.5) / size.x * 2.0 - 1.0, 1.0 - (row + 0.5) / size.y * 2.0);
            glm::dvec4 near = inverse * glm::dvec4(ndc, -1.0, 1.0);
            glm::dvec4 far = inverse * glm::dvec4(ndc, 1.0, 1.0);
            const Ray ray{glm::dvec3(near) / near.w, glm::normalize(glm::dvec3(far) / far.w - glm::dvec3(near) / near.w)};
            double t0, t1;
            if (core::clipRay(ray.origin, ray.direction, clip, t0, t1))
                image.at(column, row) = glm::vec4(integrator.integrate(ray, t0, t1));
        }
    });
    return image;
}

double ReferenceError::psnr() const
{
    return core::psnr(rmse);
}

ReferenceError estimateReferenceError(const core::Scene& scene, const core::Camera& camera, const ReferenceSettings& settings,
                                      const core::Image& image)
{
    ReferenceSettings coarse = settings;
    coarse.step = 2.0 * settings.step;
    const core::Image other = renderReference(scene, camera, {image.width(), image.height()}, coarse);
    const double rmse = core::rmse(other, image);
    double largest = 0.0;
    for (std::size_t i = 0; i < image.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c)
            largest = std::max(largest, static_cast<double>(std::abs(other.pixels()[i][c] - image.pixels()[i][c])));
    return {settings.step, coarse.step, rmse, largest};
}

ReferenceImage renderReferenceWithError(const core::Scene& scene, const core::Camera& camera, glm::ivec2 size,
                                        const ReferenceSettings& settings)
{
    ReferenceImage result{renderReference(scene, camera, size, settings), {}};
    result.error = estimateReferenceError(scene, camera, settings, result.image);
    return result;
}

}  // namespace cornrow::reference
