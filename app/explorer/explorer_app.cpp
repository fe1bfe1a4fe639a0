#include "explorer_app.h"

#include "common/data_dir.h"
#include "compare_scenes.h"
#include "difference_map.h"
#include "scene_objects.h"
#include "shortcuts.h"

#include "shadelab/file_writer.h"
#include "shadelab/mesh.h"
#include "shadelab/preset.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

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
      docs_(scene_),
      instruments_(options_.instruments),
      glue_(window_.handle(), *this) {
    instruments_.shaderFolderChanged(startupShaderFolder(options_.instruments));
    docs_.read_only_folders = exampleFolders();
    docs_.examples = findExampleFiles(docs_.read_only_folders);
    docs_.user_presets_dir = userPresetsDirectory();
    refreshPresetLists();
    docs_.document.reset(scene_, preset_path, isReadOnlyPath(preset_path, docs_.read_only_folders));
    docs_.home_camera = scene_.camera;
    docs_.last_good_meshes = meshesOf(scene_);  // an edit the renderer refuses goes back to the preset's own mesh
    panel_.resetFor(scene_);
    view_.presentation = options_.presentation;
    if (options_.touch) glue_.setTouchInput(true);
    view_.screenshot_folder = options_.screenshot_folder.string();
    status_.gl_renderer = Renderer::glRendererString();
    status_.map_filter = defaultFilterText(status_.gl_renderer);

    docs_.config_dir = configDirectory();
    if (!docs_.config_dir.empty()) {
        std::error_code ec;
        fs::create_directories(docs_.config_dir, ec);
        if (ec) {
            std::cerr << "shadelab: cannot create " << docs_.config_dir.string() << " (" << ec.message()
                      << "); settings will not be kept\n";
            docs_.config_dir.clear();
        }
    }
    if (!docs_.config_dir.empty()) {
        if (const std::string warning = docs_.recent.load(docs_.config_dir / "recent.json"); !warning.empty()) {
            std::cerr << "shadelab: " << warning << "\n";
        }
    }
    if (docs_.document.hasPath()) {
        docs_.recent.add(docs_.document.path());
        persistRecent();
    }
    if (!docs_.config_dir.empty()) docs_.ini_path = (docs_.config_dir / "imgui.ini").string();
    loadIniSettings();
    loadDisplaySettings();
    updateWindowTitle();
    instruments_.sceneChanged(scene_);
    if (!obj_error.empty()) showModelError(obj_error);
}

ExplorerApp::~ExplorerApp() {
    persistIniSettings(/*force=*/true);
    persistDisplaySettings();
}

// ---- input ---------------------------------------------------------------------------------------

void ExplorerApp::keyPressed(int key, int action, int mods) {
    const std::optional<Command> command = commandForKey(key, mods);
    if (!command) return;
    // Holding ] or [ keeps stepping the shininess; everything else fires once per press.
    const bool repeatable = *command == Command::ShininessUp || *command == Command::ShininessDown;
    if (action == GLFW_REPEAT && !repeatable) return;
    runCommand(*command);
}

void ExplorerApp::cursorMoved(double x, double y) {
    if (viewport_.camera.gesture() != CameraGesture::None) viewport_.camera.dragTo(x, y, viewport_.rect.z, viewport_.rect.w, scene_.camera);
}

void ExplorerApp::closeRequested() {
    if (options_.frames > 0) return;  // scripted runs never stop to ask
    if (docs_.document.isModified(scene_)) {
        glfwSetWindowShouldClose(window_.handle(), GLFW_FALSE);
        dialogs_.quit_requested = true;
    }
}

void ExplorerApp::filesDropped(const std::vector<fs::path>& paths) {
    for (const fs::path& p : paths) {
        std::string ext = p.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".json") {
            openPreset(p);
        } else if (ext == ".obj") {
            // The selected object shows the model, fitted into the unit sphere and framed.
            MeshDesc& mesh = selectedObject(scene_, panel_).mesh;
            mesh.shape = MeshShape::Obj;
            mesh.obj_path = fs::absolute(p).lexically_normal().string();
            mesh.fit = true;
            panel_.obj_path_input = mesh.obj_path;
            panel_.mesh_error.clear();
            frame(true);
        } else {
            status_.message = "Dropped " + p.filename().string() + ": only .json presets and .obj models open here";
        }
    }
}

