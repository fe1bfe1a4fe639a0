// lights.glsl — the uniform blocks and the light loop shared by every surface variant.
//
// The blocks are std140 and mirrored in C++ by core/gl/src/uniform_blocks.h (static_asserts on every
// size and offset). Lighting happens in world space, camera-relative: every position here is
// world position - eye, subtracted in double on the CPU, so large coordinates keep their precision.
// Include after interface.glsl; it includes lighting.glsl itself, after the blocks that chunk reads.

layout(std140) uniform Frame {
    mat4 u_clip_from_relative;    // projection * view * translate(eye)
    mat4 u_relative_from_object;  // translate(-eye) * model
    mat3 u_normal_from_object;    // transpose(inverse(mat3(model))), cofactor form (camera.h)
    ivec4 u_light_counts;         // GENERIC only: (directional, point, spot, 0) in the arrays below
    ivec4 u_modes;                // GENERIC only: (model 1 = Blinn-Phong, specular approx, energy
                                  //   normalisation 0/1, terms: 1 ambient | 2 diffuse | 4 specular)
    vec4 u_view_direction;        // xyz: normalize(camera.eye - camera.target) (CPU, double), the
                                  //   OpenGL convention's non-local viewer; w: 1 when it is in use
    ivec4 u_convention;           // GENERIC only: x, y = (convention 0 lecture / 1 opengl / 2
                                  //   learnopengl, non-local viewer 1/0); every variant: z = the
                                  //   object's index in the scene (DEBUG_OUTPUTS write it), w = 0
};

layout(std140) uniform MaterialBlock {
    vec4 u_ambient_term;  // I_a * k_a (rgb), multiplied in double on the CPU
    vec4 u_diffuse;       // k_d (rgb)
    vec4 u_specular;      // k_s (rgb)
    vec4 u_lobe;          // x: shininess s >= 0, y: energy normalisation factor for s (CPU, double),
                          // z: the microfacet alpha = roughness^2 (CPU, double)
    vec4 u_uv_diffuse;    // the diffuse map's (uv_scale.xy, uv_offset.xy): st = uv * xy + zw
    vec4 u_uv_specular;   // the same for the specular map
};

// `ambient` (every kind): the OpenGL convention's per-light ambient k_a * a_cli (rgb, CPU, double),
// attenuated and spotted here like the light's other terms; 0 under the other conventions.
struct DirectionalLight {
    vec4 to_light;  // xyz: unit vector towards the light (-direction)
    vec4 color;     // rgb: I_p
    vec4 ambient;   // rgb: k_a * a_cli
};
struct PointLight {
    vec4 position;     // xyz: camera-relative position
    vec4 color;        // rgb: I_p
    vec4 attenuation;  // xyz: (a, b, c) of A(d) = a + b d + c d^2
    vec4 ambient;      // rgb: k_a * a_cli
};
struct SpotLight {
    vec4 position;     // xyz: camera-relative position
    vec4 color;        // rgb: I_p
    vec4 attenuation;  // xyz: (a, b, c)
    vec4 axis;         // xyz: unit direction the light travels
    vec4 cone;         // lecture, opengl: (cos cutoff, exponent, cos inner edge, soft edge on 1/0)
    vec4 ramp;         // learnopengl: (cos outer, cos inner - cos outer (double), ramp 1 / hard edge 0, 0)
    vec4 ambient;      // rgb: k_a * a_cli
};

layout(std140) uniform Lights {
    DirectionalLight u_directional[MAX_LIGHTS];
    PointLight u_point[MAX_LIGHTS];
    SpotLight u_spot[MAX_LIGHTS];
};

#if GENERIC
#define LIGHT_COUNT_DIRECTIONAL u_light_counts.x
#define LIGHT_COUNT_POINT u_light_counts.y
#define LIGHT_COUNT_SPOT u_light_counts.z
#else
#define LIGHT_COUNT_DIRECTIONAL NUM_DIR_LIGHTS
#define LIGHT_COUNT_POINT NUM_POINT_LIGHTS
#define LIGHT_COUNT_SPOT NUM_SPOT_LIGHTS
#endif

#include "lighting.glsl"

// The unit vector from `p` towards `light_position` and the distance between them. A light at the
// point gives l = 0 (no direction): surfaceResponse then returns 0, as the reference drops the light.
// sqrt + division rather than inversesqrt: see safeNormalize.
vec3 towardsLight(vec3 light_position, vec3 p, out float distance_to_light) {
    vec3 to_light = light_position - p;
    float length2 = dot(to_light, to_light);
    distance_to_light = sqrt(length2);
    return to_light / max(distance_to_light, 1e-15);
}

