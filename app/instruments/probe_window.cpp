#include "instruments/probe_window.h"

#include "shadelab/camera.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

namespace shadelab::instruments {

namespace {

// One colour per light, repeated after eight; n and v have their own.
ImU32 lightColour(std::size_t index, int alpha = 255) {
    static constexpr std::array<std::array<int, 3>, 8> kPalette{{{255, 200, 60},
                                                                {255, 110, 200},
                                                                {90, 220, 255},
                                                                {140, 255, 120},
                                                                {255, 140, 80},
                                                                {180, 150, 255},
                                                                {255, 255, 140},
                                                                {120, 200, 200}}};
    const auto& c = kPalette[index % kPalette.size()];
    return IM_COL32(c[0], c[1], c[2], alpha);
}
ImU32 normalColour() { return IM_COL32(255, 255, 255, 255); }
ImU32 viewColour() { return IM_COL32(170, 170, 170, 255); }

ImVec4 swatch(const Vec3& c) {
    // The swatch shows the colour as an 8-bit display would (clamped); the numbers beside it are not.
    auto unit = [](double x) { return static_cast<float>(std::clamp(std::isfinite(x) ? x : 0.0, 0.0, 1.0)); };
    return ImVec4(unit(c.x), unit(c.y), unit(c.z), 1.0f);
}

void colourCell(const char* id, const Vec3& c) {
    ImGui::ColorButton(id, swatch(c), ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                       ImVec2(ImGui::GetFontSize(), ImGui::GetFontSize()));
    ImGui::SameLine();
    ImGui::Text("%s %s %s", formatProbeNumber(c.x).c_str(), formatProbeNumber(c.y).c_str(), formatProbeNumber(c.z).c_str());
}

const char* typeName(LightType type) { return toString(type); }

// Projects world points into window coordinates of the viewport rectangle.
struct Projector {
    glm::dmat4 view_projection{1.0};
    ImVec2 min{0, 0}, size{1, 1};

    // False when the point is behind the eye (w <= 0), where no screen position exists.
    bool project(const Vec3& world, ImVec2& out) const {
        const glm::dvec4 clip = view_projection * glm::dvec4(world, 1.0);
        if (!(clip.w > 1e-9)) return false;
        const double x = clip.x / clip.w, y = clip.y / clip.w;
        out = ImVec2(min.x + static_cast<float>((x + 1.0) * 0.5) * size.x,
                     min.y + static_cast<float>((1.0 - y) * 0.5) * size.y);
        return std::isfinite(out.x) && std::isfinite(out.y);
    }
};

void arrow(ImDrawList* list, const Projector& projector, const Vec3& from, const Vec3& direction, double length,
           ImU32 colour, float thickness, const char* label) {
    if (direction == Vec3{0.0}) return;
    ImVec2 a, b;
    if (!projector.project(from, a) || !projector.project(from + direction * length, b)) return;
    list->AddLine(a, b, colour, thickness);
    // Arrow head: two short strokes back from the tip, in screen space.
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float screen_length = std::sqrt(dx * dx + dy * dy);
    if (screen_length > 4.0f) {
        const float ux = dx / screen_length, uy = dy / screen_length;
        const float head = std::min(10.0f, screen_length * 0.3f);
        list->AddLine(b, ImVec2(b.x - head * (ux - 0.5f * uy), b.y - head * (uy + 0.5f * ux)), colour, thickness);
        list->AddLine(b, ImVec2(b.x - head * (ux + 0.5f * uy), b.y - head * (uy - 0.5f * ux)), colour, thickness);
    }
    list->AddText(ImVec2(b.x + 3.0f, b.y - ImGui::GetFontSize() * 0.5f), colour, label);
}

}  // namespace

std::optional<ProbePoint> probePointAt(const DebugImages& images, const Vec3& eye, int x, int y) {
    const Image& colour = images.color;
    if (x < 0 || y < 0 || x >= colour.width || y >= colour.height) return std::nullopt;
    if (images.relative_position.width != colour.width || images.normal.width != colour.width ||
        images.relative_position.height != colour.height || images.normal.height != colour.height)
        return std::nullopt;
    const glm::vec4 c = colour.at(x, y);
    if (!(c.a > 0.5f)) return std::nullopt;  // background: nothing was lit here
    const glm::vec4 relative = images.relative_position.at(x, y);
    const glm::vec4 normal = images.normal.at(x, y);
    ProbePoint point;
    point.pixel_x = x;
    point.pixel_y = y;
    point.width = colour.width;
    point.height = colour.height;
    // The GPU lit in camera-relative float; adding the eye in double recovers its point exactly.
    point.position = eye + Vec3(relative.x, relative.y, relative.z);
    point.normal = Vec3(normal.x, normal.y, normal.z);
    point.gpu_color = Vec3(c.r, c.g, c.b);
    // polygon.y holds the object id + 1 (DebugImages).
    const float id = images.polygon.width == colour.width && images.polygon.height == colour.height
                         ? images.polygon.at(x, y).y
                         : 1.0f;
    point.object = id >= 1.0f ? static_cast<std::size_t>(id) - 1 : 0;
    return point;
}

bool ProbeTool::pick(Renderer& renderer, const Scene& scene, const std::filesystem::path& resolved_obj, int x, int y,
                     int width, int height) {
    error_.clear();
    pixel_lost_.clear();
    try {
        const DebugImages images = renderer.renderDebug(scene, width, height, resolved_obj);
        point_ = probePointAt(images, scene.camera.eye, x, y);
    } catch (const std::exception& e) {
        error_ = e.what();
        point_.reset();
    }
    probed_scene_ = scene;
    gpu_stale_ = false;
    return point_.has_value();
}

void ProbeTool::setPoint(const ProbePoint& point, const Scene& scene_it_came_from) {
    point_ = point;
    probed_scene_ = scene_it_came_from;
    gpu_stale_ = false;
    error_.clear();
    pixel_lost_.clear();
}

void ProbeTool::clear() {
    point_.reset();
    error_.clear();
    pixel_lost_.clear();
    gpu_stale_ = false;
}

void ProbeTool::refreshGpuColour(const Scene& scene, Renderer& renderer, const std::filesystem::path& resolved_obj) {
    if (!point_) return;
    if (scene == probed_scene_) {
        gpu_stale_ = false;
        return;
    }
    gpu_stale_ = true;
    // Re-render only when no widget is held: a drag changes the scene every frame, and a full-size
    // debug render per frame would make the drag stutter on llvmpipe.
    if (ImGui::IsAnyItemActive()) return;
    probed_scene_ = scene;
    try {
        const DebugImages images = renderer.renderDebug(scene, point_->width, point_->height, resolved_obj);
        const auto again = probePointAt(images, scene.camera.eye, point_->pixel_x, point_->pixel_y);
        error_.clear();
        if (again) {
            point_ = again;
            pixel_lost_.clear();
            gpu_stale_ = false;
        } else {
            pixel_lost_ = "the probed pixel shows the background now (the camera or the mesh moved); the numbers are "
                          "for the last point it showed";
        }
    } catch (const std::exception& e) {
        error_ = e.what();
    }
}

void ProbeTool::drawWindow(const Scene& scene, Renderer& renderer, const std::filesystem::path& resolved_obj, bool* open) {
    if (open != nullptr && !*open) return;
    refreshGpuColour(scene, renderer, resolved_obj);

    ImGui::SetNextWindowSize(ImVec2(640, 480), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Probe", open)) {
        ImGui::End();
        return;
    }
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
        ImGui::TextWrapped("Render failed: %s", error_.c_str());
        ImGui::PopStyleColor();
    }
    if (!point_) {
        ImGui::TextWrapped("Click a point on the object in the viewport to probe it. The probe shows n·l, r·v, n·h, "
                           "A(d), the spot factor and the RGB of every term there, from the CPU reference, beside the "
                           "colour the GPU drew.");
        ImGui::End();
        return;
    }

