// model_blinn_phong.glsl — the Blinn-Phong lobe (lighting_models.h, "blinn-phong"): k_s (n.h)^beta,
// h = (l+v)/|l+v|. modelSpecular's contract is in model_phong.glsl.
vec3 modelSpecular(float n_dot_l, vec3 n, vec3 l, vec3 v, vec3 k_s) {
    float lobe = specularPower(dot(n, safeNormalize(l + v)), u_lobe.x);  // n.h; the lecture's two gates guarantee |l + v| > 0
    if (LIGHTING_ENERGY_NORMALIZED) lobe *= u_lobe.y;
    // Without the n.v gate (OpenGL, LearnOpenGL) l = -v gets through: the half vector is undefined
    // and the reference defines the Blinn-Phong lobe as 0 there, shininess 0 included.
    if (!LIGHTING_LECTURE && !(dot(l + v, l + v) > 0.0)) lobe = 0.0;
    return k_s * lobe;
}
