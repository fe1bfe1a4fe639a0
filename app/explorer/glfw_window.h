// glfw_window.h — the explorer's platform layer: GLFW initialisation, one GL 4.1 core window, the
// core's GlContext interface on top of it, and reading the window's back buffer for a whole-window
// screenshot. Nothing here knows about scenes or lighting.
#pragma once

#include "display_settings.h"

#include "shadelab/gl_context.h"
#include "shadelab/image.h"

#include <string>

struct GLFWwindow;

namespace shadelab::app {

// glfwInit / glfwTerminate. Construct through tryInit so a machine without a display gets a message
// instead of an exception.
class GlfwLibrary {
public:
    ~GlfwLibrary();
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
    GlfwLibrary(GlfwLibrary&& other) noexcept : initialised_(other.initialised_) { other.initialised_ = false; }
    GlfwLibrary& operator=(GlfwLibrary&&) = delete;

    // Initialises GLFW. On failure returns an object for which ok() is false and sets `error` to
    // GLFW's own description (e.g. "X11: The DISPLAY environment variable is missing").
    static GlfwLibrary tryInit(std::string& error);
    bool ok() const { return initialised_; }

private:
    explicit GlfwLibrary(bool initialised) : initialised_(initialised) {}
    bool initialised_ = false;
};

// A resizable window with a GL 4.1 core, forward-compatible context, made current on creation.
class GlfwWindow final : public GlContext {
public:
    // Sizes are in screen coordinates (GLFW's window units). Throws std::runtime_error with GLFW's
    // description when the window or the context cannot be created.
    GlfwWindow(int width, int height, const std::string& title);
    ~GlfwWindow() override;
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return window_; }
    // Moves and sizes the window to a remembered `placement`, brought onto a monitor's work area
    // first (placeOnWorkArea) so that a place on a monitor that is gone never hides the window.
    void place(const WindowPlacement& placement);
    void makeCurrent() override;
    std::string description() const override;  // e.g. "GLFW 3.3.8 window, GL 4.5 (Core Profile) Mesa ..."

private:
    GLFWwindow* window_ = nullptr;
};

// Reads the current context's back buffer (framebuffer 0) as a top-row-first RGBA image of
// `width` x `height` framebuffer pixels, alpha forced to 1 (the window is opaque on screen).
// Call it after everything is drawn and before glfwSwapBuffers.
Image readBackBuffer(int width, int height);
// The same for the `width` x `height` pixels whose bottom-left corner is (x, y_bottom), GL's window
// coordinates (the viewport's part of the window).
Image readBackBufferRegion(int x, int y_bottom, int width, int height);

// The last GLFW error's description, or "unknown GLFW error".
std::string lastGlfwError();

}  // namespace shadelab::app
