#include "false_color_instrument.h"

#include "term_views.h"
#include "widgets.h"

#include "shadelab/texture_reference.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace shadelab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void FalseColorInstrument::setView(std::optional<FalseColorView> view, std::optional<int> light) {
    view_ = view;
    if (light) light_ = *light;
    choose_light_ = view.has_value() && !light.has_value();
}

bool FalseColorInstrument::coversPane(std::size_t pane) const {
    const std::vector<PanePixels>& pixels = split_.pixels();
    if (!view_ || pane >= panes_.size() || pane >= pixels.size()) return false;
    const Pane& p = panes_[pane];
    return p.error.empty() && p.texture.valid() && p.texture.width() == p.width && p.texture.height() == p.height &&
           p.width == pixels[pane].width && p.height == pixels[pane].height;
}

void FalseColorInstrument::drawMenuItems(Scene& scene) {
    const std::optional<TermView> current = termViewOf(scene.options.terms);
    const std::array<const char*, 4> keys{"4", "5", "6", "7"};
    for (std::size_t i = 0; i < kTermViews.size(); ++i) {
        const std::string text = std::string("Terms: ") + label(kTermViews[i]);
        if (ImGui::MenuItem(text.c_str(), keys[i], current == kTermViews[i])) scene.options.terms = termsFor(kTermViews[i]);
    }
    ImGui::Separator();
    // The false-colour views: a display mode of the panes, not a scene setting (not saved).
    for (FalseColorView view : kFalseColorViews) {
        const std::string text = std::string("False colour: ") + label(view);
        if (ImGui::MenuItem(text.c_str(), falseColorKey(view), view_ == view))
            setView(view_ == view ? std::nullopt : std::optional(view));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", falseColorDescription(view));
    }
    if (scene.lights.size() > 1 && ImGui::BeginMenu("False-colour light")) {
        for (int i = 0; i < static_cast<int>(scene.lights.size()); ++i) {
            if (ImGui::MenuItem(lightChoiceLabel(scene, i).c_str(), nullptr, light_ == i)) {
                light_ = i;
                choose_light_ = false;
            }
        }
        ImGui::EndMenu();
    }
}

bool FalseColorInstrument::runCommand(Command command) {
    const std::optional<FalseColorView> view = falseColorViewFor(command);
    if (!view) return false;
    // The key of the view on screen goes back to the shaded picture.
    setView(view_ == view ? std::nullopt : view);
    return true;
}

void FalseColorInstrument::drawWindow(InstrumentFrame& frame) {
    for (const char* transient : {"falsecolor.window", "falsecolor.light"}) rects_.erase(transient);
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        rects_.erase("falsecolor.image." + std::to_string(i));
        rects_.erase("falsecolor.legend." + std::to_string(i));
    }
    update(frame.scene, frame.main, frame.obj);
    if (!frame.windows_hidden) window(frame.scene, frame.ui_scale);
}

void FalseColorInstrument::drawPane(const PaneView& pane, PaneLayer layer) {
    if (!view_ || pane.scene == nullptr) return;
    if (layer == PaneLayer::Picture) drawPicture(pane);
    if (layer == PaneLayer::Labels && pane.index < panes_.size() && panes_[pane.index].error.empty()) {
        // The scale in the pane's lower right corner (the probe and compare windows keep to the left).
        const PaneRect& r = pane.rect;
        const float pad = 8.0f * pane.ui_scale;
        const float width = std::min(r.w - 2.0f * pad, 360.0f * pane.ui_scale);
        if (width > 40.0f) {
            drawLegend(pane.list, panes_[pane.index].legend, ImVec2(r.x + r.w - pad - width, r.y + r.h - pad), width,
                       pane.ui_scale, "falsecolor.legend." + std::to_string(pane.index));
        }
    }
}

void FalseColorInstrument::loadMaps(Pane& p, const Scene& s, const ResolvedObjs& obj) {
    decltype(p.maps_of) wanted;
    for (const Object& object : s.objects) wanted.emplace_back(object.material.diffuse_map, object.material.specular_map);
    if (wanted == p.maps_of && obj.texture_dir == p.maps_dir && p.maps.size() == wanted.size()) return;
    // Cleared first: a file that cannot be read leaves no half-loaded set behind, and the message
    // (TextureError: the file and the reason) is the pane's error.
    p.maps_of.clear();
    p.maps.clear();
    std::vector<MaterialMaps> loaded;
    for (const Object& object : s.objects) loaded.push_back(loadMaterialMaps(object.material, obj));
    p.maps = std::move(loaded);
    p.maps_of = std::move(wanted);
    p.maps_dir = obj.texture_dir;
}

