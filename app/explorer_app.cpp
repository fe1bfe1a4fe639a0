#include "explorer_app.h"

#include "common/data_dir.h"
#include "compare_scenes.h"
#include "difference_map.h"
#include "shortcuts.h"

#include "shadelab/file_writer.h"
#include "shadelab/image.h"
#include "shadelab/mesh.h"
#include "shadelab/preset.h"
#include "shadelab/srgb.h"

#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kFontCandidates[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
};
constexpr std::size_t kTimingWindow = 60;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void push(std::deque<double>& window, double value) {
    window.push_back(value);
    if (window.size() > kTimingWindow) window.pop_front();
}

// The folder the renderer reads its shaders from at start-up: only when watching them was asked for.
fs::path startupShaderFolder(const InstrumentOptions& options) {
    if (!options.watch_shaders) return {};
    return options.shader_dir.empty() ? shaderSourceDir() : options.shader_dir;
}

}  // namespace

// ---- construction --------------------------------------------------------------------------------

ExplorerApp::ExplorerApp(GlfwWindow& window, ExplorerOptions options, Scene scene, fs::path preset_path,
                         const std::string& obj_error)
    : window_(window),
      options_(std::move(options)),
      renderer_(startupShaderFolder(options_.instruments)),
      scene_(std::move(scene)),
      document_(scene_),
      history_(scene_),
      instruments_(options_.instruments) {
    instruments_.shaderFolderInUse(startupShaderFolder(options_.instruments));
    read_only_folders_ = exampleFolders();
    examples_ = findExampleFiles(read_only_folders_);
    user_presets_dir_ = userPresetsDirectory();
    refreshPresetLists();
    document_.reset(scene_, preset_path, isReadOnlyPath(preset_path, read_only_folders_));
    home_camera_ = scene_.camera;
    last_good_mesh_ = scene_.objects[0].mesh;  // an edit the renderer refuses goes back to the preset's own mesh
    panel_.resetFor(scene_);
    view_.screenshot_folder = options_.screenshot_folder.string();
    gl_renderer_ = Renderer::glRendererString();

    config_dir_ = configDirectory();
    if (!config_dir_.empty()) {
        std::error_code ec;
        fs::create_directories(config_dir_, ec);
        if (ec) {
            std::cerr << "shadelab: cannot create " << config_dir_.string() << " (" << ec.message()
                      << "); settings will not be kept\n";
            config_dir_.clear();
        }
    }
    if (!config_dir_.empty()) {
        if (const std::string warning = recent_.load(config_dir_ / "recent.json"); !warning.empty()) {
            std::cerr << "shadelab: " << warning << "\n";
        }
    }
    if (document_.hasPath()) {
        recent_.add(document_.path());
        persistRecent();
    }

    GLFWwindow* handle = window_.handle();
    glfwSetWindowUserPointer(handle, this);
    // The explorer installs every callback itself and forwards input to the ImGui GLFW backend
    // (ImGui_ImplGlfw_InitForOpenGL with install_callbacks = false), so it can hold back key releases
    // that Dear ImGui 1.86 would otherwise lose (see onKey).
    glfwSetMouseButtonCallback(handle, onMouseButton);
    glfwSetCursorPosCallback(handle, onCursorPos);
    glfwSetScrollCallback(handle, onScroll);
    glfwSetKeyCallback(handle, onKey);
    glfwSetCharCallback(handle, onChar);
    glfwSetWindowCloseCallback(handle, onWindowClose);
    glfwSetFramebufferSizeCallback(handle, onFramebufferSize);
    glfwSetWindowRefreshCallback(handle, onWindowRefresh);
    glfwSetWindowContentScaleCallback(handle, onContentScale);
    glfwSetWindowFocusCallback(handle, onFocus);
    glfwSetCursorEnterCallback(handle, onCursorEnter);
    glfwSetDropCallback(handle, onDrop);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // ImGui writes no file itself: persistIniSettings does
    if (!config_dir_.empty()) ini_path_ = (config_dir_ / "imgui.ini").string();
    loadIniSettings();
    ImGui_ImplGlfw_InitForOpenGL(handle, /*install_callbacks=*/false);
    ImGui_ImplOpenGL3_Init("#version 410 core");
    // Latin-1, Greek, general punctuation, arrows and maths operators (the messages use "·", "²", "≥").
    glyph_ranges_ = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2190, 0x21FF, 0x2200, 0x22FF, 0, 0, 0};
    buildFonts();
    updateWindowTitle();
    if (!obj_error.empty()) showModelError(obj_error);
}

ExplorerApp::~ExplorerApp() {
    persistIniSettings(/*force=*/true);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwSetWindowUserPointer(window_.handle(), nullptr);
}