void ExplorerApp::startViewportGestures() {
    const ImGuiIO& io = ImGui::GetIO();
    const bool imgui_wants_mouse = io.WantCaptureMouse;  // up to date: called after ImGui::NewFrame()
    if (const auto click = viewport_.click.takeClick()) selectAt((*click)[0], (*click)[1]);
    if (const auto click = viewport_.context_click.takeClick()) viewport_.menu.requested = *click;
    if (const double scroll = glue_.takeScroll(); scroll != 0.0) {
        double x = 0.0, y = 0.0;
        glfwGetCursorPos(window_.handle(), &x, &y);
        if (!imgui_wants_mouse && viewport_.contains(x, y)) CameraControl::zoom(scroll, scene_.camera);
    }
    const std::optional<PendingPress> pending = glue_.takePress();
    if (!pending) return;
    const PendingPress press = *pending;
    // A gesture starts only on the viewport and only when ImGui does not want the mouse (no window
    // hovered, no popup open); once started it follows the cursor anywhere until the release.
    if (press.released || imgui_wants_mouse || !viewport_.contains(press.x, press.y)) {
        // Pressed and released before this frame: a click, unless the probe takes it.
        const bool click = press.released && !imgui_wants_mouse && viewport_.contains(press.x, press.y);
        if (click && press.button == GLFW_MOUSE_BUTTON_LEFT && !instruments_.claimsPress(press.mods)) selectAt(press.x, press.y);
        if (click && press.button == GLFW_MOUSE_BUTTON_RIGHT) viewport_.menu.requested = std::array<double, 2>{press.x, press.y};
        return;
    }
    if (press.button == GLFW_MOUSE_BUTTON_LEFT && instruments_.claimsPress(press.mods)) {
        // An instrument's press (the probe's): what it found becomes the selection the panel edits.
        const ClickPick pick = instruments_.press(press.x, press.y, press.mods, InstrumentContext{scene_, renderer_, resolvedObjects()});
        status_.message = pick.error;
        if (pick.object && *pick.object < scene_.objects.size()) panel_.selected_object = *pick.object;
        return;
    }
    MouseButton which = MouseButton::Left;
    if (press.button == GLFW_MOUSE_BUTTON_RIGHT) which = MouseButton::Right;
    else if (press.button == GLFW_MOUSE_BUTTON_MIDDLE) which = MouseButton::Middle;
    else if (press.button != GLFW_MOUSE_BUTTON_LEFT) return;
    viewport_.camera.beginDrag(which, press.x, press.y, scene_.camera);
    if (which == MouseButton::Left) viewport_.click.pressed(press.x, press.y);  // a click if released where it was pressed
    if (which == MouseButton::Right) viewport_.context_click.pressed(press.x, press.y);
    if (viewport_.camera.gesture() == CameraGesture::None) return;
    glue_.startDrag(press.button);
    // Catch up with the motion that arrived between the press and this frame.
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window_.handle(), &x, &y);
    viewport_.camera.dragTo(x, y, viewport_.rect.z, viewport_.rect.w, scene_.camera);
}

// ---- commands ------------------------------------------------------------------------------------

