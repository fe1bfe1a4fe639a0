// renderer.cpp — the Renderer of renderer.h: meshes, uniform blocks, programs and targets.
//
// Per call: build (or reuse) the mesh, choose the lights (culling), derive the variant key, get the
// program (compiled once per key), upload the blocks whose bytes changed, draw. Every GL object lives
// in Impl, so the Renderer is destroyed with the context current, as renderer.h requires.
#include "shadelab/renderer.h"

#include "shadelab/gl_api.h"
#include "face_culling.h"
#include "shadelab/gl_objects.h"
#include "light_culling.h"
#include "program_cache.h"
#include "read_back.h"
#include "shader_variant.h"
#include "uniform_blocks.h"
#include "shadelab/gl_interface.h"
#include "shadelab/mesh.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <span>
#include <stdexcept>

namespace shadelab {
namespace {

template <typename T>
std::span<const std::byte> bytesOf(const T& value) {
    return std::as_bytes(std::span<const T>(&value, 1));
}
template <typename T>
std::span<const std::byte> bytesOf(const std::vector<T>& values) {
    return std::as_bytes(std::span<const T>(values));
}

// A vertex of the flat-expanded mesh: every vertex of a polygon carries the polygon's normal,
// centroid and id, so the vertex stage lights the polygon identically at each of them.
struct FlatVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 face_centroid;
    std::uint32_t polygon_id;
};
static_assert(sizeof(FlatVertex) == 40);

struct GpuMesh {
    gl::VertexArray vertex_array;
    gl::Buffer vertices;
    gl::Buffer indices;  // empty for the flat (non-indexed) mesh
    GLsizei vertex_count = 0;
    GLsizei index_count = 0;
};

void enableFloatAttribute(GLuint location, GLsizei stride, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
}

GpuMesh uploadIndexed(const MeshData& mesh) {
    GpuMesh gpu;
    gpu.vertex_array = gl::VertexArray::create();
    glBindVertexArray(gpu.vertex_array.id());
    gpu.vertices = gl::Buffer::create();
    gpu.vertices.setData(GL_ARRAY_BUFFER, bytesOf(mesh.vertices), GL_STATIC_DRAW);
    constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex));
    enableFloatAttribute(gl_interface::kAttribPosition, stride, offsetof(Vertex, position));
    enableFloatAttribute(gl_interface::kAttribNormal, stride, offsetof(Vertex, normal));
    gpu.indices = gl::Buffer::create();
    gpu.indices.setData(GL_ELEMENT_ARRAY_BUFFER, bytesOf(mesh.indices), GL_STATIC_DRAW);  // recorded in the VAO
    glBindVertexArray(0);
    gpu.vertex_count = static_cast<GLsizei>(mesh.vertices.size());
    gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
    return gpu;
}

GpuMesh uploadFlat(const MeshData& mesh) {
    const FlatMesh flat = expandFlat(mesh);
    std::vector<FlatVertex> vertices(flat.mesh.vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        vertices[i] = {flat.mesh.vertices[i].position, flat.mesh.vertices[i].normal, flat.face_centroid[i],
                       flat.mesh.triangle_polygon[i / 3]};
    }
    GpuMesh gpu;
    gpu.vertex_array = gl::VertexArray::create();
    glBindVertexArray(gpu.vertex_array.id());
    gpu.vertices = gl::Buffer::create();
    gpu.vertices.setData(GL_ARRAY_BUFFER, bytesOf(vertices), GL_STATIC_DRAW);
    constexpr auto stride = static_cast<GLsizei>(sizeof(FlatVertex));
    enableFloatAttribute(gl_interface::kAttribPosition, stride, offsetof(FlatVertex, position));
    enableFloatAttribute(gl_interface::kAttribNormal, stride, offsetof(FlatVertex, normal));
    enableFloatAttribute(gl_interface::kAttribFaceCentroid, stride, offsetof(FlatVertex, face_centroid));
    glEnableVertexAttribArray(gl_interface::kAttribPolygonId);
    glVertexAttribIPointer(gl_interface::kAttribPolygonId, 1, GL_UNSIGNED_INT, stride,
                           reinterpret_cast<const void*>(offsetof(FlatVertex, polygon_id)));
    glBindVertexArray(0);
    gpu.vertex_count = static_cast<GLsizei>(vertices.size());
    return gpu;
}