void ExplorerApp::buildFonts() {
    GLFWwindow* handle = window_.handle();
    int window_w = 0, window_h = 0, fb_w = 0, fb_h = 0;
    glfwGetWindowSize(handle, &window_w, &window_h);
    glfwGetFramebufferSize(handle, &fb_w, &fb_h);
    float xscale = 1.0f, yscale = 1.0f;
    glfwGetWindowContentScale(handle, &xscale, &yscale);
    fb_scale_ = window_w > 0 && fb_w > 0 ? static_cast<float>(fb_w) / static_cast<float>(window_w) : 1.0f;
    // Where window units are already physical pixels (X11, Windows) the content scale enlarges the
    // UI; where the framebuffer is denser than the window (macOS) the fonts are rasterised at the
    // framebuffer's resolution and drawn at 1/fb_scale, so text stays sharp at the same size.
    ui_scale_ = std::clamp(yscale / fb_scale_, 0.5f, 4.0f);

    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const float pixels = 15.0f * ui_scale_ * fb_scale_;
    ImFont* font = nullptr;
    for (const char* candidate : kFontCandidates) {
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec)) {
            font = io.Fonts->AddFontFromFileTTF(candidate, pixels, nullptr, glyph_ranges_.data());
            if (font != nullptr) break;
        }
    }
    if (font == nullptr) {
        ImFontConfig config;
        config.SizePixels = 13.0f * ui_scale_ * fb_scale_;
        io.Fonts->AddFontDefault(&config);
    }
    io.FontGlobalScale = 1.0f / fb_scale_;

    ImGuiStyle style;
    ImGui::StyleColorsDark(&style);
    style.WindowRounding = 0.0f;
    style.FrameRounding = 2.0f;
    style.Colors[ImGuiCol_WindowBg].w = 1.0f;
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

// ---- callbacks -----------------------------------------------------------------------------------

ExplorerApp& ExplorerApp::from(GLFWwindow* window) {
    return *static_cast<ExplorerApp*>(glfwGetWindowUserPointer(window));
}

bool ExplorerApp::insideViewport(double x, double y) const {
    return x >= viewport_rect_.x && y >= viewport_rect_.y && x < viewport_rect_.x + viewport_rect_.z &&
           y < viewport_rect_.y + viewport_rect_.w;
}

void ExplorerApp::onMouseButton(GLFWwindow* window, int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(window, button, action, mods);  // 1.86 keeps quick clicks itself
    ExplorerApp& app = from(window);
    app.requestFrames(kFramesAfterInput);
    if (action == GLFW_PRESS) {
        // Whether ImGui wants this press is only known after the next ImGui::NewFrame(): the pointer
        // may have just left the panel, and io.WantCaptureMouse still describes the previous frame.
        // startViewportGestures() decides.
        if (app.drag_button_ >= 0 || app.pending_press_) return;
        PendingPress press;
        press.button = button;
        press.mods = mods;
        glfwGetCursorPos(window, &press.x, &press.y);
        app.pending_press_ = press;
    } else if (action == GLFW_RELEASE) {
        if (app.pending_press_ && app.pending_press_->button == button) app.pending_press_->released = true;
        if (button == app.drag_button_) {
            app.camera_.endDrag();
            app.drag_button_ = -1;
        }
    }
}

void ExplorerApp::onCursorPos(GLFWwindow* window, double x, double y) {
    ExplorerApp& app = from(window);
    app.requestFrames(kFramesAfterInput);
    if (app.camera_.gesture() != CameraGesture::None) {
        app.camera_.dragTo(x, y, app.viewport_rect_.w, app.scene_.camera);
    }
}

void ExplorerApp::onScroll(GLFWwindow* window, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(window, dx, dy);
    ExplorerApp& app = from(window);
    app.requestFrames(kFramesAfterInput);
    app.pending_scroll_ += dy;  // applied by startViewportGestures(), for the same reason as presses
}

void ExplorerApp::startViewportGestures() {
    const ImGuiIO& io = ImGui::GetIO();
    const bool imgui_wants_mouse = io.WantCaptureMouse;  // up to date: called after ImGui::NewFrame()
    if (pending_scroll_ != 0.0) {
        double x = 0.0, y = 0.0;
        glfwGetCursorPos(window_.handle(), &x, &y);
        if (!imgui_wants_mouse && insideViewport(x, y)) CameraControl::zoom(pending_scroll_, scene_.camera);
        pending_scroll_ = 0.0;
    }
    if (!pending_press_) return;
    const PendingPress press = *pending_press_;
    pending_press_.reset();
    // A gesture starts only on the viewport and only when ImGui does not want the mouse (no window
    // hovered, no popup open); once started it follows the cursor anywhere until the release.
    if (press.released || imgui_wants_mouse || !insideViewport(press.x, press.y)) return;
    if (press.button == GLFW_MOUSE_BUTTON_LEFT && instruments_.probesOnClick(press.mods)) {
        // The probe renders the pane's debug images once and reads the pixel under the cursor.
        if (!instruments_.probeAt(press.x, press.y, scene_, renderer_, resolvedObj())) {
            status_message_ = "Probe: that pixel shows the background; click the object";
        } else {
            status_message_.clear();
            // The probed object becomes the selection the panel edits.
            if (const auto object = instruments_.probedObject(); object && *object < scene_.objects.size())
                panel_.selected_object = *object;
        }
        return;
    }
    MouseButton which = MouseButton::Left;
    if (press.button == GLFW_MOUSE_BUTTON_RIGHT) which = MouseButton::Right;
    else if (press.button == GLFW_MOUSE_BUTTON_MIDDLE) which = MouseButton::Middle;
    else if (press.button != GLFW_MOUSE_BUTTON_LEFT) return;
    camera_.beginDrag(which, press.x, press.y, scene_.camera);
    if (camera_.gesture() == CameraGesture::None) return;
    drag_button_ = press.button;
    // Catch up with the motion that arrived between the press and this frame.
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window_.handle(), &x, &y);
    camera_.dragTo(x, y, viewport_rect_.w, scene_.camera);
}

