// surface.frag — the fragment stage of every surface variant.
//
// Phong shading lights here with the interpolated, renormalised normal, flipped on back faces (planes
// are seen from both sides; the renderer sets glFrontFace from the model matrix's determinant, so a
// mirroring scale keeps the outside front-facing). Flat and Gouraud pick the vertex stage's front or
// back colour. The colour is written unclamped (the float targets keep it; a fixed-point framebuffer
// clamps on store). DEBUG_OUTPUTS variants also write the position, the normal used for lighting and
// the polygon (flat) or triangle (others) id + 1 and the object id + 1 into float targets. CONSTANT_COLOR variants write k_d
// instead of lighting, with the same inputs: the floor the benchmark compares the lit variants with.
// Textured variants multiply the ambient + diffuse part by the diffuse map's texel and the specular
// part by the specular map's, which for a microfacet model scales F0 instead (docs/textures.md,
// shadeSurfaceSplit); st = uv * uv_scale + uv_offset per map.
#include "interface.glsl"
#include "lights.glsl"

#define TEXTURED (HAS_DIFFUSE_MAP || HAS_SPECULAR_MAP)
// The triangle id + 1 of the debug outputs; 0 ("unknown") where the profile has no gl_PrimitiveID
// (GLSL ES 3.00, HAS_PRIMITIVE_ID from the prelude, gl_profile.h).
#if HAS_PRIMITIVE_ID
#define PRIMITIVE_ID_PLUS_ONE (float(gl_PrimitiveID) + 1.0)
#else
#define PRIMITIVE_ID_PLUS_ONE 0.0
#endif
#if TEXTURED
in vec2 v_uv;
#endif
#if HAS_DIFFUSE_MAP
uniform sampler2D u_diffuse_map;   // linear RGB (decoded from sRGB on load), unit TEXTURE_UNIT_DIFFUSE
#endif
#if HAS_SPECULAR_MAP
uniform sampler2D u_specular_map;  // linear RGB, unit TEXTURE_UNIT_SPECULAR
#endif

vec3 diffuseTexel() {
#if HAS_DIFFUSE_MAP
    return texture(u_diffuse_map, v_uv * u_uv_diffuse.xy + u_uv_diffuse.zw).rgb;
#else
    return vec3(1.0);
#endif
}

vec3 specularTexel() {
#if HAS_SPECULAR_MAP
    return texture(u_specular_map, v_uv * u_uv_specular.xy + u_uv_specular.zw).rgb;
#else
    return vec3(1.0);
#endif
}

in vec3 v_position;
#if SHADING_PHONG
in vec3 v_normal;
#elif SHADING_FLAT
flat in vec3 v_normal;
flat in vec3 v_color_front;
flat in vec3 v_color_back;
flat in uint v_polygon_id;
#if TEXTURED
flat in vec3 v_specular_front;
flat in vec3 v_specular_back;
#if MODEL_FRESNEL
flat in vec3 v_grazing_front;
flat in vec3 v_grazing_back;
#endif
#endif
#else
in vec3 v_normal;
in vec3 v_color_front;
in vec3 v_color_back;
#if TEXTURED
in vec3 v_specular_front;
in vec3 v_specular_back;
#if MODEL_FRESNEL
in vec3 v_grazing_front;
in vec3 v_grazing_back;
#endif
#endif
#endif

layout(location = OUT_COLOR) out vec4 o_color;
#if DEBUG_OUTPUTS
layout(location = OUT_POSITION) out vec4 o_position;
layout(location = OUT_NORMAL) out vec4 o_normal;
layout(location = OUT_POLYGON) out vec4 o_polygon;
// Every debug variant writes it (an output a draw buffer lacks would be undefined): 0 when untextured.
layout(location = OUT_UV) out vec4 o_uv;
#endif

void main() {
#if CONSTANT_COLOR
    // The benchmark floor: the inputs the lit variant reads are read here too, each component summed
    // so that the compiler can drop none of them, so the vertex stage, triangle setup and
    // interpolation cost what the lit variant's do and only the lighting is skipped. Finite inputs
    // (every real scene) give exactly k_d.
#if SHADING_PHONG
    float inputs = dot(v_position, vec3(1.0)) + dot(v_normal, vec3(1.0));
#else
    float inputs = dot(v_color_front, vec3(1.0)) + dot(v_color_back, vec3(1.0));
#endif
    vec3 color = inputs < -3.0e38 ? vec3(0.0) : u_diffuse.rgb;
#elif SHADING_PHONG
    vec3 n = safeNormalize(v_normal);
    if (!gl_FrontFacing) n = -n;
#if TEXTURED
    vec3 specular, grazing;
    vec3 color = shadeSurfaceSplit(v_position, n, specular, grazing) * diffuseTexel() + specular * specularTexel();
#if MODEL_FRESNEL
    color += grazing;
#endif
#else
    vec3 color = shadeSurface(v_position, n);
#endif
#elif TEXTURED
    vec3 color = (gl_FrontFacing ? v_color_front : v_color_back) * diffuseTexel() +
                 (gl_FrontFacing ? v_specular_front : v_specular_back) * specularTexel();
#if MODEL_FRESNEL
    color += gl_FrontFacing ? v_grazing_front : v_grazing_back;
#endif
#else
    vec3 color = gl_FrontFacing ? v_color_front : v_color_back;
#endif
#if ENCODE_SRGB
    // A display of a scene with sRGB output: the exact piecewise curve (IEC 61966-2-1) of the clamped
    // colour, as the image writers apply it (shadelab/srgb.h), so the window and the PNG agree.
    vec3 c = clamp(color, 0.0, 1.0);
    color = mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
#endif
    o_color = vec4(color, 1.0);
#if DEBUG_OUTPUTS
#if SHADING_FLAT
    vec3 debug_normal = gl_FrontFacing ? v_normal : -v_normal;  // exactly the vertex stage's normal
    float polygon = float(v_polygon_id) + 1.0;
#elif SHADING_GOURAUD
    vec3 debug_normal = safeNormalize(v_normal);  // interpolated: the colour was lit at the vertices
    if (!gl_FrontFacing) debug_normal = -debug_normal;
    float polygon = PRIMITIVE_ID_PLUS_ONE;
#else
    vec3 debug_normal = safeNormalize(v_normal);  // the n lit above (the compiler shares the work)
    if (!gl_FrontFacing) debug_normal = -debug_normal;
    float polygon = PRIMITIVE_ID_PLUS_ONE;
#endif
    o_position = vec4(v_position, 1.0);
    o_normal = vec4(debug_normal, 1.0);
    o_polygon = vec4(polygon, float(u_convention.z) + 1.0, 0.0, 1.0);  // y: object id + 1
#if TEXTURED
    o_uv = vec4(v_uv, 0.0, 1.0);
#else
    o_uv = vec4(0.0);
#endif
#endif
}
