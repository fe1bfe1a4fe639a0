// gl_test_context.h — the context every GL test renders with: SHADELAB_GL_BACKEND (egl, osmesa or
// auto; unset or empty means auto) picks the headless backend (headless_context.h), so one build's
// GL tiers can run on each backend (.ci/backends.sh).
#pragma once

#include "shadelab/gl_context.h"
#include "shadelab/headless_context.h"

#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace shadelab {

// The backend SHADELAB_GL_BACKEND names; throws std::runtime_error naming the variable for anything
// that is not a backend.
inline GlBackend testGlBackend() {
    const std::string value = glBackendFromEnvironment();
    const auto backend = parseGlBackend(value);
    if (!backend) throw std::runtime_error(badGlBackendMessage(kGlBackendVariable, value));
    return *backend;
}

inline std::unique_ptr<GlContext> createTestContext() { return createHeadlessContext(testGlBackend()); }

}  // namespace shadelab
