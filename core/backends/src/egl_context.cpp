// egl_context.cpp — an EGL display with no window system, a 4.1 core context and a pbuffer.
#include "shadelab/egl_context.h"

#include "shadelab/gl_loader.h"

// EGL's headers only: GL itself goes through the core's table (gl_loader.h), filled here through
// eglGetProcAddress, so no GL library has to be linked for it.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace shadelab {
namespace {

std::string errorName(EGLint code) {
    const char* name = "unknown EGL error";
    switch (code) {
#define SHADELAB_EGL_ERROR(e) \
    case e:                   \
        name = #e;            \
        break;
        SHADELAB_EGL_ERROR(EGL_SUCCESS)
        SHADELAB_EGL_ERROR(EGL_NOT_INITIALIZED)
        SHADELAB_EGL_ERROR(EGL_BAD_ACCESS)
        SHADELAB_EGL_ERROR(EGL_BAD_ALLOC)
        SHADELAB_EGL_ERROR(EGL_BAD_ATTRIBUTE)
        SHADELAB_EGL_ERROR(EGL_BAD_CONFIG)
        SHADELAB_EGL_ERROR(EGL_BAD_CONTEXT)
        SHADELAB_EGL_ERROR(EGL_BAD_CURRENT_SURFACE)
        SHADELAB_EGL_ERROR(EGL_BAD_DISPLAY)
        SHADELAB_EGL_ERROR(EGL_BAD_MATCH)
        SHADELAB_EGL_ERROR(EGL_BAD_NATIVE_PIXMAP)
        SHADELAB_EGL_ERROR(EGL_BAD_NATIVE_WINDOW)
        SHADELAB_EGL_ERROR(EGL_BAD_PARAMETER)
        SHADELAB_EGL_ERROR(EGL_BAD_SURFACE)
        SHADELAB_EGL_ERROR(EGL_CONTEXT_LOST)
        SHADELAB_EGL_ERROR(EGL_BAD_DEVICE_EXT)
#undef SHADELAB_EGL_ERROR
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(code));
    return std::string(name) + " (" + hex + ")";
}

// Reads eglGetError() at once, before anything else can overwrite it.
[[noreturn]] void fail(const std::string& call) {
    const EGLint code = eglGetError();
    throw std::runtime_error("EGL: " + call + " failed: " + errorName(code));
}

bool hasExtension(const char* list, std::string_view name) {
    if (list == nullptr) return false;
    const std::string_view all(list);
    for (std::size_t start = 0; start < all.size();) {
        std::size_t end = all.find(' ', start);
        if (end == std::string_view::npos) end = all.size();
        if (all.substr(start, end - start) == name) return true;
        start = end + 1;
    }
    return false;
}

template <typename Function>
Function extensionFunction(const char* name) {
    auto* function = reinterpret_cast<Function>(eglGetProcAddress(name));
    if (function == nullptr) throw std::runtime_error(std::string("EGL: ") + name + " is not available");
    return function;
}

// EGL hands out one display per platform and native display (the surfaceless one, each device), and
// eglTerminate on it would end every context on it at once. Contexts count their display's users and
// the last one terminates it, so two EglContexts can live side by side.
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

void retainDisplay(EGLDisplay display) {
    const std::lock_guard lock(display_mutex);
    ++display_users[display];
}

void releaseDisplay(EGLDisplay display) {
    const std::lock_guard lock(display_mutex);
    const auto it = display_users.find(display);
    if (it == display_users.end() || --it->second > 0) return;
    display_users.erase(it);
    eglTerminate(display);
}

struct Device {
    EGLDeviceEXT handle = nullptr;
    bool software = false;
    std::string name;
};

// Every device eglQueryDevicesEXT lists, named by its DRM node where it has one.
std::vector<Device> listDevices() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(client, "EGL_EXT_device_enumeration") || !hasExtension(client, "EGL_EXT_platform_device"))
        return {};
    const auto query_devices = extensionFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    const auto query_string = extensionFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    EGLint count = 0;
    if (!query_devices(0, nullptr, &count)) fail("eglQueryDevicesEXT");
    std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
    if (count > 0 && !query_devices(count, handles.data(), &count)) fail("eglQueryDevicesEXT");
    std::vector<Device> devices;
    for (EGLint i = 0; i < count; ++i) {
        Device device;
        device.handle = handles[static_cast<std::size_t>(i)];
        const char* extensions = query_string(device.handle, EGL_EXTENSIONS);
        device.software = hasExtension(extensions, "EGL_MESA_device_software");
        const char* node = nullptr;
        if (hasExtension(extensions, "EGL_EXT_device_drm_render_node"))
            node = query_string(device.handle, EGL_DRM_RENDER_NODE_FILE_EXT);
        if (node == nullptr && hasExtension(extensions, "EGL_EXT_device_drm"))
            node = query_string(device.handle, EGL_DRM_DEVICE_FILE_EXT);
        device.name = node != nullptr ? node : device.software ? "software device" : "device " + std::to_string(i);
        devices.push_back(std::move(device));
    }
    return devices;
}

// The first hardware device, else (unless hardware is required) the first software one.
std::optional<Device> pickDevice(bool hardware_only) {
    const std::vector<Device> devices = listDevices();
    for (const Device& device : devices)
        if (!device.software) return device;
    if (!hardware_only && !devices.empty()) return devices.front();
    return std::nullopt;
}

}  // namespace

std::string_view toString(EglPlatform platform) {
    switch (platform) {
        case EglPlatform::Auto: return "auto";
        case EglPlatform::Surfaceless: return "surfaceless";
        case EglPlatform::Device: return "device";
    }
    return "?";
}

