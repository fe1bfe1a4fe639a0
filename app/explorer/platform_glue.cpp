#include "platform_glue.h"

#include "glfw_compat.h"
#include "imgui_compat.h"
#include "ui_font.h"

#include "shadelab/font_lookup.h"
#include "shadelab/gl_profile.h"

#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <system_error>
#include <utility>

namespace shadelab::app {

namespace fs = std::filesystem;

PlatformGlue::PlatformGlue(GLFWwindow* window, PlatformListener& listener) : window_(window), listener_(listener) {
    glfwSetWindowUserPointer(window_, this);
    // Every callback is installed here and forwards input to the ImGui GLFW backend itself
    // (ImGui_ImplGlfw_InitForOpenGL with install_callbacks = false), so the explorer sees input
    // beside ImGui, and key releases that Dear ImGui 1.86 would otherwise lose can be held back
    // (see onKey).
    glfwSetMouseButtonCallback(window_, onMouseButton);
    glfwSetCursorPosCallback(window_, onCursorPos);
    glfwSetScrollCallback(window_, onScroll);
    glfwSetKeyCallback(window_, onKey);
    glfwSetCharCallback(window_, onChar);
    glfwSetWindowCloseCallback(window_, onWindowClose);
    glfwSetFramebufferSizeCallback(window_, onFramebufferSize);
    glfwSetWindowRefreshCallback(window_, onWindowRefresh);
    glfwSetWindowContentScaleCallback(window_, onContentScale);
    glfwSetWindowFocusCallback(window_, onFocus);
    glfwSetCursorEnterCallback(window_, onCursorEnter);
    glfwSetDropCallback(window_, onDrop);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // ImGui writes no file itself: the explorer's settings do
    ImGui_ImplGlfw_InitForOpenGL(window_, /*install_callbacks=*/false);
    ImGui_ImplOpenGL3_Init(shadelab::gl_profile::kImGuiGlslVersion);
    buildFonts();
}

PlatformGlue::~PlatformGlue() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwSetWindowUserPointer(window_, nullptr);
}

