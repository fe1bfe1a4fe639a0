// headless_context.cpp — backend names, and createHeadlessContext() over the backends this build holds.
#include "shadelab/headless_context.h"

#if SHADELAB_HAVE_EGL
#include "shadelab/egl_context.h"
#endif
#if SHADELAB_HAVE_OSMESA
#include "shadelab/osmesa_context.h"
#endif

#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

#if SHADELAB_HAVE_EGL
constexpr bool kHaveEgl = true;
#else
constexpr bool kHaveEgl = false;
#endif
#if SHADELAB_HAVE_OSMESA
constexpr bool kHaveOsMesa = true;
#else
constexpr bool kHaveOsMesa = false;
#endif

std::unique_ptr<GlContext> create(GlBackend backend) {
    if (!isBuiltIn(backend)) {
        const std::string option = backend == GlBackend::Egl ? "SHADELAB_WITH_EGL" : "SHADELAB_WITH_OSMESA";
        throw std::runtime_error(std::string(toString(backend)) + ": this build has no " + std::string(toString(backend)) +
                                 " backend (configured with " + option + "=OFF, or without its library)");
    }
#if SHADELAB_HAVE_EGL
    if (backend == GlBackend::Egl) return EglContext::create();
#endif
#if SHADELAB_HAVE_OSMESA
    if (backend == GlBackend::OsMesa) return OsMesaContext::create();
#endif
    throw std::logic_error("createHeadlessContext: no such backend");
}

}  // namespace

bool isBuiltIn(GlBackend backend) {
    switch (backend) {
        case GlBackend::Auto: return true;
        case GlBackend::Egl: return kHaveEgl;
        case GlBackend::OsMesa: return kHaveOsMesa;
    }
    return false;
}

std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend) {
    if (backend != GlBackend::Auto) return create(backend);
    // EGL first: it is what current Mesa ships, and it reaches a GPU; OSMesa where EGL cannot start
    // (no libEGL_mesa, say).
    std::string failures;
    for (const GlBackend candidate : {GlBackend::Egl, GlBackend::OsMesa}) {
        if (!isBuiltIn(candidate)) continue;
        try {
            return create(candidate);
        } catch (const std::exception& e) {
            failures += (failures.empty() ? "" : "; ") + std::string(e.what());
        }
    }
    throw std::runtime_error("no headless GL backend could start: " + failures);
}

std::optional<GlBackend> backendOf(const GlContext& context) {
#if SHADELAB_HAVE_EGL
    if (dynamic_cast<const EglContext*>(&context) != nullptr) return GlBackend::Egl;
#endif
#if SHADELAB_HAVE_OSMESA
    if (dynamic_cast<const OsMesaContext*>(&context) != nullptr) return GlBackend::OsMesa;
#endif
    (void)context;
    return std::nullopt;
}

}  // namespace shadelab
