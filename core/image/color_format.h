#pragma once
// The precision a renderer composites in: the render target's colour format. GL-free, so that the
// settings that choose it need no GL header; core/gl/framebuffer.h makes targets of it.

namespace cornrow::core {

enum class ColorFormat { RGBA8, RGBA16F, RGBA32F };

}  // namespace cornrow::core