void ExplorerApp::runCommand(Command command) {
    if (applySceneCommand(command, scene_, MaterialTarget{panel_.selected_object, panel_.same_material_for_all})) return;
    if (instruments_.runCommand(command)) return;
    switch (command) {
    case Command::ToggleLightMarkers: view_.light_markers = !view_.light_markers; break;
    case Command::ResetCamera: scene_.camera = docs_.home_camera; break;
    case Command::FrameSelection: frame(true); break;
    case Command::Screenshot: shots_.requested = true; break;
    case Command::ToggleHelp: dialogs_.help_visible = !dialogs_.help_visible; break;
    case Command::ToggleFullscreen: glue_.toggleFullscreen(); break;
    case Command::TogglePresentation: view_.presentation = !view_.presentation; break;
    case Command::UiScaleUp: glue_.setUserScale(glue_.userScale() * 1.25f); break;
    case Command::UiScaleDown: glue_.setUserScale(glue_.userScale() / 1.25f); break;
    case Command::UiScaleReset: glue_.setUserScale(1.0f); break;
    case Command::Open: dialogs_.open_requested = true; break;
    case Command::Save: save(); break;
    case Command::SaveAs:
        dialogs_.save_as_path = proposedSavePath(docs_.document, docs_.user_presets_dir, docs_.document.baseDirectory()).string();
        dialogs_.save_as_requested = true;
        break;
    case Command::Quit: requestQuit(); break;
    case Command::Undo:
        if (docs_.history.canUndo()) showHistoryScene(docs_.history.undo());
        break;
    case Command::Redo:
        if (docs_.history.canRedo()) showHistoryScene(docs_.history.redo());
        break;
    default: break;
    }
}

void ExplorerApp::showHistoryScene(const Scene& scene) {
    const std::size_t i = clampSelection(scene, panel_.selected_object);  // the object the panel's OBJ field shows
    const bool mesh_changed = i >= scene_.objects.size() || !(scene.objects[i].mesh == scene_.objects[i].mesh);
    scene_ = scene;
    if (mesh_changed) panel_.obj_path_input = scene_.objects[i].mesh.shape == MeshShape::Obj ? scene_.objects[i].mesh.obj_path : std::string();
    panel_.mesh_error.clear();
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::recordHistory() {
    const bool dragging = glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ||
                          glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                          glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    if (ImGui::IsAnyItemActive() || dragging) return;
    docs_.history.record(scene_);
}

void ExplorerApp::requestQuit() {
    if (docs_.document.isModified(scene_) && options_.frames == 0) {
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
        if (docs_.document.isModified(scene_)) {
            docs_.pending_open = fs::path();  // empty path: the default scene
            dialogs_.discard_requested = true;
        } else {
            useScene(defaultScene(), {});
        }
    }
    if (requests.screenshot) shots_.requested = true;
    if (requests.copy_link) copyLink();
    if (requests.reset_camera) scene_.camera = docs_.home_camera;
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
    if (results.discard_confirmed && docs_.pending_open) {
        const fs::path target = *docs_.pending_open;
        docs_.pending_open.reset();
        if (target.empty()) {
            useScene(defaultScene(), {});
        } else {
            openPreset(target, /*discard_changes=*/true);
        }
    }
    if (results.discard_cancelled) docs_.pending_open.reset();
    if (results.download) runCommand(Command::SaveAs);
}

void ExplorerApp::carryOut(const InstrumentRequests& requests) {
    if (requests.open_preset) {
        // Moving through a lecture leaves its previous step without asking: the steps are the
        // lecture's own presets, and a slider touched during the lecture is not work to keep.
        const bool within_lecture = requests.lecture_step && docs_.document.hasPath() &&
                                    docs_.document.path().parent_path() == fs::absolute(*requests.open_preset).parent_path();
        openPreset(*requests.open_preset, within_lecture);
    }
    if (requests.scene_replaced) {
        const Scene started = scene_;
        useScene(started, {}, "start the challenge");
        status_.message = "Challenge started: match the target with the panel's controls";
    }
    if (requests.use_shader_folder) useShaderFolder(*requests.use_shader_folder);
}

void ExplorerApp::useShaderFolder(const fs::path& folder) {
    try {
        Renderer replacement(folder);  // reads every shader file now; a missing one throws
        replacement.options() = renderer_.options();
        renderer_ = std::move(replacement);
        instruments_.shaderFolderChanged(folder);
        status_.message = folder.empty() ? "Shaders: the built-in copies" : "Shaders: watching " + folder.string();
    } catch (const std::exception& e) {
        instruments_.shaderFolderChanged(folder, e.what());
    }
    requestFrames(kFramesAfterInput);
}

// ---- the frame -----------------------------------------------------------------------------------

void ExplorerApp::updateWindowTitle() {
    const std::string title = docs_.document.windowTitle(scene_);
    if (title == status_.last_title) return;
    glfwSetWindowTitle(window_.handle(), title.c_str());
    status_.last_title = title;
}

void ExplorerApp::drawStatusLine(float height) {
    const ImGuiViewport* main = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(main->Pos.x, main->Pos.y + main->Size.y - height));
    ImGui::SetNextWindowSize(ImVec2(main->Size.x, height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f * glue_.uiScale(), 3.0f * glue_.uiScale()));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBringToFrontOnFocus);
    // Medians: the frame that compiles a new shader variant would dominate a mean for a minute.
    const double frame_ms = loop_.frame_ms.recentMedian();
    const DrawStats& stats = renderer_.stats();
    // The encoding the viewport shows is the preset's output encoding (what S and shadelab-render save).
    ImGui::Text("%s  |  frame %.2f ms (%.0f fps)  |  scene %.2f ms  |  variant %s  |  %d light(s) drawn, %d culled  |  "
                "%d programs (%d built ahead)  |  maps: %s  |  %s",
                scene_.srgb_output ? "sRGB display" : "linear display", frame_ms,
                frame_ms > 0.0 ? 1000.0 / frame_ms : 0.0, loop_.scene_ms.recentMedian(),
                stats.variant.empty() ? "-" : stats.variant.c_str(), stats.lights_drawn, stats.lights_culled,
                static_cast<int>(stats.programs_compiled), loop_.programs_built_ahead, status_.map_filter.c_str(),
                status_.gl_renderer.c_str());
    if (!status_.message.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("|  %s", status_.message.c_str());
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
}

