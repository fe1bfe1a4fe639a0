// gl_context.h — where a GL context comes from, behind one small interface.
//
// The core never creates a context itself and never sees a window: tests and the headless renderer
// make one with OsMesaContext (osmesa_context.h); the explorer makes one with GLFW. A future EGL
// surfaceless backend (OSMesa was removed in Mesa 25.1) fits beside OsMesaContext as another subclass.
#pragma once

#include <string>

namespace shadelab {

class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // Makes this context current on the calling thread. Throws std::runtime_error on failure.
    virtual void makeCurrent() = 0;
    // e.g. "OSMesa 4.5 core, llvmpipe (LLVM 15.0.6, 256 bits)".
    virtual std::string description() const = 0;
};

}  // namespace shadelab
