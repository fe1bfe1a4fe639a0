// uniform_blocks.h — C++ mirrors of the std140 uniform blocks declared in shaders/lights.glsl, and
// how a Scene fills them.
//
// std140 rules used here: vec4 and ivec4 are 16 bytes, aligned to 16; a mat4 is four vec4 columns; a
// mat3 is three vec4-aligned columns (48 bytes); arrays of structs have a 16-byte stride multiple.
// Every block is written as plain floats/ints (glm::vec4 is four tightly packed floats), and the
// static_asserts pin each size and offset to the GLSL declaration.
#pragma once

#include "shadelab/gl_interface.h"
#include "shadelab/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadelab::gl {

struct FrameBlock {
    glm::mat4 clip_from_relative;     // projection * view * translate(eye)
    glm::mat4 relative_from_object;   // translate(-eye) * model
    std::array<glm::vec4, 3> normal_from_object;  // mat3 columns, w unused
    glm::ivec4 light_counts;          // generic: (directional, point, spot, 0)
    glm::ivec4 modes;                 // generic: (model id, approximation, energy 0/1, terms mask)
    // The OpenGL convention's non-local viewer (local_viewer false): xyz = normalize(camera.eye -
    // camera.target), normalised in double (0 when eye == target: no view direction, no specular);
    // w = 1 when the scene uses it, else 0. Specialised programs read xyz only when LOCAL_VIEWER is 0.
    glm::vec4 view_direction;
    glm::ivec4 convention;            // generic: (Convention 0 lecture / 1 opengl / 2 learnopengl,
                                      //   non-local viewer 1/0, ...); every variant: z = the object's
                                      //   index in scene.objects (debug outputs write it), w = 0
};
static_assert(sizeof(FrameBlock) == 240);
static_assert(offsetof(FrameBlock, relative_from_object) == 64);
static_assert(offsetof(FrameBlock, normal_from_object) == 128);
static_assert(offsetof(FrameBlock, light_counts) == 176);
static_assert(offsetof(FrameBlock, modes) == 192);
static_assert(offsetof(FrameBlock, view_direction) == 208);
static_assert(offsetof(FrameBlock, convention) == 224);

struct MaterialBlock {
    glm::vec4 ambient_term;  // I_a * k_a (0 where the ambient term is off)
    glm::vec4 diffuse;       // k_d
    glm::vec4 specular;      // k_s
    glm::vec4 lobe;          // (shininess, energy factor, microfacet alpha = roughness^2, 0)
    glm::vec4 uv_diffuse;    // diffuse map: (uv_scale, uv_offset); (1, 1, 0, 0) without one
    glm::vec4 uv_specular;   // specular map: the same
};
static_assert(sizeof(MaterialBlock) == 96);
static_assert(offsetof(MaterialBlock, uv_specular) == 80);
static_assert(offsetof(MaterialBlock, lobe) == 48);

// `ambient` in every light: the OpenGL convention's per-light ambient term k_a * a_cli (rgb),
// multiplied in double on the CPU; 0 under the other conventions, with the ambient term toggled off, or
// where the product is not finite (the reference drops it there).
struct DirectionalLightStd140 {
    glm::vec4 to_light;
    glm::vec4 color;
    glm::vec4 ambient;
};
struct PointLightStd140 {
    glm::vec4 position;
    glm::vec4 color;
    glm::vec4 attenuation;
    glm::vec4 ambient;
};
struct SpotLightStd140 {
    glm::vec4 position;
    glm::vec4 color;
    glm::vec4 attenuation;
    glm::vec4 axis;
    glm::vec4 cone;  // lecture, opengl: (cos cutoff, exponent, cos inner, soft 1/0)
    // learnopengl: (cos outer = cos cutoff, cos inner - cos outer computed in double, ramp 1/0, 0);
    // ramp is 1 when that width is > kMinSpotConeWidth (reference.h), else the edge is hard.
    glm::vec4 ramp;
    glm::vec4 ambient;
};
static_assert(sizeof(DirectionalLightStd140) == 48);
static_assert(sizeof(PointLightStd140) == 64);
static_assert(sizeof(SpotLightStd140) == 112);
static_assert(offsetof(SpotLightStd140, ramp) == 80);
static_assert(offsetof(SpotLightStd140, ambient) == 96);

struct LightsBlock {
    std::array<DirectionalLightStd140, gl_interface::kMaxLights> directional;
    std::array<PointLightStd140, gl_interface::kMaxLights> point;
    std::array<SpotLightStd140, gl_interface::kMaxLights> spot;
};
static_assert(offsetof(LightsBlock, point) == 48 * gl_interface::kMaxLights);
static_assert(offsetof(LightsBlock, spot) == (48 + 64) * gl_interface::kMaxLights);
static_assert(sizeof(LightsBlock) == (48 + 64 + 112) * gl_interface::kMaxLights);

// Terms mask bits of FrameBlock::modes.w (lighting.glsl's LIGHTING_HAS_*).
inline constexpr int kTermAmbientBit = 1;
inline constexpr int kTermDiffuseBit = 2;
inline constexpr int kTermSpecularBit = 4;

// The lights a program draws, split by kind, in scene order (indices into scene.lights).
struct LightSelection {
    std::vector<std::size_t> directional;
    std::vector<std::size_t> point;
    std::vector<std::size_t> spot;
    int total() const { return static_cast<int>(directional.size() + point.size() + spot.size()); }
};

// `aspect` = viewport width / height. Matrices are composed in double and rounded to float once.
// The per-object forms take the object's transform and index (the model and normal matrices, the id
// of the debug outputs); the short forms use the first object (index 0).
FrameBlock packFrame(const Scene& scene, const Transform& transform, int object_index, double aspect,
                     const LightSelection& lights);
FrameBlock packFrame(const Scene& scene, double aspect, const LightSelection& lights);
MaterialBlock packMaterial(const Scene& scene, const Material& material);
MaterialBlock packMaterial(const Scene& scene);
// Positions are made camera-relative (light - eye) in double before they become floats. The per-light
// ambient terms follow scene.options.convention (non-zero only under OpenGL with the ambient term on).
// `material` is the object's: the per-light ambient terms are k_a * a_cli.
LightsBlock packLights(const Scene& scene, const Material& material, const LightSelection& lights);
LightsBlock packLights(const Scene& scene, const LightSelection& lights);

// True when the model matrix mirrors (det < 0): the renderer then flips glFrontFace so the outside of
// the mesh stays front-facing.
bool modelMirrors(const Transform& transform);

}  // namespace shadelab::gl