// The colour of the surface point `p` (camera-relative) with unit normal `n` (or 0), seen from the eye
// at the origin of the camera-relative frame (or, for the OpenGL convention's non-local viewer, from the
// constant direction u_view_direction). Unclamped. The per-light ambient terms (OpenGL) need no normal;
// like the reference, a light at the point (d = 0) adds none.
vec3 shadeSurface(vec3 p, vec3 n) {
    vec3 v = LIGHTING_NON_LOCAL_VIEWER ? u_view_direction.xyz : safeNormalize(-p);
    vec3 color = LIGHTING_HAS_AMBIENT ? u_ambient_term.rgb : vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT_DIRECTIONAL; ++i) {
        color += u_directional[i].color.rgb * surfaceResponse(n, u_directional[i].to_light.xyz, v);
        if (LIGHTING_HAS_LIGHT_AMBIENT) color += u_directional[i].ambient.rgb;
    }
    for (int i = 0; i < LIGHT_COUNT_POINT; ++i) {
        float d;
        vec3 l = towardsLight(u_point[i].position.xyz, p, d);
        float reach = inverseAttenuation(u_point[i].attenuation.xyz, d);
        vec3 arriving = u_point[i].color.rgb * reach;
        color += arriving * surfaceResponse(n, l, v);
        if (LIGHTING_HAS_LIGHT_AMBIENT && d > 0.0) color += u_point[i].ambient.rgb * reach;
    }
    for (int i = 0; i < LIGHT_COUNT_SPOT; ++i) {
        float d;
        vec3 l = towardsLight(u_spot[i].position.xyz, p, d);
        float spot = spotFactor(-l, u_spot[i].axis.xyz, u_spot[i].cone, u_spot[i].ramp);
        float reach = spot * inverseAttenuation(u_spot[i].attenuation.xyz, d);
        vec3 arriving = u_spot[i].color.rgb * reach;
        color += arriving * surfaceResponse(n, l, v);
        if (LIGHTING_HAS_LIGHT_AMBIENT && d > 0.0) color += u_spot[i].ambient.rgb * reach;
    }
    return color;
}

#if HAS_DIFFUSE_MAP || HAS_SPECULAR_MAP
// shadeSurface split by what a texel scales (docs/textures.md): the result holds every ambient and
// diffuse term (the diffuse map's texel multiplies it), `specular` every specular term the specular
// map's texel multiplies, `grazing` the specular part it leaves alone (a microfacet model's F at
// F0 = 0; 0 for the other models; see surfaceResponseSplit). Untextured variants keep shadeSurface,
// whose sums round as before.
vec3 shadeSurfaceSplit(vec3 p, vec3 n, out vec3 specular, out vec3 grazing) {
    specular = vec3(0.0);
    grazing = vec3(0.0);
    vec3 v = LIGHTING_NON_LOCAL_VIEWER ? u_view_direction.xyz : safeNormalize(-p);
    vec3 color = LIGHTING_HAS_AMBIENT ? u_ambient_term.rgb : vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT_DIRECTIONAL; ++i) {
        color += u_directional[i].color.rgb * surfaceResponseSplit(u_directional[i].color.rgb, specular, grazing, n, u_directional[i].to_light.xyz, v);
        if (LIGHTING_HAS_LIGHT_AMBIENT) color += u_directional[i].ambient.rgb;
    }
    for (int i = 0; i < LIGHT_COUNT_POINT; ++i) {
        float d;
        vec3 l = towardsLight(u_point[i].position.xyz, p, d);
        float reach = inverseAttenuation(u_point[i].attenuation.xyz, d);
        vec3 arriving = u_point[i].color.rgb * reach;
        color += arriving * surfaceResponseSplit(arriving, specular, grazing, n, l, v);
        if (LIGHTING_HAS_LIGHT_AMBIENT && d > 0.0) color += u_point[i].ambient.rgb * reach;
    }
    for (int i = 0; i < LIGHT_COUNT_SPOT; ++i) {
        float d;
        vec3 l = towardsLight(u_spot[i].position.xyz, p, d);
        float spot = spotFactor(-l, u_spot[i].axis.xyz, u_spot[i].cone, u_spot[i].ramp);
        float reach = spot * inverseAttenuation(u_spot[i].attenuation.xyz, d);
        vec3 arriving = u_spot[i].color.rgb * reach;
        color += arriving * surfaceResponseSplit(arriving, specular, grazing, n, l, v);
        if (LIGHTING_HAS_LIGHT_AMBIENT && d > 0.0) color += u_spot[i].ambient.rgb * reach;
    }
    return color;
}
#endif
