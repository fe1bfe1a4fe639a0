// shader_variant.h — variant keys, the #defines they become, and the sources they are built from.
//
// One source per stage (surface.vert, surface.frag) plus shared chunks pulled in with
// `#include "name"` lines (interface.glsl, lights.glsl, lighting.glsl), and one file per lighting
// model (model_*.glsl, named by lighting_models.h) that lighting.glsl pulls in through
// `#include "<lighting model>"` (lightingModelChunk). A VariantKey (Filament's
// Variant bits) says which features a program has; variantDefines() turns it into the #define block
// inserted right after the profile's prelude (`#version 410 core`, gl_profile.h), and assembleStage() joins the chunks with `#line`
// directives so the driver's "string:line" positions map back to file names.
#pragma once

#include "shadelab/gl_objects.h"
#include "shadelab/scene.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::gl {

// How many lighting models VariantKey::bits() has room for (its model field is 3 bits wide).
inline constexpr std::size_t kMaxLightingModels = 8;

// What one surface program does. Two keys compile to the same program exactly when they are equal
// after normalized() (which also is what bits() packs).
struct VariantKey {
    ShadingModel shading = ShadingModel::Phong;
    LightingModel model = LightingModel::BlinnPhong;
    SpecularApprox specular_approx = SpecularApprox::Pow;
    bool energy_normalized = false;
    bool attenuation = false;   // some point or spot light has A(d) != 1
    bool ambient = true;        // the term exists (toggled on and I_a k_a != 0)
    bool diffuse = true;        // toggled on and k_d != 0
    bool specular = true;       // toggled on and k_s != 0
    int directional_lights = 0; // lights of each kind in the program's loops (0..kMaxLights in total)
    int point_lights = 0;
    int spot_lights = 0;
    bool generic = false;       // all features; model, approximation, terms and counts are uniforms
    bool debug_outputs = false; // MRT: colour, position, normal, polygon id
    bool capture_vertices = false;  // transform feedback of the vertex stage's lighting (flat/Gouraud)
    // The benchmark floor (RenderOptions::constant_color): the fragment stage writes k_d instead of
    // lighting; everything else (vertex stage, varyings) is the key's lit program.
    bool constant_color = false;
    // Back faces are culled (face_culling.h), so flat and Gouraud light only the front side at each
    // vertex instead of both: half the vertex lighting. Only specialised flat/Gouraud keys keep it.
    bool one_sided = false;
    // The conventions switch (docs/conventions.md, Options::convention): the specular gate, the spot
    // cone, the per-light ambient term and the view vector. A specialised key carries it as defines
    // (CONVENTION_*, LOCAL_VIEWER, HAS_LIGHT_AMBIENT); the generic program reads it from Frame.u_convention.
    Convention convention = Convention::Lecture;
    // OpenGL only (Options::local_viewer): false uses the constant view direction Frame.u_view_direction.
    bool local_viewer = true;
    // OpenGL only: some light in the key adds a per-light ambient term (ambient toggled on and
    // k_a * Light::ambient != 0), read from each light's `ambient` member of the Lights block.
    bool light_ambient = false;
    // The material's texture maps (docs/textures.md): the uv attribute, the samplers and the split of
    // the lighting into an ambient + diffuse part and a specular part. Untextured keys compile exactly
    // the program they did without maps. Capture keys drop both (the captured colours are unmapped).
    bool diffuse_map = false;
    bool specular_map = false;
    // Renderer::draw() of a scene with sRGB output (Scene::srgb_output): the fragment stage writes the
    // exact sRGB encoding of the clamped colour, so the window shows the values a saved PNG holds.
    // Offscreen renders stay linear (the image writers encode); debug and capture keys never encode.
    bool encode_srgb = false;

