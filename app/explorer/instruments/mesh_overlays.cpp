#include "mesh_overlays.h"

#include "widgets.h"

#include <algorithm>
#include <cmath>
#include <exception>

namespace shadelab::app {

namespace {

constexpr std::size_t kMaxOverlaySegments = 40000;  // ImDrawList lines per overlay and pane

void drawSegments(ImDrawList* list, const std::vector<ScreenSegment>& segments, ImU32 colour, float thickness) {
    for (const ScreenSegment& s : segments) {
        list->AddLine(ImVec2(static_cast<float>(s.from.x), static_cast<float>(s.from.y)),
                      ImVec2(static_cast<float>(s.to.x), static_cast<float>(s.to.y)), colour, thickness);
    }
}

}  // namespace

void MeshOverlays::drawMenuItems(Scene&) {
    ImGui::MenuItem("Wireframe overlay", "W", &wireframe_);
    ImGui::MenuItem("Normals per vertex (glyphs)", nullptr, &normals_per_vertex_);
    ImGui::MenuItem("Normals per face (glyphs)", nullptr, &normals_per_face_);
}

bool MeshOverlays::runCommand(Command command) {
    if (command != Command::ToggleWireframe) return false;
    wireframe_ = !wireframe_;
    return true;
}

void MeshOverlays::drawSwitches() {
    ImGui::Checkbox("Wireframe (W)", &wireframe_);
    ImGui::SameLine();
    ImGui::Checkbox("Normals: vertex", &normals_per_vertex_);
    ImGui::SameLine();
    ImGui::Checkbox("face", &normals_per_face_);
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorTextColour());
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
    }
}

void MeshOverlays::sceneChanged(const Scene& scene) {
    // Another mesh: the copy is rebuilt when an overlay next needs it, not kept in memory meanwhile.
    if (built_for_ && !(*built_for_ == scene.objects[0].mesh)) {
        built_for_.reset();
        mesh_.reset();
        edges_ = {};
    }
}

void MeshOverlays::drawWindow(InstrumentFrame& frame) {
    if (any()) ensureMesh(frame.scene, frame.obj.at(0));
}

void MeshOverlays::ensureMesh(const Scene& scene, const std::filesystem::path& obj) {
    if (built_for_ && *built_for_ == scene.objects[0].mesh && built_obj_ == obj) return;
    built_for_ = scene.objects[0].mesh;
    built_obj_ = obj;
    try {
        mesh_ = buildMesh(scene.objects[0].mesh, obj);
        edges_ = wireframeEdges(*mesh_);
        error_.clear();
    } catch (const std::exception& e) {
        mesh_.reset();
        edges_ = {};
        error_ = std::string("No wireframe: ") + e.what();
    }
}

void MeshOverlays::drawPane(const PaneView& pane, PaneLayer layer) {
    if (layer != PaneLayer::Lines || pane.scene == nullptr || !any() || !mesh_) return;
    const Scene& s = *pane.scene;
    const ScreenProjector& projector = *pane.projector;
    if (wireframe_ && pane.picture_replaced) {
        const auto segments = visibleWireframe(*mesh_, edges_, s.objects[0].transform, s.camera.eye, projector);
        if (segments.size() <= kMaxOverlaySegments) drawSegments(pane.list, segments, IM_COL32(235, 235, 235, 150), 1.0f);
    }
    const double glyph =
        0.08 * std::max({std::abs(s.objects[0].transform.scale.x), std::abs(s.objects[0].transform.scale.y), std::abs(s.objects[0].transform.scale.z)});
    const auto glyphs = [&](GlyphKind kind, double length, ImU32 colour, float thickness) {
        const auto segments = normalGlyphs(*mesh_, kind, s.objects[0].transform, s.camera.eye, length, projector);
        if (segments.size() <= kMaxOverlaySegments) drawSegments(pane.list, segments, colour, thickness * pane.ui_scale);
    };
    if (normals_per_vertex_) glyphs(GlyphKind::PerVertex, glyph, IM_COL32(120, 220, 255, 220), 1.2f);
    if (normals_per_face_) glyphs(GlyphKind::PerFace, glyph * 1.5, IM_COL32(255, 170, 80, 230), 1.5f);
}

}  // namespace shadelab::app