void ExplorerApp::onKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
    ExplorerApp& app = from(window);
    app.requestFrames(kFramesAfterInput);
    // Dear ImGui 1.86 samples key state once per frame (there is no input queue before 1.87): a press
    // and its release arriving in one batch of events, as from a fast typist or xdotool, would never
    // be seen, so Enter would not commit a text field. Such a release is handed on after the next
    // frame instead (forwardDeferredKeyReleases).
    if (action == GLFW_PRESS) {
        app.keys_down_since_frame_.push_back(key);
    } else if (action == GLFW_RELEASE &&
               std::find(app.keys_down_since_frame_.begin(), app.keys_down_since_frame_.end(), key) !=
                   app.keys_down_since_frame_.end()) {
        app.deferred_key_releases_.push_back({key, scancode, mods});
        return;
    }
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
    if (action == GLFW_RELEASE || ImGui::GetIO().WantTextInput) return;
    const std::optional<Command> command = commandForKey(key, mods);
    if (!command) return;
    // Holding ] or [ keeps stepping the shininess; everything else fires once per press.
    const bool repeatable = *command == Command::ShininessUp || *command == Command::ShininessDown;
    if (action == GLFW_REPEAT && !repeatable) return;
    app.runCommand(*command);
}

void ExplorerApp::onChar(GLFWwindow* window, unsigned int codepoint) {
    ImGui_ImplGlfw_CharCallback(window, codepoint);
    from(window).requestFrames(kFramesAfterInput);
}

void ExplorerApp::forwardDeferredKeyReleases() {
    keys_down_since_frame_.clear();
    if (deferred_key_releases_.empty()) return;
    for (const DeferredKey& k : deferred_key_releases_) {
        ImGui_ImplGlfw_KeyCallback(window_.handle(), k.key, k.scancode, GLFW_RELEASE, k.mods);
    }
    deferred_key_releases_.clear();
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::onWindowClose(GLFWwindow* window) {
    ExplorerApp& app = from(window);
    app.requestFrames(kFramesAfterInput);
    if (app.options_.frames > 0) return;  // scripted runs never stop to ask
    if (app.document_.isModified(app.scene_)) {
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        app.dialogs_.quit_requested = true;
    }
}

void ExplorerApp::onFramebufferSize(GLFWwindow* window, int, int) { from(window).requestFrames(kFramesAfterInput); }
void ExplorerApp::onWindowRefresh(GLFWwindow* window) { from(window).requestFrames(1); }
void ExplorerApp::onFocus(GLFWwindow* window, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(window, focused);
    from(window).requestFrames(kFramesAfterInput);
}
void ExplorerApp::onCursorEnter(GLFWwindow* window, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window, entered);
    from(window).requestFrames(kFramesAfterInput);
}

void ExplorerApp::onContentScale(GLFWwindow* window, float, float) {
    ExplorerApp& app = from(window);
    app.fonts_dirty_ = true;  // rebuilt at the start of the next frame, outside ImGui's frame
    app.requestFrames(kFramesAfterInput);
}

void ExplorerApp::onDrop(GLFWwindow* window, int count, const char** paths) {
    ExplorerApp& app = from(window);
    app.requestFrames(kFramesAfterInput);
    for (int i = 0; i < count; ++i) {
        const fs::path p(paths[i]);
        std::string ext = p.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".json") {
            app.openPreset(p);
        } else if (ext == ".obj") {
            // The selected object shows the model, fitted into the unit sphere and framed.
            MeshDesc& mesh = selectedObject(app.scene_, app.panel_).mesh;
            mesh.shape = MeshShape::Obj;
            mesh.obj_path = fs::absolute(p).lexically_normal().string();
            mesh.fit = true;
            app.panel_.obj_path_input = mesh.obj_path;
            app.panel_.mesh_error.clear();
            app.frame(true);
        } else {
            app.status_message_ = "Dropped " + p.filename().string() + ": only .json presets and .obj models open here";
        }
    }
}

// ---- commands ------------------------------------------------------------------------------------

