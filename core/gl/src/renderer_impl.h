// renderer_impl.h — Renderer::Impl: what a Renderer owns and how one frame is planned and drawn
// (private to core/gl).
//
// Per frame: plan() builds (or reuses) each object's mesh, leaves out the objects outside the view
// frustum, chooses each object's lights (culling against the object's own bound), derives each
// object's variant key and sorts the draws by program; uploadBlocks() packs one Frame, Material and
// Lights block per draw into uniform arrays (sent only when their bytes change); drawPlan() binds each
// draw's range and draws it. Every GL object lives here, so the Renderer is destroyed with the context
// current, as renderer.h requires.
#pragma once

#include "shadelab/renderer.h"

#include "light_culling.h"
#include "mesh_cache.h"
#include "program_cache.h"
#include "render_support.h"
#include "shader_variant.h"
#include "texture_cache.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

struct Renderer::Impl {
    explicit Impl(std::filesystem::path dir)
        : shader_dir(std::move(dir)),
          programs(shader_dir.empty() ? gl::ShaderLibrary::embedded() : gl::ShaderLibrary::fromDirectory(shader_dir)) {}

    std::filesystem::path shader_dir;
    gl::ProgramCache programs;
    RenderOptions options;
    DrawStats stats;
    std::string last_shader_error;
    std::optional<gl::VariantKey> last_key;
    gl::MeshCache meshes;
    gl::TextureCache textures;
    gl::UniformArray frame_blocks, material_blocks, lights_blocks;
    std::optional<gl::RenderTarget> image_target, debug_target;
    std::optional<bool> pack_invert;  // GL_MESA_pack_invert, asked once per renderer (one context)
    // Set by draw() only, for the frame it draws: keyFor gives scenes with sRGB output the encoding
    // variant (VariantKey::encode_srgb), so a window shows what the image writers save.
    bool display_srgb = false;
    // The filter of maps that name none, from the context's GL_RENDERER (Renderer::defaultFilter).
    Filter default_filter = Filter::Trilinear;
    gl::Buffer marker_vertices;
    gl::VertexArray marker_array;
    // Keys precompile() found unbuildable; never retried (draw() reports the error when one is used).
    std::vector<std::uint64_t> failed_precompiles;

    // One object's draw.
    struct Item {
        std::size_t object = 0;
        gl::CachedMesh* mesh = nullptr;
        BoundingSphere world;  // the mesh's bound moved by the object's transform
        gl::LightCulling culling;
        gl::VariantKey key;
        bool cull_faces = false;  // back faces skipped (RenderOptions::cull_back_faces)
        bool mirrors = false;     // det(model) < 0: the winding flips
        GLuint program = 0;       // set by recordStats
        // The maps the program samples (key.diffuse_map / specular_map), with their sampling.
        gl::TextureBinding diffuse_texture;
        gl::TextureBinding specular_texture;
    };
    struct Plan {
        std::vector<Item> items;   // in draw order: sorted by program
        int objects_culled = 0;    // outside the view frustum
        // An offscreen render may skip the depth buffer: a single convex object with its back faces
        // culled, whose front faces never overlap on screen.
        bool depth_skippable = false;
    };

    bool packInvert();
    gl::VariantKey keyFor(const Scene& scene, const Material& material, const gl::LightSelection& lights,
                          bool debug, bool capture, bool back_faces_culled) const;
    // One object's item (no frustum test). Throws as the renderer's entry points document.
    Item planObject(const Scene& scene, std::size_t index, double aspect, const ResolvedObjs& resolved, bool debug,
                    bool capture);
    // Every object in view. `frustum`: leave out the objects whose world bound lies outside the view.
    Plan plan(const Scene& scene, double aspect, const ResolvedObjs& resolved, bool debug, bool frustum = true);
    // Fills the uniform arrays (one block per item).
    void uploadBlocks(const Scene& scene, double aspect, const Plan& plan);
    // Gets every item's program (compiling it on first use; throws ShaderError) and records the stats.
    void recordStats(const Scene& scene, Plan& plan, bool depth_test);
    // Binds item k's program (when it differs from the previous one), blocks and state; after recordStats.
    void useItem(const Scene& scene, const Item& item, std::size_t k, bool depth_test, GLuint& current_program);
    // Draws every item. Throws ShaderError when a program cannot be built.
    void drawPlan(const Scene& scene, const Plan& plan, bool depth_test);
    void drawMarkers(const Scene& scene, double aspect);
    void drawWireframe(const Scene& scene, double aspect, const Plan& plan);
    void bindAndClear(gl::RenderTarget& target, const Scene& scene, bool depth_test);
    // The offscreen renders (renderImage, renderOffscreen, renderDebug) into `target`.
    void renderInto(std::optional<gl::RenderTarget>& target, int color_count, const Scene& scene, int width,
                    int height, const ResolvedObjs& resolved, bool debug);
    PrecompileStats precompile(const Scene& scene, int max_programs, const ResolvedObjs& resolved);
    static void drawMesh(const gl::GpuMesh& gpu);
    static void setSurfaceState(bool cull_back_faces, bool depth_test, bool mirrors);
};

}  // namespace shadelab