// A uniform buffer that remembers the bytes it holds, so unchanged contents are never re-sent.
class UniformBuffer {
public:
    // Returns true when it uploaded.
    template <typename Block>
    bool update(const Block& block) {
        const auto bytes = bytesOf(block);
        if (!buffer_) {
            buffer_ = gl::Buffer::create();
            buffer_.setData(GL_UNIFORM_BUFFER, bytes, GL_DYNAMIC_DRAW);
        } else if (contents_.size() == bytes.size() && std::memcmp(contents_.data(), bytes.data(), bytes.size()) == 0) {
            return false;
        } else {
            buffer_.setSubData(GL_UNIFORM_BUFFER, 0, bytes);
        }
        contents_.assign(bytes.begin(), bytes.end());
        return true;
    }
    void bind(GLuint binding) const { glBindBufferBase(GL_UNIFORM_BUFFER, binding, buffer_.id()); }

private:
    gl::Buffer buffer_;
    std::vector<std::byte> contents_;
};

// An offscreen float target: one RGBA32F colour texture (four for the debug outputs) plus depth.
struct RenderTarget {
    int width = 0;
    int height = 0;
    int color_count = 0;
    gl::Framebuffer framebuffer;
    std::array<gl::Texture2D, 4> colors;
    gl::Renderbuffer depth;
};

void ensureTarget(std::optional<RenderTarget>& target, int width, int height, int color_count) {
    if (target && target->width == width && target->height == height && target->color_count == color_count) return;
    RenderTarget t;
    t.width = width;
    t.height = height;
    t.color_count = color_count;
    t.framebuffer = gl::Framebuffer::create();
    for (int i = 0; i < color_count; ++i) {
        t.colors[i] = gl::Texture2D::create(GL_RGBA32F, width, height);
        t.framebuffer.attach(GL_COLOR_ATTACHMENT0 + i, t.colors[i]);
    }
    t.depth = gl::Renderbuffer::create(GL_DEPTH_COMPONENT24, width, height);
    t.framebuffer.attach(GL_DEPTH_ATTACHMENT, t.depth);
    t.framebuffer.checkComplete();
    target = std::move(t);
}

bool anyNonZero(const Vec3& v) { return v.x != 0.0 || v.y != 0.0 || v.z != 0.0; }

void requireSize(int width, int height) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size)
        throw std::invalid_argument("render size " + std::to_string(width) + "x" + std::to_string(height) +
                                    ": each side must be in 1.." + std::to_string(max_size));
}

// The GL state draw() changes and restores for the caller (an ImGui backend relies on these).
class SavedState {
public:
    SavedState() {
        glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer_);
        glGetIntegerv(GL_VIEWPORT, viewport_.data());
        glGetIntegerv(GL_SCISSOR_BOX, scissor_.data());
        glGetFloatv(GL_COLOR_CLEAR_VALUE, clear_color_.data());
        glGetIntegerv(GL_FRONT_FACE, &front_face_);
        glGetIntegerv(GL_CULL_FACE_MODE, &cull_face_mode_);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask_);
        scissor_test_ = glIsEnabled(GL_SCISSOR_TEST);
        depth_test_ = glIsEnabled(GL_DEPTH_TEST);
        cull_face_ = glIsEnabled(GL_CULL_FACE);
        blend_ = glIsEnabled(GL_BLEND);
        program_point_size_ = glIsEnabled(GL_PROGRAM_POINT_SIZE);
    }
    ~SavedState() {
        glUseProgram(static_cast<GLuint>(program_));
        glBindVertexArray(static_cast<GLuint>(vertex_array_));
        glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer_));
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        glScissor(scissor_[0], scissor_[1], scissor_[2], scissor_[3]);
        glClearColor(clear_color_[0], clear_color_[1], clear_color_[2], clear_color_[3]);
        glFrontFace(static_cast<GLenum>(front_face_));
        glCullFace(static_cast<GLenum>(cull_face_mode_));
        glDepthMask(depth_mask_);
        set(GL_SCISSOR_TEST, scissor_test_);
        set(GL_DEPTH_TEST, depth_test_);
        set(GL_CULL_FACE, cull_face_);
        set(GL_BLEND, blend_);
        set(GL_PROGRAM_POINT_SIZE, program_point_size_);
    }
    SavedState(const SavedState&) = delete;
    SavedState& operator=(const SavedState&) = delete;

