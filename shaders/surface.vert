// surface.vert — the vertex stage of every surface variant (flat, Gouraud and Phong shading).
//
// Variant defines (inserted after #version by shader_variant.cpp): SHADING_FLAT / SHADING_GOURAUD /
// SHADING_PHONG (one of them 1), DEBUG_OUTPUTS, CAPTURE_VERTICES, ONE_SIDED and the lighting switches
// that lighting.glsl and lights.glsl read. CONSTANT_COLOR changes only the fragment stage.
//   Phong:   passes the camera-relative position and the transformed normal; the fragment stage lights.
//   Gouraud: lights here, once per vertex, and the colour is interpolated.
//   flat:    lights here at the polygon's centroid with the polygon's normal (both carried by every
//            vertex of the flat-expanded mesh), so every vertex of a polygon computes the same colour,
//            passed `flat`: every pixel of the polygon gets exactly that one colour.
// Flat and Gouraud light both sides (normal n for front faces, -n for back faces, like OpenGL's
// two-sided lighting) so an open mesh such as the plane is lit from below too; the fragment stage
// picks one with gl_FrontFacing. ONE_SIDED variants (back faces culled) light the front side only.
// Textured variants (HAS_DIFFUSE_MAP, HAS_SPECULAR_MAP) pass the mesh's uv on; flat and Gouraud then
// output the ambient + diffuse light factor (v_color_*) and the specular colour (v_specular_*)
// separately, for the fragment stage to multiply the first by the diffuse texel and add the second
// (times the specular texel; a microfacet model adds v_grazing_*, the part the texel leaves, too).
#define TEXTURED (HAS_DIFFUSE_MAP || HAS_SPECULAR_MAP)
#include "interface.glsl"
#include "lights.glsl"

layout(location = ATTR_POSITION) in vec3 a_position;  // object space
layout(location = ATTR_NORMAL) in vec3 a_normal;      // object space (flat: the polygon's normal)
#if SHADING_FLAT
layout(location = ATTR_FACE_CENTROID) in vec3 a_face_centroid;  // object space
layout(location = ATTR_POLYGON_ID) in uint a_polygon_id;
#endif
#if TEXTURED
layout(location = ATTR_UV) in vec2 a_uv;
out vec2 v_uv;  // the mesh's uv, smooth in every shading model (the texel is looked up per pixel)
#endif

#if SHADING_FLAT
#define VERTEX_LIT_INTERPOLATION flat
#else
#define VERTEX_LIT_INTERPOLATION  // smooth; GLSL 4.10 wants the qualifiers to match the fragment stage's
#endif

out vec3 v_position;  // camera-relative world position of this vertex
#if SHADING_PHONG
out vec3 v_normal;    // world-space unit normal (renormalised per fragment)
#else
VERTEX_LIT_INTERPOLATION out vec3 v_normal;  // debug output / capture only
VERTEX_LIT_INTERPOLATION out vec3 v_color_front;
VERTEX_LIT_INTERPOLATION out vec3 v_color_back;
#if TEXTURED
VERTEX_LIT_INTERPOLATION out vec3 v_specular_front;
VERTEX_LIT_INTERPOLATION out vec3 v_specular_back;
#if MODEL_FRESNEL
VERTEX_LIT_INTERPOLATION out vec3 v_grazing_front;  // the specular part the map leaves (shadeSurfaceSplit)
VERTEX_LIT_INTERPOLATION out vec3 v_grazing_back;
#endif
#endif
#endif
#if SHADING_FLAT
flat out uint v_polygon_id;
#endif
#if CAPTURE_VERTICES
out vec3 v_lit_position;  // camera-relative point the colour was computed at (flat: the centroid)
#endif

void main() {
    vec4 relative = u_relative_from_object * vec4(a_position, 1.0);
    gl_Position = u_clip_from_relative * relative;
    v_position = relative.xyz;
    // The inverse transpose keeps normals perpendicular under non-uniform scale (mat3(model) would
    // not); it comes from the CPU, computed in double.
    vec3 n = safeNormalize(u_normal_from_object * a_normal);
    v_normal = n;
#if TEXTURED
    v_uv = a_uv;
#endif
#if !SHADING_PHONG
#if SHADING_FLAT
    vec3 lit_position = (u_relative_from_object * vec4(a_face_centroid, 1.0)).xyz;
    v_polygon_id = a_polygon_id;
#else
    vec3 lit_position = relative.xyz;
#endif
#if TEXTURED
    vec3 grazing_front, grazing_back = vec3(0.0);
#endif
#if TEXTURED && ONE_SIDED
    v_color_front = shadeSurfaceSplit(lit_position, n, v_specular_front, grazing_front);
    v_color_back = vec3(0.0);
    v_specular_back = vec3(0.0);
#elif TEXTURED
    v_color_front = shadeSurfaceSplit(lit_position, n, v_specular_front, grazing_front);
    v_color_back = shadeSurfaceSplit(lit_position, -n, v_specular_back, grazing_back);
#elif ONE_SIDED
    // Back faces are culled (the renderer's face_culling.h): no fragment ever reads the back colour.
    v_color_front = shadeSurface(lit_position, n);
    v_color_back = vec3(0.0);
#else
    v_color_front = shadeSurface(lit_position, n);
    v_color_back = shadeSurface(lit_position, -n);
#endif
#if TEXTURED && MODEL_FRESNEL
    v_grazing_front = grazing_front;
    v_grazing_back = grazing_back;
#endif
#if CAPTURE_VERTICES
    v_lit_position = lit_position;
#endif
#endif
}
