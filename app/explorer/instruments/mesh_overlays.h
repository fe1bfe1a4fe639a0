// mesh_overlays.h — the mesh overlays: the wireframe (W) and the normal glyphs, per vertex and per
// face, drawn over every scene pane from CPU copies of the scene's meshes (overlay_geometry.h): every
// object with its own mesh and transform.
//
// The renderer draws the wireframe itself, depth-tested (PaneRequests::rendererWireframe,
// instrument.h); only over a false-colour picture, which covers the drawn scene, is it drawn here
// from the front-facing edges.
#pragma once

#include "instrument.h"

#include "shadelab/mesh.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

class MeshOverlays final : public Instrument {
public:
    MeshOverlays() : Instrument("overlays", 2) {}
    void drawMenuItems(Scene& scene) override;
    bool runCommand(Command command) override;
    void drawWindow(InstrumentFrame& frame) override;
    void drawPane(const PaneView& pane, PaneLayer layer) override;
    void sceneChanged(const Scene& scene) override;

    // "wireframe" and "normals" (per face) in InstrumentOptions::open.
    void start(const InstrumentOptions& options) override {
        if (options.opens("wireframe")) wireframe_ = true;
        if (options.opens("normals")) normals_per_face_ = true;
    }
    void appendOpenNames(std::vector<std::string>& names) const override {
        if (wireframe_) names.emplace_back("wireframe");
        if (normals_per_face_) names.emplace_back("normals");
    }
    void shapePanes(PaneRequests& requests) const override { requests.wireframe = wireframe_; }
    // The three switches and the last mesh error (the Compare window shows them).
    void drawSwitches();

private:
    // One CPU mesh, shared by every object with the same description and OBJ file.
    struct BuiltMesh {
        MeshDesc desc;
        std::filesystem::path obj;
        std::optional<MeshData> mesh;  // empty when it failed to build
        WireframeEdges edges;
    };

    bool any() const { return wireframe_ || normals_per_vertex_ || normals_per_face_; }
    // Builds the meshes of the scene's objects that are not built yet (object_mesh_[i] then indexes
    // meshes_ for scene.objects[i]); the first failure is kept in error_, naming the object.
    void ensureMeshes(SceneView view);

    bool wireframe_ = false;
    bool normals_per_vertex_ = false;
    bool normals_per_face_ = false;
    std::vector<BuiltMesh> meshes_;
    std::vector<std::size_t> object_mesh_;
    std::string error_;
};

}  // namespace shadelab::app