void ExplorerApp::runCommand(Command command) {
    if (applySceneCommand(command, scene_)) return;
    if (instruments_.runCommand(command)) return;
    switch (command) {
    case Command::ToggleLightMarkers: view_.light_markers = !view_.light_markers; break;
    case Command::ResetCamera: scene_.camera = home_camera_; break;
    case Command::FrameSelection: frame(true); break;
    case Command::Screenshot: viewport_screenshot_requested_ = true; break;
    case Command::ToggleHelp: dialogs_.help_visible = !dialogs_.help_visible; break;
    case Command::Open: dialogs_.open_requested = true; break;
    case Command::Save: save(); break;
    case Command::SaveAs:
        dialogs_.save_as_path = proposedSavePath(document_, user_presets_dir_, document_.baseDirectory()).string();
        dialogs_.save_as_requested = true;
        break;
    case Command::Quit: requestQuit(); break;
    case Command::Undo:
        if (history_.canUndo()) showHistoryScene(history_.undo());
        break;
    case Command::Redo:
        if (history_.canRedo()) showHistoryScene(history_.redo());
        break;
    default: break;
    }
}

void ExplorerApp::showHistoryScene(const Scene& scene) {
    const bool mesh_changed = !(scene.objects[0].mesh == scene_.objects[0].mesh);
    scene_ = scene;
    if (mesh_changed) panel_.obj_path_input = scene_.objects[0].mesh.shape == MeshShape::Obj ? scene_.objects[0].mesh.obj_path : std::string();
    panel_.mesh_error.clear();
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::recordHistory() {
    const bool dragging = glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ||
                          glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                          glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    if (ImGui::IsAnyItemActive() || dragging) return;
    history_.record(scene_);
}

void ExplorerApp::requestQuit() {
    if (document_.isModified(scene_) && options_.frames == 0) {
        dialogs_.quit_requested = true;
    } else {
        glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
    }
}

void ExplorerApp::carryOut(const PanelRequests& requests) {
    if (requests.open_preset) openPreset(*requests.open_preset);
    if (requests.show_open_dialog) dialogs_.open_requested = true;
    if (requests.save) save();
    if (requests.show_save_as_dialog) runCommand(Command::SaveAs);
    if (requests.new_default_scene) {
        if (document_.isModified(scene_)) {
            pending_open_ = fs::path();  // empty path: the default scene
            dialogs_.discard_requested = true;
        } else {
            useScene(defaultScene(), {});
        }
    }
    if (requests.screenshot) viewport_screenshot_requested_ = true;
    if (requests.reset_camera) scene_.camera = home_camera_;
    if (requests.frame_selection) frame(true);
    if (requests.frame_scene) frame(false);
}

void ExplorerApp::carryOut(const DialogResults& results) {
    if (results.open) openPreset(*results.open);
    if (results.save) {
        if (save() && results.quit) glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
    } else if (results.quit) {
        glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
    }
    if (results.save_as) {
        const bool saved = saveAs(*results.save_as);
        if (saved && dialogs_.quit_after_save) glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
        dialogs_.quit_after_save = false;
    }
    if (results.discard_confirmed && pending_open_) {
        const fs::path target = *pending_open_;
        pending_open_.reset();
        if (target.empty()) {
            useScene(defaultScene(), {});
        } else {
            openPreset(target, /*discard_changes=*/true);
        }
    }
    if (results.discard_cancelled) pending_open_.reset();
}

void ExplorerApp::carryOut(const InstrumentRequests& requests) {
    if (requests.open_preset) {
        // Moving through a lecture leaves its previous step without asking: the steps are the
        // lecture's own presets, and a slider touched during the lecture is not work to keep.
        const bool within_lecture = requests.lecture_step && document_.hasPath() &&
                                    document_.path().parent_path() == fs::absolute(*requests.open_preset).parent_path();
        openPreset(*requests.open_preset, within_lecture);
    }
    if (requests.scene_replaced) {
        const Scene started = scene_;
        useScene(started, {}, "start the challenge");
        status_message_ = "Challenge started: match the target with the panel's controls";
    }
    if (requests.use_shader_folder) useShaderFolder(*requests.use_shader_folder);
}

void ExplorerApp::useShaderFolder(const fs::path& folder) {
    try {
        Renderer replacement(folder);  // reads every shader file now; a missing one throws
        replacement.options() = renderer_.options();
        renderer_ = std::move(replacement);
        instruments_.shaderFolderInUse(folder);
        status_message_ = folder.empty() ? "Shaders: the built-in copies" : "Shaders: watching " + folder.string();
    } catch (const std::exception& e) {
        instruments_.shaderFolderRefused(e.what());
    }
    requestFrames(kFramesAfterInput);
}

// ---- documents -----------------------------------------------------------------------------------

// ---- screenshots ---------------------------------------------------------------------------------

namespace {

// The heat map's colours are display values, and writePng encodes the screenshot to sRGB when the
// scene asks for it, so they are decoded first.
float linearFromSrgb(float c) { return srgbDecode(c); }

}  // namespace

Image ExplorerApp::renderSplitScreenshot(int width, int height) {
    const std::vector<Scene> scenes = instruments_.paneScenes(scene_);
    std::vector<PanePixels> panes;
    for (std::size_t i = 0; i < instruments_.panes().size(); ++i) panes.push_back(instruments_.panePixels(static_cast<int>(i)));
    Image shot;
    shot.width = width;
    shot.height = height;
    const glm::vec4 gap(scene_.background.x, scene_.background.y, scene_.background.z, 1.0f);
    shot.pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), gap);
    const std::vector<ScreenshotTile> tiles = screenshotTiles(panes, viewport_pixels_, width, height);
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const ScreenshotTile& tile = tiles[i];
        if (i < scenes.size()) {
            Renderer& renderer = instruments_.paneRenderer(static_cast<int>(i), renderer_);
            pasteTile(shot, renderer.renderImage(scenes[i], tile.width, tile.height, resolvedObjects()), tile);
            continue;
        }
        // The |A - B| pane: the heat map of A and B rendered at this tile's size, on the scale the
        // window's pane uses (its largest difference, or the Compare window's fixed value).
        if (scenes.size() < 2) continue;
        const DifferenceMap map = differenceOf(renderer_.renderImage(scenes[0], tile.width, tile.height, resolvedObjects()),
                                               instruments_.paneRenderer(1, renderer_)
                                                   .renderImage(scenes[1], tile.width, tile.height, resolvedObjects()));
        Image heat;
        heat.width = tile.width;
        heat.height = tile.height;
        heat.pixels.reserve(map.values.size());
        for (float value : map.values) {
            const double scale = instruments_.differenceScaleFor(map);
            glm::vec3 c = heatColour(scale > 0.0 ? value / scale : 0.0);
            if (scene_.srgb_output) c = {linearFromSrgb(c.x), linearFromSrgb(c.y), linearFromSrgb(c.z)};
            heat.pixels.emplace_back(c, 1.0f);
        }
        pasteTile(shot, heat, tile);
    }
    return shot;
}

