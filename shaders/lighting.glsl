// lighting.glsl — the light's response, attenuation and spot cone, in float.
//
// Mirrors reference.h formula for formula (the reference is written independently, in double):
//   colour = I_a k_a + sum_p (I_p / A(d_p)) * spot_p * (k_d max(n.l, 0) + k_s spec_p)
//   k_s spec_p is the lighting model's response, modelSpecular, one file per model (model_*.glsl;
//   Phong: max(r.v, 0)^s with r = 2(n.l)n - l, Blinn-Phong: max(n.h, 0)^s; the microfacet models
//   replace k_s by Schlick's F)
//   spec = 0 unless n.l > 0 and n.v > 0; the base is clamped to [0, 1]; x^0 = 1 (pow(0, 0) included).
// The conventions switch (docs/conventions.md) changes the gate (specularPasses), the undefined half
// vector, the spot cone (spotFactor) and, in lights.glsl, the view vector and the per-light ambient.
// Every switch below is a constant in a specialised variant (the compiler drops the dead branch) and a
// uniform in the GENERIC one, through the LIGHTING_* macros defined at the top.
//
// Needs the variant defines (shader_variant.cpp) and lights.glsl's Frame and MaterialBlock blocks;
// lights.glsl includes it.

// Values of u_convention.x, in the order of shadelab::Convention.
#define CONVENTION_ID_LECTURE 0
#define CONVENTION_ID_OPENGL 1
#define CONVENTION_ID_LEARNOPENGL 2

#if GENERIC
// Uniform switches: one program for every scene (the baseline of the specialisation benchmark).
#define LIGHTING_SPECULAR_APPROX (u_modes.y)
#define LIGHTING_ENERGY_NORMALIZED (u_modes.z != 0)
#define LIGHTING_HAS_AMBIENT ((u_modes.w & 1) != 0)
#define LIGHTING_HAS_DIFFUSE ((u_modes.w & 2) != 0)
#define LIGHTING_HAS_SPECULAR ((u_modes.w & 4) != 0)
#define LIGHTING_HAS_ATTENUATION true
#define LIGHTING_LECTURE (u_convention.x == CONVENTION_ID_LECTURE)
#define LIGHTING_OPENGL (u_convention.x == CONVENTION_ID_OPENGL)
#define LIGHTING_LEARNOPENGL (u_convention.x == CONVENTION_ID_LEARNOPENGL)
#define LIGHTING_NON_LOCAL_VIEWER (u_convention.y != 0)
// The CPU uploads a zero per-light ambient outside OpenGL and with the ambient term off; checking here
// as well skips the work, as the specialised programs do.
#define LIGHTING_HAS_LIGHT_AMBIENT (LIGHTING_OPENGL && LIGHTING_HAS_AMBIENT)
#else
#define LIGHTING_SPECULAR_APPROX SPECULAR_APPROX
#define LIGHTING_ENERGY_NORMALIZED (ENERGY_NORMALIZED != 0)
#define LIGHTING_HAS_AMBIENT (HAS_AMBIENT != 0)
#define LIGHTING_HAS_DIFFUSE (HAS_DIFFUSE != 0)
#define LIGHTING_HAS_SPECULAR (HAS_SPECULAR != 0)
#define LIGHTING_HAS_ATTENUATION (HAS_ATTENUATION != 0)
#define LIGHTING_LECTURE (CONVENTION_LECTURE != 0)
#define LIGHTING_OPENGL (CONVENTION_OPENGL != 0)
#define LIGHTING_LEARNOPENGL (CONVENTION_LEARNOPENGL != 0)
#define LIGHTING_NON_LOCAL_VIEWER (LOCAL_VIEWER == 0)
#define LIGHTING_HAS_LIGHT_AMBIENT (HAS_LIGHT_AMBIENT != 0)
#endif

