// glfw_compat.h — the one home of the differences between the GLFW versions shadelab builds against:
// 3.3 (Debian 12) and 3.4 (Debian 13). GLFW_VERSION_MINOR is read here and nowhere else.
//
// What differs: 3.4 is built with X11 and Wayland in one library and, left to choose, tries Wayland
// first. Where no Wayland compositor is announced, libwayland then prints an error of its own to
// stderr ("XDG_RUNTIME_DIR is invalid or not set") before GLFW falls back to X11. 3.3 on Debian is X11
// only.
#pragma once

#include <GLFW/glfw3.h>

#include <cstdlib>

#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#include <emscripten/version.h>
#endif

// GLFW 3.2 (Emscripten's own JavaScript GLFW in the web build) lacks four 3.3 functions the explorer
// calls. They are given here with 3.3's names and a browser's answers: the content scale is the
// page's devicePixelRatio (the page sizes the canvas in device pixels, and window units are canvas
// pixels, so a phone's or a tablet's UI is enlarged as a HiDPI monitor's is), the work area is the
// screen, and errors come as exceptions from the calls that fail. The web build includes this header
// in every explorer source.
#if GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR < 3
#define GLFW_SCALE_TO_MONITOR 0x0002200C          // window hints 3.2 does not know, and ignores
#define GLFW_COCOA_RETINA_FRAMEBUFFER 0x00023001
inline int glfwGetError(const char** description) {
    if (description != nullptr) *description = nullptr;
    return 0;
}
inline void glfwGetWindowContentScale(GLFWwindow*, float* x, float* y) {
    const float ratio = static_cast<float>(emscripten_get_device_pixel_ratio());
    if (x != nullptr) *x = ratio > 0.0f ? ratio : 1.0f;
    if (y != nullptr) *y = ratio > 0.0f ? ratio : 1.0f;
}
using GLFWwindowcontentscalefun = void (*)(GLFWwindow*, float, float);
inline GLFWwindowcontentscalefun glfwSetWindowContentScaleCallback(GLFWwindow*, GLFWwindowcontentscalefun) {
    return nullptr;
}
inline void glfwGetMonitorWorkarea(GLFWmonitor* monitor, int* x, int* y, int* width, int* height) {
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    if (x != nullptr) *x = 0;
    if (y != nullptr) *y = 0;
    if (width != nullptr) *width = mode != nullptr ? mode->width : 0;
    if (height != nullptr) *height = mode != nullptr ? mode->height : 0;
}
#endif

namespace shadelab::app::glfw_compat {

// Call before glfwInit(). On 3.4, picks X11 where DISPLAY is set and WAYLAND_DISPLAY is not, so GLFW
// does not try a Wayland compositor that is not there; otherwise leaves the choice to GLFW (with
// neither variable set, glfwInit then fails and says so). Does nothing on 3.3.
inline void hintPlatformFromEnvironment() {
#if GLFW_VERSION_MAJOR > 3 || (GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR >= 4)
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    const char* x11 = std::getenv("DISPLAY");
    const bool has_wayland = wayland != nullptr && *wayland != '\0';
    const bool has_x11 = x11 != nullptr && *x11 != '\0';
    glfwInitHint(GLFW_PLATFORM, has_x11 && !has_wayland ? GLFW_PLATFORM_X11 : GLFW_ANY_PLATFORM);
#endif
}

// A scroll callback's offset (either axis) in wheel steps, positive away from the user (zoom in, scroll
// up), as desktop GLFW gives it. Emscripten's GLFW before 3.1.8 passes the browser's WheelEvent.deltaY
// instead: CSS pixels (100 per notch in Chromium), positive towards the user. From 3.1.8 it passes
// steps, as the desktop does.
inline double wheelSteps(double offset) {
#if defined(__EMSCRIPTEN__) && (__EMSCRIPTEN_major__ * 10000 + __EMSCRIPTEN_minor__ * 100 + __EMSCRIPTEN_tiny__) < 30108
    return -offset / 100.0;
#else
    return offset;
#endif
}

}  // namespace shadelab::app::glfw_compat