void ExplorerApp::takeViewportScreenshot() {
    viewport_screenshot_requested_ = false;
    const int width = view_.screenshot_custom_size ? view_.screenshot_width : viewport_fb_width_;
    const int height = view_.screenshot_custom_size ? view_.screenshot_height : viewport_fb_height_;
    if (width <= 0 || height <= 0) {
        status_message_ = "No screenshot: the viewport is empty";
        return;
    }
    fs::path path;
    try {
        const Image image = instruments_.panes().size() > 1 ? renderSplitScreenshot(width, height)
                                                            : renderer_.renderImage(scene_, width, height, resolvedObjects());
        // Claimed with O_EXCL: a name another process (or an earlier screenshot) took is never reused.
        const fs::path folder = view_.screenshot_folder.empty() ? fs::current_path() : fs::path(view_.screenshot_folder);
        path = claimNumberedFile(folder, "shadelab", ".png");
        writePng(image, path, scene_.srgb_output);
        last_screenshot_ = path.string();
        status_message_ = "Screenshot " + std::to_string(width) + "x" + std::to_string(height) + " written to " + path.string();
        std::cout << "shadelab: screenshot written to " << path.string() << std::endl;
    } catch (const std::exception& e) {
        std::error_code ec;
        if (!path.empty() && fs::file_size(path, ec) == 0) fs::remove(path, ec);  // give the claimed name back
        dialogs_.errors.push_back(std::string("Cannot write the screenshot.\n\n") + e.what());
        status_message_ = std::string("No screenshot: ") + e.what();
    }
}

bool ExplorerApp::writeWindowScreenshot(int fb_width, int fb_height) {
    try {
        const Image image = readBackBuffer(fb_width, fb_height);
        writePng(image, *options_.window_screenshot, false);  // what the window shows, byte for byte
        const float s = fb_scale_;
        std::printf("shadelab: window screenshot written to %s\n", options_.window_screenshot->string().c_str());
        // Machine-readable layout in PNG pixels (top-left origin), for the window tests.
        std::printf("shadelab: layout viewport=%d,%d,%d,%d framebuffer=%dx%d\n", static_cast<int>(viewport_rect_.x * s),
                    static_cast<int>(viewport_rect_.y * s), static_cast<int>(viewport_rect_.z * s),
                    static_cast<int>(viewport_rect_.w * s), fb_width, fb_height);
        std::fflush(stdout);
        return true;
    } catch (const std::exception& e) {
        std::cerr << "shadelab: cannot write the window screenshot: " << e.what() << "\n";
        return false;
    }
}

// ---- the frame -----------------------------------------------------------------------------------

void ExplorerApp::updateWindowTitle() {
    const std::string title = document_.windowTitle(scene_);
    if (title == last_title_) return;
    glfwSetWindowTitle(window_.handle(), title.c_str());
    last_title_ = title;
}

