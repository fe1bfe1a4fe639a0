// The explorer's document actions: opening, saving, the recent list and the settings files. Every
// file written here goes through the core's writer (shadelab/file_writer.h), and every failure is
// shown (an error dialog or the status line), never dropped.
#include "document_actions.h"

#include "explorer_app.h"
#include "scene_objects.h"
#include "shortcuts.h"

#include "shadelab/file_writer.h"
#include "shadelab/mesh.h"
#include "shadelab/preset.h"
#include "shadelab/srgb.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

// ---- the model placeholder -----------------------------------------------------------------------

namespace {
float displayValue(double linear, bool srgb) {
    const float c = static_cast<float>(std::clamp(linear, 0.0, 1.0));
    if (!srgb) return c;
    return srgbEncode(c);
}
}  // namespace

WidgetRect drawModelNotLoaded(const ModelError& error, const ImVec4& viewport, const Vec3& background, bool srgb,
                              float ui_scale) {
    if (viewport.z <= 0.0f || viewport.w <= 0.0f) return {};
    const ImVec2 min(viewport.x, viewport.y);
    const ImVec2 max(viewport.x + viewport.z, viewport.y + viewport.w);
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    draw->AddRectFilled(min, max,
                        ImGui::GetColorU32(ImVec4(displayValue(background.x, srgb), displayValue(background.y, srgb),
                                                  displayValue(background.z, srgb), 1.0f)));
    const std::string label = "Model not loaded: " + error.file.filename().string();
    const ImVec2 size = ImGui::CalcTextSize(label.c_str());
    const ImVec2 at(min.x + (viewport.z - size.x) * 0.5f, min.y + (viewport.w - size.y) * 0.5f);
    const float pad = 8.0f * ui_scale;
    draw->AddRectFilled(ImVec2(at.x - pad, at.y - pad), ImVec2(at.x + size.x + pad, at.y + size.y + pad),
                        IM_COL32(0, 0, 0, 170), 3.0f * ui_scale);
    draw->AddText(at, IM_COL32(255, 255, 255, 255), label.c_str());

    // The banner: the full message, wrapped to the viewport's width.
    const float margin = 10.0f * ui_scale;
    ImGui::SetNextWindowPos(ImVec2(min.x + margin, min.y + margin));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.08f, 0.08f, 0.95f));
    ImGui::Begin("##model_not_loaded", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_AlwaysAutoResize);
    // Window-local wrap position: the banner grows to the viewport's width and no further.
    ImGui::PushTextWrapPos(std::max(50.0f, viewport.z - 2.0f * margin - ImGui::GetStyle().WindowPadding.x));
    ImGui::TextUnformatted("The preset's model could not be loaded. The preset keeps its reference to the file, "
                           "and Save writes it back unchanged:");
    ImGui::TextUnformatted(error.message.c_str());
    ImGui::PopTextWrapPos();
    const ImVec2 pos = ImGui::GetWindowPos();
    const ImVec2 window_size = ImGui::GetWindowSize();
    ImGui::End();
    ImGui::PopStyleColor();
    return WidgetRect{pos.x, pos.y, window_size.x, window_size.y};
}

// ---- opening -------------------------------------------------------------------------------------

fs::path ExplorerApp::resolvedObj() const { return resolveObjPath(scene_.objects[0].mesh, document_.baseDirectory()); }

ResolvedObjs ExplorerApp::resolvedObjects() const { return resolvedObjs(scene_, document_.baseDirectory()); }

void ExplorerApp::frame(bool selection) {
    const double aspect = viewport_fb_height_ > 0 ? double(viewport_fb_width_) / viewport_fb_height_ : 1.0;
    std::string error;
    scene_.camera = framedCamera(scene_, resolvedObjects(),
                                 selection ? std::optional<std::size_t>(panel_.selected_object) : std::nullopt, aspect, &error);
    if (!error.empty()) status_message_ = "Frame: " + error;
}

void ExplorerApp::openPreset(const fs::path& path, bool discard_changes) {
    if (!discard_changes && document_.isModified(scene_)) {
        pending_open_ = path;
        dialogs_.discard_requested = true;
        return;
    }
    try {
        // A missing OBJ does not stop the preset from opening: the scene keeps the reference and the
        // viewport says what is wrong (showModelError), in the words shadelab-render uses.
        const LoadedPreset loaded = loadPreset(path, ObjFileCheck::Report);
        for (const std::string& warning : loaded.warnings) std::cerr << "shadelab: " << path.string() << ": " << warning << "\n";
        useScene(loaded.scene, path);
        status_message_ = "Opened " + document_.label();
        if (document_.isReadOnly()) status_message_ += ": an example; Save asks where to keep your copy";
        if (!loaded.warnings.empty()) {
            status_message_ += " (" + std::to_string(loaded.warnings.size()) + " warning(s): " + loaded.warnings.front() + ")";
        }
        recent_.add(path);
        persistRecent();
        if (!loaded.obj_error.empty()) showModelError(loaded.obj_error);
    } catch (const std::exception& e) {
        dialogs_.errors.push_back(std::string("Cannot open the preset.\n\n") + e.what());
        std::error_code ec;
        if (!fs::exists(path, ec)) {
            recent_.remove(path);
            persistRecent();
        }
    }
}