void PlatformGlue::buildFonts() {
    int window_w = 0, window_h = 0, fb_w = 0, fb_h = 0;
    glfwGetWindowSize(window_, &window_w, &window_h);
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    float xscale = 1.0f, yscale = 1.0f;
    glfwGetWindowContentScale(window_, &xscale, &yscale);
    fb_scale_ = window_w > 0 && fb_w > 0 ? static_cast<float>(fb_w) / static_cast<float>(window_w) : 1.0f;
    // Where window units are already physical pixels (X11, Windows) the content scale enlarges the
    // UI; where the framebuffer is denser than the window (macOS) the fonts are rasterised at the
    // framebuffer's resolution and drawn at 1/fb_scale, so text stays sharp at the same size.
    ui_scale_ = std::clamp(yscale / fb_scale_, 0.5f, 4.0f) * user_scale_;

    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const float pixels = kUiFontPixels * ui_scale_ * fb_scale_;
    ImFont* font = nullptr;
    // DejaVu Sans where fontconfig finds it (font_lookup.h); ImGui's own bitmap font otherwise, which
    // lacks the Greek and maths glyphs the formulas use, so the status line still says so.
    if (const fs::path path = uiFontPath(); !path.empty()) {
        font = io.Fonts->AddFontFromFileTTF(path.c_str(), pixels, nullptr, kUiGlyphRanges.data());
    }
    if (font == nullptr) {
        ImFontConfig config;
        config.SizePixels = 13.0f * ui_scale_ * fb_scale_;
        io.Fonts->AddFontDefault(&config);
    }
    io.FontGlobalScale = 1.0f / fb_scale_;

    ImGuiStyle style;
    if (light_theme_) {
        // High contrast for bright rooms: black text on white, dark frames around the widgets.
        ImGui::StyleColorsLight(&style);
        style.Colors[ImGuiCol_Text] = ImVec4(0.0f, 0.0f, 0.0f, 1.0f);
        style.Colors[ImGuiCol_TextDisabled] = ImVec4(0.25f, 0.25f, 0.25f, 1.0f);
        style.Colors[ImGuiCol_WindowBg] = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
        style.Colors[ImGuiCol_Border] = ImVec4(0.0f, 0.0f, 0.0f, 0.6f);
        style.FrameBorderSize = 1.0f;
    } else {
        ImGui::StyleColorsDark(&style);
    }
    style.WindowRounding = 0.0f;
    style.FrameRounding = 2.0f;
    style.Colors[ImGuiCol_WindowBg].w = 1.0f;
    if (touch_input_) style.TouchExtraPadding = ImVec2(4.0f, 4.0f);
    style.ScaleAllSizes(ui_scale_);
    ImGui::GetStyle() = style;
    if (fonts_built_) {
        // Rebuilt after a content-scale change: the backend's texture holds the old atlas.
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    fonts_built_ = true;
    fonts_dirty_ = false;
}

void PlatformGlue::beginFrame() {
    // Before NewFrame(): io.WantTextInput still describes the last frame, the one after the key (header).
    for (auto it = presses_during_text_.begin(); it != presses_during_text_.end();) {
        if (--it->frames_left > 0) {
            ++it;
            continue;
        }
        if (!ImGui::GetIO().WantTextInput) listener_.keyPressed(it->key, it->action, it->mods);
        it = presses_during_text_.erase(it);
    }
    if (fonts_dirty_) buildFonts();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void PlatformGlue::renderDrawData() { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); }

void PlatformGlue::endFrame() {
    keys_down_since_frame_.clear();
    if (deferred_key_releases_.empty()) return;
    for (const DeferredKey& k : deferred_key_releases_) {
        ImGui_ImplGlfw_KeyCallback(window_, k.key, k.scancode, GLFW_RELEASE, k.mods);
    }
    deferred_key_releases_.clear();
    listener_.requestFrames(kFramesAfterInput);
}

void PlatformGlue::setUserScale(float scale) {
    user_scale_ = std::clamp(scale, 0.5f, 3.0f);
    fonts_dirty_ = true;
    listener_.requestFrames(kFramesAfterInput);
}

void PlatformGlue::setLightTheme(bool light) {
    light_theme_ = light;
    fonts_dirty_ = true;
    listener_.requestFrames(kFramesAfterInput);
}

void PlatformGlue::setTouchInput(bool touch) {
    touch_input_ = touch;
    fonts_dirty_ = true;
    listener_.requestFrames(kFramesAfterInput);
}

bool PlatformGlue::fullscreen() const { return glfwGetWindowMonitor(window_) != nullptr; }

WindowPlacement PlatformGlue::windowedPlacement() const {
    if (fullscreen()) return windowed_;
    WindowPlacement now;
    glfwGetWindowPos(window_, &now.x, &now.y);
    glfwGetWindowSize(window_, &now.width, &now.height);
    return now;
}

void PlatformGlue::toggleFullscreen() {
    if (fullscreen()) {
        glfwSetWindowMonitor(window_, nullptr, windowed_.x, windowed_.y, windowed_.width, windowed_.height, GLFW_DONT_CARE);
        listener_.requestFrames(kFramesAfterInput);
        return;
    }
    glfwGetWindowPos(window_, &windowed_.x, &windowed_.y);
    glfwGetWindowSize(window_, &windowed_.width, &windowed_.height);
    // The monitor the window overlaps most.
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    GLFWmonitor* best = glfwGetPrimaryMonitor();
    long best_area = -1;
    for (int i = 0; i < count; ++i) {
        const GLFWvidmode* mode = glfwGetVideoMode(monitors[i]);
        if (mode == nullptr) continue;
        int mx = 0, my = 0;
        glfwGetMonitorPos(monitors[i], &mx, &my);
        const long w = std::max(0, std::min(windowed_.x + windowed_.width, mx + mode->width) - std::max(windowed_.x, mx));
        const long h = std::max(0, std::min(windowed_.y + windowed_.height, my + mode->height) - std::max(windowed_.y, my));
        if (w * h > best_area) {
            best_area = w * h;
            best = monitors[i];
        }
    }
    const GLFWvidmode* mode = best != nullptr ? glfwGetVideoMode(best) : nullptr;
    if (mode == nullptr) return;  // no monitor to fill
    glfwSetWindowMonitor(window_, best, 0, 0, mode->width, mode->height, mode->refreshRate);
    listener_.requestFrames(kFramesAfterInput);
}

std::optional<PendingPress> PlatformGlue::takePress() { return std::exchange(pending_press_, std::nullopt); }

double PlatformGlue::takeScroll() { return std::exchange(pending_scroll_, 0.0); }

// ---- callbacks -----------------------------------------------------------------------------------

PlatformGlue& PlatformGlue::from(GLFWwindow* window) { return *static_cast<PlatformGlue*>(glfwGetWindowUserPointer(window)); }

void PlatformGlue::onMouseButton(GLFWwindow* window, int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(window, button, action, mods);  // keeps quick clicks itself
    PlatformGlue& glue = from(window);
    glue.listener_.requestFrames(kFramesAfterInput);
    if (action == GLFW_PRESS) {
        // Whether ImGui wants this press is only known after the next ImGui::NewFrame(): the pointer
        // may have just left the panel, and io.WantCaptureMouse still describes the previous frame.
        if (glue.drag_button_ >= 0 || glue.pending_press_) return;
        PendingPress press;
        press.button = button;
        press.mods = mods;
        glfwGetCursorPos(window, &press.x, &press.y);
        glue.pending_press_ = press;
    } else if (action == GLFW_RELEASE) {
        if (glue.pending_press_ && glue.pending_press_->button == button) glue.pending_press_->released = true;
        if (button == glue.drag_button_) {
            glue.drag_button_ = -1;
            glue.listener_.dragEnded();
        }
    }
}

void PlatformGlue::onCursorPos(GLFWwindow* window, double x, double y) {
#if SHADELAB_IMGUI_INPUT_EVENTS
    // Once the cursor has entered the window, this callback is the backend's only source of its
    // position (1.86's backend polls it in NewFrame instead).
    ImGui_ImplGlfw_CursorPosCallback(window, x, y);
#endif
    PlatformGlue& glue = from(window);
    glue.listener_.requestFrames(kFramesAfterInput);
    glue.listener_.cursorMoved(x, y);
}

void PlatformGlue::onScroll(GLFWwindow* window, double raw_dx, double raw_dy) {
    const double dx = glfw_compat::wheelSteps(raw_dx), dy = glfw_compat::wheelSteps(raw_dy);
    ImGui_ImplGlfw_ScrollCallback(window, dx, dy);
    PlatformGlue& glue = from(window);
    glue.listener_.requestFrames(kFramesAfterInput);
    glue.pending_scroll_ += dy;  // taken by the next frame, for the same reason as presses
}

void PlatformGlue::onKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
    PlatformGlue& glue = from(window);
    glue.listener_.requestFrames(kFramesAfterInput);
    // A release of a key pressed since the last frame began is held back where ImGui would not see
    // the press (see the header).
    if (imgui_compat::kSeesPressAndReleaseInOneFrame) {
        // nothing held: ImGui's event queue hands the press and the release to separate frames
    } else if (action == GLFW_PRESS) {
        glue.keys_down_since_frame_.push_back(key);
    } else if (action == GLFW_RELEASE &&
               std::find(glue.keys_down_since_frame_.begin(), glue.keys_down_since_frame_.end(), key) !=
                   glue.keys_down_since_frame_.end()) {
        glue.deferred_key_releases_.push_back({key, scancode, mods});
        return;
    }
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
    if (action == GLFW_RELEASE) return;
    if (ImGui::GetIO().WantTextInput) {
        glue.presses_during_text_.push_back({key, action, mods});
        return;
    }
    glue.listener_.keyPressed(key, action, mods);
}

