// explorer_app.h — the explorer: one ExplorerApp holds the document, the renderer, the panel, the
// instruments and the platform glue, in rooms of their own:
//   platform_glue.h     GLFW callbacks, ImGui's backends, input deferral, fonts and style
//   main_loop.cpp       run(): when to draw, frame timing, idle precompiles (main_loop.h)
//   explorer_app.cpp    one frame: menu bar, panel, status line, the scene's draw, the requests
//   document_actions.*  open, save, the recent list, the settings files
//   screenshots.*       the viewport (S) and whole-window screenshots
//   panel.*, widgets.*  the panel that edits the Scene and its widget kit
//   instruments/        the teaching instruments behind one host (instrument_host.h)
//
// Each frame: the UI (menu bar, panel, status line, dialogs) edits the Scene, the core's Renderer draws
// the Scene into the viewport (the window left of the panel), ImGui draws on top, and the buffers are
// swapped. Frames are drawn only when something happened — input, a resize, a changed Scene — and the
// loop otherwise sleeps in glfwWaitEvents, so an idle explorer uses no CPU.
#pragma once

#include "animate_window.h"
#include "camera_control.h"
#include "dialogs.h"
#include "document.h"
#include "document_actions.h"
#include "edit_history.h"
#include "example_files.h"
#include "glfw_window.h"
#include "instrument_host.h"
#include "main_loop.h"
#include "object_pick.h"
#include "panel.h"
#include "platform_glue.h"
#include "screenshots.h"
#include "viewport_menu.h"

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
    bool presentation = false;                               // start with only the scene (Tab)
    bool touch = false;                                      // larger hit areas (PlatformGlue::setTouchInput)
    InstrumentOptions instruments;                           // instruments to open at start-up
    // display.json as read at start-up (explorer_main.cpp); the explorer applies its scale and theme and
    // writes it back on quit with the window's place and the open instruments.
    DisplaySettingsLoad display;
};

// The documents' side of the explorer: what is open, its history, and where presets are found.
struct DocumentSession {
    Document document;
    EditHistory history;                      // undo/redo: a snapshot after each finished edit
    RecentFiles recent;
    Camera home_camera;                       // what "Reset camera" returns to: the camera the preset opened with
    std::vector<MeshDesc> last_good_meshes;   // each object's mesh, restored when the renderer refuses an edit of it
    std::vector<ModelError> model_errors;     // the document's own models that did not load (left out of the draw)
    std::optional<std::filesystem::path> pending_open;  // waiting for "discard changes?" (empty: the default scene)
    std::filesystem::path config_dir;         // empty: settings are not kept
    std::string ini_path;                     // imgui.ini, written by persistIniSettings (ImGui gets no file name)
    std::string ini_error;                    // the last imgui.ini failure reported
    ExampleFiles examples;
    std::vector<std::filesystem::path> read_only_folders;  // exampleFolders()
    std::filesystem::path user_presets_dir;                // userPresetsDirectory()
    std::vector<ListedPreset> example_presets;             // every preset under read_only_folders
    std::vector<ListedPreset> user_presets;                // every preset under user_presets_dir

    explicit DocumentSession(const Scene& scene) : document(scene), history(scene) {}
};

// The viewport: where the last frame put it, and the mouse gestures made on it.
struct ViewportState {
    ImVec4 rect{0, 0, 0, 0};  // window coordinates (x, y, w, h)
    PanePixels pixels{};      // the whole viewport in framebuffer pixels (the panes lie inside it)
    float fb_scale_x = 1.0f;  // framebuffer pixels per window unit, measured this frame
    float fb_scale_y = 1.0f;
    CameraControl camera;     // an orbit (left) or pan (right, middle) drag in progress
    ClickTracker click;       // a left press that may be a click (select) rather than an orbit
    ClickTracker context_click;  // a right press that may be a click (the context menu) rather than a pan
    ViewportMenuState menu;      // the context menu (viewport_menu.h)
    bool contains(double x, double y) const {
        return x >= rect.x && y >= rect.y && x < rect.x + rect.z && y < rect.y + rect.w;
    }
};

// The status line's and the window title's text, and the --layout-file's last contents.
struct StatusText {
    std::string message;
    std::string gl_renderer;
    std::string map_filter;    // defaultFilterText: the filter of maps that name none
    std::string last_title;
    std::string last_layout;
    std::string layout_error;  // the last --layout-file failure reported
};

class ExplorerApp final : private PlatformListener {
public:
    // `window`'s GL context must be current. `scene` comes from `preset_path` (empty: untitled);
    // `obj_error` is LoadedPreset::obj_error of that load (ObjFileCheck::Report), shown in the viewport.
    ExplorerApp(GlfwWindow& window, ExplorerOptions options, Scene scene, std::filesystem::path preset_path,
                const std::string& obj_error = {});
    ~ExplorerApp();
    ExplorerApp(const ExplorerApp&) = delete;
    ExplorerApp& operator=(const ExplorerApp&) = delete;

