// program_cache.cpp — lazy program building (Filament's mCachedPrograms, keyed by VariantKey::bits).
#include "program_cache.h"

#include "shadelab/gl_interface.h"

#include <chrono>
#include <iterator>
#include <vector>

namespace shadelab::gl {
namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

Program buildSurfaceProgram(const ShaderLibrary& library, const VariantKey& key, SurfaceSources* sources) {
    const VariantKey k = key.normalized();
    const std::string label = k.describe();
    const std::string defines = variantDefines(k);
    const std::string lighting_model = lightingModelChunk(k);
    const ShaderSource vertex_source = assembleStage(library, "surface.vert", defines, label, lighting_model);
    const ShaderSource fragment_source = assembleStage(library, "surface.frag", defines, label, lighting_model);
    if (sources) *sources = {vertex_source.text, fragment_source.text};
    const Shader vertex = Shader::compile(ShaderStage::Vertex, vertex_source);
    const Shader fragment = Shader::compile(ShaderStage::Fragment, fragment_source);
    std::vector<std::string> varyings;
    if (k.capture_vertices) varyings.assign(std::begin(kCapturedVaryings), std::end(kCapturedVaryings));
    Program program = Program::link(vertex, fragment, varyings, label);
    // GLSL 4.10 cannot state block bindings in the source; set them once here, never per draw.
    program.bindUniformBlock("Frame", gl_interface::kFrameBlockBinding);
    program.bindUniformBlock("MaterialBlock", gl_interface::kMaterialBlockBinding);
    program.bindUniformBlock("Lights", gl_interface::kLightsBlockBinding);
    // The samplers' units, once per program (GLSL 4.10 has no layout(binding = ...) for them either).
    if (k.diffuse_map || k.specular_map) {
        glUseProgram(program.id());
        if (k.diffuse_map) glUniform1i(glGetUniformLocation(program.id(), "u_diffuse_map"), gl_interface::kTextureUnitDiffuse);
        if (k.specular_map)
            glUniform1i(glGetUniformLocation(program.id(), "u_specular_map"), gl_interface::kTextureUnitSpecular);
        glUseProgram(0);
    }
    return program;
}

namespace {

// A program of one vertex and one fragment file without variants (the marker, the wireframe).
Program buildPlainProgram(const ShaderLibrary& library, const char* vertex_file, const char* fragment_file,
                          const std::string& label) {
    const Shader vertex = Shader::compile(ShaderStage::Vertex, assembleStage(library, vertex_file, "", label));
    const Shader fragment = Shader::compile(ShaderStage::Fragment, assembleStage(library, fragment_file, "", label));
    return Program::link(vertex, fragment, {}, label);
}

// The overlay programs (marker, wireframe) share u_clip_from_relative and u_color; `own` is the
// uniform each has beside them.
template <typename Overlay>
Overlay buildOverlayProgram(const ShaderLibrary& library, const char* vertex_file, const char* fragment_file,
                            const std::string& label, GLint Overlay::*own, const char* own_name) {
    Overlay overlay;
    overlay.program = buildPlainProgram(library, vertex_file, fragment_file, label);
    overlay.clip_from_relative = overlay.program.uniformLocation("u_clip_from_relative");
    overlay.color = overlay.program.uniformLocation("u_color");
    overlay.*own = overlay.program.uniformLocation(own_name);
    return overlay;
}

}  // namespace

MarkerProgram buildMarkerProgram(const ShaderLibrary& library) {
    return buildOverlayProgram(library, "marker.vert", "marker.frag", "light marker", &MarkerProgram::point_size,
                               "u_point_size");
}

WireframeProgram buildWireframeProgram(const ShaderLibrary& library) {
    return buildOverlayProgram(library, "wireframe.vert", "wireframe.frag", "wireframe",
                               &WireframeProgram::relative_from_object, "u_relative_from_object");
}

ProgramCache::ProgramCache(ShaderLibrary library) : library_(std::move(library)) {}

bool ProgramCache::contains(const VariantKey& key) const { return programs_.contains(key.bits()); }

const SurfaceSources* ProgramCache::sources(const VariantKey& key) const {
    const auto it = programs_.find(key.bits());
    return it == programs_.end() ? nullptr : &it->second.sources;
}

const Program& ProgramCache::get(const VariantKey& key) {
    const std::uint64_t bits = key.bits();
    if (const auto it = programs_.find(bits); it != programs_.end()) {
        ++stats_.hits;
        return it->second.program;
    }
    const auto start = Clock::now();
    SurfaceSources sources;
    Program program = buildSurfaceProgram(library_, key, &sources);
    stats_.last_compile_ms = millisecondsSince(start);
    ++stats_.compiles;
    return programs_.emplace(bits, CachedProgram{key.normalized(), std::move(program), std::move(sources)})
        .first->second.program;
}

template <class P, class Build>
const P& ProgramCache::buildOnce(std::optional<P>& slot, Build build) {
    if (!slot) {
        const auto start = Clock::now();
        slot = build(library_);
        stats_.last_compile_ms = millisecondsSince(start);
        ++stats_.compiles;
    }
    return *slot;
}

const MarkerProgram& ProgramCache::marker() { return buildOnce(marker_, buildMarkerProgram); }

const WireframeProgram& ProgramCache::wireframe() { return buildOnce(wireframe_, buildWireframeProgram); }

bool ProgramCache::reload(ShaderLibrary library, const VariantKey& probe, std::string& error) {
    // Build everything first; nothing is replaced until every program has compiled.
    std::unordered_map<std::uint64_t, CachedProgram> rebuilt;
    std::optional<MarkerProgram> rebuilt_marker;
    std::optional<WireframeProgram> rebuilt_wireframe;
    try {
        const auto start = Clock::now();
        std::uint64_t built = 0;
        for (const auto& [bits, cached] : programs_) {
            SurfaceSources sources;
            Program program = buildSurfaceProgram(library, cached.key, &sources);
            rebuilt.emplace(bits, CachedProgram{cached.key, std::move(program), std::move(sources)});
            ++built;
        }
        if (!rebuilt.contains(probe.bits())) {
            SurfaceSources sources;
            Program program = buildSurfaceProgram(library, probe, &sources);
            rebuilt.emplace(probe.bits(), CachedProgram{probe.normalized(), std::move(program), std::move(sources)});
            ++built;
        }
        if (marker_) {
            rebuilt_marker = buildMarkerProgram(library);
            ++built;
        }
        if (wireframe_) {
            rebuilt_wireframe = buildWireframeProgram(library);
            ++built;
        }
        stats_.last_compile_ms = millisecondsSince(start);
        stats_.compiles += built;
    } catch (const std::exception& e) {
        error = e.what();
        return false;
    }
    library_ = std::move(library);
    programs_ = std::move(rebuilt);
    if (rebuilt_marker) marker_ = std::move(rebuilt_marker);
    if (rebuilt_wireframe) wireframe_ = std::move(rebuilt_wireframe);
    error.clear();
    return true;
}

}  // namespace shadelab::gl
