// renderer_draw.cpp — planning and drawing a frame of several objects (renderer_impl.h).
#include "renderer_impl.h"

#include "shadelab/validity.h"

#include "face_culling.h"
#include "read_back.h"
#include "uniform_blocks.h"
#include "shadelab/gl_interface.h"
#include "shadelab/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {
bool anyNonZero(const Vec3& v) { return v.x != 0.0 || v.y != 0.0 || v.z != 0.0; }
}  // namespace

bool Renderer::Impl::packInvert() {
    if (!pack_invert) pack_invert = gl::hasExtension("GL_MESA_pack_invert");
    return *pack_invert;
}

gl::VariantKey Renderer::Impl::keyFor(const Scene& scene, const Material& m, const gl::LightSelection& lights,
                                      bool debug, bool capture, bool back_faces_culled) const {
    const Terms& terms = scene.options.terms;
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
    // A map that scales no term of the program costs nothing: it is left out.
    key.diffuse_map = m.diffuse_map.has_value() && (key.ambient || key.diffuse || key.light_ambient);
    key.specular_map = m.specular_map.has_value() && key.specular;
    key.encode_srgb = display_srgb && scene.srgb_output;
    return key;
}

Renderer::Impl::Item Renderer::Impl::planObject(const Scene& scene, std::size_t index, double aspect,
                                                const ResolvedObjs& resolved, bool debug, bool capture) {
    const Object& object = scene.objects[index];
    // pow(x, s) is undefined for s < 0 in GLSL (and NaN for a NaN s); the preset loader refuses
    // these by the same rule, and the renderer does not guess for a scene built in code.
    if (const std::string problem = checkShininess(object.material.shininess); !problem.empty())
        throw std::invalid_argument("objects[" + std::to_string(index) + "].material.shininess: " + problem);
    Item item;
    item.object = index;
    // Built-in shapes ignore the OBJ path, so every sphere of one description shares one mesh.
    const std::filesystem::path obj = object.mesh.shape == MeshShape::Obj ? resolved.at(index) : std::filesystem::path{};
    item.mesh = &meshes.get(object.mesh, obj);
    item.world = gl::worldBoundingSphere(item.mesh->bounds, object.transform);
    item.culling = gl::selectLights(scene, object.material, item.world, options.cull_lights);
    item.cull_faces = !capture && options.cull_back_faces && item.mesh->closed &&
                      gl::backFacesHidden(item.world, scene.camera, aspect);
    item.key = keyFor(scene, object.material, item.culling.selection, debug, capture, item.cull_faces);
    // Loaded once per (file, encoding) and shared; throws TextureError naming the file.
    const gl::VariantKey drawn = item.key.normalized();
    if (drawn.diffuse_map)
        item.diffuse_texture = textures.get(*object.material.diffuse_map, resolved.texture(object.material.diffuse_map->path),
                                             TextureEncoding::Srgb, default_filter, options.max_anisotropy);
    if (drawn.specular_map)
        item.specular_texture = textures.get(*object.material.specular_map,
                                              resolved.texture(object.material.specular_map->path), TextureEncoding::Linear,
                                              default_filter, options.max_anisotropy);
    item.mirrors = gl::modelMirrors(object.transform);
    return item;
}

Renderer::Impl::Plan Renderer::Impl::plan(const Scene& scene, double aspect, const ResolvedObjs& resolved, bool debug,
                                          bool frustum) {
    if (scene.objects.size() > kMaxObjects)
        throw std::invalid_argument("scene.objects: " + std::to_string(scene.objects.size()) + " objects; at most " +
                                    std::to_string(kMaxObjects) + " are drawn");
    meshes.beginFrame();
    Plan result;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (resolved.isNotLoaded(i)) continue;  // its model does not load: the others still draw
        Item item = planObject(scene, i, aspect, resolved, debug, false);
        if (frustum && !gl::sphereInFrustum(item.world, scene.camera, aspect)) {
            ++result.objects_culled;
            continue;
        }
        result.items.push_back(std::move(item));
    }
    // Sorted by program, then by mesh: each program and each vertex array is bound once per run.
    std::stable_sort(result.items.begin(), result.items.end(), [](const Item& a, const Item& b) {
        if (a.key.bits() != b.key.bits()) return a.key.bits() < b.key.bits();
        return a.mesh < b.mesh;
    });
    result.depth_skippable = result.items.size() == 1 && result.items.front().mesh->convex &&
                             result.items.front().cull_faces;
    return result;
}

