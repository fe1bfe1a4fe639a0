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

namespace shadelab {

struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;
};

// What draw() did, for the status line and the tests.
struct DrawStats {
    std::string variant;             // human-readable key of the program used, e.g. "phong/blinn P1 D1"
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
    Image color;      // shaded colour before any clamp
    Image position;   // world-space position (xyz); alpha = 1 where covered, 0 for background
    Image normal;     // world-space unit normal used for lighting (xyz)
};

struct RenderOptions {
    bool specialize = true;   // false: use the generic program (all features, uniform loops)
    bool cull_lights = true;  // leave out lights that cannot reach the object (issue 4)
};

class Renderer {
public:
    // Shaders come from the sources embedded at build time. `shader_dir`, when set, is a development
    // override: sources are read from there instead (and reloadShadersFromDisk re-reads them).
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
