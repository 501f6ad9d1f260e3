#include "core/gl/gl_info.h"

#include "core/error.h"

#include <GL/glew.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace cornrow::core::gl {

namespace {

void GLAPIENTRY logDebugMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                                const GLchar* message, const void*)
{
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION)
        return;
    std::fprintf(stderr, "cornrow: GL %s: %s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "debug", message);
}

bool debugRequested()
{
#ifdef CORNROW_GL_DEBUG
    return true;
#else
    const char* env = std::getenv("CORNROW_GL_DEBUG");
    return env && std::strcmp(env, "0") != 0;
#endif
}

std::string glString(GLenum name)
{
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? s : "";
}

}  // namespace

GlInfo loadGlFunctions(const char* backend)
{
    // Core profiles have no GL_EXTENSIONS string: GLEW must look every function up.
    glewExperimental = GL_TRUE;
    const GLenum status = glewInit();
    // Debian's GLEW is built for GLX; with no GLX display its glewInit reports a GLX error after
    // loading every GL function. That error is expected here; GL 3.3 is what matters.
    if (!GLEW_VERSION_3_3)
        throw InputError(std::string(backend) + ": OpenGL 3.3 functions not available (glewInit: " +
                         reinterpret_cast<const char*>(glewGetErrorString(status)) + ")");
    while (glGetError() != GL_NO_ERROR) {
    }
    GlInfo info;
    info.renderer = glString(GL_RENDERER);
    info.version = glString(GL_VERSION);
    info.vendor = glString(GL_VENDOR);
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &info.max3DTextureSize);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
    const bool software = info.renderer.find("llvmpipe") != std::string::npos ||
                          info.renderer.find("softpipe") != std::string::npos ||
                          info.renderer.find("SWR") != std::string::npos;
    info.timerQueriesTrusted = !software;
    info.khrDebug = GLEW_KHR_debug;
    if (debugRequested() && info.khrDebug) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(logDebugMessage, nullptr);
    }
    return info;
}

std::optional<std::size_t> reportedTextureMemory()
{
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    const auto has = [count](const char* name) {
        for (GLint i = 0; i < count; ++i)
            if (const auto* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)); e && std::string(reinterpret_cast<const char*>(e)) == name)
                return true;
        return false;
    };
    GLint kib[4] = {0, 0, 0, 0};
    if (has("GL_NVX_gpu_memory_info"))
        glGetIntegerv(0x9047, kib);  // GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX
    else if (has("GL_ATI_meminfo"))
        glGetIntegerv(0x87FC, kib);  // TEXTURE_FREE_MEMORY_ATI: the total free first
    while (glGetError() != GL_NO_ERROR) {
    }
    if (kib[0] <= 0)
        return std::nullopt;
    return static_cast<std::size_t>(kib[0]) * 1024;
}

}  // namespace cornrow::core::gl
