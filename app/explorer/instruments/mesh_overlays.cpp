#include "mesh_overlays.h"

#include "widgets.h"

#include "shadelab/mesh_fit.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>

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
    // Meshes no object uses any more are not kept in memory; the rest are found again when next needed.
    std::erase_if(meshes_, [&](const BuiltMesh& built) {
        return std::none_of(scene.objects.begin(), scene.objects.end(), [&](const Object& o) { return o.mesh == built.desc; });
    });
    object_mesh_.clear();
}

void MeshOverlays::drawWindow(InstrumentFrame& frame) {
    if (any()) ensureMeshes({frame.scene, frame.obj});
}

void MeshOverlays::ensureMeshes(SceneView view) {
    const Scene& scene = view.scene;
    object_mesh_.assign(scene.objects.size(), 0);
    error_.clear();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const std::filesystem::path path = object.mesh.shape == MeshShape::Obj ? view.resolved.at(i) : std::filesystem::path{};
        auto found = std::find_if(meshes_.begin(), meshes_.end(),
                                  [&](const BuiltMesh& b) { return b.desc == object.mesh && b.obj == path; });
        if (found == meshes_.end()) {
            BuiltMesh built{object.mesh, path, std::nullopt, {}};
            try {
                built.mesh = buildObjectMesh(object.mesh, path);  // fitted into the unit sphere as drawn
                built.edges = wireframeEdges(*built.mesh);
            } catch (const std::exception& e) {
                built.mesh.reset();
                if (error_.empty()) error_ = "No wireframe for " + object.name + ": " + e.what();
            }
            meshes_.push_back(std::move(built));
            found = std::prev(meshes_.end());
        } else if (!found->mesh && error_.empty()) {
            error_ = "No wireframe for " + object.name + ": its mesh did not build";
        }
        object_mesh_[i] = static_cast<std::size_t>(found - meshes_.begin());
    }
}

void MeshOverlays::drawPane(const PaneView& pane, PaneLayer layer) {
    if (layer != PaneLayer::Lines || pane.scene == nullptr || !any()) return;
    const Scene& s = *pane.scene;
    const ScreenProjector& projector = *pane.projector;
    // The segment limit holds for the whole pane, so a chart of many objects cannot flood the draw list.
    std::size_t drawn = 0;
    const auto draw = [&](const std::vector<ScreenSegment>& segments, ImU32 colour, float thickness) {
        if (drawn + segments.size() > kMaxOverlaySegments) return;
        drawn += segments.size();
        drawSegments(pane.list, segments, colour, thickness);
    };
    for (std::size_t i = 0; i < s.objects.size() && i < object_mesh_.size(); ++i) {
        const BuiltMesh& built = meshes_[object_mesh_[i]];
        if (!built.mesh) continue;
        const Transform& t = s.objects[i].transform;
        if (wireframe_ && pane.picture_replaced)
            draw(visibleWireframe(*built.mesh, built.edges, t, s.camera.eye, projector), IM_COL32(235, 235, 235, 150), 1.0f);
        // Glyphs scale with the object, so a small object's normals do not cover it.
        const double glyph = 0.08 * std::max({std::abs(t.scale.x), std::abs(t.scale.y), std::abs(t.scale.z)});
        if (normals_per_vertex_)
            draw(normalGlyphs(*built.mesh, GlyphKind::PerVertex, t, s.camera.eye, glyph, projector), IM_COL32(120, 220, 255, 220),
                 1.2f * pane.ui_scale);
        if (normals_per_face_)
            draw(normalGlyphs(*built.mesh, GlyphKind::PerFace, t, s.camera.eye, glyph * 1.5, projector), IM_COL32(255, 170, 80, 230),
                 1.5f * pane.ui_scale);
    }
}

}  // namespace shadelab::app