private:
    static void set(GLenum capability, GLboolean on) { on ? glEnable(capability) : glDisable(capability); }
    GLint program_ = 0, vertex_array_ = 0, array_buffer_ = 0, front_face_ = GL_CCW, cull_face_mode_ = GL_BACK;
    std::array<GLint, 4> viewport_{}, scissor_{};
    std::array<GLfloat, 4> clear_color_{};
    GLboolean depth_mask_ = GL_TRUE, scissor_test_ = GL_FALSE, depth_test_ = GL_FALSE, cull_face_ = GL_FALSE,
              blend_ = GL_FALSE, program_point_size_ = GL_FALSE;
};

// Restores the framebuffer bindings and viewport after an offscreen render.
class SavedFramebuffer {
public:
    SavedFramebuffer() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
    }
    ~SavedFramebuffer() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
    }
    SavedFramebuffer(const SavedFramebuffer&) = delete;
    SavedFramebuffer& operator=(const SavedFramebuffer&) = delete;

private:
    GLint draw_ = 0, read_ = 0;
};

}  // namespace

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

    // The CPU mesh and what it was built from; the GPU meshes are uploaded from it on demand.
    std::optional<MeshData> mesh;
    MeshDesc mesh_desc;
    std::filesystem::path mesh_obj;
    BoundingSphere mesh_bounds;
    bool mesh_closed = false;  // gl::isClosedOutward(*mesh)
    bool mesh_convex = false;  // a built-in shape that is convex by construction (sphere, icosphere, cube)
    std::optional<GpuMesh> indexed_mesh;
    std::optional<GpuMesh> flat_mesh;

    UniformBuffer frame_block, material_block, lights_block;
    std::optional<RenderTarget> image_target, debug_target;
    std::optional<bool> pack_invert;  // GL_MESA_pack_invert, asked once per renderer (one context)
    bool packInvert() {
        if (!pack_invert) pack_invert = gl::hasExtension("GL_MESA_pack_invert");
        return *pack_invert;
    }
    gl::Buffer marker_vertices;
    gl::VertexArray marker_array;
    // The wireframe's GL_LINES over indexed_mesh's vertex buffer (built on first use per mesh).
    gl::VertexArray wireframe_array;
    gl::Buffer wireframe_indices;
    GLsizei wireframe_index_count = 0;

    void ensureMesh(const MeshDesc& desc, const std::filesystem::path& obj) {
        if (mesh && mesh_desc == desc && mesh_obj == obj) return;
        MeshData built = buildMesh(desc, obj);  // throws MeshError; the previous mesh stays
        if (built.triangleCount() == 0) throw MeshError("mesh has no triangles");
        mesh = std::move(built);
        mesh_desc = desc;
        mesh_obj = obj;
        mesh_bounds = boundingSphere(*mesh);
        mesh_closed = gl::isClosedOutward(*mesh);
        // Every vertex of the spheres lies on the unit sphere and the cube's faces are planar: their
        // surfaces are convex (and stay so under the affine model matrix). OBJ files are not assumed to be.
        mesh_convex = desc.shape == MeshShape::Sphere || desc.shape == MeshShape::Icosphere || desc.shape == MeshShape::Cube;
        indexed_mesh.reset();
        flat_mesh.reset();
        wireframe_array = {};
        wireframe_indices = {};
        wireframe_index_count = 0;
    }

    const GpuMesh& gpuMesh(bool flat) {
        std::optional<GpuMesh>& slot = flat ? flat_mesh : indexed_mesh;
        if (!slot) {
            slot = flat ? uploadFlat(*mesh) : uploadIndexed(*mesh);
            ++stats.mesh_uploads;
        }
        return *slot;
    }

    gl::VariantKey keyFor(const Scene& scene, const gl::LightSelection& lights, bool debug, bool capture,
                          bool back_faces_culled) const {
        const Terms& terms = scene.options.terms;
        const Material& m = scene.material;
        gl::VariantKey key;
        key.shading = scene.shading;
        key.model = scene.model;
        key.specular_approx = scene.options.specular_approx;
        key.energy_normalized = scene.options.energy_normalized;
        key.attenuation = false;
        for (const auto* kind : {&lights.point, &lights.spot})
            for (std::size_t i : *kind) key.attenuation |= !scene.lights[i].attenuation.isConstantOne();
        // A term whose coefficients are all zero is left out of the program, not multiplied by 0.
        key.ambient = terms.ambient && anyNonZero(scene.ambient_light * m.ambient);
        key.diffuse = terms.diffuse && anyNonZero(m.diffuse);
        key.specular = terms.specular && anyNonZero(m.specular);
        key.directional_lights = static_cast<int>(lights.directional.size());
        key.point_lights = static_cast<int>(lights.point.size());
        key.spot_lights = static_cast<int>(lights.spot.size());
        key.generic = !options.specialize;
        key.debug_outputs = debug;
        key.capture_vertices = capture;
        key.constant_color = options.constant_color && !capture;
        key.one_sided = back_faces_culled;
        key.convention = scene.options.convention;
        key.local_viewer = scene.options.local_viewer;
        // As for the global term: a per-light ambient that is zero in every drawn light is left out.
        key.light_ambient = false;
        if (scene.options.convention == Convention::OpenGL && terms.ambient)
            for (const auto* kind : {&lights.directional, &lights.point, &lights.spot})
                for (std::size_t i : *kind) key.light_ambient |= anyNonZero(scene.lights[i].ambient * m.ambient);
        return key;
    }

    // Checks what the GL side cannot represent, builds the mesh and chooses the lights.
    gl::LightCulling selectFor(const Scene& scene, const std::filesystem::path& obj) {
        // pow(x, s) is undefined for s < 0 in GLSL (and NaN for a NaN s); the preset loader refuses
        // these, and the renderer does not guess for a scene built in code.
        const double shininess = scene.material.shininess;
        if (!(shininess >= 0.0) || !std::isfinite(shininess))
            throw std::invalid_argument("material.shininess: must be finite and >= 0, got " + std::to_string(shininess));
        ensureMesh(scene.mesh, obj);
        return gl::selectLights(scene, gl::worldBoundingSphere(mesh_bounds, scene.transform), options.cull_lights);
    }

    // Uploads the blocks whose bytes changed and binds them; returns how many were uploaded.
    int updateBlocks(const Scene& scene, double aspect, const gl::LightSelection& lights) {
        int uploads = 0;
        uploads += frame_block.update(gl::packFrame(scene, aspect, lights)) ? 1 : 0;
        uploads += material_block.update(gl::packMaterial(scene)) ? 1 : 0;
        uploads += lights_block.update(gl::packLights(scene, lights)) ? 1 : 0;
        frame_block.bind(gl_interface::kFrameBlockBinding);
        material_block.bind(gl_interface::kMaterialBlockBinding);
        lights_block.bind(gl_interface::kLightsBlockBinding);
        return uploads;
    }

    // True when this draw may skip back faces without changing a pixel (face_culling.h).
    bool cullBackFaces(const Scene& scene, double aspect) const {
        return options.cull_back_faces && mesh_closed &&
               gl::backFacesHidden(gl::worldBoundingSphere(mesh_bounds, scene.transform), scene.camera, aspect);
    }

    // True when an offscreen render (no light markers) needs no depth buffer: with back faces culled,
    // the front faces of a convex surface never overlap on screen, so each covered pixel is drawn once
    // and the depth test could only pass. Builds the mesh (throws MeshError as the draw would).
    bool depthSkippable(const Scene& scene, double aspect, const std::filesystem::path& obj) {
        ensureMesh(scene.mesh, obj);
        return mesh_convex && cullBackFaces(scene, aspect);
    }

    // The per-draw fixed-function state every surface draw uses.
    static void setSurfaceState(const Scene& scene, bool cull_back_faces, bool depth_test = true) {
        if (depth_test) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            glDepthMask(GL_TRUE);
        } else {
            glDisable(GL_DEPTH_TEST);
            glDepthMask(GL_FALSE);
        }
        // Planes and open meshes are seen from both sides (the shaders light back faces); a closed mesh
        // seen from outside never shows a back face, so llvmpipe need not set them up.
        if (cull_back_faces) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        } else {
            glDisable(GL_CULL_FACE);
        }
        glDisable(GL_BLEND);
        // A mirroring model matrix reverses the winding; keep the outside front-facing.
        glFrontFace(gl::modelMirrors(scene.transform) ? GL_CW : GL_CCW);
    }

    // Everything up to the draw call: mesh, lights, program, blocks and the per-draw state. Returns the
    // mesh to draw. Throws ShaderError when the program cannot be built.
    const GpuMesh& prepare(const Scene& scene, double aspect, const std::filesystem::path& obj, bool debug,
                           bool capture, bool depth_test = true) {
        const gl::LightCulling culling = selectFor(scene, obj);
        const bool cull_faces = cullBackFaces(scene, aspect) && !capture;
        const gl::VariantKey key = keyFor(scene, culling.selection, debug, capture, cull_faces);
        const gl::Program& program = programs.get(key);
        last_key = key;
        const int uploads = updateBlocks(scene, aspect, culling.selection);

        stats.variant = key.describe();
        stats.programs_compiled = programs.stats().compiles;
        stats.cache_hits = programs.stats().hits;
        stats.last_compile_ms = programs.stats().last_compile_ms;
        stats.uniform_uploads += static_cast<std::uint64_t>(uploads);
        stats.lights_drawn = culling.selection.total();
        stats.lights_culled = culling.culled;
        stats.back_faces_culled = cull_faces;
        stats.depth_test_skipped = !depth_test;

        glUseProgram(program.id());
        setSurfaceState(scene, cull_faces, depth_test);
        return gpuMesh(scene.shading == ShadingModel::Flat);
    }

    // Keys precompile() found unbuildable; never retried (draw() reports the error when one is used).
    std::vector<std::uint64_t> failed_precompiles;

    PrecompileStats precompile(const Scene& scene, int max_programs, const std::filesystem::path& obj) {
        using Clock = std::chrono::steady_clock;
        const auto start = Clock::now();
        PrecompileStats result;
        const gl::LightCulling culling = selectFor(scene, obj);
        // The aspect ratio only moves the near plane's corners (face_culling.h): the bound viewport's
        // is the one the next draw() will most likely use.
        std::array<GLint, 4> viewport{};
        glGetIntegerv(GL_VIEWPORT, viewport.data());
        const double aspect = viewport[2] > 0 && viewport[3] > 0 ? double(viewport[2]) / viewport[3] : 1.0;
        const bool cull_faces = cullBackFaces(scene, aspect);
        const gl::VariantKey current = keyFor(scene, culling.selection, false, false, cull_faces);
        std::vector<gl::VariantKey> keys{current.normalized()};
        for (const gl::VariantKey& k : gl::neighbourKeys(current, cull_faces)) keys.push_back(k);
        const SavedState saved;
        bool blocks_bound = false;
        for (const gl::VariantKey& key : keys) {
            if (programs.contains(key) ||
                std::find(failed_precompiles.begin(), failed_precompiles.end(), key.bits()) != failed_precompiles.end())
                continue;
            if (result.compiled >= max_programs) {
                ++result.remaining;
                continue;
            }
            try {
                const gl::Program& program = programs.get(key);
                ++result.compiled;
                if (!blocks_bound) {
                    // Whatever the blocks hold, every program reads in-range data; no pixel is drawn.
                    stats.uniform_uploads += static_cast<std::uint64_t>(updateBlocks(scene, aspect, culling.selection));
                    blocks_bound = true;
                }
                // llvmpipe compiles the machine code of a program at its first draw, keyed on the
                // framebuffer's formats and the depth state, not on the scissor box. A draw with the real
                // state, scissored to nothing, runs that JIT now and changes no pixel: into the bound
                // framebuffer (the explorer's window) and into the float target of renderImage and
                // renderOffscreen once they have made it.
                glUseProgram(program.id());
                setSurfaceState(scene, cull_faces);
                glEnable(GL_SCISSOR_TEST);
                glScissor(0, 0, 0, 0);
                const GpuMesh& gpu = gpuMesh(key.shading == ShadingModel::Flat);
                drawMesh(gpu);
                if (image_target) {
                    const SavedFramebuffer saved_framebuffer;
                    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, image_target->framebuffer.id());
                    const GLenum color0 = GL_COLOR_ATTACHMENT0;
                    glDrawBuffers(1, &color0);
                    const double image_aspect = double(image_target->width) / image_target->height;
                    setSurfaceState(scene, cullBackFaces(scene, image_aspect),
                                    !depthSkippable(scene, image_aspect, obj));
                    drawMesh(gpu);
                }
            } catch (const gl::ShaderError&) {
                failed_precompiles.push_back(key.bits());
            }
        }
        glFinish();  // the JIT runs when the draw is executed
        stats.programs_compiled = programs.stats().compiles;
        stats.last_compile_ms = programs.stats().last_compile_ms;
        result.ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        return result;
    }

    static void drawMesh(const GpuMesh& gpu) {
        glBindVertexArray(gpu.vertex_array.id());
        if (gpu.index_count > 0)
            glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
        else
            glDrawArrays(GL_TRIANGLES, 0, gpu.vertex_count);
        glBindVertexArray(0);
    }

    void drawMarkers(const Scene& scene, double aspect) {
        std::vector<glm::vec3> positions;
        std::vector<glm::vec3> colors;
        for (const Light& light : scene.lights) {
            if (!light.enabled || light.type == LightType::Directional) continue;
            const Vec3 relative = light.position - scene.camera.eye;
            positions.emplace_back(relative);
            // The light's hue at full brightness, so a dim light still shows.
            const double peak = std::max({light.color.x, light.color.y, light.color.z});
            colors.emplace_back(peak > 0.0 ? light.color / peak : Vec3{0.3});
        }
        if (positions.empty()) return;
        const gl::MarkerProgram& marker = programs.marker();
        if (!marker_array) {
            marker_array = gl::VertexArray::create();
            marker_vertices = gl::Buffer::create();
        }
        glBindVertexArray(marker_array.id());
        marker_vertices.setData(GL_ARRAY_BUFFER, bytesOf(positions), GL_STREAM_DRAW);
        glEnableVertexAttribArray(gl_interface::kAttribPosition);
        glVertexAttribPointer(gl_interface::kAttribPosition, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        glUseProgram(marker.program.id());
        const gl::FrameBlock frame = gl::packFrame(scene, aspect, {});
        glUniformMatrix4fv(marker.clip_from_relative, 1, GL_FALSE, &frame.clip_from_relative[0][0]);
        glUniform1f(marker.point_size, 9.0f);
        glEnable(GL_PROGRAM_POINT_SIZE);
        for (std::size_t i = 0; i < positions.size(); ++i) {
            glUniform3f(marker.color, colors[i].x, colors[i].y, colors[i].z);
            glDrawArrays(GL_POINTS, static_cast<GLint>(i), 1);
        }
        glBindVertexArray(0);
    }

    // The polygon edges over the surface just drawn (RenderOptions::wireframe): depth-tested with
    // GL_LEQUAL and without writing depth, against a surface drawn with a polygon offset.
    void drawWireframe(const Scene& scene, double aspect) {
        const GpuMesh& indexed = gpuMesh(false);
        if (!wireframe_array) {
            const std::vector<MeshEdge> edges = polygonEdges(*mesh);
            std::vector<std::uint32_t> indices;
            indices.reserve(2 * edges.size());
            for (const MeshEdge& e : edges) {
                indices.push_back(e.a);
                indices.push_back(e.b);
            }
            wireframe_array = gl::VertexArray::create();
            glBindVertexArray(wireframe_array.id());
            glBindBuffer(GL_ARRAY_BUFFER, indexed.vertices.id());
            enableFloatAttribute(gl_interface::kAttribPosition, static_cast<GLsizei>(sizeof(Vertex)), offsetof(Vertex, position));
            wireframe_indices = gl::Buffer::create();
            wireframe_indices.setData(GL_ELEMENT_ARRAY_BUFFER, bytesOf(indices), GL_STATIC_DRAW);  // recorded in the VAO
            glBindVertexArray(0);
            wireframe_index_count = static_cast<GLsizei>(indices.size());
        }
        const gl::WireframeProgram& wireframe = programs.wireframe();
        const gl::FrameBlock frame = gl::packFrame(scene, aspect, {});
        glUseProgram(wireframe.program.id());
        glUniformMatrix4fv(wireframe.clip_from_relative, 1, GL_FALSE, &frame.clip_from_relative[0][0]);
        glUniformMatrix4fv(wireframe.relative_from_object, 1, GL_FALSE, &frame.relative_from_object[0][0]);
        const Vec3& c = options.wireframe_color;
        glUniform3f(wireframe.color, static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z));
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        glBindVertexArray(wireframe_array.id());
        glDrawElements(GL_LINES, wireframe_index_count, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
    }

    // Offscreen render of the surface into `target` (already bound and cleared).
    void renderSurface(const Scene& scene, int width, int height, const std::filesystem::path& obj, bool debug,
                       bool depth_test) {
        const GpuMesh& gpu = prepare(scene, static_cast<double>(width) / height, obj, debug, false, depth_test);
        drawMesh(gpu);
        glUseProgram(0);
    }

    // Binds `target` and clears it, with its depth buffer only when the render will test depth.
    void bindAndClear(RenderTarget& target, const Scene& scene, bool depth_test) {
        glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.id());
        std::array<GLenum, 4> buffers{GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                                      GL_COLOR_ATTACHMENT3};
        glDrawBuffers(target.color_count, buffers.data());
        glViewport(0, 0, target.width, target.height);
        glDisable(GL_SCISSOR_TEST);
        glDepthMask(GL_TRUE);
        const std::array<GLfloat, 4> background{static_cast<float>(scene.background.x),
                                                static_cast<float>(scene.background.y),
                                                static_cast<float>(scene.background.z), 0.0f};  // alpha: coverage
        const std::array<GLfloat, 4> empty{0.0f, 0.0f, 0.0f, 0.0f};
        glClearBufferfv(GL_COLOR, 0, background.data());
        for (int i = 1; i < target.color_count; ++i) glClearBufferfv(GL_COLOR, i, empty.data());
        if (depth_test) {
            const GLfloat far_depth = 1.0f;
            glClearBufferfv(GL_DEPTH, 0, &far_depth);
        }
    }

    // The offscreen renders (renderImage, renderOffscreen, renderDebug) into `target`.
    void renderInto(std::optional<RenderTarget>& target, int color_count, const Scene& scene, int width, int height,
                    const std::filesystem::path& obj, bool debug) {
        ensureTarget(target, width, height, color_count);
        const bool depth_test = !(options.cull_back_faces && depthSkippable(scene, double(width) / height, obj));
        bindAndClear(*target, scene, depth_test);
        renderSurface(scene, width, height, obj, debug, depth_test);
    }
};

