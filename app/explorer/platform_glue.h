// platform_glue.h — the explorer's platform layer between GLFW and Dear ImGui, in the manner of an
// ImGui backend: it owns the ImGui context and its GLFW and OpenGL3 backends, installs every GLFW
// callback itself (the window user pointer leads each callback to its PlatformGlue: no globals),
// forwards input to ImGui, builds the fonts and the style for the window's content scale, and hands
// what is left of the input to a PlatformListener (the explorer).
//
// Dear ImGui 1.86 samples key state once per frame (there is no input queue before 1.87): a press and
// its release arriving in one batch of events, as from a fast typist or xdotool, would never be seen,
// so Enter would not commit a text field. There such a release is held back and handed on after the
// next frame (endFrame); 1.87 and later queue the events themselves (imgui_compat.h). Mouse presses
// and scrolls are held too: whether ImGui wants them is only known after the next ImGui::NewFrame()
// (takePress, takeScroll). A shortcut key pressed while
// io.WantTextInput is set is held as well: that flag describes the frame before, so a key typed just
// after Enter closed a text field would otherwise be lost. It goes to the listener at the start of the
// third frame after it, if the flag is clear by then, that is, if no text field was active in the frame
// that handled the key (InputText asks for text input again whenever it is active, so a key a field
// took never doubles as a shortcut).
#pragma once

#include "display_settings.h"

#include <imgui.h>

#include <array>
#include <filesystem>
#include <optional>
#include <vector>

struct GLFWwindow;

namespace shadelab::app {

// What the glue hands on after ImGui has seen it. Every callback runs inside glfwPollEvents or
// glfwWaitEvents, on the thread that runs the main loop.
class PlatformListener {
public:
    virtual void requestFrames(int count) = 0;
    // A key press or repeat that ImGui did not take as text input (GLFW key, action and modifier bits).
    virtual void keyPressed(int key, int action, int mods) = 0;
    virtual void cursorMoved(double x, double y) = 0;  // window coordinates
    virtual void dragEnded() = 0;                      // the button of the gesture in progress was released
    virtual void closeRequested() = 0;                 // the window's close button (glfwWindowShouldClose is set)
    virtual void filesDropped(const std::vector<std::filesystem::path>& paths) = 0;

protected:
    ~PlatformListener() = default;
};

// A mouse press waiting for the next frame to decide whether it starts a viewport gesture.
struct PendingPress {
    int button = 0;
    int mods = 0;             // GLFW modifier bits at the press (Ctrl+click probes)
    double x = 0.0, y = 0.0;  // window coordinates at the press
    bool released = false;    // released again before the next frame looked at it
};

class PlatformGlue {
public:
    static constexpr int kFramesAfterInput = 3;  // ImGui settles hover/active states within a couple of frames

    // Creates the ImGui context (it writes no imgui.ini itself) and its backends for `window`, whose GL
    // context must be current, and installs the callbacks. `listener` must outlive the glue.
    PlatformGlue(GLFWwindow* window, PlatformListener& listener);
    ~PlatformGlue();
    PlatformGlue(const PlatformGlue&) = delete;
    PlatformGlue& operator=(const PlatformGlue&) = delete;

    // Starts an ImGui frame (after rebuilding the fonts if the content scale changed).
    void beginFrame();
    // Draws ImGui's draw data into the current framebuffer (after ImGui::Render()).
    void renderDrawData();
    // After the buffers were swapped: hands on the key releases held back during this frame.
    void endFrame();

    // The press and the scroll (lines, +up) since the last frame, taken once.
    std::optional<PendingPress> takePress();
    double takeScroll();
    // The press became a gesture: its release ends it (PlatformListener::dragEnded).
    void startDrag(int button) { drag_button_ = button; }

    float uiScale() const { return ui_scale_; }  // content scale times the user's scale, in window units
    // The user's scale of fonts and widgets (Ctrl+= / Ctrl+-), kept within [0.5, 3]; applied at the
    // start of the next frame.
    float userScale() const { return user_scale_; }
    void setUserScale(float scale);
    // The high-contrast light theme instead of the dark one (applied at the start of the next frame).
    void setLightTheme(bool light);
    // Fingers rather than a mouse point at the widgets: every widget's hit area grows by ImGui's
    // TouchExtraPadding, 4 window units (times the UI scale) on each side, without moving anything.
    void setTouchInput(bool touch);
    // Fullscreen on the monitor the window overlaps most, or back to the size and position it had.
    void toggleFullscreen();
    bool fullscreen() const;
    // Where the window is while not fullscreen: its place now, or the one F11 returns to.
    WindowPlacement windowedPlacement() const;
    float fbScale() const { return fb_scale_; }  // framebuffer pixels per window unit (2 on a macOS Retina screen)

private:
    static PlatformGlue& from(GLFWwindow* window);
    static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
    static void onCursorPos(GLFWwindow* window, double x, double y);
    static void onScroll(GLFWwindow* window, double dx, double dy);
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onChar(GLFWwindow* window, unsigned int codepoint);
    static void onWindowClose(GLFWwindow* window);
    static void onFramebufferSize(GLFWwindow* window, int width, int height);
    static void onWindowRefresh(GLFWwindow* window);
    static void onContentScale(GLFWwindow* window, float xscale, float yscale);
    static void onFocus(GLFWwindow* window, int focused);
    static void onCursorEnter(GLFWwindow* window, int entered);
    static void onDrop(GLFWwindow* window, int count, const char** paths);
    void buildFonts();

    GLFWwindow* window_;
    PlatformListener& listener_;
    int drag_button_ = -1;  // the GLFW button of the gesture in progress, -1 when none
    std::optional<PendingPress> pending_press_;
    double pending_scroll_ = 0.0;
    struct DeferredKey {
        int key = 0, scancode = 0, mods = 0;
    };
    std::vector<int> keys_down_since_frame_;          // pressed since the last frame began
    std::vector<DeferredKey> deferred_key_releases_;  // released before ImGui saw them pressed
    struct HeldPress {
        int key = 0, action = 0, mods = 0;
        int frames_left = 3;  // beginFrame() calls until the check
    };
    std::vector<HeldPress> presses_during_text_;  // pressed while io.WantTextInput was set
    float ui_scale_ = 1.0f;
    float fb_scale_ = 1.0f;
    float user_scale_ = 1.0f;
    bool light_theme_ = false;
    bool touch_input_ = false;
    WindowPlacement windowed_;  // where the window was before fullscreen
    bool fonts_built_ = false;
    bool fonts_dirty_ = false;  // the content scale changed: rebuild the font atlas
};

}  // namespace shadelab::app