namespace {

// Opens and initialises the display; `where` names it for the description.
EGLDisplay openDisplay(EGLDeviceEXT device, const std::string& device_name, std::string& where) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const auto get_display = extensionFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    EGLDisplay display = EGL_NO_DISPLAY;
    if (device) {
        display = get_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, " + device_name + ")");
        where = "device platform (" + device_name + ")";
    } else {
        if (!hasExtension(client, "EGL_MESA_platform_surfaceless"))
            throw std::runtime_error("EGL: the client extensions lack EGL_MESA_platform_surfaceless");
        display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
        where = "surfaceless platform";
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) fail("eglInitialize (" + where + ")");
    where = "EGL " + std::to_string(major) + "." + std::to_string(minor) + " " + where;
    return display;
}

}  // namespace

std::unique_ptr<EglContext> EglContext::create(EglPlatform platform) {
    if (platform == EglPlatform::Surfaceless) return createOn(EglPlatform::Surfaceless, nullptr, {});
    if (platform == EglPlatform::Device) {
        const std::optional<Device> device = pickDevice(false);
        if (!device) throw std::runtime_error("EGL: eglQueryDevicesEXT lists no device for the device platform");
        return createOn(EglPlatform::Device, device->handle, device->name);
    }
    // Auto: a GPU through the device platform needs no display server; where there is none (or it
    // cannot give a 4.1 core context) the surfaceless platform gives llvmpipe.
    std::string device_error;
    if (const std::optional<Device> gpu = pickDevice(true)) {
        try {
            return createOn(EglPlatform::Device, gpu->handle, gpu->name);
        } catch (const std::exception& e) {
            device_error = e.what();
        }
    }
    try {
        return createOn(EglPlatform::Surfaceless, nullptr, {});
    } catch (const std::exception& e) {
        if (device_error.empty()) throw;
        throw std::runtime_error(device_error + "; then " + e.what());
    }
}

std::unique_ptr<EglContext> EglContext::createOn(EglPlatform platform, void* device, const std::string& device_name) {
    std::unique_ptr<EglContext> result(new EglContext());
    std::string where;
    EGLDisplay display = openDisplay(static_cast<EGLDeviceEXT>(device), device_name, where);
    retainDisplay(display);
    // From here on the destructor releases whatever exists.
    result->display_ = display;
    result->platform_ = platform;
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");

    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                        EGL_DEPTH_SIZE, 24, EGL_NONE};
    EGLConfig config = EGL_NO_CONFIG_KHR;
    EGLint configs = 0;
    if (!eglChooseConfig(display, config_attributes, &config, 1, &configs)) fail("eglChooseConfig");
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (configs == 0) {
        // No pbuffer: a context with no config made current with no surface (Mesa offers both).
        config = EGL_NO_CONFIG_KHR;
        if (!hasExtension(extensions, "EGL_KHR_no_config_context") ||
            !hasExtension(extensions, "EGL_KHR_surfaceless_context"))
            throw std::runtime_error("EGL: " + where + " offers no pbuffer config for OpenGL and lacks "
                                     "EGL_KHR_no_config_context or EGL_KHR_surfaceless_context");
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION_KHR, 4, EGL_CONTEXT_MINOR_VERSION_KHR, 1,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                                         EGL_NONE};
    result->context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
    if (result->context_ == EGL_NO_CONTEXT) fail("eglCreateContext (OpenGL 4.1 core, " + where + ")");
    if (configs > 0) {
        const EGLint size[] = {EGL_WIDTH, kDefaultBufferSize, EGL_HEIGHT, kDefaultBufferSize, EGL_NONE};
        result->surface_ = eglCreatePbufferSurface(display, config, size);
        if (result->surface_ == EGL_NO_SURFACE) fail("eglCreatePbufferSurface");
    }
    result->makeCurrent();
    result->description_ = where + ", " + currentGlRenderer() + " (" + currentGlVersion() + ")";
    return result;
}

EglContext::~EglContext() { release(); }

EglContext::EglContext(EglContext&& other) noexcept
    : display_(std::exchange(other.display_, nullptr)),
      context_(std::exchange(other.context_, nullptr)),
      surface_(std::exchange(other.surface_, nullptr)),
      platform_(other.platform_),
      description_(std::move(other.description_)) {}

EglContext& EglContext::operator=(EglContext&& other) noexcept {
    if (this != &other) {
        release();
        display_ = std::exchange(other.display_, nullptr);
        context_ = std::exchange(other.context_, nullptr);
        surface_ = std::exchange(other.surface_, nullptr);
        platform_ = other.platform_;
        description_ = std::move(other.description_);
    }
    return *this;
}

void EglContext::release() noexcept {
    if (display_ == nullptr) return;
    if (context_ != nullptr) {
        // A context still current would only be marked for deletion; release it from this thread.
        if (eglGetCurrentContext() == context_)
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }
    if (surface_ != nullptr) eglDestroySurface(display_, surface_);
    releaseDisplay(display_);
    display_ = context_ = surface_ = nullptr;
}

void EglContext::makeCurrent() {
    if (context_ == nullptr) throw std::runtime_error("EGL: makeCurrent on a moved-from EglContext");
    if (!eglMakeCurrent(display_, surface_, surface_, context_)) fail("eglMakeCurrent");
    loadGlFunctions(eglGetProcAddress);
}

std::string EglContext::description() const { return description_; }

}  // namespace shadelab