Renderer::Renderer(std::filesystem::path shader_dir) : impl_(std::make_unique<Impl>(std::move(shader_dir))) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::draw(const Scene& scene, const Viewport& viewport, const std::filesystem::path& resolved_obj) {
    if (viewport.width < 1 || viewport.height < 1)
        throw std::invalid_argument("draw: viewport " + std::to_string(viewport.width) + "x" +
                                    std::to_string(viewport.height) + " must be at least 1x1");
    const SavedState saved;
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    glClearColor(static_cast<float>(scene.background.x), static_cast<float>(scene.background.y),
                 static_cast<float>(scene.background.z), 1.0f);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const double aspect = static_cast<double>(viewport.width) / viewport.height;
    try {
        const GpuMesh& gpu = impl_->prepare(scene, aspect, resolved_obj, false, false);
        const bool wireframe = impl_->options.wireframe;
        if (wireframe) {
            // Push the surface's depth back by its slope and a unit, so the edges drawn on it win.
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
        }
        Impl::drawMesh(gpu);
        if (wireframe) {
            glDisable(GL_POLYGON_OFFSET_FILL);
            impl_->drawWireframe(scene, aspect);
        }
        if (impl_->options.draw_light_markers) impl_->drawMarkers(scene, aspect);
    } catch (const gl::ShaderError& e) {
        // renderer.h: a program that fails to build never throws out of draw(); the picture keeps the
        // background and the message waits in lastShaderError().
        impl_->last_shader_error = e.what();
    }
}

