// texture_slots.cpp — the panel's texture slots (texture_slots.h).
#include "texture_slots.h"

#include "imgui_compat.h"
#include "imgui_texture.h"
#include "texture_slot_edits.h"
#include "widgets.h"

#include "shadelab/srgb.h"
#include "shadelab/texture_sampler.h"

#include <imgui_stdlib.h>

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace shadelab::app {

namespace {
constexpr int kThumbnailTexels = 64;  // the largest side of a thumbnail
}  // namespace

struct TextureThumbnail {
    ImGuiTexture texture;
    std::string error;  // the file could not be read (it changed since the map was set)
};

struct TextureSlotInput {
    std::string path;      // the Open... dialog's path field
    std::string error;     // the last refusal, until the next successful edit of the slot
    bool open_requested = false;
};

// Kept in PanelState between frames (a shared pointer there, so PanelState stays copyable).
class TextureSlots {
public:
    std::array<TextureSlotInput, 2> inputs;
    std::map<std::string, TextureThumbnail> thumbnails;  // key: encoding + resolved file

    TextureThumbnail& thumbnail(const std::filesystem::path& file, MapSlot slot, const std::string& written) {
        const std::string key = std::string(slotKey(slot)) + ":" + file.string();
        auto found = thumbnails.find(key);
        if (found != thumbnails.end()) return found->second;
        if (thumbnails.size() >= 32) thumbnails.clear();  // a long session's old files
        TextureThumbnail& t = thumbnails[key];
        try {
            TextureImage image = loadTexture(file, slotEncoding(slot), written);
            // Box-filtered as the mip chain is, in linear values, so the thumbnail is the texture's mean.
            while (std::max(image.width, image.height) > kThumbnailTexels && image.width >= 2 && image.height >= 2)
                image = downsampleBox(image);
            const bool srgb = slot == MapSlot::Diffuse;
            std::vector<std::uint8_t> rgba(static_cast<std::size_t>(image.width) * image.height * 4);
            for (int row = 0; row < image.height; ++row) {
                for (int i = 0; i < image.width; ++i) {
                    // Texture rows run bottom to top, ImGui's top to bottom.
                    const glm::vec4& texel = image.at(i, image.height - 1 - row);
                    std::uint8_t* out = &rgba[(static_cast<std::size_t>(row) * image.width + i) * 4];
                    for (int c = 0; c < 3; ++c) out[c] = byteFromLinear(texel[c], srgb);
                    out[3] = 255;
                }
            }
            t.texture.upload(rgba, image.width, image.height);
        } catch (const std::exception& e) {
            t.error = e.what();
        }
        return t;
    }
};

namespace {

const char* slotTitle(MapSlot slot) { return slot == MapSlot::Diffuse ? "Diffuse map" : "Specular map"; }

const char* slotHelp(MapSlot slot) {
    return slot == MapSlot::Diffuse
               ? "A colour texture (sRGB, decoded to linear): its texel D replaces the colour of k_a and k_d,\n"
                 "k_a' = D·k_a, k_d' = D·k_d (the material's k_a and k_d then act as strengths)."
               : "A data texture (linear): its texel S scales k_s per channel, k_s' = S·k_s.";
}

// The Open... dialog of one slot: a path (relative to the document's folder) and the images found there.
// With "same material for all objects" the map reaches every object, so every mesh must take it.
std::string setForObjects(Scene& scene, std::size_t object, MapSlot slot, const std::string& file,
                          const ResolvedObjs& resolved, bool all_objects) {
    if (all_objects) {
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            if (i == object) continue;
            Scene trial = scene;
            if (std::string error = setMapFile(trial, i, slot, file, resolved); !error.empty()) return error;
        }
    }
    return setMapFile(scene, object, slot, file, resolved);
}

void openDialog(Scene& scene, std::size_t object, MapSlot slot, TextureSlotInput& input, const ResolvedObjs& resolved,
                PanelState& state, float ui_scale) {
    const bool all_objects = state.same_material_for_all;
    const std::string title = std::string("Open ") + (slot == MapSlot::Diffuse ? "diffuse" : "specular") + " map";
    if (input.open_requested) {
        ImGui::OpenPopup(title.c_str());
        input.open_requested = false;
    }
    ImGui::SetNextWindowSize(ImVec2(520.0f * ui_scale, 0.0f), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(title.c_str(), nullptr)) return;
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    bool activated = ImGui::InputText("Path", &input.path, ImGuiInputTextFlags_EnterReturnsTrue);
    recordRect(state, "texture.dialog.path");
    const std::string folder = resolved.texture_dir.empty() ? std::string("the working directory")
                                                            : resolved.texture_dir.string();
    ImGui::TextDisabled("PNG or JPEG, relative to %s", folder.c_str());
    const std::vector<std::string> files = listTextureFiles(resolved.texture_dir);
    const float list_height = std::min(static_cast<float>(files.size() + 1) * ImGui::GetTextLineHeightWithSpacing(),
                                       ImGui::GetMainViewport()->Size.y * 0.5f);
    ImGui::BeginChild("files", ImVec2(0.0f, list_height));
    if (files.empty()) ImGui::TextDisabled("(no image files next to the document)");
    for (const std::string& file : files) {
        if (ImGui::Selectable(file.c_str(), input.path == file, ImGuiSelectableFlags_AllowDoubleClick)) {
            input.path = file;
            if (ImGui::IsMouseDoubleClicked(0)) activated = true;
        }
    }
    ImGui::EndChild();
    if (!input.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, refusedColour());
        ImGui::TextWrapped("%s", input.error.c_str());
        ImGui::PopStyleColor();
        recordRect(state, "texture.dialog.refusal");
    }
    ImGui::Separator();
    ImGui::BeginDisabled(input.path.empty());
    if (ImGui::Button("Open") || (activated && !input.path.empty())) {
        input.error = setForObjects(scene, object, slot, input.path, resolved, all_objects);
        if (input.error.empty()) ImGui::CloseCurrentPopup();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || imgui_compat::keyPressed(ImGuiKey_Escape)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

template <typename Enum, std::size_t N>
bool enumCombo(const char* label, Enum& value, const std::array<Enum, N>& values) {
    bool changed = false;
    if (ImGui::BeginCombo(label, toString(value))) {
        for (Enum v : values) {
            if (ImGui::Selectable(toString(v), v == value) && v != value) {
                value = v;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

// The filter, or the renderer's default (a map that names none, saved without one).
bool filterCombo(std::optional<Filter>& filter, Filter default_filter) {
    const std::string default_label = std::string("default (") + toString(default_filter) + ")";
    bool changed = false;
    if (ImGui::BeginCombo("Filter", filter ? toString(*filter) : default_label.c_str())) {
        if (ImGui::Selectable(default_label.c_str(), !filter) && filter) {
            filter.reset();
            changed = true;
        }
        for (Filter f : {Filter::Nearest, Filter::Linear, Filter::Trilinear}) {
            if (ImGui::Selectable(toString(f), filter == f) && filter != f) {
                filter = f;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

void mapOptions(TextureMap& map, PanelState& state, Filter default_filter) {
    TextureMap edited = map;
    bool changed = filterCombo(edited.filter, default_filter);
    helpMarker("nearest: GL_NEAREST; linear: GL_LINEAR (bilinear, no mipmaps);\n"
               "trilinear: GL_LINEAR_MIPMAP_LINEAR with anisotropy where the driver has it;\n"
               "default: the renderer's choice, linear on a software rasteriser, else trilinear.");
    changed |= enumCombo("Wrap", edited.wrap, std::array{Wrap::Repeat, Wrap::Clamp, Wrap::Mirror});
    helpMarker("repeat: GL_REPEAT; clamp: GL_CLAMP_TO_EDGE; mirror: GL_MIRRORED_REPEAT.");
    const ImGuiID scale_id = ImGui::GetID("uv_scale");
    const bool scaled = ImGui::DragScalarN("uv_scale", ImGuiDataType_Double, &edited.uv_scale.x, 2, 0.01f, nullptr,
                                           nullptr, "%.3f");
    helpMarker("st = uv · uv_scale + uv_offset, per component; a negative scale flips the image.");
    const ImGuiID offset_id = ImGui::GetID("uv_offset");
    const bool offset = ImGui::DragScalarN("uv_offset", ImGuiDataType_Double, &edited.uv_offset.x, 2, 0.01f, nullptr,
                                           nullptr, "%.3f");
    const std::string problem = checkMapOptions(edited);
    // A refused value is shown under the widget that gave it and changes nothing.
    const bool scale_ok = accept(state, scale_id, scaled, scaled ? problem : std::string());
    showRefusal(state, scale_id);
    const bool offset_ok = accept(state, offset_id, offset, offset ? problem : std::string());
    showRefusal(state, offset_id);
    if ((changed || scale_ok || offset_ok) && problem.empty()) map = edited;
}

void slot(Scene& scene, std::size_t object, MapSlot which, PanelState& state, TextureSlots& slots,
          const ResolvedObjs& resolved, Filter default_filter, float ui_scale) {
    TextureSlotInput& input = slots.inputs[which == MapSlot::Diffuse ? 0 : 1];
    std::optional<TextureMap>& map = slotMap(scene.objects[object].material, which);
    ImGui::PushID(slotKey(which));
    const float side = 48.0f * ui_scale;
    const TextureThumbnail* thumb = map ? &slots.thumbnail(resolved.texture(map->path), which, map->path) : nullptr;
    if (thumb && thumb->texture.valid()) {
        ImGui::Image(thumb->texture.imguiId(), ImVec2(side, side));
    } else {
        // An empty frame where the picture would be.
        const ImVec2 at = ImGui::GetCursorScreenPos();
        ImGui::GetWindowDrawList()->AddRect(at, ImVec2(at.x + side, at.y + side), ImGui::GetColorU32(ImGuiCol_Border));
        ImGui::Dummy(ImVec2(side, side));
    }
    recordRect(state, which == MapSlot::Diffuse ? "texture.diffuse.thumbnail" : "texture.specular.thumbnail");
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::TextUnformatted(slotTitle(which));
    helpMarker(slotHelp(which));
    if (map) ImGui::TextUnformatted(map->path.c_str());
    else ImGui::TextDisabled("(none)");
    if (ImGui::SmallButton("Open...")) {
        input.open_requested = true;
        input.error.clear();
        if (map) input.path = map->path;
    }
    recordRect(state, which == MapSlot::Diffuse ? "texture.diffuse.open" : "texture.specular.open");
    ImGui::SameLine();
    ImGui::BeginDisabled(!map);
    if (ImGui::SmallButton("Clear")) {
        clearMap(scene, object, which);
        input.error.clear();
    }
    ImGui::EndDisabled();
    recordRect(state, which == MapSlot::Diffuse ? "texture.diffuse.clear" : "texture.specular.clear");
    ImGui::EndGroup();
    if (thumb && !thumb->error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, refusedColour());
        ImGui::TextWrapped("%s: %s", slotField(object, which).c_str(), thumb->error.c_str());
        ImGui::PopStyleColor();
    }
    if (map) mapOptions(*map, state, default_filter);
    openDialog(scene, object, which, input, resolved, state, ui_scale);
    ImGui::PopID();
}

}  // namespace

void textureSlotsSection(Scene& scene, PanelState& state, const ResolvedObjs& resolved, Filter default_filter,
                         float ui_scale) {
    if (!state.texture_slots) state.texture_slots = std::make_shared<TextureSlots>();
    selectedObject(scene, state);  // brings state.selected_object into range
    const std::size_t object = state.selected_object;
    ImGui::Separator();
    ImGui::TextUnformatted("Texture maps");
    helpMarker("The texel replaces the colour of k_a and k_d (diffuse map) or scales k_s (specular map),\n"
               "at the mesh's uv. Files are relative to the document's folder.");
    for (MapSlot which : {MapSlot::Diffuse, MapSlot::Specular})
        slot(scene, object, which, state, *state.texture_slots, resolved, default_filter, ui_scale);
}

}  // namespace shadelab::app