void Renderer::Impl::uploadBlocks(const Scene& scene, double aspect, const Plan& plan) {
    std::vector<gl::FrameBlock> frames;
    std::vector<gl::MaterialBlock> materials;
    std::vector<gl::LightsBlock> lights;
    frames.reserve(plan.items.size());
    materials.reserve(plan.items.size());
    lights.reserve(plan.items.size());
    for (const Item& item : plan.items) {
        const Object& object = scene.objects[item.object];
        frames.push_back(gl::packFrame(scene, object.transform, static_cast<int>(item.object), aspect,
                                       item.culling.selection));
        materials.push_back(gl::packMaterial(scene, object.material));
        lights.push_back(gl::packLights(scene, object.material, item.culling.selection));
    }
    int uploads = 0;
    uploads += frame_blocks.update(frames) ? 1 : 0;
    uploads += material_blocks.update(materials) ? 1 : 0;
    uploads += lights_blocks.update(lights) ? 1 : 0;
    stats.uniform_uploads += static_cast<std::uint64_t>(uploads);
}

void Renderer::Impl::recordStats(const Scene& scene, Plan& plan, bool depth_test) {
    (void)scene;
    // Every program first (compiled on first use; a ShaderError leaves here), so the counts are this
    // frame's: one cache lookup per object.
    for (Item& item : plan.items) item.program = programs.get(item.key).id();
    stats.programs_compiled = programs.stats().compiles;
    stats.cache_hits = programs.stats().hits;
    stats.last_compile_ms = programs.stats().last_compile_ms;
    stats.lights_drawn = 0;
    stats.lights_culled = 0;
    stats.back_faces_culled = false;
    stats.objects_drawn = static_cast<int>(plan.items.size());
    stats.objects_culled = plan.objects_culled;
    // The status line and the live-shader panel show the program of the first object drawn.
    const Item* first = nullptr;
    for (const Item& item : plan.items) {
        stats.lights_drawn += item.culling.selection.total();
        stats.lights_culled += item.culling.culled;
        stats.back_faces_culled = stats.back_faces_culled || item.cull_faces;
        if (first == nullptr || item.object < first->object) first = &item;
    }
    if (first != nullptr) {
        stats.variant = first->key.describe();
        last_key = first->key;
    }
    stats.depth_test_skipped = !depth_test;
}

void Renderer::Impl::setSurfaceState(bool cull_back_faces, bool depth_test, bool mirrors) {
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
    glFrontFace(mirrors ? GL_CW : GL_CCW);
}

void Renderer::Impl::useItem(const Scene& scene, const Item& item, std::size_t k, bool depth_test,
                             GLuint& current_program) {
    (void)scene;
    if (item.program != current_program) {
        glUseProgram(item.program);
        current_program = item.program;
        ++stats.program_switches;
    }
    frame_blocks.bind(gl_interface::kFrameBlockBinding, k);
    material_blocks.bind(gl_interface::kMaterialBlockBinding, k);
    lights_blocks.bind(gl_interface::kLightsBlockBinding, k);
    if (item.diffuse_texture.texture != nullptr) gl::TextureCache::bind(gl_interface::kTextureUnitDiffuse, item.diffuse_texture);
    if (item.specular_texture.texture != nullptr) gl::TextureCache::bind(gl_interface::kTextureUnitSpecular, item.specular_texture);
    setSurfaceState(item.cull_faces, depth_test, item.mirrors);
}