Image Renderer::renderImage(const Scene& scene, int width, int height, const std::filesystem::path& resolved_obj) {
    Image image;
    renderImage(scene, width, height, image, resolved_obj);
    return image;
}

void Renderer::renderImage(const Scene& scene, int width, int height, Image& into,
                           const std::filesystem::path& resolved_obj) {
    requireSize(width, height);
    const SavedState saved;
    const SavedFramebuffer saved_framebuffer;
    impl_->renderInto(impl_->image_target, 1, scene, width, height, resolved_obj, false);
    gl::readAttachment(0, width, height, into, impl_->packInvert());
}

void Renderer::renderOffscreen(const Scene& scene, int width, int height, const std::filesystem::path& resolved_obj) {
    requireSize(width, height);
    const SavedState saved;
    const SavedFramebuffer saved_framebuffer;
    impl_->renderInto(impl_->image_target, 1, scene, width, height, resolved_obj, false);
    glFinish();
}

DebugImages Renderer::renderDebug(const Scene& scene, int width, int height, const std::filesystem::path& resolved_obj) {
    requireSize(width, height);
    const SavedState saved;
    const SavedFramebuffer saved_framebuffer;
    impl_->renderInto(impl_->debug_target, 4, scene, width, height, resolved_obj, true);
    DebugImages images;
    const bool invert = impl_->packInvert();
    images.color = gl::readAttachment(0, width, height, invert);
    images.relative_position = gl::readAttachment(1, width, height, invert);
    images.normal = gl::readAttachment(2, width, height, invert);
    images.polygon = gl::readAttachment(3, width, height, invert);
    // Camera-relative to world, in double: a float sum on the GPU would lose the eye's low bits twice.
    images.position = images.relative_position;
    const Vec3& eye = scene.camera.eye;
    for (glm::vec4& p : images.position.pixels)
        if (p.w != 0.0f) p = glm::vec4(glm::vec3(Vec3(p.x, p.y, p.z) + eye), p.w);
    return images;
}

