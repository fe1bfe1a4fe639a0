// osmesa_context.h — a headless GL context from OSMesa (Mesa's llvmpipe), for tests and shadelab-render.
//
// Contract: create() makes an OpenGL 4.5 core-profile context (falling back to 4.1; anything older is
// refused, the shaders need GLSL 4.10), makes it current on the calling thread and loads the core's GL
// function table through OSMesaGetProcAddress (gl_loader.h). It owns a small RGBA8 default buffer
// (kDefaultBufferSize square) because OSMesa needs one to make a context current; the renderer draws
// into its own framebuffer objects. The context is destroyed with the object. Built only where
// libOSMesa is (SHADELAB_HAVE_OSMESA); code that may run on either backend uses
// createHeadlessContext() (headless_context.h) instead.
#pragma once

#include "shadelab/gl_context.h"

#include <memory>
#include <string>
#include <vector>

namespace shadelab {

class OsMesaContext final : public GlContext {
public:
    // Throws std::runtime_error naming the versions tried when no usable context can be made.
    static std::unique_ptr<OsMesaContext> create();
    ~OsMesaContext() override;

    void makeCurrent() override;
    // "OSMesa <major>.<minor> core, <GL_RENDERER> (<GL_VERSION>)"
    std::string description() const override;
    int majorVersion() const { return major_; }
    int minorVersion() const { return minor_; }

private:
    OsMesaContext() = default;

    void* context_ = nullptr;  // OSMesaContext, kept opaque so this header needs no OSMesa include
    std::vector<unsigned char> buffer_;
    int major_ = 0;
    int minor_ = 0;
    std::string description_;
};

}  // namespace shadelab