void ExplorerApp::drawScene(int fb_height) {
    const std::vector<PaneRect>& panes = instruments_.panes();
    const PanePixels whole = instruments_.panes().empty()
                                 ? PanePixels{}
                                 : panePixels(PaneRect{viewport_.rect.x, viewport_.rect.y, viewport_.rect.z, viewport_.rect.w},
                                              viewport_.fb_scale_x, viewport_.fb_scale_y, fb_height);
    viewport_.pixels = whole;
    if (panes.empty() || whole.width <= 0 || whole.height <= 0) return;
    // A model error ends when its object's mesh changes; until then that object is left out of the draw
    // (resolvedObjects), so the same broken file is not read every frame and the others still draw.
    const std::size_t errors_before = docs_.model_errors.size();
    std::erase_if(docs_.model_errors, [&](const ModelError& e) { return !e.stillIn(scene_); });
    if (errors_before > 0 && docs_.model_errors.empty()) panel_.mesh_error.clear();

    // One draw per pane: scene A alone, A and B, or A in the three shadings (instrument_host.h).
    const std::vector<Scene> scenes = instruments_.paneScenes(scene_);
    const bool wireframe = instruments_.paneRequests().rendererWireframe();
    const Clock::time_point start = Clock::now();
    for (std::size_t i = 0; i < panes.size() && i < scenes.size(); ++i) {
        const PanePixels& p = instruments_.panePixels(static_cast<int>(i));
        if (p.width <= 0 || p.height <= 0) continue;
        // A false-colour picture covers the pane: drawing the shaded scene under it would be wasted.
        if (instruments_.coversPane(i)) continue;
        Renderer& renderer = instruments_.paneRenderer(static_cast<int>(i), renderer_);
        renderer.options().draw_light_markers = view_.light_markers;
        renderer.options().wireframe = wireframe;
        try {
            renderer.draw({scenes[i], resolvedObjects()}, Viewport{p.x, p.y_bottom, p.width, p.height});
            if (i == 0) docs_.last_good_meshes = meshesOf(scene_);
        } catch (const std::exception& e) {
            noteMeshRefused(e);  // the preset's own model: placeholder; an edit: reverted
            break;
        }
    }
    Renderer::finish();  // so the time covers llvmpipe's rasterisation, not only the command submission
    const double scene_ms = msSince(start);
    loop_.scene_ms.add(scene_ms);
}