std::vector<VertexLighting> Renderer::captureVertexLighting(const Scene& scene,
                                                            const std::filesystem::path& resolved_obj) {
    if (scene.shading == ShadingModel::Phong)
        throw std::invalid_argument("captureVertexLighting: Phong shading lights per pixel, not per vertex");
    const SavedState saved;
    const GpuMesh& gpu = impl_->prepare(scene, 1.0, resolved_obj, false, true);
    const auto floats = static_cast<std::size_t>(gpu.vertex_count) * gl::kCapturedFloatsPerVertex;
    gl::Buffer captured = gl::Buffer::create();
    captured.setData(GL_TRANSFORM_FEEDBACK_BUFFER, std::vector<std::byte>(floats * sizeof(float)), GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured.id());
    glEnable(GL_RASTERIZER_DISCARD);
    glBindVertexArray(gpu.vertex_array.id());
    glBeginTransformFeedback(GL_POINTS);
    // Points over the vertex buffer itself (no index buffer): every vertex exactly once, in order.
    glDrawArrays(GL_POINTS, 0, gpu.vertex_count);
    glEndTransformFeedback();
    glBindVertexArray(0);
    glDisable(GL_RASTERIZER_DISCARD);
    glUseProgram(0);
    std::vector<float> values(floats);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, captured.id());
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(floats * sizeof(float)), values.data());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);

    std::vector<VertexLighting> result(static_cast<std::size_t>(gpu.vertex_count));
    const Vec3& eye = scene.camera.eye;
    for (std::size_t i = 0; i < result.size(); ++i) {
        const float* v = values.data() + i * gl::kCapturedFloatsPerVertex;
        result[i].position = Vec3(v[0], v[1], v[2]) + eye;
        result[i].normal = Vec3(v[3], v[4], v[5]);
        result[i].color = Vec3(v[6], v[7], v[8]);
    }
    return result;
}

