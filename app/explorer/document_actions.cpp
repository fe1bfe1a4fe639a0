// The explorer's document actions: opening, saving, the recent list and the settings files. Every
// file written here goes through the core's writer (shadelab/file_writer.h), and every failure is
// shown (an error dialog or the status line), never dropped.
#include "document_actions.h"

#include "copy_link.h"
#include "common/data_dir.h"

#include "explorer_app.h"
#include "platform_files.h"
#include "overlay_geometry.h"
#include "scene_objects.h"
#include "shortcuts.h"

#include "shadelab/file_writer.h"
#include "shadelab/link_loader.h"
#include "shadelab/mesh.h"
#include "shadelab/preset.h"
#include "shadelab/scene_link.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

// ---- the models that did not load ---------------------------------------------------------------

void drawModelErrors(const std::vector<ModelError>& errors, const Scene& scene, const PaneRect& pane, float ui_scale,
                     WidgetRects& rects) {
    if (errors.empty() || pane.w <= 0.0f || pane.h <= 0.0f) return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const float pad = 8.0f * ui_scale;
    const ImU32 red = IM_COL32(230, 60, 50, 255);
    std::optional<ScreenProjector> projector;
    try {
        projector.emplace(scene.camera, pane);
    } catch (const std::exception&) {
        // A degenerate camera places nothing: the markers go to the pane's centre.
    }
    for (const ModelError& error : errors) {
        if (error.object >= scene.objects.size()) continue;
        const std::string label = "Model not loaded: " + error.file.filename().string() +
                                  (error.object_name.empty() ? std::string() : " (" + error.object_name + ")");
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        std::optional<glm::dvec2> at;
        if (projector) at = projector->project(scene.objects[error.object].transform.translate);
        // Kept inside the pane, so an object behind the eye or beside the view is still named.
        const auto inside = [&](double v, float lo, float extent) {
            return std::clamp(static_cast<float>(v), lo + pad, std::max(lo + pad, lo + extent - pad));
        };
        const float cx = at ? inside(at->x, pane.x, pane.w) : pane.x + pane.w * 0.5f;
        const float cy = at ? inside(at->y, pane.y, pane.h) : pane.y + pane.h * 0.5f;
        const float radius = 12.0f * ui_scale;
        draw->AddCircle(ImVec2(cx, cy), radius, red, 0, 2.0f * ui_scale);
        draw->AddLine(ImVec2(cx - radius * 0.7f, cy - radius * 0.7f), ImVec2(cx + radius * 0.7f, cy + radius * 0.7f), red,
                      2.0f * ui_scale);
        const float x = std::clamp(cx - size.x * 0.5f, pane.x + pad, std::max(pane.x + pad, pane.x + pane.w - size.x - pad));
        const float y = std::max(pane.y + pad, std::min(cy + radius + pad, pane.y + pane.h - size.y - pad));
        draw->AddRectFilled(ImVec2(x - pad, y - pad * 0.5f), ImVec2(x + size.x + pad, y + size.y + pad * 0.5f),
                            IM_COL32(0, 0, 0, 170), 3.0f * ui_scale);
        draw->AddText(ImVec2(x, y), IM_COL32(255, 255, 255, 255), label.c_str());
        rects["model_error.marker." + std::to_string(error.object)] =
            WidgetRect{std::min(cx - radius, x - pad), cy - radius, std::max(cx + radius, x + size.x + pad) - std::min(cx - radius, x - pad),
                       y + size.y + pad * 0.5f - (cy - radius)};
    }

    // The banner: every message, wrapped to the pane's width.
    const float margin = 10.0f * ui_scale;
    ImGui::SetNextWindowPos(ImVec2(pane.x + margin, pane.y + margin));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.08f, 0.08f, 0.95f));
    ImGui::Begin("##model_not_loaded", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_AlwaysAutoResize);
    // Window-local wrap position: the banner grows to the pane's width and no further.
    ImGui::PushTextWrapPos(std::max(50.0f, pane.w - 2.0f * margin - ImGui::GetStyle().WindowPadding.x));
    for (const ModelError& error : errors) {
        ImGui::Text("The model of %s could not be loaded; the other objects are drawn. The preset keeps its reference "
                    "to the file, and Save writes it back unchanged:",
                    objectLabel(error.object, error.object_name).c_str());
        ImGui::TextUnformatted(error.message.c_str());
    }
    ImGui::PopTextWrapPos();
    const ImVec2 pos = ImGui::GetWindowPos();
    const ImVec2 window_size = ImGui::GetWindowSize();
    ImGui::End();
    ImGui::PopStyleColor();
    rects["model_error.banner"] = WidgetRect{pos.x, pos.y, window_size.x, window_size.y};
}

