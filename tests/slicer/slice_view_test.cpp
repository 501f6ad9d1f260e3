#include "slicer/slice_view.h"

#include "core/gl/headless_context.h"
#include "datasets/volume_spec.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace cornrow;

namespace {

struct Rendered {
    core::Image image;
    GLint programAfter = -1, framebufferAfter = -1;
};

using core::SlicePlane;

slicer::SliceViewSettings settingsFor(const core::Volume& volume, SlicePlane plane, double position, core::IntensityWindow window,
                                      core::Convention convention = core::Convention::Neurological)
{
    return {core::sliceFrame(volume.boxAxes().axes, volume.extent(), plane, position, convention), window};
}

Rendered render(const core::Volume& volume, const slicer::SliceViewSettings& settings, glm::ivec2 size)
{
    core::gl::SceneTextures textures(volume);
    const core::gl::Framebuffer target(size, core::gl::ColorFormat::RGBA32F);
    core::gl::ProgramCache programs;
    slicer::SliceView view(programs);
    view.draw(textures, settings, target);
    Rendered r;
    glGetIntegerv(GL_CURRENT_PROGRAM, &r.programAfter);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &r.framebufferAfter);
    r.image = target.read();
    return r;
}

}  // namespace

TEST_CASE("slice of a float ramp: every pixel is its texel's value, no GL state leaks", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ramp = datasets::loadVolume("synthetic:ramp:n=16");  // voxel i holds (i + 0.5) / 16
    const auto r = render(ramp, settingsFor(ramp, SlicePlane::Axial, 0.5, {0.5, 1.0}), {16, 16});
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const float expected = (x + 0.5f) / 16.0f;
            CHECK(r.image.at(x, y).r == Approx(expected).margin(1e-6));
            CHECK(r.image.at(x, y).a == 1.0f);
        }
    CHECK(r.programAfter == 0);
    CHECK(r.framebufferAfter == 0);
}

TEST_CASE("the window is applied in data units for integer volumes", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    // uint8 ramp: stored round(255 (i + 0.5) / 8) = 16, 48, 80, 112, 143, 175, 207, 239.
    const auto ramp = datasets::loadVolume("synthetic:ramp:dims=8x1x1,type=uint8");
    const auto r = render(ramp, settingsFor(ramp, SlicePlane::Axial, 0.5, {112.0, 64.0}), {8, 1});  // window 80..144
    const float expected[] = {0, 0, 0, 0.5f, 63.0f / 64.0f, 1, 1, 1};
    for (int x = 0; x < 8; ++x)
        CHECK(r.image.at(x, 0).r == Approx(expected[x]).margin(1e-5));
}

TEST_CASE("window width 0 is a step, never NaN", "[gl][stability]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto ramp = datasets::loadVolume("synthetic:ramp:n=8");
    const auto r = render(ramp, settingsFor(ramp, SlicePlane::Axial, 0.5, {0.5, 0.0}), {8, 8});
    for (int x = 0; x < 8; ++x) {
        const float v = r.image.at(x, 4).r;
        CHECK_FALSE(std::isnan(v));
        CHECK(v == (x >= 4 ? 1.0f : 0.0f));
    }
}

TEST_CASE("slices lie in world space: axial, coronal and sagittal, in either convention", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    // Generated volumes are stored along the world axes (RAS): ramp x rises to the subject's right.
    const auto rampX = datasets::loadVolume("synthetic:ramp:n=8,axis=x");
    const auto rampY = datasets::loadVolume("synthetic:ramp:n=8,axis=y");
    const auto rampZ = datasets::loadVolume("synthetic:ramp:n=8,axis=z");
    const float high = 7.5f / 8, low = 0.5f / 8;
    // Axial: anterior up; radiological puts the subject's right on the image's left.
    const auto axial = render(rampY, settingsFor(rampY, SlicePlane::Axial, 0.5, {0.5, 1.0}), {8, 8});
    CHECK(axial.image.at(3, 0).r == Approx(high));
    CHECK(axial.image.at(3, 7).r == Approx(low));
    const auto radiological = render(rampX, settingsFor(rampX, SlicePlane::Axial, 0.5, {0.5, 1.0}, core::Convention::Radiological), {8, 8});
    CHECK(radiological.image.at(0, 3).r == Approx(high));
    const auto neurological = render(rampX, settingsFor(rampX, SlicePlane::Axial, 0.5, {0.5, 1.0}, core::Convention::Neurological), {8, 8});
    CHECK(neurological.image.at(7, 3).r == Approx(high));
    // Coronal: superior up.
    const auto coronal = render(rampZ, settingsFor(rampZ, SlicePlane::Coronal, 0.5, {0.5, 1.0}), {8, 8});
    CHECK(coronal.image.at(3, 0).r == Approx(high));
    // Sagittal: superior up, anterior on the left in both conventions.
    const auto sagittal = render(rampY, settingsFor(rampY, SlicePlane::Sagittal, 0.5, {0.5, 1.0}), {8, 8});
    CHECK(sagittal.image.at(0, 3).r == Approx(high));
    CHECK(sagittal.image.at(7, 3).r == Approx(low));
    // The position runs towards superior: 0.1 of an axial slice of the z ramp is near its bottom.
    const auto lowSlice = render(rampZ, settingsFor(rampZ, SlicePlane::Axial, 1.0 / 16, {0.5, 1.0}), {8, 8});
    CHECK(lowSlice.image.at(3, 3).r == Approx(low));
}

