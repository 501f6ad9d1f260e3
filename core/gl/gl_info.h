#pragma once
// What the current context is, and the limits renderers check their inputs against.

#include <cstddef>
#include <optional>
#include <string>

namespace cornrow::core::gl {

struct GlInfo {
    std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;   // GL_VERSION
    std::string vendor;    // GL_VENDOR
    int max3DTextureSize = 0;
    int maxTextureSize = 0;
    // GL_TIME_ELAPSED is reported only where the driver's values can be believed: llvmpipe's are
    // not (the README's Measurements say how far off).
    bool timerQueriesTrusted = false;
    bool khrDebug = false;
};

// The texture memory the driver reports (GL_NVX_gpu_memory_info's dedicated memory, or
// GL_ATI_meminfo's free texture memory), in bytes; none where it reports nothing (Mesa's llvmpipe).
std::optional<std::size_t> reportedTextureMemory();

// Loads GL entry points through GLEW for the context current on this thread and fills GlInfo.
// `backend` names the caller in error messages. Debug builds (and CORNROW_GL_DEBUG=1 in the
// environment) route KHR_debug messages to stderr.
GlInfo loadGlFunctions(const char* backend);

}  // namespace cornrow::core::gl
