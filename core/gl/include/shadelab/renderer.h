// renderer.h — draws a Scene with the OpenGL pipelines. The only entry point the apps need.
//
// Contract:
//  * A GL 4.1+ core context must be current on the calling thread for every call, including the
//    constructor and destructor. The renderer never creates contexts or windows.
//  * draw() renders into the currently bound draw framebuffer, inside `viewport` (pixels, origin at the
//    bottom-left as glViewport), clearing that rectangle to scene.background. It sets all the GL state
//    it needs and restores what an ImGui backend relies on (program, VAO, viewport, scissor, depth test).
//  * Every object of scene.objects is drawn with its own mesh, material, transform and normal matrix;
//    the lights, camera and options are the scene's. Objects whose bounding sphere lies outside the
//    view frustum are left out; each object gets only the lights that can reach it (light culling per
//    object); draws are sorted by program. At most kMaxObjects objects (more throw invalid_argument).
//  * Programs are compiled the first time their variant key is needed and cached; a cache hit never
//    recompiles. Meshes are built once per distinct MeshDesc (and OBJ path) and shared by every object
//    that uses it (a mesh no object used for a while is released); uniforms are uploaded only when
//    their bytes change. precompile() builds the programs the explorer is likely to need
//    next, so an edit does not stall on a compile (docs/performance.md).
//  * A shader that fails to compile (hot reload, see reloadShadersFromDisk) throws nothing from draw():
//    the last good program keeps drawing and lastShaderError() holds the message.
#pragma once

#include "shadelab/image.h"
#include "shadelab/mesh_fit.h"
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
    int lights_drawn = 0;            // lights in the keys after culling, summed over the objects drawn
    int lights_culled = 0;           // ... and left out by culling, summed likewise
    int objects_drawn = 0;
    int objects_culled = 0;          // outside the view frustum
    int program_switches = 0;        // glUseProgram calls of the last surface draw (draws sorted by program)
    bool back_faces_culled = false;  // an object of the last draw skipped back faces (RenderOptions::cull_back_faces)
    bool depth_test_skipped = false; // the last offscreen render skipped the depth buffer (a single convex object)
};

// Per-pixel debug outputs, all linear float, top row first (as Image).
struct DebugImages {
    Image color;      // shaded colour before any clamp; alpha 1 where covered, 0 for background (whose
                      // RGB holds scene.background), as renderImage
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
    // and Phong, of the object's own mesh; y = object id + 1 (the index in scene.objects); 0 for
    // background. Exact in float up to 2^24 ids.
    Image polygon;
    // The interpolated mesh uv (xy, before a map's uv_scale and uv_offset) where a textured object
    // covers the pixel, alpha 1; 0 elsewhere (background and untextured objects).
    Image uv;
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
    bool cull_lights = true;  // leave out lights that cannot reach the object
    // Skip back faces (GL_CULL_FACE) where that cannot change a pixel: per object, a closed,
    // outward-oriented mesh (sphere, icosphere, cube, torus, a closed OBJ) with the eye and the near
    // plane outside its bounding sphere. Planes, open meshes and views from inside stay two-sided. Flat
    // and Gouraud then light one side per vertex instead of two. When a single convex object (sphere,
    // icosphere, cube) is drawn, the offscreen renders (renderImage, renderOffscreen, renderDebug) also
    // skip the depth buffer: front faces of one convex surface never overlap (several objects may).
    // draw() keeps it (the light markers are depth-tested).
    bool cull_back_faces = true;
    bool draw_light_markers = false;  // draw() only: a small disc at each enabled point/spot light
    // draw() only: the mesh's polygon edges (polygonEdges in mesh.h: quad diagonals left out), one
    // pixel wide in `wireframe_color` (linear RGB), depth-tested against the surface, so the edges
    // behind the object stay hidden, also on a concave mesh. The surface is drawn with a polygon offset
    // (glPolygonOffset(1, 1)) while the wireframe is on, so edges on visible faces pass the test.
    bool wireframe = false;
    Vec3 wireframe_color{0.9, 0.9, 0.9};
    // Benchmark floor: every covered pixel gets the constant colour k_d (material.diffuse) instead of
    // its lighting. Everything else is the scene's lit program: the same mesh, vertex stage (flat and
    // Gouraud still light their vertices), varyings, rasterisation, depth test and target; only the
    // fragment's lighting is skipped. What drawing those pixels costs at all (target 3 of docs/performance.md).
    bool constant_color = false;
    // The most samples per lookup for trilinear maps (GL_TEXTURE_MAX_ANISOTROPY, clamped to the driver's
    // maximum; 1 turns anisotropic filtering off). Nearest and linear maps never use it. It costs
    // time on llvmpipe, which filters anisotropically in software (docs/performance.md, target 7).
    float max_anisotropy = 16.0f;
};

