// Built twice: against the OSMesa back end and against the EGL back end, as the two executables are.
#include "core/gl/headless_context.h"

#include "core/gl/framebuffer.h"
#include "core/gl/program.h"
#include "core/gl/volume_texture.h"
#include "core/error.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>

using namespace cornrow::core;

TEST_CASE("a headless 3.3 core context with functions loaded", "[gl]")
{
    const auto context = gl::HeadlessContext::create();
    INFO(context->backend() << ": " << context->info().renderer);
    CHECK_FALSE(context->info().renderer.empty());
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    CHECK(major * 10 + minor >= 33);
    CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
    CHECK(context->info().max3DTextureSize >= 256);
    // A function loaded through GLEW (not a GL 1.1 export) must really work.
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    CHECK(vao != 0);
    glDeleteVertexArrays(1, &vao);
    CHECK(glGetError() == GL_NO_ERROR);
    if (context->info().renderer.find("llvmpipe") != std::string::npos)
        CHECK_FALSE(context->info().timerQueriesTrusted);
}

TEST_CASE("an RGBA32F framebuffer is cleared and read back exactly", "[gl]")
{
    const auto context = gl::HeadlessContext::create();
    const gl::Framebuffer fb({5, 3}, gl::ColorFormat::RGBA32F);
    // Values an 8-bit or 16-bit-float target cannot hold.
    const glm::vec4 value(0.1234567f, 1e-5f, 0.999999f, 0.3333333f);
    fb.clear(value);
    const Image image = fb.read();
    REQUIRE(image.width() == 5);
    REQUIRE(image.height() == 3);
    for (const auto& p : image.pixels())
        CHECK(std::memcmp(&p, &value, sizeof value) == 0);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("a float framebuffer keeps values outside [0,1] and its rows top first", "[gl]")
{
    const auto context = gl::HeadlessContext::create();
    const gl::Framebuffer fb({4, 4}, gl::ColorFormat::RGBA32F);
    // Writes gl_FragCoord.y (bottom row 0.5) and a value far above 1.
    cornrow::shaders::ComposedShader vs{R"(#version 330 core
void main() { vec2 c = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
              gl_Position = vec4(c * 2.0 - 1.0, 0.0, 1.0); })", {{"test.vert", 1}}};
    cornrow::shaders::ComposedShader fs{R"(#version 330 core
out vec4 color; void main() { color = vec4(gl_FragCoord.y, 123.25, -2.0, 1.0); })", {{"test.frag", 1}}};
    const gl::Program program(vs, fs, "test");
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    fb.bind();
    program.use();
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const Image image = fb.read();
    CHECK(image.at(0, 0) == glm::vec4(3.5f, 123.25f, -2.0f, 1.0f));  // top row: largest y
    CHECK(image.at(2, 3) == glm::vec4(0.5f, 123.25f, -2.0f, 1.0f));
}

TEST_CASE("shader compile errors name the file and line", "[gl]")
{
    const auto context = gl::HeadlessContext::create();
    cornrow::shaders::ComposedShader vs{"#version 330 core\nvoid main() { gl_Position = vec4(0); }", {{"ok.vert", 1}}};
    cornrow::shaders::ComposedShader fs{"#version 330 core\nfloat f() { return 1.0; }\nvoid main() { oops; }",
                      {{"<defines>", 1}, {"broken.frag", 2}}};
    CHECK_THROWS_WITH(gl::Program(vs, fs, "test"), Catch::Contains("broken.frag:2"));
    // The program cache labels each program with its stage and feature set (program_cache.cpp).
    CHECK_THROWS_WITH(gl::Program(vs, fs, "raycaster_ray.frag [LIGHTING,MIP]"),
                      Catch::StartsWith("raycaster_ray.frag [LIGHTING,MIP]: fragment shader does not compile") &&
                          Catch::Contains("broken.frag:2"));
}

TEST_CASE("volume textures refuse dims beyond GL_MAX_3D_TEXTURE_SIZE", "[gl]")
{
    const auto context = gl::HeadlessContext::create();
    const int limit = context->info().max3DTextureSize;
    const Volume tooWide("wide.raw", {limit + 1, 1, 1}, glm::dvec3(1.0), VoxelType::UInt8);
    CHECK_THROWS_WITH(gl::VolumeTexture(tooWide), Catch::Contains("wide.raw") && Catch::Contains("GL_MAX_3D_TEXTURE_SIZE"));
    const Volume fine("ok", {3, 5, 7}, glm::dvec3(1.0), VoxelType::Int16);  // odd rows: unpack alignment
    const gl::VolumeTexture texture(fine);
    CHECK(texture.format() == TextureFormat::R16);
    CHECK(texture.byteSize() == 3 * 5 * 7 * 2);
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("framebuffer sizes beyond the driver's limits are input errors", "[gl]")
{
    const auto context = gl::HeadlessContext::create();
    const int limit = context->info().maxTextureSize;
    CHECK_THROWS_WITH(gl::Framebuffer({limit + 1, 4}, gl::ColorFormat::RGBA32F), Catch::Contains("outside what this OpenGL can render"));
    // At the limit a driver may run out of memory (llvmpipe does at 16384^2 RGBA32F, 4 GiB): then
    // it is an input error that says so, and the next framebuffer is unaffected.
    try {
        const gl::Framebuffer huge({limit, limit}, gl::ColorFormat::RGBA32F);
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains("the GL driver has no memory for its framebuffer"));
    }
    const gl::Framebuffer small({4, 4}, gl::ColorFormat::RGBA32F);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK_THAT(gl::framebufferStatusName(GL_FRAMEBUFFER_UNSUPPORTED), Catch::Contains("GL_FRAMEBUFFER_UNSUPPORTED"));
    CHECK(gl::framebufferStatusName(0x1234) == "status 0x1234");
}

TEST_CASE("CORNROW_GL_DEBUG=1 routes KHR_debug messages to the log", "[gl]")
{
    ::setenv("CORNROW_GL_DEBUG", "1", 1);
    const auto context = gl::HeadlessContext::create();
    ::unsetenv("CORNROW_GL_DEBUG");
    if (!context->info().khrDebug) {
        WARN("this driver has no KHR_debug");
        return;
    }
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT));
    GLvoid* callback = nullptr;
    glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &callback);
    CHECK(callback != nullptr);
}
