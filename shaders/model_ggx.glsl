// model_ggx.glsl — the GGX microfacet model as engines use it (Walter et al. 2007, Heitz 2014;
// lighting_models.h, "ggx"): F spec with spec = D V (n.l), alpha = u_lobe.z = r^2,
//   D = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2)
//   V = 0.5 / ((n.l) sqrt((n.v)^2 (1 - alpha^2) + alpha^2) + (n.v) sqrt((n.l)^2 (1 - alpha^2) + alpha^2))
//   F = F0 + (1 - F0)(1 - v.h)^5, F0 = k_s per channel (schlickFresnel, lighting.glsl)
// 0 where n.l <= 0 or n.v <= 0, under every convention. modelSpecular's contract is in model_phong.glsl.
#define MODEL_FRESNEL 1  // lighting.glsl: the specular map scales F0
vec3 modelSpecular(float n_dot_l, vec3 n, vec3 l, vec3 v, vec3 k_s) {
    float n_dot_v = dot(n, v);
    if (!(n_dot_l > 0.0 && n_dot_v > 0.0)) return vec3(0.0);
    vec3 h = safeNormalize(l + v);
    float n_dot_h = max(dot(n, h), 0.0);
    float a2 = u_lobe.z * u_lobe.z;
    // (n.h)^2 (alpha^2 - 1) + 1 = |n x h|^2 + (n.h)^2 alpha^2: float resolves n.h near 1 only to 6e-8,
    // while the cross product keeps the small sine's precision where alpha^2 is small.
    vec3 n_x_h = cross(n, h);
    float k = dot(n_x_h, n_x_h) + n_dot_h * n_dot_h * a2;
    float d = a2 / (MICROFACET_PI * k * k);
    float smith = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2) + n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    float vis = 0.5 / max(smith, MICROFACET_MIN_DENOMINATOR);
    return schlickFresnel(k_s, dot(v, h)) * (d * vis * n_dot_l);
}