    // Runs until the window closes (or the requested frames are drawn). Returns the exit status
    // (main_loop.cpp): start(), tick() until it returns false, finish().
    int run();
    // The loop in steps, for a caller that owns the loop (the browser's emscripten_set_main_loop):
    // start() once; tick() is one turn (take the events, draw a frame if one is due) and returns false
    // once the explorer is done; finish() prints the scripted runs' summary and returns the exit status.
    void start();
    bool tick();
    int finish();
    int framesDrawn() const { return loop_.frames_drawn; }

private:
    static constexpr int kFramesAfterInput = PlatformGlue::kFramesAfterInput;

    // ---- input from the platform glue ----
    void requestFrames(int count) override { loop_.request(count); }
    void keyPressed(int key, int action, int mods) override;
    void cursorMoved(double x, double y) override;
    void dragEnded() override;
    void closeRequested() override;
    void filesDropped(const std::vector<std::filesystem::path>& paths) override;
    // The press and scroll held since the last event batch, now that ImGui says whether it wants them.
    void startViewportGestures();
    // A click at window point (x, y) selects the object under it (viewport_click.cpp).
    void selectAt(double x, double y);
    // What the viewport's context menu chose (viewport_click.cpp).
    void carryOut(const ViewportMenuChoice& choice);
    // No widget is held and no mouse button is down: the scene is not in the middle of an edit.
    bool sceneSettled() const;

    // ---- frame ----
    void frame();
    void drawMenuBar(PanelRequests& requests, float& menu_height);
    void drawStatusLine(float height);
    void drawScene(int framebuffer_height);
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
    void updateWindowTitle();
    void writeLayoutFile();
    // Idle work: builds one of the programs next to the scene's current variant
    // (Renderer::precompile), so that the next edit (the other lighting model, one more light, ...)
    // does not stall on a compile. Called only while no frame is pending; clears
    // loop_.precompile_pending when every neighbour is built (main_loop.cpp).
    void precompileWhileIdle();

    // ---- documents (document_actions.cpp) ----
    // Asks first when the scene has unsaved changes, unless `discard_changes`. A preset that does not
    // load is reported in an error dialog and leaves the current scene as it was; a preset that loads
    // but whose OBJ does not opens with its reference kept (noteMeshRefused).
    void openPreset(const std::filesystem::path& path, bool discard_changes = false);
    // A link (links.md) opened while running: the scene replaces the current one as an untitled document,
    // a step of the edit history that Ctrl+Z undoes, as a dropped preset does. A link that cannot be read
    // leaves the scene as it is; its message goes to stderr (the page shows it) and into an error dialog.
    void openLink(const std::string& link);
    // Makes `scene` the document; a `path` under an example folder opens read-only. It is a step of
    // the edit history, named `label` (default: "open <file name>").
    void useScene(const Scene& scene, const std::filesystem::path& path, const std::string& label = {});
    // A read-only or untitled document goes through Save As (the dialog proposes the user's presets
    // folder). Returns whether the file was written.
    bool save();
    // Refuses an example folder; every failure is shown in an error dialog.
    bool saveAs(const std::filesystem::path& path);
    void requestQuit();
    // File > Copy link: the link in the clipboard, or the Copy link dialog naming the files it cannot carry.
    void copyLink();
    void persistRecent();
    // The renderer refused the scene's mesh: the document's own model (a model error: the object left
    // out and marked, the reference kept) or an edit (that object's mesh reverted to last_good_meshes, a
    // new object removed).
    void noteMeshRefused(const std::exception& error);
    // The document's own model of scene_.objects[object] cannot be shown: the object is left out of the
    // draw (resolvedObjects) and marked, the banner names it with `message`, once on stderr. Without
    // `object`, the first object whose mesh does not build (scene_objects.h: firstMeshFailure).
    void showModelError(const std::string& message, std::optional<std::size_t> object = std::nullopt);
    void refreshPresetLists();
    void loadIniSettings();
    // display.json: the UI scale, the theme, the window's place and the open instruments
    // (DisplaySettings); scripted runs do not write it.
    void loadDisplaySettings();
    void persistDisplaySettings();
    // Writes imgui.ini when ImGui asks for it (or always, with `force`).
    void persistIniSettings(bool force);
    ResolvedObjs resolvedObjects() const;  // every object's OBJ path (scene_objects.h)
    // The camera framed on the selected object (or the whole scene), for the viewport's aspect.
    void frame(bool selection);

    // ---- screenshots (screenshots.cpp) ----
    void takeViewportScreenshot();
    bool writeWindowScreenshot(int framebuffer_width, int framebuffer_height);

    GlfwWindow& window_;
    ExplorerOptions options_;
    Renderer renderer_;
    Scene scene_;
    DocumentSession docs_;
    InstrumentHost instruments_;
    PanelState panel_;
    ViewSettings view_;
    DialogState dialogs_;
    ViewportState viewport_;
    FrameLoop loop_;
    ScreenshotState shots_;
    StatusText status_;
    SlideTools slides_;  // "Animate this field..." and "Record viewport" (animate_window.h)
    PlatformGlue glue_;  // last: its callbacks reach every other member, and it goes first
};

}  // namespace shadelab::app