// Values of SPECULAR_APPROX (and of u_modes.y), in the order of shadelab::SpecularApprox.
#define SPECULAR_APPROX_POW 0
#define SPECULAR_APPROX_SCHLICK 1
#define SPECULAR_APPROX_SPHERICAL_GAUSSIAN 2

// normalize(0) is 0/0 (NaN on llvmpipe); this returns 0 for a zero vector instead, which the callers
// read as "no direction": n.l = 0, so neither lobe contributes, as in the reference. 1e-30 stays far
// above the denormal range that llvmpipe flushes to zero. sqrt and the division are correctly rounded
// on llvmpipe, while inversesqrt is an estimate refined by one Newton step: with inversesqrt here and
// in towardsLight the largest error against the reference at shininess 1000 was 1.5e-4, with sqrt and
// a division 7.4e-5 (test_gl_reference), for no measurable cost.
vec3 safeNormalize(vec3 v) {
    return v / sqrt(max(dot(v, v), 1e-30));
}

// x^s as the chosen approximation evaluates it, x clamped to [0, 1] (dot products of unit vectors can
// overshoot 1 by an ulp), s >= 0 (checked on the CPU). s = 0 gives 1 for every x: llvmpipe's pow
// returns 0 for pow(0, 0), the reference defines it as 1.
float specularPower(float x, float s) {
    x = clamp(x, 0.0, 1.0);
    if (s == 0.0) return 1.0;
    if (LIGHTING_SPECULAR_APPROX == SPECULAR_APPROX_SCHLICK) return x / (s - s * x + x);
    if (LIGHTING_SPECULAR_APPROX == SPECULAR_APPROX_SPHERICAL_GAUSSIAN)
        return exp2(s * 1.4426950408889634 * (x - 1.0));  // log2(e)
    return pow(x, s);
}

// 1 / A(d) with A(d) = a + b d + c d^2; 0 where A(d) <= 0 (an invalid scene: the reference drops that
// light) so the colour never becomes infinite.
float inverseAttenuation(vec3 abc, float d) {
    if (!LIGHTING_HAS_ATTENUATION) return 1.0;
    float a = abc.x + abc.y * d + abc.z * d * d;
    return a > 0.0 ? 1.0 / a : 0.0;
}

// The spot factor for the unit vector from the light to the point, as the convention defines it.
//   lecture:     (cos angle)^exponent inside the cone, 0 outside, times the soft edge's
//                smoothstep(cos_cutoff, cos_inner, cos angle). `cone` = (cos_cutoff, exponent,
//                cos_inner, soft), soft 1 only when cos_inner > cos_cutoff in float (smoothstep is
//                undefined otherwise).
//   opengl:      (max(cos angle, 0))^exponent inside the cutoff, 0 outside; the soft edge is ignored.
//   learnopengl: clamp((cos angle - cos_outer) / width, 0, 1), no exponent; `ramp` = (cos_outer, width,
//                ramp 1/0, 0) where width = cos_inner - cos_outer was computed in double and ramp is 1
//                when it exceeds the reference's kMinSpotConeWidth; otherwise a hard edge, 1 where
//                cos angle > cos_outer (the same decision as the reference's, made on the CPU).
float spotFactor(vec3 to_point_unit, vec3 axis_unit, vec4 cone, vec4 ramp) {
    float cos_angle = dot(to_point_unit, axis_unit);
    if (LIGHTING_LEARNOPENGL) {
        if (ramp.z > 0.0) return clamp((cos_angle - ramp.x) / ramp.y, 0.0, 1.0);
        return cos_angle > ramp.x ? 1.0 : 0.0;
    }
    if (!(cos_angle >= cone.x)) return 0.0;
    float factor = cone.y == 0.0 ? 1.0 : pow(max(cos_angle, 0.0), cone.y);
    if (LIGHTING_LECTURE && cone.w > 0.0) factor *= smoothstep(cone.x, cone.z, cos_angle);
    return factor;
}