void PlatformGlue::onChar(GLFWwindow* window, unsigned int codepoint) {
    ImGui_ImplGlfw_CharCallback(window, codepoint);
    from(window).listener_.requestFrames(kFramesAfterInput);
}

void PlatformGlue::onWindowClose(GLFWwindow* window) {
    PlatformGlue& glue = from(window);
    glue.listener_.requestFrames(kFramesAfterInput);
    glue.listener_.closeRequested();
}

void PlatformGlue::onFramebufferSize(GLFWwindow* window, int, int) { from(window).listener_.requestFrames(kFramesAfterInput); }
void PlatformGlue::onWindowRefresh(GLFWwindow* window) { from(window).listener_.requestFrames(1); }

void PlatformGlue::onFocus(GLFWwindow* window, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(window, focused);
    from(window).listener_.requestFrames(kFramesAfterInput);
}

void PlatformGlue::onCursorEnter(GLFWwindow* window, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window, entered);
    from(window).listener_.requestFrames(kFramesAfterInput);
}

void PlatformGlue::onContentScale(GLFWwindow* window, float, float) {
    PlatformGlue& glue = from(window);
    glue.fonts_dirty_ = true;  // rebuilt at the start of the next frame, outside ImGui's frame
    glue.listener_.requestFrames(kFramesAfterInput);
}

void PlatformGlue::onDrop(GLFWwindow* window, int count, const char** paths) {
    PlatformGlue& glue = from(window);
    glue.listener_.requestFrames(kFramesAfterInput);
    std::vector<fs::path> dropped;
    for (int i = 0; i < count; ++i) dropped.emplace_back(paths[i]);
    glue.listener_.filesDropped(dropped);
}

}  // namespace shadelab::app