void Renderer::Impl::drawPlan(const Scene& scene, const Plan& plan, bool depth_test) {
    GLuint current_program = 0;
    stats.program_switches = 0;
    const bool flat = scene.shading == ShadingModel::Flat;
    for (std::size_t k = 0; k < plan.items.size(); ++k) {
        const Item& item = plan.items[k];
        useItem(scene, item, k, depth_test, current_program);
        drawMesh(meshes.gpu(*item.mesh, flat, stats.mesh_uploads));
    }
}

void Renderer::Impl::drawMesh(const gl::GpuMesh& gpu) {
    glBindVertexArray(gpu.vertex_array.id());
    if (gpu.index_count > 0)
        glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    else
        glDrawArrays(GL_TRIANGLES, 0, gpu.vertex_count);
    glBindVertexArray(0);
}

void Renderer::Impl::drawMarkers(const Scene& scene, double aspect) {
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
    marker_vertices.setData(GL_ARRAY_BUFFER, gl::bytesOf(positions), GL_STREAM_DRAW);
    glEnableVertexAttribArray(gl_interface::kAttribPosition);
    glVertexAttribPointer(gl_interface::kAttribPosition, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glUseProgram(marker.program.id());
    const gl::FrameBlock frame = gl::packFrame(scene, aspect, {});
    glUniformMatrix4fv(marker.clip_from_relative, 1, GL_FALSE, &frame.clip_from_relative[0][0]);
    glUniform1f(marker.point_size, 9.0f);
    if (gl_profile::kHasProgramPointSizeSwitch) glEnable(GL_PROGRAM_POINT_SIZE);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        glUniform3f(marker.color, colors[i].x, colors[i].y, colors[i].z);
        glDrawArrays(GL_POINTS, static_cast<GLint>(i), 1);
    }
    glBindVertexArray(0);
}

// The polygon edges over the surfaces just drawn (RenderOptions::wireframe): depth-tested with
// GL_LEQUAL and without writing depth, against surfaces drawn with a polygon offset.
void Renderer::Impl::drawWireframe(const Scene& scene, double aspect, const Plan& plan) {
    const gl::WireframeProgram& wireframe = programs.wireframe();
    glUseProgram(wireframe.program.id());
    const Vec3& c = options.wireframe_color;
    glUniform3f(wireframe.color, static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    for (const Item& item : plan.items) {
        meshes.wireframe(*item.mesh, stats.mesh_uploads);
        const gl::FrameBlock frame =
            gl::packFrame(scene, scene.objects[item.object].transform, static_cast<int>(item.object), aspect, {});
        glUniformMatrix4fv(wireframe.clip_from_relative, 1, GL_FALSE, &frame.clip_from_relative[0][0]);
        glUniformMatrix4fv(wireframe.relative_from_object, 1, GL_FALSE, &frame.relative_from_object[0][0]);
        glBindVertexArray(item.mesh->wireframe_array.id());
        glDrawElements(GL_LINES, item.mesh->wireframe_index_count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

void Renderer::Impl::bindAndClear(gl::RenderTarget& target, const Scene& scene, bool depth_test) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.id());
    std::array<GLenum, 5> buffers{GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                                  GL_COLOR_ATTACHMENT3, GL_COLOR_ATTACHMENT4};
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

void Renderer::Impl::renderInto(std::optional<gl::RenderTarget>& target, int color_count, const Scene& scene,
                                int width, int height, const ResolvedObjs& resolved, bool debug) {
    gl::ensureTarget(target, width, height, color_count);
    const double aspect = static_cast<double>(width) / height;
    Plan frame = plan(scene, aspect, resolved, debug);
    const bool depth_test = !frame.depth_skippable;
    uploadBlocks(scene, aspect, frame);
    recordStats(scene, frame, depth_test);
    bindAndClear(*target, scene, depth_test);
    drawPlan(scene, frame, depth_test);
    glUseProgram(0);
}

}  // namespace shadelab
