// gl_backend_names.cpp — GlBackend's names, apart from createHeadlessContext() so that the explorer
// can check a --backend value without linking either backend's library (libOSMesa would clash with the
// explorer's libOpenGL).
#include "shadelab/headless_context.h"

#include <cstdlib>
#include <string>

namespace shadelab {

std::optional<GlBackend> parseGlBackend(std::string_view text) {
    for (const GlBackend backend : {GlBackend::Auto, GlBackend::Egl, GlBackend::OsMesa})
        if (text == toString(backend)) return backend;
    return std::nullopt;
}

std::string_view toString(GlBackend backend) {
    switch (backend) {
        case GlBackend::Auto: return "auto";
        case GlBackend::Egl: return "egl";
        case GlBackend::OsMesa: return "osmesa";
    }
    return "?";
}

std::string badGlBackendMessage(std::string_view source, std::string_view value) {
    return std::string(source) + ": expected " + std::string(kGlBackendChoices) + ", got \"" + std::string(value) + "\"";
}

std::string glBackendFromEnvironment() {
    const char* value = std::getenv(kGlBackendVariable);
    return value == nullptr || *value == '\0' ? std::string(toString(GlBackend::Auto)) : std::string(value);
}

}  // namespace shadelab
