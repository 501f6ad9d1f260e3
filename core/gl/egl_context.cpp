// The EGL back end of HeadlessContext, linked into `cornrow-egl`. Tries the device platform first
// (EGL_EXT_platform_device: a real GPU such as NVIDIA's, hardware devices before software ones),
// then Mesa's surfaceless platform (llvmpipe where there is no GPU). The context is
// surfaceless (EGL_KHR_surfaceless_context); rendering goes to framebuffer objects.
// CORNROW_EGL_DEVICE=N picks device N of the enumeration instead.

#include "core/gl/headless_context.h"

#include "core/error.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

// As in osmesa_context.cpp: Debian's GLEW looks functions up with glXGetProcAddressARB, which
// must reach EGL here. GLX names are refused (eglGetProcAddress would return stubs for them).
extern "C" __attribute__((visibility("default"))) __eglMustCastToProperFunctionPointerType
glXGetProcAddressARB(const unsigned char* name)
{
    const auto* symbol = reinterpret_cast<const char*>(name);
    if (std::strncmp(symbol, "glX", 3) == 0)
        return nullptr;
    return eglGetProcAddress(symbol);
}

namespace cornrow::core::gl {

namespace {

bool hasExtension(const char* list, const char* name)
{
    if (!list)
        return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    return false;
}

template <typename F> F eglFunction(const char* name)
{
    return reinterpret_cast<F>(eglGetProcAddress(name));
}

// Candidate displays in order of preference.
std::vector<EGLDisplay> candidateDisplays()
{
    std::vector<EGLDisplay> displays;
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const auto getPlatformDisplay =
        eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!getPlatformDisplay)
        return displays;
    if (hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        const auto queryDevices = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
        const auto queryDeviceString =
            eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (queryDevices && queryDevices(16, devices, &count)) {
            std::vector<EGLDisplay> software;
            const char* chosen = std::getenv("CORNROW_EGL_DEVICE");
            for (EGLint i = 0; i < count; ++i) {
                if (chosen && std::atoi(chosen) != i)
                    continue;
                EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (display == EGL_NO_DISPLAY)
                    continue;
                const char* deviceExtensions =
                    queryDeviceString ? queryDeviceString(devices[i], EGL_EXTENSIONS) : nullptr;
                (hasExtension(deviceExtensions, "EGL_MESA_device_software") ? software : displays)
                    .push_back(display);
            }
            displays.insert(displays.end(), software.begin(), software.end());
        }
    }
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display != EGL_NO_DISPLAY)
            displays.push_back(display);
    }
    return displays;
}

class EglContext final : public HeadlessContext {
public:
    EglContext()
    {
        std::string tried;
        for (EGLDisplay display : candidateDisplays()) {
            EGLint major = 0, minor = 0;
            if (!eglInitialize(display, &major, &minor))
                continue;
            if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context") ||
                !eglBindAPI(EGL_OPENGL_API)) {
                eglTerminate(display);
                continue;
            }
            const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
            EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
            if (context == EGL_NO_CONTEXT ||
                !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
                if (context != EGL_NO_CONTEXT)
                    eglDestroyContext(display, context);
                eglTerminate(display);
                continue;
            }
            display_ = display;
            context_ = context;
            break;
        }
        if (context_ == EGL_NO_CONTEXT)
            throw InputError("egl: no EGL display gives an OpenGL 3.3 core surfaceless context "
                             "(tried the device and surfaceless platforms)");
        try {
            info_ = loadGlFunctions("egl");
        } catch (...) {
            release();
            throw;
        }
    }

    ~EglContext() override { release(); }

    std::string_view backend() const override { return "egl"; }

private:
    void release()
    {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create()
{
    return std::make_unique<EglContext>();
}

}  // namespace cornrow::core::gl