PrecompileStats Renderer::precompile(const Scene& scene, int max_programs, const std::filesystem::path& resolved_obj) {
    if (max_programs < 0)
        throw std::invalid_argument("precompile: max_programs must be >= 0, got " + std::to_string(max_programs));
    return impl_->precompile(scene, max_programs, resolved_obj);
}

RenderOptions& Renderer::options() { return impl_->options; }
const DrawStats& Renderer::stats() const { return impl_->stats; }

ShaderSources Renderer::activeShaderSources() const {
    if (!impl_->last_key) return {};
    // The cache keeps the text each program was compiled from (reload swaps both together).
    const gl::SurfaceSources* sources = impl_->programs.sources(*impl_->last_key);
    if (!sources) return {};
    return {impl_->last_key->describe(), sources->vertex, sources->fragment};
}

bool Renderer::reloadShadersFromDisk() {
    if (impl_->shader_dir.empty()) {
        impl_->last_shader_error = "reloadShadersFromDisk: the renderer uses the embedded shaders (no shader_dir)";
        return false;
    }
    try {
        gl::ShaderLibrary library = gl::ShaderLibrary::fromDirectory(impl_->shader_dir);
        const gl::VariantKey probe = impl_->last_key.value_or(gl::VariantKey{});
        const bool ok = impl_->programs.reload(std::move(library), probe, impl_->last_shader_error);
        impl_->stats.programs_compiled = impl_->programs.stats().compiles;
        impl_->stats.last_compile_ms = impl_->programs.stats().last_compile_ms;
        return ok;
    } catch (const std::exception& e) {
        impl_->last_shader_error = e.what();
        return false;
    }
}

const std::string& Renderer::lastShaderError() const { return impl_->last_shader_error; }

void Renderer::finish() { glFinish(); }

std::string Renderer::glRendererString() {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + " / " + (version ? version : "?");
}

}  // namespace shadelab
