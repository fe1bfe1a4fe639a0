// gl_interface.h — the constants the C++ side and the GLSL side must agree on, mirrored from
// shaders/interface.glsl (the one place they are defined for the shaders).
//
// Contract: every `#define` of interface.glsl has an entry of the same name and value in
// kInterfaceConstants below, and the named constants use those values. test_gl_variants parses
// interface.glsl (as embedded at build time) and checks both directions, so a change on one side only
// fails the build's tests instead of silently feeding an attribute into the wrong slot.
#pragma once

#include <array>
#include <string_view>

namespace shadelab::gl_interface {

// Vertex attribute locations (layout(location = ...) in surface.vert and marker.vert).
inline constexpr unsigned kAttribPosition = 0;      // vec3, object space
inline constexpr unsigned kAttribNormal = 1;        // vec3, object space (flat: the polygon normal)
inline constexpr unsigned kAttribFaceCentroid = 2;  // vec3, object space, flat shading only
inline constexpr unsigned kAttribPolygonId = 3;     // uint, flat shading only
inline constexpr unsigned kAttribUv = 4;            // vec2, the mesh's uv (textured variants only)

// Uniform block binding points (glUniformBlockBinding; GLSL 4.10 has no layout(binding = ...)).
inline constexpr unsigned kFrameBlockBinding = 0;     // block "Frame": matrices, eye, generic counts
inline constexpr unsigned kMaterialBlockBinding = 1;  // block "MaterialBlock": k_a I_a, k_d, k_s, shininess
inline constexpr unsigned kLightsBlockBinding = 2;    // block "Lights": per-kind light arrays

// Fragment output locations. Only DEBUG_OUTPUTS variants write the last three.
inline constexpr unsigned kOutColor = 0;     // shaded colour, unclamped
inline constexpr unsigned kOutPosition = 1;  // camera-relative position (xyz), alpha 1
inline constexpr unsigned kOutNormal = 2;    // unit normal used for lighting (xyz), alpha 1
inline constexpr unsigned kOutPolygon = 3;   // x = polygon id + 1 (flat) or triangle id + 1 (others)
inline constexpr unsigned kOutUv = 4;        // textured variants: the interpolated mesh uv (xy), alpha 1

// The largest number of enabled lights a scene may have, in total over all kinds. Each per-kind
// array of the Lights block holds this many entries, so any split between kinds fits.
inline constexpr int kMaxLights = 16;

// Texture units of the material's maps (set once per program, bound per draw).
inline constexpr unsigned kTextureUnitDiffuse = 0;
inline constexpr unsigned kTextureUnitSpecular = 1;

// Bumped whenever a uniform block's layout changes (uniform_blocks.h mirrors the blocks).
inline constexpr int kInterfaceVersion = 3;

struct InterfaceConstant {
    std::string_view name;
    long value;
};

inline constexpr std::array<InterfaceConstant, 17> kInterfaceConstants{{
    {"ATTR_POSITION", kAttribPosition},
    {"ATTR_NORMAL", kAttribNormal},
    {"ATTR_FACE_CENTROID", kAttribFaceCentroid},
    {"ATTR_POLYGON_ID", kAttribPolygonId},
    {"ATTR_UV", kAttribUv},
    {"FRAME_BLOCK_BINDING", kFrameBlockBinding},
    {"MATERIAL_BLOCK_BINDING", kMaterialBlockBinding},
    {"LIGHTS_BLOCK_BINDING", kLightsBlockBinding},
    {"OUT_COLOR", kOutColor},
    {"OUT_POSITION", kOutPosition},
    {"OUT_NORMAL", kOutNormal},
    {"OUT_POLYGON", kOutPolygon},
    {"OUT_UV", kOutUv},
    {"MAX_LIGHTS", kMaxLights},
    {"TEXTURE_UNIT_DIFFUSE", kTextureUnitDiffuse},
    {"TEXTURE_UNIT_SPECULAR", kTextureUnitSpecular},
    {"INTERFACE_VERSION", kInterfaceVersion},
}};

}  // namespace shadelab::gl_interface
