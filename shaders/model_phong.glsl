// model_phong.glsl — the Phong lobe (lighting_models.h, "phong"): k_s (r.v)^alpha, r = 2(n.l)n - l.
//
// Every model_*.glsl file defines the same function, modelSpecular: the specular response k_s spec (or,
// for a microfacet model, F spec) for unit n, l, v that specularPasses let through (n_dot_l = n.l), with
// k_s the material's specular colour, u_lobe.x the shininess, u_lobe.z the microfacet alpha = r^2 and,
// where LIGHTING_ENERGY_NORMALIZED, u_lobe.y the model's energy factor. lighting.glsl pulls in the key's
// file through `#include "<lighting model>"` (shader_variant.cpp, lightingModelChunk).
vec3 modelSpecular(float n_dot_l, vec3 n, vec3 l, vec3 v, vec3 k_s) {
    float lobe = specularPower(dot(2.0 * n_dot_l * n - l, v), u_lobe.x);  // r.v
    if (LIGHTING_ENERGY_NORMALIZED) lobe *= u_lobe.y;
    return k_s * lobe;
}