void ExplorerApp::drawMenuBar(PanelRequests& requests, float& menu_height) {
    menu_height = 0.0f;
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Default scene")) requests.new_default_scene = true;
        if (ImGui::MenuItem("Open...", "Ctrl+O")) requests.show_open_dialog = true;
        if (ImGui::BeginMenu("Open recent", !recent_.items().empty())) {
            for (const fs::path& p : recent_.items()) {
                if (ImGui::MenuItem(p.string().c_str())) requests.open_preset = p;
            }
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("Examples (read-only)", !example_presets_.empty())) {
            for (const ListedPreset& p : example_presets_) {
                if (ImGui::MenuItem(p.label.c_str())) requests.open_preset = p.path;
            }
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Save", "Ctrl+S")) requests.save = true;
        if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) requests.show_save_as_dialog = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Screenshot of the viewport", "S")) requests.screenshot = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem(history_.undoLabel().c_str(), "Ctrl+Z", false, history_.canUndo())) runCommand(Command::Undo);
        if (ImGui::MenuItem(history_.redoLabel().c_str(), "Ctrl+Shift+Z", false, history_.canRedo()))
            runCommand(Command::Redo);
        if (ImGui::BeginMenu("History")) {
            // Newest first; the step shown is ticked, a step equal to the saved file is marked.
            const auto& steps = history_.steps();
            for (std::size_t i = steps.size(); i-- > 0;) {
                const std::string text = steps[i].label + (document_.isModified(steps[i].scene) ? "" : "   (saved)") +
                                         "##step" + std::to_string(i);
                if (ImGui::MenuItem(text.c_str(), nullptr, i == history_.current())) showHistoryScene(history_.jumpTo(i));
            }
            ImGui::EndMenu();
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Light markers", "L", &view_.light_markers);
        if (ImGui::MenuItem("Reset camera", "R")) requests.reset_camera = true;
        if (ImGui::MenuItem("Frame selection", "F")) requests.frame_selection = true;
        if (ImGui::MenuItem("Frame scene")) requests.frame_scene = true;
        ImGui::EndMenu();
    }
    instruments_.drawMenu(scene_);
    if (ImGui::BeginMenu("Help")) {
        ImGui::MenuItem("Shortcuts and mouse", "H / F1", &dialogs_.help_visible);
        ImGui::EndMenu();
    }
    const std::string label = document_.label() + (document_.isModified(scene_) ? "  (modified)" : "");
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(label.c_str()).x - ImGui::GetStyle().ItemSpacing.x * 2.0f);
    if (document_.isModified(scene_)) {
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "%s", label.c_str());
    } else {
        ImGui::TextDisabled("%s", label.c_str());
    }
    menu_height = ImGui::GetWindowSize().y;
    ImGui::EndMainMenuBar();
}

void ExplorerApp::drawStatusLine(float height) {
    const ImGuiViewport* main = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(main->Pos.x, main->Pos.y + main->Size.y - height));
    ImGui::SetNextWindowSize(ImVec2(main->Size.x, height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f * ui_scale_, 3.0f * ui_scale_));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBringToFrontOnFocus);
    // Medians: the frame that compiles a new shader variant would dominate a mean for a minute.
    const double frame_ms = median({recent_frame_ms_.begin(), recent_frame_ms_.end()});
    const DrawStats& stats = renderer_.stats();
    ImGui::Text("frame %.2f ms (%.0f fps)  |  scene %.2f ms  |  variant %s  |  %d light(s) drawn, %d culled  |  "
                "%d programs (%d built ahead)  |  %s",
                frame_ms, frame_ms > 0.0 ? 1000.0 / frame_ms : 0.0, median({recent_scene_ms_.begin(), recent_scene_ms_.end()}),
                stats.variant.empty() ? "-" : stats.variant.c_str(), stats.lights_drawn, stats.lights_culled,
                static_cast<int>(stats.programs_compiled), programs_built_ahead_, gl_renderer_.c_str());
    if (!status_message_.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("|  %s", status_message_.c_str());
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
}