TEST_CASE("the slice keeps its physical aspect, letterboxed in black", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    // 32 x 8 mm: fills the width of a square image and the middle quarter of its height.
    const auto flat = datasets::loadVolume("synthetic:constant:dims=16x8x2,spacing=2,1,1");
    const auto r = render(flat, settingsFor(flat, SlicePlane::Axial, 0.5, {0.5, 1.0}), {64, 64});
    CHECK(r.image.at(32, 32) == glm::vec4(1.0f));
    CHECK(r.image.at(32, 23) == glm::vec4(0.0f));
    CHECK(r.image.at(32, 25) == glm::vec4(1.0f));
    CHECK(r.image.at(32, 40) == glm::vec4(0.0f));
    CHECK(slicer::fitSliceIntoImage({2.0, 1.0}, {100, 100}) == glm::vec4(1.0f, 2.0f, 0.0f, -0.5f));
}

TEST_CASE("one program draws every plane", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto volume = datasets::loadVolume("synthetic:sphere:n=8");
    core::gl::SceneTextures textures(volume);
    const core::gl::Framebuffer target({8, 8}, core::gl::ColorFormat::RGBA32F);
    core::gl::ProgramCache programs;
    slicer::SliceView view(programs);
    view.draw(textures, settingsFor(volume, SlicePlane::Axial, 0.5, {0.5, 1.0}), target);
    view.draw(textures, settingsFor(volume, SlicePlane::Axial, 0.3, {0.2, 1.0}), target);
    view.draw(textures, settingsFor(volume, SlicePlane::Sagittal, 0.5, {0.5, 1.0}), target);
    CHECK(programs.size() == 1);  // every plane is a uniform
}

TEST_CASE("between two voxel layers the slice interpolates as trilinear filtering would, clamped at the ends", "[gl]")
{
    const auto context = core::gl::HeadlessContext::create();
    const auto rampZ = datasets::loadVolume("synthetic:ramp:n=8,axis=z");  // voxel k holds (k + 0.5) / 8
    // Linear in z between the first and last voxel centres; the edge voxel's value beyond them.
    for (const auto& [position, expected] : {std::pair{0.3, 0.3}, {0.77, 0.77}, {0.5, 0.5}, {0.02, 0.0625}, {0.99, 0.9375}}) {
        INFO("position " << position);
        const auto r = render(rampZ, settingsFor(rampZ, SlicePlane::Axial, position, {0.5, 1.0}), {8, 8});
        CHECK(r.image.at(3, 3).r == Approx(expected).margin(1e-6));
    }
}

TEST_CASE("a slice of a volume beyond GL_MAX_3D_TEXTURE_SIZE uploads only its two layers", "[gl][bricks]")
{
    const auto context = core::gl::HeadlessContext::create();
    GLint max3D = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
    const int wide = max3D + 256;
    const auto ramp = datasets::loadVolume("synthetic:ramp:dims=" + std::to_string(wide) + "x4x6,axis=x");
    core::gl::SceneTextures textures(ramp);
    const core::gl::Framebuffer target({wide, 4}, core::gl::ColorFormat::RGBA32F);
    core::gl::ProgramCache programs;
    slicer::SliceView view(programs);
    view.draw(textures, settingsFor(ramp, SlicePlane::Axial, 0.5, {0.5, 1.0}, core::Convention::Neurological), target);
    const core::Image image = target.read();
    for (int x : {0, 1, wide / 2, wide - 1})
        CHECK(image.at(x, 2).r == Approx((x + 0.5) / wide).margin(1e-6));
    CHECK(textures.bytesUploaded() == static_cast<std::size_t>(wide) * 4 * 2 * sizeof(float));  // R32F, two z layers
}