void ExplorerApp::writeLayoutFile() {
    if (!options_.layout_file) return;
    std::string text;
    char line[160];
    std::snprintf(line, sizeof line, "viewport %.1f %.1f %.1f %.1f\n", viewport_.rect.x, viewport_.rect.y,
                  viewport_.rect.z, viewport_.rect.w);
    text += line;
    const std::initializer_list<const WidgetRects*> all_rects{&panel_.widget_rects, &dialogs_.widget_rects,
                                                              &instruments_.widgetRects(), &slides_.widgetRects(),
                                                              &viewport_.menu.widget_rects};
    for (const WidgetRects* rects : all_rects) {
        for (const auto& [name, r] : *rects) {
            std::snprintf(line, sizeof line, "%s %.1f %.1f %.1f %.1f\n", name.c_str(), r.x, r.y, r.w, r.h);
            text += line;
        }
    }
    std::snprintf(line, sizeof line, "grab_min_size %.1f\n", ImGui::GetStyle().GrabMinSize);
    text += line;
    std::snprintf(line, sizeof line, "text_height %.1f\n", ImGui::GetTextLineHeight());
    text += line;
    if (text == status_.last_layout) return;
    try {
        writeFile(*options_.layout_file, text);
        status_.last_layout = text;
    } catch (const std::exception& e) {
        if (status_.layout_error != e.what()) std::cerr << "shadelab: --layout-file: " << e.what() << "\n";
        status_.layout_error = e.what();
        status_.message = std::string("Layout file not written: ") + e.what();
    }
}

