// explorer_app.h — the explorer's state and main loop: one ExplorerApp holds everything, and the
// GLFW callbacks reach it through glfwSetWindowUserPointer (no globals).
//
// Each frame: the UI (menu bar, panel, status line, dialogs) edits the Scene, the core's Renderer draws
// the Scene into the viewport (the window left of the panel), ImGui draws on top, and the buffers are
// swapped. Frames are drawn only when something happened — input, a resize, a changed Scene — and the
// loop otherwise sleeps in glfwWaitEvents, so an idle explorer uses no CPU.
#pragma once

#include "camera_control.h"
#include "dialogs.h"
#include "document.h"
#include "document_actions.h"
#include "edit_history.h"
#include "example_files.h"
#include "explorer_instruments.h"
#include "glfw_window.h"
#include "panel.h"

#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <imgui.h>

#include <array>
#include <chrono>
#include <deque>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

enum class Command;

struct ExplorerOptions {
    int width = 1280;   // window size, screen coordinates
    int height = 720;
    // > 0: draw exactly this many frames, then exit (with window_screenshot: write it from the last one).
    int frames = 0;
    std::optional<std::filesystem::path> window_screenshot;  // the WHOLE window, panel included
    std::filesystem::path screenshot_folder;                 // viewport screenshots (S); empty: cwd
    std::optional<std::filesystem::path> layout_file;        // hidden: widget rectangles for the tests
    InstrumentOptions instruments;                           // instruments to open at start-up
};

class ExplorerApp {
public:
    // `window`'s GL context must be current. `scene` comes from `preset_path` (empty: untitled);
    // `obj_error` is LoadedPreset::obj_error of that load (ObjFileCheck::Report), shown in the viewport.
    ExplorerApp(GlfwWindow& window, ExplorerOptions options, Scene scene, std::filesystem::path preset_path,
                const std::string& obj_error = {});
    ~ExplorerApp();
    ExplorerApp(const ExplorerApp&) = delete;
    ExplorerApp& operator=(const ExplorerApp&) = delete;

    // Runs until the window closes (or the requested frames are drawn). Returns the exit status.
    int run();

    static constexpr int kFramesAfterInput = 3;  // ImGui settles hover/active states within a couple of frames

private:
    // ---- GLFW callbacks (they forward input to the ImGui GLFW backend themselves) ----
    static ExplorerApp& from(GLFWwindow* window);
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

    // ---- frame ----
    void requestFrames(int count) { frames_pending_ = std::max(frames_pending_, count); }
    void frame();
    void drawMenuBar(PanelRequests& requests, float& menu_height);
    void drawStatusLine(float height);
    void drawScene(int framebuffer_width, int framebuffer_height);
    void carryOut(const PanelRequests& requests);
    void carryOut(const DialogResults& results);
    void carryOut(const InstrumentRequests& requests);
    // Rebuilds the renderer on `folder`'s shader files (empty: the embedded ones); on failure the
    // renderer in use stays and the instruments show why.
    void useShaderFolder(const std::filesystem::path& folder);
    void runCommand(Command command);
    // Shows a scene from the edit history (undo, redo, the Edit menu's list).
    void showHistoryScene(const Scene& scene);
    // After a frame: the scene as a history step, unless a gesture (a widget held, a mouse drag) is
    // still going on, so one drag is one step.
    void recordHistory();
    void buildFonts();
    void updateWindowTitle();
    void writeLayoutFile();
    bool insideViewport(double x, double y) const;
    void startViewportGestures();
    void forwardDeferredKeyReleases();
    // Idle work: builds one of the programs next to the scene's current variant
    // (Renderer::precompile), so that the next edit (the other lighting model, one more light, ...)
    // does not stall on a compile. Called only while no frame is pending; clears precompile_pending_
    // when every neighbour is built.
    void precompileWhileIdle();

    // ---- documents (document_actions.cpp) ----
    // Asks first when the scene has unsaved changes, unless `discard_changes`. A preset that does not
    // load is reported in an error dialog and leaves the current scene as it was; a preset that loads
    // but whose OBJ does not opens with its reference kept (noteMeshRefused).
    void openPreset(const std::filesystem::path& path, bool discard_changes = false);
    // Makes `scene` the document; a `path` under an example folder opens read-only. It is a step of
    // the edit history, named `label` (default: "open <file name>").
    void useScene(const Scene& scene, const std::filesystem::path& path, const std::string& label = {});
    // A read-only or untitled document goes through Save As (the dialog proposes the user's presets
    // folder). Returns whether the file was written.
    bool save();
    // Refuses an example folder; every failure is shown in an error dialog.
    bool saveAs(const std::filesystem::path& path);
    void requestQuit();
    void persistRecent();
    // The renderer refused the scene's mesh: the document's own model (placeholder and banner, the
    // reference kept) or an edit (reverted to last_good_mesh_).
    void noteMeshRefused(const std::exception& error);
    // The document's own model cannot be shown: the placeholder and banner with `message`, once on stderr.
    void showModelError(const std::string& message);
    void refreshPresetLists();
    void loadIniSettings();
    // Writes imgui.ini when ImGui asks for it (or always, with `force`).
    void persistIniSettings(bool force);
    std::filesystem::path resolvedObj() const;
    ResolvedObjs resolvedObjects() const;  // every object's OBJ path (scene_objects.h)
    // The camera framed on the selected object (or the whole scene), for the viewport's aspect.
    void frame(bool selection);