    const ProbeReport report = probeAt(scene, point_->position, point_->normal, point_->gpu_color, probedObject(scene, *point_));
    ImGui::Text("pixel (%d, %d)   p = (%s, %s, %s)", point_->pixel_x, point_->pixel_y,
                formatProbeNumber(report.position.x).c_str(), formatProbeNumber(report.position.y).c_str(),
                formatProbeNumber(report.position.z).c_str());
    ImGui::Text("%s, %s = %s   n·v = %s", report.model == LightingModel::Phong ? "Phong" : "Blinn-Phong",
                report.model == LightingModel::Phong ? "α" : "β", formatProbeNumber(report.material.shininess).c_str(),
                formatProbeNumber(report.n_dot_v).c_str());
    if (!report.note.empty()) ImGui::TextWrapped("Note: %s", report.note.c_str());
    if (!pixel_lost_.empty()) ImGui::TextWrapped("%s", pixel_lost_.c_str());

    // Per light: the dot products, the falloff and the terms.
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit |
                                  ImGuiTableFlags_ScrollX;
    // A scrolling table is a child window; without an explicit height it would take the whole window.
    const float table_height =
        ImGui::GetFrameHeightWithSpacing() * (static_cast<float>(std::min<std::size_t>(report.lights.size(), 8)) + 1.6f);
    if (ImGui::BeginTable("lights", 10, flags, ImVec2(0.0f, table_height))) {
        for (const char* heading : {"light", "n·l", "r·v", "n·h", "d", "A(d)", "spot", "spec", "diffuse", "specular"})
            ImGui::TableSetupColumn(heading);
        ImGui::TableHeadersRow();
        for (const ProbeLight& p : report.lights) {
            ImGui::TableNextRow();
            ImGui::PushID(static_cast<int>(p.index));
            ImGui::TableNextColumn();
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(lightColour(p.index)));
            // Numbered from 1, as the lights panel and the viewport's labels (l1, r1, h1) number them.
            ImGui::Text("%zu %s", p.index + 1, typeName(p.type));
            ImGui::PopStyleColor();
            if (!p.note.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.note.c_str());
            const bool numbers = p.contributes;
            for (double value : {p.n_dot_l, p.r_dot_v, p.n_dot_h}) {
                ImGui::TableNextColumn();
                if (numbers) ImGui::TextUnformatted(formatProbeNumber(value).c_str());
                else ImGui::TextDisabled("-");
            }
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(p.type == LightType::Directional ? "-" : formatProbeNumber(p.distance).c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(formatProbeNumber(p.attenuation).c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(formatProbeNumber(p.spot).c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(formatProbeNumber(p.specular_factor).c_str());
            ImGui::TableNextColumn();
            colourCell("##d", p.diffuse);
            ImGui::TableNextColumn();
            colourCell("##s", p.specular);
            ImGui::PopID();
        }
        ImGui::EndTable();
    }
    for (const ProbeLight& p : report.lights)
        if (!p.note.empty()) ImGui::TextWrapped("light %zu: %s", p.index + 1, p.note.c_str());

    ImGui::Separator();
    // The sum, the GPU's colour and their difference.
    if (ImGui::BeginTable("sum", 2, ImGuiTableFlags_SizingFixedFit)) {
        auto row = [](const char* label, const char* id, const Vec3& c) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(label);
            ImGui::TableNextColumn();
            colourCell(id, c);
        };
        row("ambient I_a∘k_a", "##a", report.global_ambient);
        // Classic OpenGL: each light's own ambient k_a∘a_i/A·spot (in the formula text, per light).
        if (report.convention == Convention::OpenGL) row("Σ per-light ambient", "##pa", report.ambient - report.global_ambient);
        row("Σ diffuse", "##sd", report.diffuse);
        row("Σ specular", "##ss", report.specular);
        row("reference (sum)", "##ref", report.reference);
        row(gpu_stale_ ? "GPU (before the edit)" : "GPU", "##gpu", report.gpu);
        row("|GPU − reference|", "##diff", report.difference);
        ImGui::EndTable();
    }
    ImGui::Text("largest difference: %s", formatProbeNumber(report.max_difference).c_str());
    if (report.shading != ShadingModel::Phong)
        ImGui::TextWrapped("%s shading lights the vertices (or the polygon) and interpolates; the reference lights "
                           "this point, so the difference shows the interpolation error.",
                           report.shading == ShadingModel::Flat ? "Flat" : "Gouraud");

    const std::string text = formatProbe(report);
    if (ImGui::CollapsingHeader("Formula", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::SmallButton("Copy")) ImGui::SetClipboardText(text.c_str());
        ImGui::TextUnformatted(text.c_str());
    }
    if (ImGui::SmallButton("Clear probe")) clear();
    ImGui::End();
}

void ProbeTool::drawVectors(const Scene& scene, ImVec2 viewport_min, ImVec2 viewport_size) const {
    if (!point_ || viewport_size.x < 1.0f || viewport_size.y < 1.0f) return;
    Projector projector;
    try {
        projector.view_projection =
            projectionMatrix(scene.camera, static_cast<double>(viewport_size.x) / viewport_size.y) *
            viewMatrix(scene.camera);
    } catch (const std::exception&) {
        return;  // a degenerate camera draws nothing (the panel reports it)
    }
    projector.min = viewport_min;
    projector.size = viewport_size;

    const ProbeReport report = probeAt(scene, point_->position, point_->normal, point_->gpu_color, probedObject(scene, *point_));
    // Arrows about a tenth of the view's height long at the point, whatever the zoom.
    const double distance = glm::length(report.eye - report.position);
    const double length = 0.35 * distance * std::tan(scene.camera.fov_deg * std::numbers::pi / 360.0);

    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->PushClipRect(viewport_min, ImVec2(viewport_min.x + viewport_size.x, viewport_min.y + viewport_size.y), true);
    ImVec2 at;
    if (projector.project(report.position, at)) list->AddCircleFilled(at, 4.0f, normalColour());
    char label[16];
    for (const ProbeLight& p : report.lights) {
        if (!p.enabled || p.l == Vec3{0.0}) continue;
        const ImU32 colour = lightColour(p.index);
        const ImU32 faint = lightColour(p.index, 150);
        const bool phong = report.model == LightingModel::Phong;
        std::snprintf(label, sizeof label, "l%zu", p.index + 1);
        arrow(list, projector, report.position, p.l, length, colour, 2.5f, label);
        // The vector the current model uses is drawn bold, the other one faint.
        std::snprintf(label, sizeof label, "r%zu", p.index + 1);
        arrow(list, projector, report.position, p.r, length, phong ? colour : faint, phong ? 2.5f : 1.2f, label);
        std::snprintf(label, sizeof label, "h%zu", p.index + 1);
        arrow(list, projector, report.position, p.h, length, phong ? faint : colour, phong ? 1.2f : 2.5f, label);
    }
    arrow(list, projector, report.position, report.n, length, normalColour(), 3.0f, "n");
    arrow(list, projector, report.position, report.v, length * 0.8, viewColour(), 2.0f, "v");
    list->PopClipRect();
}

}  // namespace shadelab::instruments
