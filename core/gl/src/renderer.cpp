// renderer.cpp — the Renderer of renderer.h: its entry points and precompile (renderer_impl.h has the
// frame's plan; renderer_draw.cpp draws it).
#include "shadelab/renderer.h"

#include "shadelab/srgb.h"

#include "renderer_impl.h"
#include "read_back.h"
#include "uniform_blocks.h"
#include "shadelab/gl_api.h"
#include "shadelab/gl_interface.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>

namespace shadelab {

PrecompileStats Renderer::Impl::precompile(const Scene& scene, int max_programs, const ResolvedObjs& resolved) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    PrecompileStats result;
    // The aspect ratio only moves the near plane's corners (face_culling.h): the bound viewport's
    // is the one the next draw() will most likely use.
    std::array<GLint, 4> viewport{};
    glGetIntegerv(GL_VIEWPORT, viewport.data());
    const double aspect = viewport[2] > 0 && viewport[3] > 0 ? double(viewport[2]) / viewport[3] : 1.0;
    const Plan frame = plan(scene, aspect, resolved, false);
    if (frame.items.empty()) return result;
    // Every object's program, then the neighbours of the first object's (the one the panel edits most).
    std::vector<gl::VariantKey> keys;
    for (const Item& item : frame.items) keys.push_back(item.key.normalized());
    const Item& lead = *std::min_element(frame.items.begin(), frame.items.end(),
                                         [](const Item& a, const Item& b) { return a.object < b.object; });
    for (const gl::VariantKey& k : gl::neighbourKeys(lead.key, lead.cull_faces)) keys.push_back(k);
    const gl::SavedState saved;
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
                uploadBlocks(scene, aspect, frame);
                frame_blocks.bind(gl_interface::kFrameBlockBinding, 0);
                material_blocks.bind(gl_interface::kMaterialBlockBinding, 0);
                lights_blocks.bind(gl_interface::kLightsBlockBinding, 0);
                blocks_bound = true;
            }
            // llvmpipe compiles the machine code of a program at its first draw, keyed on the
            // framebuffer's formats and the depth state, not on the scissor box. A draw with the real
            // state, scissored to nothing, runs that JIT now and changes no pixel: into the bound
            // framebuffer (the explorer's window) and into the float target of renderImage and
            // renderOffscreen once they have made it.
            glUseProgram(program.id());
            setSurfaceState(lead.cull_faces, true, lead.mirrors);
            glEnable(GL_SCISSOR_TEST);
            glScissor(0, 0, 0, 0);
            const gl::GpuMesh& gpu = meshes.gpu(*lead.mesh, key.shading == ShadingModel::Flat, stats.mesh_uploads);
            drawMesh(gpu);
            if (image_target) {
                const gl::SavedFramebuffer saved_framebuffer;
                glBindFramebuffer(GL_DRAW_FRAMEBUFFER, image_target->framebuffer.id());
                const GLenum color0 = GL_COLOR_ATTACHMENT0;
                glDrawBuffers(1, &color0);
                setSurfaceState(lead.cull_faces, !frame.depth_skippable, lead.mirrors);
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

using gl::SavedFramebuffer;
using gl::SavedState;
using gl::requireSize;

Renderer::Renderer(std::filesystem::path shader_dir) : impl_(std::make_unique<Impl>(std::move(shader_dir))) {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    impl_->default_filter = shadelab::defaultFilter(isSoftwareRasterizer(name ? name : ""));
}

Filter Renderer::defaultFilter() const { return impl_->default_filter; }
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::draw(SceneView view, const Viewport& viewport) {
    const Scene& scene = view.scene;
    if (viewport.width < 1 || viewport.height < 1)
        throw std::invalid_argument("draw: viewport " + std::to_string(viewport.width) + "x" +
                                    std::to_string(viewport.height) + " must be at least 1x1");
    const SavedState saved;
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    // With sRGB output the window shows encoded values, as the saved image holds them: the background
    // is encoded here and every surface by its program (VariantKey::encode_srgb).
    const auto shown = [&](double linear) {
        return static_cast<float>(scene.srgb_output ? srgbEncode(std::clamp(linear, 0.0, 1.0)) : linear);
    };
    glClearColor(shown(scene.background.x), shown(scene.background.y), shown(scene.background.z), 1.0f);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const double aspect = static_cast<double>(viewport.width) / viewport.height;
    struct DisplayEncoding {  // on for this draw only, also when it throws
        bool& flag;
        ~DisplayEncoding() { flag = false; }
    } const encoding{impl_->display_srgb = true};
    try {
        Impl::Plan frame = impl_->plan(scene, aspect, view.resolved, false);
        impl_->uploadBlocks(scene, aspect, frame);
        impl_->recordStats(scene, frame, true);
        const bool wireframe = impl_->options.wireframe;
        if (wireframe) {
            // Push the surface's depth back by its slope and a unit, so the edges drawn on it win.
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
        }
        impl_->drawPlan(scene, frame, true);
        if (wireframe) {
            glDisable(GL_POLYGON_OFFSET_FILL);
            impl_->drawWireframe(scene, aspect, frame);
        }
        if (impl_->options.draw_light_markers) impl_->drawMarkers(scene, aspect);
    } catch (const gl::ShaderError& e) {
        // renderer.h: a program that fails to build never throws out of draw(); the picture keeps the
        // background and the message waits in lastShaderError().
        impl_->last_shader_error = e.what();
    }
}

Image Renderer::renderImage(SceneView view, int width, int height) {
    Image image;
    renderImage(view, width, height, image);
    return image;
}

void Renderer::renderImage(SceneView view, int width, int height, Image& into) {
    requireSize(width, height);
    const SavedState saved;
    const SavedFramebuffer saved_framebuffer;
    impl_->renderInto(impl_->image_target, 1, view.scene, width, height, view.resolved, false);
    gl::readAttachment(0, width, height, into, impl_->packInvert());
}

void Renderer::renderOffscreen(SceneView view, int width, int height) {
    requireSize(width, height);
    const SavedState saved;
    const SavedFramebuffer saved_framebuffer;
    impl_->renderInto(impl_->image_target, 1, view.scene, width, height, view.resolved, false);
    glFinish();
}

DebugImages Renderer::renderDebug(SceneView view, int width, int height) {
    requireSize(width, height);
    const Scene& scene = view.scene;
    const SavedState saved;
    const SavedFramebuffer saved_framebuffer;
    impl_->renderInto(impl_->debug_target, 5, scene, width, height, view.resolved, true);
    DebugImages images;
    const bool invert = impl_->packInvert();
    images.color = gl::readAttachment(0, width, height, invert);
    images.relative_position = gl::readAttachment(1, width, height, invert);
    images.normal = gl::readAttachment(2, width, height, invert);
    images.polygon = gl::readAttachment(3, width, height, invert);
    images.uv = gl::readAttachment(4, width, height, invert);
    // Camera-relative to world, in double: a float sum on the GPU would lose the eye's low bits twice.
    images.position = images.relative_position;
    const Vec3& eye = scene.camera.eye;
    for (glm::vec4& p : images.position.pixels)
        if (p.w != 0.0f) p = glm::vec4(glm::vec3(Vec3(p.x, p.y, p.z) + eye), p.w);
    return images;
}

std::vector<VertexLighting> Renderer::captureVertexLighting(SceneView view, std::size_t object) {
    const Scene& scene = view.scene;
    if (scene.shading == ShadingModel::Phong)
        throw std::invalid_argument("captureVertexLighting: Phong shading lights per pixel, not per vertex");
    if (object >= scene.objects.size())
        throw std::invalid_argument("captureVertexLighting: object " + std::to_string(object) + " of a scene with " +
                                    std::to_string(scene.objects.size()) + " objects");
    const SavedState saved;
    const Impl::Item item = impl_->planObject(scene, object, 1.0, view.resolved, false, true);
    Impl::Plan frame;
    frame.items.push_back(item);
    impl_->uploadBlocks(scene, 1.0, frame);
    impl_->recordStats(scene, frame, true);
    GLuint current_program = 0;
    impl_->useItem(scene, frame.items.front(), 0, true, current_program);
    const gl::GpuMesh& gpu = impl_->meshes.gpu(*item.mesh, scene.shading == ShadingModel::Flat, impl_->stats.mesh_uploads);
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

PrecompileStats Renderer::precompile(SceneView view, int max_programs) {
    if (max_programs < 0)
        throw std::invalid_argument("precompile: max_programs must be >= 0, got " + std::to_string(max_programs));
    return impl_->precompile(view.scene, max_programs, view.resolved);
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
