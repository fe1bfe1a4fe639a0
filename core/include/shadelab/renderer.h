// renderer.h — draws a Scene with the OpenGL pipelines. The only entry point the apps need.
//
// Contract:
//  * A GL 4.1+ core context must be current on the calling thread for every call, including the
//    constructor and destructor. The renderer never creates contexts or windows.
//  * draw() renders into the currently bound draw framebuffer, inside `viewport` (pixels, origin at the
//    bottom-left as glViewport), clearing that rectangle to scene.background. It sets all the GL state
//    it needs and restores what an ImGui backend relies on (program, VAO, viewport, scissor, depth test).
//  * Programs are compiled the first time their variant key is needed and cached; a cache hit never
//    recompiles. Meshes are rebuilt only when scene.mesh changes; uniforms are uploaded only when the
//    scene's lighting values change.
//  * A shader that fails to compile (hot reload, see reloadShadersFromDisk) throws nothing from draw():
//    the last good program keeps drawing and lastShaderError() holds the message.
#pragma once

#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {

struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;
};

// What draw() did, for the status line and the tests.
struct DrawStats {
    std::string variant;             // human-readable key of the program used, e.g. "phong/blinn-phong D1 P1 S0"
    std::uint64_t programs_compiled = 0;  // total compiles since construction
    std::uint64_t cache_hits = 0;
    double last_compile_ms = 0.0;    // compile + link time of the most recent compile
    std::uint64_t mesh_uploads = 0;
    std::uint64_t uniform_uploads = 0;
    int lights_drawn = 0;            // lights in the key after culling
    int lights_culled = 0;
};

// Per-pixel debug outputs, all linear float, top row first (as Image).
struct DebugImages {
    Image color;      // shaded colour before any clamp (alpha 1; background pixels hold the background)
    // World-space position (xyz); alpha = 1 where covered, 0 for background. The GPU lights in
    // camera-relative space, so this is its float camera-relative position plus the eye, added in
    // double on the CPU and rounded to float once.
    Image position;
    // The same position camera-relative (world - eye): exactly the float position the GPU lit. Use it
    // (plus the eye, in double) for comparisons far from the origin, where `position` has lost the low
    // bits to float rounding (float spacing is 1e-3 at 1e4).
    Image relative_position;
    Image normal;     // world-space unit normal used for lighting (xyz; flipped on back faces); alpha as position
    // x = polygon id + 1 for flat shading (the mesh's triangle_polygon), triangle id + 1 for Gouraud
    // and Phong; 0 for background. Exact in float up to 2^24 ids.
    Image polygon;
};

// One vertex as the flat or Gouraud vertex stage lit it (captureVertexLighting).
struct VertexLighting {
    Vec3 position;  // world-space point lit: the vertex (Gouraud) or its polygon's centroid (flat);
                    // camera-relative float + eye in double, as DebugImages::position
    Vec3 normal;    // world-space unit normal used for the front side
    Vec3 color;     // front-side colour, unclamped
};

struct RenderOptions {
    bool specialize = true;   // false: use the generic program (all features, uniform loops)
    bool cull_lights = true;  // leave out lights that cannot reach the object (issue 4)
    bool draw_light_markers = false;  // draw() only: a small disc at each enabled point/spot light
};

class Renderer {
public:
    // Shaders come from the sources embedded at build time. `shader_dir`, when set, is a development
    // override: sources are read from there instead (and reloadShadersFromDisk re-reads them); a
    // missing file throws std::runtime_error naming it. Programs are compiled lazily, on first use.
    explicit Renderer(std::filesystem::path shader_dir = {});
    ~Renderer();
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws into the bound framebuffer. `resolved_obj` is the absolute OBJ path when the scene's mesh is
    // an OBJ file. Throws MeshError if the mesh cannot be built (the previous mesh is kept).
    void draw(const Scene& scene, const Viewport& viewport, const std::filesystem::path& resolved_obj = {});

    // Renders offscreen into a float target of the given size and reads it back (top row first).
    Image renderImage(const Scene& scene, int width, int height, const std::filesystem::path& resolved_obj = {});
    DebugImages renderDebug(const Scene& scene, int width, int height, const std::filesystem::path& resolved_obj = {});
    // renderImage/renderDebug throw std::invalid_argument for a size outside 1..GL_MAX_RENDERBUFFER_SIZE,
    // more than gl_interface::kMaxLights enabled lights or a negative or non-finite shininess (draw()
    // throws for the last two as well), MeshError for a bad mesh, and
    // std::runtime_error (with the file:line message) if a program fails to compile. They never draw
    // light markers, so they match the CPU reference.

    // Runs the flat or Gouraud vertex stage over every vertex of the scene's mesh (flat: of its flat
    // expansion) with transform feedback and returns what it computed, in vertex order: the
    // per-vertex half of the accuracy tests. Throws std::invalid_argument for Phong shading (which has
    // no per-vertex colour).
    std::vector<VertexLighting> captureVertexLighting(const Scene& scene, const std::filesystem::path& resolved_obj = {});

    RenderOptions& options();
    const DrawStats& stats() const;

    // Development feature: re-read shaders from the shader_dir given at construction. Returns false and
    // keeps the previous programs if any stage fails; the message is then in lastShaderError().
    bool reloadShadersFromDisk();
    const std::string& lastShaderError() const;

    // GL_RENDERER / GL_VERSION of the current context, for the status line.
    static std::string glRendererString();

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace shadelab
