#pragma once
// A headless OpenGL 3.3 core context with functions loaded, current on the calling thread. One
// interface, two back ends, chosen at link time because one process can hold only one GL provider
// (libOSMesa's exported gl* symbols shadow libGL's, see docs/design.md):
//   osmesa_context.cpp  -> `cornrow`      (always software: Mesa llvmpipe)
//   egl_context.cpp     -> `cornrow-egl`  (EGL device or surfaceless platform: a real GPU where
//                                          the machine has one, llvmpipe otherwise)
// Rendering goes to framebuffer objects; the context's own surface is never drawn to.

#include "core/gl/gl_info.h"

#include <memory>
#include <string_view>

namespace cornrow::core::gl {

class HeadlessContext {
public:
    // Implemented by whichever back end is linked. Throws InputError when no context can be made
    // (no driver, GL below 3.3), with a message naming the back end.
    static std::unique_ptr<HeadlessContext> create();

    virtual ~HeadlessContext() = default;
    virtual std::string_view backend() const = 0;
    const GlInfo& info() const { return info_; }

protected:
    GlInfo info_;
};

}  // namespace cornrow::core::gl
