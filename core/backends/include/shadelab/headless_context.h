// headless_context.h — the one place that picks a headless GL backend.
//
// Contract: createHeadlessContext() returns a current GL 4.1+ core context with the core's GL table
// loaded (gl_loader.h) and a GlContext::kDefaultBufferSize-square default framebuffer, from
//   - GlBackend::Egl    EglContext (egl_context.h), EglPlatform::Auto: a GPU through the device
//                       platform where one is listed, else Mesa's surfaceless platform (llvmpipe);
//   - GlBackend::OsMesa OsMesaContext (osmesa_context.h), Mesa's llvmpipe;
//   - GlBackend::Auto   EGL, then OSMesa where EGL fails.
// A backend left out of this build (SHADELAB_WITH_EGL / SHADELAB_WITH_OSMESA, or its library not
// found at configure time) is reported as such. Failures throw std::runtime_error naming every
// backend tried and why it failed.
#pragma once

#include "shadelab/gl_context.h"

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

enum class GlBackend { Auto, Egl, OsMesa };

// The accepted names, for usage messages: "egl, osmesa or auto".
inline constexpr std::string_view kGlBackendChoices = "egl, osmesa or auto";

// "egl", "osmesa" or "auto" (exactly, lower case); nullopt for anything else.
std::optional<GlBackend> parseGlBackend(std::string_view text);
std::string_view toString(GlBackend backend);
// The message for a value that is not a backend name, `source` being where it came from:
// "--backend: expected egl, osmesa or auto, got \"x\"".
std::string badGlBackendMessage(std::string_view source, std::string_view value);

// The variable that picks the backend where no --backend is given (the tests, and every shadelab-render
// or shadelab-bench they start): its value, or "auto" when it is unset or empty. Not checked here:
// parse it like a --backend value.
inline constexpr const char* kGlBackendVariable = "SHADELAB_GL_BACKEND";
std::string glBackendFromEnvironment();

// Whether this build holds the backend (Auto: always).
bool isBuiltIn(GlBackend backend);

std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend = GlBackend::Auto);

// Which backend made `context` (Egl or OsMesa); nullopt for a context from elsewhere (a window).
std::optional<GlBackend> backendOf(const GlContext& context);

}  // namespace shadelab