// The GLSL of one surface program, for the explorer's live-shader panel: each stage as it was handed to
// the driver (the profile's "#version" prelude, gl_profile.h, the variant's #define block, then the shader files joined
// with #line directives; the n of "#line L n" indexes the file names in order of first use, 0 being the
// define block).
struct ShaderSources {
    std::string variant;   // DrawStats::variant of that program, e.g. "phong/blinn-phong D1 P1 S0 att"
    std::string vertex;
    std::string fragment;
};

// What precompile() did.
struct PrecompileStats {
    int compiled = 0;   // programs built by this call
    int remaining = 0;  // neighbouring programs still not built (call again when idle)
    double ms = 0.0;    // wall time of the call (compile + link + the warm-up draws)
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

    // Draws `view` into the bound framebuffer. Every draw, render and precompile takes a SceneView
    // (mesh_fit.h): the scene, and where its objects' files lie (view.resolved: the absolute OBJ paths
    // of the objects whose mesh is an OBJ file, LoadedPreset::resolved_objs, and the objects whose model
    // does not load, ResolvedObjs::not_loaded, which they leave out); a Scene alone converts to a view
    // whose paths are used as written. Throws MeshError if any other object's mesh cannot be built (the
    // meshes already built are kept).
    void draw(SceneView view, const Viewport& viewport);

    // Renders offscreen into a float target of the given size and reads it back (top row first). The
    // colour is unclamped linear RGB; alpha is coverage: 1 where the surface covers the pixel, 0 for
    // background pixels (whose RGB is scene.background). writePng writes opaque PNGs by default.
    Image renderImage(SceneView view, int width, int height);
    // The same into `into`, whose pixel buffer is reused: nothing is allocated when its capacity already
    // holds width x height (the frames of an animation or a sweep). Throws as renderImage.
    void renderImage(SceneView view, int width, int height, Image& into);
    // The same render as renderImage without the read-back, ending with glFinish: the frame is complete
    // when it returns. For timing (shadelab-bench); the result stays in the renderer's offscreen target.
    // Throws as renderImage.
    void renderOffscreen(SceneView view, int width, int height);
    DebugImages renderDebug(SceneView view, int width, int height);
    // renderImage/renderDebug throw std::invalid_argument for a size outside 1..GL_MAX_RENDERBUFFER_SIZE,
    // more than gl_interface::kMaxLights lights to draw (enabled lights that can contribute; with
    // cull_lights on, only those that can reach the object count, so a scene may hold more far away) or
    // a negative or non-finite shininess (draw() throws for the last two as well), MeshError for a bad
    // mesh, and
    // std::runtime_error (with the file:line message) if a program fails to compile. They never draw
    // light markers, so they match the CPU reference.

    // Runs the flat or Gouraud vertex stage over every vertex of scene.objects[object]'s mesh (flat: of
    // its flat expansion) with transform feedback and returns what it computed, in vertex order: the
    // per-vertex half of the accuracy tests. Throws std::invalid_argument for Phong shading (which has
    // no per-vertex colour) and for an object index out of range.
    std::vector<VertexLighting> captureVertexLighting(SceneView view, std::size_t object = 0);

    // Compiles ahead, so that the explorer never stalls on a compile when the user changes one thing:
    // builds the programs of the keys next to the scene's current key (the other lighting model, the
    // other shading models, one light more or fewer of each kind, the specular term on/off, attenuation
    // on/off, and the generic program), at most `max_programs` per call, nearest first, and draws each
    // once, scissored to nothing (no pixel changes), into the bound draw framebuffer and into
    // renderImage's target when it exists, so that llvmpipe's JIT, which it runs at a program's first
    // draw into a framebuffer of a given format, runs now rather than at the first frame.
    // Call it when idle (e.g. once per frame in which nothing changed); a call that finds everything
    // built costs a few microseconds. Respects options().specialize and cull_lights like draw(). Never
    // throws for a program that fails to build (that key is skipped; draw() reports it when it is used);
    // throws as renderImage for an invalid scene.
    PrecompileStats precompile(SceneView view, int max_programs = 1);

    RenderOptions& options();
    const DrawStats& stats() const;

    // The sources of the program the most recent draw, render or capture used (all three strings empty
    // before the first one). After a successful reloadShadersFromDisk it is that program rebuilt from
    // the new files, which the next draw of the same scene uses; a failed reload changes nothing.
    ShaderSources activeShaderSources() const;

    // Development feature: re-read shaders from the shader_dir given at construction. Returns false and
    // keeps the previous programs if any stage fails; the message is then in lastShaderError().
    bool reloadShadersFromDisk();
    const std::string& lastShaderError() const;

    // Waits until every GL command issued so far on the current context has executed (glFinish): for
    // timing draw() from outside core/, which makes no GL calls of its own.
    static void finish();

    // GL_RENDERER / GL_VERSION of the current context, for the status line.
    static std::string glRendererString();

    // The filter of texture maps that name none (TextureMap::filter empty): defaultFilter (texture_map.h)
    // of the context's GL_RENDERER at construction, Linear on a software rasteriser, else Trilinear.
    // Maps that name a filter keep it.
    Filter defaultFilter() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace shadelab
