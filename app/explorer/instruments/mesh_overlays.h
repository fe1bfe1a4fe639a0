// mesh_overlays.h — the mesh overlays: the wireframe (W) and the normal glyphs, per vertex and per
// face, drawn over every scene pane from a CPU copy of the scene's mesh (overlay_geometry.h).
//
// The renderer draws the wireframe itself, depth-tested (rendererWireframe()); only over a
// false-colour picture, which covers the drawn scene, is it drawn here from the front-facing edges.
#pragma once

#include "instrument.h"

#include "shadelab/mesh.h"

#include <filesystem>
#include <optional>
#include <string>

namespace shadelab::app {

class MeshOverlays final : public Instrument {
public:
    const char* name() const override { return "overlays"; }
    int menuGroup() const override { return 2; }
    void drawMenuItems(Scene& scene) override;
    bool runCommand(Command command) override;
    void drawWindow(InstrumentFrame& frame) override;
    void drawPane(const PaneView& pane, PaneLayer layer) override;
    void sceneChanged(const Scene& scene) override;

    void showWireframe() { wireframe_ = true; }
    void showFaceNormals() { normals_per_face_ = true; }
    bool wireframeShown() const { return wireframe_; }
    bool faceNormalsShown() const { return normals_per_face_; }
    // Whether the panes' renderers draw the wireframe: on, and no false-colour picture covers it.
    bool rendererWireframe(bool picture_replaced) const { return wireframe_ && !picture_replaced; }
    // The three switches and the last mesh error (the Compare window shows them).
    void drawSwitches();

private:
    bool any() const { return wireframe_ || normals_per_vertex_ || normals_per_face_; }
    void ensureMesh(const Scene& scene, const std::filesystem::path& obj);

    bool wireframe_ = false;
    bool normals_per_vertex_ = false;
    bool normals_per_face_ = false;
    // The CPU mesh the overlays are drawn from, rebuilt when the scene's mesh changes.
    std::optional<MeshDesc> built_for_;
    std::filesystem::path built_obj_;
    std::optional<MeshData> mesh_;
    WireframeEdges edges_;
    std::string error_;
};

}  // namespace shadelab::app
