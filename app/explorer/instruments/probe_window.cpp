#include "probe_window.h"

#include "shadelab/camera.h"
#include "shadelab/lighting_models.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>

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
    if (images.uv.width == colour.width && images.uv.height == colour.height && images.uv.at(x, y).a > 0.5f) {
        const auto uvAt = [&](int px, int py) { return glm::dvec2(images.uv.at(px, py).x, images.uv.at(px, py).y); };
        // A neighbour counts when it shows the same object with a uv.
        const auto same = [&](int px, int py) {
            return px >= 0 && py >= 0 && px < colour.width && py < colour.height && images.uv.at(px, py).a > 0.5f &&
                   images.polygon.at(px, py).y == id;
        };
        const auto derivative = [&](int dx, int dy) {
            const bool ahead = same(x + dx, y + dy), behind = same(x - dx, y - dy);
            if (ahead && behind) return (uvAt(x + dx, y + dy) - uvAt(x - dx, y - dy)) * 0.5;
            if (ahead) return uvAt(x + dx, y + dy) - uvAt(x, y);
            if (behind) return uvAt(x, y) - uvAt(x - dx, y - dy);
            return glm::dvec2(0.0);
        };
        point.uv = uvAt(x, y);
        point.uv_derivatives.d_dx = derivative(1, 0);
        point.uv_derivatives.d_dy = derivative(0, 1);
    }
    return point;
}

namespace {

// The uv, each map's texel, and each term without and with the maps: the texel's part in the sum.
void textureRows(const ProbeReport& report) {
    const auto uv = [](const glm::dvec2& v) { return "(" + formatProbeNumber(v.x) + ", " + formatProbeNumber(v.y) + ")"; };
    ImGui::Text("uv = %s", uv(*report.uv).c_str());
    if (!ImGui::BeginTable("texels", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
    const auto mapRow = [&](const char* name, const char* id, const std::optional<ProbeMapSample>& m) {
        if (!m) return;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(m->map.path.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("st = %s", uv(m->st).c_str());
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("st = uv·(%s) + (%s), %s, %s", uv(m->map.uv_scale).c_str(), uv(m->map.uv_offset).c_str(),
                              toString(referenceFilter(m->map)), toString(m->map.wrap));
        ImGui::TableNextColumn();
        colourCell(id, m->texel);
    };
    mapRow("D (diffuse texel)", "##D", report.diffuse_map);
    mapRow("S (specular texel)", "##S", report.specular_map);
    ImGui::EndTable();
    const Material& k = report.base_material;
    const Material& t = report.material;
    const auto vec = [](const Vec3& c) {
        return "(" + formatProbeNumber(c.x) + ", " + formatProbeNumber(c.y) + ", " + formatProbeNumber(c.z) + ")";
    };
    if (report.diffuse_map) {
        ImGui::Text("k_a = D∘k_a = D∘%s = %s", vec(k.ambient).c_str(), vec(t.ambient).c_str());
        ImGui::Text("k_d = D∘k_d = D∘%s = %s", vec(k.diffuse).c_str(), vec(t.diffuse).c_str());
    }
    if (report.specular_map)
        ImGui::Text("k_s = S∘k_s = S∘%s = %s", vec(k.specular).c_str(), vec(t.specular).c_str());
    if (!ImGui::BeginTable("texel part", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Borders)) return;
    for (const char* heading : {"term", "without maps", "with maps"}) ImGui::TableSetupColumn(heading);
    ImGui::TableHeadersRow();
    const auto row = [](const char* term, const char* id, const Vec3& without, const Vec3& with) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(term);
        ImGui::TableNextColumn();
        colourCell((std::string(id) + "0").c_str(), without);
        ImGui::TableNextColumn();
        colourCell((std::string(id) + "1").c_str(), with);
    };
    row("ambient", "##ta", report.untextured_ambient, report.ambient);
    row("Σ diffuse", "##td", report.untextured_diffuse, report.diffuse);
    row("Σ specular", "##ts", report.untextured_specular, report.specular);
    ImGui::EndTable();
}

}  // namespace

bool ProbeTool::pick(Renderer& renderer, const Scene& scene, const ResolvedObjs& resolved_obj, int x, int y,
                     int width, int height) {
    error_.clear();
    pixel_lost_.clear();
    resolved_ = resolved_obj;
    map_filter_ = renderer.defaultFilter();
    try {
        const DebugImages images = renderer.renderDebug({scene, resolved_obj}, width, height);
        point_ = probePointAt(images, scene.camera.eye, x, y);
    } catch (const std::exception& e) {
        error_ = e.what();
        point_.reset();
    }
    probed_scene_ = scene;
    gpu_stale_ = false;
    return point_.has_value();
}

ProbeReport ProbeTool::report(const Scene& drawn) const {
    // Maps that name no filter are sampled as the renderer that drew the point samples them.
    const Scene scene = withMapFilterDefault(drawn, map_filter_);
    const ProbePoint& p = *point_;
    const std::size_t object = probedObject(scene, p);
    const Material& material = scene.objects[object].material;
    if (!p.uv || (!material.diffuse_map && !material.specular_map))
        return probeAt(scene, p.position, p.normal, p.gpu_color, object);
    if (!maps_of_ || maps_of_->first.diffuse_map != material.diffuse_map ||
        maps_of_->first.specular_map != material.specular_map || maps_of_->second != resolved_.texture_dir) {
        maps_of_ = std::pair{material, resolved_.texture_dir};
        maps_error_.clear();
        try {
            maps_ = loadMaterialMaps(material, resolved_);
        } catch (const std::exception& e) {
            maps_ = MaterialMaps{};
            maps_error_ = e.what();
        }
    }
    ProbeReport report = probeAt(scene, p.position, p.normal, p.gpu_color, object, ProbeUv{*p.uv, &maps_, p.uv_derivatives});
    if (!maps_error_.empty()) report.note = "the maps could not be read (" + maps_error_ + "): lit without them";
    return report;
}

void ProbeTool::clear() {
    point_.reset();
    error_.clear();
    pixel_lost_.clear();
    gpu_stale_ = false;
}

void ProbeTool::refreshGpuColour(const Scene& scene, Renderer& renderer, const ResolvedObjs& resolved_obj) {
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
        const DebugImages images = renderer.renderDebug({scene, resolved_obj}, point_->width, point_->height);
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

void ProbeTool::drawWindow(const Scene& scene, Renderer& renderer, const ResolvedObjs& resolved_obj, bool* open) {
    if (open != nullptr && !*open) return;
    resolved_ = resolved_obj;
    map_filter_ = renderer.defaultFilter();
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

    const ProbeReport report = this->report(scene);
    ImGui::Text("pixel (%d, %d)   p = (%s, %s, %s)", point_->pixel_x, point_->pixel_y,
                formatProbeNumber(report.position.x).c_str(), formatProbeNumber(report.position.y).c_str(),
                formatProbeNumber(report.position.z).c_str());
    ImGui::Text("%s, %s = %s   n·v = %s", info(report.model).name, info(report.model).shininess_symbol, formatProbeNumber(report.material.*info(report.model).parameter).c_str(),
                formatProbeNumber(report.n_dot_v).c_str());
    if (!report.note.empty()) ImGui::TextWrapped("Note: %s", report.note.c_str());
    if (!pixel_lost_.empty()) ImGui::TextWrapped("%s", pixel_lost_.c_str());
    if (report.uv) textureRows(report);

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

}  // namespace shadelab::instruments