void ExplorerApp::drawScene(int fb_width, int fb_height) {
    (void)fb_width;
    const std::vector<PaneRect>& panes = instruments_.panes();
    const PanePixels whole = instruments_.panes().empty()
                                 ? PanePixels{}
                                 : panePixels(PaneRect{viewport_rect_.x, viewport_rect_.y, viewport_rect_.z, viewport_rect_.w},
                                              fb_scale_x_, fb_scale_y_, fb_height);
    viewport_fb_width_ = whole.width;
    viewport_fb_height_ = whole.height;
    viewport_pixels_ = whole;
    if (panes.empty() || whole.width <= 0 || whole.height <= 0) return;
    // The document's own model did not load: nothing to draw until the mesh changes (the frame shows
    // the placeholder instead), and no reload of the same broken file every frame.
    if (model_error_ && !(model_error_->mesh == scene_.objects[0].mesh)) {
        model_error_.reset();
        panel_.mesh_error.clear();
    }
    if (model_error_) return;

    // One draw per pane: scene A alone, A and B, or A in the three shadings (explorer_instruments.h).
    const std::vector<Scene> scenes = instruments_.paneScenes(scene_);
    const Clock::time_point start = Clock::now();
    for (std::size_t i = 0; i < panes.size() && i < scenes.size(); ++i) {
        const PanePixels& p = instruments_.panePixels(static_cast<int>(i));
        if (p.width <= 0 || p.height <= 0) continue;
        // A false-colour picture covers the pane: drawing the shaded scene under it would be wasted.
        if (instruments_.falseColorCovers(i)) continue;
        Renderer& renderer = instruments_.paneRenderer(static_cast<int>(i), renderer_);
        renderer.options().draw_light_markers = view_.light_markers;
        renderer.options().wireframe = instruments_.rendererWireframe();
        try {
            renderer.draw(scenes[i], Viewport{p.x, p.y_bottom, p.width, p.height}, resolvedObjects());
            if (i == 0) last_good_mesh_ = scene_.objects[0].mesh;
        } catch (const std::exception& e) {
            noteMeshRefused(e);  // the preset's own model: placeholder; an edit: reverted
            break;
        }
    }
    glFinish();  // so the time covers llvmpipe's rasterisation, not only the command submission
    const double scene_ms = msSince(start);
    push(recent_scene_ms_, scene_ms);
    all_scene_ms_.push_back(scene_ms);
}

void ExplorerApp::writeLayoutFile() {
    if (!options_.layout_file) return;
    std::string text;
    char line[160];
    std::snprintf(line, sizeof line, "viewport %.1f %.1f %.1f %.1f\n", viewport_rect_.x, viewport_rect_.y,
                  viewport_rect_.z, viewport_rect_.w);
    text += line;
    const std::initializer_list<const WidgetRects*> all_rects{&panel_.widget_rects, &dialogs_.widget_rects,
                                                              &instruments_.widgetRects()};
    for (const WidgetRects* rects : all_rects) {
        for (const auto& [name, r] : *rects) {
            std::snprintf(line, sizeof line, "%s %.1f %.1f %.1f %.1f\n", name.c_str(), r.x, r.y, r.w, r.h);
            text += line;
        }
    }
    std::snprintf(line, sizeof line, "grab_min_size %.1f\n", ImGui::GetStyle().GrabMinSize);
    text += line;
    if (text == last_layout_) return;
    try {
        writeFile(*options_.layout_file, text);
        last_layout_ = text;
    } catch (const std::exception& e) {
        if (layout_error_ != e.what()) std::cerr << "shadelab: --layout-file: " << e.what() << "\n";
        layout_error_ = e.what();
        status_message_ = std::string("Layout file not written: ") + e.what();
    }
}

