// egl_context.h — a headless GL context from EGL, with no window system: OSMesa's successor (OSMesa
// was removed from Mesa in 25.1).
//
// Contract: create() opens an EGL display on one of two platforms, makes an OpenGL 4.1 core-profile
// context current on the calling thread and loads the core's GL function table through
// eglGetProcAddress (gl_loader.h).
//   - Surfaceless (EGL_MESA_platform_surfaceless): Mesa's llvmpipe, or the GPU Mesa would pick; needs
//     no display server and no device.
//   - Device (EGL_EXT_platform_device): one device from eglQueryDevicesEXT, preferring hardware over
//     Mesa's software device; a GPU without X or Wayland, NVIDIA's included.
//   - Auto: the device platform where a hardware device is listed, otherwise surfaceless.
// Like OsMesaContext, the context comes with a kDefaultBufferSize-square RGBA8 + depth default
// framebuffer (a pbuffer) so that drawing into "the bound framebuffer" works as it does with a window;
// where the display offers no pbuffer config the context is made current with no surface at all and
// framebuffer 0 is incomplete (the renderer draws into its own framebuffer objects either way).
// Move-only; the context, surface and (with the last context on it) the display are released with the
// object. Errors throw std::runtime_error naming the EGL call and its error code
// ("EGL: eglInitialize (surfaceless platform) failed: EGL_NOT_INITIALIZED (0x3001)").
#pragma once

#include "shadelab/gl_context.h"

#include <memory>
#include <string>
#include <string_view>

namespace shadelab {

enum class EglPlatform { Auto, Surfaceless, Device };

std::string_view toString(EglPlatform platform);

class EglContext final : public GlContext {
public:
    static std::unique_ptr<EglContext> create(EglPlatform platform = EglPlatform::Auto);
    ~EglContext() override;
    EglContext(EglContext&& other) noexcept;
    EglContext& operator=(EglContext&& other) noexcept;

    void makeCurrent() override;
    // "EGL <egl version> <platform> platform (<device>), <GL_RENDERER> (<GL_VERSION>)"
    std::string description() const override;
    // The platform the display was opened on: Surfaceless or Device, never Auto.
    EglPlatform platform() const { return platform_; }

private:
    EglContext() = default;
    // `device` is an EGLDeviceEXT for the device platform, null for the surfaceless one.
    static std::unique_ptr<EglContext> createOn(EglPlatform platform, void* device, const std::string& device_name);
    void release() noexcept;

    // EGLDisplay, EGLContext and EGLSurface, kept opaque so this header needs no EGL include.
    void* display_ = nullptr;
    void* context_ = nullptr;
    void* surface_ = nullptr;
    EglPlatform platform_ = EglPlatform::Surfaceless;
    std::string description_;
};

}  // namespace shadelab