void FalseColorInstrument::update(const Scene& a, Renderer& main, const ResolvedObjs& obj) {
    if (!view_) {
        // Off: give the images and textures back (a pane's images are five float pictures).
        for (Pane& p : panes_)
            if (p.images_of) p = Pane{};
        return;
    }
    if (choose_light_ || light_ < 0 || static_cast<std::size_t>(light_) >= a.lights.size()) {
        light_ = preferredLight(a, *view_, light_);
        choose_light_ = false;
    }
    const std::vector<Scene> scenes = split_.paneScenes(a);
    const std::vector<PanePixels>& pane_pixels = split_.pixels();
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        Pane& p = panes_[i];
        if (i >= scenes.size() || i >= pane_pixels.size()) {
            if (p.images_of) p = Pane{};  // the pane is gone (or shows |A - B|)
            continue;
        }
        const PanePixels& pixels = pane_pixels[i];
        if (pixels.width <= 0 || pixels.height <= 0) continue;
        // Maps that name no filter are sampled as the renderer that draws the pane samples them.
        const Scene s = withMapFilterDefault(scenes[i], main.defaultFilter());
        // The GPU part: only when the surface the pane shows changed.
        const bool new_images = !p.images_of || !sameSurfaceGeometry(*p.images_of, s) || p.width != pixels.width ||
                                p.height != pixels.height || p.images_obj != obj;
        if (new_images) {
            p.images_of = s;
            p.images_obj = obj;
            p.width = pixels.width;
            p.height = pixels.height;
            try {
                p.images = split_.paneRenderer(static_cast<int>(i), main).renderDebug({s, obj}, pixels.width, pixels.height);
                p.error.clear();
                ++p.gpu_renders;
            } catch (const std::exception& e) {
                p.images = DebugImages{};
                p.error = e.what();
            }
        }
        // The CPU part: whenever anything of the scene, the view or its light changed.
        const int light = usesLight(*view_) ? light_ : -1;
        if (!new_images && p.field_of && *p.field_of == s && p.field_view == *view_ && p.field_light == light) continue;
        p.field_of = s;
        p.field_view = *view_;
        p.field_light = light;
        if (new_images && !p.error.empty()) continue;  // renderDebug refused: its message stays
        if (usesLight(*view_) && s.lights.empty()) {
            p.error = std::string("The ") + label(*view_) + " view needs a light, and the scene has none.";
            continue;
        }
        try {
            const Clock::time_point start = Clock::now();
            if (usesMaps(*view_)) {
                loadMaps(p, s, obj);
                p.field = computeMapFalseColor(s, *view_, p.images.relative_position, p.images.uv, p.images.polygon, p.maps);
            } else {
                p.field = computeFalseColor(s, *view_, light, p.images.relative_position, p.images.normal, s.camera.eye,
                                            &p.images.polygon);
            }
            p.legend = falseColorLegend(s, p.field);
            p.texture.upload(falseColorRgba(p.field), p.field.width, p.field.height);
            p.last_cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            p.error.clear();
            if (!new_images) ++p.cpu_updates;
        } catch (const std::exception& e) {
            p.error = e.what();
        }
    }
}

void FalseColorInstrument::window(const Scene& a, float ui_scale) {
    if (!view_) return;
    const PaneRect& viewport_ = split_.viewport();
    // Small, in the viewport's top right corner, clear of a centred object.
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + viewport_.w - 8.0f * ui_scale, viewport_.y + 8.0f * ui_scale),
                            ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
    bool open = true;
    if (!ImGui::Begin("False colour", &open, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        if (!open) setView(std::nullopt);
        return;
    }
    recordWindow(rects_, "falsecolor.window");
    static constexpr std::array<const char*, 8> kShortNames{"n·l", "1/A(d)", "spot", "normal", "uv", "texture", "D", "F"};
    static_assert(kShortNames.size() == kFalseColorViews.size());
    for (std::size_t k = 0; k < kFalseColorViews.size(); ++k) {
        const FalseColorView view = kFalseColorViews[k];
        if (k > 0) ImGui::SameLine();
        if (ImGui::RadioButton(kShortNames[k], view_ == view) && view_ != view) setView(view);
        if (ImGui::IsItemHovered()) {
            if (*falseColorKey(view) != '\0') ImGui::SetTooltip("%s (key %s)", falseColorDescription(view), falseColorKey(view));
            else ImGui::SetTooltip("%s", falseColorDescription(view));
        }
        recordItem(rects_, (std::string("falsecolor.view.") + toString(view)).c_str());
    }
    if (!usesLight(*view_)) {
        ImGui::TextDisabled("(belongs to no light)");
    } else if (a.lights.empty()) {
        ImGui::TextDisabled("The scene has no lights.");
    } else if (a.lights.size() == 1) {
        ImGui::TextDisabled("%s", lightChoiceLabel(a, 0).c_str());
    } else {
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
        if (ImGui::BeginCombo("Light", lightChoiceLabel(a, light_).c_str())) {
            for (int i = 0; i < static_cast<int>(a.lights.size()); ++i) {
                if (ImGui::Selectable(lightChoiceLabel(a, i).c_str(), light_ == i)) {
                    light_ = i;
                    choose_light_ = false;
                }
            }
            ImGui::EndCombo();
        }
        recordItem(rects_, "falsecolor.light");
    }
    const Pane& first = panes_[0];
    ImGui::TextDisabled("GPU renders %d, CPU-only updates %d (%.0f ms)", first.gpu_renders, first.cpu_updates,
                        first.last_cpu_ms);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("The GPU renders each pixel's position and normal; the values come from the CPU reference.\n"
                          "A light or material edit reuses the images and only recomputes the values.\n"
                          "A display mode: not saved in presets. The probe still reads the scene.");
    }
    if (ImGui::SmallButton("Shaded picture")) setView(std::nullopt);
    ImGui::End();
    if (!open) setView(std::nullopt);
}