void ExplorerApp::useScene(const Scene& scene, const fs::path& path, const std::string& label) {
    scene_ = scene;
    document_.reset(scene_, path, isReadOnlyPath(path, read_only_folders_));
    home_camera_ = scene_.camera;
    // What an edit that the renderer refuses goes back to: the document's own mesh, even when that
    // one cannot be loaded either (drawScene then shows the placeholder for it).
    last_good_mesh_ = scene_.objects[0].mesh;
    model_error_.reset();
    panel_.resetFor(scene_);
    // An open or a drop asks nothing, so it can be undone like any edit.
    history_.record(scene_, !label.empty() ? label
                            : "open " + (path.empty() ? std::string("default scene") : path.filename().string()));
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::noteMeshRefused(const std::exception& error) {
    const auto* mesh_error = dynamic_cast<const MeshError*>(&error);
    if (mesh_error != nullptr && scene_.objects[0].mesh == document_.savedScene().objects[0].mesh) {
        // The model the preset itself names (as opened or last saved): a problem with a file, not with
        // an edit. Keep the reference exactly, so the document stays unmodified and Save writes it
        // back; show the error where the model would be.
        showModelError(error.what());
        return;
    }
    // An edit: a path typed into the panel's OBJ field or a dropped OBJ (or any other refusal of a
    // changed scene). Reverting it loses nothing the user owns, and the Scene then describes what the
    // renderer shows (it kept its mesh).
    panel_.mesh_error = std::string("Mesh not changed: ") + error.what();
    status_message_ = panel_.mesh_error;
    scene_.objects[0].mesh = last_good_mesh_;
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::showModelError(const std::string& message) {
    if (!model_error_ || !(model_error_->mesh == scene_.objects[0].mesh) || model_error_->message != message) {
        std::cerr << "shadelab: " << message << "\n";
    }
    model_error_ = ModelError{scene_.objects[0].mesh, resolvedObj(), message};
    panel_.mesh_error = "Model not loaded: " + message;
    status_message_ = panel_.mesh_error;
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::refreshPresetLists() {
    example_presets_ = listPresets(read_only_folders_);
    user_presets_ = user_presets_dir_.empty() ? std::vector<ListedPreset>{} : listPresets({user_presets_dir_});
}

// ---- saving --------------------------------------------------------------------------------------

bool ExplorerApp::save() {
    if (!document_.hasPath() || document_.isReadOnly()) {
        runCommand(Command::SaveAs);
        if (document_.isReadOnly()) status_message_ = document_.path().filename().string() + " is read-only: save a copy";
        return false;
    }
    return saveAs(document_.path());
}

bool ExplorerApp::saveAs(const fs::path& requested) {
    std::error_code ec;
    const fs::path path = fs::absolute(requested, ec).lexically_normal();
    if (const std::string refusal = saveRefusal(path, read_only_folders_, user_presets_dir_); !refusal.empty()) {
        dialogs_.errors.push_back("Cannot save " + path.string() + ".\n\n" + refusal);
        status_message_ = "Not saved: " + refusal;
        std::cerr << "shadelab: not saved: " << refusal << "\n";
        return false;
    }
    if (!user_presets_dir_.empty() && path.parent_path() == user_presets_dir_.lexically_normal()) {
        fs::create_directories(user_presets_dir_, ec);  // the user's presets folder is made on first use
        if (ec) {
            dialogs_.errors.push_back("Cannot save " + path.string() + ".\n\ncannot create " + user_presets_dir_.string() +
                                      ": " + ec.message());
            return false;
        }
    }
    Scene to_save = scene_;
    to_save.objects[0].mesh = rebaseObjPath(scene_.objects[0].mesh, document_.baseDirectory(), path.parent_path());
    try {
        savePreset(to_save, path);
    } catch (const std::exception& e) {
        dialogs_.errors.push_back("Cannot save " + path.string() + ".\n\n" + e.what());
        status_message_ = std::string("Not saved: ") + e.what();
        std::cerr << "shadelab: not saved: " << e.what() << "\n";
        return false;
    }
    scene_ = to_save;
    document_.markSaved(scene_, path);
    last_good_mesh_ = scene_.objects[0].mesh;
    recent_.add(path);
    persistRecent();
    refreshPresetLists();
    status_message_ = "Saved " + path.string();
    std::cout << "shadelab: saved " << path.string() << std::endl;
    return true;
}

void ExplorerApp::persistRecent() {
    if (config_dir_.empty()) return;
    try {
        recent_.save(config_dir_ / "recent.json");
    } catch (const std::exception& e) {
        status_message_ = std::string("Recent files not saved: ") + e.what();
        std::cerr << "shadelab: " << status_message_ << "\n";
    }
}

// ---- ImGui's settings (imgui.ini) ----------------------------------------------------------------

// ImGui is given no file name (io.IniFilename = nullptr), so it never writes one itself: it raises
// io.WantSaveIniSettings instead, and the settings go through the core writer here.
void ExplorerApp::loadIniSettings() {
    if (ini_path_.empty()) return;
    std::error_code ec;
    if (fs::is_regular_file(ini_path_, ec)) ImGui::LoadIniSettingsFromDisk(ini_path_.c_str());
}

void ExplorerApp::persistIniSettings(bool force) {
    ImGuiIO& io = ImGui::GetIO();
    if (ini_path_.empty() || !(force || io.WantSaveIniSettings)) return;
    io.WantSaveIniSettings = false;
    std::size_t size = 0;
    const char* text = ImGui::SaveIniSettingsToMemory(&size);
    try {
        writeFile(ini_path_, std::string_view(text, size));
    } catch (const std::exception& e) {
        // Reported once per kind of failure: the layout is saved again every few seconds while it changes.
        const std::string message = std::string("Window layout not saved: ") + e.what();
        if (message != ini_error_) std::cerr << "shadelab: " << message << "\n";
        ini_error_ = message;
        status_message_ = message;
    }
}

}  // namespace shadelab::app
