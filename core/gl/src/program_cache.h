// program_cache.h — surface programs compiled on first use and cached by variant key.
//
// Contract: get(key) compiles and links the program the first time a (normalised) key is asked for,
// then returns the cached one (a hit); compile failures throw ShaderError and leave the cache as it
// was. reload() swaps in a new ShaderLibrary only if every program already built compiles from it, so
// a broken edit never replaces a working program. Needs a current GL context (the one that will use
// the programs) for every call and for destruction.
#pragma once

#include "shadelab/gl_objects.h"
#include "shader_variant.h"

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

namespace shadelab::gl {

// The varyings a CAPTURE_VERTICES program writes with transform feedback, interleaved in this order:
// camera-relative lit position (vec3), unit normal (vec3), front colour (vec3).
inline constexpr const char* kCapturedVaryings[] = {"v_lit_position", "v_normal", "v_color_front"};
inline constexpr int kCapturedFloatsPerVertex = 9;

// The light-marker program with its uniform locations, looked up once after link.
struct MarkerProgram {
    Program program;
    GLint clip_from_relative = -1;
    GLint point_size = -1;
    GLint color = -1;
};

// The wireframe overlay (shaders/wireframe.*).
struct WireframeProgram {
    Program program;
    GLint clip_from_relative = -1;
    GLint relative_from_object = -1;
    GLint color = -1;
};

struct ProgramCacheStats {
    std::uint64_t compiles = 0;    // programs built (successfully) since construction
    std::uint64_t hits = 0;        // get() calls answered from the cache
    double last_compile_ms = 0.0;  // compile + link time of the most recent build
};

// The assembled text of both stages of a surface program (version line, #define block and the files
// joined with #line), exactly as it was handed to glShaderSource.
struct SurfaceSources {
    std::string vertex;
    std::string fragment;
};

// Builds one surface program from `library` (both stages, blocks bound to gl_interface's points,
// feedback varyings for capture keys). Throws ShaderError. When `sources` is given, it receives the
// compiled text (also when a stage fails to compile).
Program buildSurfaceProgram(const ShaderLibrary& library, const VariantKey& key, SurfaceSources* sources = nullptr);
MarkerProgram buildMarkerProgram(const ShaderLibrary& library);
WireframeProgram buildWireframeProgram(const ShaderLibrary& library);

class ProgramCache {
public:
    explicit ProgramCache(ShaderLibrary library);

    const Program& get(const VariantKey& key);
    // True when the key's program is already built (no compile on the next get()).
    bool contains(const VariantKey& key) const;
    // The sources the key's cached program was compiled from; nullptr when it is not built.
    const SurfaceSources* sources(const VariantKey& key) const;
    const MarkerProgram& marker();
    const WireframeProgram& wireframe();

    // Rebuilds every cached program (and `probe`, so a reload is checked even before the first draw)
    // from `library`. On success replaces the library and the programs and returns true; on failure
    // keeps everything as it was, stores the message in `error` and returns false.
    bool reload(ShaderLibrary library, const VariantKey& probe, std::string& error);

    const ProgramCacheStats& stats() const { return stats_; }
    const ShaderLibrary& library() const { return library_; }

private:
    struct CachedProgram {
        VariantKey key;  // normalised
        Program program;
        SurfaceSources sources;
    };
    ShaderLibrary library_;
    std::unordered_map<std::uint64_t, CachedProgram> programs_;
    std::optional<MarkerProgram> marker_;
    std::optional<WireframeProgram> wireframe_;
    ProgramCacheStats stats_;

    // Builds a variant-free program into `slot` on first use (counted and timed like a surface
    // compile) and returns it.
    template <class P, class Build>
    const P& buildOnce(std::optional<P>& slot, Build build);
};

}  // namespace shadelab::gl