// Whether the convention lets the specular lobe through (reference.cpp's specularPasses), for unit or
// zero n and v. The lecture gates on n.l > 0 and n.v > 0, which also rules out a zero n or v. OpenGL
// gates on n.l > 0 only (f_i of GL 2.1, 2.14.1; it implies a non-zero n) and LearnOpenGL not at all, so
// these two check that v (and, for LearnOpenGL, n) exists: the reference has no lobe without them.
bool specularPasses(float n_dot_l, vec3 n, vec3 v) {
    if (LIGHTING_LECTURE) return n_dot_l > 0.0 && dot(n, v) > 0.0;
    if (LIGHTING_OPENGL) return n_dot_l > 0.0 && dot(v, v) > 0.0;
    return dot(n, n) > 0.0 && dot(v, v) > 0.0;
}

// What the microfacet models (model_cook_torrance.glsl, model_ggx.glsl) share with the reference
// (reference.h's schlickFresnel, lighting_models.cpp's kMinVisibilityDenominator).
#define MICROFACET_PI 3.14159265358979
// The smallest denominator a visibility term divides by: it keeps V finite where n.l and n.v are both
// a float rounding away from 0.
#define MICROFACET_MIN_DENOMINATOR 1e-12

// Schlick's F = F0 + (1 - F0)(1 - v.h)^5 per channel, v.h clamped to [0, 1].
vec3 schlickFresnel(vec3 f0, float v_dot_h) {
    float x = 1.0 - clamp(v_dot_h, 0.0, 1.0);
    float x2 = x * x;
    return f0 + (vec3(1.0) - f0) * (x2 * x2 * x);
}

// modelSpecular(n_dot_l, n, l, v, k_s): the key's lighting model (model_phong.glsl states the contract).
#include "<lighting model>"
// MODEL_FRESNEL: 1 where the model weights its lobe with Schlick's F (model_cook_torrance.glsl,
// model_ggx.glsl define it), 0 where k_s weights it.
#ifndef MODEL_FRESNEL
#define MODEL_FRESNEL 0
#endif

// k_d max(n.l, 0) + k_s spec for unit n, l, v (n may be 0: then nothing but the ambient terms light the
// point). The light's colour, attenuation and spot factor are applied by the caller.
vec3 surfaceResponse(vec3 n, vec3 l, vec3 v) {
    float n_dot_l = dot(n, l);
    vec3 response = vec3(0.0);
    if (LIGHTING_HAS_DIFFUSE) response += u_diffuse.rgb * max(n_dot_l, 0.0);
    if (LIGHTING_HAS_SPECULAR && specularPasses(n_dot_l, n, v)) response += modelSpecular(n_dot_l, n, l, v, u_specular.rgb);
    return response;
}

// The same split for texturing: returns k_d max(n.l, 0) and adds `arriving` * k_s spec to `specular`.
// A microfacet model's F0 is S k_s (S: the specular texel, known only per fragment), and Schlick's F is
// affine in F0: F(S k_s) spec = S (F(k_s) - F(0)) spec + F(0) spec. So `specular` gets the part S
// scales and `grazing` the part it does not, F(0) spec = (1 - v.h)^5 spec; without F, grazing stays 0.
vec3 surfaceResponseSplit(vec3 arriving, inout vec3 specular, inout vec3 grazing, vec3 n, vec3 l, vec3 v) {
    float n_dot_l = dot(n, l);
    vec3 response = vec3(0.0);
    if (LIGHTING_HAS_DIFFUSE) response += u_diffuse.rgb * max(n_dot_l, 0.0);
    if (LIGHTING_HAS_SPECULAR && specularPasses(n_dot_l, n, v)) {
#if MODEL_FRESNEL
        vec3 at_zero = modelSpecular(n_dot_l, n, l, v, vec3(0.0));
        specular += arriving * (modelSpecular(n_dot_l, n, l, v, u_specular.rgb) - at_zero);
        grazing += arriving * at_zero;
#else
        specular += arriving * modelSpecular(n_dot_l, n, l, v, u_specular.rgb);
#endif
    }
    return response;
}
