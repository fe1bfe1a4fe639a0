// probe_window.h — the vector probe in the explorer: pick a pixel, see every number of the lighting
// formula there (from the CPU reference, probe.h) beside the GPU's colour of that pixel, and the
// vectors n, v, l, r, h drawn over the viewport, one colour per light.
//
// Contract:
//  * All calls run between ImGui::NewFrame() and ImGui::Render() with the explorer's GL context
//    current (pick and drawWindow render offscreen through the Renderer, which restores the GL state
//    the ImGui backend relies on). Nothing here edits the Scene.
//  * Pixels are framebuffer pixels of the viewport, (0, 0) at its TOP-left, as DebugImages rows are
//    stored; width and height are the viewport's framebuffer size.
//  * The reference numbers follow the scene live, every frame. The GPU colour needs a render: it is
//    re-read (one Renderer::renderDebug of the viewport size) when the scene has changed and no widget
//    is being dragged, so a slider drag stays smooth and the colour catches up when it is released.
//    Until then the window says the GPU colour is from before the edit.
//  * Failures (an invalid scene, a mesh the renderer refuses) are shown in the window, never thrown.
#pragma once

#include "shadelab/probe.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"
#include "shadelab/texture_reference.h"

#include <imgui.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

namespace shadelab::instruments {

// What the GPU drew at one pixel: the point it lit, its normal and its colour.
struct ProbePoint {
    int pixel_x = 0, pixel_y = 0;  // framebuffer pixel, top-left origin
    int width = 0, height = 0;     // size of the image it came from (the viewport)
    Vec3 position{0.0};            // world space (eye + camera-relative position, in double)
    Vec3 normal{0.0};              // world-space unit normal the GPU lit with
    Vec3 gpu_color{0.0};           // the GPU's unclamped linear colour
    std::size_t object = 0;        // index in scene.objects of the object drawn there (the object-id buffer)
    // The mesh uv the GPU interpolated there (DebugImages::uv), for an object with texture maps, and its
    // change to the neighbouring pixels of the same object (for trilinear maps).
    std::optional<glm::dvec2> uv;
    UvDerivatives uv_derivatives;
};

// The probe point at pixel (x, y) of a renderDebug result; nullopt for a background pixel or a pixel
// outside the image. `eye` is the camera eye the images were rendered with (positions are rebuilt in
// double as eye + relative_position, see DebugImages).
std::optional<ProbePoint> probePointAt(const DebugImages& images, const Vec3& eye, int x, int y);

// The point's object, kept inside `scene` (an edit may have removed objects since it was probed).
inline std::size_t probedObject(const Scene& scene, const ProbePoint& point) {
    return point.object < scene.objects.size() ? point.object : 0;
}

class ProbeTool {
public:
    // Renders the scene's debug images at width x height and probes pixel (x, y). Returns false (and
    // keeps no point) when the pixel shows the background; a render failure is kept for the window.
    bool pick(Renderer& renderer, const Scene& scene, const ResolvedObjs& resolved_obj, int x, int y,
              int width, int height);
    void clear();
    bool hasPoint() const { return point_.has_value(); }
    const std::optional<ProbePoint>& point() const { return point_; }

    // The window. Does nothing while *open is false. Re-reads the GPU colour as described above.
    void drawWindow(const Scene& scene, Renderer& renderer, const ResolvedObjs& resolved_obj, bool* open);

    // The probe's report on its point in `scene`: with the point's uv and the material's maps (loaded
    // against the ResolvedObjs of the last pick or window, and kept while the maps stay the same).
    // Requires hasPoint(). A map that cannot be read leaves the maps out; the report's note says why.
    ProbeReport report(const Scene& scene) const;

private:
    void refreshGpuColour(const Scene& scene, Renderer& renderer, const ResolvedObjs& resolved_obj);

    std::optional<ProbePoint> point_;
    Scene probed_scene_;         // the scene the GPU colour was read with
    bool gpu_stale_ = false;     // the scene changed since probed_scene_
    std::string error_;          // the last render failure, shown in the window
    std::string pixel_lost_;     // the probed pixel no longer shows the object (camera or mesh moved)
    ResolvedObjs resolved_;      // of the last pick or window: where map files are found
    Filter map_filter_ = defaultFilter(false);  // that renderer's filter for maps that name none
    // The probed object's loaded maps, for the maps and folder they were loaded from.
    mutable std::optional<std::pair<Material, std::filesystem::path>> maps_of_;
    mutable MaterialMaps maps_;
    mutable std::string maps_error_;
};

}  // namespace shadelab::instruments
