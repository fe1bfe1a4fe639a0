// model_phong.glsl — the Phong lobe (lighting_models.h, "phong"): (r.v)^alpha, r = 2(n.l)n - l.
//
// Every model_*.glsl file defines the same function, modelLobe: the specular lobe without k_s, for unit
// n, l, v that specularPasses let through (n_dot_l = n.l), with u_lobe.x the shininess and, where
// LIGHTING_ENERGY_NORMALIZED, times the model's energy factor u_lobe.y. lighting.glsl pulls in the
// key's file through `#include "<lighting model>"` (shader_variant.cpp, lightingModelChunk).
float modelLobe(float n_dot_l, vec3 n, vec3 l, vec3 v) {
    float lobe = specularPower(dot(2.0 * n_dot_l * n - l, v), u_lobe.x);  // r.v
    if (LIGHTING_ENERGY_NORMALIZED) lobe *= u_lobe.y;
    return lobe;
}