// ---- opening -------------------------------------------------------------------------------------

ResolvedObjs ExplorerApp::resolvedObjects() const {
    ResolvedObjs resolved = resolvedObjs(scene_, docs_.document.baseDirectory());
    // The document's models that did not load are left out, so the other objects still draw.
    for (const ModelError& error : docs_.model_errors)
        if (error.stillIn(scene_)) resolved.not_loaded.push_back(error.object);
    return resolved;
}

void ExplorerApp::frame(bool selection) {
    const PanePixels& view = viewport_.pixels;
    const double aspect = view.height > 0 ? static_cast<double>(view.width) / view.height : 1.0;
    std::string error;
    scene_.camera = framedCamera(scene_, resolvedObjects(),
                                 selection ? std::optional<std::size_t>(panel_.selected_object) : std::nullopt, aspect, &error);
    if (!error.empty()) status_.message = "Frame: " + error;
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::openPreset(const fs::path& path, bool discard_changes) {
    if (!discard_changes && docs_.document.isModified(scene_)) {
        docs_.pending_open = path;
        dialogs_.discard_requested = true;
        return;
    }
    try {
        // A missing OBJ does not stop the preset from opening: the scene keeps the reference and the
        // viewport says what is wrong (showModelError), in the words shadelab-render uses.
        const LoadedPreset loaded = loadPreset(path, ObjFileCheck::Report);
        for (const std::string& warning : loaded.warnings) std::cerr << "shadelab: " << path.string() << ": " << warning << "\n";
        useScene(loaded.scene, path);
        status_.message = "Opened " + docs_.document.label();
        if (docs_.document.isReadOnly()) status_.message += ": an example; Save asks where to keep your copy";
        if (!loaded.warnings.empty()) {
            status_.message += " (" + std::to_string(loaded.warnings.size()) + " warning(s): " + loaded.warnings.front() + ")";
        }
        docs_.recent.add(path);
        persistRecent();
        if (!loaded.obj_error.empty()) showModelError(loaded.obj_error);
    } catch (const std::exception& e) {
        dialogs_.errors.push_back(std::string("Cannot open the preset.\n\n") + e.what());
        std::error_code ec;
        if (!fs::exists(path, ec)) {
            docs_.recent.remove(path);
            persistRecent();
        }
    }
}

void ExplorerApp::openLink(const std::string& link) {
    try {
        const LoadedLink loaded = loadLink(link, examplesDir());
        for (const std::string& warning : loaded.warnings) std::cerr << "shadelab: link: " << warning << "\n";
        useScene(withFullFilePaths(loaded.scene, loaded.files), {}, "open a link");
        status_.message = "Opened a link";
    } catch (const std::exception& e) {
        std::cerr << "shadelab: " << e.what() << " (the scene on screen stays)\n";
        dialogs_.errors.push_back(std::string("Cannot open the link.\n\n") + e.what());
    }
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::useScene(const Scene& scene, const fs::path& path, const std::string& label) {
    scene_ = scene;
    docs_.document.reset(scene_, path, isReadOnlyPath(path, docs_.read_only_folders));
    docs_.home_camera = scene_.camera;
    // What an edit that the renderer refuses goes back to: the document's own mesh, even when that
    // one cannot be loaded either (drawScene then shows the placeholder for it).
    docs_.last_good_meshes = meshesOf(scene_);
    docs_.model_errors.clear();
    panel_.resetFor(scene_);
    // An open or a drop asks nothing, so it can be undone like any edit.
    docs_.history.record(scene_, !label.empty() ? label
                            : "open " + (path.empty() ? std::string("default scene") : path.filename().string()));
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::noteMeshRefused(const std::exception& error) {
    const auto* mesh_error = dynamic_cast<const MeshError*>(&error);
    // Which object's mesh the renderer refused: the first that does not build (the renderer's message
    // names the file, not the object); the selection when none is found.
    const std::optional<MeshFailure> failure = mesh_error ? firstMeshFailure(scene_, resolvedObjects()) : std::nullopt;
    const std::size_t i = failure ? failure->object : clampSelection(scene_, panel_.selected_object);
    const Scene& saved = docs_.document.savedScene();
    // The document's own model: a mesh the saved document holds, wherever the object now stands in the
    // list (a move or a duplicate keeps it the document's).
    const bool own = mesh_error != nullptr && std::any_of(saved.objects.begin(), saved.objects.end(), [&](const Object& o) {
        return o.mesh == scene_.objects[i].mesh;
    });
    if (own) {
        // The model the preset itself names (as opened or last saved): a problem with a file, not with
        // an edit. Keep the reference exactly, so the document stays unmodified and Save writes it
        // back; show the error where the model would be.
        showModelError(error.what(), i);
        return;
    }
    // An edit: a path typed into the panel's OBJ field, a dropped OBJ or an added object (or any other
    // refusal of a changed scene). Reverting it loses nothing the user owns, and the Scene then
    // describes what the renderer shows (it kept its mesh).
    const std::string name = scene_.objects[i].name;
    if (i < docs_.last_good_meshes.size()) {
        panel_.mesh_error = "The mesh of " + objectLabel(i, name) + " is not changed: " + error.what();
        scene_.objects[i].mesh = docs_.last_good_meshes[i];
    } else {
        panel_.mesh_error = "The new " + objectLabel(i, name) + " is not added: " + error.what();
        panel_.selected_object = deleteObject(scene_, i);
    }
    status_.message = panel_.mesh_error;
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::showModelError(const std::string& message, std::optional<std::size_t> object) {
    if (!object) {
        const std::optional<MeshFailure> failure = firstMeshFailure(scene_, resolvedObjects());
        object = failure ? failure->object : 0;
    }
    const std::size_t i = std::min(*object, scene_.objects.size() - 1);
    const Object& failed = scene_.objects[i];
    std::erase_if(docs_.model_errors, [&](const ModelError& e) { return e.object == i || !e.stillIn(scene_); });
    std::cerr << "shadelab: " << message << "\n";
    docs_.model_errors.push_back(ModelError{failed.mesh, resolvedObjects().at(i), message, i, failed.name});
    panel_.mesh_error = "The model of " + objectLabel(i, failed.name) + " is not loaded: " + message;
    panel_.open_objects = true;  // the Objects list flags it
    status_.message = panel_.mesh_error;
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::refreshPresetLists() {
    docs_.example_presets = listPresets(docs_.read_only_folders);
    docs_.user_presets = docs_.user_presets_dir.empty() ? std::vector<ListedPreset>{} : listPresets({docs_.user_presets_dir});
}

// ---- saving --------------------------------------------------------------------------------------

bool ExplorerApp::save() {
    if (!docs_.document.hasPath() || docs_.document.isReadOnly()) {
        runCommand(Command::SaveAs);
        if (docs_.document.isReadOnly()) status_.message = docs_.document.path().filename().string() + " is read-only: save a copy";
        return false;
    }
    return saveAs(docs_.document.path());
}

void ExplorerApp::copyLink() {
    const LinkOffer offer = offerLink(scene_, resolvedObjects(), examplesDir(), webSiteUrl());
    if (!offer.url.empty()) {
        glfwSetClipboardString(window_.handle(), offer.url.c_str());
        platform_files::linkCopied(offer.url);
    }
    if (!offer.local_files.empty()) dialogs_.copy_link_refusal = offer.local_files;
    status_.message = offer.status;
}

bool ExplorerApp::saveAs(const fs::path& requested) {
    std::error_code ec;
    const fs::path path = fs::absolute(requested, ec).lexically_normal();
    if (const std::string refusal = saveRefusal(path, docs_.read_only_folders, docs_.user_presets_dir); !refusal.empty()) {
        dialogs_.errors.push_back("Cannot save " + path.string() + ".\n\n" + refusal);
        status_.message = "Not saved: " + refusal;
        std::cerr << "shadelab: not saved: " << refusal << "\n";
        return false;
    }
    if (!docs_.user_presets_dir.empty() && path.parent_path() == docs_.user_presets_dir.lexically_normal()) {
        fs::create_directories(docs_.user_presets_dir, ec);  // the user's presets folder is made on first use
        if (ec) {
            dialogs_.errors.push_back("Cannot save " + path.string() + ".\n\ncannot create " + docs_.user_presets_dir.string() +
                                      ": " + ec.message());
            return false;
        }
    }
    Scene to_save = scene_;
    for (Object& object : to_save.objects)  // relative OBJ paths stay relative to the preset's new folder
        object.mesh = rebaseObjPath(object.mesh, docs_.document.baseDirectory(), path.parent_path());
    try {
        savePreset(to_save, path);
    } catch (const std::exception& e) {
        dialogs_.errors.push_back("Cannot save " + path.string() + ".\n\n" + e.what());
        status_.message = std::string("Not saved: ") + e.what();
        std::cerr << "shadelab: not saved: " << e.what() << "\n";
        return false;
    }
    platform_files::fileWritten(path);
    scene_ = to_save;
    docs_.document.markSaved(scene_, path);
    docs_.last_good_meshes = meshesOf(scene_);
    docs_.recent.add(path);
    persistRecent();
    refreshPresetLists();
    status_.message = "Saved " + path.string();
    std::cout << "shadelab: saved " << path.string() << std::endl;
    return true;
}

void ExplorerApp::loadDisplaySettings() {
    if (docs_.config_dir.empty()) return;
    // Read by explorer_main.cpp before the window opened (its size and the instruments come from it).
    for (const std::string& warning : options_.display.warnings) std::cerr << "shadelab: " << warning << "\n";
    const DisplaySettings& settings = options_.display.settings;
    glue_.setUserScale(static_cast<float>(settings.ui_scale));
    view_.light_theme = settings.light_theme;
    glue_.setLightTheme(settings.light_theme);
}

void ExplorerApp::persistDisplaySettings() {
    if (docs_.config_dir.empty() || options_.frames > 0) return;
    DisplaySettings settings = options_.display.settings;  // keeps the fields this version does not know
    settings.ui_scale = glue_.userScale();
    settings.light_theme = view_.light_theme;
    settings.window = glue_.windowedPlacement();
    settings.instruments = instruments_.openNames();
    try {
        saveDisplaySettings(docs_.config_dir / "display.json", settings, options_.display);
    } catch (const std::exception& e) {
        std::cerr << "shadelab: display settings not saved: " << e.what() << "\n";
    }
}

void ExplorerApp::persistRecent() {
    if (docs_.config_dir.empty()) return;
    try {
        docs_.recent.save(docs_.config_dir / "recent.json");
    } catch (const std::exception& e) {
        status_.message = std::string("Recent files not saved: ") + e.what();
        std::cerr << "shadelab: " << status_.message << "\n";
    }
}

// ---- ImGui's settings (imgui.ini) ----------------------------------------------------------------

// ImGui is given no file name (io.IniFilename = nullptr), so it never writes one itself: it raises
// io.WantSaveIniSettings instead, and the settings go through the core writer here.
void ExplorerApp::loadIniSettings() {
    if (docs_.ini_path.empty()) return;
    std::error_code ec;
    if (fs::is_regular_file(docs_.ini_path, ec)) ImGui::LoadIniSettingsFromDisk(docs_.ini_path.c_str());
}

void ExplorerApp::persistIniSettings(bool force) {
    ImGuiIO& io = ImGui::GetIO();
    if (docs_.ini_path.empty() || !(force || io.WantSaveIniSettings)) return;
    io.WantSaveIniSettings = false;
    std::size_t size = 0;
    const char* text = ImGui::SaveIniSettingsToMemory(&size);
    try {
        writeFile(docs_.ini_path, std::string_view(text, size));
    } catch (const std::exception& e) {
        // Reported once per kind of failure: the layout is saved again every few seconds while it changes.
        const std::string message = std::string("Window layout not saved: ") + e.what();
        if (message != docs_.ini_error) std::cerr << "shadelab: " << message << "\n";
        docs_.ini_error = message;
        status_.message = message;
    }
}

}  // namespace shadelab::app