    // The key with every field the program does not depend on reset: a generic key keeps only
    // shading, generic, debug_outputs, capture_vertices and constant_color; a key without specular
    // drops the model, approximation and normalisation; without point/spot lights it drops
    // attenuation; one_sided stays only for specialised flat and Gouraud keys without capture;
    // constant_color never goes with capture. light_ambient stays only under OpenGL with lights;
    // local_viewer (reset to true) only under OpenGL with specular and lights; the convention only
    // where it changes the program: lights with specular (the gate), spot lights (the cone) or
    // light_ambient; elsewhere it is reset to Lecture, so e.g. a diffuse-only point-light program is
    // shared by all three conventions.
    VariantKey normalized() const;
    // Unique packing of normalized() (39 bits used), the cache's index. Throws std::invalid_argument for
    // a light count outside 0..kMaxLights or a model outside the first kMaxLightingModels.
    std::uint64_t bits() const;
    // Human-readable, e.g. "phong/blinn-phong pow D1 P1 S0 att" or "gouraud generic debug". It names
    // what the program computes; one_sided (a consequence of back-face culling, reported as
    // DrawStats::back_faces_culled) is not shown. A non-lecture convention is appended as " opengl"
    // (with " light-ambient" and " infinite-viewer" where they apply) or " learnopengl".
    std::string describe() const;
    bool operator==(const VariantKey&) const = default;
};

// The keys a user is one edit away from (Renderer::precompile), nearest first, without `key` itself
// (a neighbour keeps the key's convention: switching conventions is a rare edit, compiled on demand)
// and without duplicates (compared after normalized()): the other lighting model, the other shading
// models, one light more of each kind (while the total stays <= kMaxLights) and one fewer of each kind
// present, the specular and ambient terms toggled, attenuation toggled (with point or spot lights),
// the other specular approximations, energy normalisation toggled, and the generic program. For a
// generic key: the other shading models (the specialised key is not known).
// `back_faces_culled` is what the renderer decides for the scene's mesh and camera: it sets one_sided
// in every neighbour where that applies (the key of a Phong-shaded scene cannot carry it).
std::vector<VariantKey> neighbourKeys(const VariantKey& key, bool back_faces_culled);

// The #define block for `key` (every switch defined, 0 or 1, so a misspelt name in an #if is an error;
// LIGHTING_MODEL is the model's id, its place in lightingModels()).
std::string variantDefines(const VariantKey& key);

// What lighting.glsl's `#include "<lighting model>"` line stands for. A specialised key: an include
// of its model's file, which defines modelSpecular. The generic program: every model's file, each with
// modelSpecular renamed modelSpecular<id>, and a modelSpecular that calls the one Frame.u_modes.x names.
inline constexpr std::string_view kLightingModelInclude = "<lighting model>";
std::string lightingModelChunk(const VariantKey& key);

// GLSL files by name, either the ones embedded at build time or a copy read from a folder.
class ShaderLibrary {
public:
    static ShaderLibrary embedded();
    // Reads every file embedded at build time from `directory` instead (the same names). Throws
    // std::runtime_error naming the file that is missing or unreadable.
    static ShaderLibrary fromDirectory(const std::filesystem::path& directory);
    // The text of `name`; throws std::runtime_error if the library has no such file.
    const std::string& text(std::string_view name) const;

private:
    std::map<std::string, std::string, std::less<>> files_;
    std::string origin_;
};

// Joins `main_file` and its includes (each file at most once: a repeated #include is dropped, which
// also rules out cycles; "#include" lines must stand alone) after
// the profile's prelude (gl_profile.h: the #version line) and `defines`. Source string 0 is the prelude + defines block ("<variant
// defines>"), 1 the main file, 2.. the includes in first-use order; `#include "<lighting model>"`
// takes its text from `lighting_model` (lightingModelChunk). Throws std::runtime_error for an
// include of an unknown file, or of "<lighting model>" when `lighting_model` is empty.
ShaderSource assembleStage(const ShaderLibrary& library, std::string_view main_file, const std::string& defines,
                           const std::string& label, std::string_view lighting_model = {});

}  // namespace shadelab::gl
