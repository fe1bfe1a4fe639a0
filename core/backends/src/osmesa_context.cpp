// osmesa_context.cpp — OSMesaCreateContextAttribs with a core profile, newest version first.
#include "shadelab/osmesa_context.h"

#include "shadelab/gl_loader.h"

// OSMesa's own header only: the GL calls below go through the core's table (gl_loader.h), so that
// they reach OSMesa even in a process where another GL library is loaded too.
#include <GL/osmesa.h>

#include <stdexcept>
#include <utility>

namespace shadelab {

std::unique_ptr<OsMesaContext> OsMesaContext::create() {
    // 4.5 is what Mesa's llvmpipe offers; 4.1 is all the shaders need. 3.3 is tried only to tell a
    // "too old" driver apart from "no OSMesa at all" in the message.
    constexpr std::pair<int, int> kVersions[] = {{4, 5}, {4, 1}, {3, 3}};
    std::unique_ptr<OsMesaContext> result(new OsMesaContext());
    OSMesaContext context = nullptr;
    std::string tried;
    for (const auto& [major, minor] : kVersions) {
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                                  OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, major,
                                  OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
        context = OSMesaCreateContextAttribs(attributes, nullptr);
        tried += (tried.empty() ? "" : ", ") + std::to_string(major) + "." + std::to_string(minor);
        if (context) {
            result->major_ = major;
            result->minor_ = minor;
            break;
        }
    }
    if (!context) throw std::runtime_error("OSMesa: could not create a core-profile context (tried " + tried + ")");
    result->context_ = context;
    if (result->major_ < 4) {
        // The destructor frees the context; the message says why it is refused.
        throw std::runtime_error("OSMesa: only a GL " + std::to_string(result->major_) + "." +
                                 std::to_string(result->minor_) +
                                 " core context is available; shadelab's shaders need GL 4.1 (GLSL 4.10)");
    }
    result->buffer_.assign(static_cast<std::size_t>(kDefaultBufferSize) * kDefaultBufferSize * 4, 0);
    result->makeCurrent();
    result->description_ = "OSMesa " + std::to_string(result->major_) + "." + std::to_string(result->minor_) +
                           " core, " + currentGlRenderer() + " (" + currentGlVersion() + ")";
    return result;
}

OsMesaContext::~OsMesaContext() {
    if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::makeCurrent() {
    if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                           kDefaultBufferSize, kDefaultBufferSize))
        throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
    loadGlFunctions(OSMesaGetProcAddress);
}

std::string OsMesaContext::description() const { return description_; }

}  // namespace shadelab