void ExplorerApp::frame() {
    const Clock::time_point frame_start = Clock::now();
    if (fonts_dirty_) buildFonts();
    const Scene before = scene_;

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    startViewportGestures();

    PanelRequests requests;
    float menu_height = 0.0f;
    drawMenuBar(requests, menu_height);
    const float status_height = ImGui::GetTextLineHeight() + 6.0f * ui_scale_;
    const ImGuiViewport* main = ImGui::GetMainViewport();
    const ImVec2 area_min(main->Pos.x, main->Pos.y + menu_height);
    const ImVec2 area_size(main->Size.x, std::max(1.0f, main->Size.y - menu_height - status_height));

    PanelEnvironment env;
    env.document_label = document_.label();
    env.modified = document_.isModified(scene_);
    env.example_presets = example_presets_;
    env.example_objs = examples_.objs;
    env.recent_presets = recent_.items();
    env.viewport_width = viewport_fb_width_;
    env.viewport_height = viewport_fb_height_;
    env.last_screenshot = last_screenshot_;
    float panel_left = area_min.x + area_size.x;
    requests.merge(drawPanel(scene_, panel_, view_, env, area_min, area_size, ui_scale_, panel_left));
    viewport_rect_ = ImVec4(area_min.x, area_min.y, std::max(0.0f, panel_left - area_min.x), area_size.y);
    int fb_width = 0, fb_height = 0;
    glfwGetFramebufferSize(window_.handle(), &fb_width, &fb_height);
    fb_scale_x_ = static_cast<float>(fb_width) / std::max(1.0f, ImGui::GetIO().DisplaySize.x);
    fb_scale_y_ = static_cast<float>(fb_height) / std::max(1.0f, ImGui::GetIO().DisplaySize.y);
    instruments_.layout(PaneRect{viewport_rect_.x, viewport_rect_.y, viewport_rect_.z, viewport_rect_.w}, fb_width,
                        fb_height, fb_scale_x_, fb_scale_y_);
    drawStatusLine(status_height);
    const InstrumentRequests instrument_requests =
        instruments_.drawWindows(scene_, renderer_, resolvedObj(), panel_.selected_light, ui_scale_);
    instruments_.drawOverlays(scene_, resolvedObj(), ui_scale_);
    if (model_error_) {
        panel_.widget_rects["model_error.banner"] =
            drawModelNotLoaded(*model_error_, viewport_rect_, scene_.background, scene_.srgb_output, ui_scale_);
    }

    DialogEnvironment dialog_env;
    dialog_env.document_label = env.document_label;
    dialog_env.has_path = document_.hasPath() && !document_.isReadOnly();  // else "Save" goes through Save as
    dialog_env.example_presets = example_presets_;
    dialog_env.user_presets = user_presets_;
    dialog_env.user_presets_folder = user_presets_dir_;
    dialog_env.recent_presets = recent_.items();
    if (dialogs_.open_requested) {
        refreshPresetLists();  // files saved since (by this explorer or another) show up
        dialog_env.example_presets = example_presets_;
        dialog_env.user_presets = user_presets_;
    }
    const DialogResults results = drawDialogs(dialogs_, dialog_env, ui_scale_);
    ImGui::Render();

    carryOut(requests);
    carryOut(results);
    carryOut(instrument_requests);
    if (viewport_screenshot_requested_) takeViewportScreenshot();
    // Window setup: clear the whole default framebuffer (the panel's side and the menu/status rows).
    glViewport(0, 0, fb_width, fb_height);
    const ImVec4 clear = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(clear.x, clear.y, clear.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawScene(fb_width, fb_height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    recordHistory();
    ++frames_drawn_;
    if (frames_drawn_ == 1) {
        // The start-up probe needs the panes of a drawn frame.
        instruments_.afterFirstFrame(scene_, renderer_, resolvedObj());
        requestFrames(kFramesAfterInput);
    }
    if (options_.window_screenshot && options_.frames > 0 && frames_drawn_ == options_.frames) {
        if (!writeWindowScreenshot(fb_width, fb_height)) exit_status_ = 1;
    }
    glfwSwapBuffers(window_.handle());

    forwardDeferredKeyReleases();
    updateWindowTitle();
    writeLayoutFile();
    persistIniSettings(/*force=*/false);
    if (!(scene_ == before)) requestFrames(2);
    precompile_pending_ = true;  // the scene (and so its neighbours) may have changed
    const double frame_ms = msSince(frame_start);
    push(recent_frame_ms_, frame_ms);
    all_frame_ms_.push_back(frame_ms);
}

void ExplorerApp::precompileWhileIdle() {
    if (model_error_) {  // each try would read the broken model file again
        precompile_pending_ = false;
        return;
    }
    try {
        const PrecompileStats built = renderer_.precompile(scene_, 1, resolvedObjects());
        programs_built_ahead_ += built.compiled;
        precompile_pending_ = built.remaining > 0 && built.compiled > 0;
        if (built.compiled > 0 && !precompile_pending_) requestFrames(1);  // show the count in the status line
    } catch (const std::exception&) {
        // An invalid scene: draw() reports it when the frame is drawn; nothing to build ahead.
        precompile_pending_ = false;
    }
}

int ExplorerApp::run() {
    GLFWwindow* handle = window_.handle();
    const bool scripted = options_.frames > 0;
    requestFrames(kFramesAfterInput);
    while (!glfwWindowShouldClose(handle)) {
        if (scripted || frames_pending_ > 0) {
            glfwPollEvents();
        } else if (precompile_pending_) {
            // Idle, with programs still to build ahead: one per turn, then look at the events again,
            // so input waits at most one compile (~15 ms on llvmpipe). Scripted runs skip this: their
            // frame times would include the compiles.
            glfwPollEvents();
            if (frames_pending_ == 0 && !glfwWindowShouldClose(handle)) precompileWhileIdle();
        } else if (instruments_.watchingShaders()) {
            // Watching shader files: wake a few times a second to look at them (a stat() per file).
            glfwWaitEventsTimeout(std::chrono::duration<double>(ExplorerInstruments::kShaderPollInterval).count());
        } else if (ImGui::GetIO().WantTextInput) {
            glfwWaitEventsTimeout(0.5);  // keep the text cursor blinking, at two frames a second
            requestFrames(1);
        } else {
            glfwWaitEvents();  // idle: sleep until the next event
        }
        if (glfwWindowShouldClose(handle)) break;
        if (instruments_.pollShaders(renderer_)) requestFrames(kFramesAfterInput);
        if (!scripted && frames_pending_ == 0) continue;
        if (frames_pending_ > 0) --frames_pending_;
        frame();
        if (scripted && frames_drawn_ >= options_.frames) break;
    }
    if (scripted) {
        // The first frames compile shader variants; the median is the steady state.
        std::printf("shadelab: %d frames, median frame %.2f ms, median scene draw %.2f ms (%s)\n", frames_drawn_,
                    median(all_frame_ms_), median(all_scene_ms_), gl_renderer_.c_str());
        const std::string probe = instruments_.probeSummary(scene_);
        if (!probe.empty()) std::printf("shadelab: %s\n", probe.c_str());
    }
    return exit_status_;
}

}  // namespace shadelab::app