void FalseColorInstrument::drawPicture(const PaneView& view) {
    const std::size_t pane = view.index;
    if (pane >= panes_.size()) return;
    ImDrawList* list = view.list;
    const float ui_scale = view.ui_scale;
    const Pane& p = panes_[pane];
    const PaneRect& rect = view.rect;
    if (!p.error.empty()) {
        const float pad = 8.0f * ui_scale;
        const std::string text = "False colour: " + p.error;
        const ImVec2 at(rect.x + pad, rect.y + rect.h - pad - 2.0f * ImGui::GetTextLineHeightWithSpacing());
        list->AddText(nullptr, 0.0f, at, IM_COL32(255, 110, 90, 255), text.c_str(), nullptr, rect.w - 2.0f * pad);
        return;
    }
    if (!p.texture.valid() || p.texture.width() != p.width || p.texture.height() != p.height) return;
    // The texture has the pane's own pixel size, so each false-colour pixel covers the pixel it was
    // computed for.
    list->AddImage(p.texture.imguiId(), ImVec2(rect.x, rect.y), ImVec2(rect.x + rect.w, rect.y + rect.h));
    rects_["falsecolor.image." + std::to_string(pane)] = WidgetRect{rect.x, rect.y, rect.w, rect.h};
}

float FalseColorInstrument::drawLegend(ImDrawList* list, const FalseColorLegend& legend, ImVec2 bottom_left, float width,
                                       float ui_scale, const std::string& bar_rect_name) {
    const float pad = 6.0f * ui_scale;
    const float line = ImGui::GetTextLineHeight();
    const float bar_h = ImGui::GetFontSize() * 0.9f;
    const bool has_bar = legend.bar.size() >= 2;
    const bool has_swatches = !legend.swatches.empty();
    float height = pad + line + 2.0f;
    if (has_bar) height += bar_h + 2.0f + line;
    if (has_swatches) height += std::max(bar_h, line) + 2.0f;
    height += static_cast<float>(legend.lines.size()) * line + pad;
    const ImVec2 min(bottom_left.x, bottom_left.y - height);
    const ImVec2 max(bottom_left.x + width, bottom_left.y);
    list->AddRectFilled(min, max, IM_COL32(0, 0, 0, 185), 3.0f);
    list->PushClipRect(min, max, true);
    const ImU32 text = IM_COL32(235, 235, 235, 255);
    const float inner_w = width - 2.0f * pad;
    float y = min.y + pad;
    list->AddText(ImVec2(min.x + pad, y), text, legend.title.c_str());
    y += line + 2.0f;
    const auto col = [](const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); };
    if (has_bar) {
        drawColourBar(list, ImVec2(min.x + pad, y), inner_w, bar_h, legend.bar);
        rects_[bar_rect_name] = WidgetRect{min.x + pad, y, inner_w, bar_h};
        y += bar_h + 2.0f;
        for (const LegendTick& tick : legend.ticks) {
            const float w = ImGui::CalcTextSize(tick.text.c_str()).x;
            const float at = static_cast<float>(tick.at);
            list->AddText(ImVec2(min.x + pad + at * inner_w - at * w, y), text, tick.text.c_str());
        }
        y += line;
    }
    if (has_swatches) {
        float x = min.x + pad;
        for (const LegendSwatch& swatch : legend.swatches) {
            list->AddRectFilled(ImVec2(x, y), ImVec2(x + bar_h, y + bar_h), col(swatch.colour));
            x += bar_h + 3.0f * ui_scale;
            list->AddText(ImVec2(x, y + 0.5f * (bar_h - line)), text, swatch.text.c_str());
            x += ImGui::CalcTextSize(swatch.text.c_str()).x + 8.0f * ui_scale;
        }
        y += std::max(bar_h, line) + 2.0f;
    }
    for (const std::string& l : legend.lines) {
        list->AddText(ImVec2(min.x + pad, y), IM_COL32(210, 210, 210, 255), l.c_str());
        y += line;
    }
    list->PopClipRect();
    return height;
}
}  // namespace shadelab::app