void ExplorerApp::frame() {
    const Clock::time_point frame_start = Clock::now();
    const Scene before = scene_;

    glue_.beginFrame();
    startViewportGestures();

    PanelRequests requests;
    float menu_height = 0.0f;
    // Presentation mode: the scene alone fills the window (the dialogs still open when asked for).
    const bool presenting = view_.presentation;
    if (!presenting) drawMenuBar(requests, menu_height);
    const float status_height = presenting ? 0.0f : ImGui::GetTextLineHeight() + 6.0f * glue_.uiScale();
    const ImGuiViewport* main = ImGui::GetMainViewport();
    const ImVec2 area_min(main->Pos.x, main->Pos.y + menu_height);
    const ImVec2 area_size(main->Size.x, std::max(1.0f, main->Size.y - menu_height - status_height));

    PanelEnvironment env;
    env.document_label = docs_.document.label();
    env.modified = docs_.document.isModified(scene_);
    env.example_presets = docs_.example_presets;
    env.example_objs = docs_.examples.objs;
    env.recent_presets = docs_.recent.items();
    env.viewport_width = viewport_.pixels.width;
    env.viewport_height = viewport_.pixels.height;
    env.last_screenshot = shots_.last_path;
    env.resolved = resolvedObjects();
    env.default_filter = renderer_.defaultFilter();
    float panel_left = area_min.x + area_size.x;
    if (!presenting) requests.merge(drawPanel(scene_, panel_, view_, env, area_min, area_size, glue_.uiScale(), panel_left));
    viewport_.rect = ImVec4(area_min.x, area_min.y, std::max(0.0f, panel_left - area_min.x), area_size.y);
    int fb_width = 0, fb_height = 0;
    glfwGetFramebufferSize(window_.handle(), &fb_width, &fb_height);
    viewport_.fb_scale_x = static_cast<float>(fb_width) / std::max(1.0f, ImGui::GetIO().DisplaySize.x);
    viewport_.fb_scale_y = static_cast<float>(fb_height) / std::max(1.0f, ImGui::GetIO().DisplaySize.y);
    instruments_.layout(PaneRect{viewport_.rect.x, viewport_.rect.y, viewport_.rect.z, viewport_.rect.w}, fb_height,
                        viewport_.fb_scale_x, viewport_.fb_scale_y);
    instruments_.setSelection(Selection{clampSelection(scene_, panel_.selected_object), panel_.same_material_for_all, sceneSettled()});
    if (!presenting) drawStatusLine(status_height);
    const InstrumentRequests instrument_requests =
        instruments_.drawWindows(scene_, renderer_, resolvedObjects(), panel_.selected_light, glue_.uiScale(), presenting);
    if (options_.frames > 0) instruments_.idleWork(InstrumentContext{scene_, renderer_, resolvedObjects()});  // no idle turns
    instruments_.drawOverlays(scene_, glue_.uiScale());
    carryOut(drawViewportMenu(viewport_.menu, scene_, presenting, docs_.history.canUndo(), docs_.history.canRedo()));
    if (panel_.animate_request) slides_.openAnimate(*std::exchange(panel_.animate_request, std::nullopt), scene_);
    slides_.setRecordingFolder(view_.screenshot_folder);
    if (slides_.draw(scene_, docs_.document.baseDirectory(), docs_.document.hasPath() ? docs_.document.path().string() : "untitled",
                     viewport_.pixels.width, viewport_.pixels.height, glue_.uiScale(), presenting)) requestFrames(1);
    if (const auto message = slides_.takeMessage()) status_.message = *message;
    if (!docs_.model_errors.empty() && !instruments_.panes().empty())
        drawModelErrors(docs_.model_errors, scene_, instruments_.panes().front(), glue_.uiScale(), panel_.widget_rects);

    DialogEnvironment dialog_env;
    dialog_env.document_label = env.document_label;
    dialog_env.has_path = docs_.document.hasPath() && !docs_.document.isReadOnly();  // else "Save" goes through Save as
    dialog_env.example_presets = docs_.example_presets;
    dialog_env.user_presets = docs_.user_presets;
    dialog_env.user_presets_folder = docs_.user_presets_dir;
    dialog_env.recent_presets = docs_.recent.items();
    if (dialogs_.open_requested) {
        refreshPresetLists();  // files saved since (by this explorer or another) show up
        dialog_env.example_presets = docs_.example_presets;
        dialog_env.user_presets = docs_.user_presets;
    }
    const DialogResults results = drawDialogs(dialogs_, dialog_env, glue_.uiScale());
    ImGui::Render();

    carryOut(requests);
    carryOut(results);
    carryOut(instrument_requests);
    if (shots_.requested) takeViewportScreenshot();
    // Window setup: clear the whole default framebuffer (the panel's side and the menu/status rows).
    glViewport(0, 0, fb_width, fb_height);
    const ImVec4 clear = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(clear.x, clear.y, clear.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawScene(fb_height);
    slides_.afterSceneDrawn(viewport_.pixels);  // before ImGui draws over the viewport
    glue_.renderDrawData();

    recordHistory();
    ++loop_.frames_drawn;
    if (loop_.frames_drawn == 1) {
        // The start-up probe needs the panes of a drawn frame.
        instruments_.afterFirstFrame(InstrumentContext{scene_, renderer_, resolvedObjects()});
        requestFrames(kFramesAfterInput);
    }
    if (options_.window_screenshot && options_.frames > 0 && loop_.frames_drawn == options_.frames) {
        if (!writeWindowScreenshot(fb_width, fb_height)) loop_.exit_status = 1;
    }
    glfwSwapBuffers(window_.handle());

    glue_.endFrame();
    updateWindowTitle();
    writeLayoutFile();
    persistIniSettings(/*force=*/false);
    if (!(scene_ == before)) {
        instruments_.sceneChanged(scene_);
        requestFrames(2);
    }
    loop_.precompile_pending = true;  // the scene (and so its neighbours) may have changed
    const double frame_ms = msSince(frame_start);
    loop_.frame_ms.add(frame_ms);
}

}  // namespace shadelab::app
