#include "glfw_window.h"

#include "glfw_compat.h"

#include "shadelab/gl_loader.h"
#include "shadelab/gl_profile.h"

// GLFW brings in <GL/gl.h> (GL 1.x declarations): enough for the few calls the platform layer makes.
#include <GLFW/glfw3.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace shadelab::app {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description != nullptr ? std::string(description) : std::string("unknown GLFW error");
}

GlfwLibrary::~GlfwLibrary() {
    if (initialised_) glfwTerminate();
}

GlfwLibrary GlfwLibrary::tryInit(std::string& error) {
    glfw_compat::hintPlatformFromEnvironment();
    if (glfwInit() == GLFW_TRUE) return GlfwLibrary(true);
    error = lastGlfwError();
    return GlfwLibrary(false);
}

GlfwWindow::GlfwWindow(int width, int height, const std::string& title) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, gl_profile::kContextMajor);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, gl_profile::kContextMinor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // required for a core context on macOS
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    // HiDPI: on Windows/X11 scale the window by the monitor's content scale; on macOS ask for a
    // full-resolution framebuffer. The explorer then sizes fonts from the content scale.
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    glfwWindowHint(GLFW_COCOA_RETINA_FRAMEBUFFER, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        throw std::runtime_error("cannot open a window with an OpenGL 4.1 core context: " + lastGlfwError());
    }
    makeCurrent();
}

GlfwWindow::~GlfwWindow() {
    if (window_ != nullptr) glfwDestroyWindow(window_);
}

void GlfwWindow::place(const WindowPlacement& placement) {
    std::vector<WorkArea> areas;
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    for (int i = 0; i < count; ++i) {
        WorkArea area;
        glfwGetMonitorWorkarea(monitors[i], &area.x, &area.y, &area.width, &area.height);
        if (area.width > 0 && area.height > 0) areas.push_back(area);
    }
    const WindowPlacement placed = placeOnWorkArea(placement, areas);
    glfwSetWindowSize(window_, placed.width, placed.height);
    glfwSetWindowPos(window_, placed.x, placed.y);
}

void GlfwWindow::makeCurrent() {
    glfwMakeContextCurrent(window_);
    if (glfwGetCurrentContext() != window_) throw std::runtime_error("cannot make the window's GL context current: " + lastGlfwError());
    // The core's GL calls go through its table, filled from this context's provider (GLX via glvnd).
    loadGlFunctions(glfwGetProcAddress);
}

std::string GlfwWindow::description() const {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string("GLFW ") + glfwGetVersionString() + " window, GL " + (version ? version : "?") + ", " +
           (renderer ? renderer : "?");
}

Image readBackBuffer(int width, int height) { return readBackBufferRegion(0, 0, width, height); }

Image readBackBufferRegion(int x0, int y_bottom, int width, int height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("readBackBuffer: empty framebuffer");
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x0, y_bottom, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Image image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * height);
    // GL rows start at the bottom; Image rows start at the top.
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = rgba.data() + static_cast<std::size_t>(height - 1 - y) * width * 4;
        for (int x = 0; x < width; ++x) {
            const std::uint8_t* p = row + static_cast<std::size_t>(x) * 4;
            image.at(x, y) = {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, 1.0f};
        }
    }
    return image;
}

}  // namespace shadelab::app
