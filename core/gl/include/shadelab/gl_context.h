// gl_context.h — where a GL context comes from, behind one small interface.
//
// The core never creates a context itself and never sees a window. Headless contexts come from
// createHeadlessContext() (headless_context.h): EglContext (egl_context.h) or OsMesaContext
// (osmesa_context.h). The explorer makes one with GLFW. Whoever implements this interface also fills
// the core's GL function table (gl_loader.h) when its context becomes current.
#pragma once

#include <string>

namespace shadelab {

class GlContext {
public:
    // The side of the square RGBA8 + depth default framebuffer a headless context makes current: it
    // stands in for a window's, for code that draws "into the bound framebuffer". Everything else
    // renders into the renderer's own framebuffer objects.
    static constexpr int kDefaultBufferSize = 16;

    virtual ~GlContext() = default;
    GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // Makes this context current on the calling thread and points the core's GL function table at
    // its provider. Throws std::runtime_error on failure.
    virtual void makeCurrent() = 0;
    // e.g. "OSMesa 4.5 core, llvmpipe (LLVM 15.0.6, 256 bits)".
    virtual std::string description() const = 0;
};

}  // namespace shadelab
