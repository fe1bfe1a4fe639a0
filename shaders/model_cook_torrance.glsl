// model_cook_torrance.glsl — Cook and Torrance's microfacet model (1982; lighting_models.h,
// "cook-torrance"): F spec with spec = D V (n.l), alpha = u_lobe.z = r^2,
//   D = exp(((n.h)^2 - 1) / (alpha^2 (n.h)^2)) / (pi alpha^2 (n.h)^4)   (Beckmann)
//   G = min(1, 2(n.h)(n.v)/(v.h), 2(n.h)(n.l)/(v.h)),  V = G / (4 (n.l)(n.v))
//   F = F0 + (1 - F0)(1 - v.h)^5, F0 = k_s per channel (schlickFresnel, lighting.glsl)
// 0 where n.l <= 0 or n.v <= 0, under every convention. modelSpecular's contract is in model_phong.glsl.
#define MODEL_FRESNEL 1  // lighting.glsl: the specular map scales F0
vec3 modelSpecular(float n_dot_l, vec3 n, vec3 l, vec3 v, vec3 k_s) {
    float n_dot_v = dot(n, v);
    if (!(n_dot_l > 0.0 && n_dot_v > 0.0)) return vec3(0.0);
    vec3 h = safeNormalize(l + v);
    float n_dot_h = dot(n, h);
    // v.h = (n.l + n.v) / (2 n.h) > 0 past the gate; the floor keeps a rounding from making it 0.
    float v_dot_h = max(dot(v, h), 1e-30);
    float a2 = u_lobe.z * u_lobe.z;
    float c2 = n_dot_h * n_dot_h;
    // 1 - (n.h)^2 as |n x h|^2: float resolves n.h near 1 only to 6e-8, which the exponent divides by
    // alpha^2 (6e-6 at r = 0.05, a 2 % error in D); the cross product keeps the small sine's precision.
    vec3 n_x_h = cross(n, h);
    float s2 = dot(n_x_h, n_x_h);
    // Below (n.h)^2 = 1e-8 D is exp(-1e8 / alpha^2) / ..., 0 in double too; float's c2^2 would underflow.
    float d = c2 < 1e-8 ? 0.0 : exp(-s2 / (a2 * c2)) / (MICROFACET_PI * a2 * c2 * c2);
    // G's two shadowing terms share 2(n.h)/(v.h): the smaller of n.v and n.l decides.
    float g = min(1.0, 2.0 * n_dot_h * min(n_dot_v, n_dot_l) / v_dot_h);
    float vis = g / max(4.0 * n_dot_l * n_dot_v, MICROFACET_MIN_DENOMINATOR);
    return schlickFresnel(k_s, v_dot_h) * (d * vis * n_dot_l);
}