    // ---- screenshots ----
    void takeViewportScreenshot();
    // The viewport screenshot of a split layout: every pane at its place, each rendered offscreen at
    // its share of `width` x `height` (the |A - B| pane as its heat map).
    Image renderSplitScreenshot(int width, int height);
    bool writeWindowScreenshot(int framebuffer_width, int framebuffer_height);

    GlfwWindow& window_;
    ExplorerOptions options_;
    Renderer renderer_;
    Scene scene_;
    Camera home_camera_;           // what "Reset camera" returns to: the camera the preset opened with
    MeshDesc last_good_mesh_;      // restored when the renderer refuses an edited mesh
    std::optional<ModelError> model_error_;  // the document's own model did not load
    Document document_;
    EditHistory history_;          // undo/redo: a snapshot after each finished edit
    RecentFiles recent_;
    std::filesystem::path config_dir_;
    std::string ini_path_;         // imgui.ini, written by persistIniSettings (ImGui gets no file name)
    std::string ini_error_;        // the last imgui.ini failure reported
    std::string layout_error_;     // the last --layout-file failure reported
    ExampleFiles examples_;
    std::vector<std::filesystem::path> read_only_folders_;  // exampleFolders()
    std::filesystem::path user_presets_dir_;                // userPresetsDirectory()
    std::vector<ListedPreset> example_presets_;             // every preset under read_only_folders_
    std::vector<ListedPreset> user_presets_;                // every preset under user_presets_dir_

    ExplorerInstruments instruments_;
    PanelState panel_;
    ViewSettings view_;
    DialogState dialogs_;
    CameraControl camera_;
    int drag_button_ = -1;      // the GLFW button of the gesture in progress, -1 when none
    struct PendingPress {
        int button = 0;
        int mods = 0;             // GLFW modifier bits at the press (Ctrl+click probes)
        double x = 0.0, y = 0.0;  // window coordinates at the press
        bool released = false;    // released again before the next frame looked at it
    };
    std::optional<PendingPress> pending_press_;
    double pending_scroll_ = 0.0;
    struct DeferredKey {
        int key = 0, scancode = 0, mods = 0;
    };
    std::vector<int> keys_down_since_frame_;           // pressed since the last frame began
    std::vector<DeferredKey> deferred_key_releases_;   // released before ImGui saw them pressed
    std::optional<std::filesystem::path> pending_open_;  // waiting for "discard changes?"

    // Layout of the last frame, window coordinates (x, y, w, h).
    ImVec4 viewport_rect_{0, 0, 0, 0};
    int viewport_fb_width_ = 0;
    int viewport_fb_height_ = 0;
    PanePixels viewport_pixels_{};  // the whole viewport in framebuffer pixels (the panes lie inside it)
    float ui_scale_ = 1.0f;   // content scale in window units (1 on a 96 dpi X11 screen)
    float fb_scale_ = 1.0f;   // framebuffer pixels per window unit (2 on a macOS Retina screen)
    float fb_scale_x_ = 1.0f; // the same, measured this frame from the framebuffer and ImGui's display size
    float fb_scale_y_ = 1.0f;
    bool fonts_built_ = false;
    bool fonts_dirty_ = false;  // the content scale changed: rebuild the font atlas
    std::array<ImWchar, 13> glyph_ranges_{};

    int frames_pending_ = 0;
    int frames_drawn_ = 0;
    bool precompile_pending_ = false;  // a frame was drawn since the neighbours were last all built
    int programs_built_ahead_ = 0;     // by precompileWhileIdle, since start-up
    bool viewport_screenshot_requested_ = false;
    std::string last_screenshot_;
    int exit_status_ = 0;

    std::deque<double> recent_frame_ms_;
    std::deque<double> recent_scene_ms_;
    std::vector<double> all_frame_ms_;
    std::vector<double> all_scene_ms_;
    std::string status_message_;
    std::string gl_renderer_;
    std::string last_title_;
    std::string last_layout_;
};

}  // namespace shadelab::app
