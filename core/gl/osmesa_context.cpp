// The OSMesa back end of HeadlessContext: a core-profile 3.3 context (OSMesaCreateContextAttribs)
// made current on a 1x1 buffer that is never drawn to. Linked only into `cornrow` and its tests.
//
// This file must not include GL/glew.h: GLEW's header undefines GLAPI, which osmesa.h needs.

#include "core/gl/headless_context.h"

#include "core/error.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <string>

// Debian's GLEW loads every function with glXGetProcAddressARB, which under libglvnd hands out
// dispatch stubs that do nothing for an OSMesa context (the first call segfaults). Defining the
// symbol in the executable interposes it for libGLEW: lookups go to OSMesa instead. GLX's own
// entry points are refused so that GLEW's GLX initialisation fails cleanly rather than calling
// into a GLX that has no display.
extern "C" __attribute__((visibility("default"))) OSMESAproc glXGetProcAddressARB(const GLubyte* name)
{
    const auto* symbol = reinterpret_cast<const char*>(name);
    if (std::strncmp(symbol, "glX", 3) == 0)
        return nullptr;
    return OSMesaGetProcAddress(symbol);
}

namespace cornrow::core::gl {

namespace {

class OsMesaContext final : public HeadlessContext {
public:
    OsMesaContext()
    {
        // Mesa 22's OSMesa dereferences a null screen when GALLIUM_DRIVER names a driver it lacks
        // (zink, swr, d3d12, a typo): refuse before it can crash.
        if (const char* driver = std::getenv("GALLIUM_DRIVER");
            driver && *driver && std::strcmp(driver, "llvmpipe") != 0 && std::strcmp(driver, "softpipe") != 0)
            throw InputError(std::string("osmesa: GALLIUM_DRIVER=") + driver +
                             " is not a rasterizer OSMesa has (llvmpipe or softpipe; unset it for llvmpipe)");
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                                  OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3,
                                  0};
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (!context_)
            throw InputError("osmesa: cannot create an OpenGL 3.3 core context (the driver offers less, or "
                             "MESA_GL_VERSION_OVERRIDE asks for less)");
        if (!OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
            OSMesaDestroyContext(context_);
            throw InputError("osmesa: cannot make the context current");
        }
        try {
            info_ = loadGlFunctions("osmesa");
        } catch (...) {
            OSMesaDestroyContext(context_);
            throw;
        }
    }

    ~OsMesaContext() override { OSMesaDestroyContext(context_); }

    std::string_view backend() const override { return "osmesa"; }

private:
    OSMesaContext context_ = nullptr;
    unsigned char buffer_[4] = {};
};

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create()
{
    return std::make_unique<OsMesaContext>();
}

}  // namespace cornrow::core::gl
